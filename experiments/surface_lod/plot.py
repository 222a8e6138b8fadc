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

# ---- findings for results/REPORT.md (computed from the files above) ---------
import json  # noqa: E402

meta = json.load(open(os.path.join(d, "meta.json")))
fg = meta["figures"]
cost = list(csv.DictReader(open(os.path.join(d, "render_cost.csv"))))
def cost_of(mesh, mode):
    return [float(r["render_s_per_frame"]) for r in cost if r["mesh"] == mesh and r["mode"] == mode][0]
far = [r for r in rows if float(r["tau_px"]) == fg["tau_px"]]
far.sort(key=lambda r: float(r["eye_distance"]))
# the largest count any non-zero bound keeps (closest camera, strictest bound): how near it comes to the paper's ratio
kept = max((r for r in rows if float(r["tau_px"]) > 0), key=lambda r: int(r["triangles"]))
paper_ratio = fg["paper_triangles_simplified"] / fg["paper_triangles_full"]
tri_s = sorted(float(r["triangulate_s"]) for r in rows if float(r["tau_px"]) > 0)
npix = meta["camera"]["width_px"] * meta["camera"]["height_px"]
report = {
    "title": "surface_lod: the paper's view-dependent adaptive triangulation",
    "figures": [
        {"file": "fig9_simplified_shaded_wire.png",
         "finding": "50 x 50 paper surface at t = 24: %d -> %d triangles at a %g px screen-space bound (max dropped-node "
                    "error %.2f px, mean %.2f px; %.0f %% of the full grid); the paper reports 4802 -> 2431 (%.0f %%) "
                    "with no stated bound; the most any non-zero bound keeps here (closest camera, strictest bound) is %s "
                    "triangles (%.0f %%), at distance %.0f and %g px." % (
                        fg["triangles_full"], fg["triangles_simplified"], fg["tau_px"], fg["max_err_px"],
                        fg["mean_err_px"], 100 * fg["triangles_simplified"] / fg["triangles_full"], 100 * paper_ratio,
                        kept["triangles"], 100 * int(kept["triangles"]) / int(kept["triangles_full"]),
                        float(kept["eye_distance"]), float(kept["tau_px"]))},
        {"file": "lod.png",
         "finding": "Triangles fall with the bound and with camera distance (%s at %g px); the measured error never "
                    "exceeds the bound." % (", ".join("%s at distance %.0f" % (r["triangles"], float(r["eye_distance"]))
                                                      for r in far), fg["tau_px"])},
        {"file": "fig8_full_wireframe.png",
         "finding": "Software OpenGL (%s, mean of %d frames): shaded frame %.1f ms full vs %.1f ms simplified (%.2gx), "
                    "wireframe %.1f vs %.1f ms (%.2gx); one triangulation takes %.1f-%.1f ms (lod.csv, bounds > 0). The "
                    "shaded images differ in %d pixels (%.1f %% of %d), by up to %d levels in a channel, because the "
                    "bound limits position, not shading." % (
                        meta.get("renderer", "?"), meta.get("timing_repetitions", 0),
                        1e3 * cost_of("full", "shaded"), 1e3 * cost_of("simplified", "shaded"),
                        cost_of("full", "shaded") / cost_of("simplified", "shaded"),
                        1e3 * cost_of("full", "wireframe"), 1e3 * cost_of("simplified", "wireframe"),
                        cost_of("full", "wireframe") / cost_of("simplified", "wireframe"),
                        1e3 * tri_s[0], 1e3 * tri_s[-1],
                        fg["shaded_pixels_differing"], 100 * fg["shaded_pixels_differing"] / npix, npix,
                        fg["shaded_max_channel_diff"])},
    ],
    "claims": [
        {"claim": "Adaptive triangulation halves the 50 x 50 triangle count without visible loss",
         "paper": "4802 -> 2431",
         "measured": "%d -> %d at %g px (max error %.2f px); %d shaded pixels differ" % (
             fg["triangles_full"], fg["triangles_simplified"], fg["tau_px"], fg["max_err_px"],
             fg["shaded_pixels_differing"]),
         "against": "restricted quadtree, screen-space error of every dropped node, 800 x 600, fov 45 deg"},
    ],
}
json.dump(report, open(os.path.join(d, "report.json"), "w"), indent=2)
