#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan into build-fuzz/ and runs each
# for SECONDS (default 60) from a seed corpus made of the repository's own files; prints the
# executions each reached and the crashes it saved. Exits 1 when any target found a crash.
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 300 predicate task
# Corpora grow in build-fuzz/corpus/<target>/ across runs; crashing inputs are saved as
# build-fuzz/crashes/<target>/crash-* (run `build-fuzz/fuzz/<target>_fuzz FILE` to replay one).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
all=(reward_program predicate task catalogue structured records)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
bash scripts/install-deps.sh fuzz
jobs=${JOBS:-$(nproc)}
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DREPLAN_FUZZ=ON >/dev/null
nice -n "${NICE:-10}" cmake --build build-fuzz -j"$jobs" --target fuzz_targets
python3 fuzz/make_seeds.py . build-fuzz/seeds >/dev/null
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"
found=0
summary=()
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t crashes=build-fuzz/crashes/$t log=build-fuzz/logs/$t.log
  mkdir -p "$corpus" "$crashes" build-fuzz/logs
  before=$(ls "$crashes" | wc -l)
  # A hang is an input taking over 10 s; inputs up to 16 KB (the largest seeds are ~2 KB).
  nice -n "${NICE:-10}" "build-fuzz/fuzz/${t}_fuzz" "$corpus" "build-fuzz/seeds/$t" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -dict="fuzz/dicts/$t.dict" -print_final_stats=1 -artifact_prefix="$crashes/" >"$log" 2>&1 || true
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  new=$(( $(ls "$crashes" | wc -l) - before ))
  line=$(printf '%-15s %10s execs %7s/s  corpus %5s  new crashes %s' "$t" "${execs:-?}" \
         "${rate:-?}" "$(ls "$corpus" | wc -l)" "$new")
  summary+=("$line")
  echo "$line"
  if [ "$new" -gt 0 ] || grep -q 'ERROR: libFuzzer\|==ERROR\|runtime error' "$log"; then
    found=1
    grep -m3 'ERROR\|runtime error\|unexpected exception\|Test unit written' "$log" | sed 's/^/    /'
  fi
done
echo
echo "fuzzing $seconds s per target:"
printf '%s\n' "${summary[@]}"
exit $found
