#!/usr/bin/python3
"""Speed against accuracy on the planar slide, one panel per question, from
the CSVs the runs wrote (issue 20, item 4).

usage: /usr/bin/python3 tools/speed_accuracy.py FDEM OUT.png OUT.csv \
           STATIC.csv CONVERGENCE.csv [TOE.csv]

Left, the static critical angle: each FEM/DEM mesh's bisection
(tools/planar_slide_static_bisection.py, STATIC.csv) drawn run by run, x =
the CPU seconds spent so far, y = |estimate - 25.000 deg| (the limit
equilibrium of the rigid block, the reference); the Pareto front over all
points. LEM itself is exact here by construction: it is a line at its cost
(measured by running FDEM --method lem on prm/planar_slide.prm), not a point
at an invented error.

Right, the seismic displacement of the block at 10 s on the 40 deg joint:
there is no converged reference on the scene meshes (doc/validation.md
0.1: it grows with 1 / h until the toe is resolved), so the panel shows
the values themselves against cost, beside rigid-block Newmark on the
block-base motion and the paper's 0.8 m. CONVERGENCE.csv is
tools/planar_slide_convergence.py's table (CPU seconds where measured, else
the stepping time cells x steps x ns per cell-step, drawn hollow); TOE.csv,
if given, has rows h_block,h_toe,relaxed,wall_s,block_10 of runs with a
refined toe (one thread each, two at a time on the 2 cores; hollow where
the initial relaxation stopped at its step limit).

OUT.csv gets every point drawn (panel, label, cost_s, value, error)."""
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import planar_slide_static_bisection as bisection  # noqa: E402
import planar_slide_variant as variant  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEM_ANGLE = 25.0
NEWMARK_BLOCK_BASE = 0.346  # m, doc/validation.md section 4 (glued run)
PAPER = 0.8                 # m, Lisjak & Grasselli 2011, sec. 4.1


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def lem_cost(fdem):
    """CPU seconds of FDEM --method lem on the scene (mesh read included)."""
    with tempfile.TemporaryDirectory() as d:
        for f in ("planar_slide.prm", "planar_slide.geo"):
            with open(os.path.join(root, "prm", f)) as src, \
                    open(os.path.join(d, f), "w") as dst:
                dst.write(src.read())
        c0 = variant.children_cpu()
        subprocess.run([fdem, "--overwrite", "--method", "lem",
                        os.path.join(d, "planar_slide.prm")], check=True,
                       cwd=d, stdout=subprocess.DEVNULL)
        return variant.children_cpu() - c0


def bisection_points(rows):
    """Per mesh, after each run: (cumulative CPU, estimate, runs). The estimate
    interpolates the acceleration in tan phi between the bracketing runs
    (as the bisection tool does); there is none until both sides are
    found."""
    by = {}
    for r in rows:
        by.setdefault(r["h_block"], []).append(r)
    out = {}
    for h, runs in by.items():
        cost, pts = 0.0, []
        lo = hi = None  # (phi, acceleration)
        for n, r in enumerate(runs, 1):
            cost += float(r["cpu_s"])
            phi, a = float(r["phi"]), float(r["acceleration"])
            if a > 0 and (lo is None or phi > lo[0]):
                lo = (phi, a)
            if a <= 0 and (hi is None or phi < hi[0]):
                hi = (phi, a)
            # No estimate before the angle is bracketed (the first run sits
            # at the middle of the search interval, which says nothing).
            if lo and hi:
                pts.append((cost, bisection.interpolated_angle(*lo, *hi), n))
        out[h] = pts
    return out


def pareto(points):
    """The points no other point beats in both cost and error."""
    front, best = [], float("inf")
    for c, e in sorted(points):
        if e < best:
            front.append((c, e))
            best = e
    return front


