#!/usr/bin/python3
"""Slip of a shaken block against time, beside the rigid-block (Newmark)
slip of the same base motion: the slip histories tests/discrete/
contact_newmark writes with FDEM_HIST (columns t, slip, rigid_block_slip).
Top: the slips; bottom: each run's slip less the rigid block's. The legend
gives each run's slip at the end of the pulse.

usage: /usr/bin/python3 tools/plot_slip_histories.py OUT.png LABEL=CSV [...]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f, skipinitialspace=True))
    return ([float(r["t"]) for r in rows], [float(r["slip"]) for r in rows],
            [float(r["rigid_block_slip"]) for r in rows])


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    out = args.pop(0)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 2]})
    rigid = None
    for arg in args:
        label, path = arg.split("=", 1)
        t, u, ur = read(path)
        rigid = (t, ur)
        top.plot(t, u, lw=0.9, label="%s: %.4f m" % (label, u[-1]))
        bottom.plot(t, [a - b for a, b in zip(u, ur)], lw=0.9)
    top.plot(rigid[0], rigid[1], "k", lw=2, alpha=0.5,
             label="rigid block: %.4f m" % rigid[1][-1], zorder=0)
    top.set_ylabel("slip of the block on the base [m]")
    top.legend(fontsize=7)
    top.grid(alpha=0.3)
    bottom.axhline(0, color="k", lw=1, alpha=0.5)
    bottom.set_ylabel("slip less the rigid block's [m]")
    bottom.set_xlabel("t [s]")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
