#!/usr/bin/python3
"""Mesh and time-step convergence of the planar slide (issue 20, item 1).

usage: /usr/bin/python3 tools/planar_slide_convergence.py FDEM CSV \
           [--cases degrading,constant] [--h 3,2.12,1.5,1.06,0.75] \
           [--safety 0.9,0.5] [--near 2.5] [--far 6] [--toe h_block] \
           [--threads 1]
       /usr/bin/python3 tools/planar_slide_convergence.py --report CSV
       /usr/bin/python3 tools/planar_slide_convergence.py --refill CSV

Runs each (case, h_block, safety factor) as a variant of prm/planar_slide.prm
(tools/planar_slide_variant.py: output/variants/conv_*), cheapest first,
and appends a row per run to CSV; a run whose row is already in CSV is not
run again, so the study can be continued. The block and the joint are
refined (h_block); the near and far field keep the scene's 2.5 and 6 m unless
--near/--far say otherwise (the 2 Hz wave is 190 m long: 30 elements per
wavelength at 6 m); the toe's tip keeps the scene's 0.5 m unless --toe gives
a size or "h_block" (the tip meshed like the block, the family of
doc/figures/planar_slide_convergence.csv; its runs are named ..._th_block). --report prints, per case, safety and quantity, the
values on the meshes, the observed order and the Richardson limit of the
three finest meshes with Roache's grid convergence index (safety 1.25) as
its uncertainty.

Quantities: the failure time (the mean joint slip passes u* = u_p (tan
phi_p - tan phi_r) / (tan psi - tan phi_r), where the residual strength no
longer holds the block; degrading case only), the block's displacement
down the joint (its centroid, tools/planar_slide_variant.py) and the mean
joint slip (accumulated at the joint points) at 2, 5 and 10 s and at the
end, the slip rate over the last second (at rest after
the shaking?), the largest energy balance error, the broken interfaces."""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import planar_slide_variant as variant  # noqa: E402

COLUMNS = ["case", "h_block", "h_near", "h_far", "safety", "cells",
           "time_step", "steps", "wall_s", "cpu_s", "ns_per_cell_step",
           "failure_time", "slip_2", "slip_5", "slip_10", "slip_end",
           "block_2", "block_5", "block_10", "block_end", "end_time", "rate_last_s", "max_balance_error_pct",
           "broken_interfaces", "exit"]
QUANTITIES = ["failure_time", "block_2", "block_5", "block_10", "block_end",
              "slip_2", "slip_5", "slip_10", "slip_end", "rate_last_s"]
# The scene's joint (prm/planar_slide.prm) and geometry.
U_P, PHI_P, PHI_R, PSI = 0.05, 40.0, 20.0, 25.0


def u_star():
    t = lambda a: math.tan(math.radians(a))  # noqa: E731
    return U_P * (t(PHI_P) - t(PHI_R)) / (t(PSI) - t(PHI_R))


def run_name(case, h, near, far, safety, toe=""):
    return (f"conv_{case}_h{h}_n{near}_f{far}_s{safety}" +
            (f"_t{toe}" if toe else ""))


def block_columns(row, out):
    """The block's displacement down the joint at 2, 5, 10 s and the end."""
    end = float(row["end_time"])
    for t, key in ((2, "block_2"), (5, "block_5"), (10, "block_10"),
                   (end, "block_end")):
        row[key] = f"{variant.block_displacement(out, t):.5f}"


def measure(fdem, case, h, near, far, safety, threads, toe=""):
    name = run_name(case, h, near, far, safety, toe)
    mesh = [h, near, far] + ([h if toe == "h_block" else toe] if toe else [])
    prm = variant.write_scene(name, case, mesh, safety)
    cpu = {}
    wall, done = variant.run(fdem, prm, threads, cpu)
    out = os.path.join(os.path.dirname(prm), name)
    row = dict(case=case, h_block=h, h_near=near, h_far=far, safety=safety,
               wall_s=f"{wall:.1f}", cpu_s=f"{cpu['seconds']:.1f}",
               exit=done.returncode)
    m = re.search(r"(\d+) cells", done.stdout)
    row["cells"] = m.group(1) if m else ""
    m = re.search(r"time step ([0-9.e+-]+) s", done.stdout)
    row["time_step"] = m.group(1) if m else ""
    m = re.search(r"done: (\d+) steps .* \(([0-9.]+) ns per cell-step\)",
                  done.stdout)
    row["steps"], row["ns_per_cell_step"] = m.groups() if m else ("", "")
    if done.returncode != 0:
        sys.stderr.write(done.stdout + done.stderr)
    joints = variant.read_csv(os.path.join(out, "joints.csv"))
    slip = "joint mean slip"
    for t in (2, 5, 10):
        row[f"slip_{t}"] = f"{variant.value_at(joints, slip, t):.5f}"
    end = float(joints[-1]["time"])
    row["end_time"] = f"{end:.3f}"
    row["slip_end"] = f"{float(joints[-1][slip]):.5f}"
    row["rate_last_s"] = (f"{float(joints[-1][slip]) - variant.value_at(joints, slip, end - 1):.6f}")
    block_columns(row, out)
    passed = [float(r["time"]) for r in joints if float(r[slip]) >= u_star()]
    row["failure_time"] = (f"{passed[0]:.3f}" if passed and case == "degrading"
                           else "")
    energy = variant.read_csv(os.path.join(out, "energy.csv"))
    row["max_balance_error_pct"] = (
        f"{100 * max(abs(float(r['balance_error'])) for r in energy):.4f}")
    row["broken_interfaces"] = energy[-1]["broken_interfaces"]
    return row