def main():
    fdem, png, table, static_csv, conv_csv = sys.argv[1:6]
    fdem = os.path.abspath(fdem)
    toe_csv = sys.argv[6] if len(sys.argv) > 6 else None
    points = []
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))

    lem = lem_cost(fdem)
    everything = []
    for h, pts in sorted(bisection_points(read(static_csv)).items(),
                         key=lambda kv: -float(kv[0])):
        xs = [c for c, _, _ in pts]
        ys = [abs(e - LEM_ANGLE) for _, e, _ in pts]
        a1.loglog(xs, ys, "o-", label=f"FEM/DEM h {h} m, run by run")
        for c, e, n in pts:
            points.append(("static critical angle",
                           f"FEM/DEM h {h} m, {n} runs", c, e,
                           abs(e - LEM_ANGLE)))
            everything.append((c, abs(e - LEM_ANGLE)))
    front = pareto(everything)
    a1.loglog([c for c, _ in front], [e for _, e in front], "k--", lw=1,
              label="Pareto front (FEM/DEM)")
    a1.axvline(lem, color="tab:blue", ls=":")
    a1.text(lem * 1.15, max(e for _, e in everything) * 0.8,
            f"LEM: {LEM_ANGLE:.3f} deg, exact for\nthe rigid block by "
            f"construction,\n{lem:.2f} s CPU", color="tab:blue", fontsize=8,
            va="top")
    points.append(("static critical angle", "LEM (exact by construction)",
                   lem, LEM_ANGLE, 0.0))
    a1.set_xlabel("CPU [s] (one core)")
    a1.set_ylabel("|critical angle - 25.000 deg| [deg]")
    a1.set_title("Static critical angle")
    a1.legend(fontsize=7, loc="lower left")
    a1.grid(True, which="both", alpha=0.3)

    for r in read(conv_csv):
        if r["case"] != "constant":
            continue
        if r["cpu_s"]:
            cost, hollow = float(r["cpu_s"]), False
        else:
            cost = (float(r["cells"]) * float(r["steps"]) *
                    float(r["ns_per_cell_step"]) * 1e-9)
            hollow = True
        y = float(r["block_10"])
        a2.semilogx(cost, y, "o", color="tab:green",
                    mfc="none" if hollow else "tab:green")
        a2.annotate(f"h {r['h_block']}, {r['safety']}", (cost, y),
                    textcoords="offset points", xytext=(4, -10), fontsize=7)
        points.append(("seismic displacement at 10 s",
                       f"FEM/DEM h {r['h_block']} m, safety {r['safety']}",
                       cost, y, ""))
    if toe_csv:
        for r in read(toe_csv):
            cost, y = float(r["wall_s"]), float(r["block_10"])
            # Hollow: the relaxation stopped at its step limit (2.8e-4 of
            # the largest nodal weight unbalanced), before the scene's
            # limit was raised.
            a2.semilogx(cost, y, "s", color="tab:red",
                        mfc="tab:red" if r["relaxed"] == "yes" else "none")
            a2.annotate(f"h {r['h_block']}, toe {r['h_toe']}", (cost, y),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
            points.append(("seismic displacement at 10 s",
                           f"FEM/DEM h {r['h_block']} m, toe {r['h_toe']} m",
                           cost, y, ""))
    a2.axhline(NEWMARK_BLOCK_BASE, color="tab:pink", ls="--",
               label="Newmark, block-base motion (needs a FEM/DEM run)")
    a2.axhline(PAPER, color="grey", ls=":", label="paper, about 0.8 m")
    a2.plot([], [], "o", color="tab:green", label="FEM/DEM (h_block, safety)")
    if toe_csv:
        a2.plot([], [], "s", color="tab:red",
                 label="FEM/DEM, toe's tip refined (wall time)")
    a2.set_xlabel("CPU [s] (hollow: stepping time from ns per cell-step)")
    a2.set_ylabel("block displacement at 10 s [m]")
    a2.set_title("Seismic displacement, 40 deg joint: the toe decides")
    a2.legend(fontsize=7, loc="upper left")
    a2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    with open(table, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["panel", "label", "cost_s", "value", "error"])
        for p in points:
            w.writerow([p[0], p[1], f"{p[2]:.2f}",
                        f"{p[3]:.4f}", p[4] if p[4] == "" else f"{p[4]:.4f}"])


if __name__ == "__main__":
    main()
