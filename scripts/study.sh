#!/usr/bin/env bash
# The reference study (DESIGN.md §4): the cases of cases/breakwater/ (all 14 by default) one after
# the other, then `wavesph analyze` on them all: each run's report/ and, for several cases, the sweep report
# (the force maxima against depth and against wave height, beside the formulas) in OUT/sweep_report/.
#
# Nothing is lost to an interruption: call it again with the same arguments and it goes on where it
# stopped.
# - A case whose run reached the end asked for (--end-time, else its time.end) is skipped:
#   OUT/caseNN/study_done holds the simulated time its run reached.
# - A case with checkpoints that has not (killed, stopped, or run to an earlier --end-time) is resumed from
#   its newest checkpoint (`wavesph resume`: the same bits as a run without the interruption). It keeps the
#   case.toml it started with: --set applies only to the cases this call starts.
# - The others are started.
# SIGINT, SIGTERM or SIGHUP (Ctrl-C, a batch system's stop, a closed terminal) stop the running case once,
# after a checkpoint, and the script with exit status 4. Only one study.sh works in OUT at a time
# (OUT/.lock, held by the running case too: after a kill -9 of the script its case runs on to its end).
# A checkpoint resumes only with the build that wrote it: for a study that spans changes to the code,
# point WAVESPH at a copy of the binary. (A case caught by a rebuild goes on with
# `wavesph resume --any-build OUT/caseNN`, no longer the same bits as an uninterrupted run.)
#
#
# On a Slurm cluster (--slurm) the cases run side by side, one task of a job array each (--cpus processors
# per task, --time per run of a task), and the analysis as a job that waits for them all. A task stopped at
# its time limit checkpoints (Slurm's SIGUSR1 --signal-time s before the limit) and requeues itself; it goes
# on from that checkpoint until its case reaches the end. --dry-run prints the job scripts instead.
# scripts/study_slurm.sh says more.
#
# Usage: scripts/study.sh [OUT] [--cases 1,8,14] [--threads N] [--end-time T] [--from T] [--set key=value]…
#                         [--no-plots]
#        scripts/study.sh [OUT] --slurm [--cpus N] [--time LIMIT] [--signal-time S] [--partition P]
#                         [--account A] [--dry-run] [--cases …] [--end-time T] [--from T] [--set …] [--no-plots]
#        scripts/study.sh [OUT] --status
#   OUT            the study's directory (default runs/study in the repository)
#   --cases        the case numbers, 1 to 14 (default all)
#   --threads      OpenMP threads of each case (default: wavesph's, all the processors)
#   --end-time     run each case to T [s] instead of its time.end (40 s)
#   --from         the analysis's statistics from T [s] (default 10 s, as the study)
#   --no-plots     the reports without their PNG plots
#   --slurm        submit the study to Slurm (sbatch) instead of running it here
#   --cpus         processors per case on Slurm, its threads (default 2)
#   --time         the time limit of each run of a task, as sbatch --time (default 24:00:00); a case that
#                  needs longer is requeued and resumed as often as it takes
#   --signal-time  seconds before the time limit at which the case is told to checkpoint (default 120)
#   --partition, --account   as sbatch's
#   --dry-run      with --slurm: print the job scripts and the commands that would submit them
#   --status       each case's simulated time, state, steps/s and Slurm job; a failed run's error
# WAVESPH=path/to/wavesph uses that binary instead of building build/release/wavesph.
# Exit status: 2 for bad arguments or a study already running in OUT; that of the first case that did not
# finish (4: stopped after a checkpoint, call again to go on); else that of `wavesph analyze`; with --slurm,
# 0 once the jobs are submitted; with --status, 0 (2 where OUT holds no study).
set -uo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
usage() { sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }
bad() { echo "study.sh: $*" >&2; exit 2; }
out=$repo/runs/study
cases=$(seq 1 14)
threads=() end=() from=() sets=() plots=()
mode=local task=0 slurm_dry_run=0
slurm_cpus=2 slurm_time=24:00:00 slurm_signal=120 slurm_partition="" slurm_account=""
if [[ $# -gt 0 && $1 != -* ]]; then out=$1; shift; fi
while [[ $# -gt 0 ]]; do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --no-plots) plots=(--no-plots); shift; continue ;;
    --slurm) mode=slurm; shift; continue ;;
    --status) mode=status; shift; continue ;;
    --dry-run) slurm_dry_run=1; shift; continue ;;
    --task) task=1; shift; continue ;;  # one case of a study on Slurm (the job array's tasks): no analysis
    --cases|--threads|--end-time|--from|--set|--cpus|--time|--signal-time|--partition|--account) ;;
    *) bad "unknown argument '$1' (see --help)" ;;
  esac
  [[ $# -ge 2 ]] || bad "$1 needs a value (see --help)"
  case $1 in
    --cases) cases=${2//,/ } ;;
    --threads) threads=(--threads "$2") ;;
    --end-time) end=(--end-time "$2") ;;
    --from) from=(--from "$2") ;;
    --set) sets+=(--set "$2") ;;
    --cpus) slurm_cpus=$2 ;;
    --time) slurm_time=$2 ;;
    --signal-time) slurm_signal=$2 ;;
    --partition) slurm_partition=$2 ;;
    --account) slurm_account=$2 ;;
  esac
  shift 2
