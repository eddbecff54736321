# The study's state at a glance, sourced by scripts/study.sh (--status): one line per case with the simulated
# time reached against its end, the state of its run, its rate, and on a cluster the state of its Slurm job;
# a failed run's error line beneath it.

# The case numbers of the study: those of the Slurm job array, else the case directories in OUT.
status_cases() {
  if [[ -f $out/slurm/cases.sbatch ]]; then
    sed -n 's/^cases=(\(.*\))$/\1/p' "$out/slurm/cases.sbatch"
  else
    local d  # compgen: study.sh turns globbing off
    for d in $(compgen -G "$out/case[0-9][0-9]"); do [[ -d $d ]] && echo "${d##*/case}"; done
  fi
}

# The Slurm state of array task I ("PENDING (BeginTime)", "RUNNING", …), or "ended" where it is not in the
# queue.
slurm_state_of() {
  local array=$1 index=$2 line
  [[ -n $array ]] && command -v squeue >/dev/null || { echo "ended"; return; }
  line=$(squeue -h -r -j "$array" -o "%K|%T|%r" 2>/dev/null | awk -F'|' -v i="$index" '$1 == i { print $2, "(" $3 ")" }')
  echo "${line:-ended}" | sed 's/ (None)$//'
}

study_status() {
  [[ -d $out ]] || bad "--status: no study in $out"
  local array analysis
  array=$(study_job array) analysis=$(study_job analysis)
  # The study's end: --end-time given here, else the one the job array runs to, else each case's time.end.
  if [[ ${#end[@]} -eq 0 && -f $out/slurm/cases.sbatch ]]; then
    local t
    t=$(grep -oE -- '--end-time [^ ]+' "$out/slurm/cases.sbatch" | head -n 1 | cut -d' ' -f2)
    [[ -n $t ]] && end=(--end-time "$t")
  fi
  local nns
  nns=($(status_cases))
  [[ ${#nns[@]} -gt 0 ]] || bad "--status: no case in $out"
  echo "study $out: ${#nns[@]} cases${array:+, Slurm job array $array}"
  printf '%-5s %-17s %-28s %-9s %s\n' case "reached / end" state steps/s "${array:+Slurm}"
  local i=0 nn dir reached goal state rate restarts failure slurm done_at
  for nn in "${nns[@]}"; do
    dir=$out/case$nn
    reached="-" goal="-" state="not started" rate="-" failure=""
    if [[ -f $dir/series/diagnostics.csv ]]; then
      reached=$(reached_of "$dir")
      [[ $reached =~ ^[0-9.eE+-]+$ ]] || reached=0
      reached=$(printf '%.4g' "$reached")
    fi
    [[ -f $dir/case.toml ]] && goal=$(end_of "$dir")
    # A case run to an earlier --end-time than the one asked for here is not done; without --end-time its
    # end is the one it was run to (study_done holds it).
    done_at=""
    [[ -f $dir/study_done ]] && done_at=$(cat "$dir/study_done")
    [[ -n $done_at && ${#end[@]} -eq 0 ]] && goal=$done_at
    if [[ -f $dir/log.txt ]]; then
      rate=$(grep -oE '[0-9]+ steps/s' "$dir/log.txt" | tail -n 1 | cut -d' ' -f1)
      rate=${rate:--}
      failure=$(grep -E '^(error|wavesph: )' "$dir/log.txt" | tail -n 1)
    fi
    if [[ -n $done_at ]] && awk -v a="$done_at" -v b="$goal" 'BEGIN { exit !(a + 0 >= b + 0) }'; then
      state="done"; failure=""
    elif [[ -f $out/.case$nn.lock ]] && ! flock -n "$out/.case$nn.lock" true 2>/dev/null; then
      state="running"; failure=""
    elif [[ -n $failure ]]; then state="failed"
    elif compgen -G "$dir/checkpoints/checkpoint_*.h5" >/dev/null; then state="stopped after a checkpoint"
    elif [[ -d $dir ]]; then state="started, no checkpoint"
    fi
    slurm=""
    if [[ -n $array ]]; then
      slurm=$(slurm_state_of "$array" "$i")
      restarts=$(grep -c "^task $i: case $nn started" "$out/slurm/task_$i.out" 2>/dev/null)
      ((restarts > 1)) && slurm+=", run $restarts times"
    fi
    printf '%-5s %-17s %-28s %-9s %s\n' "$nn" "$reached / $goal s" "$state" "$rate" "$slurm"
    [[ -n $failure ]] && echo "      $failure"
    i=$((i + 1))
  done
  if [[ -n $analysis ]]; then
    local a
    a=$(command -v squeue >/dev/null && squeue -h -j "$analysis" -o "%T (%r)" 2>/dev/null | sed 's/ (None)$//')
    if [[ -n $a ]]; then echo "analysis: Slurm job $analysis $a"
    elif [[ -f $out/slurm/analyze.out ]]; then echo "analysis: $(tail -n 1 "$out/slurm/analyze.out")"
    else echo "analysis: Slurm job $analysis not in the queue and not started (cancelled?)"; fi
  fi
}
