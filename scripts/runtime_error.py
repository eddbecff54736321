#!/usr/bin/python3
"""Run time against error: the knobs that trade one for the other, each point a run with its wall time
and its error against reference data, and the Pareto front drawn: "fast and accurate" is decided here,
and a faster default must not be less accurate on it (notes/performance.md).

Each case over three resolutions × integrator (predictor–corrector, the shipped one; Verlet with one force
evaluation a step) × CFL (0.2, the shipped one; 0.3):
- the dam break (cases/dam_break.toml, to T = t√(2g/a) = 3.4) at a/20, a/30, a/40 (the shipped one); errors
  as scripts/dam_break_figures.py measures them: the largest |relative error| of the surge front against
  Martin & Moyce (1952) from T = 2 (first panel), and of the column height (second);
- the still tank (cases/still_tank.toml, 2 s) at dx = 20, 10 (the shipped one) and 6.7 mm; the error as
  tests/regression/test_still_tank.cpp measures it: the largest |P − ρg(d + dx/2 − z)| over layers dx thick
  in the middle of the tank, in % of ρgd (first panel).
The wall time is the run's own (log.txt, the time loop with its output), on the threads given.

Writes OUT/runtime_error.csv (error_pct: the first panel's error, second_error_pct the second's) and, with --notes, notes/runtime_error.csv and notes/runtime_error.png.

Usage: scripts/runtime_error.py [OUT=runs/runtime_error] [--threads N=2] [--notes]"""
import argparse
import csv
import glob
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
from plot_run import DATA, dam_break_geometry, dam_break_series, read_csv  # noqa: E402

A = 0.05715  # the dam break's a [m]
END = 0.1835  # T = 3.4 [s]
INTEGRATORS = ("predictor_corrector", "verlet")
CFLS = (0.2, 0.3)
FIELDS = ["case", "resolution", "integrator", "cfl", "fluid_particles", "steps", "wall_s", "threads",
          "error_pct", "second_error_pct", "shipped"]


def run_case(case, run, threads, sets):
    done = subprocess.run([os.path.join(ROOT, "build/release/wavesph"), "run", os.path.join(ROOT, "cases", case),
                           "-o", run, "--overwrite", "--threads", str(threads)]
                          + [a for s in sets for a in ("--set", s)],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"runtime_error.py: the run {run} failed (status {done.returncode}):\n{done.stderr[-2000:]}")


def still_tank_point(out, dx, integrator, cfl, threads):
    run = os.path.join(out, f"still_tank_dx{dx * 1e3:.1f}mm_{integrator}_cfl{cfl}")
    run_case("still_tank.toml", run, threads, [f"resolution.dx={dx}", f"numerics.integrator={integrator}",
                                                f"numerics.cfl={cfl}", "output.snapshot_interval=1.0"])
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
    steps, wall, used = run_cost(run)
    n_fluid = int(read_csv(os.path.join(run, "series", "diagnostics.csv"))["n_fluid"][0])
    return {"case": "still_tank", "resolution": f"{dx * 1e3:.1f} mm", "integrator": integrator, "cfl": cfl,
            "fluid_particles": n_fluid, "steps": steps, "wall_s": wall, "threads": used,
            "error_pct": round(100 * worst, 3), "second_error_pct": "",
            "shipped": int((dx, integrator, cfl) == (0.01, "predictor_corrector", 0.2))}


def dam_break_point(out, n, integrator, cfl, threads):
    run = os.path.join(out, f"dam_break_a{n}_{integrator}_cfl{cfl}")
    run_case("dam_break.toml", run, threads, [f"resolution.dx={A / n}", f"numerics.integrator={integrator}",
                                               f"numerics.cfl={cfl}", "output.snapshot_interval=0.002",
                                               "output.series_interval=0.001", f"time.end={END}"])
    with open(os.path.join(run, "case.toml"), "rb") as f:
        case = tomllib.load(f)
    a, x0, dx = dam_break_geometry(case)
    T, Z, tau, eta = dam_break_series(run, a, x0, dx)
    mm = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    mh = read_csv(os.path.join(DATA, "martin_moyce_1952_n2_height.csv"))
    late = mm["T"] >= 2
    front = np.nanmax(np.abs(relative_errors(T, Z, mm["T"], mm["Z"])[late]))
    height = np.nanmax(np.abs(relative_errors(tau, eta, mh["tau"], mh["eta"])))
    steps, wall, used = run_cost(run)
    d = read_csv(os.path.join(run, "series", "diagnostics.csv"))
    return {"case": "dam_break", "resolution": f"a/{n}", "integrator": integrator, "cfl": cfl,
            "fluid_particles": int(d["n_fluid"][0]), "steps": steps, "wall_s": wall, "threads": used,
            "error_pct": round(float(front), 2), "second_error_pct": round(float(height), 2),
            "shipped": int((n, integrator, cfl) == (40, "predictor_corrector", 0.2))}


