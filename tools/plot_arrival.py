#!/usr/bin/env python3
"""The piezo gauge's trace at several resolutions, each with the arrival `stresswave sim` read
from it (summary.json: the half-rise of the first pulse), against the experiment's arrival.
Usage: plot_arrival.py OUT.png GAUGE DIR[:LABEL] ... [--also GAUGE2] [--experiment T_US]
With --also, a second panel shows GAUGE2 of the same runs (for instance the free surface's
pressure beside its velocity)."""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_file import save_and_close  # noqa: E402

SCALE = {"Pa": (1e-6, "MPa"), "m/s": (1.0, "m/s"), "kg/m3": (1.0, "kg/m3")}


def options(argv):
    out, gauge, rest = argv[0], argv[1], argv[2:]
    also, experiment, runs = None, None, []
    while rest:
        a = rest.pop(0)
        if a == "--also":
            also = rest.pop(0)
        elif a == "--experiment":
            experiment = float(rest.pop(0))
        else:
            d, _, label = a.partition(":")
            runs.append((d, label or os.path.basename(d.rstrip("/"))))
    return out, gauge, also, experiment, runs


def panel(ax, runs, gauge, experiment):
    """Draws each run's trace of `gauge`; returns the earliest arrival (s)."""
    earliest = float("inf")
    for k, (d, label) in enumerate(runs):
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)["gauges"][gauge]
        arrival, unit, quantity = summary["arrival_s"], summary["unit"], summary["quantity"]
        with h5py.File(os.path.join(d, "run.h5"), "r") as f:
            t, v = f["gauges"][gauge]["time"][:] * 1e6, f["gauges"][gauge]["value"][:]
        scale, shown = SCALE.get(unit, (1.0, unit))
        colour = f"C{k}"
        ax.plot(t, (v - v[0]) * scale, color=colour, label=f"{label}: arrival {arrival * 1e6:.2f} us")
        ax.axvline(arrival * 1e6, color=colour, ls="--", lw=0.8)
        earliest = min(earliest, arrival)
    if experiment is not None:
        ax.axvline(experiment, color="k", ls=":", label=f"experiment {experiment} us")
    ax.set_ylabel(f"{gauge}: {quantity} change ({shown})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return earliest


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, gauge, also, experiment, runs = options(sys.argv[1:])
    fig, axes = plt.subplots(2 if also else 1, 1, figsize=(8, 7 if also else 4.2), sharex=True, squeeze=False)
    earliest = panel(axes[0][0], runs, gauge, experiment)
    if also:
        earliest = min(earliest, panel(axes[1][0], runs, also, experiment))
    axes[-1][0].set_xlim(left=0.6 * earliest * 1e6)  # the record before the wave is flat
    axes[-1][0].set_xlabel("time after firing (us)")
    axes[0][0].set_title("first incident wave at the gauge; dashed: the arrival read (half-rise of the first pulse)", fontsize=9)
    fig.tight_layout()
    save_and_close(fig, out, dpi=110)


if __name__ == "__main__":
    main()
