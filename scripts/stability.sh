#!/usr/bin/env bash
# The stability envelope (tests/stress/stress.py --envelope): cases 8 and 13 at dx = 4 cm for 10 s with one
# numerical parameter at a time away from the shipped scheme (CFL, sound-speed coefficient, h/dx, Shepard
# period, kernel, viscosity, XSPH, preset), each ending stable or with the monitor's reason. About 40 min on
# 2 cores. The table goes to WORK/envelope.md (notes/stability.md quotes it).
# Usage: scripts/stability.sh [WORK_DIR]   (default runs/stability)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-runs/stability}
scripts/build.sh release wavesph > /dev/null
exec /usr/bin/python3 tests/stress/stress.py "$PWD/build/release/wavesph" "$PWD" "$work" --envelope
