"""work_precision plots: per problem one figure with a column per grid size:
every method's error against wall time, then the best of each library (the
lower envelope over its methods, own / CVODE / ARKODE / GSL) against wall time
and against RHS evaluations; the phase error on the linear lattice; the best
method per error level and the cost at equal accuracy (markdown). Writes
report.json with findings computed from the CSVs."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, read_csv, save  # noqa: E402

d, meta, wp, pr, best, cat = open_result(
    "work_precision.csv", "problems.csv", "best_per_error_level.csv", "cost_at_accuracy.csv")
FAMS = ["own", "CVODE", "ARKODE", "GSL"]
FCOL = {"own": "C0", "CVODE": "C2", "ARKODE": "C1", "GSL": "C4"}
TITLE = {"lattice": "(a) linear pre-tensioned lattice", "paper": "(b) paper's nonlinear scene",
         "obstacles": "(c) island + vertical edges + moving sphere"}
CEIL = 3.0  # failed / unstable rows are drawn as crosses on this line (no error exists)
YLAB = "rel. L2 error of heights at t_end [-]"
WLAB = "wall time in the integrator, fastest of reps [s]"
RLAB = "RHS evaluations [count]"
ok = wp["status"] == "ok"
grids = [int(g) for g in sorted(set(pr["grid_n"]))]
problems = [p for p in ["lattice", "paper", "obstacles"] if p in set(pr["problem"])]
figures, claims = [], []


def prow(n, p):
    return np.where((pr["grid_n"] == n) & (pr["problem"] == p))[0][0]


def setting(r):
    return ("dt %g" % wp["dt"][r]) if wp["adaptive"][r] == "no" else ("rtol %g" % wp["rtol"][r])


def envelope(sel, xcol):
    """Lower envelope of error against cost over the rows sel: the least error
    reached at or below each cost (a staircase)."""
    x, y = wp[xcol][sel], wp["err_final_rel_l2"][sel]
    o = np.argsort(x)
    return x[o], np.minimum.accumulate(y[o])


for p in problems:
    ng = [n for n in grids if any((pr["grid_n"] == n) & (pr["problem"] == p))]
    fig, axes = plt.subplots(3, len(ng), figsize=(5.2 * len(ng), 13), constrained_layout=True, squeeze=False)
    for col, n in enumerate(ng):
        i = prow(n, p)
        floor, ref = pr["floor_rel_l2_final"][i], pr["reference"][i]
        here = (wp["problem"] == p) & (wp["grid_n"] == n)
        ax = axes[0, col]
        for f in FAMS:
            names = [m for m in dict.fromkeys(wp["integrator"][here & (wp["family"] == f)])]
            for k, m in enumerate(names):
                s = here & (wp["integrator"] == m) & ok
                ax.loglog(wp["wall_s_min"][s], np.minimum(wp["err_final_rel_l2"][s], CEIL), "-",
                          marker="os^vD<>ph*"[k % 10], ms=3, lw=0.8, color=FCOL[f], alpha=0.75,
                          label="%s: %s" % (f, m) if col == len(ng) - 1 else None)
            bad = here & (wp["family"] == f) & ~ok & (wp["status"] != "skipped") & (wp["wall_s_min"] > 0)
            ax.loglog(wp["wall_s_min"][bad], np.full(bad.sum(), CEIL), "x", color=FCOL[f], ms=6)
        nskip = int((here & (wp["status"] == "skipped")).sum())
        nbad = int((here & ~ok & (wp["status"] != "skipped")).sum())
        ax.set_title("%dx%d, every method run (%s)\n%d failed/unstable (x on the red line), %d skipped"
                     % (n, n, "all" if pr["method_set"][i] == "all" else "subset", nbad, nskip), fontsize=8)
        for row, (xcol, xl) in enumerate([("wall_s_min", WLAB), ("rhs_evals", RLAB)], start=1):
            axb = axes[row, col]
            for f in FAMS:
                s = here & ok & (wp["family"] == f)
                if s.any():
                    x, y = envelope(s, xcol)
                    axb.step(x, np.minimum(y, CEIL), where="post", color=FCOL[f], lw=1.8, label="best of " + f)
                    axb.plot(x, np.minimum(y, CEIL), "o", color=FCOL[f], ms=3)
            axb.set_xscale("log")
            axb.set_yscale("log")
            axb.set_title("%dx%d, best of each library\n(lower envelope over its methods) vs %s" % (
                n, n, "wall time" if row == 1 else "RHS evaluations"), fontsize=8)
        for row, xl in enumerate([WLAB, WLAB, RLAB]):
            a = axes[row, col]
            paper = here & ok & (wp["paper_setting"] == "yes")
            xcol = "rhs_evals" if row == 2 else "wall_s_min"
            if paper.any():
                a.loglog(wp[xcol][paper], wp["err_final_rel_l2"][paper], "*", ms=15, mfc="none", mec="k", mew=1.2,
                         label="paper: symplectic Euler dt 0.4")
            a.axhline(floor, color="0.4", ls=":", lw=1, label="reference floor %.1e" % floor)
            a.axhline(CEIL, color="C3", lw=0.5, alpha=0.5)
            a.set_xlabel(xl)
            a.set_ylabel(YLAB)
        axes[1, col].legend(fontsize=7, loc="lower left")
    axes[0, -1].legend(fontsize=5, ncol=2, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle("%s; reference per grid: %s; double precision; adaptive: atol = rtol x kick amplitude"
                 % (TITLE[p], pr["reference"][prow(ng[0], p)]), fontsize=9)
    footer(fig, meta)
    fig.canvas.draw()  # run the constrained layout first, so the footer goes below the laid-out axes
    save(fig, d, "work_precision_" + p)
    fin = []
    for n in ng:
        sel = (wp["problem"] == p) & (wp["grid_n"] == n) & ok
        fin.append("%dx%d: %d of %d runs completed, errors %.1e to %.1e, reference floor %.1e" % (
            n, n, int(sel.sum()), int(((wp["problem"] == p) & (wp["grid_n"] == n)).sum()),
            np.nanmin(wp["err_final_rel_l2"][sel]), np.nanmax(wp["err_final_rel_l2"][sel]),
            pr["floor_rel_l2_final"][prow(n, p)]))
    figures.append({"file": "work_precision_%s.png" % p, "finding": TITLE[p] + ": " + "; ".join(fin) + "."})

# phase error on (a), smallest grid
n0 = grids[0]
sel = (wp["problem"] == "lattice") & (wp["grid_n"] == n0) & ok
if sel.any():
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, adaptive, xcol, xl in [(axes[0], "no", "dt", "dt [time units]"), (axes[1], "yes", "rtol", "rtol [-]")]:
        names = [m for m in dict.fromkeys(wp["integrator"][sel & (wp["adaptive"] == adaptive)])]
        for k, m in enumerate(names):
            s = sel & (wp["integrator"] == m)
            ax.loglog(wp[xcol][s], np.maximum(wp["phase_error_rel"][s], 1e-16), marker="os^vD<>ph*"[k % 10], ms=3,
                      lw=1, color=plt.get_cmap("tab20")(k % 20), label=m)
        ax.set_xlabel(xl)
        ax.set_ylabel("|time lag| / t_end [-] (best-fit shift vs exact)")
        ax.legend(fontsize=6, ncol=2)
        ax.set_title("fixed-step methods" if adaptive == "no" else "adaptive methods (atol = rtol x A)")
    fig.suptitle("(a) %dx%d phase error: time shift tau minimising ||z(T) - z_exact(T - tau)||, %s"
                 % (n0, n0, pr["description"][prow(n0, "lattice")]), fontsize=8)
    footer(fig, meta)
    save(fig, d, "phase_error_lattice")
    r = np.where(sel & (wp["integrator"] == "symplectic_euler"))[0]
    f = "(a) %dx%d phase error of symplectic Euler: " % (n0, n0) + ", ".join(
        "dt %g: lag %.2e (%.1e of t_end), residual after shift %.1e" % (
            wp["dt"][i], wp["phase_lag_t"][i], wp["phase_error_rel"][i], wp["residual_after_shift_rel_l2"][i])
        for i in r)
    # orders on (a), fitted as the program's check fits them: completed runs at dt <= 0.2 whose error is over
    # 100x the floor (the nonlinearity), least squares of log err against log dt
    fl = pr["floor_rel_l2_final"][prow(n0, "lattice")]
    slopes = []
    for n, order in [("symplectic_euler", 1), ("velocity_verlet", 2), ("rk4", 4)]:
        s = sel & (wp["integrator"] == n) & (wp["dt"] <= 0.2 + 1e-12) & (wp["err_final_rel_l2"] > 100 * fl)
        if s.sum() >= 3:
            slopes.append("%s %.2f (order %d)" % (n, np.polyfit(np.log(wp["dt"][s]), np.log(wp["err_final_rel_l2"][s]),
                                                               1)[0], order))
    if slopes:
        f += "; fitted order slopes over dt <= 0.2: " + ", ".join(slopes)
    # the floor of (a): the model's own nonlinearity against the exact scheme, per amplitude (A^2 expected)
    nl = read_csv(os.path.join(d, "nonlinearity.csv"))
    if len(nl["amplitude"]) >= 2:
        keep = nl["grid_n"] == n0  # one row per amplitude: the smallest grid, as the rest of this finding
        nl = {k: v[keep] for k, v in nl.items()}
        o = np.argsort(nl["amplitude"])
        a, e = nl["amplitude"][o], nl["nonlinear_rel_l2_final"][o]
        f += ("; floor of (a): nonlinearity %.3g A^2 relative at A = %g (%.1e), ratio per amplitude decade %.1f"
              % (nl["over_amplitude_squared"][o][0], a[0], e[0], (e[1] / e[0]) ** (1 / np.log10(a[1] / a[0]))))
    figures.append({"file": "phase_error_lattice.png", "finding": f})

# best per error level (markdown)
md = ["| grid | problem | error target (rel L2) | cheapest by wall time | wall [s] | cheapest by RHS evals | RHS evals |",
      "|---|---|---|---|---|---|---|"]
for n in grids:
    for p in problems:
        for tgt in [1e-2, 1e-4, 1e-6, 1e-8]:
            cells = []
            for by in ["wall_s_min", "rhs_evals"]:
                i = np.where((best["grid_n"] == n) & (best["problem"] == p) &
                             np.isclose(best["error_target_rel_l2"], tgt) & (best["by"] == by))[0]
                if not len(i):
                    continue
                i = i[0]
                if best["status"][i] == "found":
                    st = "dt %g" % best["dt"][i] if np.isfinite(best["dt"][i]) else "rtol %g" % best["rtol"][i]
                    cells += ["%s (%s, err %.1e)" % (best["integrator"][i], st, best["err_final_rel_l2"][i]),
                              "%.2e" % best["wall_s_min"][i] if by == "wall_s_min" else "%d" % best["rhs_evals"][i]]
                else:
                    cells += [best["status"][i].replace("_", " "), ""]
            if cells:
                md.append("| %dx%d | %s | %g | %s |" % (n, n, p, tgt, " | ".join(cells)))
with open(os.path.join(d, "best_per_error_level.md"), "w") as f:
    f.write("\n".join(md) + "\n")

# cost at equal accuracy: per grid, problem and level, the cheapest method of
# each library family by interpolated wall time per simulated time
reach = (cat["status"] == "interpolated") | (cat["status"] == "upper_bound")
md = ["| grid | problem | error level | " + " | ".join("best of %s [s per time unit]" % f for f in FAMS)
      + " | symplectic_euler |", "|---|---|---|" + "---|" * (len(FAMS) + 1)]


def cell(i):
    if i is None:
        return "not reached"
    ub = "<= " if cat["status"][i] == "upper_bound" else ""
    return "%s %s%.2e (%d RHS)" % (cat["integrator"][i], ub, cat["wall_per_simulated_s"][i], cat["rhs_evals"][i])


def cheapest(sel):
    i = np.where(sel & reach)[0]
    return None if not len(i) else i[np.argmin(cat["wall_per_simulated_s"][i])]


for n in grids:
    for p in problems:
        for lv in sorted(set(cat["error_level"]), reverse=True):
            here = (cat["grid_n"] == n) & (cat["problem"] == p) & np.isclose(cat["error_level"], lv)
            if not here.any():
                continue
            cells = [cell(cheapest(here & (cat["family"] == f))) for f in FAMS]
            cells.append(cell(cheapest(here & (cat["integrator"] == "symplectic_euler"))))
            md.append("| %dx%d | %s | %g | %s |" % (n, n, p, lv, " | ".join(cells)))
            # the comparison at equal accuracy: symplectic Euler against the cheapest method of all
            se, bb = cheapest(here & (cat["integrator"] == "symplectic_euler")), cheapest(here)
            if bb is None:
                txt = "no method reaches it"
            else:
                txt = "cheapest %s (%s family) %s%.3g s per time unit, %d RHS evaluations" % (
                    cat["integrator"][bb], cat["family"][bb], "at most " if cat["status"][bb] == "upper_bound" else "",
                    cat["wall_per_simulated_s"][bb], cat["rhs_evals"][bb])
                txt += "; symplectic Euler " + ("does not reach it" if se is None else "%s%.3g s per time unit (%.2gx)" % (
                    "at most " if cat["status"][se] == "upper_bound" else "", cat["wall_per_simulated_s"][se],
                    cat["wall_per_simulated_s"][se] / cat["wall_per_simulated_s"][bb]))
                cv = cheapest(here & (cat["family"] == "CVODE"))
                txt += "; CVODE " + ("does not reach it" if cv is None else "%s %.3g s per time unit (%.2gx)" % (
                    cat["integrator"][cv], cat["wall_per_simulated_s"][cv],
                    cat["wall_per_simulated_s"][cv] / cat["wall_per_simulated_s"][bb]))
            claims.append({"claim": "cost at equal accuracy, rel L2 %g, %s, %dx%d" % (lv, TITLE[p], n, n),
                           "paper": "-", "measured": txt,
                           "against": pr["reference"][prow(n, p)] + "; log-log interpolation of each method's "
                           "work-precision curve, never extrapolated ('at most': its loosest run already reaches it); "
                           "wall time fastest of reps per simulated time unit, this machine"})
with open(os.path.join(d, "cost_at_accuracy.md"), "w") as f:
    f.write("\n".join(md) + "\n")
figures.append({"file": "cost_at_accuracy.csv", "finding": "Cost to reach rel L2 error 1e-2, 1e-4, 1e-6 per method, "
                "grid and problem (cost_at_accuracy.md: the best of each library); %d of %d method-grid-problem-level "
                "entries are reached." % (int(reach.sum()), len(reach))})

# what one RHS evaluation costs per grid: overhead at 12x12, work at 256x256
per = []
for n in grids:
    s = ok & (wp["grid_n"] == n) & (wp["rhs_evals"] > 0) & (wp["integrator"] == "rk4")
    if s.any():
        per.append("%dx%d: %.3g us (%d nodes)" % (n, n, 1e6 * np.median(wp["wall_s_min"][s] / wp["rhs_evals"][s]),
                                                 int(pr["nodes"][prow(n, problems[0])])))
if per:
    claims.append({"claim": "wall time per RHS evaluation of rk4 (median over its runs) by grid", "paper": "-",
                   "against": "this machine, fastest of reps", "measured": "; ".join(per)})

for n in grids:
    for p in problems:
        if not ((pr["grid_n"] == n) & (pr["problem"] == p)).any():
            continue
        i = np.where((best["grid_n"] == n) & (best["problem"] == p) & (best["by"] == "rhs_evals")
                     & (best["status"] == "found"))[0]
        claims.append({"claim": "cheapest method by RHS evaluations per error level on %s, %dx%d" % (TITLE[p], n, n),
                       "paper": "-",
                       "against": pr["reference"][prow(n, p)] + ", relative L2 of heights at t_end, RHS evaluations, "
                                                                "double",
                       "measured": "; ".join("%g: %s (%d)" % (best["error_target_rel_l2"][k], best["integrator"][k],
                                                              best["rhs_evals"][k]) for k in i)})

# timing spread
three = ok & (wp["reps"] >= 3)
if three.any():
    spread = (wp["wall_s_max"][three] - wp["wall_s_min"][three]) / wp["wall_s_min"][three]
    claims.append({"claim": "timing repeatability (runs with 3 repetitions)", "paper": "-",
                   "against": "the same run's repetitions, this machine",
                   "measured": "(max - min) / min: median %.1f%%, 90th percentile %.1f%% over %d runs"
                   % (100 * np.median(spread), 100 * np.percentile(spread, 90), int(three.sum()))})
subs = meta.get("subsets", {})
for g, s in subs.items():
    claims.append({"claim": "methods run at %s (subset)" % g, "paper": "-", "against": s["rule"],
                   "measured": ", ".join(s["methods"])})
with open(os.path.join(d, "report.json"), "w") as f:
    json.dump({"title": "Work-precision: error against wall time and RHS evaluations, every integrator, per grid size",
               "figures": figures, "claims": claims}, f, indent=1)
