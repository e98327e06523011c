#!/usr/bin/python3
"""Charts of an fdem study (fdem --study) from its CSV files.

usage: /usr/bin/python3 tools/study_charts.py output/<study> [quantity]

Reads study.csv, records.csv, spectra.csv and fragility.csv of the study
folder and writes PNGs beside them:
  spectra.png     5 %-damped PSA of each record, the suite mean and 84th
                  percentile (exp of the mean and mean + 1 sd of ln PSA)
  ida.png         the design quantity (default max_joint_slip_m) against
                  the intensity, one line per record, Newmark's rigid block
                  dashed beside it, the suite mean and 84th percentile
  fragility.png   fraction of failed members per intensity level and the
                  lognormal fits of fragility.csv (maximum likelihood)
  fdem_newmark.png  FEM/DEM against rigid Newmark, member by member
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def log_stats(values):
    """exp(mean ln) and exp(mean ln + sd ln) of the positive values."""
    v = [math.log(x) for x in values if x > 0]
    if not v:
        return float("nan"), float("nan")
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / max(len(v) - 1, 1))
    return math.exp(m), math.exp(m + sd)


def normal_cdf(z):
    return 0.5 * math.erfc(-z / math.sqrt(2))


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 1
    folder = sys.argv[1]
    quantity = sys.argv[2] if len(sys.argv) > 2 else "max_joint_slip_m"
    rows = read(os.path.join(folder, "study.csv"))
    spectra = read(os.path.join(folder, "spectra.csv"))
    fragility = read(os.path.join(folder, "fragility.csv"))
    written = []

    if spectra:
        fig, ax = plt.subplots(figsize=(6, 4))
        T = [num(r["period_s"]) for r in spectra]
        cols = [c for c in spectra[0] if c.endswith("_psa_g")]
        for c in cols:
            ax.plot(T, [num(r[c]) for r in spectra], lw=0.8,
                    label=c[: -len("_psa_g")])
        if len(cols) > 1:
            stats = [log_stats([num(r[c]) for c in cols]) for r in spectra]
            ax.plot(T, [s[0] for s in stats], "k", lw=2, label="mean")
            ax.plot(T, [s[1] for s in stats], "k--", lw=2, label="84th pct")
        ax.set_xscale("log")
        ax.set_xlabel("period T [s]")
        ax.set_ylabel("PSA [g] (5 % damped)")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "spectra.png"), dpi=120)
        written.append("spectra.png")

    ok = [r for r in rows if r["status"] == "ok" and r["record"]]
    if ok:
        scale = ok[0]["scale_by"]
        xcol = {"PGV": "input_pgv_m_s", "Sa": "input_sa_g"}.get(
            scale, "input_pga_g")
        xlabel = {"PGV": "PGV [m/s]", "Sa": "Sa(T) [g]"}.get(scale, "PGA [g]")
        fig, ax = plt.subplots(figsize=(6, 4))
        records = sorted({r["record"] for r in ok})
        for i, rec in enumerate(records):
            rr = sorted((r for r in ok if r["record"] == rec),
                        key=lambda r: num(r[xcol]))
            x = [num(r[xcol]) for r in rr]
            line, = ax.plot(x, [num(r[quantity]) for r in rr], "o-",
                            label=rec)
            nm = [num(r["newmark_slip_m"]) for r in rr]
            if quantity == "max_joint_slip_m" and any(v == v for v in nm):
                ax.plot(x, nm, "--", color=line.get_color(), lw=0.8)
        levels = sorted({r["level"] for r in ok}, key=num)
        if len(records) > 1:
            mx, mean, p84 = [], [], []
            for lv in levels:
                rr = [r for r in ok if r["level"] == lv]
                q = [num(r[quantity]) for r in rr]
                mx.append(sum(num(r[xcol]) for r in rr) / len(rr))
                mean.append(sum(q) / len(q))
                qs = sorted(q)
                p84.append(qs[min(len(qs) - 1, int(0.84 * len(qs)))])
            ax.plot(mx, mean, "k", lw=2, label="suite mean")
            ax.plot(mx, p84, "k:", lw=2, label="84th pct")
        values = [num(r[quantity]) for r in ok if num(r[quantity]) > 0]
        if values and max(values) > 100 * min(values):
            ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(quantity + (" (dashed: Newmark)"
                                  if quantity == "max_joint_slip_m" else ""))
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "ida.png"), dpi=120)
        written.append("ida.png")

        fig, ax = plt.subplots(figsize=(6, 4))
        for lv in levels:
            rr = [r for r in ok if r["level"] == lv]
            x = sum(num(r[xcol]) for r in rr) / len(rr)
            ax.plot(x, sum(r["failed"] == "1" for r in rr) / len(rr), "ko")
        xs = sorted(num(r[xcol]) for r in ok)
        grid = [xs[0] * 0.5 + (xs[-1] * 1.5 - xs[0] * 0.5) * i / 200
                for i in range(201)]
        for f in fragility:
            if f["converged"] != "1":
                continue
            th, b = num(f["median"]), num(f["dispersion"])
            ax.plot(grid, [normal_cdf(math.log(x / th) / b) if x > 0 else 0
                           for x in grid],
                    label="%s: median %.3g, beta %.2f" % (f["method"], th, b))
        ax.set_xlabel(xlabel)
        ax.set_ylabel("P(failure)")
        ax.set_ylim(-0.02, 1.02)
        ax.legend(fontsize=7)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "fragility.png"), dpi=120)
        written.append("fragility.png")

    def newmark_pairs(column):
        return [(num(r[column]), num(r["max_joint_slip_m"]))
                for r in rows
                if r["status"] == "ok" and r.get(column, "")]
    pairs = newmark_pairs("newmark_slip_m")
    site = newmark_pairs("newmark_site_slip_m")
    if pairs:
        fig, ax = plt.subplots(figsize=(4.5, 4.5))
        ax.plot([p[0] for p in pairs], [p[1] for p in pairs], "o",
                label="Newmark on the input motion")
        if site:
            ax.plot([p[0] for p in site], [p[1] for p in site], "s",
                    mfc="none", label="Newmark on the site motion")
        every = [v for p in pairs + site for v in p if v > 0]
        top = max(every) if every else 1
        low = min(every) if every else 1
        if top > 100 * low:
            ax.set_xscale("log")
            ax.set_yscale("log")
        ax.plot([low, top], [low, top], "k:", lw=0.8)
        ax.legend(fontsize=7)
        ax.set_xlabel("Newmark rigid block slip [m]")
        ax.set_ylabel("FEM/DEM joint slip [m]")
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "fdem_newmark.png"), dpi=120)
        written.append("fdem_newmark.png")
    print("study_charts: wrote " + (", ".join(written) or "nothing") +
          " in " + folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
