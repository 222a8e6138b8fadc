"""propagation plots: front radius against time with the fitted lines (isotropy,
amplitude, 1/l), front speed against amplitude (log-log, s = 1), speed against
pre-tension beside the linear theory, height snapshots; report.json with
findings computed from summary.csv / fronts.csv / amplitude_law.csv."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import csv_rows, footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta, S, F, LAW = open_result("summary.csv", "fronts.csv", "amplitude_law.csv")
setup = meta["setup"]
N = len(S["case"])
rows = csv_rows(S)
by = {r["case"]: r for r in rows}
SUB = "symplectic Euler, dt = 0.4, double unless noted, %dx%d fixed edges, m 4, c 7, h 1; front = outermost node " \
      "above %g x max|z|" % (setup["grid"], setup["grid"], setup["threshold_of_max"])


def ok(r):
    return r["status"] == "completed" and np.isfinite(r["speed_axis"])


def front(case):
    m = F["case"] == case
    return F["t"][m], F["r_axis"][m], F["r_diag"][m]


def label(r):
    return "s=%g, A=%g, gamma=%g, diag %s, 1/l %s/%s, %s" % (r["s"], r["amplitude"], r["gamma"], r["diagonals"],
                                                          r["inv_sqrt"], r["stretch"], r["precision"])


def draw_fronts(ax, r, colour, rays=("axis", "diag")):
    t, ra, rd = front(r["case"])
    for ray, rr, ls in (("axis", ra, "-"), ("diag", rd, "--")):
        if ray not in rays:
            continue
        m = np.isfinite(rr)
        ax.plot(t[m], rr[m], ls, color=colour, lw=1.2,
                label="%s %s" % (r["case"], ray) + ("" if ok(r) else " (%s)" % r["status"]))
        sp, ic = r["speed_" + ray], r["intercept_" + ray]
        if ok(r) and np.isfinite(sp):
            tt = np.array([t[m].min(), t[m].max()])
            ax.plot(tt, ic + sp * tt, ":", color="k", lw=0.8)
        elif m.any():
            ax.plot(t[m][-1], rr[m][-1], "x", color=colour, ms=8)
    ax.axhspan(setup["r_fit_lo"], setup["r_stop"], color="0.92", zorder=0)
    ax.set_xlabel("t")
    ax.set_ylabel("front radius (h)")


# 1. isotropy ------------------------------------------------------------------
iso = [r for r in rows if r["group"] == "isotropy"]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
for ax, s in zip(axes, (1.0, 0.9)):
    for r, col in zip([r for r in iso if r["s"] == s], ("C0", "C3")):
        draw_fronts(ax, r, col)
    ax.set_title("s = %g (%s)" % (s, "A = 1, no linear stiffness" if s == 1 else "A = 1e-3, linear regime"))
    ax.legend(fontsize=7)
fig.suptitle("Front radius along the axis (solid) and diagonal (dashed), diagonals on/off; dotted: least-squares "
             "fits over the grey band\n" + SUB, fontsize=8)
footer(fig, meta)
save(fig, d, "fronts_isotropy")

# 2. amplitude: fronts and log-log speed ---------------------------------------
amp = [r for r in rows if r["group"] == "amplitude"]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
cmap = plt.get_cmap("viridis")
amps = sorted(set(r["amplitude"] for r in amp))
for r in amp:
    if r["gamma"] == 0:
        draw_fronts(axes[0], r, cmap(amps.index(r["amplitude"]) / max(1, len(amps) - 1)), rays=("axis",))
axes[0].set_title("s = 1, gamma = 0: axis front for kick amplitudes %s" % ", ".join("%g" % a for a in amps))
axes[0].legend(fontsize=6)
ax = axes[1]
law = {}
for k in range(len(LAW["gamma"])):
    law[LAW["gamma"][k]] = (LAW["exponent_p"][k], LAW["exponent_se"][k], LAW["prefactor"][k])
for g, mk, col in ((0.05, "o", "C0"), (0.0, "s", "C3")):
    rs = [r for r in amp if r["gamma"] == g]
    good = [r for r in rs if ok(r)]
    bad = [r for r in rs if not ok(r)]
    p, pse, pre = law.get(g, (np.nan, np.nan, np.nan))
    ax.loglog([r["amplitude"] for r in good], [r["speed_axis"] for r in good], mk, color=col,
              label="axis, gamma = %g: fit p = %.3f +- %.3f" % (g, p, pse))
    ax.loglog([r["amplitude"] for r in good], [r["speed_diag"] for r in good], mk, mfc="none", color=col,
              label="diagonal, gamma = %g" % g)
    if bad:
        ax.loglog([r["amplitude"] for r in bad], [min(r2["speed_axis"] for r2 in good) / 2] * len(bad), "x",
                  color=col, ms=9, label="not resolved / unstable")
    if np.isfinite(p):
        aa = np.array([min(amps), max(amps)])
        ax.loglog(aa, pre * aa ** p, "-", color=col, lw=0.8)
a0 = np.array([min(amps), max(amps)])
ref = [r for r in amp if r["gamma"] == 0 and r["amplitude"] == min(amps) and ok(r)]
if ref:
    ax.loglog(a0, ref[0]["speed_axis"] * (a0 / a0[0]) ** 0.5, "k:", lw=0.8, label="slope 1/2 (cubic-limit scaling)")
ax.set_xlabel("kick amplitude A (peak velocity)")
ax.set_ylabel("front speed (h per time unit)")
ax.set_title("s = 1: front speed depends on the amplitude")
ax.legend(fontsize=7)
fig.suptitle("The paper's model (s = 1) has no linear vertical stiffness: speed ~ A^p\n" + SUB, fontsize=8)
footer(fig, meta)
save(fig, d, "speed_vs_amplitude")

# 3. pre-tension ------------------------------------------------------------------
pt = sorted([r for r in rows if r["group"] == "pretension"], key=lambda r: r["s"])
fig, axes = plt.subplots(2, 1, figsize=(6.5, 5.5), sharex=True, constrained_layout=True,
                         gridspec_kw={"height_ratios": [2, 1]})
one_m_s = np.array([1 - r["s"] for r in pt])
xx = np.linspace(0, max(one_m_s) * 1.05, 200)
axes[0].plot(xx, np.sqrt(3 * 7.0 * xx / 4.0), "k-", lw=1, label="c0 = h sqrt(3 c (1-s) / m) = max group speed")
g = [r for r in pt if ok(r)]
b = [r for r in pt if not ok(r)]
axes[0].plot([1 - r["s"] for r in g], [r["speed_axis"] for r in g], "o", color="C0", label="measured, axis")
axes[0].plot([1 - r["s"] for r in g], [r["speed_diag"] for r in g], "s", mfc="none", color="C3",
             label="measured, diagonal")
axes[0].plot([1 - r["s"] for r in g], [r["vg_band_axis_theory"] for r in g], "^", color="0.5", ms=4,
             label="group speed at k sigma = 2 (axis)")
if b:
    axes[0].plot([1 - r["s"] for r in b], [0] * len(b), "x", color="C1", ms=9, label="failed")
axes[0].set_ylabel("front speed (h / time)")
axes[0].legend(fontsize=7)
axes[0].set_title("Pre-tensioned lattice (s < 1), A = 1e-3: front speed beside the linear theory")
axes[1].plot([1 - r["s"] for r in g], [r["speed_axis"] / r["c0_theory"] for r in g], "o-", color="C0", label="axis")
axes[1].plot([1 - r["s"] for r in g], [r["speed_diag"] / r["c0_theory"] for r in g], "s--", mfc="none", color="C3",
             label="diagonal")
axes[1].axhline(1, color="k", lw=0.8)
axes[1].set_xlabel("pre-tension 1 - s")
axes[1].set_ylabel("measured / c0")
axes[1].legend(fontsize=7)
fig.suptitle(SUB, fontsize=7)
footer(fig, meta)
save(fig, d, "speed_vs_pretension")

# 3b. pre-tension: simulated front beside the exact linear lattice's front ----------------
FX = read_csv(os.path.join(d, "fronts_exact.csv"))
fig, axes = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True, constrained_layout=True,
                         gridspec_kw={"height_ratios": [2, 1]})
diffs = []
for k, r in enumerate(pt):
    col = "C%d" % (k % 10)
    t, ra, _ = front(r["case"])
    m = FX["case"] == r["case"] if FX else np.zeros(0, bool)
    if not ok(r) or not m.any():
        if len(t):
            axes[0].plot(t[-1:], ra[-1:], "x", color=col, ms=8, label="%s (%s)" % (r["case"], r["status"]))
        continue
    te, re_ = FX["t"][m], FX["r_axis"][m]
    g1 = np.isfinite(ra)
    axes[0].plot(t[g1], ra[g1], "-", color=col, lw=1.3, label="s = %g simulation" % r["s"])
    g2 = np.isfinite(re_)
    axes[0].plot(te[g2], re_[g2], "--", color="k", lw=0.7)
    both = np.isfinite(ra) & np.isfinite(re_) & (re_ >= setup["r_fit_lo"])
    axes[1].plot(t[both], ra[both] - re_[both], "-", color=col, lw=1)
    diffs.append((r["s"], r["speed_axis_rel_diff_exact"], r["rms_front_diff_axis_exact"], r["se_group_speed_shift"]))
axes[0].plot([], [], "--", color="k", lw=0.7, label="exact linear lattice (LinearReference lattice)")
axes[0].axhspan(setup["r_fit_lo"], setup["r_stop"], color="0.92", zorder=0)
axes[0].set_ylabel("axis front radius (h)")
axes[0].legend(fontsize=6, ncol=2)
axes[0].set_title("Pre-tensioned lattice, A = 1e-3, gamma = 0.05: simulated front vs exact linear solution, "
                  "same front definition", fontsize=8)
axes[1].axhline(0, color="k", lw=0.6)
axes[1].set_xlabel("t")
axes[1].set_ylabel("r_sim - r_exact (h)")
fig.suptitle(SUB, fontsize=7)
footer(fig, meta)
save(fig, d, "fronts_vs_exact")

# 4. exact against fast 1/l ----------------------------------------------------------
inv = [r for r in rows if r["group"] == "inv_sqrt"]
fig, ax = plt.subplots(figsize=(7.5, 3.8), constrained_layout=True)
for r, col in zip(inv, ("C0", "C3", "C2", "C4", "C1", "C5")):
    draw_fronts(ax, r, col, rays=("axis",))
fp = by.get("fast_paper_double")
if fp is not None and ok(fp):
    t, _, _ = front("fast_paper_double")
    ax.plot(t, fp["intercept_axis"] + fp["c0_theory"] * (t - t[0]) + fp["speed_axis"] * t[0], "k-", lw=0.6, alpha=0.5,
            label="slope = theory c0 of the hidden pre-tension (%.4f)" % fp["c0_theory"])
ax.set_title("s = 1, A = 1e-3, gamma = 0 (one row 0.05): exact 1/l vs the fast 1/l (bit trick + 1 Newton), stretch stable or paper c (1 - L/l)", fontsize=8)
ax.legend(fontsize=7)
footer(fig, meta)
save(fig, d, "fronts_inv_sqrt")

# 5. snapshots -------------------------------------------------------------------------
snaps = read_csv(os.path.join(d, "snapshots.csv"))
scases = [c for c in dict.fromkeys(snaps["case"])] if snaps else []
if scases:
    fig, axes = plt.subplots(len(scases), 4, figsize=(9, 2.3 * len(scases)), constrained_layout=True, squeeze=False)
    for i, c in enumerate(scases):
        H = np.load(os.path.join(d, "snapshots_%s.npy" % c))
        ts = snaps["t"][snaps["case"] == c]
        lim = np.max(np.abs(H)) or 1.0
        for k in range(H.shape[0]):
            ax = axes[i][k]
            im = ax.imshow(H[k], origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
            ax.set_title("%s, t = %g" % (c, ts[k]), fontsize=7)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.grid(False)
        fig.colorbar(im, ax=axes[i].tolist(), shrink=0.8, label="z")
    fig.suptitle("Height snapshots (%s)" % "; ".join("%s: %s" % (c, label(by[c])) for c in scases), fontsize=6)
    footer(fig, meta)
    save(fig, d, "snapshots")
# 6. front measures: threshold sensitivity and the crest; s = 1 collapse -----------------------
MEAS = read_csv(os.path.join(d, "front_measures.csv"))
meas_rows = csv_rows(MEAS) if MEAS else []


def measure_name(r):
    return "crest" if r["measure"] == "crest" else "%g%%" % (100 * r["threshold_of_max"])


fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
ax = axes[0]
thr_sorted = sorted(set(r["threshold_of_max"] for r in meas_rows if r["measure"] != "crest"))
names = ["%g%%" % (100 * t) for t in thr_sorted] + (["crest"] if any(r["measure"] == "crest" for r in meas_rows) else [])
xpos = {n: k for k, n in enumerate(names)}
for k, r0 in enumerate(pt):
    rs = [r for r in meas_rows if r["case"] == r0["case"] and np.isfinite(r["speed_over_c0"])]
    ax.plot([xpos[measure_name(r)] for r in rs], [r["speed_over_c0"] for r in rs], "o-", color="C%d" % (k % 10),
            ms=4, lw=1, label="s = %g" % r0["s"])
ax.axhline(1, color="k", lw=0.8)
ax.set_xticks(range(len(names)))
ax.set_xticklabels(names)
ax.set_xlabel("front measure: threshold (fraction of max|z|), or the crest (peak |z|)")
ax.set_ylabel("axis speed / c0 (c0 = max group speed)")
ax.set_title("s < 1, A = 1e-3: speed of each front measure over the same fit band", fontsize=8)
ax.legend(fontsize=7, ncol=2)
# s = 1, undamped: r against t sqrt(A) (the cubic-limit similarity: u(t; A) = sqrt(A) U(t sqrt(A)))
ax = axes[1]
collapse = []
und_rows = sorted([r for r in amp if r["gamma"] == 0 and ok(r)], key=lambda r: r["amplitude"])
if und_rows:
    tb, rb, _ = front(und_rows[0]["case"])
    mb = np.isfinite(rb)
    taub, rbb = tb[mb] * np.sqrt(und_rows[0]["amplitude"]), rb[mb]
for k, r in enumerate(und_rows):
    t, ra, _ = front(r["case"])
    m = np.isfinite(ra)
    tau = t[m] * np.sqrt(r["amplitude"])
    ax.plot(tau, ra[m], "-", color=cmap(k / max(1, len(und_rows) - 1)), lw=1.2, label="A = %g" % r["amplitude"])
    # rms distance to the smallest kick's curve over the shared tau range, radii in the fit band
    lo, hi = max(tau.min(), taub.min()), min(tau.max(), taub.max())
    sel = (tau >= lo) & (tau <= hi) & (ra[m] >= setup["r_fit_lo"])
    if k > 0 and sel.sum() >= 3:
        diff = ra[m][sel] - np.interp(tau[sel], taub, rbb)
        collapse.append((r["amplitude"], float(np.sqrt(np.mean(diff ** 2)))))
ax.axhspan(setup["r_fit_lo"], setup["r_stop"], color="0.92", zorder=0)
ax.set_xlabel("t sqrt(A)  (time x sqrt of kick amplitude)")
ax.set_ylabel("axis front radius (h)")
ax.set_title("s = 1, gamma = 0: fronts against t sqrt(A) (the cubic-limit similarity)", fontsize=8)
ax.legend(fontsize=7)
fig.suptitle("Front measures and the s = 1 similarity\n" + SUB, fontsize=7)
footer(fig, meta)
save(fig, d, "front_measures")

print("propagation plots written")

# ---- findings -----------------------------------------------------------------------------
def rr(c, k):
    return by[c][k] if c in by else float("nan")


def aniso(c):
    return rr(c, "speed_diag") / rr(c, "speed_axis") - 1


ratios = np.array([r["speed_axis"] / r["c0_theory"] for r in g]) if g else np.array([np.nan])
d_ratios = np.array([abs(r["speed_diag"] / r["speed_axis"] - 1) for r in g]) if g else np.array([np.nan])
p0, pse0, _ = law.get(0.0, (np.nan, np.nan, np.nan))
p5, pse5, _ = law.get(0.05, (np.nan, np.nan, np.nan))
und = sorted([r for r in amp if r["gamma"] == 0 and ok(r)], key=lambda r: r["amplitude"])
p_small = (np.log(und[1]["speed_axis"] / und[0]["speed_axis"]) / np.log(und[1]["amplitude"] / und[0]["amplitude"])
           if len(und) >= 2 else np.nan)
# the amplitude law in windows: local exponents between neighbouring kicks and a
# fit over the small kicks alone (A <= 0.5), where the cubic limit should hold
local_p = [(np.sqrt(a["amplitude"] * b["amplitude"]),
            np.log(b["speed_axis"] / a["speed_axis"]) / np.log(b["amplitude"] / a["amplitude"]))
           for a, b in zip(und, und[1:])]
small = [r for r in und if r["amplitude"] <= 0.5]
if len(small) >= 2:
    ps, _ = np.polyfit(np.log([r["amplitude"] for r in small]), np.log([r["speed_axis"] for r in small]), 1)
else:
    ps = np.nan
damped = sorted([r for r in amp if r["gamma"] > 0], key=lambda r: r["amplitude"])
pt_meas = [r for r in meas_rows if r["group"] == "pretension" and np.isfinite(r["speed_over_c0"])]


def meas_range(name):
    v = [r["speed_over_c0"] for r in pt_meas if measure_name(r) == name]
    return (min(v), max(v)) if v else (np.nan, np.nan)


# the lowest height each case reaches over its samples (every sample_dt), relative to its largest |height|
low = {}
for c in dict.fromkeys(F["case"]):
    m = F["case"] == c
    if "min_height" in F and m.any():
        low[c] = (float(np.nanmin(F["min_height"][m])), float(np.nanmax(F["max_abs_height"][m])))


def low_txt(c):
    return "%.2g (%.2g of its peak)" % (low[c][0], low[c][0] / low[c][1]) if c in low else "n/a"


seq_th = 1 - (7.0 * (1 - rr("fast_paper_double", "s_eff_side")) + 2 * 7.0 * (1 - rr("fast_paper_double", "s_eff_diag"))) / (3 * 7.0)
checks = meta.get("checks", [])
report = {
    "title": "propagation: front speed, isotropy, amplitude dependence and hidden pre-tension",
    "figures": [
        {"file": "fronts_isotropy.png",
         "finding": "s = 0.9 (linear): diagonal and axis front speeds differ by %.1f%% with diagonals on, %.1f%% "
                    "without (long waves isotropic either way); s = 1, A = 1: diagonal %+.1f%% on, %+.1f%% off "
                    "(the nonlinear front is anisotropic)." % (100 * aniso("s0.9_diag_on"), 100 * aniso("s0.9_diag_off"),
                                                             100 * aniso("s1_a1_diag_on"), 100 * aniso("s1_a1_diag_off"))},
        {"file": "speed_vs_amplitude.png",
         "finding": "s = 1: front speed ~ A^p with p = %.3f +- %.3f undamped (local p = %.3f at the smallest "
                    "amplitudes; cubic-limit scaling predicts 1/2) and p = %.3f +- %.3f with Table 1 damping; "
                    "speed %.3f h/t at A = %g against %.3f at A = %g (undamped)."
                    % (p0, pse0, p_small, p5, pse5, und[0]["speed_axis"] if und else np.nan,
                       und[0]["amplitude"] if und else np.nan, und[-1]["speed_axis"] if und else np.nan,
                       und[-1]["amplitude"] if und else np.nan)
                    + " Over the small kicks alone (A <= 0.5) p = %.3f; local exponents between neighbouring kicks: %s "
                      "(the law bends towards 1/2 as A falls: the large kicks leave the cubic limit). With damping "
                      "the front decelerates and its radius tends to a limit, so the damped p is a property of the "
                      "fit window (t <= %g), not a law." % (ps, ", ".join("%.3f at A ~ %.2g" % (q, a) for a, q in local_p),
                                                              damped[0]["t_stop"] if damped else np.nan)},
        {"file": "front_measures.png",
         "finding": "s < 1, A = 1e-3, speed / c0 of each front measure over the same fit band: %s; the crest (peak "
                    "|z| on the axis) %.3f..%.3f. The lower the threshold the further ahead of the packet the "
                    "front sits. s = 1 undamped, r against t sqrt(A): rms distance to the A = %g curve %s."
                    % ("; ".join("%s %.3f..%.3f" % ((n,) + meas_range(n)) for n in names if n != "crest"),
                       meas_range("crest")[0], meas_range("crest")[1], und[0]["amplitude"] if und else np.nan,
                       ", ".join("%.2f h at A = %g" % (q, a) for a, q in collapse))},
        {"file": "speed_vs_pretension.png",
         "finding": "s < 1, A = 1e-3: measured front speed / c0 = %.3f..%.3f over s = %g..%g (the 10%%-threshold "
                    "front runs ~1%% ahead of c0 = max group speed as the leading edge widens); diagonal within "
                    "%.1f%% of axis." % (np.min(ratios), np.max(ratios), min(r["s"] for r in g), max(r["s"] for r in g),
                                         100 * np.max(d_ratios))},
        {"file": "fronts_vs_exact.png",
         "finding": ("s < 1, A = 1e-3: the simulated axis front speed differs from the exact linear lattice's "
                     "(same front definition, same fit) by %+.2f%%..%+.2f%% over s = %g..%g; rms front-radius "
                     "difference %.3f..%.3f h; symplectic Euler's group-speed shift at k sigma = 2 is %.2f..%.2f%%."
                     % (100 * min(x[1] for x in diffs), 100 * max(x[1] for x in diffs), min(x[0] for x in diffs),
                        max(x[0] for x in diffs), min(x[2] for x in diffs), max(x[2] for x in diffs),
                        100 * min(x[3] for x in diffs), 100 * max(x[3] for x in diffs))) if diffs else
                    "no pre-tensioned case resolved"},
        {"file": "fronts_inv_sqrt.png",
         "finding": "s = 1, A = 1e-3, undamped: with exact 1/l the front stays at r = %.1f h by t = %g (no linear "
                    "stiffness); the fast 1/l with the paper's stretch makes s_eff = %.5f (sides), %.5f (diagonals): "
                    "front speed %.4f h/t against hidden-pre-tension theory c0 = %.4f, implying s = %.5f "
                    "(theory %.5f). Fast 1/l with the stable stretch: r = %.1f h, no hidden pre-tension."
                    % (rr("exact_stable", "final_r_axis"), rr("exact_stable", "t_stop"), rr("fast_paper_double", "s_eff_side"),
                       rr("fast_paper_double", "s_eff_diag"), rr("fast_paper_double", "speed_axis"),
                       rr("fast_paper_double", "c0_theory"), rr("fast_paper_double", "s_equivalent_measured"), seq_th,
                       rr("fast_stable_double", "final_r_axis"))},
        {"file": "snapshots.png",
         "finding": "Snapshots: s = 1 lifts a plateau with a steep rim; s = 0.9 and the fast-1/l s = 1 lattice radiate "
                    "a ring. Lowest height over all samples: s = 1 (A = 1) %s, s = 0.9 %s, fast 1/l %s. A positive "
                    "velocity kick on a 2-D linear wave equation stays non-negative (its Riemann function is "
                    "positive), so the absence of a trough is no evidence about the vertical stiffness; the "
                    "amplitude dependence of the speed is." % (low_txt("s1_a1_diag_on"), low_txt("s0.9_diag_on"),
                                                             low_txt("fast_paper_double"))},
    ],
    "claims": [
        {"claim": "A point disturbance makes circular waves",
         "paper": "circular waves (Figs. 4, 6)",
         "measured": "s = 1 (paper): a plateau rim whose speed depends on the kick, ~A^%.2f undamped over A <= 0.5 "
                     "(%.2f over all kicks); with gamma = 0.05 a decelerating front; diagonal %+.0f%% vs axis at "
                     "A = 1" % (ps, p0, 100 * aniso("s1_a1_diag_on")),
         "against": "front fits, %dx%d, symplectic Euler dt = 0.4, double" % (setup["grid"], setup["grid"])},
        {"claim": "Approximate 1/sqrt (Newton-Raphson) is a safe 2x speed-up",
         "paper": "used for speed, effect on the physics not discussed",
         "measured": "with the paper's f = c (1 - L/l) r it adds hidden pre-tension s_eff = %.5f: waves at "
                     "%.4f h/t at A = 1e-3 where exact 1/l has none (front stays at %.1f h)"
                     % (rr("fast_paper_double", "s_equivalent_measured"), rr("fast_paper_double", "speed_axis"),
                        rr("exact_stable", "final_r_axis")),
         "against": "linear lattice theory c0 = %.4f for the s_eff of the fast 1/l" % rr("fast_paper_double", "c0_theory")},
    ],
    "checks": checks,
}
write_report(d, report)
