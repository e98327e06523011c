#!/usr/bin/env python3
"""Where FEM/DEM goes wrong on the planar slide: the 40 deg joint case
(prm/planar_slide.prm with a constant 40 deg joint, 10 s of the 2 Hz input)
run at a list of safety factors of the stable step (at the default penalty)
and a list of contact penalty factors (at the scene's safety factor 0.5),
on one mesh. Each run writes a row of OUT.csv: the setting, the step, the
block's displacement down the joint at 5 and 10 s, the largest energy
balance error at any output, the CPU seconds and how the run ended.

    /usr/bin/python3 tools/planar_slide_stability_map.py build/fdem OUT.csv \
        --h 2.12 --safety 1,0.5,0.25 --penalty 0.01,0.03,0.1,0.3,1,3,10

Runs two at a time (one thread each); rows already in OUT.csv are kept
and not run again."""
import argparse
import concurrent.futures
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import planar_slide_variant as v  # noqa: E402

FIELDS = ["h_block", "safety", "penalty", "step", "block_5s", "block_10s",
          "max_balance_error", "cpu_s", "outcome"]


def one(fdem, h, safety, penalty, work):
    name = f"stab_h{h}_s{safety}_p{penalty}"
    extra = (f"subsection Contact\n  set Penalty factor = {penalty}\nend\n"
             if penalty != "1" else "")
    prm = v.write_scene(name, "constant", [h, "2.5", "6"], safety, 10,
                        work=work, extra=extra)
    cpu = {}
    _, done = v.run(fdem, prm, 1, cpu)
    out = os.path.join(work, name)
    row = {"h_block": h, "safety": safety, "penalty": penalty,
           "cpu_s": f"{cpu['seconds']:.0f}"}
    energy = v.read_csv(os.path.join(out, "energy.csv"))
    last = energy[-1]
    row["step"] = (f"{float(last['time']) / float(last['step']):.3e}"
                   if float(last["step"]) > 0 else "")
    row["max_balance_error"] = (
        f"{max(abs(float(r['balance_error'])) for r in energy):.2e}")
    try:
        row["block_5s"] = f"{v.block_displacement(out, 5):.4f}"
        row["block_10s"] = f"{v.block_displacement(out, 10):.4f}"
    except (OSError, ValueError, IndexError):
        row["block_5s"] = row["block_10s"] = ""
    if done.returncode == 0 and float(last["time"]) > 9.99:
        row["outcome"] = "finished"
    else:
        tail = done.stderr.strip().splitlines()
        row["outcome"] = (f"exit {done.returncode} at "
                          f"{float(last['time']):.2f} s: "
                          f"{tail[-1] if tail else ''}")[:160]
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fdem")
    ap.add_argument("csv")
    ap.add_argument("--h", default="2.12")
    ap.add_argument("--safety", default="1,0.5,0.25")
    ap.add_argument("--penalty", default="0.01,0.03,0.1,0.3,1,3,10")
    ap.add_argument("--work", default="output/variants")
    a = ap.parse_args()
    plan = [(s, "1") for s in a.safety.split(",")]
    plan += [("0.5", p) for p in a.penalty.split(",") if ("0.5", p) not in plan]
    rows = v.read_csv(a.csv) if os.path.exists(a.csv) else []
    done = {(r["h_block"], r["safety"], r["penalty"]) for r in rows}
    todo = [(s, p) for s, p in plan if (a.h, s, p) not in done]
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        for row in ex.map(lambda sp: one(os.path.abspath(a.fdem), a.h, *sp,
                                         os.path.abspath(a.work)), todo):
            rows.append(row)
            print(" ".join(f"{k}={row[k]}" for k in FIELDS), flush=True)
            with open(a.csv, "w", newline="") as f:
                w = csv.DictWriter(f, FIELDS)
                w.writeheader()
                w.writerows(rows)


if __name__ == "__main__":
    main()
