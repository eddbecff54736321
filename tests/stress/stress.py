#!/usr/bin/python3
"""The stress suite and the stability envelope: runs that push the solver, each of which must end stable with
its invariants in bounds, or stopped by the invariant monitor with its one-line message (status 3, a fatal row
in series/events.csv) -- never a crash, a signal, a hang or an end that looks normal over bad data.

  stress.py WAVESPH SOURCE_DIR WORK_DIR --short     the CI version: every run over a few seconds
  stress.py WAVESPH SOURCE_DIR WORK_DIR --full      still water, the impacts, case 1, overtopping for 40 s
                                                    (scripts/stress.sh)
  stress.py WAVESPH SOURCE_DIR WORK_DIR --envelope  the numerics swept on the breakwater cases (scripts/stability.sh)
  stress.py … MODE PATTERN                          only the runs whose name matches the regular expression

A run that must be stable (the shipped numerics) fails the suite when the monitor stops it; a run at the edge of
the numerics may end either way, and the table says which and why. Each run's worst values go into
WORK_DIR/<mode>.md (Markdown) and WORK_DIR/<mode>.csv. Runs go two at a time, one thread each.
"""
import concurrent.futures
import csv
import math
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np

# Still water must stay still (the spurious currents of the scheme and its walls). The bound is a tenth of the
# orbital speed πH/T of the gentlest wave of the study (case 10: H = 0.06 m, T = 1.3 s; DESIGN.md §4): currents
# below it leave a wave's force as it is.
STILL_SPEED_BOUND = 0.1 * math.pi * 0.06 / 1.3  # [m/s]
# The free surface of still water must not drift: its mean level at the gauges may move by less than a
# quarter of a particle spacing between the first and the last tenth of the run (the settling at the start of
# a WCSPH run is a compression of order ρ g d / (ρ0 c0²) · d, a fraction of a millimetre here).
STILL_DRIFT_BOUND = 0.25  # [dx]
# The still-water bounds hold once the start's settling has died out: they are checked on runs of 20 s and
# more (the full suite's 40 s), over the second half.
STILL_SETTLED = 20.0      # [s]
TIMEOUT_FACTOR = 4        # a run taking longer than this × its expected wall time is a hang


class Run:
    """One stress run. expect: "stable" (it must reach its end) or "either" (or stop by the monitor with its
    message, or be refused by the case reader). known_stop = (event, weakness): a stable run may also be
    stopped by that one monitor event, a known weakness reported loudly in its result."""

    def __init__(self, name, case, sets, end, expect="stable", still=False, overtops=False, wall_expected=120,
                 known_stop=None):
        self.name, self.case, self.sets, self.end = name, case, sets, end
        self.expect, self.still, self.overtops, self.wall_expected = expect, still, overtops, wall_expected
        self.known_stop = known_stop


def stress_runs(full):
    """The stress suite: (--short) a few seconds of each, (--full) 40 s of the long ones."""
    long = 40.0 if full else 2.0
    coarse = ["resolution.dx=0.04"]
    runs = [
        Run("still_water", "../tests/stress/still_water.toml", ["resolution.dx=0.02"], long, still=True,
            wall_expected=1200 if full else 120),
        Run("case13_impact", "breakwater/case13.toml", coarse, long, wall_expected=600 if full else 60),
        Run("case14_impact", "breakwater/case14.toml", coarse, long, wall_expected=600 if full else 60),
        Run("case01_thin_layer", "breakwater/case01.toml", ["resolution.dx=0.02"], long,
            wall_expected=2400 if full else 120),
        # The crest 4 mm above still water: at dx = 2 cm water passes the caisson's back edge first at 6.2 s
        # (notes/stability.md), so the short version runs to 7 s. The water going over the crest gets into
        # the caisson's seaward crest corner in some realisations (at dx = 1.97–2.02 cm, 1 in 6 runs of one
        # build, 2 in 6 of another, from 5.0 s; the 40 s run at 24.2 s): the repulsive wall's known leak.
        Run("overtopping_low_crest", "breakwater/case13.toml", ["resolution.dx=0.02", "breakwater.caisson_crest_z=0.33"],
            40.0 if full else 7.0, overtops=True, wall_expected=2400 if full else 300,
            known_stop=("through_wall", "the repulsive wall's crest corner let a particle through "
                                        "(notes/stability.md)")),
        Run("dam_break_far_wall", "dam_break.toml", ["resolution.dx=5e-3", "time.end=2.0"], 2.0 if full else 1.0,
            wall_expected=120),
    ]
    edge_end = 10.0 if full else 2.0
    for label, sets in edge_numerics():
        runs.append(Run(f"case08_{label}", "breakwater/case08.toml", coarse + sets, edge_end, expect="either",
                        wall_expected=120))
    return runs


