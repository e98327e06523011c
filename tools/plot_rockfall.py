#!/usr/bin/python3
"""Design quantities and charts of a rock fall run (prm/rockfall.prm).

Usage:
  /usr/bin/python3 tools/plot_rockfall.py RUN_DIR [FIG_DIR [PREFIX [T_MAX]]]

Reads RUN_DIR/energy.csv, trajectories.csv, walls.csv and writes to FIG_DIR
(default RUN_DIR): PREFIX_kinetic.png (kinetic energy of the boulders and
their fragments vs time, paper Fig. 12), PREFIX_trajectories.png (centroid
paths over the slope outline), PREFIX_wall.png (force on the wall and the
energy it took vs time), PREFIX_fragments.png (final fragment size
distribution and mass vs distance from the toe), and PREFIX_design.csv
(quantity, value, unit). Prints the table. T_MAX: use the series only up to
that time (e.g. while the energy balance still closes).

  /usr/bin/python3 tools/plot_rockfall.py --motion RUN_DIR T0 T1

prints per boulder (parent) the displacement of its largest fragment's
centroid and its rotation between T0 and T1, whether it moved
(displacement > 5 cm against the support under it: the nearest point of
the other bodies in the VTU snapshots nearest to T0 and T1, which on a
compliant base move with the ground; against the fixed frame without
snapshots), how (sliding, sliding + rotation above 10 deg,
rolling above 90 deg) and whether it fell (its largest fragment ended past
the toe, off the slope), and the counts of each.
"""
import csv
import math
import os
import re
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOE = 0.0
WALL_X = -35.0
WALL_H = 4.0


