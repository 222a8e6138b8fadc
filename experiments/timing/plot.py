"""timing plots: per-step cost and cost per unit of simulated time against
grid size for every model and integrator, beside the paper's 4.8 ms per 50x50
step; the cost of each part of a step; the kernel benchmark's target ratios
(experiments/bench/summarize.py on this run's kernel_bench.json).
Writes report.json with findings computed from the data."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, read_csv, save  # noqa: E402

PAPER = 4.8e-3
d, meta, st, pa = open_result("steps.csv", "parts.csv")
cpu = meta.get("cpu_model", "?")
INTEG = ["symplectic_euler", "symplectic_euler_fused", "velocity_verlet", "rk4", "forward_euler", "cvode_bdf",
         "arkode_erk_dormand_prince", "gsl_rk8pd"]
MODELS = ["spring_mass", "height"]


def sel(model, integ, prec="double"):
    m = (st["model"] == model) & (st["integrator"] == integ) & (st["precision"] == prec)
    order = np.argsort(st["nodes"][m])
    return {k: v[m][order] for k, v in st.items()}


def value(model, integ, n, col, prec="double"):
    r = sel(model, integ, prec)
    k = np.where(r["n"] == n)[0]
    return r[col][k[0]] if len(k) and r["status"][k[0]] == "ok" else np.nan


def draw(col, ylabel, name, title):
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True, sharey=True)
    for ax, model in zip(axes, MODELS):
        for q, integ in enumerate(INTEG):
            for prec, ls in (("double", "-"), ("float", "--")):
                r = sel(model, integ, prec)
                if len(r["n"]) == 0:
                    continue
                good = r["status"] == "ok"
                lab = integ + ("" if prec == "double" else " (float)")
                ax.loglog(r["nodes"][good], r[col][good], ls, marker="o", ms=3, color="C%d" % q, label=lab)
                if (~good).any():  # failed cases: crosses on the lower edge
                    ax.plot(r["nodes"][~good], np.full((~good).sum(), ax.get_ylim()[0]), "x", color="C%d" % q)
        if col == "cpu_s_per_step":
            ax.plot([2500], [PAPER], "*", ms=12, color="k", label="paper: 4.8 ms, 50x50, Pentium II 300 MHz")
        ax.set_xlabel("nodes (N x N)")
        ax.set_title(model + (" (full model, fixed edges)" if model == "spring_mass" else
                              " (all nodes vertical-only, height-only model)"))
    axes[0].set_ylabel(ylabel)
    axes[1].legend(fontsize=6.5, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle(title + "\n%s, 1 thread, CPU time; Table 1, s = 1, diagonals, exact 1/l; fixed-step dt 0.4 "
                         "(forward_euler 0.05); adaptive rtol 1e-6" % cpu, fontsize=8.5)
    footer(fig, meta)
    save(fig, d, name)


draw("cpu_s_per_step", "CPU seconds per step", "per_step_vs_grid", "Cost of one step against grid size")
draw("cpu_s_per_sim_time", "CPU seconds per unit of simulated time", "per_sim_time_vs_grid",
     "Cost of one unit of simulated time against grid size")

# parts of a step at 50 x 50 and at the largest grid
sizes = sorted(set(pa["n"].astype(int)))
show = [50 if 50 in sizes else sizes[0], sizes[-1]]
PARTS = ["forces", "accel", "update", "finite", "project", "normals", "heights", "energy"]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
for ax, n in zip(axes, show):
    w = 0.38
    for q, model in enumerate(MODELS):
        vals = []
        for p in PARTS:
            m = (pa["model"] == model) & (pa["part"] == p) & (pa["n"] == n)
            vals.append(pa["cpu_s_per_call"][m][0] if m.any() else np.nan)
        vals = np.array(vals)
        x = np.arange(len(PARTS)) + (q - 0.5) * w
        ax.bar(x, vals * 1e6, w, color="C%d" % q, label=model)
        for integ, ls in (("symplectic_euler", "-"), ("symplectic_euler_fused", ":")):
            v = value(model, integ, n, "cpu_s_per_step")
            ax.axhline(v * 1e6, color="C%d" % q, ls=ls, lw=1, label="%s: whole %s step" % (model, integ))
    ax.set_xticks(np.arange(len(PARTS)))
    ax.set_xticklabels(PARTS, rotation=30)
    ax.set_ylabel("CPU microseconds per call")
    ax.set_yscale("log")
    ax.set_ylim(top=ax.get_ylim()[1] * 40)  # room for the legend above the bars
    ax.set_title("%d x %d" % (n, n))
axes[0].legend(fontsize=6, ncol=2, loc="upper left")
fig.suptitle("Cost of each part of a step (double, 1 thread, %s). forces = spring_forces; accel = forces + "
             "damping + held components;\nupdate = v += a dt, x += v dt; finite = the fixed-step non-finite check; "
             "project = constraints; normals/heights/energy = output" % cpu, fontsize=8)
footer(fig, meta)
save(fig, d, "parts_of_step")

# issue-7 targets from the same run's kernel benchmark
targets_md = os.path.join(d, "kernel_targets.md")
summ = os.path.join(os.path.dirname(__file__), "..", "bench", "summarize.py")
subprocess.check_call([sys.executable, summ, os.path.join(d, "kernel_bench.json"), targets_md],
                      stdout=subprocess.DEVNULL)
targets = [ln for ln in open(targets_md).read().splitlines()
           if ln.startswith("| 50x50") or ln.startswith("| 50^2") or ln.startswith("| 1024")]

# findings
f50 = value("spring_mass", "symplectic_euler_fused", 50, "cpu_s_per_step")
c50 = value("spring_mass", "symplectic_euler", 50, "cpu_s_per_step")
f50f = value("spring_mass", "symplectic_euler_fused", 50, "cpu_s_per_step", "float")
h50 = value("height", "symplectic_euler_fused", 50, "cpu_s_per_step")
h50f = value("height", "symplectic_euler_fused", 50, "cpu_s_per_step", "float")
nmax = int(max(st["n"]))
rows50 = [(i, value("spring_mass", i, 50, "cpu_s_per_step"), value("spring_mass", i, 50, "cpu_s_per_sim_time"))
          for i in INTEG]
fastest_sim = min(rows50, key=lambda r: r[2] if np.isfinite(r[2]) else np.inf)
slowest_sim = max(rows50, key=lambda r: r[2] if np.isfinite(r[2]) else -np.inf)


def run_setting(integ):
    """How the timing run stepped this integrator at 50x50: its dt or its rtol (steps.csv)."""
    r = sel("spring_mass", integ)
    k = np.where(r["n"] == 50)[0]
    if not len(k):
        return "?"
    rt = r["rtol"][k[0]]
    return "rtol %g" % rt if np.isfinite(rt) else "fixed dt %g" % r["dt"][k[0]]


def equal_accuracy():
    """The fair comparison: work_precision's cost to reach the same error, read from its
    cost_at_accuracy.csv when that result sits beside this one."""
    path = os.path.join(d, "..", "work_precision", "cost_at_accuracy.csv")
    where = ("At equal accuracy the methods are compared by work_precision (cost_at_accuracy.csv: wall time per "
             "unit of simulated time to reach a given relative L2 error)")
    if not os.path.exists(path):
        return where + "."
    ca = read_csv(path)
    parts = []
    for lev in sorted(set(ca["error_level"][np.isfinite(ca["error_level"])]), reverse=True):
        def best(fam):
            m = ((ca["grid_n"] == 50) & (ca["problem"] == "paper") & (ca["error_level"] == lev) &
                 (ca["family"] == fam) & np.isfinite(ca["wall_per_simulated_s"]))
            if not m.any():
                return None
            i = np.where(m)[0][np.argmin(ca["wall_per_simulated_s"][m])]
            return ca["integrator"][i], ca["wall_per_simulated_s"][i], ca["status"][i] == "upper_bound"
        own, cv = best("own"), best("CVODE")
        if own and cv:
            # an upper bound on one side bounds the ratio on one side only
            rel = "" if not own[2] and not cv[2] else ">= " if own[2] and not cv[2] else "<= " if cv[2] and not own[2] else None
            ratio = "" if rel is None else " (%s%.0fx)" % (rel, cv[1] / own[1])
            parts.append("error %g: %s %s%.3g s, best CVODE %s %s%.3g s%s" % (
                lev, own[0], "<= " if own[2] else "", own[1], cv[0], "<= " if cv[2] else "", cv[1], ratio))
    if not parts:
        return where + "."
    return where + "; on its 50x50 paper problem: " + "; ".join(parts) + "."


# scaling exponent of the clear step from 100^2 to the largest grid (cost ~ nodes^p)
r = sel("spring_mass", "symplectic_euler")
k = (r["n"] >= 100) & (r["status"] == "ok")
p = np.polyfit(np.log(r["nodes"][k]), np.log(r["cpu_s_per_step"][k]), 1)[0] if k.sum() >= 2 else np.nan
part = {q: pa["cpu_s_per_call"][(pa["model"] == "spring_mass") & (pa["part"] == q) & (pa["n"] == 50)][0]
        for q in PARTS if ((pa["model"] == "spring_mass") & (pa["part"] == q) & (pa["n"] == 50)).any()}
rep = {
    "title": "Per-step timing against grid size (%s)" % cpu,
    "figures": [
        {"file": "per_step_vs_grid.png",
         "finding": "At 50x50 one step costs %.1f us fused and %.1f us clear (double, 1 thread, CPU time): %.0fx and "
                    "%.0fx faster than the paper's 4.8 ms; the clear step's cost grows as nodes^%.2f from 100^2 to "
                    "%d^2." % (f50 * 1e6, c50 * 1e6, PAPER / f50, PAPER / c50, p, nmax)},
        {"file": "per_sim_time_vs_grid.png",
         "finding": "Per unit of simulated time at 50x50 the cheapest is %s run at %s (%.3g s) and the dearest %s run "
                    "at %s (%.3g s, %.0fx more). The two ran to different accuracies (a fixed step sets no error "
                    "target; the adaptive tolerance asks for a far smaller error than that fixed step makes), so "
                    "this is the cost at the settings used, not a ranking of methods. %s" % (
                        fastest_sim[0], run_setting(fastest_sim[0]), fastest_sim[2], slowest_sim[0],
                        run_setting(slowest_sim[0]), slowest_sim[2], slowest_sim[2] / fastest_sim[2],
                        equal_accuracy())},
        {"file": "parts_of_step.png",
         "finding": "At 50x50 (full model, double) forces %.1f us, accel %.1f us, update %.1f us, non-finite check "
                    "%.1f us, project %.2f us per step; output parts cost normals %.1f us, energy %.1f us per call, so "
                    "computing the energy every step costs %.1fx a fused step." % (
                        part["forces"] * 1e6, part["accel"] * 1e6, part["update"] * 1e6, part["finite"] * 1e6,
                        part["project"] * 1e6, part["normals"] * 1e6, part["energy"] * 1e6, part["energy"] / f50)},
    ],
    "claims": [
        {"claim": "One 50 x 50 step costs 4.8 ms",
         "paper": "4.8 ms (Pentium II 300 MHz)",
         "measured": "%.1f us fused (%.0fx faster), %.1f us clear symplectic_euler (%.0fx); float fused %.1f us; "
                     "height-only model fused %.1f us (float %.1f us)" % (
                         f50 * 1e6, PAPER / f50, c50 * 1e6, PAPER / c50, f50f * 1e6, h50 * 1e6, h50f * 1e6),
         "against": "timing_bench, 1 thread CPU time on %s, double unless stated, same run" % cpu},
    ],
    "kernel_targets": targets,
}
with open(os.path.join(d, "report.json"), "w") as f:
    json.dump(rep, f, indent=2)
print("timing plots written")
