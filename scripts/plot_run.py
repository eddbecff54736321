#!/usr/bin/python3
"""Plots of a run directory: diagnostics, the last snapshot, the gauges and the paddle when there are
some, and for a dam break the comparison with Martin & Moyce (1952) and Koshizuka & Oka (1996). Usage: plot_run.py RUN_DIR  (writes RUN_DIR/plots/)."""
import glob
import os
import sys
import tomllib

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")
G = 9.81


def read_csv(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    return np.genfromtxt(lines, delimiter=",", names=True)


def plot_diagnostics(run, out):
    d = read_csv(os.path.join(run, "series", "diagnostics.csv"))
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    ax[0, 0].plot(d["t"], d["e_kin"])
    ax[0, 0].set_ylabel("kinetic energy [J/m]")
    ax[0, 1].plot(d["t"], d["e_pot"] - d["e_pot"][0] + d["e_kin"] - d["e_kin"][0])
    ax[0, 1].set_ylabel("change of kinetic + potential energy [J/m]")
    ax[1, 0].plot(d["t"], d["rho_min"], label="min")
    ax[1, 0].plot(d["t"], d["rho_max"], label="max")
    ax[1, 0].set_ylabel("density [kg/m³]")
    ax[1, 0].legend()
    ax[1, 1].plot(d["t"], d["dt"])
    ax[1, 1].set_ylabel("time step [s]")
    for a in ax[1]:
        a.set_xlabel("t [s]")
    fig.suptitle(os.path.basename(os.path.normpath(run)))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "diagnostics.png"), dpi=90)


def snapshots(run):
    return sorted(glob.glob(os.path.join(run, "snapshots", "snapshot_*.h5")))


def plot_last_snapshot(run, out):
    snaps = snapshots(run)
    if not snaps:
        return
    with h5py.File(snaps[-1]) as f:
        x, z, p, kind, t = f["x"][:], f["z"][:], f["p"][:], f["kind"][:], f.attrs["time"]
    fluid = kind == 0
    fig, ax = plt.subplots(figsize=(10, 5))
    sc = ax.scatter(x[fluid], z[fluid], c=p[fluid], s=2, cmap="viridis")
    ax.plot(x[~fluid], z[~fluid], "k.", ms=1)
    fig.colorbar(sc, ax=ax, label="pressure [Pa]")
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.3f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "particles.png"), dpi=90)


def dam_break_geometry(case):
    """The column's half-width a and its centre line x0 (the experiment's back wall), and dx."""
    fluid = case["geometry"]["fluid"][0]
    lo, hi = fluid["min"][0], fluid["max"][0]
    return 0.5 * (hi - lo), 0.5 * (hi + lo), case["resolution"]["dx"]


def dam_break_series(run, a, x0, dx):
    """The measures of tests/regression/test_dam_break.cpp: the surge front Z(T) (the rightmost fluid
    particle from the centre line, over a; T = t√(2g/a)) and the column height η(τ) (the highest fluid
    particle within dx of the centre line, over 2a; τ = t√(g/a), from the snapshots)."""
    d = read_csv(os.path.join(run, "series", "diagnostics.csv"))
    T, Z = d["t"] * np.sqrt(2 * G / a), (d["x_max"] - x0) / a
    tau, eta = [], []
    for s in snapshots(run):
        with h5py.File(s) as f:
            x, z, kind = f["x"][:], f["z"][:], f["kind"][:]
            sel = (kind == 0) & (np.abs(x - x0) < dx)
            tau.append(f.attrs["time"] * np.sqrt(G / a))
            eta.append(z[sel].max() / (2 * a) if sel.any() else np.nan)
    return T, Z, np.array(tau), np.array(eta)


def plot_dam_break(run, out, a, x0, dx):
    """a: the column's half-width (M&M's column width), x0: the back wall (the symmetric column's centre line)."""
    T, Z, tau, eta = dam_break_series(run, a, x0, dx)
    mm = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    ko = read_csv(os.path.join(DATA, "koshizuka_oka_1996.csv"))
    mh = read_csv(os.path.join(DATA, "martin_moyce_1952_n2_height.csv"))
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    ax[0].plot(T, Z, label="wavesph")
    ax[0].plot(mm["T"], mm["Z"], "o", label="Martin & Moyce 1952")
    ax[0].plot(ko["T"], ko["Z"], "s", mfc="none", label="Koshizuka & Oka 1996")
    ax[0].set_xlabel("T = t √(2g/a)")
    ax[0].set_ylabel("Z = x_front / a")
    ax[0].set_xlim(0, 3.6)
    ax[0].legend()
    ax[1].plot(tau, eta, "-", label="wavesph")
    ax[1].plot(mh["tau"], mh["eta"], "o", label="Martin & Moyce 1952")
    ax[1].set_xlabel("τ = t √(g/a)")
    ax[1].set_ylabel("η = H_column / 2a")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dam_break.png"), dpi=90)


def plot_flume(run, out, case):
    """Gauge elevations beside the target wave height, and the paddle's motion and absorption."""
    series = os.path.join(run, "series")
    have_gauges = os.path.exists(os.path.join(series, "gauges.csv"))
    have_paddle = os.path.exists(os.path.join(series, "paddle.csv"))
    if not (have_gauges or have_paddle):
        return
    fig, ax = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    if have_gauges:
        g = read_csv(os.path.join(series, "gauges.csv"))
        for name in g.dtype.names[1:]:
            ax[0].plot(g["t"], g[name], lw=0.8, label=name)
        H = case.get("wavemaker", {}).get("height")
        if H:
            for y in (H / 2, -H / 2):
                ax[0].axhline(y, color="k", ls=":", lw=0.8)
        ax[0].set_ylabel("η [m]  (dotted: ±H/2)")
        ax[0].legend(ncol=6, fontsize=8)
    if have_paddle:
        p = read_csv(os.path.join(series, "paddle.csv"))
        ax[1].plot(p["t"], p["position"], label="position X [m]")
        ax[1].plot(p["t"], p["absorption_velocity"], label="absorption velocity U_c [m/s]")
        ax[1].plot(p["t"], p["eta_paddle"], lw=0.8, label="η at the paddle [m]")
        ax[1].plot(p["t"], p["eta_target"], lw=0.8, ls="--", label="η target [m]")
        ax[1].legend(ncol=4, fontsize=8)
    ax[1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "flume.png"), dpi=90)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    out = os.path.join(run, "plots")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(run, "case.toml"), "rb") as f:
        case = tomllib.load(f)
    plot_diagnostics(run, out)
    plot_last_snapshot(run, out)
    plot_flume(run, out, case)
    if case["case"]["name"] == "dam_break":
        plot_dam_break(run, out, *dam_break_geometry(case))
    print(f"plots in {out}/")


if __name__ == "__main__":
    main()
