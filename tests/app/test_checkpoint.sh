#!/usr/bin/env bash
# Checkpoints from the command line: SIGTERM stops a run after its step with status 4 and
# `wavesph resume` continues it; runs killed with SIGKILL at random instants (also inside checkpoint
# writes: one every few steps) and resumed each time end with the series of a run never stopped, byte
# for byte; a series write that fails (a file-size limit) stops the run with the cause; a changed case is
# refused. The coarse breakwater demo, one thread. (A full disk: test_full_disk.sh.)
# Usage: test_checkpoint.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
. "$(dirname "$0")/expect.sh"
case_file="$src/cases/breakwater/demo.toml"
sets=(--set resolution.dx=0.03 --set checkpoint.interval=0.005 --set output.snapshot_interval=0.05)
end=0.25  # about 930 steps

same_series() {  # DIR: every series of DIR is the reference's
  for f in "$work/ref/series/"*.csv; do
    cmp -s "$f" "$1/series/$(basename "$f")" || { echo "FAIL: $1: $(basename "$f") differs from the uninterrupted run"; fail=1; }
  done
}

expect 0 "results in" -- "$exe" run "$case_file" -o "$work/ref" --threads 1 --end-time $end "${sets[@]}"
expect 0 "DIR.*REQUIRED" -- "$exe" resume --help
expect 2 "no case.toml" -- "$exe" resume "$work"
one_line

# SIGTERM: status 4 after a checkpoint, then resumed to the end. The run is asked for 100 times the end, so
# that it cannot end before the signal reaches it however loaded the machine; the resume goes to the end.
"$exe" run "$case_file" -o "$work/term" --threads 1 --end-time "$(awk -v t=$end 'BEGIN { print 100 * t }')" "${sets[@]}" > /dev/null 2> "$work/term.err" &
pid=$!
until grep -q "checkpoint at" "$work/term/log.txt" 2> /dev/null || ! kill -0 $pid 2> /dev/null; do sleep 0.02; done
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 4 ]; then
  grep -q "stopped by signal 15" "$work/term.err" || { echo "FAIL: SIGTERM: no message"; cat "$work/term.err"; fail=1; }
  expect 0 "results in" -- "$exe" resume "$work/term" --threads 1 --end-time $end
  grep -q "resumed from" "$work/term/log.txt" || { echo "FAIL: SIGTERM: the resume is not logged"; fail=1; }
  same_series "$work/term"
else
  echo "FAIL: SIGTERM: status $rc, expected 4"; cat "$work/term.err"; fail=1
fi

# A file DIR/stop: the same as SIGTERM (looked for every 100 steps).
"$exe" run "$case_file" -o "$work/stopfile" --threads 1 --end-time $end "${sets[@]}" > /dev/null 2> "$work/stopfile.err" &
pid=$!
until grep -q "checkpoint at" "$work/stopfile/log.txt" 2> /dev/null || ! kill -0 $pid 2> /dev/null; do sleep 0.02; done
touch "$work/stopfile/stop"
wait $pid
rc=$?
if [ $rc -eq 4 ]; then
  grep -q "stopped by .*stopfile/stop" "$work/stopfile.err" || { echo "FAIL: stop file: no message"; cat "$work/stopfile.err"; fail=1; }
  [ -e "$work/stopfile/stop" ] && { echo "FAIL: stop file not removed"; fail=1; }
  expect 0 "results in" -- "$exe" resume "$work/stopfile" --threads 1 --end-time $end
  same_series "$work/stopfile"
else
  echo "FAIL: stop file: status $rc, expected 4"; cat "$work/stopfile.err"; fail=1
fi

# SIGKILL at random instants until a run ends by itself: every other attempt at a random instant from its
# start (in the set-up, the resume's truncations, the first steps), the others at a random instant after
# their first new checkpoint (so that each of those makes progress, however slow the build).
RANDOM=5
dir="$work/kill"
checkpoints_logged() { local n; n=$(grep -c "checkpoint at" "$dir/log.txt" 2> /dev/null); echo "${n:-0}"; }
in_write=0  # kills that left a checkpoint's .tmp: inside a checkpoint write
for attempt in $(seq 1 40); do
  before=0
  ls "$dir/checkpoints/"*.tmp > /dev/null 2>&1 && in_write=$((in_write + 1))
  if ls "$dir/checkpoints/"checkpoint_*.h5 > /dev/null 2>&1; then
    before=$(checkpoints_logged)
    "$exe" resume "$dir" --threads 1 --end-time $end > /dev/null 2>> "$work/kill.err" &
  else
    "$exe" run "$case_file" -o "$dir" --overwrite --threads 1 --end-time $end "${sets[@]}" > /dev/null 2>> "$work/kill.err" &
  fi
  pid=$!
  if [ $((attempt % 2)) -eq 0 ]; then
    until [ "$(checkpoints_logged)" -gt "$before" ] || ! kill -0 $pid 2> /dev/null; do sleep 0.01; done
  fi
  sleep "0.$(printf '%03d' $((RANDOM % 100 + 5)))"
  kill -KILL $pid 2> /dev/null
  { wait $pid; } 2> /dev/null
  rc=$?
  [ $rc -eq 0 ] && break
  [ $rc -eq 137 ] || { echo "FAIL: kill test: status $rc"; cat "$work/kill.err"; fail=1; break; }
