"""stability plots: symplectic Euler's measured dt_max bracket against the
analytic bound; the bracket of every fixed-step integrator with what limits
it and its step per RHS evaluation; stability maps over (dt, c); long-run
energy drift; folding of the explosion against dt. Writes report.json with
computed findings."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from plot_style import footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta = open_result()

# ---- bound against the measured bracket -------------------------------------
sw = read_csv(os.path.join(d, "dt_max_sweep.csv"))
fig, axes = plt.subplots(2, 3, figsize=(10.5, 5.4), constrained_layout=True, sharex="col")
for k, param in enumerate(["c", "m", "gamma"]):
    sel = sw["sweep"] == param
    x = sw[param][sel]
    ax = axes[0, k]
    ax.plot(x, sw["dt_bound_analytic"][sel], "-", color="0.3", label="analytic bound (docs/theory.md s.4)")
    ax.plot(x, sw["dt_lo_stable"][sel], "o", ms=4, color="C1", label="measured bracket")
    ax.axhline(0.4, color="C3", ls=":", lw=1, label="paper's dt = 0.4")
    ax.set_ylabel("largest stable dt (time units)")
    ax.set_title("sweep over %s" % param)
    if param == "c":
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax = axes[1, k]
    b = sw["dt_bound_analytic"][sel]
    ax.fill_between(x, sw["dt_lo_stable"][sel] / b - 1, sw["dt_hi_not_stable"][sel] / b - 1, color="C1", alpha=0.35,
                    step=None, label="bracket [lo, hi] / bound - 1")
    ax.plot(x, sw["dt_lo_stable"][sel] / b - 1, "o", ms=3, color="C1")
    ax.plot(x, sw["dt_hi_not_stable"][sel] / b - 1, "v", ms=3, color="C3")
    ax.axhline(0, color="0.3", lw=1)
    ax.set_xlabel({"c": "spring stiffness c", "m": "node mass m", "gamma": "damping gamma"}[param])
    ax.set_ylabel("dt / bound - 1")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
axes[0, 0].legend()
axes[1, 0].legend()
fig.suptitle("Symplectic Euler, 16 x 16 fixed edges, s = 1, seeded noise start, double: the bracket is the precision")
footer(fig, meta)
save(fig, d, "dt_max_vs_bound")

# ---- every fixed-step integrator ---------------------------------------------
it = read_csv(os.path.join(d, "dt_max_integrators.csv"))
names = list(it["integrator"])
lim = list(it["limited_by"])
kinds = ["instability", "its solver failing (not instability)", "nothing up to the search limit",
         "the trial's horizon (dt_max falls as the trial grows)", "unstable at the smallest step searched", "refused"]
kcol = dict(zip(kinds, ["C0", "C4", "C2", "C1", "C3", "0.6"]))
colors = [kcol.get(s, "0.6") for s in lim]
y = np.arange(len(names))
fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.5, 0.3 * len(names) + 1.6), sharey=True, constrained_layout=True)
lo = np.where(it["dt_lo_stable"] > 0, it["dt_lo_stable"], 1e-4)
ax.barh(y, lo, color=colors)
hi = np.where(np.isfinite(it["dt_hi_not_stable"]), it["dt_hi_not_stable"], np.nan)
ax.plot(hi, y, "|", color="k", ms=8, label="bracket's upper end")
ax.axvline(it["dt_bound_symplectic_euler"][0], color="0.3", ls="--", lw=1, label="symplectic Euler bound (16 x 16)")
ax.axvline(0.4, color="C3", ls=":", lw=1, label="paper's dt")
ax.set_yticks(y)
ax.set_yticklabels(names)
ax.invert_yaxis()
ax.set_xscale("log")
ax.set_xlabel("largest stable dt found (time units)")
ax.set_title("dt_max bracket, Table 1, 16 x 16, double")
ax2.barh(y, it["dt_max_per_rhs_eval"], color=colors)
ax2.set_xscale("log")
ax2.set_xlabel("dt_max per RHS evaluation (time units / evaluation)")
ax2.set_title("per evaluation (counted in the model)")
handles = [Patch(color=kcol[k], label="limited by " + k) for k in kinds if k in lim]
ax.legend(loc="lower right", fontsize=7)
ax2.legend(handles=handles, loc="lower right", fontsize=7)
footer(fig, meta)
save(fig, d, "dt_max_integrators")

# ---- stability maps ------------------------------------------------------------
mp = read_csv(os.path.join(d, "stability_map.csv"))
cells = ["accurate", "inaccurate", "unstable", "failed", "refused"]
ccol = {"accurate": "#4daf4a", "inaccurate": "#ffd92f", "unstable": "#e41a1c", "failed": "#984ea3",
        "refused": "#999999"}
cmap = ListedColormap([ccol[c] for c in cells])
methods = list(dict.fromkeys(mp["integrator"]))
dts = np.unique(mp["dt"])
cs = np.unique(mp["c"])
ncol = 5
nrow = (len(methods) + ncol - 1) // ncol
fig, axes = plt.subplots(nrow, ncol, figsize=(11, 2.3 * nrow + 0.8), constrained_layout=True, squeeze=False)


def edges(v):
    lv = np.log(v)
    mid = 0.5 * (lv[1:] + lv[:-1])
    return np.exp(np.concatenate([[lv[0] - (mid[0] - lv[0]) if len(v) > 1 else lv[0] - 0.5], mid,
                                  [lv[-1] + (lv[-1] - mid[-1]) if len(v) > 1 else lv[0] + 0.5]]))


for ax, m in zip(axes.flat, methods):
    sel = mp["integrator"] == m
    code = np.full((len(cs), len(dts)), np.nan)
    for c, dt, cell in zip(mp["c"][sel], mp["dt"][sel], mp["cell"][sel]):
        code[np.searchsorted(cs, c), np.searchsorted(dts, dt)] = cells.index(cell)
    ax.grid(False)
    ax.pcolormesh(edges(dts), edges(cs), np.ma.masked_invalid(code), cmap=cmap, vmin=-0.5,
                  vmax=len(cells) - 0.5, edgecolors="w", linewidth=0.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axvline(0.4, color="k", ls=":", lw=0.8)
    ax.set_title(m, fontsize=8)
    ax.set_xlabel("dt (time units)")
    ax.set_ylabel("spring stiffness c")
    ax.grid(False)
for ax in list(axes.flat)[len(methods):]:
    ax.axis("off")
level = meta["stability_map"]["error_level"]
fig.legend(handles=[Patch(color=ccol[c], label=c) for c in cells], loc="lower center", ncol=5,
           bbox_to_anchor=(0.5, -0.06))
fig.suptitle("Stability maps, 16 x 16, Table 1 m and gamma: accurate = stable with relative L2 error at t = %g at most "
             "symplectic Euler's at dt = 0.4, c = 7 (%.3g); dotted: dt = 0.4" % (meta["stability_map"]["accuracy_time"],
                                                                               level), fontsize=8)
footer(fig, meta)
save(fig, d, "stability_map")

# ---- long run, folding -----------------------------------------------------------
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
ax.set_xlabel("dt (time units)")
ax.set_ylabel("max folded triangles (t <= 16)")
ax.set_title("Explosion (amplitude 8): folding persists as dt falls")
footer(fig, meta)
save(fig, d, "folding_vs_dt")

# ---- findings ------------------------------------------------------------------------
hc = read_csv(os.path.join(d, "hard_cases.csv"))
bg = read_csv(os.path.join(d, "bound_grids.csv"))
se = lr["integrator"] == "symplectic_euler"
fe = lr["integrator"] == "forward_euler"
fe_txt = ("forward Euler: %s" % lr["status"][fe][-1]) if fe.any() else "forward Euler not registered"
hard = {n: (s, msg) for n, s, msg in zip(hc["case"], hc["status"], hc["message"])}
lo_dev = sw["dt_lo_stable"] / sw["dt_bound_analytic"] - 1
hi_dev = sw["dt_hi_not_stable"] / sw["dt_bound_analytic"] - 1
lz = bg["omega2_method"] == "lanczos"
g50 = lz & (bg["nodes"] == bg["nodes"].max())
g16 = bg["nodes"] == bg["nodes"].min()
b16 = bg["dt_bound_analytic"][g16 & (bg["omega2_method"] == "dense")][0]
b50 = bg["dt_bound_analytic"][g50][0]
row = {n: i for i, n in enumerate(names)}


def rowtxt(n):
    i = row[n]
    return "%s [%.4g, %.4g] (%s; %.3g RHS/step, %.3g per RHS)" % (
        n, it["dt_lo_stable"][i], it["dt_hi_not_stable"][i], it["stop_at_hi"][i], it["rhs_evals_per_step"][i],
        it["dt_max_per_rhs_eval"][i])


nl = read_csv(os.path.join(d, "near_limit_cause.csv"))
nl_txt = "; ".join("amplitude %g at %g x the bound: %s after %d steps (modulation %.2g of the margin)" % (
    a, f, st, n, sw_) for a, f, st, n, sw_ in zip(nl["amplitude"], nl["dt_over_bound"], nl["status"], nl["steps"],
                                                  nl["swing_over_margin"]))
dl = read_csv(os.path.join(d, "detector_lag.csv"))
dl_txt = "; ".join("gamma %g, %s: lag %.3g, predicted %.3g (%s)" % (
    g, st, lm, lp, "checked, tolerance %.2g" % tl if ck == "yes" else "recorded") for g, st, lm, lp, tl, ck in zip(
        dl["gamma"], dl["start"], dl["lag_measured"], dl["lag_predicted_modes"], dl["tolerance"], dl["checked"]))
tally = meta["stability_map"]["cells"]
rep = {
    "title": "stability: largest stable dt as a bracket, stability maps, hard cases, long runs",
    "figures": [
        {"file": "dt_max_vs_bound.png",
         "finding": "Over %d settings of c, m and gamma the measured bracket lies between %.2g and %.2g relative to "
                    "the analytic bound (lower ends) and %.2g to %.2g (upper ends); the bracket widths, the "
                    "precision, are at most %.2g." % (len(lo_dev), lo_dev.min(), lo_dev.max(), hi_dev.min(),
                                                        hi_dev.max(), sw["bracket_rel_width"].max())},
        {"file": "dt_max_integrators.png",
         "finding": "At Table 1 (16 x 16) the bound is dt = %.4f, on the paper's 50 x 50 %.4f (Lanczos), measured "
                    "there in [%.4g, %.4g]. %s." % (
                        b16, b50, bg["dt_lo_stable"][g50][0], bg["dt_hi_not_stable"][g50][0],
                        "; ".join("%s: %s" % (n, l) for n, l in zip(names, lim) if l != "instability"))},
        {"file": "stability_map.png",
         "finding": "Cells per method (accurate / inaccurate / unstable / failed): %s." % "; ".join(
             "%s %d/%d/%d/%d" % (m, c.get("accurate", 0), c.get("inaccurate", 0), c.get("unstable", 0),
                                 c.get("failed", 0) + c.get("refused", 0)) for m, c in tally.items())},
        {"file": "long_run_energy.png",
         "finding": "Over %d undamped steps symplectic Euler's energy stays within %.2g (modified energy within "
                    "%.2g); %s." % (lr["step"][se].max(), lr["energy_rel_dev"][se].max(),
                                    lr["modified_energy_rel_dev"][se].max(), fe_txt)},
        {"file": "folding_vs_dt.png",
         "finding": "The explosion folds at every dt from %g to %g (%s triangles): folding is the model's physics, "
                    "not a time-step artefact." % (fo["dt"].max(), fo["dt"].min(),
                                                   ", ".join(str(int(v)) for v in fo["max_folded_triangles"]))},
    ],
    "claims": [
        {"claim": "dt = 0.4 is a usable step for Table 1",
         "paper": "dt = 0.4",
         "measured": "stable; the analytic limit on the paper's 50 x 50 is %.4f, measured bracket [%.4g, %.4g]" % (
             b50, bg["dt_lo_stable"][g50][0], bg["dt_hi_not_stable"][g50][0]),
         "against": "Lanczos omega_max of the 50 x 50 operator; bisection of 1500-step runs from seeded noise"},
        {"claim": "Step-doubling methods look more stable per step, not per evaluation",
         "paper": "-",
         "measured": "; ".join(rowtxt(n) for n in ["rk4", "gsl_rk4"] if n in row),
         "against": "RHS evaluations counted through the model"},
        {"claim": "Very stiff springs need a smaller step",
         "paper": "-",
         "measured": "c = 1000 at dt = 0.4: %s; at dt = 0.02: %s" % (hard["stiff_c1000"][1] or hard["stiff_c1000"][0],
                                                                   hard["stiff_c1000_dt0.02"][0]),
         "against": "instability detector (non-finite; or the modified motion energy > 100 x its value after the "
                    "kick, or the plain one > 1e6 x it)"},
        {"claim": "Just below the linear bound a finite amplitude blows up (a parametric resonance, not a false alarm)",
         "paper": "-",
         "measured": nl_txt,
         "against": "undamped, pre-tensioned 16 x 16 from seeded noise; the top mode's stiffness about the moving state"},
        {"claim": "A damped step past the bound looks stable for as long as the damped mode map predicts",
         "paper": "-",
         "measured": dl_txt,
         "against": "reference/detector_lag: every mode of the dense solve by its exact step map, the driver's "
                    "factors; docs/theory.md s.4"},
    ],
}
write_report(d, rep)
print("stability plots written")
