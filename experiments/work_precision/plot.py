"""work_precision plots: error against wall time and against RHS evaluations
per problem (one line per integrator, panels own / SUNDIALS / GSL), the phase
error on the linear lattice, and the best method per error level (markdown).
Writes report.json with findings computed from the CSVs."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, out_dir, plt, read_csv, read_meta, save  # noqa: E402

d = out_dir()
meta = read_meta(d)
wp = read_csv(os.path.join(d, "work_precision.csv"))
pr = read_csv(os.path.join(d, "problems.csv"))
best = read_csv(os.path.join(d, "best_per_error_level.csv"))
LIBS = [("wavetank", "own (wavetank)"), ("sundials", "SUNDIALS"), ("gsl", "GSL")]
TITLE = {"lattice": "(a) linear pre-tensioned lattice", "paper": "(b) paper's nonlinear scene",
         "obstacles": "(c) island + vertical edges + moving sphere"}
CEIL = 3.0  # failed / unstable rows are drawn as crosses on this line (no error exists)
ok = wp["status"] == "ok"
figures, claims = [], []


def desc(p):
    i = list(pr["problem"]).index(p)
    return pr["description"][i], pr["reference"][i], pr["floor_rel_l2_final"][i]


def setting(r):
    return ("dt %g" % wp["dt"][r]) if wp["adaptive"][r] == "no" else ("rtol %g" % wp["rtol"][r])


problems = [p for p in ["lattice", "paper", "obstacles"] if p in set(pr["problem"])]
for p in problems:
    dsc, ref, floor = desc(p)
    fig, axes = plt.subplots(2, 3, figsize=(15, 9.5), constrained_layout=True, sharey=True)
    for col, (lib, lname) in enumerate(LIBS):
        names = [n for n in dict.fromkeys(wp["integrator"]) if any((wp["integrator"] == n) & (wp["library"] == lib))]
        cmap = plt.get_cmap("tab20")
        for row, (xcol, xlab) in enumerate([("wall_s_median", "wall time in the integrator [s] (median of reps)"),
                                            ("rhs_evals", "RHS evaluations")]):
            ax = axes[row, col]
            for k, n in enumerate(names):
                sel = (wp["problem"] == p) & (wp["integrator"] == n)
                good = sel & ok
                x, y = wp[xcol][good], np.minimum(wp["err_final_rel_l2"][good], CEIL)
                o = np.argsort(x)
                style = "-" if k < 10 else "--"
                ax.loglog(x[o], y[o], style, marker="os^vD<>ph*"[k % 10], ms=3.5, lw=1, color=cmap(k % 20),
                          label=n + (" (%s)" % ("adaptive" if wp["adaptive"][sel][0] == "yes" else "fixed dt")))
                bad = sel & (wp["status"] != "ok") & (wp["status"] != "skipped") & (wp[xcol] > 0)
                if bad.any():
                    ax.loglog(wp[xcol][bad], np.full(bad.sum(), CEIL), "x", color=cmap(k % 20), ms=7, mew=1.5)
                paper = sel & ok & (wp["paper_setting"] == "yes")
                if paper.any():
                    ax.loglog(wp[xcol][paper], wp["err_final_rel_l2"][paper], "*", ms=16, mfc="none", mec="k",
                              mew=1.3, label="paper: symplectic Euler dt 0.4")
            ax.axhline(floor, color="0.4", ls=":", lw=1, label="reference floor %.1e" % floor)
            ax.axhline(CEIL, color="C3", ls="-", lw=0.5, alpha=0.5)
            nskip = int(((wp["problem"] == p) & (wp["library"] == lib) & (wp["status"] == "skipped")).sum())
            nbad = int(((wp["problem"] == p) & (wp["library"] == lib) & ~ok & (wp["status"] != "skipped")).sum())
            ax.set_title("%s: %d failed/unstable (x on the red line), %d skipped (budget)" % (lname, nbad, nskip),
                         fontsize=8)
            ax.set_xlabel(xlab)
            if col == 0:
                ax.set_ylabel("relative L2 error of heights at t_end")
            if row == 0:
                ax.legend(fontsize=6, ncol=2, loc="lower left")
    fig.suptitle("%s: %s\nreference: %s; double precision; adaptive: atol = rtol x kick amplitude"
                 % (TITLE[p], dsc, ref), fontsize=9)
    footer(fig, meta)
    save(fig, d, "work_precision_" + p)
    sel = (wp["problem"] == p) & ok
    fin = "%s: %d of %d runs completed; errors span %.1e to %.1e; reference floor %.1e." % (
        TITLE[p], int(sel.sum()), int((wp["problem"] == p).sum()), np.nanmin(wp["err_final_rel_l2"][sel]),
        np.nanmax(wp["err_final_rel_l2"][sel]), floor)
    paper = np.where(sel & (wp["paper_setting"] == "yes"))[0]
    if len(paper):
        r = paper[0]
        e0, w0 = wp["err_final_rel_l2"][r], wp["wall_s_median"][r]
        cand = np.array([i for i in np.where(sel & (wp["err_final_rel_l2"] <= e0))[0] if i != r])
        b = cand[np.argmin(wp["wall_s_median"][cand])]
        e100 = np.where(sel & (wp["err_final_rel_l2"] <= e0 / 100))[0]
        c = e100[np.argmin(wp["wall_s_median"][e100])]
        txt = ("%s: the paper's symplectic Euler at dt 0.4 gives relative L2 error %.2e at t_end in %.2e s; "
               "the cheapest other run at least as accurate is %s (%s, error %.2e) at %.2gx that time; "
               "100x smaller error costs %.2gx that time (%s, %s)"
               % (TITLE[p], e0, w0, wp["integrator"][b], setting(b), wp["err_final_rel_l2"][b],
                  wp["wall_s_median"][b] / w0, wp["wall_s_median"][c] / w0, wp["integrator"][c], setting(c)))
        fin += " " + txt
        claims.append({"claim": "paper's integrator at the paper's dt on " + TITLE[p], "paper": "dt 0.4, accuracy not stated",
                       "measured": txt, "against": ref + ", relative L2 of heights at t_end, double"})
    else:
        se = np.where((wp["problem"] == p) & (wp["paper_setting"] == "yes"))[0]
        if len(se):
            fin += " The paper's setting (symplectic Euler dt 0.4) is %s here: %s." % (
                wp["status"][se[0]], wp["message"][se[0]][:120])
    figures.append({"file": "work_precision_%s.png" % p, "finding": fin})

# phase error on (a)
sel = (wp["problem"] == "lattice") & ok
if sel.any():
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, adaptive, xcol, xl in [(axes[0], "no", "dt", "dt"), (axes[1], "yes", "rtol", "rtol")]:
        names = [n for n in dict.fromkeys(wp["integrator"][sel]) if any(sel & (wp["integrator"] == n) &
                                                                           (wp["adaptive"] == adaptive))]
        for k, n in enumerate(names):
            s = sel & (wp["integrator"] == n)
            ax.loglog(wp[xcol][s], np.maximum(wp["phase_error_rel"][s], 1e-16), marker="os^vD<>ph*"[k % 10], ms=3,
                      lw=1, color=plt.get_cmap("tab20")(k % 20), label=n)
        ax.set_xlabel(xl)
        ax.set_ylabel("|time lag| / t_end (best-fit shift vs exact)")
        ax.legend(fontsize=6, ncol=2)
        ax.set_title("fixed-step methods" if adaptive == "no" else "adaptive methods (atol = rtol x A)")
    fig.suptitle("(a) phase error: time shift tau minimising ||z(T) - z_exact(T - tau)||, " + desc("lattice")[0],
                 fontsize=8)
    footer(fig, meta)
    save(fig, d, "phase_error_lattice")
    r = np.where(sel & (wp["integrator"] == "symplectic_euler"))[0]
    f = "(a) phase error of symplectic Euler: " + ", ".join(
        "dt %g: lag %.2e (%.1e of t_end), residual after shift %.1e" % (wp["dt"][i], wp["phase_lag_t"][i],
                                                                        wp["phase_error_rel"][i],
                                                                        wp["residual_after_shift_rel_l2"][i])
        for i in r)
    # orders on (a), fitted as the program's check fits them: completed runs at dt <= 0.2 whose error is over
    # 100x the floor (the nonlinearity), least squares of log err against log dt
    fl = desc("lattice")[2]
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
        o = np.argsort(nl["amplitude"])
        a, e = nl["amplitude"][o], nl["nonlinear_rel_l2_final"][o]
        f += ("; floor of (a): nonlinearity %.3g A^2 relative at A = %g (%.1e), ratio per amplitude decade %.1f"
              % (nl["over_amplitude_squared"][o][0], a[0], e[0], (e[1] / e[0]) ** (1 / np.log10(a[1] / a[0]))))
    figures.append({"file": "phase_error_lattice.png", "finding": f})

# best per error level (markdown)
md = ["| problem | error target (rel L2) | cheapest by wall time | wall [s] | cheapest by RHS evals | RHS evals |",
      "|---|---|---|---|---|---|"]
for p in problems:
    for tgt in [1e-2, 1e-4, 1e-6, 1e-8]:
        cells = []
        for by in ["wall_s_median", "rhs_evals"]:
            i = np.where((best["problem"] == p) & (np.isclose(best["error_target_rel_l2"], tgt)) & (best["by"] == by))[0][0]
            if best["status"][i] == "found":
                st = "dt %g" % best["dt"][i] if np.isfinite(best["dt"][i]) else "rtol %g" % best["rtol"][i]
                cells += ["%s (%s, err %.1e)" % (best["integrator"][i], st, best["err_final_rel_l2"][i]),
                          "%.2e" % best["wall_s_median"][i] if by == "wall_s_median" else "%d" % best["rhs_evals"][i]]
            else:
                cells += [best["status"][i].replace("_", " "), ""]
        md.append("| %s | %g | %s |" % (p, tgt, " | ".join(cells)))
with open(os.path.join(d, "best_per_error_level.md"), "w") as f:
    f.write("\n".join(md) + "\n")
for p in problems:
    i = np.where((best["problem"] == p) & (best["by"] == "wall_s_median") & (best["status"] == "found"))[0]
    claims.append({"claim": "cheapest method by wall time per error level on " + TITLE[p], "paper": "-",
                   "against": desc(p)[1] + ", relative L2 of heights at t_end, median wall time, double",
                   "measured": "; ".join("%g: %s" % (best["error_target_rel_l2"][k], best["integrator"][k]) for k in i)})

for p in problems:
    i = np.where((best["problem"] == p) & (best["by"] == "rhs_evals") & (best["status"] == "found"))[0]
    claims.append({"claim": "cheapest method by RHS evaluations per error level on " + TITLE[p], "paper": "-",
                   "against": desc(p)[1] + ", relative L2 of heights at t_end, RHS evaluations, double",
                   "measured": "; ".join("%g: %s (%d)" % (best["error_target_rel_l2"][k], best["integrator"][k],
                                                          best["rhs_evals"][k]) for k in i)})

# timing spread
three = ok & (wp["reps"] >= 3)
spread = (wp["wall_s_max"][three] - wp["wall_s_min"][three]) / wp["wall_s_min"][three]
if three.any():
    claims.append({"claim": "timing repeatability (runs with 3 repetitions)", "paper": "-",
                   "against": "the same run's repetitions, this machine",
                   "measured": "(max - min) / min: median %.1f%%, 90th percentile %.1f%% over %d runs"
                   % (100 * np.median(spread), 100 * np.percentile(spread, 90), int(three.sum()))})
with open(os.path.join(d, "report.json"), "w") as f:
    json.dump({"title": "Work-precision: error against wall time and RHS evaluations, every integrator",
               "figures": figures, "claims": claims}, f, indent=1)