done
((slurm_dry_run)) && [[ $mode != slurm ]] && bad "--dry-run goes with --slurm"
if [[ $mode == slurm ]]; then
  ((task)) && bad "--task and --slurm do not go together"
  [[ ${#threads[@]} -eq 0 ]] || bad "--threads: on Slurm each case has --cpus threads"
  [[ $slurm_cpus =~ ^[1-9][0-9]*$ ]] || bad "--cpus: '$slurm_cpus' is not a processor count ≥ 1"
  . "$repo/scripts/study_slurm.sh"
  limit=$(slurm_seconds "$slurm_time") ||
    bad "--time: '$slurm_time' is not a Slurm time limit (minutes, [hours:]minutes:seconds, days-hours[:minutes[:seconds]])"
  [[ $slurm_signal =~ ^[0-9]+$ ]] && ((slurm_signal <= 65535)) ||
    bad "--signal-time: '$slurm_signal' is not a count of seconds in [0, 65535]"
  ((slurm_signal < limit)) || bad "--signal-time: $slurm_signal s is not within the time limit (--time $slurm_time: $limit s)"
  for v in "$slurm_partition" "$slurm_account"; do
    [[ $v =~ ^[A-Za-z0-9_.,-]*$ ]] || bad "--partition/--account: '$v' is not a Slurm name"
  done
fi
set -f  # no globbing of the case list
[[ -n ${cases// /} ]] || bad "--cases: no case given"
declare -A seen=()
for n in $cases; do
  [[ $n =~ ^0*([1-9]|1[0-4])$ ]] || bad "--cases: '$n' is not a case number from 1 to 14"
  [[ -z ${seen[$((10#$n))]:-} ]] || bad "--cases: case $n given twice"
  seen[$((10#$n))]=1
done
number='^([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'
if [[ ${#end[@]} -gt 0 ]] && ! [[ ${end[1]} =~ $number ]] || ! awk -v t="${end[1]:-1}" 'BEGIN { exit !(t > 0) }'; then
  bad "--end-time: '${end[1]}' is not a time > 0 [s]"
fi
[[ ${#from[@]} -eq 0 || ${from[1]} =~ $number ]] || bad "--from: '${from[1]}' is not a time ≥ 0 [s]"

out=$(realpath -m -- "$out")
# The case's end: --end-time, else time.end of the run directory's case.toml.
end_of() {
  if [[ ${#end[@]} -gt 0 ]]; then echo "${end[1]}"; return; fi
  awk '/^\[/ { s = $0 } s == "[time]" && $1 == "end" { print $3 }' "$1/case.toml"
}
# The simulated time the run reached: the last row of its diagnostics.
reached_of() { tail -n 1 "$1/series/diagnostics.csv" | cut -d, -f1; }
# The id of the study's Slurm job KEY (array, analysis) from OUT/slurm/jobs; empty if none was submitted.
study_job() { awk -v k="$1" '$1 == k { print $2 }' "$out/slurm/jobs" 2>/dev/null; }
if [[ $mode == status ]]; then
  . "$repo/scripts/study_status.sh"
  study_status
  exit 0
fi

# OUT/.lock: held exclusively by a study on this machine, shared by the tasks of a study on Slurm (so that
# neither runs beside the other); OUT/.caseNN.lock: held by whatever runs case NN, and by the case itself.
((slurm_dry_run)) || mkdir -p "$out" || exit 1
if ((task)); then
  [[ $(wc -w <<< "$cases") -eq 1 ]] || bad "--task: one case"
  exec 9>"$out/.lock" && flock -s -n 9 || bad "a study.sh works in $out on this machine"
elif [[ $mode == local ]]; then
  exec 9>"$out/.lock" || bad "cannot open $out/.lock"
  flock -n 9 || bad "another study.sh, or a case it started, is working in $out"
fi
if [[ -n ${WAVESPH:-} ]]; then
  exe=$(command -v -- "$WAVESPH") && exe=$(realpath -- "$exe") || bad "WAVESPH=$WAVESPH: no such program"
else
  exe=$repo/build/release/wavesph
  ((slurm_dry_run)) || [[ $mode == slurm && -x $out/slurm/wavesph ]] || "$repo/scripts/build.sh" release wavesph >/dev/null || exit 1
fi
cd "$repo"
if [[ $mode == slurm ]]; then
  slurm_submit
  exit 0
fi

# A stop (SIGINT, SIGTERM, SIGHUP) is passed on once, as SIGTERM, to the running case, which checkpoints and
# exits 4 (SIGINT could be ignored by a command started in the background before its handler is set);
# between cases and during the analysis it stops the script before its next step.
child=0 stopped=0
trap 'stopped=1; ((child)) && kill -TERM "$child" 2>/dev/null' INT TERM HUP
stop_if_asked() { ((stopped)) && { echo "study: stopped; call study.sh again to go on" >&2; exit 4; }; }
run_case() {  # the command, in its own session: a terminal's Ctrl-C reaches it only through the trap
  setsid "$@" &
  child=$!
  ((stopped)) && kill -TERM "$child" 2>/dev/null
  local status
  while wait "$child"; status=$?; ((status > 128)) && kill -0 "$child" 2>/dev/null; do :; done  # a trap ends a wait early
  child=0
  return "$status"
}

dirs=()
for n in $cases; do
  nn=$(printf "%02d" "$((10#$n))")
  dir=$out/case$nn
  dirs+=("$dir")
  stop_if_asked
  exec 8>"$out/.case$nn.lock" && flock -w 10 8 || bad "case $nn runs already (another task of the study?)"
  goal=$(end_of "$dir" 2>/dev/null)
  if [[ -f $dir/study_done && -n $goal ]] &&
     awk -v a="$(cat "$dir/study_done")" -v b="$goal" 'BEGIN { exit !(a != "" && a + 1e-9 >= b + 0) }'; then
    echo "study: case $nn done already (to t = $(cat "$dir/study_done") s): $dir"
    continue
  fi
  rm -f "$dir/study_done"
  if compgen -G "$dir/checkpoints/checkpoint_*.h5" >/dev/null; then
    echo "study: case $nn resumed: $dir"
    run_case "$exe" resume "$dir" "${threads[@]}" "${end[@]}"
  else
    echo "study: case $nn started: $dir"
    run_case "$exe" run "cases/breakwater/case$nn.toml" -o "$dir" --overwrite "${threads[@]}" "${end[@]}" "${sets[@]}"
  fi
  status=$?
  if [[ $status -ne 0 ]]; then
    if [[ $status -eq 4 ]]; then
      echo "study: case $nn did not finish (exit status 4, stopped after a checkpoint); call study.sh again to go on" >&2
    else
      echo "study: case $nn did not finish (exit status $status: see $dir/log.txt)" >&2
    fi
    exit "$status"
  fi
  reached_of "$dir" > "$dir/study_done"
  exec 8>&-
done
((task)) && exit 0
stop_if_asked
sweep=()
[[ ${#dirs[@]} -gt 1 ]] && sweep=(-o "$out/sweep_report")
"$exe" analyze "${dirs[@]}" "${sweep[@]}" "${from[@]}" "${plots[@]}"
