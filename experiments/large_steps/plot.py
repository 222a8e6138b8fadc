"""large_steps plots: error against dt and error against cost per simulated
second per problem (one line per method, the paper's accuracy as a line),
and the artificial damping (energy loss per period of one lattice mode)
against omega dt. Writes report.json with findings computed from the CSVs:
per problem, the method that reaches the paper's accuracy at the least cost
and the largest step it took."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, save, write_report  # noqa: E402

d, meta, ls, dm = open_result("large_steps.csv", "damping.csv")
TITLE = {"lattice": "(a) linear pre-tensioned lattice", "paper": "(b) the paper's scene",
         "stiff_c1000": "(c) stiff, c = 1000", "stiff_c10000": "(d) stiff, c = 10^4"}
problems = [p for p in TITLE if p in set(ls["problem"])]
methods = list(dict.fromkeys(ls["method"]))
CEIL = 3.0  # unstable / failed rows: crosses on this line (no error exists)
ok = ls["status"] == "ok"
cmap = plt.get_cmap("tab20")

# the accuracy to keep: the paper's run (symplectic Euler, dt 0.4) on the paper's scene
paper_row = (ls["problem"] == "paper") & (ls["paper_run"] == "yes")
target = float(ls["err_final_rel_l2"][paper_row][0])


def draw(ax, p, xcol):
    for k, m in enumerate(methods):
        sel = (ls["problem"] == p) & (ls["method"] == m)
        good = sel & ok
        x, y = ls[xcol][good], np.minimum(ls["err_final_rel_l2"][good], CEIL)
        o = np.argsort(x)
        ax.loglog(x[o], y[o], "-" if k < 10 else "--", marker="os^vD<>ph*"[k % 10], ms=3.5, lw=1,
                  color=cmap(k % 20), label=m)
        bad = sel & ~ok & (ls[xcol] > 0)
        if bad.any():
            ax.loglog(ls[xcol][bad], np.full(bad.sum(), CEIL), "x", color=cmap(k % 20), ms=6, mew=1.3)
    ax.axhline(target, color="k", ls="--", lw=1, label="the paper's accuracy (its scene, dt 0.4)")
    ax.set_title(TITLE[p])


for xcol, xlab, name in [("dt", "dt", "error_vs_dt"),
                         ("wall_per_simulated_s", "wall time per simulated time unit [s]", "error_vs_cost")]:
    fig, axes = plt.subplots(1, len(problems), figsize=(4.2 * len(problems), 4.2), constrained_layout=True,
                             sharey=True)
    for ax, p in zip(np.atleast_1d(axes), problems):
        draw(ax, p, xcol)
        ax.set_xlabel(xlab)
    np.atleast_1d(axes)[0].set_ylabel("final relative L2 height error (x: unstable)")
    np.atleast_1d(axes)[-1].legend(fontsize=6, loc="lower right")
    fig.suptitle("Fixed-step methods at dt = 0.4 x 2^j against tight references")
    footer(fig, meta)
    save(fig, d, name)

fig, ax = plt.subplots(figsize=(6.5, 4))
# a run whose mode energy grew 100-fold is past its stability limit (the driver's own bound)
dok = (dm["status"] == "ok") & (dm["energy_ratio"] < 100)
for k, m in enumerate(dict.fromkeys(dm["integrator"])):
    sel = (dm["integrator"] == m) & dok
    ax.loglog(dm["omega_dt"][sel], np.maximum(np.abs(dm["energy_loss_per_period"][sel]), 1e-12), "o-", ms=3,
              color=cmap(k % 20), label=m)
ax.set(xlabel="omega dt of the mode", ylabel="|energy loss per period| (floor 1e-12)",
       title="Artificial damping: one standing mode of the undamped lattice (unstable runs left out)")
ax.legend(fontsize=7)
footer(fig, meta)
save(fig, d, "damping")


def best(p):
    """The ok row of problem p with error <= target and the least cost per simulated time."""
    sel = np.where((ls["problem"] == p) & ok & (ls["err_final_rel_l2"] <= target))[0]
    if len(sel) == 0:
        return None
    return sel[np.argmin(ls["wall_per_simulated_s"][sel])]


def largest(p, m):
    sel = (ls["problem"] == p) & (ls["method"] == m) & ok & (ls["err_final_rel_l2"] <= target)
    return ls["dt"][sel].max() if sel.any() else np.nan


notes = []
for p in problems:
    b = best(p)
    if b is None:
        notes.append("%s: no method reached it" % TITLE[p])
        continue
    m = ls["method"][b]
    within = np.where((ls["problem"] == p) & ok & (ls["err_final_rel_l2"] <= target))[0]
    big = within[np.argmax(ls["dt"][within])]
    notes.append("%s: cheapest %s at dt %g (%.3g s per time unit; its largest step within the target %g), "
                 "largest step within the target %s at dt %g (%.3g s per time unit)" % (
                     TITLE[p], m, ls["dt"][b], ls["wall_per_simulated_s"][b], largest(p, m), ls["method"][big],
                     ls["dt"][big], ls["wall_per_simulated_s"][big]))
stable = {}
for m in methods:
    sel = (ls["method"] == m) & ok & (ls["problem"] == "stiff_c10000")
    stable[m] = ls["dt"][sel].max() if sel.any() else np.nan
loss_at = {m: dm["energy_loss_per_period"][(dm["integrator"] == m) & dok] for m in dict.fromkeys(dm["integrator"])}
odt = dm["omega_dt"][dm["integrator"] == dm["integrator"][0]]
rep = {
    "title": "large_steps: the paper's accuracy at the biggest step, hard cases, artificial damping",
    "figures": [
        {"file": "error_vs_dt.png",
         "finding": "The paper's accuracy (its scene, symplectic Euler at dt 0.4) is a final relative L2 error of "
                    "%.3g. Largest step that stays stable on the c = 10^4 scene: %s." % (
                        target, ", ".join("%s %g" % (m, v) for m, v in stable.items() if np.isfinite(v)))},
        {"file": "error_vs_cost.png",
         "finding": "The method that reaches the paper's accuracy at the least cost per simulated time, per "
                    "problem: " + "; ".join(notes) + "."},
        {"file": "damping.png",
         "finding": "Energy lost per period of one lattice mode at omega dt %.2g ... %.2g: %s" % (
             odt.min(), odt.max(), ", ".join("%s %.2g ... %.2g" % (m, v.min(), v.max())
                                             for m, v in loss_at.items() if len(v))) +
                    "; the mode's energy grew 100-fold or the run failed: %s." % (
             ", ".join("%s at dt %s" % (m, " ".join("%g" % t for t in dm["dt"][(dm["integrator"] == m) & ~dok]))
                       for m in dict.fromkeys(dm["integrator"]) if ((dm["integrator"] == m) & ~dok).any()) or "none")},
    ],
}
write_report(d, rep)
print("large_steps plots written")