def edge_numerics():
    """Numerics at the edge of the stable range, and each kernel and wall type."""
    return [
        ("cfl_0.4", ["numerics.cfl=0.4"]),
        ("cfl_0.8", ["numerics.cfl=0.8"]),
        ("sound_6", ["fluid.sound_speed_coefficient=6"]),
        ("sound_40", ["fluid.sound_speed_coefficient=40"]),
        ("h_0.75", ["resolution.h_coefficient=0.75"]),
        ("h_1.5", ["resolution.h_coefficient=1.5"]),
        ("shepard_every_step", ["numerics.filter.period=1"]),
        ("no_shepard", ["numerics.filter.type=none"]),
        ("xsph", ["numerics.xsph=true"]),
        ("cubic_spline", ["numerics.kernel=cubic_spline"]),
        ("wendland_c2", ["numerics.kernel=wendland_c2"]),
        ("dummy_free_slip", ["numerics.preset=waves"]),
        ("dummy_no_slip", ["numerics.preset=waves", "breakwater.wall_type=dummy_no_slip",
                           "geometry.wall[0].type=dummy_no_slip"]),
    ]


def envelope_runs():
    """The stability envelope: one parameter at a time away from the shipped numerics, on case 8 (the study's
    reference case) and case 13 (its strongest impact), 10 s at dx = 4 cm."""
    sweeps = [
        ("numerics.cfl", [0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0]),
        ("fluid.sound_speed_coefficient", [4, 6, 8, 12, 16, 24, 40]),
        ("resolution.h_coefficient", [0.7, 0.75, 0.8, 0.92, 1.2, 1.5, 2.0]),
        ("numerics.filter.period", [1, 10, 30, 100]),
        ("numerics.kernel", ["quadratic", "cubic_spline", "wendland_c2"]),
        ("numerics.viscosity", ["laminar_sps", "laminar", "artificial"]),
        ("numerics.xsph", ["false", "true"]),
        ("numerics.preset", ["reference", "waves"]),
    ]
    runs = []
    for case in ["case08", "case13"]:
        for key, values in sweeps:
            for v in values:
                runs.append(Run(f"{case} {key}={v}", f"breakwater/{case}.toml", ["resolution.dx=0.04", f"{key}={v}"],
                                10.0, expect="either", wall_expected=120))
    return runs


