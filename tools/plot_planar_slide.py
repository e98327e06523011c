#!/usr/bin/python3
"""Joint slip u(t) of planar slide runs (joints.csv) and the horizontal
velocity at the block base against the input (probes.csv; the per-step
nodal accelerations there are dominated by contact chatter).

usage: /usr/bin/python3 tools/plot_planar_slide.py OUT.png LABEL=DIR [...]
           [newmark:LABEL=CSV ...]
each DIR an output folder of prm/planar_slide.prm (output/planar_slide);
each CSV a Newmark series (fdem --method newmark: t,a_ground,v_rel,slip),
drawn dashed beside the FEM/DEM slips."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    out = sys.argv[1]
    runs = [a.split("=", 1) for a in sys.argv[2:]
            if not a.startswith("newmark:")]
    newmark = [a[len("newmark:"):].split("=", 1) for a in sys.argv[2:]
               if a.startswith("newmark:")]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for label, d in runs:
        j = read(d + "/joints.csv")
        ax1.plot(j["time"], [100 * u for u in j["joint mean slip"]],
                 label=label)
        try:
            p = read(d + "/probes.csv")
            ax2.plot(p["time"], p["block_base_vx"],
                     lw=0.8, label=label + ": block base")
        except (OSError, KeyError):
            pass
    for label, path in newmark:
        n = read(path)
        ax1.plot(n["t"], [100 * u for u in n["slip"]], "--",
                 label="Newmark: " + label)
    if runs:
        try:
            p = read(runs[0][1] + "/probes.csv")
            ax2.plot(p["time"], p["source_vx"], "k",
                     lw=0.6, label="source (input)")
        except (OSError, KeyError):
            pass
    ax1.set_ylabel("mean joint slip u [cm]")
    ax1.legend()
    ax1.grid(alpha=0.3)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("horizontal velocity [m/s]")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.suptitle("Planar slide, 2 Hz sine 0.159 m/s (Lisjak & Grasselli "
                 "2011, sec. 4.1)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
