#!/usr/bin/env bash
# The wave flume's long validation runs, outside CI (the CI-sized versions are in
# tests/regression/test_flume.cpp):
#  1. generation and decay: cases/flume.toml (12 particles per wave height, wall 8.5 m away) to 12 s;
#  2. absorption over 40 s, on and off: the flume shortened to 1.5 L (the wall's reflection comes back in
#     phase if the paddle does not absorb it), gauge WALL L/2 in front of the wall.
# Figures by scripts/flume_figures.py, plots by scripts/plot_run.py, into OUT/<run>/.
# Usage: scripts/flume_validation.sh [OUT=runs/flume_validation] [DX_ABSORPTION=0.0125]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/flume_validation}
dx_abs=${2:-0.0125}
scripts/build.sh >/dev/null
exe=build/release/wavesph
py=/usr/bin/python3
L=2.0232
wall=$($py -c "print(1.5 * $L)")
$exe run cases/flume.toml -o "$out/generation" --overwrite --end-time 12 --set output.snapshot_interval=1
for abs in true false; do
  $exe run cases/flume.toml -o "$out/absorption_$abs" --overwrite --set resolution.dx="$dx_abs" \
    --set "geometry.wall[0].points=[[-0.3, 0.6], [-0.3, 0.0], [$wall, 0.0], [$wall, 0.6]]" \
    --set "gauge[0].x=$($py -c "print(0.5 * $L)")" --set "gauge[1].x=$($py -c "print(0.75 * $L)")" \
    --set "gauge[2].x=$L" --set "gauge[3].x=$($py -c "print($wall - 0.5 * $L)")" \
    --set wavemaker.absorption=$abs --set time.end=40 --set output.snapshot_interval=5
done
for run in generation absorption_true absorption_false; do
  $py scripts/flume_figures.py "$out/$run"
  $py scripts/plot_run.py "$out/$run" >/dev/null
done
