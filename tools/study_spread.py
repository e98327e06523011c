#!/usr/bin/python3
"""Mean and spread of a study's design quantities over its realizations,
and the difference between two groups with its confidence interval
(issue 20, item 3: the rock fall is chaotic, so a design figure is a mean
and a spread, and the effect of a parameter a difference of means).

usage: /usr/bin/python3 tools/study_spread.py STUDY_DIR GROUP_COLUMN [CSV]

STUDY_DIR is a study's output folder (its study.csv and members/);
GROUP_COLUMN the sweep column that makes the groups (e.g. "Contact/
Restitution coefficient"); every other sweep is taken as a realization.
Per group and quantity: n, mean, sample standard deviation, min, max and
the 95 % confidence interval of the mean (Student t); for two groups the
difference of the means with its 95 % interval (Welch). The quantities are
study.csv's run-out of the farthest node and of the mass fraction, wall
energy and peak force, fragments, largest joint slip, and from each
member's trajectories.csv the boulders that moved (more than 5 cm) and
that fell (ended past the toe; tools/plot_rockfall.py --motion). CSV, if
given, gets a row per group and quantity."""
import contextlib
import csv
import io
import math
import os
import sys

from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_rockfall  # noqa: E402

QUANTITIES = [("runout_max_m", "run-out, farthest node [m]"),
              ("runout_fraction_m", "run-out of the mass fraction [m]"),
              ("wall_energy_J_m", "wall impact energy [J/m]"),
              ("wall_peak_force_N_m", "wall peak force [N/m]"),
              ("fragments", "fragments"),
              ("max_joint_slip_m", "largest joint slip [m]"),
              ("moved", "boulders moved"),
              ("fell", "boulders fallen past the toe")]


def member_counts(study, member, end_time):
    run = os.path.join(study, "members", member)
    with contextlib.redirect_stdout(io.StringIO()):
        return plot_rockfall.motion(run, 0.0, end_time)


def summary(values):
    n = len(values)
    mean = sum(values) / n
    sd = (math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
          if n > 1 else float("nan"))
    half = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else math.nan
    return dict(n=n, mean=mean, sd=sd, lo=min(values), hi=max(values),
                ci=half)


def welch(a, b):
    """Difference of means b - a and its 95 % half-width (Welch)."""
    va, vb = a["sd"] ** 2 / a["n"], b["sd"] ** 2 / b["n"]
    se = math.sqrt(va + vb)
    if se == 0:
        return b["mean"] - a["mean"], 0.0
    df = (va + vb) ** 2 / (va ** 2 / (a["n"] - 1) + vb ** 2 / (b["n"] - 1))
    return b["mean"] - a["mean"], stats.t.ppf(0.975, df) * se


def main():
    if len(sys.argv) < 3:
        sys.stdout.write(__doc__)
        sys.exit(2)
    study, group = sys.argv[1], sys.argv[2]
    table = sys.argv[3] if len(sys.argv) > 3 else None
    with open(os.path.join(study, "study.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    groups = {}
    for r in rows:
        moved, fell = member_counts(study, r["member"], float(r["end_time_s"]))
        r["moved"], r["fell"] = moved, fell
        groups.setdefault(r[group], []).append(r)
    out = []
    results = {}
    for g, rs in sorted(groups.items()):
        print(f"\n{group} = {g}: {len(rs)} realizations "
              f"({', '.join(r['member'] for r in rs)})")
        for key, label in QUANTITIES:
            s = summary([float(r[key]) for r in rs if r[key] != ""])
            results[(g, key)] = s
            print(f"  {label}: mean {s['mean']:.4g}, sd {s['sd']:.3g}, range "
                  f"{s['lo']:.4g}-{s['hi']:.4g}, 95 % CI of the mean "
                  f"+-{s['ci']:.3g}")
            out.append([group, g, key, s["n"], s["mean"], s["sd"], s["lo"],
                        s["hi"], s["ci"]])
    names = sorted(groups)
    if len(names) == 2:
        a, b = names
        print(f"\ndifference ({group} = {b}) - ({group} = {a}):")
        for key, label in QUANTITIES:
            d, h = welch(results[(a, key)], results[(b, key)])
            verdict = "resolved" if abs(d) > h else "not resolved"
            print(f"  {label}: {d:.4g} +- {h:.3g} (95 %): {verdict}")
            out.append([group, f"{b} - {a}", key, "", d, "", "", "", h])
    if table:
        with open(table, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["group_column", "group", "quantity", "n", "mean",
                        "sd", "min", "max", "ci95"])
            w.writerows(out)


if __name__ == "__main__":
    main()
