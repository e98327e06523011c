#!/usr/bin/python3
"""Runs a variant of prm/planar_slide.prm and prints its wall time and the
joint slip at 2 s, 10 s and at the end.

usage: /usr/bin/python3 tools/planar_slide_variant.py FDEM NAME CASE \
           [H_BLOCK H_NEAR H_FAR] [SAFETY]

CASE: degrading (the scene as it is: phi_p 40 -> phi_r 20), constant
(phi_r = phi_p = 40, 14 s, result 3), glued (phi 80: the block cannot slide,
which gives the motion at the block base for a Newmark analysis, result 4).
The variant's scene includes prm/planar_slide.prm and overrides only what
it says; its output goes to output/variants/NAME/."""
import csv
import os
import subprocess
import sys
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    fdem, name, case = sys.argv[1:4]
    # The scene's own mesh sizes by default (prm/planar_slide.geo).
    mesh = sys.argv[4:7] if len(sys.argv) >= 7 else ["1.5", "2.5", "6.0"]
    safety = sys.argv[7] if len(sys.argv) >= 8 else None
    work = os.path.abspath("output/variants")
    os.makedirs(work, exist_ok=True)
    text = f"include {root}/prm/planar_slide.prm\n"
    text += f"subsection Scene\n  set Name = {name}\n"
    text += f"  set Output directory = {work}\n"
    geo = os.path.join(work, f"{name}.geo")
    with open(geo, "w") as f:
        f.write(f"h_block = {mesh[0]}; h_near = {mesh[1]}; "
                f"h_far = {mesh[2]};\n"
                f'Include "{root}/prm/planar_slide.geo";\n')
    text += f"  set Mesh file = {geo}\n"
    text += "end\n"
    text += "subsection Time\n"
    if case == "constant":
        text += "  set End time = 14\n"
    if safety:
        text += f"  set Safety factor = {safety}\n"
    text += "end\n"
    phi = {"constant": (40, 40), "glued": (80, 80)}.get(case)
    if phi:
        text += (f"subsection Joint joint\n  set Peak friction angle = "
                 f"{phi[0]}\n  set Residual friction angle = {phi[1]}\nend\n")
    text += "subsection Output\n  set Progress = false\nend\n"
    prm = os.path.join(work, f"{name}.prm")
    with open(prm, "w") as f:
        f.write(text)
    t0 = time.time()
    run = subprocess.run([fdem, "--overwrite", prm], capture_output=True,
                         text=True)
    wall = time.time() - t0
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr)
    with open(os.path.join(work, name, "joints.csv")) as f:
        rows = list(csv.DictReader(f))

    def slip_at(t):
        best = min(rows, key=lambda r: abs(float(r["time"]) - t))
        return float(best["joint mean slip"])

    print(f"{name}: case {case}, mesh h = {'/'.join(mesh)} m, safety "
          f"{safety or 'default'}: slip at 2 s {slip_at(2):.4f} m, at 10 s "
          f"{slip_at(10):.4f} m, at the end ({float(rows[-1]['time']):.2f} s)"
          f" {float(rows[-1]['joint mean slip']):.4f} m; wall {wall:.0f} s; "
          f"exit {run.returncode}")


if __name__ == "__main__":
    main()
