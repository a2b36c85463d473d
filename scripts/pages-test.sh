#!/usr/bin/env bash
# The report pages in headless Chromium: runs a one-cell benchmark (a real agent run with its
# video), writes its report, and checks index.html and the run's report.html with
# check-pages.py (no console errors, every link resolves, images decode, the video plays).
#   pages-test.sh [path/to/replan] [screenshot folder]
# Exit 77 (skipped) when Chromium or chromedriver is not installed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
replan="$(realpath "${1:-$here/../build/replan}")"
shots="${2:-}"
scratch="$(mktemp -d /tmp/replan-pages.XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
results="$scratch/results"
"$replan" bench --tasks t1 --methods replan --seeds 1 --quiet --out "$results" > "$scratch/bench.log" 2>&1 ||
  { cat "$scratch/bench.log"; exit 1; }
"$replan" report "$results" > "$scratch/report.log" 2>&1 || { cat "$scratch/report.log"; exit 1; }
run_page="$(ls "$results"/runs/*/report.html | head -1)"
[ -f "$(dirname "$run_page")/run.mp4" ] || { echo "the run recorded no run.mp4"; exit 1; }
args=("$results/index.html" "$run_page")
[ -n "$shots" ] && args+=(--screenshot-dir "$shots")
python3 "$here/check-pages.py" "${args[@]}"
