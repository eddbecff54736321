#!/usr/bin/env bash
# `wavesph analyze` from the command line: help, one-line errors with a non-zero status, the report of a
# run directory, the sweep report beside the first DIR, and the plots (or a warning when they cannot be
# drawn). The run directories are real (`wavesph run` of the coarse flume, one step) with a synthetic caisson
# force written in: an impact (800 N/m, 0.05 s wide) and a fall-back (400 N/m, 0.12 s) every T = 1.3 s.
# Usage: test_analyze.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
. "$(dirname "$0")/expect.sh"
synthetic_force() {  # DIR [F2]: 25 s of the caisson force (fall-back F2 [N/m], default 400), and a pressure on three elements 0.1 m high
  awk -v out="$1/series" -v f2="${2:-400}" 'BEGIN { T = 1.3; force = out "/caisson_force.csv"; pressure = out "/caisson_pressure.csv"
    print "t,force_cv,force_wall" > force; print "t,p@0.23100,p@0.33100,p@0.43100" > pressure
    for (i = 0; i <= 2500; i++) { t = i * 0.01; f = 150
      for (k = 0; k <= 20; k++) { a = (t - k * T - 0.30) / 0.05; b = (t - k * T - 0.75) / 0.12; f += 800 * exp(-a * a) + f2 * exp(-b * b) }
      printf "%.2f,%.6f,%.6f\n", t, f, 0.9 * f > force; printf "%.2f,%.6f,%.6f,%.6f\n", t, 5 * f, 3 * f, 2 * f > pressure } }'
}

expect 0 "DIR.*REQUIRED" -- "$exe" analyze --help
grep -q -- "--from" "$work/out" && grep -q -- "-o,--output" "$work/out" || { echo "FAIL: analyze --help"; fail=1; }
expect 2 "no such run directory" -- "$exe" analyze "$work/nope"
one_line
mkdir -p "$work/empty"
expect 2 "empty/case.toml: missing \(not a run directory\)" -- "$exe" analyze "$work/empty"
one_line

for d in 0.326 0.286; do
  expect 0 "results in" -- "$exe" run "$src/cases/flume.toml" -o "$work/run_$d" --max-steps 1 \
    --set resolution.dx=0.05 --set "geometry.fluid[0].level=$d"
done
# Without a caisson (the flume has no [breakwater]) a run is analysed for its gauges; a sweep of such runs
# is refused (it compares force maxima).
expect 0 "run_0.326: G1 no waves" -- "$exe" analyze "$work/run_0.326" --no-plots
[ ! -e "$work/run_0.326/report/force.csv" ] || { echo "FAIL: force.csv without a force series"; fail=1; }
expect 2 "run_0.326: no caisson force series: a sweep" -- "$exe" analyze "$work/run_0.326" "$work/run_0.286" --no-plots
one_line
synthetic_force "$work/run_0.326"
synthetic_force "$work/run_0.286"

# One run: the statistics (all waves alike: F1 = 150 + 0.47·800 after the filter, F2 = 150 + 0.80·400).
expect 0 "run_0.326: 11 waves from t = 10 s: F1 mean 52[6-9]\.[0-9] N/m \(max 52[6-9]\.[0-9]\), F2 mean 4[6-7][0-9]\.[0-9] N/m \(11 waves\)" \
  -- "$exe" analyze "$work/run_0.326" --no-plots
for f in summary.md summary.json waves.csv force.csv; do
  [ -s "$work/run_0.326/report/$f" ] || { echo "FAIL: report lacks $f"; fail=1; }
done
[ "$(grep -c ',1,' "$work/run_0.326/report/waves.csv")" -eq 11 ] || { echo "FAIL: waves.csv counted rows"; fail=1; }
grep -q '"counted": 11' "$work/run_0.326/report/summary.json" || { echo "FAIL: summary.json waves"; fail=1; }
grep -q "^| F1, wall reaction | 11 | 47[0-9]\.[0-9] |" "$work/run_0.326/report/summary.md" || { echo "FAIL: summary.md"; fail=1; }
expect 2 "no waves found from t = 30 s" -- "$exe" analyze "$work/run_0.326" --from 30 --no-plots
one_line
expect 2 "names the sweep report of several run directories" -- "$exe" analyze "$work/run_0.326" -o "$work/x"
expect 2 "given twice" -- "$exe" analyze "$work/run_0.326" "$work/run_0.326/"
expect 2 "--from: must be ≥ 0" -- "$exe" analyze "$work/run_0.326" --from -1

# Waves without a second peak: the last line says so (not "F2 mean nan N/m (0 waves)").
cp -r "$work/run_0.326" "$work/single"
synthetic_force "$work/single" 0
expect 0 "single: [0-9]+ waves from t = 10 s: F1 mean [0-9.]+ N/m \(max [0-9.]+\), no second peak \(F2\) found in any wave; report in" \
  -- "$exe" analyze "$work/single" --no-plots

