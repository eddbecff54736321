#!/usr/bin/env bash
# The stress suite in full (tests/stress/stress.py --full): still water, the strongest impacts (cases 13, 14),
# the shallowest case (1) and overtopping (a crest 4 mm above still water) for 40 s, the dam break against the far wall, case 8 with
# numerics at the edge of their range for 10 s; two runs at a time, about an hour on 2 cores. Each must end
# stable or stopped by the invariant monitor with its message. Tables: WORK/full.md and full.csv.
# Usage: scripts/stress.sh [WORK_DIR]   (default runs/stress; the CI's short version is ctest -R stress)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-runs/stress}
scripts/build.sh release wavesph > /dev/null
exec /usr/bin/python3 tests/stress/stress.py "$PWD/build/release/wavesph" "$PWD" "$work" --full
