#!/usr/bin/python3
"""Speed against accuracy, one panel per question, from the CSVs the runs
wrote (issue 20, item 4).

usage: /usr/bin/python3 tools/speed_accuracy.py FDEM OUT.png OUT.csv \
           STATIC.csv CONVERGENCE.csv [--toe TOE.csv] [--resolved RESOLVED.csv] \
           [--newmark-site SLIP,CPU] [--rockfall SPREAD.csv]

Left, the static critical angle: each FEM/DEM mesh's bisection
(tools/planar_slide_static_bisection.py, STATIC.csv) drawn run by run, x =
the CPU seconds spent so far, y = |estimate - 25.000 deg| (the limit
equilibrium of the rigid block, the reference); the Pareto front over all
points. LEM itself is exact here by construction: it is a line at its cost
(measured by running FDEM --method lem on prm/planar_slide.prm), not a point
at an invented error.

Middle, the seismic displacement of the block at 10 s on the 40 deg joint.
With RESOLVED.csv (tools/planar_slide_convergence.py's table on the scene's
mesh, the toe's tip at min(h_block, 0.5 m)), the reference is the mean of
its runs on the two finest meshes (both step factors) and y = |value -
reference|; those runs are drawn hollow (they make the reference), the
reference's spread (half its range) is a band. Points: FEM/DEM on the
resolved meshes (RESOLVED.csv), on the meshes with the tip at h_block
(CONVERGENCE.csv; CPU where measured, else the stepping time, hollow),
the runs of TOE.csv (rows h_block,h_toe,relaxed,wall_s,block_10), Newmark
on the input motion (run here: FDEM --method newmark) and on the site's
motion (--newmark-site: its slip and the CPU of the glued FEM/DEM run that
gives the motion plus Newmark's own). Pseudo-static answers "stable" with
no displacement: a line at its cost, stated in words. Without RESOLVED.csv
the panel shows the values themselves.

Right (with --rockfall), the rock fall's run-out of the farthest node on
the paper's input: a chaotic quantity, whose reference is the mean of the
study's members (tools/study_spread.py's table of members, SPREAD.csv).
Each member alone is one point at its wall time with y = |run-out - mean|;
the mean of the first n members is a point at their summed wall time with
y = the 95 % half-width of the mean (Student t). The cost of the answer is
the number of members, not a mesh.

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
import study_spread  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEM_ANGLE = 25.0
PAPER = 0.8                 # m, Lisjak & Grasselli 2011, sec. 4.1


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def method_cost(fdem, method):
    """CPU seconds of FDEM --method METHOD on the scene (mesh read
    included)."""
    with tempfile.TemporaryDirectory() as d:
        for f in ("planar_slide.prm", "planar_slide.geo"):
            with open(os.path.join(root, "prm", f)) as src, \
                    open(os.path.join(d, f), "w") as dst:
                dst.write(src.read())
        c0 = variant.children_cpu()
        subprocess.run([fdem, "--overwrite", "--method", method,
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


def options(args):
    opts = {}
    i = 0
    while i < len(args):
        opts[args[i].lstrip("-")] = args[i + 1]
        i += 2
    return opts


def static_panel(ax, fdem, static_csv, points):
    lem = method_cost(fdem, "lem")
    everything = []
    for h, pts in sorted(bisection_points(read(static_csv)).items(),
                         key=lambda kv: -float(kv[0])):
        if not pts:
            continue
        xs = [c for c, _, _ in pts]
        ys = [abs(e - LEM_ANGLE) for _, e, _ in pts]
        ax.loglog(xs, ys, "o-", label=f"FEM/DEM h {h} m, run by run")
        for c, e, n in pts:
            points.append(("static critical angle",
                           f"FEM/DEM h {h} m, {n} runs", c, e,
                           abs(e - LEM_ANGLE)))
            everything.append((c, abs(e - LEM_ANGLE)))
    # A mesh whose block slid at every angle tried has no estimate: its
    # error is at least the highest angle's distance from 25 deg.
    by = {}
    for r in read(static_csv):
        by.setdefault(r["h_block"], []).append(r)
    for h, runs in by.items():
        if all(float(r["acceleration"]) > 0 for r in runs):
            top = max(float(r["phi"]) for r in runs)
            cost = sum(float(r["cpu_s"]) for r in runs)
            ax.loglog(cost, top - LEM_ANGLE, "^", color="black",
                      label=f"FEM/DEM h {h} m: slides at every angle up to "
                      f"{top:.2f} deg (error above)")
            points.append(("static critical angle",
                           f"FEM/DEM h {h} m, not bracketed (> {top:.4f})",
                           cost, top, top - LEM_ANGLE))
    front = pareto(everything)
    ax.loglog([c for c, _ in front], [e for _, e in front], "k--", lw=1,
              label="Pareto front (FEM/DEM)")
    ax.axvline(lem, color="tab:blue", ls=":")
    ax.text(lem * 1.15, max(e for _, e in everything) * 0.8,
            f"LEM: {LEM_ANGLE:.3f} deg, exact for\nthe rigid block by "
            f"construction,\n{lem:.2f} s CPU", color="tab:blue", fontsize=8,
            va="top")
    points.append(("static critical angle", "LEM (exact by construction)",
                   lem, LEM_ANGLE, 0.0))
    ax.set_xlabel("CPU [s] (one core)")
    ax.set_ylabel("|critical angle - 25.000 deg| [deg]")
    ax.set_title("Static critical angle")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.08, 0.9))
    ax.grid(True, which="both", alpha=0.3)


def resolved_reference(rows):
    """Mean and half range of block_10 on the two finest meshes."""
    rows = [r for r in rows if r["case"] == "constant" and r["block_10"]]
    hs = sorted({float(r["h_block"]) for r in rows})[:2]
    vals = [float(r["block_10"]) for r in rows if float(r["h_block"]) in hs]
    return (sum(vals) / len(vals), 0.5 * (max(vals) - min(vals)), hs)


def seismic_panel(ax, fdem, conv_csv, opts, points):
    name = "seismic displacement at 10 s"
    ref = None
    if "resolved" in opts:
        resolved = read(opts["resolved"])
        ref, spread, finest = resolved_reference(resolved)
    # Errors against the reference, or the values without one; an error
    # is drawn at 1e-3 m at least (log axis).
    y_of = ((lambda v: max(abs(v - ref), 1e-3)) if ref is not None
            else (lambda v: v))
    plot = ax.loglog if ref is not None else ax.semilogx

    def point(label, cost, value, style, color, filled=True, note=None):
        plot(cost, y_of(value), style, color=color,
             mfc=color if filled else "none")
        if note:
            ax.annotate(note, (cost, y_of(value)), textcoords="offset points",
                        xytext=(4, 3), fontsize=6)
        points.append((name, label, cost, value,
                       abs(value - ref) if ref is not None else ""))

    for r in read(conv_csv):
        if r["case"] != "constant":
            continue
        if r["cpu_s"]:
            cost, measured = float(r["cpu_s"]), True
        else:
            cost = (float(r["cells"]) * float(r["steps"]) *
                    float(r["ns_per_cell_step"]) * 1e-9)
            measured = False
        point(f"FEM/DEM h {r['h_block']} m, tip at h_block, safety "
              f"{r['safety']}", cost, float(r["block_10"]), "o", "tab:green",
              measured, f"h {r['h_block']}, {r['safety']}")
    if "toe" in opts and ref is None:
        for r in read(opts["toe"]):
            point(f"FEM/DEM h {r['h_block']} m, toe {r['h_toe']} m",
                  float(r["wall_s"]), float(r["block_10"]), "s", "tab:red",
                  r["relaxed"] == "yes", f"h {r['h_block']}, toe {r['h_toe']}")
    if ref is not None:
        for r in resolved:
            if r["case"] != "constant" or not r["block_10"]:
                continue
            h = float(r["h_block"])
            point(f"FEM/DEM h {r['h_block']} m, tip refined, safety "
                  f"{r['safety']}", float(r["cpu_s"]), float(r["block_10"]),
                  "s", "tab:red", h not in finest,
                  f"h {r['h_block']}, {r['safety']}")
        ax.axhspan(1e-3, max(spread, 1e-3), color="tab:red", alpha=0.12)
        ax.text(0.02, 0.03, 
                f"reference {ref:.3f} m +- {spread:.3f} m: the mean of the "
                f"finest meshes (h {finest[0]:g}, {finest[1]:g} m)",
                fontsize=7, color="tab:red", transform=ax.transAxes)
    nm_input = method_cost(fdem, "newmark")
    point("Newmark, input motion (no slip: 0.20 g below a_y 0.268 g)",
          nm_input, 0.0, "D", "tab:purple", True, "Newmark, input")
    if "newmark-site" in opts:
        slip, cost = (float(v) for v in opts["newmark-site"].split(","))
        point("Newmark, block-base motion of the glued FEM/DEM run "
              "(its CPU included)", cost, slip, "D", "tab:pink", True,
              "Newmark, site")
    ps = method_cost(fdem, "pseudo-static")
    ax.axvline(ps, color="tab:brown", ls=":")
    ax.text(ps * 1.1, 0.8, f"pseudo-static, {ps:.2f} s:\nFS 1.14, "
            "\"stable\",\nno displacement", fontsize=7, color="tab:brown",
            va="top", transform=ax.get_xaxis_transform())
    points.append((name, "pseudo-static (FS 1.14: stable, no displacement)",
                   ps, 0.0, ref if ref is not None else ""))
    ax.set_xlabel("CPU [s] (hollow green: stepping time only)")
    if ref is not None:
        # The front over the points that do not make the reference.
        own = [(p[2], max(p[4], 1e-3)) for p in points
               if p[0] == name and p[4] != "" and "tip refined" not in p[1]
               or (p[0] == name and "tip refined" in p[1]
                   and f"h {finest[0]:g} m" not in p[1]
                   and f"h {finest[1]:g} m" not in p[1])]
        front = pareto(own)
        ax.loglog([c for c, _ in front], [e for _, e in front], "k--",
                  lw=1)
        ax.set_ylabel("|block displacement at 10 s - reference| [m]")
        ax.axhline(ref, color="grey", ls=":", lw=0.8)
        ax.text(0.6, ref * 1.05, "error of \"no displacement\"", fontsize=6,
                color="grey", transform=ax.get_yaxis_transform())
    else:
        ax.set_ylabel("block displacement at 10 s [m]")
        ax.axhline(PAPER, color="grey", ls=":", label="paper, about 0.8 m")
    ax.set_title("Seismic displacement at 10 s, 40 deg joint")
    ax.grid(True, which="both", alpha=0.3)


def rockfall_panel(ax, spread_csv, points):
    name = "rock-fall run-out (paper's input)"
    rows = [r for r in read(spread_csv) if r["status"] == "ok"]
    runout = [float(r["runout_max_m"]) for r in rows]
    wall = [float(r["wall_seconds"]) for r in rows]
    mean = sum(runout) / len(runout)
    for r, x, w in zip(rows, runout, wall):
        ax.loglog(w, abs(x - mean), "o", color="tab:orange")
        points.append((name, f"one run ({r['member']})", w, x,
                       abs(x - mean)))
    xs, ys = [], []
    for n in range(2, len(runout) + 1):
        s = study_spread.summary(runout[:n])
        xs.append(sum(wall[:n]))
        ys.append(s["ci"])
        points.append((name, f"mean of {n} runs (95 % half-width)",
                       xs[-1], s["mean"], s["ci"]))
    ax.loglog(xs, ys, "s-", color="tab:blue",
              label="mean of n runs: 95 % half-width")
    for x, y, n in zip(xs, ys, range(2, len(runout) + 1)):
        ax.annotate(f"n = {n}", (x, y), textcoords="offset points",
                    xytext=(4, 3), fontsize=7)
    ax.plot([], [], "o", color="tab:orange",
            label="one run: |run-out - mean of all|")
    ax.set_xlabel("wall time [s] (members of one study, 2 at a time)")
    ax.set_ylabel("run-out error [m]")
    ax.set_title(f"Rock-fall run-out: mean {mean:.1f} m of "
                 f"{len(runout)} runs")
    ax.legend(fontsize=7, loc="lower left")
    ax.grid(True, which="both", alpha=0.3)


def main():
    fdem, png, table, static_csv, conv_csv = sys.argv[1:6]
    fdem = os.path.abspath(fdem)
    opts = options(sys.argv[6:])
    points = []
    panels = 3 if "rockfall" in opts else 2
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4.8))
    static_panel(axes[0], fdem, static_csv, points)
    seismic_panel(axes[1], fdem, conv_csv, opts, points)
    if "rockfall" in opts:
        rockfall_panel(axes[2], opts["rockfall"], points)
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
