#!/usr/bin/python3
"""The high-frequency part of a joint's normal stress: joints.csv of a run
written at a small CSV interval (e.g. 2e-4 s), the column "joint normal
stress" (or another), less its moving mean over 25 ms (what is left is
above about 40 Hz). Per window of 0.1 s from each start time: the mean,
the rms of the rest (and its share of the mean), and the frequency of the
largest Fourier amplitude of the rest (40-1500 Hz in steps of 5 Hz).

usage: /usr/bin/python3 tools/joint_chatter.py JOINTS.csv [COLUMN] T0 [T0 ...]"""
import cmath
import csv
import math
import sys


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    path = args.pop(0)
    column = "joint normal stress"
    try:
        float(args[0])
    except ValueError:
        column = args.pop(0)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time"]) for r in rows]
    s = [float(r[column]) for r in rows]
    dt = t[2] - t[1]
    half = max(1, int(0.0125 / dt))
    for t0 in map(float, args):
        x = [s[i] for i in range(len(t)) if t0 <= t[i] < t0 + 0.1]
        n = len(x)
        if n < 4 * half:
            print("%.2f s: too few rows (CSV interval %.3g s)" % (t0, dt))
            continue
        rest = []
        for i in range(n):
            part = x[max(0, i - half):i + half + 1]
            rest.append(x[i] - sum(part) / len(part))
        mean = sum(x) / n
        rms = math.sqrt(sum(v * v for v in rest) / n)
        best = max(range(40, 1500, 5),
                   key=lambda fr: abs(sum(
                       v * cmath.exp(-2j * math.pi * fr * k * dt)
                       for k, v in enumerate(rest))))
        print("%.2f-%.2f s: mean %.6g, rms above 40 Hz %.4g (%.1f %% of the "
              "mean), peak at %d Hz" % (t0, t0 + 0.1, mean, rms,
                                        100 * rms / abs(mean), best))


if __name__ == "__main__":
    main()
