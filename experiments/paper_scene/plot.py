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



def folds_at(case):
    """Folded triangles per snapshot time from folds_CASE.csv (written by main.cpp beside the count):
    {t: [(i, j, upper, x, y, z, projected signed area), ...]}; the count per time must be the summary's."""
    path = os.path.join(d, "folds_%s.csv" % case)
    f = read_csv(path) if os.path.exists(path) else {}
    out = {}
    for k in range(len(f.get("t", []))):
        out.setdefault(float(f["t"][k]), []).append(
            (int(f["i"][k]), int(f["j"][k]), f["triangle"][k] == "upper", f["x"][k], f["y"][k], f["z"][k],
             f["projected_area"][k]))
    return out


def fold_near(folds, t):
    """The folded triangles of the snapshot at time t (the CSV's times are the snapshot times)."""
    for tf, tris in folds.items():
        if abs(tf - t) <= 1e-9 * max(1.0, abs(t)):
            return tris
    return []


def cell_triangle(i, j, upper):
    """Corners of a folded triangle at rest, in node-index coordinates (i, j): as models/folding.hpp splits a cell."""
    return [(i, j + 1), (i + 1, j), (i + 1, j + 1)] if upper else [(i, j), (i + 1, j), (i, j + 1)]


for case in cases:
    cd = os.path.join(d, case)
    folds = folds_at(case)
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
        tris = fold_near(folds, t[k])
        # the folded triangles, outlined where they sit at rest (black: the map's colours are red and blue)
        for (i, jj, up, *_rest) in tris:
            ax.add_patch(plt.Polygon(cell_triangle(i, jj, up), closed=True, fill=False, ec="k", lw=0.6))
        ax.set_title("t = %g" % t[k] + ("\n%d folded (outlined)" % len(tris) if tris else ""), fontsize=8)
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

# the explosion's folds, seen from above (x, y of every node): where each folded triangle sits (one dot
# per triangle), and one cluster zoomed until the flipped slivers show (filled); a folded triangle is
# one whose projected orientation flipped (models/folding.hpp)


def clusters(tris, gap=3.0):
    """Folded triangles grouped by centroid distance (< gap grid steps chains a group), largest first."""
    groups = []
    for tr in tris:
        near = [g for g in groups if any(np.hypot(tr[3] - q[3], tr[4] - q[4]) < gap for q in g)]
        merged = [tr] + [q for g in near for q in g]
        groups = [g for g in groups if all(g is not h for h in near)] + [merged]
    return sorted(groups, key=len, reverse=True)


