#!/usr/bin/python3
"""Figures of dam-break runs (notes/dam_break.md): the surge front's relative error against
Martin & Moyce (1952) and Koshizuka & Oka (1996), the column height's against Martin & Moyce, and the
first fall of the column's centre of mass against the incompressible release (when the series starts at
t = 0 and reaches 30 ms), and the run time against those errors (from each run's log.txt). The measures are
those of tests/regression/test_dam_break.cpp.

Usage: dam_break_figures.py RUN_DIR...   (one column per run)"""
import os
import re
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import DATA, G, dam_break_geometry, dam_break_series, read_csv  # noqa: E402

T_FALL = 0.03  # [s], as in the test


def bed_share():
    """The share of the column's weight the bed holds at t = 0+ (potential flow, test_dam_break.cpp)."""
    n = np.arange(50)
    return 8 / np.pi**3 * np.sum(np.tanh((2 * n + 1) * np.pi) / (2 * n + 1.0) ** 3)


def relative_errors(x, y, at, ref):
    """(y(at) − ref)/ref in %, NaN outside the run's range."""
    ok = np.isfinite(y)
    v = np.interp(at, x[ok], y[ok], left=np.nan, right=np.nan) if ok.any() else np.full(len(at), np.nan)
    return 100 * (v - ref) / ref


def run_cost(run):
    """(steps, wall seconds, threads) from the last "done:" line of the run's log, or None."""
    done = None
    with open(os.path.join(run, "log.txt")) as f:
        for line in f:
            m = re.match(r"done: t = \S+ s, (\d+) steps in (\S+) s \(.*, (\d+) threads?\)", line)
            done = (int(m[1]), float(m[2]), int(m[3])) if m else done
    return done


def table(title, key, points, columns):
    print(f"\n{title}\n")
    print(f"| {key} | experiment | " + " | ".join(name for name, _ in columns) + " |")
    print("|---|---|" + "---|" * len(columns))
    for i, (k, ref) in enumerate(points):
        cells = " | ".join("—" if np.isnan(e[i]) else f"{e[i]:+.1f} %" for _, e in columns)
        print(f"| {k:.2f} | {ref:.2f} | {cells} |")


def main():
    runs = sys.argv[1:]
    if not runs:
        sys.exit(__doc__)
    mm = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    ko = read_csv(os.path.join(DATA, "koshizuka_oka_1996.csv"))
    mh = read_csv(os.path.join(DATA, "martin_moyce_1952_n2_height.csv"))
    front_mm, front_ko, height, fall, cost = [], [], [], [], []
    for run in runs:
        with open(os.path.join(run, "case.toml"), "rb") as f:
            case = tomllib.load(f)
        a, x0, dx = dam_break_geometry(case)
        name = f"{os.path.basename(os.path.normpath(run))} (a/{a / dx:.0f})"
        T, Z, tau, eta = dam_break_series(run, a, x0, dx)
        front_mm.append((name, relative_errors(T, Z, mm["T"], mm["Z"])))
        front_ko.append((name, relative_errors(T, Z, ko["T"], ko["Z"])))
        height.append((name, relative_errors(tau, eta, mh["tau"], mh["eta"])))
        d = read_csv(os.path.join(run, "series", "diagnostics.csv"))
        r = np.nan
        if d["t"][0] == 0 and d["t"][-1] >= T_FALL:
            z_cm = d["e_pot"] / (d["mass"] * G)
            ideal = 0.5 * (1 - bed_share()) * G * T_FALL**2
            r = (z_cm[0] - np.interp(T_FALL, d["t"], z_cm)) / ideal
            fall.append((name, r))
        late = mm["T"] >= 2
        cost.append((name, int(d["n_fluid"][0]), run_cost(run), np.nanmax(np.abs(front_mm[-1][1][late])),
                     np.nanmax(np.abs(height[-1][1])), 100 * abs(r - 1)))
    table("Surge front Z against Martin & Moyce (1952)", "T", zip(mm["T"], mm["Z"]), front_mm)
    table("Surge front Z against Koshizuka & Oka (1996)", "T", zip(ko["T"], ko["Z"]), front_ko)
    table("Column height η against Martin & Moyce (1952)", "τ", zip(mh["tau"], mh["eta"]), height)
    if fall:
        print(f"\nFall of the centre of mass at t = {1e3 * T_FALL:.0f} ms over the incompressible release "
              f"(bed share {bed_share():.4f}):\n")
        for name, r in fall:
            print(f"- {name}: {r:.3f}")
    print("\nRun time against error (largest |error| against M&M: front from T = 2, column height; the fall's "
          "error at 30 ms):\n")
    print("| run | fluid particles | steps | wall [s] | threads | front, T ≥ 2 | height | fall |")
    print("|---|---|---|---|---|---|---|---|")
    for name, n, c, ef, eh, er in cost:
        steps, wall, threads = c if c else ("—", "—", "—")
        print(f"| {name} | {n} | {steps} | {wall} | {threads} | {ef:.1f} % | {eh:.1f} % | "
              + ("—" if np.isnan(er) else f"{er:.1f} %") + " |")


if __name__ == "__main__":
    main()
