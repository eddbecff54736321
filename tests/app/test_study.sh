#!/usr/bin/env bash
# scripts/study.sh, the whole reference study in one resumable command, on two cases made tiny (dx = 4 cm,
# 7 s): both run and are analysed into their reports and the sweep report; called again it skips them; a
# case that lost its study_done (as a kill leaves it) is resumed from its checkpoint, not started again; a
# later --end-time resumes both and goes on from where they ended.
# Usage: test_study.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
. "$(dirname "$0")/expect.sh"
export WAVESPH=$exe
study=("$src/scripts/study.sh" "$work/study" --cases 8,10 --threads 1 --from 4 --no-plots)
tiny=(--set resolution.dx=0.04)

expect 0 "Usage: scripts/study.sh" -- "$src/scripts/study.sh" --help
expect 2 "unknown argument '--bogus'" -- "$src/scripts/study.sh" --bogus

expect 0 "sweep of 2 runs: $work/study/sweep_report/summary.md" -- "${study[@]}" --end-time 7 "${tiny[@]}"
grep -q "study: case 08 started" "$work/out" && grep -q "study: case 10 started" "$work/out" ||
  { echo "FAIL: the cases were not started"; fail=1; }
for c in 08 10; do
  [ "$(cat "$work/study/case$c/study_done")" = 7 ] || { echo "FAIL: case$c/study_done"; fail=1; }
  [ -f "$work/study/case$c/report/summary.md" ] || { echo "FAIL: case$c/report"; fail=1; }
done
grep -q "d = 0.326 m, H = 0.06 m" "$work/study/case10/case.toml" || { echo "FAIL: case 10 is not case 10"; fail=1; }

expect 0 "case 08 done already \(to 7\)" -- "${study[@]}" --end-time 7
grep -q "case 10 done already (to 7)" "$work/out" || { echo "FAIL: case 10 not skipped"; fail=1; }

rm "$work/study/case10/study_done"  # killed before it could say it finished
expect 0 "study: case 10 resumed" -- "${study[@]}" --end-time 7
[ "$(cat "$work/study/case10/study_done")" = 7 ] || { echo "FAIL: case10/study_done after the resume"; fail=1; }

expect 0 "study: case 08 resumed" -- "${study[@]}" --end-time 7.5
grep -q "study: case 10 resumed" "$work/out" || { echo "FAIL: case 10 not resumed to 7.5 s"; fail=1; }
for c in 08 10; do
  last=$(tail -n 1 "$work/study/case$c/series/diagnostics.csv" | cut -d, -f1)
  awk -v t="$last" 'BEGIN { exit !(t >= 7.49) }' || { echo "FAIL: case$c ends at t = $last, not 7.5 s"; fail=1; }
  [ "$(cat "$work/study/case$c/study_done")" = 7.5 ] || { echo "FAIL: case$c/study_done after 7.5 s"; fail=1; }
done
exit $fail
