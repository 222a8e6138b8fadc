#!/usr/bin/python3
"""Plots results/surface_lod/lod.csv: triangle count and max screen error
against the error bound (one line per camera distance), and triangle count
against camera distance. Usage: plot.py [RESULT_DIR]  -> RESULT_DIR/lod.png"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

d = sys.argv[1] if len(sys.argv) > 1 else "results/surface_lod"
rows = list(csv.DictReader(open(os.path.join(d, "lod.csv"))))
dists = sorted({float(r["camera_distance_factor"]) for r in rows})
fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
for f in dists:
    rr = [r for r in rows if float(r["camera_distance_factor"]) == f and float(r["tau_px"]) > 0]
    tau = [float(r["tau_px"]) for r in rr]
    eye = float(rr[0]["eye_distance"])
    ax[0].plot(tau, [int(r["triangles"]) for r in rr], "o-", label=f"eye distance {eye:.0f}")
    ax[1].plot(tau, [float(r["max_err_px"]) for r in rr], "o-", label=f"eye distance {eye:.0f}")
tmax = max(float(r["tau_px"]) for r in rows)
ax[0].axhline(4802, color="k", ls=":", label="full grid (4802)")
ax[0].axhline(2431, color="r", ls="--", label="paper, simplified (2431)")
ax[0].set(xscale="log", yscale="log", xlabel="error bound tau [px]", ylabel="triangles",
          title="triangles vs bound (800x600, fov 45 deg)")
ax[1].plot([0.25, tmax], [0.25, tmax], "k:", label="bound")
ax[1].set(xscale="log", yscale="log", xlabel="error bound tau [px]", ylabel="max screen error of dropped nodes [px]",
          title="measured error stays under the bound")
for tau in sorted({float(r["tau_px"]) for r in rows}):
    if tau <= 0:
        continue
    rr = [r for r in rows if float(r["tau_px"]) == tau]
    ax[2].plot([float(r["eye_distance"]) for r in rr], [int(r["triangles"]) for r in rr], "o-", label=f"tau {tau:g} px")
ax[2].set(xscale="log", yscale="log", xlabel="eye-to-centre distance [h]", ylabel="triangles",
          title="triangles vs camera distance")
for a in ax:
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(d, "lod.png"), dpi=110)
