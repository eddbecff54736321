#!/usr/bin/env bash
# Set-up, build and the demonstration: case 8 of the reference study made small (cases/breakwater/demo.toml:
# a short flume, dx = 12.5 mm, 8 s), then `wavesph analyze` on it: the report and its plots.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release wavesph  # the command alone: the tests are scripts/test.sh's
build/release/wavesph run cases/breakwater/demo.toml -o runs/demo_case08 --overwrite "$@"
build/release/wavesph analyze runs/demo_case08 --from 2
echo "The report: runs/demo_case08/report/summary.md (plots: runs/demo_case08/report/*.png)"
