"""superposition plots: linearity residual against time (rescaled time for
s = 1), against amplitude (log-log, with the A^2 fit for s = 0.9), and the
A+B field beside its residual field; report.json with computed findings."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import csv_rows, footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta, S, R, SL = open_result("summary.csv", "residual_series.csv", "slopes.csv")
setup = meta["setup"]
rows = csv_rows(S)
cases = list(dict.fromkeys(S["case"]))
desc = {r["case"]: r["description"] for r in rows}
SUB = ("symplectic Euler, dt = 0.4, double, %dx%d, m 4, c 7, h 1, kicks sigma %g at centre +- %g h; residual = "
       "||z_AB - z_A - z_B|| / ||z_A + z_B|| over all heights" % (setup["grid"], setup["grid"], setup["sigma"],
                                                                  setup["half_separation"]))

# 1. residual against time --------------------------------------------------------
fig, axes = plt.subplots(2, 3, figsize=(12, 6.2), constrained_layout=True)
for j, c in enumerate(cases):
    for i, g in enumerate((0.0, 0.05)):
        ax = axes[i][j]
        amps = sorted(set(r["amplitude"] for r in rows if r["case"] == c))
        cmap = plt.get_cmap("viridis")
        s1 = c != "full_s0.9"
        for q, amp in enumerate(amps):
            m = (R["case"] == c) & (R["gamma"] == g) & (R["amplitude"] == amp)
            x = R["tau"][m] if s1 else R["t"][m]
            ax.semilogy(x, R["residual"][m], color=cmap(q / max(1, len(amps) - 1)), lw=1, label="A = %g" % amp)
            bad = [r for r in rows if r["case"] == c and r["gamma"] == g and r["amplitude"] == amp
                   and r["status"] != "completed"]
            if bad and m.any():
                ax.semilogy(x[-1], R["residual"][m][-1], "x", color="k", ms=8)
        ax.set_xlabel("rescaled time tau = t sqrt(A)" if s1 else "t")
        ax.set_ylabel("residual")
        ax.set_ylim(1e-10, 2)  # the first samples (rings apart) sit at round-off level
        ax.set_title("%s, gamma = %g" % (desc[c], g), fontsize=8)
        ax.legend(fontsize=6, ncol=2)
fig.suptitle("Linearity residual against time\n" + SUB, fontsize=8)
footer(fig, meta)
save(fig, d, "residual_vs_time")

# 2. residual against amplitude -----------------------------------------------------
fig, ax = plt.subplots(figsize=(7, 4.4), constrained_layout=True)
styles = {"full_s1": ("o", "C0"), "all_vertical_s1": ("s", "C3"), "full_s0.9": ("^", "C2")}
for c in cases:
    for g, fill in ((0.0, True), (0.05, False)):
        rs = sorted([r for r in rows if r["case"] == c and r["gamma"] == g], key=lambda r: r["amplitude"])
        good = [r for r in rs if r["status"] == "completed"]
        bad = [r for r in rs if r["status"] != "completed"]
        mk, col = styles.get(c, ("o", "k"))
        ax.loglog([r["amplitude"] for r in good], [r["residual_end"] for r in good], mk + "-", color=col,
                  mfc=col if fill else "none", lw=0.8, label="%s, gamma = %g" % (desc[c], g))
        if bad:
            ax.loglog([r["amplitude"] for r in bad], [1e-9] * len(bad), "x", color=col, ms=9, label="failed/unstable")
for k in range(len(SL["case"])):
    if SL["gamma"][k] == 0:
        rs = sorted([r for r in rows if r["case"] == SL["case"][k] and r["gamma"] == 0 and r["status"] == "completed"],
                    key=lambda r: r["amplitude"])
        a0 = np.array([rs[0]["amplitude"], 0.1])
        ax.loglog(a0, rs[0]["residual_end"] * (a0 / a0[0]) ** SL["slope"][k], "k:", lw=0.8,
                  label="fit over A <= 0.1: slope %.4f" % SL["slope"][k])
ax.set_xlabel("kick amplitude A")
ax.set_ylabel("residual at the end (s = 1: tau = %g; s = 0.9: t = %g)" % (setup["tau_end"], setup["t_end_linear"]))
ax.set_title("Superposition residual against amplitude", fontsize=9)
ax.legend(fontsize=6)
fig.suptitle(SUB, fontsize=7)
footer(fig, meta)
save(fig, d, "residual_vs_amplitude")

# 3. fields --------------------------------------------------------------------------------
sm = read_csv(os.path.join(d, "snapshots.csv"))
sc = [c for c in cases if os.path.exists(os.path.join(d, "snapshots_%s.npy" % c))]
if sc:
    fig, axes = plt.subplots(2 * len(sc), 4, figsize=(9, 4.2 * len(sc)), constrained_layout=True, squeeze=False)
    for i, c in enumerate(sc):
        H = np.load(os.path.join(d, "snapshots_%s.npy" % c))
        ts = sm["t"][sm["case"] == c]
        amp = sorted(set(r["amplitude"] for r in rows if r["case"] == c))
        amp = amp[len(amp) // 2]
        for f in range(H.shape[0]):
            for p in range(2):
                ax = axes[2 * i + p][f]
                lim = np.max(np.abs(H[:, p])) or 1.0
                im = ax.imshow(H[f, p], origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
                ax.set_title("%s %s, A=%g, t=%g" % (c, "z_AB" if p == 0 else "resid.", amp, ts[f]), fontsize=6)
                ax.set_xticks([])
                ax.set_yticks([])
                ax.grid(False)
                if f == H.shape[0] - 1:
                    fig.colorbar(im, ax=axes[2 * i + p].tolist(), shrink=0.8,
                                 label="z_AB (h)" if p == 0 else "z_AB - z_A - z_B (h)")
    fig.suptitle("Crossing rings (gamma = 0) and where superposition fails (colour scale per row pair: residual "
                 "shown at its own scale)", fontsize=8)
    footer(fig, meta)
    save(fig, d, "fields")
# 4. the three residuals at equal travel -----------------------------------------------------
# ring A's front (10 % of its max |z|) has travelled setup["travel"] h from its source: every model
# and amplitude compared with its rings at the same place, not at the same (rescaled) time
meas = (("residual_travel", "heights, whole grid"), ("residual_overlap_travel", "heights, overlap window"),
        ("residual_velocity_travel", "vertical velocity, whole grid"))
fig, axes = plt.subplots(1, 3, figsize=(12, 3.9), constrained_layout=True, sharey=True)
for ax, (col_name, title) in zip(axes, meas):
    for c in cases:
        for g, fill in ((0.0, True), (0.05, False)):
            rs = sorted([r for r in rows if r["case"] == c and r["gamma"] == g], key=lambda r: r["amplitude"])
            good = [r for r in rs if r["status"] == "completed" and np.isfinite(r[col_name])]
            mk, col = styles.get(c, ("o", "k"))
            ax.loglog([r["amplitude"] for r in good], [r[col_name] for r in good], mk + "-", color=col,
                      mfc=col if fill else "none", lw=0.8, label="%s, gamma = %g" % (desc[c], g))
    ax.set_xlabel("kick amplitude A")
    ax.set_title(title, fontsize=8)
axes[0].set_ylabel("residual when ring A has travelled %g h" % setup["travel"])
fig.legend(*axes[0].get_legend_handles_labels(), fontsize=6, ncol=3, loc="upper center", bbox_to_anchor=(0.5, 0.0))
fig.suptitle("Superposition residual at equal travel (s = 0.9 is the linear baseline; missing points: the damped "
             "ring never travels that far)\n" + SUB.split("; residual =")[0], fontsize=8)
footer(fig, meta)
save(fig, d, "residual_measures")
print("superposition plots written")


# ---- findings -------------------------------------------------------------------------------
def ends(c, g):
    rs = sorted([r for r in rows if r["case"] == c and r["gamma"] == g and r["status"] == "completed"],
                key=lambda r: r["amplitude"])
    return rs


slope = {SL["gamma"][k]: (SL["slope"][k], SL["slope_se"][k]) for k in range(len(SL["case"]))}
fa, fb, fc = ends("full_s1", 0.0), ends("all_vertical_s1", 0.0), ends("full_s0.9", 0.0)
fad, fbd = ends("full_s1", 0.05), ends("all_vertical_s1", 0.05)
def trav(rs, k):
    v = [r[k] for r in rs if np.isfinite(r[k])]
    return "%.3f..%.3f" % (min(v), max(v)) if v else "n/a"


def trav_g(rs, k):
    v = [r[k] for r in rs if np.isfinite(r[k])]
    return "%.2g..%.2g" % (min(v), max(v)) if v else "n/a"


unreached = [r for r in rows if r["status"] == "completed" and not np.isfinite(r["residual_travel"])]
rng = lambda rs: "%.3f..%.3f" % (min(r["residual_end"] for r in rs), max(r["residual_end"] for r in rs))  # noqa: E731
report = {
    "title": "superposition: do crossing waves pass through each other?",
    "figures": [
        {"file": "residual_vs_amplitude.png",
         "finding": "s = 0.9: residual ~ A^%.4f +- %.4f over A <= 0.1 (cubic term, theory 2), %.2g at A = %g; "
                    "s = 1 undamped: residual %s (full) and %s (all vertical-only) over A = %g..%g at the same "
                    "rescaled time: it does not vanish as A falls."
                    % (slope[0.0][0], slope[0.0][1], fc[0]["residual_end"], fc[0]["amplitude"], rng(fa), rng(fb),
                       fa[0]["amplitude"], fa[-1]["amplitude"])},
        {"file": "residual_vs_time.png",
         "finding": "s = 1 undamped: residual curves against tau = t sqrt(A) collapse (scale invariance of the cubic "
                    "forces); with gamma = 0.05 the small kicks are damped out before they interact (damping rate "
                    "per tau grows as 1/sqrt(A)), residual at A = %g falls to %.3f (full), %.3f (vertical-only)."
                    % (fad[0]["amplitude"], fad[0]["residual_end"], fbd[0]["residual_end"])},
        {"file": "residual_measures.png",
         "finding": "At equal travel (ring A's front %g h from its source), undamped, over A = %g..%g: full s = 1 "
                    "heights %s whole grid, %s in the overlap window, vertical velocity %s; all vertical-only "
                    "%s, %s, %s; the linear baseline s = 0.9 %s, %s, %s (A = %g..%g). Superposition fails in the "
                    "velocities at least as much as in the heights; %d damped runs never travel that far."
                    % (setup["travel"], fa[0]["amplitude"], fa[-1]["amplitude"], trav(fa, "residual_travel"),
                       trav(fa, "residual_overlap_travel"), trav(fa, "residual_velocity_travel"),
                       trav(fb, "residual_travel"), trav(fb, "residual_overlap_travel"),
                       trav(fb, "residual_velocity_travel"), trav_g(fc, "residual_travel"),
                       trav_g(fc, "residual_overlap_travel"), trav_g(fc, "residual_velocity_travel"),
                       fc[0]["amplitude"], fc[-1]["amplitude"], len(unreached))},
        {"file": "fields.png",
         "finding": "The residual field sits where the rings overlap and behind them; for s = 0.9 it is %.1e of the "
                    "field at A = %g." % (fc[len(fc) // 2]["residual_end"], fc[len(fc) // 2]["amplitude"])},
    ],
    "claims": [
        {"claim": "Vertical-only on all nodes strongly emphasises waves passing through each other (Fig. 6)",
         "paper": "waves pass through each other",
         "measured": "with the rings at the same place (ring A %g h from its source), linearity residual %s at "
                     "A = %g..%g (undamped), against %s for the full s = 1 model: the rings cross, but they do not "
                     "superpose; only the pre-tensioned s = 0.9 lattice does (%.1e at A = %g)"
                     % (setup["travel"], trav(fb, "residual_travel"), fb[0]["amplitude"], fb[-1]["amplitude"],
                        trav(fa, "residual_travel"), fc[0]["residual_travel"], fc[0]["amplitude"]),
         "against": "runs A, B and A+B, ||z_AB - z_A - z_B|| / ||z_A + z_B||, symplectic Euler dt = 0.4"},
    ],
    "checks": meta.get("checks", []),
}
write_report(d, report)
