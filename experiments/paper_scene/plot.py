"""paper_scene plots: height maps at the snapshot times for each case, a
profile through the centre row over time, and the explosion's side view
(x against z along the centre row, where folding shows)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta, summary = open_result("summary.csv")
cases = list(summary["case"])
titles = {"fig4_fixed_shore": "Fig. 4: fixed shore, velocity kick (amplitude 1)",
          "fig5_explosion": "Fig. 5: 'underwater explosion' (amplitude 8)",
          "fig6_all_vertical": "Fig. 6: all nodes vertical-only, two kicks crossing"}

for case in cases:
    cd = os.path.join(d, case)
    H = np.load(os.path.join(cd, "heights.npy"))
    snaps = read_csv(os.path.join(cd, "snapshots.csv"))
    t = snaps["t"]
    S = H.shape[0]
    lim = np.nanmax(np.abs(H[1:])) if S > 1 else np.nanmax(np.abs(H))
    lim = lim if lim > 0 else 1.0
    fig, axes = plt.subplots(1, S, figsize=(2.1 * S, 2.5), constrained_layout=True)
    for k in range(S):
        ax = axes[k]
        im = ax.imshow(H[k], origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
        ax.set_title("t = %g" % t[k])
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
    fig.colorbar(im, ax=axes, shrink=0.8, label="height z (grid units)")
    fig.suptitle(titles.get(case, case) + " — symplectic Euler, dt = 0.4, double")
    footer(fig, meta)
    save(fig, d, case + "_heights")

    # profile through the centre row
    ny = H.shape[1]
    j = ny // 2
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    cmap = plt.get_cmap("viridis")
    for k in range(S):
        ax.plot(np.arange(H.shape[2]), H[k, j, :], color=cmap(k / max(1, S - 1)), label="t = %g" % t[k])
    ax.set_xlabel("i (node along x, row j = %d)" % j)
    ax.set_ylabel("height z")
    ax.set_title(titles.get(case, case) + ": centre profile")
    ax.legend(ncol=4)
    footer(fig, meta)
    save(fig, d, case + "_profile")

# the explosion: side view of the centre row, x against z
cd = os.path.join(d, "fig5_explosion")
if os.path.exists(os.path.join(cd, "positions.npy")):
    P = np.load(os.path.join(cd, "positions.npy"))
    snaps = read_csv(os.path.join(cd, "snapshots.csv"))
    j = P.shape[1] // 2
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    cmap = plt.get_cmap("plasma")
    S = P.shape[0]
    for k in range(1, S):
        ax.plot(P[k, j, :, 0], P[k, j, :, 2], ".-", ms=2, lw=0.8, color=cmap(k / S), label="t = %g" % snaps["t"][k])
    ax.set(xlabel="x (absolute, grid units)", ylabel="z",
           title="Fig. 5 explosion: centre row in the x-z plane (overhangs = non-single-valued)")
    ax.legend(ncol=4)
    footer(fig, meta)
    save(fig, d, "fig5_explosion_side")

# energy against time for every case: H and the modified energy H~ = H + (dt/2) v.f(x),
# which symplectic Euler conserves (to O(dt^2)) when undamped and which damping only lowers
fig, ax = plt.subplots(figsize=(7, 3.6))
for k, case in enumerate(cases):
    en = read_csv(os.path.join(d, "energy_%s.csv" % case))
    ax.semilogy(en["t"], en["energy"], "-", color="C%d" % k, lw=1.2, label="%s: H" % case)
    ax.semilogy(en["t"], en["modified_energy"], "--", color="C%d" % k, lw=1, label="%s: H~ (modified)" % case)
ax.set_xlabel("t (time units)")
ax.set_ylabel("energy (mass x h^2 / time^2)")
ax.set_title("Energy H and modified energy H~ = H + (dt/2) v.f, gamma = 0.05, symplectic Euler, dt = 0.4",
             fontsize=8)
ax.legend(fontsize=6, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.16))
footer(fig, meta)
save(fig, d, "energy")
print("paper_scene plots written")

# ---- findings for the report (computed from the files above) ----------------


def row(case):
    k = cases.index(case)
    return {c: summary[c][k] for c in summary}


def front_radius(case):
    """Outermost node on the centre row above 10% of the row's maximum, from the centre."""
    H = np.load(os.path.join(d, case, "heights.npy"))
    j = H.shape[1] // 2
    prof = np.abs(H[-1, j, :])
    ic = (H.shape[2] - 1) / 2.0
    idx = np.nonzero(prof > 0.1 * prof.max())[0]
    return float(np.max(np.abs(idx - ic))) if idx.size else float("nan")