done
if [ $rc -ne 0 ]; then
  expect 0 "results in" -- "$exe" resume "$dir" --threads 1 --end-time $end
fi
echo "kill test: $attempt runs, $(grep -c 'resumed from' "$dir/log.txt") resumptions, $in_write kills inside a" \
  "checkpoint write, $(grep -c 'skipping damaged' "$work/kill.err") damaged checkpoints skipped"
same_series "$dir"
ls "$dir/checkpoints/"*.tmp "$dir/snapshots/"*.tmp > /dev/null 2>&1 && { echo "FAIL: kill test: temporary files left"; fail=1; }

# A crash at each instant of a checkpoint write (WAVESPH_CRASH_IN_COMMIT, src/io/hdf5_util.cpp): SIGKILL in
# the third checkpoint write with half of its temporary file written, with the file complete but not yet
# renamed, and renamed but the directory not yet synced. The resume takes the newest valid checkpoint (the
# second, the second, the third), removes the temporary file and ends with the uninterrupted run's series.
for stage in write rename directory; do
  dir="$work/crash_$stage"
  WAVESPH_CRASH_IN_COMMIT="3:$stage" "$exe" run "$case_file" -o "$dir" --threads 1 --end-time $end "${sets[@]}" \
    > /dev/null 2> "$work/crash.err"
  rc=$?
  [ $rc -eq 137 ] || { echo "FAIL: crash in $stage: status $rc, expected 137 (SIGKILL)"; cat "$work/crash.err"; fail=1; continue; }
  n_tmp=$(ls "$dir/checkpoints/" | grep -c '\.tmp$')
  n_valid=$(ls "$dir/checkpoints/" | grep -c '^checkpoint_.*\.h5$')
  want_tmp=1 want_valid=3
  [ $stage = directory ] && want_tmp=0
  [ $stage = directory ] || want_valid=2
  [ "$n_tmp" -eq $want_tmp ] && [ "$n_valid" -eq $want_valid ] ||
    { echo "FAIL: crash in $stage: $n_tmp temporary and $n_valid checkpoint files, expected $want_tmp and $want_valid"; ls "$dir/checkpoints"; fail=1; }
  newest=$(ls "$dir/checkpoints/" | grep '^checkpoint_.*\.h5$' | sort | tail -1)
  expect 0 "results in" -- "$exe" resume "$dir" --threads 1 --end-time $end
  grep -q "resumed from .*$newest" "$dir/log.txt" || { echo "FAIL: crash in $stage: not resumed from $newest"; fail=1; }
  grep -q "skipping damaged" "$work/err" && { echo "FAIL: crash in $stage: a damaged checkpoint"; fail=1; }
  ls "$dir/checkpoints/"*.tmp > /dev/null 2>&1 && { echo "FAIL: crash in $stage: the temporary file left"; fail=1; }
  same_series "$dir"
done

# A changed case is refused with status 2, naming the checkpoint.
cp -r "$work/ref" "$work/changed"
sed -i 's/^sound_speed_coefficient = .*/sound_speed_coefficient = 20.0/' "$work/changed/case.toml"
expect 2 "case.toml: the case is no longer the one of checkpoint .*checkpoint_[0-9]+\.h5" -- \
  "$exe" resume "$work/changed" --threads 1
one_line

# A series that cannot be written (a file-size limit, SIGXFSZ ignored so that the write fails with EFBIG):
# status 1 with the file and the cause.
expect 1 "cannot write .*series/diagnostics.csv: File too large" -- bash -c 'trap "" XFSZ; ulimit -f 8; exec "$@"' - \
  "$exe" run "$src/cases/dam_break.toml" -o "$work/fsize" --threads 1 --max-steps 2000 --set resolution.dx=0.02 \
  --set output.snapshot_interval=0 --set output.series_interval=1e-4 --set checkpoint.interval=0
tail -1 "$work/err" | grep -q "^wavesph: error: " || { echo "FAIL: series error: not the last line"; fail=1; }
grep -q "error: cannot write .*diagnostics.csv" "$work/fsize/log.txt" || { echo "FAIL: series error not logged"; fail=1; }

exit $fail
