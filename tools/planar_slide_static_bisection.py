#!/usr/bin/python3
"""Critical peak joint friction angle of prm/planar_slide.prm by bisection
over short static runs (gravity only, phi_r = phi_p), the FEM/DEM
counterpart of the limit equilibrium's 25.000 deg.

usage: /usr/bin/python3 tools/planar_slide_static_bisection.py FDEM \
           H_BLOCK H_NEAR H_FAR LOW HIGH STEPS [CSV]

Criterion: the initial acceleration of the block along the joint. After
the dynamic relaxation (joint held elastic) the joint's friction acts from
t = 0; its shear redistributes within the first 0.2 s (a few mm of slip at
any angle), then a block below its critical angle accelerates down the
joint as a rigid block would, a = g (sin psi - cos psi tan phi), until its
toe runs into the floor at the daylight point and arrests it (after 4 cm at
24.75 deg, 21 cm at 24 deg: the floor buttresses the toe, which the limit
equilibrium ignores). So neither the slip over a fixed time nor "at rest
at the end" separates the two sides sharply; the acceleration does. It is
2 c2 of a quadratic least-squares fit s(t) = c0 + c1 t + c2 t^2 to the
mean joint slip over WINDOW (0.2-0.7 s): the block slides if it is
positive. The reported angle interpolates the acceleration linearly in tan
phi between the two runs that bracket it (the rigid block's acceleration
is linear in tan phi). Each run is 0.8 s. CSV, if given, gets a row per
run (h, phi, acceleration, the rigid block's, slip at the end, CPU and
wall seconds)."""
import csv
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import planar_slide_variant as variant  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WINDOW = (0.2, 0.7)
PSI = 25.0  # joint dip [deg]
G = 9.81


def rigid_acceleration(phi):
    p = math.radians(PSI)
    return G * (math.sin(p) - math.cos(p) * math.tan(math.radians(phi)))


def fitted_acceleration(rows):
    """2 c2 of the least-squares parabola through the slip in WINDOW."""
    pts = [(float(r["time"]), float(r["joint mean slip"])) for r in rows
           if WINDOW[0] <= float(r["time"]) <= WINDOW[1]]
    # Normal equations of s = c0 + c1 t + c2 t^2, in a shifted time.
    tm = sum(t for t, _ in pts) / len(pts)
    m = [[0.0] * 3 for _ in range(3)]
    b = [0.0] * 3
    for t, s in pts:
        x = [1.0, t - tm, (t - tm) ** 2]
        for i in range(3):
            b[i] += x[i] * s
            for j in range(3):
                m[i][j] += x[i] * x[j]
    # Gaussian elimination (3 x 3, well conditioned after the shift).
    for k in range(3):
        for i in range(k + 1, 3):
            f = m[i][k] / m[k][k]
            for j in range(k, 3):
                m[i][j] -= f * m[k][j]
            b[i] -= f * b[k]
    c = [0.0] * 3
    for i in (2, 1, 0):
        c[i] = (b[i] - sum(m[i][j] * c[j] for j in range(i + 1, 3))) / m[i][i]
    return 2 * c[2]


def interpolated_angle(lo, a_lo, hi, a_hi):
    """The angle where the acceleration, linear in tan phi, vanishes
    between a sliding run (lo, a_lo > 0) and a holding one (hi, a_hi)."""
    tl, th = math.tan(math.radians(lo)), math.tan(math.radians(hi))
    return math.degrees(math.atan(tl + (th - tl) * a_lo / (a_lo - a_hi)))


def trial(fdem, phi, work):
    name = f"static_{phi:.4f}"
    prm = os.path.join(work, f"{name}.prm")
    with open(prm, "w") as f:
        f.write(f"""include {root}/prm/planar_slide.prm
subsection Scene
  set Name = {name}
  set Mesh file = {work}/mesh.geo
  set Output directory = {work}
end
subsection Time
  set End time = {WINDOW[1] + 0.1}
  set Mass scaling step = 0
end
subsection Boundary bottom
  subsection Ground motion x
    set Expression = 0
  end
end
subsection Joint joint
  set Peak friction angle = {phi}
  set Residual friction angle = {phi}
end
subsection Output
  set Write VTU = false
  set Progress = false
end
""")
    c0, t0 = variant.children_cpu(), time.time()
    subprocess.run([fdem, "--threads", "1", "--overwrite", prm], check=True,
                   stdout=subprocess.DEVNULL)
    cost = (variant.children_cpu() - c0, time.time() - t0)
    with open(os.path.join(work, name, "joints.csv")) as f:
        rows = list(csv.DictReader(f))
    slip = float(rows[-1]["joint mean slip"]) - float(rows[0]["joint mean slip"])
    return fitted_acceleration(rows), slip, cost


def main():
    fdem, hb, hn, hf, lo, hi, n = sys.argv[1:8]
    table = sys.argv[8] if len(sys.argv) > 8 else None
    lo, hi = float(lo), float(hi)
    work = os.path.abspath(f"output/static_bisection_{hb}_{hn}_{hf}")
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "mesh.geo"), "w") as f:
        f.write(f"h_block = {hb}; h_near = {hn}; h_far = {hf};\n"
                f'Include "{root}/prm/planar_slide.geo";\n')
    t0 = time.time()
    a_lo = a_hi = None
    for _ in range(int(n)):
        mid = 0.5 * (lo + hi)
        a, slip, (cpu_s, wall_s) = trial(fdem, mid, work)
        print(f"phi_p = {mid:.4f} deg: acceleration {1000 * a:.1f} mm/s^2 "
              f"(rigid block {1000 * rigid_acceleration(mid):.1f}), slip "
              f"{1000 * slip:.2f} mm: {'slides' if a > 0 else 'stays'}",
              flush=True)
        if table:
            new = not os.path.exists(table)
            with open(table, "a", newline="") as f:
                w = csv.writer(f)
                if new:
                    w.writerow(["h_block", "h_near", "h_far", "phi",
                                "acceleration", "rigid_acceleration",
                                "slip_end", "cpu_s", "wall_s"])
                w.writerow([hb, hn, hf, f"{mid:.5f}", f"{a:.6g}",
                            f"{rigid_acceleration(mid):.6g}", f"{slip:.6g}",
                            f"{cpu_s:.1f}", f"{wall_s:.1f}"])
        if a > 0:
            lo, a_lo = mid, a
        else:
            hi, a_hi = mid, a
    crit = 0.5 * (lo + hi)
    if a_lo is not None and a_hi is not None:
        crit = interpolated_angle(lo, a_lo, hi, a_hi)
    print(f"critical angle in [{lo:.4f}, {hi:.4f}] deg, interpolated "
          f"{crit:.4f}; wall {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
