#!/usr/bin/env bash
# The command line: help, exit statuses and one-line error messages naming the key.
# Usage: test_cli.sh WAVESPH SOURCE_DIR WORK_DIR
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0
. "$(dirname "$0")/expect.sh"
expect 0 "run" -- "$exe" --help
expect 0 "--end-time" -- "$exe" run --help
expect 0 "CASE" -- "$exe" check --help
expect 0 "particles +1960 fluid" -- "$exe" check "$src/cases/still_tank.toml"
expect 0 "expected dt" -- "$exe" check "$src/cases/dam_break.toml"
grep -qE "^wall time .* a rough guide at [0-9.e+]+ particle-steps/s per thread \(as measured on a 2-core machine, notes/performance.md\)" \
  "$work/out" || { echo "FAIL: check's wall time does not say it is a rough guide, from which rate"; cat "$work/out"; fail=1; }
# Wave theory for the flume's wave (L = 2.0232 m for T = 1.3 s in d = 0.326 m, the worked check of DESIGN.md §4's case 8).
expect 0 "wavelength L +2.0231[89]" -- "$exe" check "$src/cases/flume.toml"
expect 0 '"L": 2.0231' -- "$exe" formulas "$src/cases/flume.toml" --json
for key in L k kd celerity group_velocity stroke paddle_amplitude; do
  grep -q "\"$key\": " "$work/out" || { echo "FAIL: formulas --json lacks $key"; fail=1; }
done
expect 0 "piston stroke S" -- "$exe" formulas "$src/cases/flume.toml"
# Second order: Stokes' bound harmonic and Madsen's paddle amplitude, with the order that generates them.
expect 0 "Madsen's paddle amplitude X2 = 0.0010[0-9] m \(generated: wavemaker.order = 2\)" -- \
  "$exe" formulas "$src/cases/breakwater/case08.toml" --set wavemaker.order=2
expect 2 "wavemaker.order: must be 1" -- "$exe" check "$src/cases/flume.toml" --set wavemaker.order=3
# "auto" generates the second order where the wave allows it: case 8 (0.25 of the first), not case 1 (0.65).
expect 0 "\(generated: wavemaker.order = 2\)" -- \
  "$exe" formulas "$src/cases/breakwater/case08.toml" --set wavemaker.order=auto
expect 0 "\(not generated: wavemaker.order = 1\)" -- \
  "$exe" formulas "$src/cases/breakwater/case01.toml" --set wavemaker.order=auto
# Calibration: its help, and the refusals before any run (no wavemaker; a far wall in front of a gauge).
expect 0 "--far-wall" -- "$exe" calibrate --help
expect 2 "no \[wavemaker\]: no wave to calibrate" -- "$exe" calibrate "$src/cases/dam_break.toml" -o "$work/cal"
expect 2 "gauge SL3 at x = 3.94 m is not in front of the calibration flume's far wall" -- \
  "$exe" calibrate "$src/cases/breakwater/demo.toml" --far-wall 3.9 -o "$work/cal"
expect 2 "--measure: frob not in \{first-harmonic,crest-to-trough\}" -- \
  "$exe" calibrate "$src/cases/breakwater/demo.toml" --measure frob -o "$work/cal"
# The steady nonlinear wave beside linear theory: case 8's first harmonic is 0.9313 of its height.
expect 0 "its first harmonic 2E_1 = 0.9313 H" -- "$exe" formulas "$src/cases/breakwater/case08.toml"
expect 0 '"first_harmonic_share": 0.9313' -- "$exe" formulas "$src/cases/breakwater/case08.toml" --json
expect 2 "wavemaker.height_factor: must be in \[0.5, 2\]" -- "$exe" check "$src/cases/flume.toml" --set wavemaker.height_factor=3
expect 0 "paddle height factor 1.2000: it makes 0.12 m" -- "$exe" check "$src/cases/flume.toml" --set wavemaker.height_factor=1.2
expect 2 "no \[wavemaker\]" -- "$exe" formulas "$src/cases/dam_break.toml"
expect 0 '"L": 2.0231' -- "$exe" formulas "$src/cases/flume.toml" --json --design-height-factor 1.8
expect 2 "--design-height-factor: must be > 0" -- "$exe" formulas "$src/cases/flume.toml" --design-height-factor 0
expect 2 "--design-height-factor: must be > 0" -- "$exe" formulas "$src/cases/flume.toml" --design-height-factor -1.8
# Bad input: status 2, one line on stderr with file, line and key.
printf '[resolution]\ndx = -1\n[[geometry.wall]]\npoints=[[0,1],[0,0],[1,0],[1,1]]\n[[geometry.fluid]]\nshape="below_level"\nlevel=0.5\n[time]\nend=1\n' > "$work/bad.toml"
expect 2 "bad.toml:2:[0-9]+: resolution.dx: must be > 0" -- "$exe" run "$work/bad.toml" -o "$work/bad"
one_line
[ -e "$work/bad/case.toml" ] && { echo "FAIL: a refused case wrote a run directory"; fail=1; }
expect 2 "numerics.cfl: must be in" -- "$exe" check "$src/cases/still_tank.toml" --set numerics.cfl=3
expect 2 "time.ends?: unknown key" -- "$exe" check "$src/cases/still_tank.toml" --set time.ends=3
expect 2 "" -- "$exe" run "$work/does_not_exist.toml"
# Every refusal of the command line is one line prefixed wavesph: (CLI11's own errors too), status 2.
for args in "run $src/cases/still_tank.toml --threads abc" "run $src/cases/still_tank.toml --bogus" "check" \
            "check $work/does_not_exist.toml" "resume" "frobnicate"; do
  expect 2 "^wavesph: error: " -- "$exe" $args
  one_line