f4, f5, f6 = row("fig4_fixed_shore"), row("fig5_explosion"), row("fig6_all_vertical")
t_end = read_csv(os.path.join(d, "fig4_fixed_shore", "snapshots.csv"))["t"][-1]
H4 = np.load(os.path.join(d, "fig4_fixed_shore", "heights.npy"))
report = {
    "title": "paper_scene: the paper's Figs. 4-6 with its own integrator",
    "figures": [
        {"file": "fig4_fixed_shore_heights.png",
         "finding": "Fig. 4 setting (s = 1): the kick lifts a plateau whose rim spreads outward (front radius %.1f h at "
                    "t = %g); the lowest height over all series rows (one per step) is %.2g (series.csv, min_height; %.2g in the %d "
                    "snapshots). That is no evidence about the vertical stiffness (a positive kick on a linear 2-D "
                    "wave equation stays non-negative too); the amplitude dependence of the front speed is "
                    "(propagation)." % (front_radius("fig4_fixed_shore"), t_end, f4["min_height"], np.min(H4), H4.shape[0])},
        {"file": "fig4_fixed_shore_profile.png",
         "finding": "Centre profile: a flat-topped hump with a steep rim moving out, max height %.2f." % f4["max_height"]},
        {"file": "fig5_explosion_side.png",
         "finding": "Fig. 5 'explosion' (amplitude 8): up to %d folded triangles, first at t = %g: the profile is "
                    "non-single-valued, as the paper shows." % (f5["max_folded_triangles"], f5["first_fold_t"])},
        {"file": "fig6_all_vertical_heights.png",
         "finding": "Fig. 6 all vertical-only: two rings meet, pile up where they overlap and run on outward; horizontal displacement stays exactly %g."
                    % f6["max_horizontal_displacement"]},
        {"file": "energy.png",
         "finding": "Energy decays from %.3g to %.3g (Fig. 4) under gamma = 0.05 at dt = 0.4; all three runs are "
                    "stable. The explosion's energy H first rises by %.1f%% although the run is damped: symplectic Euler "
                    "conserves the modified energy H~ = H + (dt/2) v.f(x), not H, and H~ never exceeds its initial "
                    "value (largest rise %.2g in the explosion, %.2g over all cases); H oscillates about it by O(dt)."
                    % (f4["energy_initial"], f4["energy_final"], 100 * f5["energy_max_rise"],
                       f5["modified_energy_max_rise"], max(f4["modified_energy_max_rise"], f5["modified_energy_max_rise"],
                                                           f6["modified_energy_max_rise"]))},
    ],
    "claims": [
        {"claim": "Table 1 parameters (h 1, m 4, c 7, gamma 0.05, dt 0.4) animate the surface stably",
         "paper": "used for all figures",
         "measured": "all three scenes complete at dt = 0.4 (%s, %s, %s)" % (f4["status"], f5["status"], f6["status"]),
         "against": "run status of symplectic Euler, double, 50 x 50"},
        {"claim": "A velocity disturbance makes circular waves (Fig. 4)",
         "paper": "circular waves, reflected by the fixed shore",
         "measured": "a lifted plateau spreading at front radius %.1f h by t = %g (the missing linear vertical "
                     "stiffness shows in the amplitude-dependent front speed: propagation)"
                     % (front_radius("fig4_fixed_shore"), t_end),
         "against": "heights.npy of the Fig. 4 scene"},
        {"claim": "A large disturbance gives a non-single-valued profile (Fig. 5)",
         "paper": "yes, looks like an underwater explosion",
         "measured": "%d folded triangles at most" % f5["max_folded_triangles"],
         "against": "signed projected area of every triangle at the snapshots"},
        {"claim": "One 50 x 50 step costs 4.8 ms (Pentium II 300 MHz)",
         "paper": "4.8 ms",
         "measured": "%.3f ms per step with the clear reference code incl. constraint projection (see timing for the fast kernel)"
                     % f4["ms_per_step"],
         "against": "wall time inside the integrator / steps, this machine, double"},
    ],
}
write_report(d, report)
