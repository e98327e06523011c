#!/usr/bin/python3
"""Kinetic energy of the boulders against time over a rock-fall study's
members (the paper's Fig. 12 as an ensemble), grouped by a swept column.

Usage:
  /usr/bin/python3 tools/plot_rockfall_ensemble.py STUDY_DIR GROUP_COLUMN PNG [CSV]

STUDY_DIR is a study's output (study.csv and members/<m>/trajectories.csv,
as `fdem --study` writes them); GROUP_COLUMN a column of study.csv (e.g.
"Contact/Restitution coefficient"). Each member is drawn thin, each group's
mean thick. Prints per group the peak of the mean curve and its time, and
the members' own peaks and times (mean, standard deviation, range). CSV, if
given, gets the mean and standard deviation of each group at each output
time (time, group, n, mean_J_m, sd_J_m)."""
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def kinetic_series(path):
    """Times and the summed kinetic energy of the boulders' fragments."""
    ke = defaultdict(float)
    with open(path) as f:
        for row in csv.DictReader(f):
            try:
                ke[float(row["time"])] += float(row["kinetic"])
            except (TypeError, ValueError, KeyError):
                continue
    times = sorted(ke)
    return times, [ke[t] for t in times]


def stats(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0
    return m, sd, min(values), max(values)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    study, column, png = sys.argv[1:4]
    out_csv = sys.argv[4] if len(sys.argv) > 4 else None
    with open(os.path.join(study, "study.csv")) as f:
        members = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    groups = defaultdict(list)
    for r in members:
        path = os.path.join(study, "members", r["member"], "trajectories.csv")
        if os.path.exists(path):
            groups[r[column]].append((r["member"], *kinetic_series(path)))
    if not groups:
        sys.exit("no member with a trajectories.csv in " + study)
    colours = ["tab:blue", "tab:red", "tab:green", "tab:orange", "tab:purple"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    rows = []
    for (g, runs), c in zip(sorted(groups.items()), colours):
        # The mean over the members on the times they all have.
        common = sorted(set.intersection(*(set(t) for _, t, _ in runs)))
        at = [dict(zip(t, k)) for _, t, k in runs]
        mean = [sum(a[t] for a in at) / len(at) for t in common]
        for t, m in zip(common, mean):
            sd = (math.sqrt(sum((a[t] - m) ** 2 for a in at) / (len(at) - 1))
                  if len(at) > 1 else 0)
            rows.append((t, g, len(at), m, sd))
        for _, t, k in runs:
            ax.plot(t, [v / 1e6 for v in k], color=c, lw=0.5, alpha=0.5)
        ax.plot(common, [v / 1e6 for v in mean], color=c, lw=2,
                label=f"{column.split('/')[-1]} = {g}: mean of {len(runs)}")
        ipk = max(range(len(mean)), key=lambda i: mean[i])
        peaks = [max(k) for _, _, k in runs]
        tpeak = [t[max(range(len(k)), key=lambda i: k[i])] for _, t, k in runs]
        p, ps, plo, phi = stats(peaks)
        tp, tps, tlo, thi = stats(tpeak)
        print(f"{column} = {g} ({len(runs)} members): peak of the mean "
              f"{mean[ipk] / 1e6:.3g} MJ/m at {common[ipk]:.2f} s; members' "
              f"peaks {p / 1e6:.3g} MJ/m (sd {ps / 1e6:.2g}, {plo / 1e6:.3g}-"
              f"{phi / 1e6:.3g}) at {tp:.2f} s (sd {tps:.2f}, {tlo:.2f}-"
              f"{thi:.2f})")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("kinetic energy of the boulders [MJ/m]")
    ax.set_title("Rock fall: total kinetic energy over the realizations "
                 "(cf. paper Fig. 12)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    if out_csv:
        with open(out_csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time", "group", "n", "mean_J_m", "sd_J_m"])
            for t, g, n, m, sd in rows:
                w.writerow([f"{t:.4f}", g, n, f"{m:.6g}", f"{sd:.6g}"])


if __name__ == "__main__":
    main()
