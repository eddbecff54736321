#!/usr/bin/env bash
# The reference study (DESIGN.md §4, issue 4): the cases of cases/breakwater/ (all 14 by default) one after
# the other, then `wavesph analyze` on them all: each run's report/ and, for several cases, the sweep report
# (the force maxima against depth and against wave height, beside the formulas) in OUT/sweep_report/.
#
# Nothing is lost to an interruption: call it again with the same arguments and it goes on where it
# stopped.
# - A case whose run finished is skipped: OUT/caseNN/study_done holds the end time it reached (the
#   --end-time asked for, or time.end, which no shorter --end-time undoes).
# - A case with checkpoints and no study_done (killed, stopped with Ctrl-C or OUT/caseNN/stop, or run to
#   an earlier --end-time) is resumed from its newest checkpoint (`wavesph resume`: the same bits as a run
#   without the interruption). It keeps the case.toml it started with: --set applies to started cases only.
# - The others are started.
#
# Usage: scripts/study.sh [OUT] [--cases 1,8,14] [--threads N] [--end-time T] [--from T] [--set key=value]…
#                         [--no-plots]
#   OUT         the study's directory (default runs/study in the repository)
#   --cases     the case numbers (default 1 to 14)
#   --end-time  run each case to T [s] instead of its time.end (40 s)
#   --from      the analysis's statistics from T [s] (default 10 s, as the study)
#   --no-plots  the reports without their PNG plots
# WAVESPH=path/to/wavesph uses that binary instead of building build/release/wavesph.
# Exit status: that of the first case that did not finish (4: stopped after a checkpoint; call again to go
# on), else that of `wavesph analyze`.
set -uo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
out=$repo/runs/study
cases=$(seq 1 14)
threads=() end=() from=() sets=() plots=()
if [[ $# -gt 0 && $1 != --* ]]; then out=$1; shift; fi
while [[ $# -gt 0 ]]; do
  case $1 in
    --cases) cases=${2//,/ }; shift 2 ;;
    --threads) threads=(--threads "$2"); shift 2 ;;
    --end-time) end=(--end-time "$2"); shift 2 ;;
    --from) from=(--from "$2"); shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --no-plots) plots=(--no-plots); shift ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "study.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
out=$(realpath -m -- "$out")
if [[ -n ${WAVESPH:-} ]]; then
  exe=$(realpath -- "$WAVESPH")
else
  exe=$repo/build/release/wavesph
  "$repo/scripts/build.sh" release >/dev/null || exit 1
fi
cd "$repo"
reached=${end[1]:-time.end}  # what study_done records
dirs=()
for n in $cases; do
  nn=$(printf "%02d" "$((10#$n))")
  dir=$out/case$nn
  dirs+=("$dir")
  done_to=$(cat "$dir/study_done" 2>/dev/null)
  if [[ -n $done_to && ($done_to == "$reached" || $done_to == time.end) ]]; then
    echo "study: case $nn done already (to $done_to): $dir"
    continue
  fi
  if compgen -G "$dir/checkpoints/checkpoint_*.h5" >/dev/null; then
    echo "study: case $nn resumed: $dir"
    "$exe" resume "$dir" "${threads[@]}" "${end[@]}"
  else
    echo "study: case $nn started: $dir"
    "$exe" run "cases/breakwater/case$nn.toml" -o "$dir" --overwrite "${threads[@]}" "${end[@]}" "${sets[@]}"
  fi
  status=$?
  if [[ $status -ne 0 ]]; then
    echo "study: case $nn did not finish (exit status $status); call study.sh again to go on" >&2
    exit "$status"
  fi
  rm -f "$dir/study_done" && echo "$reached" > "$dir/study_done"
done
sweep=()
[[ ${#dirs[@]} -gt 1 ]] && sweep=(-o "$out/sweep_report")
"$exe" analyze "${dirs[@]}" "${sweep[@]}" "${from[@]}" "${plots[@]}"
