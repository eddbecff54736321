#!/usr/bin/env bash
# scripts/study.sh, the whole reference study in one resumable command, on two cases made tiny (dx = 4 cm,
# 7 s): both run and are analysed into their reports and the sweep report; called again it skips them; a
# case that lost its study_done (as a kill leaves it) is resumed from its checkpoint, not started again; a
# later --end-time resumes both and goes on from where they ended; a SIGTERM to the script stops the running
# case once, after a checkpoint (exit status 4), and the next call resumes it; bad arguments and a second
# study in the same directory are refused with status 2.
# Usage: test_study.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
. "$(dirname "$0")/expect.sh"
export WAVESPH=$exe
script=$src/scripts/study.sh
study=("$script" "$work/study" --cases 8,10 --threads 1 --from 4 --no-plots)
tiny=(--set resolution.dx=0.04)
done_at() {  # CASE T: study_done of CASE holds T
  awk -v a="$(cat "$work/study/case$1/study_done" 2>/dev/null)" -v b="$2" 'BEGIN { exit !(a != "" && a + 0 == b) }' ||
    { echo "FAIL: case$1/study_done is '$(cat "$work/study/case$1/study_done" 2>/dev/null)', not $2"; fail=1; }
}

expect 0 "Usage: scripts/study.sh" -- "$script" --help
expect 0 "Usage: scripts/study.sh" -- "$script" -h
expect 2 "unknown argument '--bogus'" -- "$script" --bogus
expect 2 "--cases: '15' is not a case number" -- "$script" "$work/x" --cases 8,15
expect 2 "--cases: case 8 given twice" -- "$script" "$work/x" --cases 8,8
expect 2 "--end-time needs a value" -- "$script" "$work/x" --end-time
expect 2 "--end-time: 'soon' is not a time" -- "$script" "$work/x" --end-time soon

expect 0 "sweep of 2 runs: $work/study/sweep_report/summary.md" -- "${study[@]}" --end-time 7 "${tiny[@]}"
grep -q "study: case 08 started" "$work/out" && grep -q "study: case 10 started" "$work/out" ||
  { echo "FAIL: the cases were not started"; fail=1; }
for c in 08 10; do
  done_at "$c" 7
  [ -f "$work/study/case$c/report/summary.md" ] || { echo "FAIL: case$c/report"; fail=1; }
done
grep -q "d = 0.326 m, H = 0.06 m" "$work/study/case10/case.toml" || { echo "FAIL: case 10 is not case 10"; fail=1; }
expect 0 "^08 +7 / 7 s +done" -- "$script" "$work/study" --status --end-time 7  # a study on this machine
grep -qE "^10 +7 / 7 s +done" "$work/out" || { echo "FAIL: --status: case 10 not done"; cat "$work/out"; fail=1; }
expect 0 "^08 +7 / 7 s +done" -- "$script" "$work/study" --status  # without --end-time: the end it was run to
expect 0 "^08 +7 / 9 s +stopped after a checkpoint" -- "$script" "$work/study" --status --end-time 9  # not done to 9 s
expect 2 "no study in" -- "$script" "$work/nothing" --status

expect 0 "case 08 done already \(to t = 7 s\)" -- "${study[@]}" --end-time 7.0
grep -q "case 10 done already" "$work/out" || { echo "FAIL: case 10 not skipped"; fail=1; }
expect 0 "case 10 done already" -- "${study[@]}" --end-time 6  # reached beyond it: nothing to do

rm "$work/study/case10/study_done"  # killed before it could say it finished
expect 0 "study: case 10 resumed" -- "${study[@]}" --end-time 7
done_at 10 7

(flock 9 && touch "$work/locked" && sleep 3) 9>"$work/study/.lock" &
for _ in $(seq 100); do [ -f "$work/locked" ] && break; sleep 0.1; done
expect 2 "another study.sh, or a case it started, is working in $work/study" -- "${study[@]}" --end-time 7
wait

expect 0 "study: case 08 resumed" -- "${study[@]}" --end-time 7.5
grep -q "study: case 10 resumed" "$work/out" || { echo "FAIL: case 10 not resumed to 7.5 s"; fail=1; }
for c in 08 10; do done_at "$c" 7.5; done

# A stop from outside: SIGTERM to the script's whole process group (as a batch system or a closed terminal
# sends it), while case 08 runs on to 20 s. The case, in its own session, gets it once, through the script,
# checkpoints and exits 4 (a second signal would have killed it at once: status 143). The next call resumes
# it from that checkpoint.
setsid "${study[@]}" --end-time 20 > "$work/stop.out" 2>&1 &
pid=$!
for _ in $(seq 200); do grep -q "^resumed from" "$work/stop.out" && break; sleep 0.1; done
sleep 1
kill -TERM -- -"$pid"
wait "$pid"
got=$?
[ "$got" -eq 4 ] || { echo "FAIL: the stopped study exited $got, expected 4"; cat "$work/stop.out"; fail=1; }
grep -q "case 08 did not finish (exit status 4, stopped after a checkpoint)" "$work/stop.out" ||
  { echo "FAIL: no stop message"; cat "$work/stop.out"; fail=1; }
[ -f "$work/study/case08/study_done" ] && { echo "FAIL: a stopped case has study_done"; fail=1; }
pgrep -f "resume $work/study/case08" >/dev/null && { echo "FAIL: the case still runs after the stop"; fail=1; }
stopped_at=$(grep -oE "stopped by signal 15 at t = [0-9.]+" "$work/stop.out" | grep -oE "[0-9.]+$")
[ -n "$stopped_at" ] || { echo "FAIL: the case was not stopped by one SIGTERM"; cat "$work/stop.out"; fail=1; }
expect 0 "resumed from .* at t = ${stopped_at:-none} s" -- "${study[@]}" --end-time "$(awk -v t="${stopped_at:-8}" 'BEGIN { print t + 0.3 }')"
exit $fail