def read_csv(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        cols = defaultdict(list)
        for row in r:
            if len(row) != len(head):
                continue
            for h, v in zip(head, row):
                cols[h].append(float(v))
    return cols


def read_trajectories(path):
    """{time: [rows]} with rows as dicts, and the sorted times."""
    by_time = defaultdict(list)
    with open(path) as f:
        r = csv.DictReader(f)
        for row in r:
            try:
                d = {k: float(v) for k, v in row.items()}
            except (TypeError, ValueError):
                continue
            by_time[d["time"]].append(d)
    return by_time, sorted(by_time)


def largest_per_parent(rows):
    best = {}
    for d in rows:
        p = int(d["parent"])
        if p not in best or d["mass"] > best[p]["mass"]:
            best[p] = d
    return best


def support_displacement(run, t):
    """The displacement field of the bodies the boulders rest on (every
    body's snapshot but the boulders') in the VTU snapshot nearest to t:
    (reference points, displacements), or None without snapshots or VTK.
    On a compliant base the slope moves with the ground, and a boulder at
    rest on it moves with it."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        return None
    pvd = os.path.join(run, "solution.pvd")
    if not os.path.exists(pvd):
        return None
    sets = [(float(d.get("timestep")), d.get("file"))
            for d in ET.parse(pvd).getroot().iter("DataSet")]
    if not sets:
        return None
    _, name = min(sets, key=lambda x: abs(x[0] - t))
    index = re.search(r"-(\d+)\.pvtu$", name).group(1)
    pts, disp = [], []
    for f in sorted(os.listdir(run)):
        m = re.match(r"solution-(.+)-" + index + r"\.vtu$", f)
        if not m or m.group(1) == "boulders":
            continue
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(os.path.join(run, f))
        r.Update()
        g = r.GetOutput()
        u = g.GetPointData().GetArray("displacement")
        if u is None:
            continue
        x = vtk_to_numpy(g.GetPoints().GetData())[:, :2]
        d = vtk_to_numpy(u)[:, :2]
        pts.append(x - d)
        disp.append(d)
    if not pts:
        return None
    return np.concatenate(pts), np.concatenate(disp)


def motion(run, t0, t1):
    by_time, times = read_trajectories(os.path.join(run, "trajectories.csv"))
    ta = min(times, key=lambda t: abs(t - t0))
    tb = min(times, key=lambda t: abs(t - t1))
    a = largest_per_parent(by_time[ta])
    b = largest_per_parent(by_time[tb])
    # Rotation: the time integral of omega of the largest piece.
    rot = defaultdict(float)
    prev = None
    for t in times:
        if t < ta or t > tb:
            continue
        if prev is not None:
            cur = largest_per_parent(by_time[t])
            for p, d in cur.items():
                rot[p] += d["omega"] * (t - prev)
        prev = t
    # A boulder moved if it moved more than 5 cm against the support under
    # it (the nearest point of the other bodies to its centroid at t0),
    # which moves with the ground on a compliant base; without snapshots,
    # against the fixed frame.
    sa, sb = support_displacement(run, ta), support_displacement(run, tb)
    relative = sa is not None and sb is not None
    moved, fell, hows = [], [], defaultdict(int)
    print("boulder  dx[m]    dy[m]    |d|[m]  %s rotation[deg]  pieces  "
          "moved  fell  how" % ("|d - support|[m]" if relative else ""))
    for p in sorted(a):
        if p not in b:
            continue
        dx = b[p]["cx"] - a[p]["cx"]
        dy = b[p]["cy"] - a[p]["cy"]
        dist = math.hypot(dx, dy)
        rel = ""
        if relative:
            c = np.array([a[p]["cx"], a[p]["cy"]])
            ka = int(np.argmin(((sa[0] - c) ** 2).sum(axis=1)))
            kb = int(np.argmin(((sb[0] - c) ** 2).sum(axis=1)))
            du = sb[1][kb] - sa[1][ka]
            dist = math.hypot(dx - du[0], dy - du[1])
            rel = "%16.3f " % dist
        th = math.degrees(rot[p])
        n = sum(1 for d in by_time[tb] if int(d["parent"]) == p)
        mv = dist > 0.05
        how = "-"
        if mv:
            how = ("rolling" if abs(th) > 90 else
                   "sliding + rotation" if abs(th) > 10 else "sliding")
        down = b[p]["cx"] < TOE
        if mv:
            moved.append(p + 1)
            hows[how] += 1
        if down:
            fell.append(p + 1)
        print("%7d %8.3f %8.3f %8.3f %s%12.1f %7d  %5s  %4s  %s" %
              (p + 1, dx, dy, math.hypot(dx, dy), rel, th, n,
               "yes" if mv else "no", "yes" if down else "no", how))
    print("moved (%d of %d): %s" % (len(moved), len(a), " ".join(map(str, moved))))
    print("how: " + ", ".join("%s %d" % kv for kv in sorted(hows.items())))
    print("fell past the toe (%d of %d): %s" %
          (len(fell), len(a), " ".join(map(str, fell))))
    return len(moved), len(fell)


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--motion":
        motion(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
        return
    run = sys.argv[1]
    fig = sys.argv[2] if len(sys.argv) > 2 else run
    pre = sys.argv[3] if len(sys.argv) > 3 else "rockfall"
    t_max = float(sys.argv[4]) if len(sys.argv) > 4 else float("inf")
    os.makedirs(fig, exist_ok=True)
    by_time, times = read_trajectories(os.path.join(run, "trajectories.csv"))
    times = [t for t in times if t <= t_max + 1e-9]
    design = []

    # 1. Kinetic energy of the falling mass (all boulder fragments).
    ke = [sum(d["kinetic"] for d in by_time[t]) for t in times]
    ipk = max(range(len(ke)), key=lambda i: ke[i])
    design.append(("peak kinetic energy of the boulders", ke[ipk] / 1e3, "kJ/m"))
    design.append(("time of the peak", times[ipk], "s"))
    t_end = times[-1]
    design.append(("end of the run", t_end, "s"))
    design.append(("kinetic energy at the end / peak", ke[-1] / ke[ipk] if ke[ipk] else 0, "-"))
    plt.figure(figsize=(7, 4))
    plt.plot(times, [k / 1e3 for k in ke], lw=1)
    plt.xlabel("time [s]")
    plt.ylabel("kinetic energy of the boulders [kJ/m]")
    plt.title("Rock fall: total kinetic energy (cf. paper Fig. 12)" +
              ("" if math.isinf(t_max) else ", to t = %g s" % t_max))
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(fig, pre + "_kinetic.png"), dpi=120)
    plt.close()

    # 2. Trajectories over the slope outline.
    paths = defaultdict(lambda: ([], []))
    for t in times:
        for d in by_time[t]:
            key = (int(d["parent"]), int(d["fragment"]))
            paths[key][0].append(d["cx"])
            paths[key][1].append(d["cy"])
    plt.figure(figsize=(10, 4.5))
    xj = 30 / math.tan(math.radians(25))
    plt.plot([-80, 0, xj, 90], [0, 0, 30, 30], "k-", lw=1.5, label="slope (joint surface)")
    plt.plot([0, 30, xj], [0, 30, 30], "k--", lw=0.8, label="boulder wedge at t = 0")
    plt.fill([WALL_X, WALL_X, WALL_X - 0.5, WALL_X - 0.5], [0, WALL_H, WALL_H, 0],
             color="0.3", label="rigid wall")
    cmap = plt.get_cmap("viridis")
    for (p, f), (xs, ys) in paths.items():
        if len(xs) < 2:
            continue
        plt.plot(xs, ys, "-", lw=0.6, color=cmap(p / 29.0))
    last = by_time[t_end]
    plt.scatter([d["cx"] for d in last], [d["cy"] for d in last],
                s=[max(2, d["mass"] / 2000) for d in last], c="r", zorder=3,
                label="final centroids (size ~ mass)")
    plt.gca().set_aspect("equal")
    plt.xlim(-82, 70)
    plt.ylim(-3, 35)
    plt.xlabel("x [m] (toe at 0)")
    plt.ylabel("y [m]")
    plt.legend(fontsize=7, loc="upper left")
    plt.title("Centroid trajectories of boulders and fragments (colour: boulder)")
    plt.tight_layout()
    plt.savefig(os.path.join(fig, pre + "_trajectories.png"), dpi=120)
    plt.close()

    # 3. Run-out and the wall.
    total = sum(d["mass"] for d in last)
    dist = [(TOE - d["cx"], d) for d in last]
    runout = max(x for x, d in dist)
    on_slope = sum(1 for x, d in dist if d["cx"] > TOE)
    stopped = sum(1 for x, d in dist if WALL_X < d["cx"] <= TOE)
    beyond = sum(1 for x, d in dist if d["cx"] <= WALL_X)
    m_stopped = sum(d["mass"] for x, d in dist if WALL_X < d["cx"] <= TOE)
    m_beyond = sum(d["mass"] for x, d in dist if d["cx"] <= WALL_X)
    parents_stopped = {int(d["parent"]) for x, d in dist if WALL_X < d["cx"] <= TOE}
    parents_beyond = {int(d["parent"]) for x, d in dist if d["cx"] <= WALL_X}
    parents_slope = {int(d["parent"]) for x, d in dist if d["cx"] > TOE}
    design += [
        ("run-out: largest distance of a final centroid from the toe", runout, "m"),
        ("fragments still on the slope (x > 0)", on_slope, "-"),
        ("fragments between toe and wall (stopped by the wall)", stopped, "-"),
        ("fragments beyond the wall", beyond, "-"),
        ("boulders with a piece between toe and wall", len(parents_stopped), "-"),
        ("boulders with a piece beyond the wall", len(parents_beyond), "-"),
        ("boulders with a piece on the slope", len(parents_slope), "-"),
        ("mass between toe and wall / total", m_stopped / total, "-"),
        ("mass beyond the wall / total", m_beyond / total, "-"),
    ]
    wpath = os.path.join(run, "walls.csv")
    if os.path.exists(wpath):
        w = read_csv(wpath)
        n = sum(1 for x in w["time"] if x <= t_max + 1e-9)
        w = {k: v[:n] for k, v in w.items()}
        t = w["time"]
        F = [math.hypot(a, b) for a, b in zip(w["wall_fx"], w["wall_fy"])]
        iF = max(range(len(F)), key=lambda i: F[i])
        design += [
            ("peak force on the wall (at CSV times)", F[iF] / 1e3, "kN/m"),
            ("time of the peak force", t[iF], "s"),
            ("horizontal impulse on the wall", w["wall_impulse_x"][-1] / 1e3, "kN s/m"),
            ("largest energy taken by the wall", max(w["wall_energy"]) / 1e3, "kJ/m"),
            ("energy taken by the wall at the end", w["wall_energy"][-1] / 1e3, "kJ/m"),
        ]
        fig_, ax = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        ax[0].plot(t, [f / 1e3 for f in F], lw=0.8)
        ax[0].set_ylabel("|force| on wall [kN/m]")
        ax[0].grid(alpha=0.3)
        ax[1].plot(t, [e / 1e3 for e in w["wall_energy"]], lw=0.8)
        ax[1].set_ylabel("energy taken [kJ/m]")
        ax[1].set_xlabel("time [s]")
        ax[1].grid(alpha=0.3)
        ax[0].set_title("Impact on the 4 m rigid wall at 35 m from the toe")
        plt.tight_layout()
        plt.savefig(os.path.join(fig, pre + "_wall.png"), dpi=120)
        plt.close()

    # 4. Final fragmentation.
    masses = sorted((d["mass"] for d in last), reverse=True)
    design += [
        ("final fragments", len(masses), "-"),
        ("largest fragment", masses[0], "kg/m"),
        ("median fragment", masses[len(masses) // 2], "kg/m"),
        ("smallest fragment", masses[-1], "kg/m"),
        ("fragments below 1 % of the mean initial boulder",
         sum(1 for m in masses if m < 0.01 * total / 29), "-"),
    ]
    fig_, ax = plt.subplots(1, 2, figsize=(10, 4))
    bins = [10 ** (k / 4) for k in range(4 * 1, 4 * 6 + 1)]
    ax[0].hist(masses, bins=bins, color="C0", edgecolor="k")
    ax[0].set_xscale("log")
    ax[0].set_xlabel("fragment mass [kg/m]")
    ax[0].set_ylabel("count")
    ax[0].set_title("Final fragment sizes (%d fragments)" % len(masses))
    xs = [TOE - d["cx"] for d in last]
    ax[1].hist(xs, bins=range(-70, 84, 4), weights=[d["mass"] / 1e3 for d in last],
               color="C1", edgecolor="k")
    ax[1].axvline(-WALL_X, color="k", ls="--", label="wall")
    ax[1].axvline(0, color="0.5", ls=":", label="toe")
    ax[1].set_xlabel("distance from the toe [m] (negative: still on the slope)")
    ax[1].set_ylabel("mass [t/m]")
    ax[1].legend(fontsize=8)
    ax[1].set_title("Final mass vs distance from the toe")
    plt.tight_layout()
    plt.savefig(os.path.join(fig, pre + "_fragments.png"), dpi=120)
    plt.close()

    # Energy balance of the run.
    e = read_csv(os.path.join(run, "energy.csv"))
    err = [b for x, b in zip(e["time"], e["balance_error"]) if x <= t_max + 1e-9]
    design.append(("largest energy balance error", max(err), "-"))

    with open(os.path.join(fig, pre + "_design.csv"), "w") as f:
        f.write("quantity,value,unit\n")
        for q, v, u in design:
            f.write('"%s",%.6g,%s\n' % (q, v, u))
    for q, v, u in design:
        print("%-60s %12.6g %s" % (q, v, u))


if __name__ == "__main__":
    main()
