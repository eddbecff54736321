#!/usr/bin/env bash
# A full disk (a 1.5 MB tmpfs, in a private mount namespace of `unshare`) stops the run with the cause and
# status 1, no temporary file left and the previous checkpoint valid, and the run resumes once there is
# room. Exit status 77 (ctest: skipped, with the reason) where a mount namespace is not allowed here.
# The coarse breakwater demo, one thread.
# Usage: test_full_disk.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
case_file="$src/cases/breakwater/demo.toml"
sets=(--set resolution.dx=0.03 --set checkpoint.interval=0.005 --set output.snapshot_interval=0.05)
if ! unshare -rm true 2> /dev/null; then
  echo "SKIPPED: unshare cannot make a mount namespace here: the full-disk behaviour is NOT tested" >&2
  exit 77
fi
mkdir -p "$work/full"
unshare -rm bash -c '
  set -u
  exe=$1 case_file=$2 m=$3; shift 3
  mount -t tmpfs -o size=1500k tmpfs "$m" || exit 77
  head -c 900k /dev/zero > "$m/filler"
  "$exe" run "$case_file" -o "$m/run" --threads 1 --max-steps 400 "$@" --set checkpoint.interval=0.02 \
    > "$m/../full.out" 2> "$m/../full.err"
  echo "run $?" > "$m/../full.status"
  ls "$m/run/checkpoints" > "$m/../full.before"
  rm "$m/filler"
  "$exe" resume "$m/run" --threads 1 --max-steps 100 >> "$m/../full.out" 2>> "$m/../full.err"
  echo "resume $?" >> "$m/../full.status"
' - "$exe" "$case_file" "$work/full" "${sets[@]}"
if [[ $? -eq 77 ]]; then
  echo "SKIPPED: a tmpfs cannot be mounted in the namespace here: the full-disk behaviour is NOT tested" >&2
  exit 77
fi
grep -q "^run 1$" "$work/full.status" || { echo "FAIL: full disk: $(head -1 "$work/full.status"), expected status 1"; fail=1; }
grep -qE "cannot write .*No space left on device" "$work/full.err" || { echo "FAIL: full disk: no cause"; cat "$work/full.err"; fail=1; }
grep -q "\.tmp" "$work/full.before" && { echo "FAIL: full disk: a temporary file left"; fail=1; }
grep -q "^resume 0$" "$work/full.status" || { echo "FAIL: full disk: no resume once there is room"; cat "$work/full.err"; fail=1; }
grep -q "skipping damaged" "$work/full.err" && { echo "FAIL: full disk: a damaged checkpoint"; fail=1; }
exit $fail
