#!/usr/bin/env python3
"""Speed of the plane elastic step in the impact of two equal bars (data/scenes/elastic_bar_1d.toml,
or its 2D, 3D or axisymmetric form given by --set; docs/studies.md, "The lattice's kernel-gradient
sum and the wave speed"). On one line of particles along x (1D: all; else the row nearest
--line Y [Z], within a quarter of --spacing), in the right bar (x > 0) and more than 5 mm from its
free end, s = v_x / -V goes from 0 (at rest behind the front) to 1 (ahead). At every snapshot
after 0 it measures
  - the half-height: where s crosses 1/2, walking back from the undisturbed bar (as
    tools/step_rise_1d.py), so that ringing behind the front does not count;
  - the step's equivalent sharp position x0 + integral over x > x0 of (1 - s) dx, x0 the first
    particle of the line or, with --window W, the first at or beyond the half-height less W (to
    leave out what a lateral free surface sends in behind the front): it is the bar's momentum
    change over rho V, which a linear scheme carries at its long-wave speed whatever its
    dispersion and viscosity.
Both are fitted by least squares, position = a + speed t (the slope removes a constant offset),
and compared with the exact lab-frame front speed U - V (the bar ahead moves at -V toward it), U
the weak shock's speed into the bar at rest (c_L = 2620.05 m/s at V -> 0; 2622.98 m/s at V = 2 m/s)
from the Rankine-Hugoniot jump of the scene's PMMA in uniaxial strain, or --c.
Prints one table row per run and writes RUN/plane_wave_speed.json.
usage: plane_wave_speed.py RUN... [--spacing DP] [--line Y [Z]] [--window W] [--speed V] [--c C]
       [--from T_us]"""
import argparse
import json

import h5py
import numpy as np


def hugoniot_speed(up, rho0=1180.0, c0=2260.0, s=1.82, gamma0=0.75, shear=1.555e9):
    """U of the step that brings the bar to rest from up: -sigma_xx(mu) = rho0 U^2 mu with u_p = U mu,
    e = u_p^2 / 2, p of docs/equations.md's Mie-Grueneisen and S_xx = -(4/3) G ln(rho / rho0) (the
    Jaumann rate integrated in uniaxial strain); the PMMA of data/scenes/elastic_bar_1d.toml (Table 1
    and its shear modulus)."""
    def speed(mu):
        U = np.sqrt(c0 ** 2 + 4.0 * shear / (3.0 * rho0))
        for _ in range(50):
            e = 0.5 * (U * mu) ** 2
            p = rho0 * c0 ** 2 * mu / (1.0 - s * mu) ** 2 * (1.0 - gamma0 * mu / 2.0) + gamma0 * rho0 * e
            U = np.sqrt((p - 4.0 / 3.0 * shear * np.log(1.0 - mu)) / (rho0 * mu))
        return U
    lo, hi = 1e-9, 1e-1
    for _ in range(200):  # bisect for U mu = up
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if speed(mid) * mid < up else (lo, mid)
    return float(speed(0.5 * (lo + hi)))


def crossing(x, s, level):
    i = len(s) - 1
    while i > 0 and s[i] > level:
        i -= 1
    return x[i] + (level - s[i]) * (x[i + 1] - x[i]) / (s[i + 1] - s[i])


def measure(run, args):
    times, half, sharp, h_line = [], [], [], []
    with h5py.File(f"{run}/run.h5", "r") as f:
        for name in sorted(f["snapshots"]):
            snap = f["snapshots"][name]
            t = float(snap.attrs["time"])
            if t <= args.from_us * 1e-6:
                continue
            x = snap["position"][:]
            x = x.reshape(len(x), -1)
            keep = x[:, 0] > 0.0
            for axis, y in enumerate(args.line or [], start=1):
                nearest = x[keep, axis][np.argmin(np.abs(x[keep, axis] - y))]
                keep &= np.abs(x[:, axis] - nearest) < 0.25 * args.spacing
            keep &= x[:, 0] < x[keep, 0].max() - 5e-3  # away from the free end's cut kernel sums
            v = snap["velocity"][:].reshape(len(x), -1)[keep, 0]
            xs = x[keep, 0]
            order = np.argsort(xs)
            xs, s = xs[order], v[order] / -args.speed
            x50 = crossing(xs, s, 0.5)
            start = xs[0] if args.window is None else max(xs[0], x50 - args.window)
            inside = xs >= start
            deficit = np.trapz(1.0 - s[inside], xs[inside])
            times.append(t)
            half.append(x50)
            sharp.append(xs[inside][0] + deficit)
            h_line.append(float(np.median(snap["smoothing_length"][:][keep])))
    times, exact = np.array(times), (args.c or hugoniot_speed(args.speed)) - args.speed
    fit = {}
    for key, pos in (("half_height", np.array(half)), ("sharp_step", np.array(sharp))):
        slope, offset = np.polyfit(times, pos, 1)
        residual = pos - (offset + slope * times)
        fit[key] = {"speed_m_s": float(slope), "ratio": float(slope / exact), "offset_m": float(offset),
                    "rms_residual_m": float(np.sqrt(np.mean(residual ** 2))), "positions_m": [float(p) for p in pos]}
    result = {"times_s": [float(t) for t in times], "exact_speed_m_s": exact, "h_m": h_line, **fit}
    with open(f"{run}/plane_wave_speed.json", "w") as out:
        json.dump(result, out, indent=1)
    return result


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--spacing", type=float, default=0.0, help="the lattice spacing, m (to pick a line in 2D/3D)")
    p.add_argument("--line", type=float, nargs="+", help="y (and z) of the line, m")
    p.add_argument("--window", type=float, help="integrate the step from the half-height less this, m")
    p.add_argument("--speed", type=float, default=2.0, help="each bar's speed V, m/s")
    p.add_argument("--c", type=float, help="the front's exact speed into the bar at rest, m/s (default: the Hugoniot's)")
    p.add_argument("--from", dest="from_us", type=float, default=0.0, help="fit the snapshots after this, us")
    args = p.parse_args()
    if args.line and not args.spacing > 0.0:
        p.error("--line needs --spacing")
    print("| run | h/dp on the line | half-height speed, m/s (ratio) | sharp-step speed, m/s (ratio) | rms residuals, um |")
    print("|---|---|---|---|---|")
    for run in args.runs:
        r = measure(run, args)
        hh, sh = r["half_height"], r["sharp_step"]
        h_dp = f"{np.median(r['h_m']) / args.spacing:.3f}" if args.spacing else f"h = {np.median(r['h_m']) * 1e3:.4g} mm"
        print(f"| {run} | {h_dp} | {hh['speed_m_s']:.1f} ({hh['ratio']:.4f}) | {sh['speed_m_s']:.1f} ({sh['ratio']:.4f}) "
              f"| {hh['rms_residual_m'] * 1e6:.1f}, {sh['rms_residual_m'] * 1e6:.1f} |")


if __name__ == "__main__":
    main()
