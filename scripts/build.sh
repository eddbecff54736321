#!/usr/bin/env bash
# Configures and builds a preset (default release: build/release), all its targets or only the ones named.
# Usage: scripts/build.sh [preset [target…]]   (scripts/demo.sh: scripts/build.sh release wavesph)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
if [ $# -gt 0 ]; then shift; fi
scripts/setup.sh
cmake --preset "$preset" > /dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset "$preset" -j "$(nproc)" --target "$@"
else
  cmake --build --preset "$preset" -j "$(nproc)"
fi
