#!/usr/bin/env bash
# The bits of a build: short runs of the shipped cases over every option the registry compiles, one hash
# per run (the final checkpoint's particle state, its all-zero fields left out, and every series). Two builds that print the same lines
# compute the same bits; a refactor that should not change the arithmetic is checked with it.
# Usage: scripts/fingerprint.sh [WAVESPH] [WORK_DIR]   (defaults: build/release/wavesph, /tmp/wavesph_fingerprint)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$src/build/release/wavesph}
out=${2:-/tmp/wavesph_fingerprint}
mkdir -p "$out"
run() {
  local name=$1 case=$2 steps=$3
  shift 3
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  if ! OMP_NUM_THREADS=1 "$bin" run "$src/cases/$case" -o "$out/$name" --overwrite --threads 1 --max-steps "$steps" \
      --set output.snapshot_interval=0 "${sets[@]}" > "$out/$name.log" 2>&1; then
    echo "$name FAILED: $(tail -1 "$out/$name.log")"
    return
  fi
  /usr/bin/python3 - "$out/$name" "$name" <<'PY'
import glob, hashlib, os, sys
import h5py
d, name = sys.argv[1], sys.argv[2]
h = hashlib.sha256()
last = sorted(glob.glob(d + "/checkpoints/*.h5"), key=os.path.getmtime)[-1]
with h5py.File(last, "r") as f:
    for k in sorted(f["particles"].keys()):
        v = f["particles"][k][()]
        if not v.any():  # a field the scene does not use: two builds agree whether or not they have it
            continue
        h.update(k.encode())
        h.update(v.tobytes())
for s in sorted(glob.glob(d + "/series/*.csv")):
    h.update(open(s, "rb").read())
print(f"{name:24s} {h.hexdigest()[:16]}  ({os.path.basename(last)})")
PY
}
dam=(resolution.dx=4e-3)
run dam_break dam_break.toml 300 "${dam[@]}"
run dam_cubic_laminar_xsph_kgc dam_break.toml 300 "${dam[@]}" numerics.kernel=cubic_spline numerics.viscosity=laminar \
  numerics.xsph=true numerics.kernel_gradient_correction=true
run dam_wendland_art_verlet_dd dam_break.toml 300 "${dam[@]}" numerics.kernel=wendland_c2 \
  numerics.viscosity=artificial numerics.integrator=verlet numerics.density_diffusion=0.1 numerics.filter.type=none
run dam_antuono_kgc dam_break.toml 300 "${dam[@]}" numerics.density_diffusion=0.1 \
  numerics.density_diffusion_form=antuono numerics.kernel_gradient_correction=true
run still_tank still_tank.toml 300
run flume flume.toml 200 resolution.dx=0.02
run breakwater_demo breakwater/demo.toml 200 resolution.dx=0.02
run breakwater_still breakwater/still_water.toml 200 resolution.dx=0.02
