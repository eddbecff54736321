#!/usr/bin/env bash
# The dam break's validation runs, outside CI (the CI-sized checks are in
# tests/regression/test_dam_break.cpp): cases/dam_break.toml at a/20 (the CI resolution), a/40 (the shipped
# one) and a/80, to T = 3.4, then the error tables of scripts/dam_break_figures.py (notes/dam_break.md) and
# the plots of scripts/plot_run.py into OUT/<run>/plots/. About 7 min on 2 cores, most of it the a/80 run.
# Usage: scripts/dam_break_validation.sh [OUT=runs/dam_break_validation] [THREADS=2] [END=0.1835 s]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/dam_break_validation}
threads=${2:-2}
end=${3:-0.1835}
scripts/build.sh >/dev/null
exe=build/release/wavesph
py=/usr/bin/python3
a=0.05715
runs=()
for n in 20 40 80; do
  dx=$($py -c "print($a / $n)")
  $exe run cases/dam_break.toml -o "$out/a$n" --overwrite --threads "$threads" --set resolution.dx="$dx" \
    --set output.snapshot_interval=0.002 --set output.series_interval=0.001 --set time.end="$end"
  $py scripts/plot_run.py "$out/a$n" >/dev/null
  runs+=("$out/a$n")
done
$py scripts/dam_break_figures.py "${runs[@]}"
