# The study on a Slurm cluster, sourced by scripts/study.sh (--slurm): one job array with a task per case and
# an analysis job that depends on it (sbatch(1): --array, --signal, --requeue, --dependency).
#
# Each array task runs `study.sh OUT --task --cases NN`: its case, or the resumption of its newest checkpoint.
# Slurm sends SIGUSR1 to the batch script --signal-time seconds before the task's time limit (B:USR1@S; B:
# since the case runs in the batch script, not as a job step); the script passes it on as SIGTERM to the
# case, which checkpoints and stops (status 4), and the task requeues itself (`scontrol requeue`), to go on
# from that checkpoint when it runs again, until the case reaches its end. A SIGTERM (scancel, a preemption)
# is passed on once and ends the task: the case stops after a checkpoint, and a task requeued by Slurm
# itself (node failure, preemption with --requeue) goes on from there the same way. The analysis
# job (`study.sh OUT`: every case done already, then `wavesph analyze` and the sweep report) runs once every
# task has ended with status 0 (afterok), and is cancelled if one fails (--kill-on-invalid-dep).
#
# The binary is copied into OUT/slurm/ before the jobs are submitted: a checkpoint resumes only with the
# build that wrote it, and the repository's build may change while the study runs.

# A Slurm time limit (minutes, minutes:seconds, hours:minutes:seconds, days-hours, days-hours:minutes,
# days-hours:minutes:seconds) in seconds; fails on anything else.
slurm_seconds() {
  local t=$1 d=0 a b c
  [[ $t =~ ^[0-9]+(-[0-9]+(:[0-9]+){0,2}|(:[0-9]+){0,2})$ ]] || return 1
  if [[ $t == *-* ]]; then
    d=${t%%-*} t=${t#*-}
    IFS=: read -r a b c <<< "$t"
    echo $(( ((10#$d * 24 + 10#$a) * 60 + 10#${b:-0}) * 60 + 10#${c:-0} ))
  else
    IFS=: read -r a b c <<< "$t"
    if [[ -z $b ]]; then echo $(( 10#$a * 60 ))
    elif [[ -z $c ]]; then echo $(( 10#$a * 60 + 10#$b ))
    else echo $(( (10#$a * 60 + 10#$b) * 60 + 10#$c )); fi
  fi
}

# The words as one line that a shell reads back to the same words (quoted only where they need it).
quoted() {
  local out="" w
  for w in "$@"; do
    if [[ $w =~ ^[A-Za-z0-9_./=:,+@%-]+$ ]]; then out+=" $w"; else out+=" $(printf '%q' "$w")"; fi
  done
  echo "${out# }"
}

# The #SBATCH lines every job of the study shares, each with its newline (empty if none).
common=""
[[ -n $slurm_partition ]] && common+="#SBATCH --partition=$slurm_partition"$'\n'
[[ -n $slurm_account ]] && common+="#SBATCH --account=$slurm_account"$'\n'

# OUT/slurm/cases.sbatch: the job array, task i for the i-th case of the list.
write_cases_job() {
  local nns=("$@")
  cat <<EOF
#!/bin/bash
#SBATCH --job-name=wavesph-study
#SBATCH --array=0-$(( ${#nns[@]} - 1 ))
#SBATCH --cpus-per-task=$slurm_cpus
#SBATCH --time=$slurm_time
#SBATCH --signal=B:USR1@$slurm_signal
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=$out/slurm/task_%a.out
${common}# The cases of the wavesph study in $out, one per array task (written by scripts/study.sh --slurm).
# A task runs its case or resumes it from its newest checkpoint. Slurm sends SIGUSR1 to this script
# $slurm_signal s before the time limit: the case checkpoints and stops, and the task requeues itself. A
# SIGTERM (scancel) stops the case after a checkpoint and ends the task.
cases=(${nns[*]})
case=\${cases[\$SLURM_ARRAY_TASK_ID]}
echo "task \$SLURM_ARRAY_TASK_ID: case \$case started \$(date -Is) on \$(hostname), restart \${SLURM_RESTART_COUNT:-0}"
export WAVESPH=$(quoted "$out/slurm/wavesph")
$(quoted "$repo/scripts/study.sh" "$out") --task --cases "\$case" --threads "\${SLURM_CPUS_PER_TASK:-1}" $(quoted "${end[@]}" "${sets[@]}") &
child=\$! limit=0 passed=0
pass_on() { ((passed)) || kill -TERM "\$child" 2>/dev/null; passed=1; }  # once: a second would stop it at once
trap 'limit=1; pass_on' USR1
trap 'limit=0; pass_on' TERM
while wait "\$child"; status=\$?; ((status > 128)) && kill -0 "\$child" 2>/dev/null; do :; done
# At the time limit, 4: stopped after a checkpoint; another failure: stopped before the case began.
if ((limit && status != 0)); then
  echo "task \$SLURM_ARRAY_TASK_ID: case \$case stopped at the time limit \$(date -Is); requeued"
  scontrol requeue "\${SLURM_ARRAY_JOB_ID}_\${SLURM_ARRAY_TASK_ID}" && exit 0
  echo "task \$SLURM_ARRAY_TASK_ID: scontrol requeue failed: submit the study again to go on" >&2
fi
exit \$status
EOF
}

# OUT/slurm/analyze.sbatch: the analysis once every case is done.
write_analysis_job() {
  local list
  list=$(IFS=,; echo "$*")
  local study_args=("$out" --cases "$list" "${end[@]}" "${from[@]}" "${plots[@]}")
  cat <<EOF
#!/bin/bash
#SBATCH --job-name=wavesph-study-analyze
#SBATCH --cpus-per-task=1
#SBATCH --time=1:00:00
#SBATCH --output=$out/slurm/analyze.out
${common}# The analysis of the wavesph study in $out, after every case of cases.sbatch (written by
# scripts/study.sh --slurm; submitted with --dependency=afterok on the array).
echo "analysis started \$(date -Is) on \$(hostname)"
export WAVESPH=$(quoted "$out/slurm/wavesph")
exec $(quoted "$repo/scripts/study.sh" "${study_args[@]}")
EOF
}

# Writes both jobs and submits them (or, with --dry-run, prints them and the commands that would submit them).
slurm_submit() {
  local nns=() n
  for n in $cases; do nns+=("$(printf "%02d" "$((10#$n))")"); done
  local dir=$out/slurm
  if ((slurm_dry_run)); then
    echo "# $dir/cases.sbatch"
    write_cases_job "${nns[@]}"
    echo
    echo "# $dir/analyze.sbatch"
    write_analysis_job "${nns[@]}"
    echo
    echo "# submitted with (after copying $exe to $dir/wavesph):"
    echo "#   sbatch --parsable $dir/cases.sbatch"
    echo "#   sbatch --parsable --dependency=afterok:<the array's job id> --kill-on-invalid-dep=yes $dir/analyze.sbatch"
    return 0
  fi
  command -v sbatch >/dev/null || bad "--slurm: no sbatch on this machine (or use --dry-run)"
  local array
  array=$(study_job array)
  [[ -n $array && -n $(squeue -h -j "$array" -o %i 2>/dev/null) ]] &&
    bad "--slurm: the study's jobs ($array) are in the queue still; scancel them first, or see --status"
  mkdir -p "$dir" || exit 1
  if [[ -x $dir/wavesph ]]; then  # the cases' checkpoints resume only with the binary that wrote them
    echo "study: the study's own binary $dir/wavesph again (remove it to run a new build)"
  else
    cp -- "$exe" "$dir/wavesph.new" && mv -- "$dir/wavesph.new" "$dir/wavesph" || bad "cannot copy $exe to $dir"
  fi
  write_cases_job "${nns[@]}" > "$dir/cases.sbatch"
  write_analysis_job "${nns[@]}" > "$dir/analyze.sbatch"
  local analysis
  array=$(sbatch --parsable "$dir/cases.sbatch") || { echo "study: sbatch refused $dir/cases.sbatch" >&2; exit 1; }
  array=${array%%;*}
  analysis=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes "$dir/analyze.sbatch") ||
    { scancel "$array"; echo "study: sbatch refused $dir/analyze.sbatch (the array $array cancelled)" >&2; exit 1; }
  analysis=${analysis%%;*}
  printf 'array %s\nanalysis %s\nsubmitted %s\n' "$array" "$analysis" "$(date -Is)" > "$dir/jobs"
  echo "study: ${#nns[@]} cases submitted as job array $array, the analysis as job $analysis (afterok)"
  echo "study: see the progress with: scripts/study.sh $out --status"
}
