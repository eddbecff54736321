#!/usr/bin/env bash
# Set-up, build and the whole test suite (unit, regression, command line). Usage: scripts/test.sh [preset]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
scripts/build.sh "$preset"
ctest --preset "$preset" -j 2
