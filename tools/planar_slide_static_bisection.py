#!/usr/bin/python3
"""Critical peak joint friction angle of prm/planar_slide.prm by bisection
over short static runs (gravity only, phi_r = phi_p): after dynamic
relaxation the block 'stays' if the mean joint slip grows by less than
5 mm over 2 s.

usage: /usr/bin/python3 tools/planar_slide_static_bisection.py FDEM \
           H_BLOCK H_NEAR H_FAR LOW HIGH STEPS"""
import csv
import os
import subprocess
import sys
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def stays(fdem, phi, work):
    prm = os.path.join(work, "static.prm")
    with open(prm, "w") as f:
        f.write(f"""include {root}/prm/planar_slide.prm
subsection Scene
  set Name = static_{phi:.4f}
  set Mesh file = {work}/mesh.geo
  set Output directory = {work}
end
subsection Time
  set End time = 2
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
    subprocess.run([fdem, "--overwrite", prm], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(work, f"static_{phi:.4f}", "joints.csv")) as f:
        rows = list(csv.DictReader(f))
    du = float(rows[-1]["joint mean slip"]) - float(rows[0]["joint mean slip"])
    return du < 5e-3, du


def main():
    fdem, hb, hn, hf, lo, hi, n = sys.argv[1:8]
    lo, hi = float(lo), float(hi)
    work = os.path.abspath(f"output/static_bisection_{hb}")
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "mesh.geo"), "w") as f:
        f.write(f"h_block = {hb}; h_near = {hn}; h_far = {hf};\n"
                f'Include "{root}/prm/planar_slide.geo";\n')
    t0 = time.time()
    for _ in range(int(n)):
        mid = 0.5 * (lo + hi)
        ok, du = stays(fdem, mid, work)
        print(f"phi_p = {mid:.4f} deg: slip over 2 s {du:.4g} m: "
              f"{'stays' if ok else 'slides'}", flush=True)
        if ok:
            hi = mid
        else:
            lo = mid
    print(f"critical angle in [{lo:.4f}, {hi:.4f}] deg, midpoint "
          f"{0.5 * (lo + hi):.4f}; wall {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
