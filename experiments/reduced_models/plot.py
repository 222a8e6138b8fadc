"""reduced_models plots: speed gained against error paid for each reduced
model; the long-wave coarse grid's error over time against the fine grid,
the linear prediction and the membrane; a height profile. Writes report.json
with findings computed from the data."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, save  # noqa: E402

d, meta, t, lw, pr = open_result("reduced_models.csv", "long_waves_error.csv", "long_waves_profile.csv")
FLOOR = 1e-17  # exact zeros drawn on the floor, labelled

red = [k for k in range(len(t["case"])) if t["speedup_vs_full"][k] != 1.0 or t["variant"][k] == "normals_off"]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
names = ["%s\n%s" % (t["case"][k], t["variant"][k]) for k in red]
sp = np.array([t["speedup_vs_full"][k] for k in red])
er = np.array([t["err_rel_l2"][k] for k in red])
axes[0].bar(range(len(red)), sp, color=["C%d" % q for q in range(len(red))])
axes[0].axhline(1, color="0.3", lw=1)
axes[0].set_xticks(range(len(red)))
axes[0].set_xticklabels(names, fontsize=7)
axes[0].set_ylabel("speed-up (full wall time / reduced), best of %d" % int(t["repetitions"][0]))
axes[0].set_title("Speed gained")
for q, k in enumerate(red):
    axes[1].semilogy([q], [max(er[q], FLOOR)], "o" if er[q] > 0 else "v", ms=8, color="C%d" % q)
    axes[1].annotate("0 (bitwise)" if er[q] == 0 else "%.2g" % er[q], (q, max(er[q], FLOOR)),
                     textcoords="offset points", xytext=(6, 4), fontsize=7)
axes[1].set_xticks(range(len(red)))
axes[1].set_xticklabels(names, fontsize=7)
axes[1].set_xlim(-0.5, len(red) - 0.5)
axes[1].set_ylabel("relative l2 height error against the full model")
axes[1].set_title("Error paid (triangle on the floor: exactly 0)")
fig.suptitle("Reduced models, symplectic Euler, double, 1 thread: Fig. 6 all-vertical (height-only model), Fig. 4 "
             "shown every step (normals off),\nlong waves s = 0.8 kick radius 6 (48x48 h 2 vs 96x96 h 1, same c0)",
             fontsize=8)
footer(fig, meta)
save(fig, d, "speed_vs_error")

lw = {k: v[lw["t"] > 0] for k, v in lw.items()}  # t = 0: both start from the same kick, error 0
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
ax = axes[0]
ax.plot(lw["t"], lw["err_coarse_vs_fine_rel_l2"], "o-", label="coarse vs fine (simulated)")
ax.plot(lw["t"], lw["pred_scheme_coarse_vs_fine_rel_l2"], "k--", label="predicted: exact linear schemes, coarse vs fine")
ax.plot(lw["t"], lw["err_coarse_vs_membrane_rel_l2"], "s-", ms=3, label="coarse vs membrane")
ax.plot(lw["t"], lw["err_fine_vs_membrane_rel_l2"], "^-", ms=3, label="fine vs membrane")
ax.plot(lw["t"], np.maximum(lw["err_fine_vs_scheme_rel_l2"], FLOOR), ":", label="fine vs its scheme (nonlinearity)")
ax.set_yscale("log")
ax.set_xlabel("t")
ax.set_ylabel("relative l2 height error at the common nodes")
ax.legend(fontsize=7)
ax.set_title("Long waves: error of the coarse grid")
ax = axes[1]
ax.plot(pr["x"], pr["z_fine"], "-", label="fine 96x96, h 1")
ax.plot(pr["x"], pr["z_coarse"], "o", ms=3, label="coarse 48x48, h 2")
ax.plot(pr["x"], pr["z_membrane"], "k:", label="membrane (continuum)")
ax.set_xlabel("x (centre row)")
ax.set_ylabel("height at t_end")
ax.legend(fontsize=7)
ax.set_title("Height profile at t = %g" % lw["t"][-1])
fig.suptitle("Pre-tensioned s = 0.8, periodic, m 4 / 16, c 7, gamma 0.05 / 0.2, dt 0.2 / 0.4, symplectic Euler, "
             "double; references: reference/linear_reference.hpp (scheme, membrane)", fontsize=8)
footer(fig, meta)
save(fig, d, "long_waves")


def row(case, variant):
    k = [i for i in range(len(t["case"])) if t["case"][i] == case and t["variant"][i] == variant][0]
    return {c: t[c][k] for c in t}


h = row("all_vertical", "height_only")
n_on, n_off = row("display_every_step", "normals_on"), row("display_every_step", "normals_off")
c = row("long_waves", "coarse_h2")
e, p = lw["err_coarse_vs_fine_rel_l2"][-1], lw["pred_scheme_coarse_vs_fine_rel_l2"][-1]
rep = {
    "title": "Model only what a scene needs",
    "figures": [
        {"file": "speed_vs_error.png",
         "finding": "Height-only model on the Fig. 6 scene: %.1fx faster, max height difference %.3g (bitwise equal); "
                    "normals off on Fig. 4 shown every step: %.2fx; coarse grid for long waves: %.1fx faster for a "
                    "%.2g relative l2 error." % (h["speedup_vs_full"], h["err_max_abs"], n_off["speedup_vs_full"],
                                                 c["speedup_vs_full"], c["err_rel_l2"])},
        {"file": "long_waves.png",
         "finding": "The coarse grid's error against the fine grid (%.3g at t = %g) equals the exact linear schemes' "
                    "prediction (%.3g) to %.1g: it is the coarse lattice's dispersion; the fine grid itself is %.2g "
                    "from the continuum membrane." % (e, lw["t"][-1], p, abs(e - p) / p,
                                                      lw["err_fine_vs_membrane_rel_l2"][-1])},
    ],
    "claims": [
        {"claim": "Vertical-only constraint on all nodes (Fig. 6) needs only heights",
         "paper": "-",
         "measured": "height-only model equals the full model bitwise (max diff %.3g), %.1fx faster" % (
             h["err_max_abs"], h["speedup_vs_full"]),
         "against": "full model on paper_fig6_crossing, symplectic Euler dt 0.4, double, best of %d" % int(
             h["repetitions"])},
    ],
}
with open(os.path.join(d, "report.json"), "w") as f:
    json.dump(rep, f, indent=2)
print("reduced_models plots written")