# Rows out of order are refused naming the line; a resumed run's rewrite (rows that start again at a time
# already there) supersedes the rows from that time on; a gap is a warning on stderr and in the report.
cp -r "$work/run_0.326" "$work/order"
f="$work/order/series/caisson_force.csv"
awk 'NR == 1002 { held = $0; next } NR == 1003 { print; print held; next } { print }' "$f" > "$f.new" && mv "$f.new" "$f"
expect 2 "^wavesph: error: .*caisson_force.csv:1003: t = 10 s is not after the row before \(t = 10.01 s\).*out of order" \
  -- "$exe" analyze "$work/order" --no-plots
one_line
{ head -n 2002 "$work/run_0.326/series/caisson_force.csv"; sed -n '1502,$p' "$work/run_0.326/series/caisson_force.csv"; } > "$f"
expect 0 "order: 11 waves from t = 10 s" -- "$exe" analyze "$work/order" --no-plots  # from 15 s written again
[ -s "$work/err" ] && { echo "FAIL: warnings about a resumed run's rewrite:"; cat "$work/err"; fail=1; }
sed '1202,1501d' "$work/run_0.326/series/caisson_force.csv" > "$f"
expect 0 "wavesph: warning: .*caisson_force.csv:1202: no rows from t = 11.99 s to t = 15 s, a gap of 3.01 s" \
  -- "$exe" analyze "$work/order" --no-plots
grep -q "^- .*caisson_force.csv:1202: no rows from t = 11.99 s" "$work/order/report/summary.md" \
  || { echo "FAIL: the gap is not in summary.md"; fail=1; }

# The invariant monitor's events (series/events.csv, a quoted message with commas and quotes) are warnings
# on stderr and in the report.
{ echo "t,step,event,severity,particle,x,z,value,limit,message"
  echo '12.5,4000,density,warning,17,4.2,0.6,-0.56,-0.1,"fluid particle 17 has density 440 kg/m³, ""torn"" off"'
} > "$work/order/series/events.csv"
expect 0 'wavesph: warning: .*events.csv:2: the invariant monitor \(warning density\): fluid particle 17 has density 440 kg/m³, "torn" off' \
  -- "$exe" analyze "$work/order" --no-plots
grep -q '^- .*events.csv:2: the invariant monitor (warning density): fluid particle 17' "$work/order/report/summary.md" \
  || { echo "FAIL: the monitor's event is not in summary.md"; fail=1; }

# Without an interpreter the report is still written, with a warning.
expect 0 "warning: plots skipped: no /nonexistent/python3" -- env WAVESPH_PYTHON=/nonexistent/python3 \
  "$exe" analyze "$work/run_0.326"

# A sweep: its report beside the first DIR, the depths in order.
expect 0 "sweep of 2 runs: .*/sweep_report/summary.md" -- "$exe" analyze "$work/run_0.326" "$work/run_0.286" --no-plots
[ "$(sed -n 2p "$work/sweep_report/sweep.csv" | cut -d, -f1,3)" = "flume,0.286" ] || { echo "FAIL: sweep.csv order"; cat "$work/sweep_report/sweep.csv"; fail=1; }
grep -q "## Against depth, H = 0.100 m" "$work/sweep_report/summary.md" || { echo "FAIL: sweep summary.md"; fail=1; }

# The plots, where Debian's Python has numpy and matplotlib.
if /usr/bin/python3 -c "import numpy, matplotlib" 2> /dev/null; then
  expect 0 "report in" -- "$exe" analyze "$work/run_0.326"
  [ -s "$work/err" ] && { echo "FAIL: warnings from the plots:"; cat "$work/err"; fail=1; }
  for f in force.png gauges.png pressure_F1.png impact_particles.png; do
    [ -s "$work/run_0.326/report/$f" ] || { echo "FAIL: no $f"; fail=1; }
  done
  expect 0 "sweep of 2 runs" -- "$exe" analyze "$work/run_0.326" "$work/run_0.286"
  [ -s "$work/err" ] && { echo "FAIL: warnings from the sweep's plots:"; cat "$work/err"; fail=1; }
  [ -s "$work/sweep_report/sweep_depth.png" ] || { echo "FAIL: no sweep_report/sweep_depth.png"; fail=1; }
  # These runs' gauges see no waves (nothing separated): no incident-wave plot. With separated waves
  # written into sweep.csv (H_structure, its method, and the three before the last, the wavemaker's order:
  # H_I, K_r, the steady share), the script draws it.
  [ ! -e "$work/sweep_report/sweep_incident.png" ] || { echo "FAIL: sweep_incident.png without an H_I"; fail=1; }
  awk -F, -v OFS=, 'NR > 1 { $6 = 0.11; $7 = "incident_steady"; $(NF - 3) = 0.105; $(NF - 2) = 0.5; $(NF - 1) = 0.93 } { print }' \
    "$work/sweep_report/sweep.csv" > "$work/sweep.csv" && mv "$work/sweep.csv" "$work/sweep_report/sweep.csv"
  expect 0 "" -- /usr/bin/python3 "$src/scripts/analyze_plots.py" --sweep "$work/sweep_report"
  [ -s "$work/err" ] && { echo "FAIL: warnings from analyze_plots.py --sweep:"; cat "$work/err"; fail=1; }
  [ -s "$work/sweep_report/sweep_incident.png" ] || { echo "FAIL: no sweep_report/sweep_incident.png"; fail=1; }
else
  echo "note: /usr/bin/python3 lacks numpy or matplotlib: plots not tested"
fi
exit $fail
