#!/usr/bin/env bash
# The empty-flume experiment (cases/flume_empty.toml: case 8's wave without the structure): one run per setting
# named, then H_I/H at each gauge pair along the flume and the height lost per wavelength, side by side
# (scripts/flume_decay.py), with a plot. A run directory that already holds a finished run is reused, a
# stopped one (Ctrl-C, DIR/stop) resumed.
# Usage: scripts/flume_decay.sh [DX=0.0125] [SETTING…=repulsive waves]
#   a SETTING is a numerics preset ("reference", "waves": numerics.preset) or a wall type ("repulsive",
#   "dummy_free_slip", "dummy_no_slip": every wall of that type, the reference numerics otherwise);
#   cases/README.md lists both. e.g. scripts/flume_decay.sh 0.0125 repulsive waves
# Runs go to runs/flume_empty/<setting>_dx<DX>/; extra run options in WAVESPH_RUN_OPTIONS (e.g. "--threads 1").
set -euo pipefail
cd "$(dirname "$0")/.."
dx=${1:-0.0125}
if [ $# -gt 0 ]; then shift; fi
settings=("$@")
if [ ${#settings[@]} -eq 0 ]; then settings=(repulsive waves); fi
scripts/build.sh release wavesph >/dev/null
# A run directory's state: "finished" (its last run reached its end), "stopped" (a signal or DIR/stop ended
# it after a checkpoint, or it was killed after a resumption: resume it) or "none". A stopped run's log ends
# with "stopped by …" then "done: …" too, so the line before the last "done:" tells them apart.
run_state() {
  local log=$1/log.txt
  if ! grep -q '^done:' "$log" 2>/dev/null; then echo none; return; fi
  if [[ $(grep -E '^(done:|stopped by)' "$log" | tail -n 2 | head -n 1) == stopped* ]]; then echo stopped; else echo finished; fi
}
runs=()
for s in "${settings[@]}"; do
  case $s in
    reference|waves) sets=(--set "numerics.preset=\"$s\"") ;;
    *) sets=(--set "geometry.wall[0].type=\"$s\"" --set "geometry.wall[1].type=\"$s\"") ;;
  esac
  dir=runs/flume_empty/${s}_dx$dx
  # shellcheck disable=SC2086
  case $(run_state "$dir") in
    finished) ;;
    stopped) build/release/wavesph resume "$dir" ${WAVESPH_RUN_OPTIONS:-} ;;
    *) build/release/wavesph run cases/flume_empty.toml -o "$dir" --overwrite --set resolution.dx="$dx" "${sets[@]}" \
         ${WAVESPH_RUN_OPTIONS:-} ;;
  esac
  runs+=("$dir")
done
/usr/bin/python3 scripts/flume_decay.py "${runs[@]}" --plot "runs/flume_empty/decay_dx$dx.png"
