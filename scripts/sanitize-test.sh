#!/usr/bin/env bash
# Builds replan with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/ and runs the
# fast tests (every ctest label but the long physics and external ones: motion, e2e, pages,
# slurm). Any sanitizer report aborts its test, so the script fails. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
root=$(pwd)
# Leaks are checked; the only ones suppressed are inside the system's graphics libraries
# (scripts/lsan.supp), which are not built with the sanitizer. An allocation too large returns
# null as it does without the sanitizer (MuJoCo turns that into its error, which a test checks).
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:allocator_may_return_null=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
jobs=${JOBS:-$(nproc)}
start=$(date +%s)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DREPLAN_SANITIZE=address,undefined -DREPLAN_BENCHMARKS=OFF >/dev/null
# Only what the fast tests need: the CLI (the harness tests run it) and every tests/<folder>
# but the slow physics ones; their placeholders for the executables not built are left out.
slow='motion|e2e'
targets=(replan)
for dir in tests/*/; do
  name=$(basename "$dir")
  [[ "$name" =~ ^($slow)$ ]] && continue
  compgen -G "$dir*_test.cc" >/dev/null && targets+=("${name}_tests")
done
nice -n "${NICE:-10}" cmake --build build-asan -j"$jobs" --target "${targets[@]}"
built=$(date +%s)
status=0
# The real-time motion tests are left out too: they ask the planner to keep up with the wall
# clock, and a sanitizer build plans several times slower than the release build they are for.
realtime='^RealtimeMotion\.(KeepsTheWorldAtTheWallClocksRate|TheRetractChangesWhatThePlannerWorksOn)'
nice -n "${NICE:-10}" ctest --test-dir build-asan --output-on-failure -j"$jobs" \
  -LE "^($slow|pages|slurm)\$" -E "^($slow)_tests_NOT_BUILT\$|$realtime" "$@" || status=$?
end=$(date +%s)
echo "sanitizer build: $((built - start)) s, tests: $((end - built)) s"
exit $status
