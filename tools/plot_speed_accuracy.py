#!/usr/bin/python3
"""Speed against accuracy on the planar slide (issue 6, result 5): wall time
against the error of a quantity with a known answer, one marker per run.

usage: /usr/bin/python3 tools/plot_speed_accuracy.py IN.csv OUT.png

IN.csv columns: method,label,quantity,wall_s,error
  method   lem | pseudo-static | newmark | fdem
  quantity 'critical angle' (error in degrees against the rigid-block limit
           equilibrium value, 25 deg) or 'slip at 10 s' (relative error
           against the finest FEM/DEM run)
Errors of exactly zero are drawn at the bottom of the axis and labelled."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

MARKERS = {"lem": "s", "pseudo-static": "D", "newmark": "^", "fdem": "o"}
COLOURS = {"lem": "tab:blue", "pseudo-static": "tab:purple",
           "newmark": "tab:pink", "fdem": "tab:green"}


def main():
    src, out = sys.argv[1:3]
    with open(src) as f:
        rows = list(csv.DictReader(f))
    quantities = list(dict.fromkeys(r["quantity"] for r in rows))
    fig, axes = plt.subplots(1, len(quantities),
                             figsize=(5.5 * len(quantities), 4.5))
    if len(quantities) == 1:
        axes = [axes]
    for ax, q in zip(axes, quantities):
        sel = [r for r in rows if r["quantity"] == q]
        nonzero = [float(r["error"]) for r in sel if float(r["error"]) > 0]
        floor = min(nonzero) / 10 if nonzero else 1e-3
        seen = {}
        for r in sel:
            e = float(r["error"])
            y = e if e > 0 else floor
            w = float(r["wall_s"])
            ax.loglog(w, y, MARKERS.get(r["method"], "o"), markersize=8,
                      color=COLOURS.get(r["method"], "k"), label=r["method"])
            # Points at the same place get their labels stacked.
            k = seen.get((w, y), 0)
            seen[(w, y)] = k + 1
            zero = "" if e > 0 or "reference" in r["label"] else " (exact)"
            ax.annotate(r["label"] + zero, (w, y), textcoords="offset points",
                        xytext=(6, 4 - 11 * k), fontsize=8)
        handles, labels = ax.get_legend_handles_labels()
        uniq = dict(zip(labels, handles))
        ax.legend(uniq.values(), uniq.keys(), fontsize=8, loc="best")
        ax.set_xlabel("wall time [s] (2-core machine, shared)")
        unit = "deg" if "angle" in q else "relative"
        ax.set_ylabel(f"error of the {q} [{unit}]")
        ax.set_title(q)
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