def read_series(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return {}
    cols = rows[0]
    data = np.array([[float(x) if x not in ("", "nan") else math.nan for x in r] for r in rows[1:] if len(r) == len(cols)])
    return {c: data[:, i] for i, c in enumerate(cols)}


def read_events(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def log_value(log, pattern):
    m = re.search(pattern, log)
    return float(m.group(1)) if m else math.nan


def execute(binary, src, work, run):
    out = os.path.join(work, re.sub(r"[^A-Za-z0-9_.=-]+", "_", run.name))
    cmd = [binary, "run", os.path.join(src, "cases", run.case), "-o", out, "--overwrite", "--threads", "1",
           "--end-time", str(run.end), "--set", "output.snapshot_interval=0", "--set", "checkpoint.interval=0"]
    for s in run.sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.time()
    timeout = TIMEOUT_FACTOR * run.wall_expected
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, timeout=timeout)
        status, stderr = p.returncode, p.stderr
    except subprocess.TimeoutExpired as e:
        status, stderr = "hang", f"no end after {timeout} s"
    wall = time.time() - t0
    return judge(run, out, status, stderr, wall)


def judge(run, out, status, stderr, wall):
    """The run's outcome: its row of the table and the reasons it fails the suite (empty when it passes)."""
    row = {"run": run.name, "status": status, "wall_s": round(wall, 1)}
    problems = []
    log = open(os.path.join(out, "log.txt")).read() if os.path.exists(os.path.join(out, "log.txt")) else ""
    c0 = log_value(log, r"c0 = ([0-9.eE+-]+) m/s")
    dx = log_value(log, r"dx = ([0-9.eE+-]+) m")
    diag_path = os.path.join(out, "series", "diagnostics.csv")
    d = read_series(diag_path) if os.path.exists(diag_path) else {}
    events = read_events(os.path.join(out, "series", "events.csv"))
    fatal = [e for e in events if e["severity"] == "fatal"]
    row["warnings"] = sum(1 for e in events if e["severity"] == "warning")
    row["warning_kinds"] = " ".join(sorted({e["event"] for e in events if e["severity"] == "warning"}))
    if d:
        rho = 1000.0
        row["t_end"] = d["t"][-1]
        row["rho_min"] = d["rho_min"].min() / rho - 1
        row["rho_max"] = d["rho_max"].max() / rho - 1
        row["mach_max"] = d["v_max"].max() / c0
        row["lost"] = int(d["n_lost"][-1])
        row["overtopped"] = int(d["n_overtopped"][-1])
        # Every fluid particle is in the fluid, lost over the top or overtopped: none vanishes unaccounted.
        if d["n_fluid"][-1] + d["n_lost"][-1] + d["n_overtopped"][-1] != d["n_fluid"][0]:
            problems.append("fluid particles unaccounted for")
    if isinstance(status, int) and status < 0:
        problems.append(f"killed by signal {-status}")
    elif status == "hang":
        problems.append(stderr)
    elif status == 3:
        line = stderr.strip().splitlines()[-1] if stderr.strip() else ""
        row["stopped_by"] = fatal[-1]["event"] if fatal else ""
        row["message"] = fatal[-1]["message"] if fatal else line
        if not fatal or "Likely cause" not in line:
            problems.append("status 3 without the monitor's message and event: " + line)
        if run.known_stop and row["stopped_by"] == run.known_stop[0]:
            row["known_weakness"] = run.known_stop[1]
            if run.overtops and (not d or d["n_overtopped"][-1] == 0):
                problems.append("stopped before any water went over the crest: " + line)
        elif run.expect == "stable":
            problems.append("the monitor stopped a run that must be stable: " + line)
    elif status == 2 and run.expect == "either":
        # Numerics the case reader refuses: one line naming the key, before any run.
        lines = stderr.strip().splitlines()
        row["message"] = lines[-1] if lines else ""
        if len(lines) != 1 or not lines[0].startswith("wavesph: error: "):
            problems.append("status 2 without a one-line error: " + stderr.strip())
    elif status != 0:
        problems.append(f"status {status}: " + (stderr.strip().splitlines()[-1] if stderr.strip() else ""))
    else:
        if not d or abs(d["t"][-1] - run.end) > 1e-9 * max(1.0, run.end):
            problems.append("status 0 but the run did not reach its end")
        if fatal:
            problems.append("status 0 with a fatal event")
        if run.overtops and d and d["n_overtopped"][-1] == 0:
            problems.append("no water went over the crest: the run does not test overtopping")
        if run.still and d and run.end < STILL_SETTLED:
            row["still_v_max"] = "after 20 s only"
        elif run.still and d:
            half = d["t"] >= 0.5 * d["t"][-1]
            row["still_v_max"] = d["v_max"][half].max()
            if row["still_v_max"] > STILL_SPEED_BOUND:
                problems.append(f"still water moves at {row['still_v_max']:.3g} m/s > {STILL_SPEED_BOUND} m/s")
            g = read_series(os.path.join(out, "series", "gauges.csv"))
            if g:
                t = g["t"]
                gauges = [c for c in g if c != "t" and np.isfinite(g[c]).all()]
                first, last = t <= 0.1 * t[-1], t >= 0.9 * t[-1]
                drift = max(abs(np.mean(g[c][last]) - np.mean(g[c][first])) for c in gauges)
                row["still_drift_dx"] = drift / dx
                if drift / dx > STILL_DRIFT_BOUND:
                    problems.append(f"still-water surface drifts by {drift / dx:.3g} dx > {STILL_DRIFT_BOUND} dx")
    row["result"] = "FAIL: " + "; ".join(problems) if problems else (
        "stable" if status == 0 else "refused by the case reader" if status == 2
        else f"stopped by the monitor ({row.get('stopped_by', '')})"
        + (f"; KNOWN WEAKNESS: {row['known_weakness']}" if "known_weakness" in row else ""))
    return row


COLUMNS = ["run", "result", "status", "t_end", "wall_s", "rho_min", "rho_max", "mach_max", "lost", "overtopped",
           "warnings", "warning_kinds", "still_v_max", "still_drift_dx", "message"]


def fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def write_tables(rows, work, mode):
    with open(os.path.join(work, f"{mode}.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r[k]) if k in r else "" for k in COLUMNS})
    cols = [c for c in COLUMNS if c != "message" and any(c in r for r in rows)]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(fmt(r.get(c, "")) for c in cols) + " |")
    stopped = [r for r in rows if "message" in r]
    if stopped:
        lines += ["", "The monitor's and the case reader's messages:", ""]
        lines += [f"- **{r['run']}**: {r['message']}" for r in stopped]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(work, f"{mode}.md"), "w") as f:
        f.write(text)
    return text


def main(argv):
    if len(argv) not in (5, 6) or argv[4] not in ("--short", "--full", "--envelope"):
        sys.stderr.write(__doc__)
        return 2
    binary, src, work, mode = argv[1], argv[2], argv[3], argv[4][2:]
    os.makedirs(work, exist_ok=True)
    runs = envelope_runs() if mode == "envelope" else stress_runs(mode == "full")
    if len(argv) == 6:  # a pattern: only the runs whose name matches it
        runs = [r for r in runs if re.search(argv[5], r.name)]
    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(execute, binary, src, work, r) for r in runs]
        rows = []
        for r, f in zip(runs, futures):
            rows.append(f.result())
            print(f"stress: {r.name}: {rows[-1]['result']} ({rows[-1]['wall_s']} s)", flush=True)
    print(write_tables(rows, work, mode))
    failed = [r for r in rows if r["result"].startswith("FAIL")]
    print(f"stress ({mode}): {len(rows)} runs, {len(failed)} failed, {time.time() - t0:.0f} s; tables in "
          f"{work}/{mode}.md and {mode}.csv")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
