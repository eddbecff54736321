#!/usr/bin/python3
"""What linear theory says the gauges of a flume run should read, for the paddle motion the run actually
made (series/paddle.csv), and how the run's wave heights compare with it along the flume.

Linear piston wavemaker theory with the evanescent modes (Havelock 1929; Dean & Dalrymple 1991, §6.2): for a
piston velocity Re{U e^{iωt}}, uniform over the depth d, the velocity potential is a progressive mode
cosh k0(z + d)·e^{−ik0 x} plus evanescent modes cos kn(z + d)·e^{−kn x}, with ω² = g k0 tanh k0 d and
ω² = −g kn tan kn d, kn in ((n − ½)π/d, nπ/d); their coefficients follow from the orthogonality of the modes
on −d < z < 0. The paddle record is taken to the frequency domain (FFT, continued after the run with its last
two periods' harmonic and then faded out, so that the transform has no jump), each frequency is carried to
each gauge with its transfer function, and the result taken back to time. At kd = 1.01 (cases/flume.toml) the
evanescent part at the surface is 6 % of H/2 at the paddle, 2 % at 0.05 L: the gauge 0.05 L from the paddle
reads the progressive wave.

The heights compared are zero-upcrossing heights over the same window at each gauge: from the first fully
developed wave (t ≥ ramp + x/C_g) to the return of the far wall's reflection ((2 x_wall − x)/C_g − 0.3 s).

Usage: flume_linear_reference.py RUN_DIR [--plot FILE]"""
import argparse
import os
import sys

import numpy as np
from scipy.optimize import brentq

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flume_case import G, read_run_wave, wave_number  # noqa: E402



def progressive_k(omega, d):
    return wave_number(omega, d)


def evanescent_k(omega, d, n):
    return brentq(lambda k: omega * omega + G * k * np.tan(k * d), (n - 0.5) * np.pi / d + 1e-9, n * np.pi / d - 1e-9)


def surface_transfer(omega, d, xs, modes=60):
    """Complex surface elevation at the abscissae xs per unit piston velocity amplitude (η = Re{E e^{iωt}})."""
    k0 = progressive_k(omega, d)
    # −i k0 a0 cosh-mode + Σ (−kn an) cos-modes = 1 on the paddle; a = <1, f>/<f, f>/(∓ i k or −k).
    a0 = 1j * (np.sinh(k0 * d) / k0) / (0.5 * (np.sinh(2 * k0 * d) / (2 * k0) + d)) / k0
    e = a0 * np.cosh(k0 * d) * np.exp(-1j * k0 * xs)
    for n in range(1, modes + 1):
        kn = evanescent_k(omega, d, n)
        an = -(np.sin(kn * d) / kn) / (0.5 * (np.sin(2 * kn * d) / (2 * kn) + d)) / kn
        e = e + an * np.cos(kn * d) * np.exp(-kn * xs)
    return -(1j * omega / G) * e


def linear_gauges(t_p, x_p, period, d, xs, dt=0.005, t_pad=400.0):
    """Gauge records (rows: xs) predicted from the paddle position record x_p(t_p)."""
    t = np.arange(0.0, t_pad, dt)
    w0 = 2 * np.pi / period
    x = np.interp(t, t_p, x_p)
    t_end = t_p[-1]
    m = t_p > t_end - 2 * period
    c = np.linalg.lstsq(np.column_stack([np.ones(m.sum()), np.cos(w0 * t_p[m]), np.sin(w0 * t_p[m])]), x_p[m],
                        rcond=None)[0]
    x = np.where(t > t_end, c[0] + c[1] * np.cos(w0 * t) + c[2] * np.sin(w0 * t), x)
    x = x * np.where(t > t_end + 40, np.exp(-((t - t_end - 40) / 10.0) ** 2), 1.0)
    spec = np.fft.rfft(x)
    om = 2 * np.pi * np.fft.rfftfreq(len(t), dt)
    out = np.zeros((len(xs), len(om)), complex)
    for i, o in enumerate(om):
        if 0.5 < o < 25.0:  # the paddle spectrum is negligible outside
            out[:, i] = surface_transfer(o, d, np.asarray(xs)) * 1j * o * spec[i]  # velocity = iω·position
    return t, np.fft.irfft(out, len(t), axis=1)


