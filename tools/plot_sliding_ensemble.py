#!/usr/bin/python3
"""The errors of tools/sliding_ensemble.py's CSV files against rigid-block
Newmark, one panel per file: a column per shaken case, a point per run
(marker: mesh arrangement; filled: the finer mesh).

    tools/plot_sliding_ensemble.py OUT.png "LABEL=FILE.csv" [...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

NAMES = ["horizontal\n2 Hz", "horizontal\n5 Hz", "20 deg\n1 Hz", "20 deg\n2 Hz",
         "10 deg\n5 Hz", "20 deg\nEl Centro"]
MARKERS = {"Left": "o", "Right": "s", "Alternate": "^", "free": "D"}


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 1
    out, sets = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    fig, axes = plt.subplots(1, len(sets), figsize=(5.5 * len(sets), 4.5),
                             sharey=True, squeeze=False)
    for ax, (label, path) in zip(axes[0], sets):
        seen = set()
        for row in csv.DictReader(open(path)):
            case = int(row["case"])
            if case > 5 or not row["value"] or row["value"] == "None":
                continue
            value, ref = float(row["value"]), float(row["reference"])
            err = (value - ref) / abs(ref) * 100
            mesh, refine = row["mesh"], int(row["refine"])
            x = case + (0.12 if float(row["safety"]) < 0.5 else -0.12)
            key = (mesh, refine)
            ax.plot(x, err, MARKERS.get(mesh, "x"),
                    color="C%d" % (list(MARKERS).index(mesh) if mesh in MARKERS else 4),
                    mfc="none" if refine == 1 else None, ms=6,
                    label=None if key in seen else "%s, cells / %d" % key)
            seen.add(key)
        ax.axhspan(-5, 5, color="0.9", zorder=0)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(range(6))
        ax.set_xticklabels(NAMES, fontsize=8)
        ax.set_title(label, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("permanent slip against rigid-block Newmark [%]")
    axes[0][-1].legend(fontsize=7, loc="best")
    fig.text(0.5, 0.005, "left of each column: safety factor 0.5 (default); "
             "right: 0.25. Grey: the test's 5 %.", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