done
expect 2 "geometry.fluid\[99999999999999999999\]' names no table" -- "$exe" check "$src/cases/flume.toml" \
  --set 'geometry.fluid[99999999999999999999].x_min=1'
one_line
expect 2 "numerics.kernel: unknown value" -- "$exe" check "$src/cases/still_tank.toml" --set $'numerics.kernel=a\nb'
one_line
for t in inf -1 nan 1e400 0; do
  expect 2 "^wavesph: error: --end-time: must be a finite time > 0" -- "$exe" run "$src/cases/still_tank.toml" \
    -o "$work/end_time" --end-time $t
  one_line
done
for n in 0 -1; do
  expect 2 "^wavesph: error: --max-steps: must be ≥ 1" -- "$exe" run "$src/cases/still_tank.toml" -o "$work/end_time" \
    --max-steps $n
  one_line
done
[ -e "$work/end_time" ] && { echo "FAIL: a refused command line made a run directory"; fail=1; }
# A thread count beyond 4 × the processors is refused before a run directory is made (100000
# threads exhaust the process).
for n in 100000 -1; do
  expect 2 "^wavesph: error: --threads: $n is not in \[1, [0-9]+\]" -- "$exe" run "$src/cases/still_tank.toml" \
    -o "$work/threads" --threads $n
  one_line
done
expect 2 "^wavesph: error: OMP_NUM_THREADS: 100000 threads" -- env OMP_NUM_THREADS=100000 "$exe" run \
  "$src/cases/still_tank.toml" -o "$work/threads"
[ -e "$work/threads" ] && { echo "FAIL: a refused thread count made a run directory"; fail=1; }
expect 0 "results in" -- "$exe" run "$src/cases/still_tank.toml" -o "$work/threads" --threads 1 --max-steps 1
# A start that fails (here: log.txt cannot be opened) leaves no case.toml, so the rerun is not blocked.
mkdir -p "$work/failed_start/log.txt"
expect 1 "cannot open .*log.txt" -- "$exe" run "$src/cases/still_tank.toml" -o "$work/failed_start" --max-steps 1
[ -e "$work/failed_start/case.toml" ] && { echo "FAIL: a failed start left case.toml"; fail=1; }
rmdir "$work/failed_start/log.txt"
expect 0 "results in" -- "$exe" run "$src/cases/still_tank.toml" -o "$work/failed_start" --max-steps 1
# A wave the particles cannot carry (T = 1 µs: L = 1.6e-12 m) is refused by every sub-command alike, naming
# file, line and key, before a run directory is made.
printf 'base = "%s/cases/flume.toml"\n[wavemaker]\nperiod = 1e-6\n' "$src" > "$work/short_wave.toml"
for cmd in check formulas "run -o $work/short_wave"; do
  expect 2 "^wavesph: error: .*short_wave.toml:3:[0-9]+: wavemaker.period: .*particles per wavelength" -- \
    "$exe" $cmd "$work/short_wave.toml"
  one_line
done
[ -e "$work/short_wave" ] && { echo "FAIL: a refused wave made a run directory"; fail=1; }
expect 2 "wavemaker.height: .*breaking limit" -- "$exe" check "$src/cases/flume.toml" --set wavemaker.height=0.5
# Still water above the caisson's crest: refused alike by check, formulas and run (status 2, file:line:key).
for cmd in check formulas "run -o $work/over_crest"; do
  expect 2 "^wavesph: error: .*base.toml:[0-9]+:[0-9]+: breakwater.caisson_crest_z: .*below the still-water level" -- \
    "$exe" $cmd "$src/cases/breakwater/case08.toml" --set "geometry.fluid[0].level=0.6"
  one_line
done
[ -e "$work/over_crest" ] && { echo "FAIL: a refused case made a run directory"; fail=1; }
# A dx that makes more particles than a 32-bit id numbers, or than the memory holds (3e9 particles of
# about 280 B), is refused from the estimate before any particle is made (not by std::bad_alloc).
printf 'base = "%s/cases/flume.toml"\n[resolution]\ndx = 1e-5\n' "$src" > "$work/tiny_dx.toml"
expect 2 "^wavesph: error: .*tiny_dx.toml:3:[0-9]+: resolution.dx: 1e-05 m makes about 2.77e\+10 particles, more than the 4294967295" \
  -- "$exe" check "$work/tiny_dx.toml"
