"""reflection plots: image-method coefficients and residuals per edge and
mirror plane; R against amplitude for s = 1 vs s = 0.8; the island's shadow;
the moving sphere's wake. From reflection.csv, island_shadow.csv, wake.csv,
*.npy and meta.json."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta, R, S, W = open_result("reflection.csv", "island_shadow.csv", "wake.csv")
tag = "full spring-mass, m 4, c 7, diagonals, gamma 0, exact 1/l, symplectic Euler dt %g, double" % meta["dt"]

# ---- 1. R and residual per edge / plane, linear cases
edges = ["fixed", "vertical", "half_cell"]
planes = ["edge_nodes", "half_cell_outside"]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), constrained_layout=True)
width = 0.2
for gi, geom in enumerate(["plane", "round"]):
    for pi, pl in enumerate(planes):
        xs, rs, res, bad = [], [], [], []
        for ei, e in enumerate(edges):
            sel = (R["geometry"] == geom) & (R["edge"] == e) & (R["mirror_plane"] == pl)
            x = ei + (2 * gi + pi - 1.5) * width
            if not sel.any() or R["status"][sel][0] != "completed":
                bad.append(x)
                continue
            xs.append(x)
            rs.append(R["r"][sel][0])
            res.append(R["residual"][sel][0])
        lbl = "%s pulse, mirror %s" % (geom, pl.replace("_", " "))
        axes[0].bar(xs, rs, width, label=lbl, color="C%d" % (2 * gi + pi))
        axes[1].bar(xs, res, width, label=lbl, color="C%d" % (2 * gi + pi))
        for ax in axes:
            ax.plot(bad, np.zeros(len(bad)), "x", color="k")
axes[0].axhline(1, color="k", lw=0.6, ls=":")
axes[0].axhline(-1, color="k", lw=0.6, ls=":")
axes[0].set_ylabel("reflection coefficient R")
axes[1].set_yscale("log")
axes[1].set_ylabel("fit residual ||W-F-R M|| / ||W-F||")
for ax in axes:
    ax.set_xticks(range(3))
    ax.set_xticklabels(edges)
    ax.legend(fontsize=6.5)
fig.suptitle("Image-method reflection, s 0.8, A 0.01, Gaussian sigma 2 h; " + tag, fontsize=8)
footer(fig, meta)
save(fig, d, "reflection_coefficients")

# ---- 2. amplitude dependence
fig, axes = plt.subplots(1, 2, figsize=(10, 3.4), constrained_layout=True)
for geom, s, mk in [("plane_amplitude_s1", 1.0, "o"), ("plane_amplitude_s08", 0.8, "s")]:
    for e, col in [("fixed", "C0"), ("vertical", "C1")]:
        pl = "edge_nodes" if e == "fixed" else "half_cell_outside"
        sel = (R["geometry"] == geom) & (R["edge"] == e) & (R["mirror_plane"] == pl)
        ok = sel & (R["status"] == "completed")
        lbl = "s = %g, %s edge (mirror %s)" % (s, e, pl.replace("_", " "))
        axes[0].semilogx(R["amplitude"][ok], R["r"][ok], mk + "-", color=col, mfc="none" if s < 1 else col, label=lbl)
        axes[1].loglog(R["amplitude"][ok], R["residual"][ok], mk + "-", color=col, mfc="none" if s < 1 else col,
                       label=lbl)
        bad = sel & (R["status"] != "completed")
        for ax in axes:
            ax.plot(R["amplitude"][bad], np.ones(bad.sum()), "x", color="k")
axes[0].set_ylabel("R")
axes[1].set_ylabel("fit residual")
for ax in axes:
    ax.set_xlabel("pulse amplitude A (h)")
    ax.legend(fontsize=6.5)
fig.suptitle("Plane pulse: R against amplitude, the paper's s = 1 (nonlinear) vs s = 0.8; " + tag, fontsize=8)
footer(fig, meta)
save(fig, d, "reflection_amplitude")

# ---- 3. island shadow
isl = meta["island"]
Hm = np.load(os.path.join(d, "island_max.npy"))
Ho = np.load(os.path.join(d, "island_max_open.npy"))
snaps = np.load(os.path.join(d, "island_snapshots.npy"))
fig, axes = plt.subplots(1, 3, figsize=(12, 3.4), constrained_layout=True)
lim = np.max(np.abs(snaps[-2])) if snaps.shape[0] > 1 else np.max(np.abs(snaps))
im = axes[0].imshow(snaps[min(2, snaps.shape[0] - 1)], origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
axes[0].add_patch(plt.Circle((isl["island_x"], isl["ny"] / 2), isl["island_r"], fill=False, color="k", lw=0.8))
axes[0].set_title("height snapshot (pulse passed the island)")
fig.colorbar(im, ax=axes[0], shrink=0.8)
ratio = np.where(Ho > 1e-12, Hm / np.maximum(Ho, 1e-300), np.nan)
im = axes[1].imshow(np.clip(ratio, 0, 1.5), origin="lower", cmap="viridis", vmin=0, vmax=1.5)
axes[1].add_patch(plt.Circle((isl["island_x"], isl["ny"] / 2), isl["island_r"], fill=False, color="w", lw=0.8))
axes[1].set_title("crest height with island / without")
fig.colorbar(im, ax=axes[1], shrink=0.8)
for db, col in zip(sorted(set(S["distance_behind"][np.isfinite(S["distance_behind"])])), ["C0", "C1", "C2"]):
    sel = S["distance_behind"] == db
    axes[2].plot(S["y"][sel], S["ratio"][sel], color=col, label="%g h behind centre (%.0f radii)" % (db, db / isl["island_r"]))
axes[2].axhline(1, color="k", lw=0.6, ls=":")
axes[2].axvspan(isl["ny"] / 2 - isl["island_r"], isl["ny"] / 2 + isl["island_r"], color="0.9")
axes[2].set_xlabel("y (h)")
axes[2].set_ylabel("crest height ratio")
axes[2].set_title("shadow profiles (grey: island's width)")
axes[2].legend(fontsize=6.5)
fig.suptitle("Island shadow: fixed disc r = %g h, plane pulse sigma %g h, A %g, s %g; %s" %
             (isl["island_r"], isl["pulse_radius"], isl["amplitude"], isl["s"], tag), fontsize=8)
footer(fig, meta)
save(fig, d, "island_shadow")

# ---- 4. wake
fig, axes = plt.subplots(2, 3, figsize=(12, 5.2), constrained_layout=True)
for row, name, ratio in [(0, "supersonic", 2.0), (1, "subsonic", 0.5)]:
    p = os.path.join(d, "wake_%s.npy" % name)
    sel = W["speed_over_c0"] == ratio
    if not os.path.exists(p):
        for ax in axes[row]:
            ax.text(0.5, 0.5, "run failed: %s" % W["message"][sel][0], transform=ax.transAxes, ha="center")
        continue
    Z = np.load(p)
    lim = np.max(np.abs(Z))
    for q in range(Z.shape[0]):
        ax = axes[row, q]
        ax.imshow(Z[q], origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
        xo = W["object_x"][sel][q]
        ax.plot([xo], [Z.shape[1] / 2], "k+")
        title = "U = %g c0, t = %g" % (ratio, W["t"][sel][q])
        ang = W["half_angle_deg"][sel][q]
        if np.isfinite(ang):
            b = np.linspace(0, xo - 5, 10)
            for sgn in (1, -1):
                ax.plot(xo - b, Z.shape[1] / 2 + sgn * b * np.tan(np.radians(W["mach_angle_deg"][sel][q])), "k:", lw=0.7)
            title += ": half-angle %.1f deg (Mach %.1f)" % (ang, W["mach_angle_deg"][sel][q])
        ax.set_title(title, fontsize=7)
        ax.set_xlim(0, Z.shape[2] - 1)
        ax.set_ylim(0, Z.shape[1] - 1)
        ax.grid(False)
fig.suptitle("Wake of a sphere (r 6 h, dipped 0.3 h) moving along x, s 0.8; dotted: Mach cone asin(c0/U); " + tag,
             fontsize=8)
footer(fig, meta)
save(fig, d, "wake")

# ---- R(k, theta): magnitude and effective wall position from plane packets
K = read_csv(os.path.join(d, "reflection_k_theta.csv"))
OM = read_csv(os.path.join(d, "odd_mirror_s1.csv"))
kok = (K["status"] == "completed") & (K["band_weight"] >= 0.5)
fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
ecol = {"fixed": "C0", "vertical": "C3", "half_cell": "C2"}
for e in edges:
    for k0, mk in zip(sorted(set(K["k0"][kok])), ("o", "s", "^")):
        sel = kok & (K["edge"] == e) & (K["k0"] == k0)
        if not sel.any():
            continue
        st = dict(ms=6, mfc="none", mew=0.8) if e == "fixed" else dict(ms=2.5)  # fixed and half_cell overlap
        axes[0].plot(K["theta_deg"][sel], K["r_abs"][sel] - 1, mk, color=ecol.get(e, "k"),
                     label="%s, carrier k = %g / h" % (e, k0), **st)
        axes[1].plot(K["theta_deg"][sel], K["wall_position"][sel], mk, color=ecol.get(e, "k"),
                     label="%s (%s mirror), carrier k = %g / h" % (e, K["mirror"][sel][0], k0), **st)
axes[0].set_xlabel("angle of incidence theta (deg)")
axes[0].set_ylabel("|R| - 1")
axes[0].set_title("|R(k, theta)| - 1 over each packet's core band", fontsize=8)
axes[0].legend(fontsize=6)
axes[1].axhline(0, color="k", lw=0.6)
axes[1].axhline(-0.5, color="k", lw=0.6, ls=":")
axes[1].set_xlabel("angle of incidence theta (deg)")
axes[1].set_ylabel("effective wall position x_w (h, from the edge nodes)")
axes[1].set_title("phase of R as the plane the edge mirrors about: R = +-exp(-2 i kx x_w)", fontsize=8)
axes[1].legend(fontsize=6)
fig.suptitle("Complex reflection coefficient R(k, theta) from plane packets (s = 0.8, A = 0.01): walled minus free "
             "run against the mirrored run, per y mode and frequency\n" + tag, fontsize=8)
footer(fig, meta)
save(fig, d, "reflection_k_theta")


# ---- findings
def pick(geom, edge, plane, col):
    sel = (R["geometry"] == geom) & (R["edge"] == edge) & (R["mirror_plane"] == plane)
    return float(R[col][sel][0]) if sel.any() else float("nan")


lin = []
for e in edges:
    for pl in planes:
        lin.append("%s/%s: R %+.4f (res %.1e)" % (e, "edge" if pl == "edge_nodes" else "h/2",
                                                  pick("plane", e, pl, "r"), pick("plane", e, pl, "residual")))
s1 = (R["geometry"] == "plane_amplitude_s1") & (R["edge"] == "fixed") & (R["mirror_plane"] == "edge_nodes") & \
     (R["status"] == "completed")
s1r = R["r"][s1]
s1res = R["residual"][s1]
sh = S["distance_behind"] == 2 * isl["island_r"]
centre = np.argmin(np.abs(S["y"][sh] - isl["ny"] / 2)) if sh.any() else None
ratio_c = float(S["ratio"][sh][centre]) if centre is not None else float("nan")
ws = (W["speed_over_c0"] == 2.0) & np.isfinite(W["half_angle_deg"])
wang = float(W["half_angle_deg"][ws][-1]) if ws.any() else float("nan")
wm = float(W["mach_angle_deg"][ws][-1]) if ws.any() else float("nan")
def kstat(e, col, f):
    sel = kok & (K["edge"] == e)
    return f(K[col][sel]) if sel.any() else float("nan")


kfinding = ("Complex R over theta = %.0f..%.0f deg and k = %.2f..%.2f / h (s = 0.8, A = 0.01, core bands): "
            "max ||R| - 1| = %.1e (fixed), %.1e (vertical), %.1e (half_cell): every edge reflects all the energy. "
            "The phase is the edge's: fixed an odd mirror at x_w = %.1e..%.1e h, half_cell an even mirror at "
            "%.1e..%.1e h (both through the edge nodes at every angle); the paper's vertical edge an even mirror "
            "at x_w = %.3f h at normal incidence (h/2 outside) moving to %.3f h at the largest angle: the wall "
            "recedes with obliquity, which the single image-fit number mixed into |R|."
            % (kstat("fixed", "theta_deg", np.min), kstat("fixed", "theta_deg", np.max),
               kstat("fixed", "k", np.min), kstat("fixed", "k", np.max),
               kstat("fixed", "r_abs", lambda v: np.max(np.abs(v - 1))),
               kstat("vertical", "r_abs", lambda v: np.max(np.abs(v - 1))),
               kstat("half_cell", "r_abs", lambda v: np.max(np.abs(v - 1))),
               kstat("fixed", "wall_position", np.min), kstat("fixed", "wall_position", np.max),
               kstat("half_cell", "wall_position", np.min), kstat("half_cell", "wall_position", np.max),
               float(np.median(K["wall_position"][kok & (K["edge"] == "vertical") & (K["m"] == 0)])),
               float(K["wall_position"][kok & (K["edge"] == "vertical")][
                   np.argmax(K["theta_deg"][kok & (K["edge"] == "vertical")])])))
# s = 0.8 exact images (fixed edge, mirror through the nodes) over amplitude: what is left of the fit is the
# O((A/sigma)^2/(1-s)) nonlinearity, so the residual should grow as A^2 (slope 2 in log-log)
s8 = (R["geometry"] == "plane_amplitude_s08") & (R["edge"] == "fixed") & (R["mirror_plane"] == "edge_nodes") & \
     (R["status"] == "completed")
s8a, s8res = R["amplitude"][s8], R["residual"][s8]
s8slope = float(np.polyfit(np.log(s8a), np.log(s8res), 1)[0]) if len(set(s8a)) > 1 else None
# the shadow's centre line further behind (3 radii), where diffraction has refilled part of it
sh3 = S["distance_behind"] == 3 * isl["island_r"]
ratio_c3 = float(S["ratio"][sh3][np.argmin(np.abs(S["y"][sh3] - isl["ny"] / 2))]) if sh3.any() else float("nan")
report = {
    "title": "reflection: image-method reflection coefficients, island shadow, moving-object wake",
    "figures": [
        {"file": "reflection_coefficients.png",
         "finding": "Plane pulse, s = 0.8: " + "; ".join(lin) + ". Round pulse: vertical edge R %+.4f res %.1e "
                    "(h/2 plane; the uniform edge is not an exact mirror at oblique incidence), half_cell R %+.4f res %.1e, "
                    "fixed R %+.4f res %.1e."
                    % (pick("round", "vertical", "half_cell_outside", "r"), pick("round", "vertical", "half_cell_outside", "residual"),
                       pick("round", "half_cell", "edge_nodes", "r"), pick("round", "half_cell", "edge_nodes", "residual"),
                       pick("round", "fixed", "edge_nodes", "r"), pick("round", "fixed", "edge_nodes", "residual"))
                    + (" Exact image at s = 0.8 (fixed edge) over A = %g..%g: residual %.1e to %.1e, log-log slope %.2f "
                       "(the O(A^2) nonlinearity)." % (s8a.min(), s8a.max(), s8res.min(), s8res.max(), s8slope)
                       if s8slope is not None else "")},
        {"file": "reflection_amplitude.png",
         "finding": ("Paper's s = 1, fixed edge: the best image coefficient runs from %+.3f to %+.3f with residual "
                     "%.2f to %.2f over A = %g..%g. That number is a least-squares projection, not a reflection "
                     "coefficient: at s = 1 the image superposition W = F + R M does not hold. The wall itself is an "
                     "exact odd mirror in the all vertical-only model at any amplitude (walled run against an odd "
                     "source pair: largest deviation %.1e of max|z| over A = %g..%g), while W = F - M fails by %.2f..%.2f "
                     "(odd_mirror_s1.csv): what fails at s = 1 is superposition, not the mirror."
                     % (s1r.min(), s1r.max(), s1res.min(), s1res.max(), R["amplitude"][s1].min(),
                        R["amplitude"][s1].max(), np.nanmax(OM["mirror_dev"]), np.min(OM["amplitude"]),
                        np.max(OM["amplitude"]), np.nanmin(OM["superposition_residual"]),
                        np.nanmax(OM["superposition_residual"]))) if s1.any() else "s = 1 runs failed"},
        {"file": "reflection_k_theta.png",
         "finding": kfinding},
        {"file": "island_shadow.png",
         "finding": "A fixed disc island (r %g h) leaves a shadow: 2 radii behind its centre the crest is %.2f of the "
                    "open-water crest; diffraction refills it further behind (%.2f at 3 radii)." % (isl["island_r"], ratio_c,
                                                                                        ratio_c3)},
        {"file": "wake.png",
         "finding": "A sphere moving at 2 c0 draws a V wake of half-angle %.1f deg against the Mach angle %.1f deg "
                    "of a membrane (real deep water: Kelvin's 19.5 deg at any speed); at 0.5 c0 no cone forms."
                    % (wang, wm)},
    ],
    "claims": [
        {"claim": "A fixed boundary models a shore line and reflects waves",
         "paper": "reflection from the shore (Fig. 4), no coefficient given",
         "measured": "s = 0.8: R = %+.4f (sign inverted, like a fixed string end), |R| = 1 at every angle measured; "
                     "s = 1 (all vertical-only): an exact odd mirror (deviation %.1e), but crossing incident and "
                     "mirrored waves do not superpose, so no R is defined" % (pick("plane", "fixed", "edge_nodes", "r"),
                                                                        np.nanmax(OM["mirror_dev"])),
         "against": "image method (docs/theory.md s.7): walled vs free + R x mirrored run"},
        {"claim": "Vertical-only edges model a pool wall",
         "paper": "water runs along the walls",
         "measured": "R = %+.4f with the mirror plane h/2 outside at normal incidence; |R| = 1 at every angle, the "
                     "effective wall moving outward with obliquity (real water walls reflect with R = +1)"
                     % pick("plane", "vertical", "half_cell_outside", "r"),
         "against": "image method (normal incidence) and R(k, theta) from plane packets"},
    ],
}
write_report(d, report)
print("reflection plots written")
