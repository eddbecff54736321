#!/usr/bin/python3
"""Plots of `wavesph analyze` reports (PNG). `wavesph analyze` runs this script itself (it is compiled into
the executable); run it by hand to redraw the plots of existing reports.

Usage: analyze_plots.py DIR... [--sweep OUT]

For each run directory DIR (after `wavesph analyze DIR`), into DIR/report/ (those of the series the run has:
a run without a caisson has no force plots):
  force.png             the caisson force, raw and filtered, with F1 and F2 of every wave marked, and a
                        close-up of the waves around the largest F1
  gauges.png            the free-surface elevation at each gauge
  pressure_probes.png   the pressure at each pressure probe
  pressure_F1.png       the pressure profile P_e(z) on the caisson face at the instant of every F1
  impact_particles.png  the particles near the caisson coloured by pressure, in the snapshot nearest the
                        largest F1 (needs h5py and snapshots; the run writes snapshots/max_force.h5 at
                        its largest force)
With --sweep OUT (after `wavesph analyze DIR1 DIR2 ...`), into OUT/: sweep_depth.png and sweep_height.png,
the force maxima against depth (runs of one wave height) and against wave height (runs of one depth), and
sweep_incident.png, each run's incident wave against its target (first harmonic and crest-to-trough).

Only reads what analyze wrote (report/*.csv, report/summary.json) and the run's series: no analysis here.
"""
import csv
import glob
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:
    print(f"analyze_plots.py: {e} (Debian: apt-get install python3-numpy python3-matplotlib)", file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    """Columns of a numeric CSV with a header row, as 1-D arrays (nan for absent values), in time order
    when there is a column t. A run's own series may hold a half-written last line (skipped) and the rows
    a resumed run wrote again (drawn over each other); the report's files hold neither."""
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="", comments="#", invalid_raise=False)
    cols = {name: np.atleast_1d(data[name]) for name in data.dtype.names}
    if "t" in cols:
        order = np.argsort(cols["t"], kind="stable")
        cols = {name: v[order] for name, v in cols.items()}
    return cols


def optional_csv(path):
    """read_csv(path), or None when the run has no such file."""
    return read_csv(path) if os.path.exists(path) else None


def save(fig, out, name, tight_bbox=False):
    """tight_bbox: the saved figure takes in what lies outside the axes (a legend below them)."""
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=90, bbox_inches="tight" if tight_bbox else None)
    plt.close(fig)


def summary(run):
    with open(os.path.join(run, "report", "summary.json")) as f:
        return json.load(f)


def mark_peaks(ax, waves, t_from):
    counted = waves["counted"] > 0
    for sel, style in ((counted, dict()), (~counted, dict(alpha=0.35))):
        ax.plot(waves["t_F1"][sel], waves["F1"][sel], "v", color="tab:red", ms=6, **style,
                label="F1" if sel is counted else None)
        ax.plot(waves["t_F2"][sel], waves["F2"][sel], "o", color="tab:green", ms=5, mfc="none", **style,
                label="F2" if sel is counted else None)
    ax.axvline(t_from, color="k", lw=0.8, ls=":")


def plot_force(run, s, out):
    if s["force"] is None:
        return
    force = read_csv(os.path.join(run, "report", "force.csv"))
    waves = read_csv(os.path.join(run, "report", "waves.csv"))
    t_from, T = s["method"]["t_from"], s["wave"]["period"]
    fig, axes = plt.subplots(2, 1, figsize=(12, 7))
    counted = waves["counted"] > 0
    i_max = int(np.nanargmax(np.where(counted, waves["F1"], np.nan)))
    t_max = waves["t_F1"][i_max]
    for ax, window in zip(axes, (None, (t_max - 1.5 * T, t_max + 1.5 * T))):
        ax.plot(force["t"], force["force_cv"], color="0.7", lw=0.6, label="control volume, raw")
        ax.plot(force["t"], force["force_cv_filtered"], color="tab:blue", lw=1.2, label="control volume, filtered")
        if "force_wall_filtered" in force:
            ax.plot(force["t"], force["force_wall_filtered"], color="tab:orange", lw=0.9, ls="--",
                    label="wall reaction, filtered")
        mark_peaks(ax, waves, t_from)
        if window:
            ax.set_xlim(*window)
            for a, b in zip(waves["t_start"][::2], waves["t_end"][::2]):  # every other wave shaded
                ax.axvspan(a, b, color="0.5", alpha=0.08, lw=0)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("horizontal force [N/m]")
    axes[0].legend(loc="upper left", fontsize=8, ncol=5)
    F1 = s["force"]["cv"]["F1"]
    F2 = s["force"]["cv"]["F2"]

    def fmt(x):
        return "—" if x is None else f"{x:.0f}"

    axes[0].set_title(f"{s['run']['name']}: F1 mean {fmt(F1['mean'])}, max {fmt(F1['max'])} N/m ({F1['count']} waves); "
                      f"F2 mean {fmt(F2['mean'])} N/m ({F2['count']} waves), from t = {t_from:g} s")
    axes[1].set_title("the waves around the largest F1", fontsize=9)
    save(fig, out, "force.png")