def pareto(points, key):
    """The points no other point beats in both wall time and error (by key), in order of wall time."""
    ordered = sorted(points, key=lambda p: (p["wall_s"], p[key]))
    front, best = [], np.inf
    for p in ordered:
        if p[key] < best:
            front.append(p)
            best = p[key]
    return front


PANELS = {"dam_break": (("error_pct", "dam break: surge front, T ≥ 2, against Martin & Moyce [%]"),
                        ("second_error_pct", "dam break: column height against Martin & Moyce [%]")),
          "still_tank": (("error_pct", "still tank: pressure against ρg(d − z′), of ρgd [%]"),)}


def plot(points, path):
    cases = [c for c in PANELS if any(p["case"] == c for p in points)]
    fig, axes = plt.subplots(len(cases), 2, figsize=(12, 5 * len(cases)), squeeze=False)
    markers = {"predictor_corrector": "o", "verlet": "s"}
    for row, case in zip(axes, cases):
        pts = [p for p in points if p["case"] == case]
        colours = {r: f"C{k}" for k, r in enumerate(dict.fromkeys(p["resolution"] for p in pts))}
        for ax, (key, title) in zip(row, PANELS[case]):
            for p in pts:
                ax.plot(p["wall_s"], p[key], markers[p["integrator"]], ms=8, color=colours[p["resolution"]],
                        mfc="none" if p["cfl"] == 0.3 else colours[p["resolution"]])
                if p["shipped"]:
                    ax.plot(p["wall_s"], p[key], "*", ms=18, color="k", mfc="none")
            f = pareto(pts, key)
            ax.plot([p["wall_s"] for p in f], [p[key] for p in f], "k--", lw=1)
            ax.set_xscale("log")
            ax.set_xlabel("wall time [s]")
            ax.set_ylabel("largest |error| [%]")
            ax.set_title(title, fontsize=10)
        handles = [plt.Line2D([], [], ls="", marker="o", color=c, label=r) for r, c in colours.items()]
        handles += [plt.Line2D([], [], ls="", marker="o", color="grey", label="predictor–corrector"),
                    plt.Line2D([], [], ls="", marker="s", color="grey", label="Verlet"),
                    plt.Line2D([], [], ls="", marker="o", color="grey", mfc="none", label="CFL 0.3 (open)"),
                    plt.Line2D([], [], ls="", marker="*", ms=14, color="k", mfc="none", label="shipped default"),
                    plt.Line2D([], [], ls="--", color="k", label="Pareto front")]
        row[0].legend(handles=handles, fontsize=8)
        if len(PANELS[case]) < 2:
            row[1].axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", default=os.path.join(ROOT, "runs", "runtime_error"),
                        help="directory of the runs and the CSV (default runs/runtime_error)")
    parser.add_argument("--threads", type=int, default=2, help="threads of each run (default 2)")
    parser.add_argument("--notes", action="store_true", help="also write notes/runtime_error.{csv,png}")
    opt = parser.parse_args()
    out, threads = opt.out, opt.threads
    os.makedirs(out, exist_ok=True)
    subprocess.run([os.path.join(HERE, "build.sh")], check=True, stdout=subprocess.DEVNULL)
    points = []
    grid = [(dam_break_point, n) for n in (20, 30, 40)] + [(still_tank_point, dx) for dx in (0.02, 0.01, 0.0067)]
    for point, resolution in grid:
        for integrator in INTEGRATORS:
            for cfl in CFLS:
                p = point(out, resolution, integrator, cfl, threads)
                print(", ".join(f"{k} {p[k]}" for k in FIELDS), flush=True)
                points.append(p)
    targets = [out] + ([os.path.join(ROOT, "notes")] if opt.notes else [])
    for d in targets:
        with open(os.path.join(d, "runtime_error.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(points)
        plot(points, os.path.join(d, "runtime_error.png"))
    for case, panels in PANELS.items():
        for key, title in panels:
            print(f"Pareto front, {title}: " + "; ".join(
                f"{p['resolution']} {p['integrator']} CFL {p['cfl']} ({p['wall_s']} s, {p[key]} %)"
                for p in pareto([p for p in points if p["case"] == case], key)))


if __name__ == "__main__":
    main()