folds = folds_at("fig5_explosion")
if folds and os.path.exists(os.path.join(cd, "positions.npy")):
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Rectangle
    P = np.load(os.path.join(cd, "positions.npy"))
    snaps = read_csv(os.path.join(cd, "snapshots.csv"))
    ks = [k for k in range(P.shape[0]) if fold_near(folds, snaps["t"][k])]
    fig, axes = plt.subplots(len(ks), 3, figsize=(11.5, 3.9 * len(ks)), constrained_layout=True, squeeze=False)
    ny_, nx_ = P.shape[1], P.shape[2]

    def mesh(k, window, folded):
        """The triangles of snapshot k inside window (x0, x1, y0, y1), split into plain and folded."""
        x0, x1, y0, y1 = window
        plain, bad = [], []
        for jj in range(ny_ - 1):
            for i in range(nx_ - 1):
                for up in (False, True):
                    poly = np.array([P[k, b, a, :2] for (a, b) in cell_triangle(i, jj, up)])
                    if (poly[:, 0].max() < x0 or poly[:, 0].min() > x1 or poly[:, 1].max() < y0 or
                            poly[:, 1].min() > y1):
                        continue
                    (bad if (i, jj, up) in folded else plain).append(poly)
        return plain, bad

    for row_axes, k in zip(axes, ks):
        tris = fold_near(folds, snaps["t"][k])
        folded = {(tr[0], tr[1], tr[2]) for tr in tris}
        groups = clusters(tris)
        full, zoom, side = row_axes
        plain, bad = mesh(k, (-np.inf, np.inf, -np.inf, np.inf), folded)
        full.add_collection(PolyCollection(plain, facecolors="none", edgecolors="0.75", linewidths=0.3))
        full.plot([tr[3] for tr in tris], [tr[4] for tr in tris], "o", ms=3, mfc="none", mec="C3", mew=0.9,
                  label="folded triangle (centroid)")
        full.autoscale()
        full.set_aspect("equal")
        full.set_title("t = %g: %d folded triangles in %d groups (%s)" % (
            snaps["t"][k], len(tris), len(groups), " + ".join(str(len(g)) for g in groups)), fontsize=8.5)
        full.legend(fontsize=7, loc="upper right")
        g = groups[0]
        gx, gy = [q[3] for q in g], [q[4] for q in g]
        pad = 1.2  # grid steps of mesh around the group
        w = (min(gx) - pad, max(gx) + pad, min(gy) - pad, max(gy) + pad)
        full.add_patch(Rectangle((w[0], w[2]), w[1] - w[0], w[3] - w[2], fill=False, ec="k", lw=0.8))
        plain, bad = mesh(k, w, folded)
        zoom.add_collection(PolyCollection(plain, facecolors="none", edgecolors="0.55", linewidths=0.5))
        zoom.add_collection(PolyCollection(bad, facecolors=(0.85, 0.1, 0.1, 0.5), edgecolors="C3", linewidths=1.0))
        zoom.plot(gx, gy, "o", ms=4, mfc="none", mec="C3", mew=1.0)
        zoom.set_xlim(w[0], w[1])
        zoom.set_ylim(w[2], w[3])
        zoom.set_aspect("equal")
        zoom.set_title("zoom (the box): %d of them, filled red" % len(g), fontsize=8.5)
        for ax in (full, zoom):
            ax.set_xlabel("x (grid units)")
            ax.set_ylabel("y")
        # the same group from the side: the grid line across the rim through the group's middle, radial
        # coordinate against z; the folded triangles' nodes on it in red (the wall is vertical or overhangs)
        across_y = (max(gx) - min(gx)) >= (max(gy) - min(gy))  # a group along x sits on a rim crossing y
        mid = int(round(np.mean([q[0] if across_y else q[1] for q in g])))
        lo = max(0, min(q[1] if across_y else q[0] for q in g) - 4)
        hi = min((ny_ if across_y else nx_) - 1, max(q[1] if across_y else q[0] for q in g) + 5)
        line = np.array([P[k, m, mid] if across_y else P[k, mid, m] for m in range(lo, hi + 1)])
        r_ax = 1 if across_y else 0
        side.plot(line[:, r_ax], line[:, 2], ".-", color="0.4", ms=4, lw=0.8, label="nodes %s = %d, %s = %d..%d" % (
            "i" if across_y else "j", mid, "j" if across_y else "i", lo, hi))
        on = set()
        for q in g:
            for (a, b) in cell_triangle(q[0], q[1], q[2]):
                if (a if across_y else b) == mid:
                    on.add((a, b))
        if on:
            pts = np.array([P[k, b, a] for (a, b) in sorted(on)])
            side.plot(pts[:, r_ax], pts[:, 2], "o", ms=6, mfc="none", mec="C3", mew=1.2,
                      label="nodes of folded triangles")
        side.set_xlabel("%s (grid units)" % ("y" if across_y else "x"))
        side.set_ylabel("z")
        side.set_title("the zoomed group from the side", fontsize=8.5)
        side.legend(fontsize=7)
    fig.suptitle("Fig. 5 explosion from above: node positions (x, y), triangles whose projected orientation "
                 "flipped (folded)", fontsize=8.5)
    footer(fig, meta)
    save(fig, d, "fig5_explosion_folds")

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


def fold_finding():
    """Where the explosion's folded triangles are, per snapshot; their number must be the summary's count."""
    folds = folds_at("fig5_explosion")
    most = max((len(v) for v in folds.values()), default=0)
    if most != f5["max_folded_triangles"]:
        sys.exit("folds_fig5_explosion.csv lists at most %d folded triangles per snapshot, summary.csv counts %d"
                 % (most, f5["max_folded_triangles"]))
    parts = []
    P = np.load(os.path.join(d, "fig5_explosion", "positions.npy"))
    ic, jc = P[0, :, :, 0].mean(), P[0, :, :, 1].mean()  # the grid centre at rest (the kick's, in this scene)
    h = P[0, 0, 1, 0] - P[0, 0, 0, 0]
    for tf in sorted(folds):
        tris = folds[tf]
        r = [np.hypot(tr[3] - ic, tr[4] - jc) / h for tr in tris]
        parts.append("t = %g: %d in %d groups (%s) on the rim %.1f..%.1f h from the centre, projected areas "
                     "%.2g..%.2g h^2 (h^2/2 at rest: slivers of a vertical or overhanging wall)" % (
                         tf, len(tris), len(clusters(tris)), " + ".join(str(len(g)) for g in clusters(tris)),
                         min(r), max(r), min(tr[6] for tr in tris) / h**2, max(tr[6] for tr in tris) / h**2))
    return ("Fig. 5 explosion from above, one group zoomed and seen from the side (folds_fig5_explosion.csv): "
            + "; ".join(parts) + ". They are outlined on fig5_explosion_heights.png too.")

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
    ] + ([{"file": "fig5_explosion_folds.png", "finding": fold_finding()}]
         if folds_at("fig5_explosion") and os.path.exists(os.path.join(d, "fig5_explosion", "positions.npy"))
         else []) + [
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
