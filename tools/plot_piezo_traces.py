#!/usr/bin/env python3
"""One pressure gauge's trace from several `stresswave sim` runs on one chart (MPa against time in
us), and the experiment's arrival if given.
Usage: plot_piezo_traces.py OUT.png DIR:LABEL [DIR:LABEL ...] [--gauge NAME] [--experiment-us T]"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_file import save_and_close  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("runs", nargs="+", help="DIR:LABEL")
    parser.add_argument("--gauge", default="piezo")
    parser.add_argument("--experiment-us", type=float)
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for spec in args.runs:
        folder, label = spec.split(":", 1)
        with h5py.File(os.path.join(folder, "run.h5"), "r") as f:
            t = f[f"gauges/{args.gauge}/time"][:] * 1e6
            p = f[f"gauges/{args.gauge}/value"][:] * 1e-6
        ax.plot(t, p, lw=1.2, label=label)
    if args.experiment_us is not None:
        ax.axvline(args.experiment_us, color="k", ls="--", lw=1.0, label=f"experiment: {args.experiment_us:g} us")
    ax.set_xlabel("time after firing (us)")
    ax.set_ylabel(f"pressure at gauge {args.gauge} (MPa)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_and_close(fig, args.out, dpi=120)


if __name__ == "__main__":
    main()