def upgrade_table(path):
    """The (case, h_block, h_near, h_far, safety) of the runs in the table
    at PATH, which is created if missing. A table of an earlier version of
    this script is rewritten with the current columns, the block's
    displacement read again from the runs' output where it is missing."""
    if not os.path.exists(path):
        with open(path, "w", newline="") as f:
            csv.writer(f).writerow(COLUMNS)
        return set()
    old = variant.read_csv(path)
    if old and list(old[0].keys()) != COLUMNS:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, COLUMNS, restval="")
            w.writeheader()
            for r in old:
                r = {k: r.get(k, "") for k in COLUMNS}
                out = os.path.join(
                    os.path.abspath("output/variants"),
                    run_name(r["case"], r["h_block"], r["h_near"],
                             r["h_far"], r["safety"]))
                if not r["block_10"] and os.path.isdir(out):
                    block_columns(r, out)
                w.writerow(r)
    return {(r["case"], r["h_block"], r["h_near"], r["h_far"], r["safety"])
            for r in old}


def run_study(args):
    fdem, path = args[0], args[1]
    opts = dict(cases="degrading,constant", h="3,2.12,1.5,1.06,0.75",
                safety="0.9,0.5", near="2.5", far="6", toe="", threads="1")
    i = 2
    while i < len(args):
        opts[args[i].lstrip("-")] = args[i + 1]
        i += 2
    done = upgrade_table(path)
    # Cheapest first: coarse meshes and large steps.
    plan = [(c, h, s) for h in opts["h"].split(",")
            for s in opts["safety"].split(",")
            for c in opts["cases"].split(",")]
    for case, h, s in plan:
        key = (case, h, opts["near"], opts["far"], s)
        if key in done:
            continue
        row = measure(fdem, case, h, opts["near"], opts["far"], s,
                      opts["threads"], opts["toe"])
        with open(path, "a", newline="") as f:
            csv.DictWriter(f, COLUMNS).writerow(row)
        print(", ".join(f"{k} {row[k]}" for k in COLUMNS), flush=True)


def richardson(hs, qs):
    """Limit, observed order and GCI of the three finest (h, q) pairs."""
    (h1, q1), (h2, q2), (h3, q3) = sorted(zip(hs, qs))[:3]  # h1 finest
    r21, r32 = h2 / h1, h3 / h2
    e21, e32 = q2 - q1, q3 - q2
    if e21 == 0 or e32 == 0 or e32 / e21 <= 0:
        return None  # not in the asymptotic range: oscillating or exact
    # Observed order for a non-constant ratio (Celik et al. 2008), fixed
    # point iteration.
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(50):
        s = 1.0
        qq = math.log((r21 ** p - s) / (r32 ** p - s))
        p = abs(math.log(abs(e32 / e21)) + qq) / math.log(r21)
    limit = q1 + (q1 - q2) / (r21 ** p - 1)
    gci = 1.25 * abs((q1 - q2) / (r21 ** p - 1))
    return limit, p, gci


def report(path):
    rows = [r for r in variant.read_csv(path) if r["exit"] == "0"]
    groups = {}
    for r in rows:
        groups.setdefault((r["case"], r["safety"], r["h_near"], r["h_far"]),
                          []).append(r)
    for (case, safety, near, far), rs in sorted(groups.items()):
        rs.sort(key=lambda r: -float(r["h_block"]))
        print(f"\n{case}, safety factor {safety}, h_near {near}, h_far {far}")
        print("  h_block: " + ", ".join(r["h_block"] for r in rs))
        for q in QUANTITIES:
            vals = [(float(r["h_block"]), float(r[q])) for r in rs if r[q]]
            if not vals:
                continue
            line = f"  {q}: " + ", ".join(f"{v:.4g}" for _, v in vals)
            if len(vals) >= 3:
                fit = richardson(*zip(*vals))
                line += (f"; limit {fit[0]:.4g} +- {fit[2]:.2g} (order "
                         f"{fit[1]:.2f})" if fit else
                         "; no monotone convergence on the three finest")
            print(line)


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "--refill":
        # Rewrites the table with the current columns (nothing is run).
        upgrade_table(sys.argv[2])
    elif len(sys.argv) >= 3 and sys.argv[1] == "--report":
        report(sys.argv[2])
    elif len(sys.argv) >= 3:
        run_study(sys.argv[1:])
    else:
        sys.stdout.write(__doc__)
        sys.exit(2)