def upcrossing_heights(eta):
    e = eta - eta.mean()
    up = np.where((e[:-1] < 0) & (e[1:] >= 0))[0]
    return np.array([e[a + 1:b + 1].max() - e[a + 1:b + 1].min() for a, b in zip(up[:-1], up[1:])])


def first_harmonic_height(t, eta, omega):
    """2|a1|: twice the amplitude of the least-squares fit a0 + a1 e^{iωt} of eta(t) [m]."""
    a = np.column_stack([np.ones(len(t)), np.cos(omega * t), np.sin(omega * t)])
    c = np.linalg.lstsq(a, eta, rcond=None)[0]
    return 2 * np.hypot(c[1], c[2])


def heights_against_linear(run):
    """The run's wave and, per gauge with at least 1.5 periods in its window, (name, x/L, window, mean
    zero-upcrossing height of the run, of linear theory for the run's paddle motion, first-harmonic height
    of the run, of linear theory) [m]. The zero-upcrossing height takes the crests' and troughs' noise
    with it; the first harmonic does not."""
    case, w = read_run_wave(run)
    x_wall = max(p[0] for wall in case["geometry"]["wall"] for p in wall["points"])
    g = np.genfromtxt(os.path.join(run, "series", "gauges.csv"), delimiter=",", names=True)
    p = np.genfromtxt(os.path.join(run, "series", "paddle.csv"), delimiter=",", names=True)
    names = [gg["name"] for gg in case["gauge"]]
    xs = np.array([gg["x"] for gg in case["gauge"]])
    t_lin, eta_lin = linear_gauges(p["t"], p["position"], w.T, w.d, xs)
    rows = []
    for j, (n, x) in enumerate(zip(names, xs)):
        t0, t1 = w.ramp + x / w.cg, min(g["t"][-1], (2 * x_wall - x) / w.cg - 0.3)
        if t1 - t0 < 1.5 * w.T:
            continue
        m = (g["t"] >= t0) & (g["t"] <= t1) & np.isfinite(g[n])
        ml = (t_lin >= t0) & (t_lin <= t1)
        hs, hl = upcrossing_heights(g[n][m]), upcrossing_heights(eta_lin[j][ml])
        if len(hs) == 0 or len(hl) == 0:
            continue
        rows.append((n, x / w.L, (t0, t1), hs.mean(), hl.mean(), first_harmonic_height(g["t"][m], g[n][m], w.omega),
                     first_harmonic_height(t_lin[ml], eta_lin[j][ml], w.omega)))
    return w, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--plot")
    a = ap.parse_args()
    w, heights = heights_against_linear(a.run)
    print(f"run {a.run}: H = {w.H} m, T = {w.T} s, d = {w.d} m, L = {w.L:.4f} m, C_g = {w.cg:.3f} m/s")
    print("  gauge   x/L   window [s]      H SPH    H linear  SPH/linear  first harmonic SPH/linear")
    rows = []
    for n, x_l, (t0, t1), hs, hl, a1s, a1l in heights:
        rows.append((x_l, hs / hl))
        print(f"  {n:6s} {x_l:5.2f}  [{t0:5.2f}, {t1:5.2f}]  {hs:.4f}   {hl:.4f}    {hs / hl:.3f}       {a1s / a1l:.3f}")
    if a.plot and rows:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        r = np.array(rows)
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(r[:, 0], r[:, 1], "o-")
        ax.axhline(1, color="k", lw=0.5)
        ax.set_xlabel("x / L")
        ax.set_ylabel("H (SPH) / H (linear, same paddle motion)")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=90)


if __name__ == "__main__":
    main()
