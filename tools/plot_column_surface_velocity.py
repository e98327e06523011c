#!/usr/bin/python3
"""Chart of the compliant-base column test: the free-surface velocity of an
elastic column on an absorbing base with an incident S wave, against the
analytic 2 v_in(t - H/c_s).

usage: plot_column_surface_velocity.py [CSV] [PNG]
  CSV  written by the test tests/boundary/compliant_base_column, default
       build/tests/boundary/compliant_base_column.release/column_surface_velocity.csv
  PNG  default doc/figures/column_surface_velocity.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

source = (sys.argv[1] if len(sys.argv) > 1 else
          "build/tests/boundary/compliant_base_column.release/"
          "column_surface_velocity.csv")
target = sys.argv[2] if len(sys.argv) > 2 else \
    "doc/figures/column_surface_velocity.png"

t, v, a = [], [], []
with open(source) as f:
    for row in csv.DictReader(f):
        t.append(float(row["time"]))
        v.append(float(row["surface_vx"]))
        a.append(float(row["analytic_vx"]))

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(t, a, "k-", lw=2.5, alpha=0.35, label="analytic $2 v_{in}(t - H/c_s)$")
ax.plot(t, v, "C0-", lw=1.2, label="fdem, free-surface node")
ax.set_xlabel("time [s]")
ax.set_ylabel("horizontal velocity [m/s]")
ax.set_title("Elastic column (H = 50 m) on a compliant base, incident S pulse")
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(target, dpi=120)
print("wrote", target)
