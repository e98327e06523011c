#!/usr/bin/python3
"""Runs a variant of prm/planar_slide.prm and prints its wall time and the
joint slip at 2 s, 10 s and at the end.

usage: /usr/bin/python3 tools/planar_slide_variant.py FDEM NAME CASE \
           [H_BLOCK H_NEAR H_FAR] [SAFETY] [MASS_SCALING]

CASE: degrading (the scene as it is: phi_p 40 -> phi_r 20), constant
(phi_r = phi_p = 40, 14 s, result 3), glued (phi 80: the block cannot slide,
which gives the motion at the block base for a Newmark analysis, result 4).
The variant's scene includes prm/planar_slide.prm and overrides only what
it says; its output goes to output/variants/NAME/. The functions are used
by tools/planar_slide_convergence.py as well."""
import csv
import math
import os
import resource
import subprocess
import sys
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE_MESH = ["1.5", "2.5", "6.0"]  # prm/planar_slide.geo's own sizes


def write_scene(name, case, mesh=None, safety=None, end_time=None,
                work="output/variants", extra="", mass_scaling=0):
    """Writes output/variants/NAME.prm (and its .geo); returns the .prm.
    MESH: h_block, h_near, h_far [, h_toe] (prm/planar_slide.geo).
    MASS_SCALING: 'Time/Mass scaling step' [s]; 0 (the default) runs on the
    physical masses, as mesh studies should (the scene's own target is for
    its own mesh, and a finer one would be refused)."""
    mesh = mesh or SCENE_MESH
    work = os.path.abspath(work)
    os.makedirs(work, exist_ok=True)
    text = f"include {root}/prm/planar_slide.prm\n"
    text += f"subsection Scene\n  set Name = {name}\n"
    text += f"  set Output directory = {work}\n"
    geo = os.path.join(work, f"{name}.geo")
    with open(geo, "w") as f:
        # A fourth size, if given, is the size at the toe's tip (h_toe).
        toe = f" h_toe = {mesh[3]};" if len(mesh) > 3 else ""
        f.write(f"h_block = {mesh[0]}; h_near = {mesh[1]}; "
                f"h_far = {mesh[2]};{toe}\n"
                f'Include "{root}/prm/planar_slide.geo";\n')
    text += f"  set Mesh file = {geo}\n"
    text += "end\n"
    text += "subsection Time\n"
    if end_time is None and case == "constant":
        end_time = 14
    if end_time is not None:
        text += f"  set End time = {end_time}\n"
    if safety:
        text += f"  set Safety factor = {safety}\n"
    text += f"  set Mass scaling step = {mass_scaling}\n"
    text += "end\n"
    phi = {"constant": (40, 40), "glued": (80, 80)}.get(case)
    if phi:
        text += (f"subsection Joint joint\n  set Peak friction angle = "
                 f"{phi[0]}\n  set Residual friction angle = {phi[1]}\nend\n")
    text += "subsection Output\n  set Progress = false\nend\n"
    text += extra
    prm = os.path.join(work, f"{name}.prm")
    with open(prm, "w") as f:
        f.write(text)
    return prm


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(fdem, prm, threads=None, cpu=None):
    """Runs fdem on PRM; returns (wall seconds, CompletedProcess). CPU, a
    dict, gets the run's CPU seconds (user + system) under "seconds": on a
    shared machine the measure of cost that the load does not inflate."""
    cmd = [fdem, "--overwrite"]
    if threads:
        cmd += ["--threads", str(threads)]
    t0, c0 = time.time(), children_cpu()
    done = subprocess.run(cmd + [prm], capture_output=True, text=True)
    if cpu is not None:
        cpu["seconds"] = children_cpu() - c0
    return time.time() - t0, done


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def value_at(rows, column, t):
    """The column's value in the row whose time is nearest to t."""
    best = min(rows, key=lambda r: abs(float(r["time"]) - t))
    return float(best[column])


def block_history(out, dip=25.0):
    """Times and displacements [m] of the block down the joint (dip deg):
    of the centroid of the largest fragment of the block (parent 0) in
    OUT/trajectories.csv. The joint's 'mean slip' is the slip accumulated
    at the joint points (a point that slips back and forth counts both
    ways), so the block's own displacement is what compares with a rigid
    block (Newmark) and with the paper."""
    by = {}
    for r in read_csv(os.path.join(out, "trajectories.csv")):
        if int(float(r["parent"])) != 0:
            continue
        t = float(r["time"])
        if t not in by or float(r["mass"]) > float(by[t]["mass"]):
            by[t] = r
    times = sorted(by)
    x0, y0 = float(by[times[0]]["cx"]), float(by[times[0]]["cy"])
    c, s = math.cos(math.radians(dip)), math.sin(math.radians(dip))
    return times, [-((float(by[t]["cx"]) - x0) * c +
                     (float(by[t]["cy"]) - y0) * s) for t in times]


def block_displacement(out, t, dip=25.0):
    """The block's displacement down the joint at the output time nearest
    to t (block_history)."""
    times, d = block_history(out, dip)
    return d[min(range(len(times)), key=lambda i: abs(times[i] - t))]


def main():
    fdem, name, case = sys.argv[1:4]
    mesh = sys.argv[4:7] if len(sys.argv) >= 7 else SCENE_MESH
    safety = sys.argv[7] if len(sys.argv) >= 8 else None
    scaling = sys.argv[8] if len(sys.argv) >= 9 else 0
    prm = write_scene(name, case, mesh, safety, mass_scaling=scaling)
    wall, done = run(fdem, prm)
    sys.stdout.write(done.stdout)
    sys.stderr.write(done.stderr)
    rows = read_csv(os.path.join(os.path.dirname(prm), name, "joints.csv"))
    slip = "joint mean slip"
    print(f"{name}: case {case}, mesh h = {'/'.join(mesh)} m, safety "
          f"{safety or 'default'}: slip at 2 s {value_at(rows, slip, 2):.4f} "
          f"m, at 10 s {value_at(rows, slip, 10):.4f} m, at the end "
          f"({float(rows[-1]['time']):.2f} s) {float(rows[-1][slip]):.4f} m;"
          f" wall {wall:.0f} s; exit {done.returncode}")


if __name__ == "__main__":
    main()
