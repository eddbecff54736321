#!/usr/bin/env bash
# The unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer (the debug preset, -O0) and run in
# two shards side by side: a memory error, a leak or undefined behaviour fails them. Part of CI (.ci/run);
# about 4 min to build and 1 min to run on 2 cores.
# Usage: scripts/sanitize.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh debug wavesph_unit_tests
exe=build/debug/tests/wavesph_unit_tests
export OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1
pids=()
for shard in 0 1; do
  GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=$shard "$exe" --gtest_brief=1 > "build/debug/unit_shard$shard.log" 2>&1 &
  pids+=($!)
done
status=0
for shard in 0 1; do
  if ! wait "${pids[$shard]}"; then
    status=1
    echo "sanitize: shard $shard failed:"
    grep -E "ERROR|SUMMARY|runtime error|FAILED|Failure" "build/debug/unit_shard$shard.log" | head -20
  fi
  tail -1 "build/debug/unit_shard$shard.log"
done
[ $status -eq 0 ] && echo "sanitize: the unit tests pass under ASan and UBSan"
exit $status
