#!/usr/bin/env bash
# The stability envelope (tests/stress/stress.py --envelope): cases 8 and 13 at dx = 4 cm for 10 s with one
# numerical parameter at a time away from the shipped scheme (CFL, sound-speed coefficient, h/dx, Shepard
# period, kernel, viscosity, XSPH, preset), each ending stable, stopped by the monitor (its reason) or refused
# by the case reader. About 30 min on 2 cores. The table goes to WORK/envelope.md and into notes/stability.md
# between its envelope markers.
# Usage: scripts/stability.sh [WORK_DIR]   (default runs/stability)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-runs/stability}
scripts/build.sh release wavesph > /dev/null
/usr/bin/python3 tests/stress/stress.py "$PWD/build/release/wavesph" "$PWD" "$work" --envelope
/usr/bin/python3 - "$work/envelope.md" notes/stability.md <<'PY'
import re, sys
table, note = open(sys.argv[1]).read(), sys.argv[2]
text = open(note).read()
begin, end = "<!-- envelope: scripts/stability.sh writes from here -->", "<!-- envelope: to here -->"
if begin not in text or end not in text:
    sys.exit(f"{note}: no envelope markers")
head, rest = text.split(begin, 1)
open(note, "w").write(head + begin + "\n" + table + end + rest.split(end, 1)[1])
print(f"stability: the table is in {note}")
PY