def plot_gauges(run, s, out):
    g = optional_csv(os.path.join(run, "series", "gauges.csv"))
    if g is None:
        return
    names = [n for n in g if n != "t"]
    fig, axes = plt.subplots(len(names), 1, figsize=(12, 1.9 * len(names) + 0.6), sharex=True, squeeze=False)
    heights = {x["name"]: x for x in s["gauges"]}
    for ax, name in zip(axes[:, 0], names):
        ax.plot(g["t"], g[name], lw=0.8)
        h = heights.get(name, {})
        label = name if h.get("H_mean") is None else f"{name}: H = {h['H_mean']:.4f} m ({h['count']} waves)"
        ax.set_ylabel("η [m]")
        ax.text(0.01, 0.9, label, transform=ax.transAxes, va="top", fontsize=9)
        if s["wave"] is not None:
            ax.axvline(s["method"]["t_from"], color="k", lw=0.8, ls=":")
    axes[-1, 0].set_xlabel("t [s]")
    target = f" (target H = {s['wave']['height']:g} m)" if s["wave"] is not None else f" (η = z_s − d, d = {s['fluid']['depth']:g} m)"
    axes[0, 0].set_title(f"{s['run']['name']}: free surface at the gauges{target}")
    save(fig, out, "gauges.png")


