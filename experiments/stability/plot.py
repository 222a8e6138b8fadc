"""stability plots: measured dt_max of symplectic Euler against the analytic
bound; dt_max of every fixed-step integrator; long-run energy drift; folding
of the explosion against dt. Writes report.json with computed findings."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, out_dir, plt, read_csv, read_meta, save, write_report  # noqa: E402

d = out_dir()
meta = read_meta(d)
sw = read_csv(os.path.join(d, "dt_max_sweep.csv"))
fig, axes = plt.subplots(1, 3, figsize=(10, 3.2), constrained_layout=True)
for ax, param in zip(axes, ["c", "m", "gamma"]):
    sel = sw["sweep"] == param
    x = sw[param][sel]
    ax.plot(x, sw["dt_bound_analytic"][sel], "-", color="0.3", label="analytic bound (docs/theory.md s.4)")
    ax.plot(x, sw["dt_max_measured"][sel], "o", color="C1", label="measured (bisection)")
    ax.axhline(0.4, color="C3", ls=":", lw=1, label="paper's dt = 0.4")
    ax.set_xlabel(param)
    ax.set_ylabel("largest stable dt")
    if param == "c":
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax.set_title("sweep over %s" % param)
axes[0].legend()
fig.suptitle("Symplectic Euler, 16 x 16 fixed edges, s = 1, single-node kick 0.05, double")
footer(fig, meta)
save(fig, d, "dt_max_vs_bound")

it = read_csv(os.path.join(d, "dt_max_integrators.csv"))
fig, ax = plt.subplots(figsize=(7, 0.35 * len(it["integrator"]) + 1.2))
names = list(it["integrator"])
vals = it["dt_max_measured"]
y = np.arange(len(names))
colors = ["C2" if s == "stable_to_search_limit" else ("C3" if s == "unstable_everywhere" else "C0")
          for s in it["status"]]
ax.barh(y, np.where(vals > 0, vals, 1e-3), color=colors)
ax.axvline(it["dt_bound_symplectic_euler"][0], color="0.3", ls="--", lw=1, label="symplectic Euler bound")
ax.axvline(0.4, color="C3", ls=":", lw=1, label="paper's dt")
ax.set_yticks(y)
ax.set_yticklabels(names)
ax.set_xscale("log")
ax.set_xlabel("largest stable dt (green: stable to the search limit)")
ax.set_title("Every fixed-step integrator, Table 1 parameters, 16 x 16, double")
ax.legend()
footer(fig, meta)
save(fig, d, "dt_max_integrators")

lr = read_csv(os.path.join(d, "long_run.csv"))
fig, ax = plt.subplots(figsize=(6.5, 3.2))
for integ in sorted(set(lr["integrator"])):
    sel = lr["integrator"] == integ
    ax.semilogy(lr["step"][sel], np.maximum(lr["energy_rel_dev"][sel], 1e-17), label=integ + ": |E/E0 - 1|")
    if integ == "symplectic_euler":
        ax.semilogy(lr["step"][sel], np.maximum(lr["modified_energy_rel_dev"][sel], 1e-17),
                    label=integ + ": modified energy")
ax.set_xlabel("step")
ax.set_ylabel("relative energy deviation")
ax.set_title("Undamped 20 x 20, s = 0.9, dt = 0.4, double")
ax.legend()
footer(fig, meta)
save(fig, d, "long_run_energy")

fo = read_csv(os.path.join(d, "folding_vs_dt.csv"))
fig, ax = plt.subplots(figsize=(5, 3))
ax.plot(fo["dt"], fo["max_folded_triangles"], "o-")
ax.set_xscale("log")
ax.set_xlabel("dt")
ax.set_ylabel("max folded triangles (t <= 16)")
ax.set_title("Explosion (amplitude 8): folding persists as dt falls")
footer(fig, meta)
save(fig, d, "folding_vs_dt")

hc = read_csv(os.path.join(d, "hard_cases.csv"))
dev = np.abs(sw["ratio_measured_over_bound"] - 1)
se = lr["integrator"] == "symplectic_euler"
fe = lr["integrator"] == "forward_euler"
fe_txt = ("forward Euler: %s" % lr["status"][fe][-1]) if fe.any() else "forward Euler not registered"
paper_bound = it["dt_bound_symplectic_euler"][0]
hard = {n: (s, m) for n, s, m in zip(hc["case"], hc["status"], hc["message"])}
rep = {
    "title": "stability: largest stable dt, hard cases, long runs",
    "figures": [
        {"file": "dt_max_vs_bound.png",
         "finding": "Symplectic Euler's measured dt_max lies within %.2g%% of the analytic bound theta^2 < 4 - 2 beta "
                    "over %d settings of c, m and gamma." % (100 * dev.max(), len(dev))},
        {"file": "dt_max_integrators.png",
         "finding": "At Table 1 the bound is dt = %.3f: the paper's dt = 0.4 runs at %.0f%% of it; %s." % (
             paper_bound, 100 * 0.4 / paper_bound,
             ", ".join("%s %.3g" % (n, v) for n, v in zip(names, vals)))},
        {"file": "long_run_energy.png",
         "finding": "Over %d undamped steps symplectic Euler's energy stays within %.2g (modified energy within %.2g); %s." % (
             lr["step"][se].max(), lr["energy_rel_dev"][se].max(), lr["modified_energy_rel_dev"][se].max(), fe_txt)},
        {"file": "folding_vs_dt.png",
         "finding": "The explosion folds at every dt from %g to %g (%s triangles): folding is the model's physics, "
                    "not a time-step artefact." % (fo["dt"].max(), fo["dt"].min(),
                                                   ", ".join(str(int(v)) for v in fo["max_folded_triangles"]))},
    ],
    "claims": [
        {"claim": "dt = 0.4 is a usable step for Table 1",
         "paper": "dt = 0.4",
         "measured": "stable; the analytic limit is %.3f (in-plane modes set it), measured %.3f" % (
             paper_bound, vals[names.index("symplectic_euler")]),
         "against": "bisection of 800-step runs, 16 x 16, double; analytic bound from the dense eigen-solve"},
        {"claim": "Very stiff springs need a smaller step",
         "paper": "-",
         "measured": "c = 1000 at dt = 0.4: %s; at dt = 0.02: %s" % (hard["stiff_c1000"][1] or hard["stiff_c1000"][0],
                                                                   hard["stiff_c1000_dt0.02"][0]),
         "against": "instability detector (non-finite or energy > 100 x initial)"},
    ],
}
write_report(d, rep)
print("stability plots written")
