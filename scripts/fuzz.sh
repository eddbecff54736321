#!/usr/bin/env bash
# Fuzzes the readers of user input with libFuzzer (tests/fuzz/; clang, AddressSanitizer + UBSan): the case
# file, --set, the checkpoint reader and analyze's series reader, each for SECONDS (default 600).
# Usage: scripts/fuzz.sh [SECONDS [TARGET…]]     TARGET: case_file set checkpoint series (default: all)
# The corpus grows in build/fuzz/corpus/TARGET (seeded from the shipped cases and a short breakwater run);
# a crash, hang, leak or sanitizer report leaves its input in build/fuzz/findings/ and makes the script
# exit 1; once fixed, the input goes into tests/fuzz/regressions/ (every round starts from them). Each
# target's time, executions, corpus and findings are summed up at the end (build/fuzz/summary.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(case_file set checkpoint series)
scripts/setup.sh
if ! command -v clang++ > /dev/null; then
  echo "fuzz: installing clang (libFuzzer)"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get install -y -qq clang libomp-dev > /dev/null
fi
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$(nproc)" > build/fuzz/build.log 2>&1 || { tail -30 build/fuzz/build.log; exit 1; }
fz=build/fuzz
mkdir -p "$fz/corpus" "$fz/findings" "$fz/seeds"

# A short breakwater run by this build: its series and checkpoints seed the series and checkpoint corpora
# (a checkpoint of another build is refused before its contents are read).
run=$fz/seeds/run
if [ ! -f "$run/series/caisson_force.csv" ] || [ "$fz/wavesph" -nt "$run/case.toml" ]; then
  rm -rf "$run"
  OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=0 "$fz/wavesph" run cases/breakwater/case08.toml --output "$run" \
    --set resolution.dx=0.04 --set checkpoint.interval=1 --end-time 3 > "$fz/seeds/run.log" 2>&1
fi

seed() {  # seed TARGET: the first inputs of its corpus, with the inputs of the findings fixed so far
  local dir=$fz/corpus/$1 i
  mkdir -p "$dir"
  find tests/fuzz/regressions -name "$1-*" -exec cp {} "$dir/" \; 2> /dev/null || true
  case $1 in
    case_file)
      find cases -name '*.toml' -exec cp {} "$dir/" \; ;;
    set)
      printf 'resolution.dx=0.04\n' > "$dir/dx"
      printf 'wavemaker.period=1e-6\n' > "$dir/period"
      printf 'geometry.fluid[0].level=0.5\nresolution.dx=0.05\n' > "$dir/level"
      printf 'time.end=inf\nnumerics.kernel=wendland\n' > "$dir/end" ;;
    checkpoint)
      for f in "$run"/checkpoints/checkpoint_*.h5; do
        { printf '\001'; cat "$f"; } > "$dir/raw_$(basename "$f")"
        { printf '\000'; cat "$f"; } > "$dir/sealed_$(basename "$f")"
      done ;;
    series)
      i=0
      for f in caisson_force gauges diagnostics paddle caisson_pressure; do  # the order of fuzz_series.cpp
        [ -f "$run/series/$f.csv" ] && { printf "\\$(printf '%03o' $i)"; head -c 20000 "$run/series/$f.csv"; } > "$dir/$f"
        i=$((i + 1))
      done ;;
  esac
}

# A dictionary of the case files' keys and section names, for the case and --set harnesses.
dict=$fz/seeds/case.dict
grep -rhoE '^\s*\[+[a-z_.]+\]+|^\s*[a-z_]+\s*=' cases | sed -E 's/^\s*//; s/\s*=$/=/' | sort -u |
  sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$dict"

status=0
: > "$fz/summary.txt"
for t in "${targets[@]}"; do
  seed "$t"
  extra=()
  case $t in case_file|set) extra=(-dict="$dict") ;; esac
  log=$fz/findings/$t.log
  echo "fuzz: $t for $seconds s"
  start=$(date +%s)
  touch "$fz/findings/.start_$t"
  set +e
  WAVESPH_FUZZ_RUN=$root/$run OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1 \
    "$fz/fuzz/fuzz_$t" "$fz/corpus/$t" "${extra[@]}" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
    -max_len=200000 -print_final_stats=1 -artifact_prefix="$fz/findings/$t-" > "$log" 2>&1
  rc=$?
  set -e
  took=$(($(date +%s) - start))
  execs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  corpus=$(find "$fz/corpus/$t" -type f | wc -l)
  findings=$(find "$fz/findings" -name "$t-*" -newer "$fz/findings/.start_$t" | wc -l)  # this round's
  line="$t: $took s, $execs executions, corpus $corpus inputs, exit $rc, $findings finding(s)"
  echo "$line" | tee -a "$fz/summary.txt"
  if [ "$rc" -ne 0 ] || [ "$findings" -gt 0 ]; then
    status=1
    grep -E "ERROR|SUMMARY|==[0-9]+==|uncaught|deadly" "$log" | head -8
  fi
done
exit $status