def plot_pressure_probes(run, s, out):
    p = optional_csv(os.path.join(run, "series", "pressure_probes.csv"))
    if p is None:
        return
    peaks = {x["name"]: x for x in s["pressure_probes"]}
    names = [n for n in p if n != "t"]
    rho_g_d = s["fluid"]["rho0"] * s["fluid"]["gravity"] * s["fluid"]["depth"]
    fig, axes = plt.subplots(len(names), 1, figsize=(12, 1.9 * len(names) + 0.6), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        ax.plot(p["t"], p[name], lw=0.8)
        k = peaks.get(name)
        if k:
            ax.plot([k["t_max"]], [k["p_max"]], "v", color="tab:red", ms=6)
            label = (f"{name} at (x, z) = ({k['x']:g}, {k['z']:g}) m: max {k['p_max']:.0f} Pa "
                     f"= {k['p_max'] / rho_g_d:.2f} ρ0gd at t = {k['t_max']:.4g} s")
        else:
            label = name
        ax.set_ylabel("P [Pa]")
        ax.text(0.01, 0.9, label, transform=ax.transAxes, va="top", fontsize=9)
    axes[-1, 0].set_xlabel("t [s]")
    axes[0, 0].set_title(f"{s['run']['name']}: pressure at the probes (ρ0 g d = {rho_g_d:.0f} Pa)")
    save(fig, out, "pressure_probes.png")


def plot_pressure(run, s, out):
    p = optional_csv(os.path.join(run, "report", "pressure_F1.csv"))
    if p is None:
        return
    z = p["z"]
    rho_g = s["fluid"]["rho0"] * s["fluid"]["gravity"]
    fig, ax = plt.subplots(figsize=(6, 6))
    for name in (n for n in p if n != "z"):
        ax.plot(p[name], z, color="tab:blue", lw=0.6, alpha=0.5)
    big = s["pressure_at_largest_F1"]
    if big:
        ax.plot(big["p"], big["z"], color="tab:red", lw=2, label=f"largest F1 (wave {big['wave']}, t = {big['t']:.2f} s)")
    swl = s["fluid"]["z_swl"]
    zz = np.linspace(z.min(), max(z.max(), swl), 100)
    ax.plot(rho_g * np.clip(swl - zz, 0, None), zz, "k--", lw=1, label="hydrostatic, still water")
    ax.axhline(swl, color="0.5", lw=0.6)
    ax.set_ylim(z.min() - 0.02, z.max() + 0.02)
    ax.set_xlabel("P_e [Pa] (filtered)")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{s['run']['name']}: pressure on the caisson face at every F1", fontsize=10)
    ax.legend(fontsize=8)
    save(fig, out, "pressure_F1.png")


def plot_impact_particles(run, s, out):
    if s["force"] is None:
        return
    # The periodic snapshots and the one the run wrote at its largest force (snapshots/max_force.h5).
    snaps = sorted(glob.glob(os.path.join(run, "snapshots", "snapshot_*.h5")))
    snaps += glob.glob(os.path.join(run, "snapshots", "max_force.h5"))
    big = s["pressure_at_largest_F1"]
    if not snaps:
        return
    try:
        import h5py
    except ImportError:
        print("analyze_plots.py: impact_particles.png skipped: no h5py", file=sys.stderr)
        return
    waves = read_csv(os.path.join(run, "report", "waves.csv"))
    counted = waves["counted"] > 0
    t_f1 = big["t"] if big else waves["t_F1"][int(np.nanargmax(np.where(counted, waves["F1"], np.nan)))]
    times = []
    for path in snaps:
        with h5py.File(path) as f:
            times.append(f.attrs["time"])
    k = int(np.argmin(np.abs(np.array(times) - t_f1)))
    with h5py.File(snaps[k]) as f:
        x, z, p, kind = f["x"][:], f["z"][:], f["p"][:], f["kind"][:]
    fluid = kind == 0
    bw = s.get("breakwater") or {}
    x_face = bw.get("caisson_face_x") or (x[fluid].max() if fluid.any() else x.max())
    z_top = (bw.get("caisson_crest_z") or s["fluid"]["z_swl"]) + 0.25
    near = (x > x_face - 0.6) & (x < x_face + 0.3) & (z < z_top)
    fig, ax = plt.subplots(figsize=(9, 5))
    sc = ax.scatter(x[near & fluid], z[near & fluid], c=p[near & fluid], s=4, cmap="viridis")
    ax.plot(x[near & ~fluid], z[near & ~fluid], "k.", ms=1.5)
    fig.colorbar(sc, ax=ax, label="p [Pa]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{s['run']['name']}: snapshot t = {times[k]:.3f} s, the largest F1 at t = {t_f1:.3f} s", fontsize=10)
    save(fig, out, "impact_particles.png")


def read_sweep(out):
    with open(os.path.join(out, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in r.items():
            if k not in ("run", "dir", "H_structure_method"):
                r[k] = float(v)
    return rows


def plot_sweep(out):
    rows = read_sweep(out)
    for fixed, varied, name, label in (("height", "depth", "sweep_depth.png", "d [m]"),
                                       ("depth", "height", "sweep_height.png", "H [m]")):
        groups = {}
        for r in rows:
            groups.setdefault(round(r[fixed], 6), []).append(r)
        groups = {k: sorted(v, key=lambda r: r[varied]) for k, v in groups.items()
                  if len({round(r[varied], 6) for r in v}) > 1}
        if not groups:
            continue
        fig, ax = plt.subplots(figsize=(8, 5))
        for key, g in sorted(groups.items()):
            x = np.array([r[varied] for r in g])
            tag = f"{fixed[0].upper() if fixed == 'height' else fixed[0]} = {key:g} m"
            for what, colour, marker in (("F1", "tab:red", "v"), ("F2", "tab:green", "o")):
                mean = np.array([r[f"{what}_mean"] for r in g])
                std = np.array([r[f"{what}_std"] for r in g])
                peak = np.array([r[f"{what}_max"] for r in g])
                ax.errorbar(x, mean, yerr=np.nan_to_num(std), color=colour, marker=marker, capsize=3,
                            label=f"{what} mean ± std, {tag}")
                ax.plot(x, peak, color=colour, marker="x", ls=":", label=f"{what} max, {tag}")
            for col, style, height in (("goda_F", "k--", "H"), ("takahashi_F", "k-.", "H"),
                                       ("goda_F_measured", "--", "H measured"),
                                       ("takahashi_F_measured", "-.", "H measured")):
                y = np.array([r.get(col, np.nan) for r in g])
                if np.isfinite(y).any():
                    colour = "k" if height == "H" else "tab:grey"
                    ax.plot(x, y, style.lstrip("k"), color=colour,
                            label=f"{col.split('_')[0].capitalize()} ({height}), {tag}")
        ax.set_xlabel(label)
        ax.set_ylabel("horizontal force [N/m]")
        ax.legend(fontsize=7)
        ax.set_title(f"Force maxima against {varied}", fontsize=10)
        save(fig, out, name)


def plot_sweep_incident(out):
    """The incident wave of each run against its target: the first-harmonic H_I / H, what the first harmonic
    of the steady wave of height H is (a correct wave's H_I / H), and the crest-to-trough height at the
    structure over H."""
    rows = read_sweep(out)
    if "H_I" not in rows[0] or not any(np.isfinite(r["H_I"]) for r in rows):
        return
    x = np.arange(len(rows))
    fig, ax = plt.subplots(figsize=(max(6, 0.85 * len(rows) + 1.5), 5))
    ax.axhline(1, color="k", lw=0.8)
    ax.plot(x, [r["H_I"] / r["height"] for r in rows], "o", color="tab:blue",
            label="H_I / H (first harmonic, separated at the gauges)")
    ax.plot(x, [r.get("first_harmonic_share_of_steady_wave", np.nan) for r in rows], "_", ms=16, mew=2,
            color="tab:blue", label="2E_1 / H of the steady wave of height H: a correct wave's H_I / H")
    steady = [r["H_structure"] / r["height"] if r["H_structure_method"] == "incident_steady" else np.nan
              for r in rows]
    ax.plot(x, steady, "^", color="tab:orange", label="crest-to-trough height of the steady wave with H_I, / H")
    for i, r in enumerate(rows):
        if not np.isfinite(r["H_I"]):
            ax.text(i, 0.99, "not separated", rotation=90, ha="center", va="top", fontsize=7, color="tab:grey")
    ax.set_xlim(-0.6, len(rows) - 0.4)
    ax.set_xticks(x)
    ax.set_xticklabels([f"{r['run']}\nd {r['depth']:g}\nH {r['height']:g}" for r in rows], fontsize=7)
    ax.set_ylabel("height / target H")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)
    ax.set_title("The wave reaching the structure against the target (d, H in m)", fontsize=10)
    save(fig, out, "sweep_incident.png", tight_bbox=True)


def main(argv):
    sweep = None
    if "--sweep" in argv:
        i = argv.index("--sweep")
        if i + 1 >= len(argv):
            print("analyze_plots.py: --sweep needs a directory", file=sys.stderr)
            return 2
        sweep = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if not argv and not sweep:
        print(__doc__, file=sys.stderr)
        return 2
    failed = 0
    for run in argv:
        out = os.path.join(run, "report")
        try:
            s = summary(run)
        except OSError as e:
            print(f"analyze_plots.py: {run}: no report ({e.strerror}): run `wavesph analyze {run}` first",
                  file=sys.stderr)
            failed = 1
            continue
        for plot in (plot_force, plot_gauges, plot_pressure_probes, plot_pressure, plot_impact_particles):
            try:
                plot(run, s, out)
            except Exception as e:  # one plot's failure must not cost the others
                print(f"analyze_plots.py: {run}: {plot.__name__}: {type(e).__name__}: {e}", file=sys.stderr)
                failed = 1
    if sweep:
        for plot in (plot_sweep, plot_sweep_incident):
            try:
                plot(sweep)
            except Exception as e:
                print(f"analyze_plots.py: {sweep}: {plot.__name__}: {type(e).__name__}: {e}", file=sys.stderr)
                failed = 1
    return failed


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
