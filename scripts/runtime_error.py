#!/usr/bin/python3
"""Run time against error: the knobs that trade one for the other, each point a run with its wall time
and its error against reference data, and the Pareto front drawn: "fast and accurate" is decided here,
and a faster default must not be less accurate on it (notes/performance.md).

The dam break (cases/dam_break.toml, to T = t√(2g/a) = 3.4): resolutions a/20, a/30, a/40 (the shipped
one) × integrator (predictor–corrector, the shipped one; Verlet with one force evaluation a step) × CFL
(0.2, the shipped one; 0.3). Errors as scripts/dam_break_figures.py measures them: the largest |relative
error| of the surge front against Martin & Moyce (1952) from T = 2, and of the column height. The wall
time is the run's own (log.txt, the time loop with its output), on the threads given.

Writes OUT/runtime_error.csv and, with --notes, notes/runtime_error.csv and notes/runtime_error.png.

Usage: scripts/runtime_error.py [OUT=runs/runtime_error] [--threads N=2] [--notes]"""
import csv
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from dam_break_figures import relative_errors, run_cost  # noqa: E402
from plot_run import DATA, dam_break_geometry, dam_break_series, read_csv  # noqa: E402

A = 0.05715  # the dam break's a [m]
END = 0.1835  # T = 3.4 [s]
RESOLUTIONS = (20, 30, 40)
INTEGRATORS = ("predictor_corrector", "verlet")
CFLS = (0.2, 0.3)
SHIPPED = (40, "predictor_corrector", 0.2)
FIELDS = ["case", "resolution", "integrator", "cfl", "fluid_particles", "steps", "wall_s", "threads",
          "front_error_pct", "height_error_pct", "shipped"]


def dam_break_point(out, n, integrator, cfl, threads):
    import tomllib

    name = f"dam_break_a{n}_{integrator}_cfl{cfl}"
    run = os.path.join(out, name)
    done = subprocess.run([os.path.join(ROOT, "build/release/wavesph"), "run", os.path.join(ROOT, "cases/dam_break.toml"),
                           "-o", run, "--overwrite", "--threads", str(threads), "--set", f"resolution.dx={A / n}",
                           "--set", f"numerics.integrator={integrator}", "--set", f"numerics.cfl={cfl}",
                           "--set", "output.snapshot_interval=0.002", "--set", "output.series_interval=0.001",
                           "--set", f"time.end={END}"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"runtime_error.py: the run {run} failed (status {done.returncode}):\n{done.stderr[-2000:]}")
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
            "front_error_pct": round(float(front), 2), "height_error_pct": round(float(height), 2),
            "shipped": int((n, integrator, cfl) == SHIPPED)}


def pareto(points, key):
    """The points no other point beats in both wall time and error (by key), in order of wall time."""
    ordered = sorted(points, key=lambda p: (p["wall_s"], p[key]))
    front, best = [], np.inf
    for p in ordered:
        if p[key] < best:
            front.append(p)
            best = p[key]
    return front


def plot(points, path):
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    markers = {"predictor_corrector": "o", "verlet": "s"}
    for ax, key, title in ((axes[0], "front_error_pct", "surge front, T ≥ 2"),
                           (axes[1], "height_error_pct", "column height")):
        for p in points:
            ax.plot(p["wall_s"], p[key], markers[p["integrator"]], ms=8, mfc="none" if p["cfl"] == 0.3 else None,
                    color={"a/20": "C0", "a/30": "C1", "a/40": "C2"}[p["resolution"]])
            if p["shipped"]:
                ax.plot(p["wall_s"], p[key], "*", ms=18, color="k", mfc="none")
        f = pareto(points, key)
        ax.plot([p["wall_s"] for p in f], [p[key] for p in f], "k--", lw=1)
        ax.set_xscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("largest |error| against Martin & Moyce [%]")
        ax.set_title(f"dam break: {title}")
    handles = [plt.Line2D([], [], ls="", marker="o", color="C0", label="a/20"),
               plt.Line2D([], [], ls="", marker="o", color="C1", label="a/30"),
               plt.Line2D([], [], ls="", marker="o", color="C2", label="a/40"),
               plt.Line2D([], [], ls="", marker="o", color="grey", label="predictor–corrector"),
               plt.Line2D([], [], ls="", marker="s", color="grey", label="Verlet"),
               plt.Line2D([], [], ls="", marker="o", color="grey", mfc="none", label="CFL 0.3 (open)"),
               plt.Line2D([], [], ls="", marker="*", ms=14, color="k", mfc="none", label="shipped default"),
               plt.Line2D([], [], ls="--", color="k", label="Pareto front")]
    axes[1].legend(handles=handles, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if "-h" in sys.argv or "--help" in sys.argv:
        print(__doc__)
        return
    threads = 2
    if "--threads" in sys.argv:
        threads = int(sys.argv[sys.argv.index("--threads") + 1])
        args = [a for a in args if a != str(threads)]
    out = args[0] if args else os.path.join(ROOT, "runs", "runtime_error")
    os.makedirs(out, exist_ok=True)
    subprocess.run([os.path.join(HERE, "build.sh")], check=True, stdout=subprocess.DEVNULL)
    points = []
    for n in RESOLUTIONS:
        for integrator in INTEGRATORS:
            for cfl in CFLS:
                p = dam_break_point(out, n, integrator, cfl, threads)
                print(", ".join(f"{k} {p[k]}" for k in FIELDS), flush=True)
                points.append(p)
    targets = [out] + ([os.path.join(ROOT, "notes")] if "--notes" in sys.argv else [])
    for d in targets:
        with open(os.path.join(d, "runtime_error.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(points)
        plot(points, os.path.join(d, "runtime_error.png"))
    for key in ("front_error_pct", "height_error_pct"):
        print(f"Pareto front ({key}): " + "; ".join(
            f"{p['resolution']} {p['integrator']} CFL {p['cfl']} ({p['wall_s']} s, {p[key]} %)"
            for p in pareto(points, key)))


if __name__ == "__main__":
    main()
