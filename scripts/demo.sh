#!/usr/bin/env bash
# Installs what is missing, builds, and runs the RePLan agent offline (no model endpoint) on
# task T3: the cabinet's doors are jammed by a red block through their handles; opening fails,
# the perceiver finds the block in the way, the planner has it moved, opens the door and puts
# the yellow cube inside. Writes runs/demo/trace.jsonl and runs/demo/run.mp4 and prints the
# plan tree and the result. Extra arguments go to `replan run` (e.g. --seed 3); TASK=t5 runs
# another task.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
rm -rf runs/demo
./build/replan run --task "${TASK:-t3}" --out runs/demo "$@"
