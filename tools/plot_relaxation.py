#!/usr/bin/python3
"""The dynamic relaxation's convergence: the largest unbalanced nodal force
over the largest nodal weight against the relaxation step (relaxation.csv
of each run, log scale), with the tolerance.

usage: /usr/bin/python3 tools/plot_relaxation.py OUT.png [--tolerance T]
           LABEL=CSV [...]
each CSV the relaxation.csv of a run's output folder."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return ([float(r["step"]) for r in rows],
            [float(r["unbalanced force ratio"]) for r in rows])


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    out = args.pop(0)
    tolerance = None
    if args and args[0] == "--tolerance":
        tolerance = float(args[1])
        args = args[2:]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for a in args:
        label, path = a.split("=", 1)
        steps, ratio = read(path)
        ax.semilogy(steps, ratio, lw=1.2,
                    label=f"{label} ({int(steps[-1]):,} steps)")
    if tolerance:
        ax.axhline(tolerance, color="k", ls="--", lw=0.8, label="tolerance")
    ax.set_xlabel("relaxation step")
    ax.set_ylabel("largest unbalanced force / largest nodal weight")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
