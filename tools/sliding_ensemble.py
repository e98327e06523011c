#!/usr/bin/python3
"""Sliding under shaking over meshes and steps: tests/discrete/contact_newmark
run on a matrix of mesh arrangements, refinements and safety factors, each
case's permanent slip against its rigid-block Newmark reference.

    tools/sliding_ensemble.py BINARY [--meshes Left,Alternate,Right,free]
        [--refine 1,2] [--safety 0.5,0.25] [--cases 0,1,2,3,4,5,6]
        [--extra "subsection Body base|set Viscosity = 1e4|end"]
        [--jobs 2] [--csv FILE]

BINARY is build/tests/discrete/contact_newmark.release/contact_newmark.release.
Each run is one process in a folder of its own (FDEM_CASE, FDEM_MESH,
FDEM_REFINE and FDEM_EXTRA, the test's development hooks). The table gives
the error in % of the reference for the six shaken cases and, for the block
released at 29.9 deg on a 30 deg friction angle (case 6), its slip in 2 s in
mm (the test's limit is 1 mm). Development only: the default suite runs the
test once, at its own mesh and the defaults.
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

NAMES = ["h 2Hz", "h 5Hz", "i20 1Hz", "i20 2Hz", "i10 5Hz", "i20 ElC", "rel mm"]
VALUE = re.compile(r"value (\S+)(?: reference (\S+))?")


def run(binary, mesh, refine, safety, case, extra):
    env = dict(os.environ)
    env.update(
        FDEM_CASE=str(case),
        FDEM_MESH=mesh,
        FDEM_REFINE=str(refine),
        FDEM_EXTRA="subsection Time|set Safety factor = %s|end" % safety
        + ("|" + extra if extra else ""),
    )
    with tempfile.TemporaryDirectory() as d:
        out = subprocess.run(
            [binary], cwd=d, env=env, capture_output=True, text=True
        ).stdout
    for line in out.splitlines():
        if "permanent slip" in line or "slip in 2 s" in line:
            m = VALUE.search(line)
            if m:
                value = float(m.group(1))
                ref = float(m.group(2)) if m.group(2) else None
                return value, ref
    return None, None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("binary")
    p.add_argument("--meshes", default="Left,Alternate,Right,free")
    p.add_argument("--refine", default="1,2")
    p.add_argument("--safety", default="0.5,0.25")
    p.add_argument("--cases", default="0,1,2,3,4,5,6")
    p.add_argument("--extra", default="")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--csv", default="")
    a = p.parse_args()
    binary = os.path.abspath(a.binary)
    cases = [int(c) for c in a.cases.split(",")]
    rows = [
        (m, int(r), s)
        for r in a.refine.split(",")
        for m in a.meshes.split(",")
        for s in a.safety.split(",")
    ]
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for row in rows:
            for c in cases:
                jobs[row + (c,)] = pool.submit(run, binary, *row, c, a.extra)
    result = {k: f.result() for k, f in jobs.items()}

    def figure(k):
        value, ref = result[k]
        if value is None:
            return float("nan")
        if k[3] == 6:
            return abs(value) * 1e3
        return (value - ref) / abs(ref) * 100

    print("%-16s" % "mesh/refine sf" + "".join("%9s" % NAMES[c] for c in cases))
    errors, released = [], []
    for row in rows:
        figs = [figure(row + (c,)) for c in cases]
        print(
            "%-16s" % ("%s/%d %s" % row) + "".join("%9.2f" % f for f in figs)
        )
        errors += [abs(f) for f, c in zip(figs, cases) if c != 6]
        released += [f for f, c in zip(figs, cases) if c == 6]
    if errors:
        rms = (sum(e * e for e in errors) / len(errors)) ** 0.5
        print(
            "shaken: largest |error| %.1f %%, rms %.1f %%, %d of %d beyond 5 %%"
            % (max(errors), rms, sum(e > 5 for e in errors), len(errors))
        )
    if released:
        print("released: largest slip in 2 s %.2f mm" % max(released))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["mesh", "refine", "safety", "case", "value", "reference"])
            for k in sorted(result):
                w.writerow(list(k) + list(result[k]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