one_line
for cmd in check "run -o $work/tiny_dx"; do
  expect 2 "^wavesph: error: --set resolution.dx=3e-5: resolution.dx: .* about 3.08e\+09 particles, which need at least [0-9]+ GB" \
    -- "$exe" $cmd "$src/cases/flume.toml" --set resolution.dx=3e-5
  one_line
done
[ -e "$work/tiny_dx" ] && { echo "FAIL: a refused dx made a run directory"; fail=1; }
# A short run: the run directory and its files; --threads is logged.
expect 0 "results in" -- "$exe" run "$src/cases/dam_break.toml" -o "$work/run" --threads 2 --max-steps 20 \
  --set resolution.dx=5e-3
for f in case.toml log.txt series/diagnostics.csv snapshots/particles.xdmf snapshots/snapshot_000000.h5; do
  [ -s "$work/run/$f" ] || { echo "FAIL: run directory lacks $f"; fail=1; }
done
grep -q "2 threads" "$work/run/log.txt" || { echo "FAIL: thread count not logged"; fail=1; }
# A run cannot be resumed to a time before its checkpoint.
expect 2 "^wavesph: error: --end-time = 0.001 s is before the time of the checkpoint .*checkpoint_0*20.h5 \(t = " -- \
  "$exe" resume "$work/run" --end-time 0.001
one_line
# --any-build takes this build's own checkpoint as it is: no warning (another build's: tests/io/test_checkpoint.cpp).
expect 0 "results in" -- "$exe" resume "$work/run" --any-build --max-steps 5
grep -q "was written by build" "$work/run/log.txt" && { echo "FAIL: --any-build warned of this build's checkpoint"; fail=1; }
head -1 "$work/run/series/diagnostics.csv" | grep -q "^t,step,dt,n_fluid,n_wall,mass,e_kin,e_pot,rho_min,rho_max,n_lost" \
  || { echo "FAIL: diagnostics header"; fail=1; }
# A flume run writes the paddle and gauge series.
expect 0 "results in" -- "$exe" run "$src/cases/flume.toml" -o "$work/flume" --max-steps 20 --set resolution.dx=0.03
head -1 "$work/flume/series/paddle.csv" | grep -q "^t,position,velocity,absorption_velocity,eta_paddle,eta_target$" \
  || { echo "FAIL: paddle.csv header"; fail=1; }
head -1 "$work/flume/series/gauges.csv" | grep -q "^t,G1,G2,G3,WALL$" || { echo "FAIL: gauges.csv header"; fail=1; }
[ -e "$work/run/series/gauges.csv" ] && { echo "FAIL: a scene without gauges wrote gauges.csv"; fail=1; }
# An earlier run is not overwritten without --overwrite.
expect 2 "holds an earlier run" -- "$exe" run "$src/cases/dam_break.toml" -o "$work/run" --max-steps 1
# A run that goes bad stops with status 3 and says which particle, where, when, why and what to turn; the
# event is a row of events.csv.
expect 3 "fluid particle [0-9]+ at x = .* t = .*Likely cause: .*numerics\.cfl" -- "$exe" run \
  "$src/cases/dam_break.toml" -o "$work/blow" --set numerics.cfl=1 --set fluid.sound_speed_coefficient=1 \
  --set resolution.dx=5e-3
[ -s "$work/blow/snapshots/failure.h5" ] || { echo "FAIL: no failure snapshot"; fail=1; }
grep -qE '^[0-9.e-]+,[0-9]+,(speed|non_finite|escaped|through_wall|time_step|kinetic_energy|density),fatal,[0-9]+,' \
  "$work/blow/series/events.csv" || { echo "FAIL: no fatal row in events.csv"; cat "$work/blow/series/events.csv"; fail=1; }
# A fatal event keeps the last checkpoint before it resumable: the dam break with a speed bound of 0.1 c0
# stops at t ≈ 0.25 s, after two checkpoints; resumed, it stops again at the same step with the same row.
expect 3 "moves at .* faster than 0.1 × c0 .*monitor.max_mach" -- "$exe" run "$src/cases/dam_break.toml" \
  -o "$work/mach" --set resolution.dx=5e-3 --set monitor.max_mach=0.1 --set checkpoint.interval=0.05 \
  --set time.end=1
ls "$work"/mach/checkpoints/checkpoint_*.h5 > /dev/null || { echo "FAIL: no checkpoint before the stop"; fail=1; }
tail -1 "$work/mach/series/events.csv" > "$work/mach_event"
expect 3 "moves at .* faster than 0.1 × c0" -- "$exe" resume "$work/mach"
tail -1 "$work/mach/series/events.csv" | cmp -s - "$work/mach_event" &&
  [ "$(grep -c ',fatal,' "$work/mach/series/events.csv")" = 1 ] ||
  { echo "FAIL: the resumed run did not stop at the same event, once"; cat "$work/mach/series/events.csv"; fail=1; }
exit $fail
