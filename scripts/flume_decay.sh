#!/usr/bin/env bash
# The empty-flume experiment (cases/flume_empty.toml: case 8's wave without the structure): one run per wall
# type named, then H_I/H at each gauge pair along the flume and the height lost per wavelength, side by
# side (scripts/flume_decay.py), with a plot. A run directory that already holds a finished run is reused.
# Usage: scripts/flume_decay.sh [DX=0.0125] [WALL_TYPE…=repulsive]   (wall types: cases/README.md)
#   e.g. scripts/flume_decay.sh 0.0125 repulsive dummy_free_slip
# Runs go to runs/flume_empty/<type>_dx<DX>/; extra run options in WAVESPH_RUN_OPTIONS (e.g. "--threads 1").
set -euo pipefail
cd "$(dirname "$0")/.."
dx=${1:-0.0125}
if [ $# -gt 0 ]; then shift; fi
types=("$@")
if [ ${#types[@]} -eq 0 ]; then types=(repulsive); fi
scripts/build.sh release wavesph >/dev/null
runs=()
for t in "${types[@]}"; do
  dir=runs/flume_empty/${t}_dx$dx
  if ! grep -q '^done:' "$dir/log.txt" 2>/dev/null; then
    # shellcheck disable=SC2086
    build/release/wavesph run cases/flume_empty.toml -o "$dir" --overwrite --set resolution.dx="$dx" \
      --set "geometry.wall[0].type=\"$t\"" --set "geometry.wall[1].type=\"$t\"" ${WAVESPH_RUN_OPTIONS:-}
  fi
  runs+=("$dir")
done
/usr/bin/python3 scripts/flume_decay.py "${runs[@]}" --plot "runs/flume_empty/decay_dx$dx.png"
