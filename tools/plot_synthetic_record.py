#!/usr/bin/python3
"""Chart of a spectrum-compatible synthetic record (issue 19) from what
`fdem --synthetic-record` writes: the AT2 file and its _spectrum.csv.

usage: /usr/bin/python3 tools/plot_synthetic_record.py RECORD.AT2 [OUT.png]

Left: the 5 %-damped pseudo-spectral acceleration of the record against the
target, with the +-10 % band. Right: acceleration, velocity and
displacement (trapezoidal integrals of the record as read). Default output:
doc/figures/synthetic_record_spectrum.png."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G = 9.80665


def read_at2(path):
    """Samples [g] and time step [s] of a PEER AT2 file."""
    with open(path) as f:
        lines = f.readlines()
    header = lines[3].upper().replace(",", " ")
    fields = header.split()
    dt = float(fields[fields.index("DT=") + 1])
    values = [float(x) for line in lines[4:] for x in line.split()]
    return values, dt


def integrate(values, dt):
    out = [0.0]
    for a0, a1 in zip(values, values[1:]):
        out.append(out[-1] + 0.5 * dt * (a0 + a1))
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    at2 = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/synthetic_record_spectrum.png"
    spectrum = os.path.splitext(at2)[0] + "_spectrum.csv"
    with open(spectrum) as f:
        rows = list(csv.DictReader(f))
    T = [float(r["period_s"]) for r in rows]
    target = [float(r["target_g"]) for r in rows]
    achieved = [float(r["achieved_g"]) for r in rows]

    a_g, dt = read_at2(at2)
    a = [x * G for x in a_g]
    v = integrate(a, dt)
    d = integrate(v, dt)
    t = [i * dt for i in range(len(a))]

    fig = plt.figure(figsize=(11, 5))
    ax = fig.add_subplot(1, 2, 1)
    ax.fill_between(T, [0.9 * x for x in target], [1.1 * x for x in target],
                    color="0.85", label="target +-10 %")
    ax.plot(T, target, "k-", label="EC8 target")
    ax.plot(T, achieved, "C3-", lw=1, label="synthetic record")
    ax.axvspan(0.1, 2.0, color="C0", alpha=0.06, label="checked band 0.1-2 s")
    ax.set_xscale("log")
    ax.set_xlabel("period T [s]")
    ax.set_ylabel("S_a (5 %) [g]")
    ax.set_title(os.path.basename(at2))
    ax.legend(fontsize=8)
    for k, (y, label) in enumerate(((a_g, "a [g]"), (v, "v [m/s]"), (d, "d [m]"))):
        axk = fig.add_subplot(3, 2, 2 * k + 2)
        axk.plot(t, y, lw=0.7)
        axk.set_ylabel(label)
        axk.axhline(0, color="0.5", lw=0.5)
        if k == 2:
            axk.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
