#!/usr/bin/python3
"""Run time against error: the knobs that trade one for the other, each point a run with its wall time
and its error against reference data, and the Pareto front drawn: "fast and accurate" is decided here,
and a faster default must not be less accurate on it (notes/performance.md).

The knobs: the integrator (predictor–corrector, the shipped one; Verlet with one force evaluation a
step), the CFL number (0.2, shipped; 0.3), the sound-speed coefficient c_s of c0 = c_s·√(g d) (16,
shipped; 10) and the kernel (quadratic, shipped; Wendland C2 at the same h). Each case runs over three
resolutions with the shipped knobs; the dam break and the still tank also with integrator × CFL at every
resolution, and every case with each other knob changed alone at one resolution (its `knobs at`):
- the dam break (cases/dam_break.toml, to T = t√(2g/a) = 3.4) at a/20, a/30, a/40 (the shipped one; knobs
  at a/40); errors as scripts/dam_break_figures.py measures them: the largest |relative error| of the surge
  front against Martin & Moyce (1952) from T = 2 (first panel), and of the column height (second);
- the still tank (cases/still_tank.toml, 2 s) at dx = 20, 10 (the shipped one; knobs at 10) and 6.7 mm; the
  error as tests/regression/test_still_tank.cpp measures it: the largest |P − ρg(d + dx/2 − z)| over layers
  dx thick in the middle of the tank, in % of ρgd;
- the flume (cases/flume.toml to 8.5 s: three waves at G1 before the far wall's reflection returns) at
  dx = 20, 16.7 (knobs) and 12.5 mm (the case ships 8.3 mm); the error |H/H_lin − 1| at G1 (1 L), H the
  mean zero-upcrossing height from the first fully developed wave on, H_lin linear theory's for the run's
  own paddle motion (scripts/flume_linear_reference.py) (first panel; it counts the surface's noise as
  height), and the same of the first-harmonic height 2|a1| (second);
- case 8 at CI size (cases/breakwater/demo.toml, 8 s, analyzed from 2 s) at dx = 16.7, 12.5 (the
  demonstration's; knobs) and 8.3 mm: the error |F1 − F1_ref|/F1_ref of the mean per-wave caisson force
  F1, F1_ref the finest run's (8.3 mm, shipped knobs).
The wall time is the run's own (log.txt, the time loop with its output), on the threads given. A run that
fails is in the CSV with its reason (status) and no error, and is left out of the plot.

Writes OUT/runtime_error.csv (error_pct: the first panel's error, second_error_pct the second's) and, with
--notes, notes/runtime_error.csv and notes/runtime_error.png. --cases picks some of the cases (all by
default; the flume takes about 15 minutes on 2 cores, case 8 about 10, the others 5).

With --reuse a finished run already in OUT is kept (an interrupted call resumes; a new measure is computed
from the runs of the last call); its wall time is the one it was run with.

Usage: scripts/runtime_error.py [OUT=runs/runtime_error] [--threads N=2] [--cases dam_break,...] [--reuse] [--notes]"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import h5py  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from dam_break_figures import relative_errors, run_cost  # noqa: E402
from flume_linear_reference import heights_against_linear  # noqa: E402
from plot_run import DATA, dam_break_geometry, dam_break_series, read_csv  # noqa: E402

A = 0.05715  # the dam break's a [m]
END = 0.1835  # T = 3.4 [s]
SHIPPED = {"integrator": "predictor_corrector", "cfl": 0.2, "sound_speed_coefficient": 16.0, "kernel": "quadratic"}
KEYS = {"integrator": "numerics.integrator", "cfl": "numerics.cfl",
        "sound_speed_coefficient": "fluid.sound_speed_coefficient", "kernel": "numerics.kernel"}
INTEGRATOR_X_CFL = [{}, {"cfl": 0.3}, {"integrator": "verlet"}, {"integrator": "verlet", "cfl": 0.3}]
ONE_AT_A_TIME = [{"integrator": "verlet"}, {"cfl": 0.3}, {"sound_speed_coefficient": 10.0},
                 {"kernel": "wendland_c2"}]
FIELDS = ["case", "resolution", "integrator", "cfl", "sound_speed_coefficient", "kernel", "fluid_particles",
          "steps", "wall_s", "threads", "measure", "error_pct", "second_error_pct", "shipped", "status"]


class NoMeasure(Exception):
    """A finished run whose error cannot be measured, and why."""


def run_case(case, run, threads, sets, reuse):
    """Runs cases/CASE into RUN with the --set assignments (with `reuse`, a finished run there is kept); None,
    or why the run failed."""
    if reuse and os.path.exists(os.path.join(run, "log.txt")) and run_cost(run):
        return None
    done = subprocess.run([os.path.join(ROOT, "build/release/wavesph"), "run", os.path.join(ROOT, "cases", case),
                           "-o", run, "--overwrite", "--threads", str(threads)]
                          + [a for s in sets for a in ("--set", s)],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode == 0:
        return None
    last = [line for line in done.stderr.splitlines() if line.strip()][-1:] or [""]
    return f"status {done.returncode}: {last[0]}"


def knob_sets(knobs):
    return [f"{KEYS[k]}={v}" for k, v in knobs.items()]


def knob_tag(knobs):
    return "_".join(f"{k}{v}" for k, v in knobs.items()) or "shipped"


def still_tank_error(run, dx):
    with open(os.path.join(run, "case.toml"), "rb") as f:
        h = tomllib.load(f)["resolution"]["h_coefficient"] * np.sqrt(2.0) * dx  # as io/case_file.cpp
    d, rho0, g = 0.40, 1000.0, 9.81
    z_surface = d + 0.5 * dx
    with h5py.File(sorted(glob.glob(os.path.join(run, "snapshots", "snapshot_*.h5")))[-1]) as f:
        x, z, p, kind = f["x"][:], f["z"][:], f["p"][:], f["kind"][:]
    worst = 0.0
    z_lo = 2 * h
    while z_lo + dx <= z_surface - 2 * h + 1e-12:
        sel = (kind == 0) & (x > 0.1) & (x < 0.4) & (z >= z_lo) & (z < z_lo + dx)
        if sel.sum() > 10:
            err = np.mean(p[sel] - rho0 * g * (z_surface - z[sel])) / (rho0 * g * d)
            worst = max(worst, abs(err))
        z_lo += dx
    return {"error_pct": round(100 * worst, 3)}


def dam_break_error(run, _n):
    with open(os.path.join(run, "case.toml"), "rb") as f:
        case = tomllib.load(f)
    a, x0, dx = dam_break_geometry(case)
    T, Z, tau, eta = dam_break_series(run, a, x0, dx)
    mm = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    mh = read_csv(os.path.join(DATA, "martin_moyce_1952_n2_height.csv"))
    late = mm["T"] >= 2
    front = np.nanmax(np.abs(relative_errors(T, Z, mm["T"], mm["Z"])[late]))
    height = np.nanmax(np.abs(relative_errors(tau, eta, mh["tau"], mh["eta"])))
    return {"error_pct": round(float(front), 2), "second_error_pct": round(float(height), 2)}


def flume_error(run, _dx):
    g1 = [hh for hh in heights_against_linear(run)[1] if hh[0] == "G1"]
    if not g1:
        raise NoMeasure("no full wave at G1")
    _, _, _, h_sph, h_lin, a1_sph, a1_lin = g1[0]
    return {"measure": round(h_sph / h_lin, 4), "error_pct": round(100 * abs(h_sph / h_lin - 1), 2),
            "second_error_pct": round(100 * abs(a1_sph / a1_lin - 1), 2)}


def case08_f1(run, _dx):
    """Case 8's mean F1 [N/m] as its measure; its error is set by case08_errors."""
    done = subprocess.run([os.path.join(ROOT, "build/release/wavesph"), "analyze", run, "--from", "2"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise NoMeasure(f"analyze: {done.stderr.strip()[-300:]}")
    with open(os.path.join(run, "report", "summary.json")) as f:
        f1 = json.load(f)["force"]["cv"]["F1"]
    if not f1["count"]:
        raise NoMeasure("no wave force F1")
    return {"measure": round(f1["mean"], 2)}


def case08_errors(points, finest):
    """Case 8's errors: the mean F1 against the finest shipped run's (resolution label `finest`)."""
    pts = [p for p in points if p["case"] == "case08" and p["status"] == "ok"]
    ref = [p["measure"] for p in pts if p["resolution"] == finest and p["shipped"]]
    for p in pts:
        p["error_pct"] = round(100 * abs(p["measure"] / ref[0] - 1), 2) if ref else ""


def mm(dx):
    return f"{dx * 1e3:.1f} mm"


class Case:
    """A case of the harness: its file, its resolutions (coarse to fine) and their label, the settings of a
    run at a resolution, its error measure (run directory, resolution → the point's error fields), the
    resolution its knobs are changed at, and whether integrator × CFL runs at every resolution."""

    def __init__(self, file, resolutions, label, sets, measure, knobs_at, factorial):
        self.file, self.resolutions, self.label, self.sets = file, resolutions, label, sets
        self.measure, self.knobs_at, self.factorial = measure, knobs_at, factorial


CASES = {
    "dam_break": Case("dam_break.toml", (20, 30, 40), lambda n: f"a/{n}",
                      lambda n: [f"resolution.dx={A / n}", "output.snapshot_interval=0.002",
                                 "output.series_interval=0.001", f"time.end={END}"], dam_break_error, 40, True),
    "still_tank": Case("still_tank.toml", (0.02, 0.01, 0.0067), mm,
                       lambda dx: [f"resolution.dx={dx}", "output.snapshot_interval=1.0"], still_tank_error, 0.01, True),
    "flume": Case("flume.toml", (0.02, 0.0167, 0.0125), mm,
                  lambda dx: [f"resolution.dx={dx}", "time.end=8.5", "output.snapshot_interval=10"], flume_error,
                  0.0167, False),
    "case08": Case("breakwater/demo.toml", (0.0167, 0.0125, 0.00833), mm,
                   lambda dx: [f"resolution.dx={dx}", "output.snapshot_interval=10"], case08_f1, 0.0125, False),
}


def point(out, name, resolution, knobs, threads, reuse):
    """One run of case `name` at `resolution` with `knobs`, and its point: the knobs, the cost (particles,
    steps, wall time) and the case's error measure, or the reason it has none (status)."""
    case = CASES[name]
    res = case.label(resolution)
    p = {f: "" for f in FIELDS}
    p.update({"case": name, "resolution": res, **SHIPPED, **knobs, "shipped": int(not knobs), "status": "ok"})
    run = os.path.join(out, f"{name}_{res.replace('/', '').replace(' ', '')}_{knob_tag(knobs)}")
    why = run_case(case.file, run, threads, case.sets(resolution) + knob_sets(knobs), reuse)
    if why:
        return {**p, "status": why}
    try:
        p.update(case.measure(run, resolution))
    except NoMeasure as e:
        return {**p, "status": str(e)}
    steps, wall, used = run_cost(run)
    n_fluid = int(read_csv(os.path.join(run, "series", "diagnostics.csv"))["n_fluid"][0])
    p.update({"fluid_particles": n_fluid, "steps": steps, "wall_s": wall, "threads": used})
    return p


def variants(resolution, knobs_at, factorial):
    """The knobs of the runs at one resolution."""
    base = INTEGRATOR_X_CFL if factorial else [{}]
    extra = [k for k in ONE_AT_A_TIME if k not in base] if resolution == knobs_at else []
    return base + extra


def pareto(points, key):
    """The points no other point beats in both wall time and error (by key), in order of wall time."""
    ordered = sorted(points, key=lambda p: (p["wall_s"], p[key]))
    front, best = [], np.inf
    for p in ordered:
        if p[key] < best:
            front.append(p)
            best = p[key]
    return front


PANELS = [("dam_break", "error_pct", "dam break: surge front, T ≥ 2, against Martin & Moyce [%]"),
          ("dam_break", "second_error_pct", "dam break: column height against Martin & Moyce [%]"),
          ("still_tank", "error_pct", "still tank: pressure against ρg(d − z′), of ρgd [%]"),
          ("flume", "error_pct", "flume: H at 1 L against linear theory for the paddle's motion [%]"),
          ("flume", "second_error_pct", "flume: first-harmonic height at 1 L, the same [%]"),
          ("case08", "error_pct", "case 8 (CI size): mean F1 against the finest run's [%]")]


def marker(p):
    if p["kernel"] != SHIPPED["kernel"]:
        return "D"
    if p["sound_speed_coefficient"] != SHIPPED["sound_speed_coefficient"]:
        return "^"
    return "s" if p["integrator"] == "verlet" else "o"


def plot(points, path):
    ok = [p for p in points if p["status"] == "ok" and p["error_pct"] != ""]
    panels = [(c, k, t) for c, k, t in PANELS if any(p["case"] == c for p in ok)]
    rows = (len(panels) + 2) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(12, 4.6 * rows), squeeze=False)
    axes = axes.ravel()
    for ax, (case, key, title) in zip(axes, panels):
        pts = [p for p in ok if p["case"] == case]
        colours = {r: f"C{k}" for k, r in enumerate(dict.fromkeys(p["resolution"] for p in pts))}
        for p in pts:
            c = colours[p["resolution"]]
            ax.plot(p["wall_s"], p[key], marker(p), ms=8, color=c, mfc="none" if p["cfl"] != SHIPPED["cfl"] else c)
            if p["shipped"]:
                ax.plot(p["wall_s"], p[key], "*", ms=18, color="k", mfc="none")
        f = pareto(pts, key)
        ax.plot([p["wall_s"] for p in f], [p[key] for p in f], "k--", lw=1)
        ax.set_xscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("|error| [%]")
        ax.set_title(title, fontsize=10)
        ax.legend(handles=[plt.Line2D([], [], ls="", marker="o", color=c, label=r) for r, c in colours.items()],
                  fontsize=8, title="resolution", title_fontsize=8)
    legend = axes[len(panels)]
    legend.axis("off")
    legend.legend(handles=[
        plt.Line2D([], [], ls="", marker="o", color="grey", label="predictor–corrector"),
        plt.Line2D([], [], ls="", marker="s", color="grey", label="Verlet"),
        plt.Line2D([], [], ls="", marker="o", color="grey", mfc="none", label="CFL 0.3 (open)"),
        plt.Line2D([], [], ls="", marker="^", color="grey", label="sound-speed coefficient 10"),
        plt.Line2D([], [], ls="", marker="D", color="grey", label="Wendland C2 kernel"),
        plt.Line2D([], [], ls="", marker="*", ms=14, color="k", mfc="none", label="shipped knobs"),
        plt.Line2D([], [], ls="--", color="k", label="Pareto front")], loc="center", fontsize=10)
    for ax in axes[len(panels) + 1:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", default=os.path.join(ROOT, "runs", "runtime_error"),
                        help="directory of the runs and the CSV (default runs/runtime_error)")
    parser.add_argument("--threads", type=int, default=2, help="threads of each run (default 2)")
    parser.add_argument("--cases", default=",".join(CASES),
                        help=f"the cases, comma-separated (default all: {','.join(CASES)})")
    parser.add_argument("--notes", action="store_true", help="also write notes/runtime_error.{csv,png}")
    parser.add_argument("--reuse", action="store_true",
                        help="keep the finished runs already in OUT (of an earlier call: a run's directory names "
                             "its case, resolution and knobs) and run only the others")
    opt = parser.parse_args()
    out, threads = opt.out, opt.threads
    chosen = opt.cases.split(",")
    unknown = [c for c in chosen if c not in CASES]
    if unknown:
        sys.exit(f"runtime_error.py: unknown case(s) {', '.join(unknown)} (the cases: {', '.join(CASES)})")
    os.makedirs(out, exist_ok=True)
    subprocess.run([os.path.join(HERE, "build.sh"), "release", "wavesph"], check=True, stdout=subprocess.DEVNULL)
    points = []
    for name in chosen:
        case = CASES[name]
        for resolution in case.resolutions:
            for knobs in variants(resolution, case.knobs_at, case.factorial):
                p = point(out, name, resolution, knobs, threads, opt.reuse)
                print(", ".join(f"{k} {p[k]}" for k in FIELDS), flush=True)
                points.append(p)
        if name == "case08":
            case08_errors(points, case.label(case.resolutions[-1]))
    targets = [out] + ([os.path.join(ROOT, "notes")] if opt.notes else [])
    for d in targets:
        with open(os.path.join(d, "runtime_error.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(points)
        plot(points, os.path.join(d, "runtime_error.png"))
    for case, key, title in PANELS:
        pts = [p for p in points if p["case"] == case and p["status"] == "ok" and p[key] != ""]
        if pts:
            print(f"Pareto front, {title}: " + "; ".join(
                f"{p['resolution']} {knob_tag({k: p[k] for k in SHIPPED if p[k] != SHIPPED[k]})} "
                f"({p['wall_s']} s, {p[key]} %)" for p in pareto(pts, key)))
    for p in points:
        if p["status"] != "ok":
            print(f"FAILED: {p['case']} {p['resolution']} {knob_tag({k: p[k] for k in SHIPPED if p[k] != SHIPPED[k]})}:"
                  f" {p['status']}")


if __name__ == "__main__":
    main()
