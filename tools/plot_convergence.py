#!/usr/bin/python3
"""Charts of the planar slide's mesh convergence (issue 20, item 1) from the
runs of tools/planar_slide_convergence.py.

usage: /usr/bin/python3 tools/plot_convergence.py CONV.csv OUT.png [SAFETY]

Left: the block's displacement down the joint against time on each mesh,
40 deg joint (solid) and 40 -> 20 deg (dashed), at one safety factor
(default 0.9). Right: the displacement at 10 s on the 40 deg joint against
1 / h_block for both safety factors, with the least-squares line a + b / h,
and the rigid Newmark block on the glued scene's block-base motion if
output/variants/glued/newmark_block_base.csv is there (a horizontal line:
it has no mesh; the file of the last Newmark run on the glued scene,
which for this chart must be the 40 deg joint's)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import planar_slide_convergence as conv  # noqa: E402
import planar_slide_variant as variant  # noqa: E402


def main():
    src, png = sys.argv[1:3]
    safety = sys.argv[3] if len(sys.argv) > 3 else "0.9"
    rows = [r for r in variant.read_csv(src) if r["exit"] == "0"]
    work = os.path.abspath("output/variants")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.6))
    hs = sorted({r["h_block"] for r in rows}, key=lambda h: -float(h))
    colours = plt.cm.viridis([i / max(1, len(hs) - 1) for i in range(len(hs))])
    for h, col in zip(hs, colours):
        for case, style in (("constant", "-"), ("degrading", "--")):
            sel = [r for r in rows if r["h_block"] == h and r["case"] == case
                   and r["safety"] == safety]
            if not sel:
                continue
            r = sel[0]
            out = os.path.join(work, conv.run_name(case, h, r["h_near"],
                                                   r["h_far"], safety))
            t, d = variant.block_history(out)
            ax.plot(t, d, style, color=col,
                    label=f"h {h} m, {'40' if case == 'constant' else '40->20'}"
                          " deg")
    ax.set_ylim(0, 2.5)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("block displacement down the joint [m]")
    ax.set_title(f"planar slide, safety factor {safety}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    for s, mk in (("0.9", "o"), ("0.5", "s")):
        sel = [r for r in rows if r["case"] == "constant" and r["safety"] == s
               and r["block_10"]]
        if not sel:
            continue
        x = [1 / float(r["h_block"]) for r in sel]
        y = [float(r["block_10"]) for r in sel]
        bx.plot(x, y, mk, label=f"FEM/DEM, safety {s}")
    sel = [r for r in rows if r["case"] == "constant" and r["block_10"]]
    x = [1 / float(r["h_block"]) for r in sel]
    y = [float(r["block_10"]) for r in sel]
    n = len(x)
    if n >= 2:
        mx, my = sum(x) / n, sum(y) / n
        b = (sum((u - mx) * (v - my) for u, v in zip(x, y)) /
             sum((u - mx) ** 2 for u in x))
        a = my - b * mx
        xs = [0, max(x) * 1.1]
        bx.plot(xs, [a + b * u for u in xs], "k:",
                label=f"{a:.3f} + {b:.3f} / h")
    nm = os.path.join(work, "glued", "newmark_block_base.csv")
    if os.path.exists(nm):
        nr = variant.read_csv(nm)
        key = [k for k in nr[0] if "slip" in k or "displacement" in k]
        if key:
            best = min(nr, key=lambda r: abs(float(r["t"]) - 10))
            bx.axhline(float(best[key[0]]), color="tab:pink",
                       label="Newmark, block-base motion (h 1.5 glued run)")
    bx.set_xlim(left=0)
    bx.set_xlabel("1 / h_block [1/m]")
    bx.set_ylabel("block displacement at 10 s, 40 deg joint [m]")
    bx.set_title("not mesh converged: linear in 1/h")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main()
