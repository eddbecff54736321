#!/usr/bin/env bash
# Set-up, build and the demonstration: the built-in dam break (Martin & Moyce 1952), then its plots.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
build/release/wavesph run -o runs/dam_break "$@"
/usr/bin/python3 scripts/plot_run.py runs/dam_break
