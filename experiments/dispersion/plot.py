"""dispersion plots: omega(k) measured vs lattice / membrane / water along the
axis and the diagonal; relative errors; the dt sweep; the amplitude dependence
(s = 1 vs s = 0.8). From modes.csv, dt_sweep.csv, amplitude.csv, meta.json."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import footer, out_dir, plt, read_csv, read_meta, save  # noqa: E402

d = out_dir()
meta = read_meta(d)
M = read_csv(os.path.join(d, "modes.csv"))
D = read_csv(os.path.join(d, "dt_sweep.csv"))
A = read_csv(os.path.join(d, "amplitude.csv"))
wm = meta["water_mapping"]
n = int(meta["model"]["n"])
dt = M["dt"][0]
tag = "full spring-mass, m 4, c 7, s 0.8, gamma 0, periodic %dx%d, symplectic Euler dt %g, double" % (n, n, dt)

# ---- omega(k): 2 panels (axis, diagonal), with diagonals
fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
for ax, direction in zip(axes, ["axis", "diagonal"]):
    for diag, mk, col in [("true", "o", "C0"), ("false", "s", "C3")]:
        sel = (M["direction"] == direction) & (M["diagonals"] == diag)
        k = M["k_h"][sel]
        okm = sel & (M["status"] == "ok")
        bad = sel & (M["status"] != "ok")
        # theory curves on a fine grid
        kk = np.linspace(1e-3, k.max(), 200)
        if direction == "axis":
            Cx, Cy = np.cos(kk), np.ones_like(kk)
        else:
            Cx = Cy = np.cos(kk / np.sqrt(2))
        shape = 4 - Cx - Cy - 2 * Cx * Cy if diag == "true" else 2 - Cx - Cy
        om = np.sqrt(2 * 7.0 * 0.2 / 4.0 * shape)
        lbl = "with diagonals" if diag == "true" else "no diagonals"
        ax.plot(kk, om, "-", color=col, lw=1, label="lattice theory, " + lbl)
        c0 = np.sqrt((3.0 if diag == "true" else 1.0) * 7.0 * 0.2 / 4.0)
        ax.plot(kk, c0 * kk, ":", color=col, lw=1, label="membrane c0 k, " + lbl)
        ax.plot(M["k_h"][okm], M["omega_measured"][okm], mk, color=col, ms=4, mfc="none", label="measured, " + lbl)
        if bad.any():
            ax.plot(M["k_h"][bad], M["omega_lattice"][bad], "x", color="k", label="failed case")
    sel = (M["direction"] == direction) & (M["diagonals"] == "true")
    ax.plot(M["k_h"][sel], M["omega_water"][sel], "^-", color="C2", ms=3, lw=0.8,
            label="water (mapped, matched at %g h)" % wm["match_wavelength_h"])
    ax.set_xlabel("|k| h (rad per grid step)")
    ax.set_ylabel("omega (rad per time unit)")
    ax.set_title("along the %s" % direction)
    ax.legend(fontsize=6.5)
fig.suptitle("Dispersion of standing modes: " + tag, fontsize=8)
footer(fig, meta)
save(fig, d, "omega_k")

# ---- relative errors
fig, ax = plt.subplots(figsize=(7, 3.6))
for direction, ls in [("axis", "-"), ("diagonal", "--")]:
    sel = (M["direction"] == direction) & (M["diagonals"] == "true") & (M["status"] == "ok")
    k = M["k_h"][sel]
    ax.semilogy(k, np.abs(M["rel_err_vs_lattice_se"][sel]) + 1e-16, "o" + ls, ms=3, color="C0",
                label="measured vs symplectic-Euler lattice 2asin(w dt/2)/dt (%s)" % direction)
    ax.semilogy(k, np.abs(M["rel_err_vs_lattice"][sel]), "s" + ls, ms=3, color="C1",
                label="measured vs lattice theory (%s)" % direction)
    ax.semilogy(k, np.abs(M["rel_err_membrane"][sel]), "-" if direction == "axis" else "--", color="C4",
                label="membrane vs lattice (%s)" % direction)
    ax.semilogy(k, np.abs(M["rel_err_water"][sel]) + 1e-16, "^" + ls, ms=3, color="C2",
                label="water vs lattice (%s)" % direction)
ax.set_xlabel("|k| h")
ax.set_ylabel("|relative error|")
ax.set_ylim(1e-9, 10)  # the water curve touches 0 at the matching wavelength
ax.set_title("Relative errors (s 0.8, diagonals, dt %g); water mapped at %g h, %g m/h, depth %g m"
             % (dt, wm["match_wavelength_h"], wm["metres_per_h"], wm["depth_m"]), fontsize=8)
ax.legend(fontsize=6)
footer(fig, meta)
save(fig, d, "relative_error")

# ---- dt sweep
fig, ax = plt.subplots(figsize=(6, 3.4))
okd = D["status"] == "ok"
ax.loglog(D["dt"][okd], np.abs(D["rel_err_vs_lattice"][okd]), "o-", label="measured vs lattice theory")
ax.loglog(D["dt"][okd], D["predicted_shift"][okd], "k:", label="predicted 2asin(w dt/2)/(w dt) - 1")
ax.loglog(D["dt"][okd], np.abs(D["rel_err_vs_lattice_se"][okd]) + 1e-16, "s-", label="measured vs SE-corrected theory")
if (~okd).any():
    ax.plot(D["dt"][~okd], np.ones((~okd).sum()) * 1e-3, "x", color="k", label="failed")
ax.set_xlabel("dt")
ax.set_ylabel("|relative frequency error|")
ax.set_title("Time-step shift of symplectic Euler, axis mode k h = %.3f" % D["k_h"][0], fontsize=8)
ax.legend()
footer(fig, meta)
save(fig, d, "dt_sweep")

# ---- amplitude dependence
fig, ax = plt.subplots(figsize=(6, 3.4))
for s, col in [(1.0, "C3"), (0.8, "C0")]:
    sel = A["s"] == s
    ok = sel & (A["status"] == "ok")
    ax.loglog(A["amplitude"][ok], A["omega_measured"][ok], "o-", color=col, label="measured, s = %g" % s)
    bad = sel & (A["status"] != "ok")
    if bad.any():
        ax.plot(A["amplitude"][bad], np.full(bad.sum(), np.nanmin(A["omega_measured"])), "x", color=col,
                label="no period in run, s = %g" % s)
sel = A["s"] == 0.8
ax.axhline(A["omega_lattice"][sel][0], color="C0", ls=":", label="lattice theory s = 0.8")
ok1 = (A["s"] == 1.0) & (A["status"] == "ok")
slope = np.polyfit(np.log(A["amplitude"][ok1]), np.log(A["omega_measured"][ok1]), 1)[0] if ok1.sum() >= 2 else np.nan
ax.set_xlabel("mode amplitude A (h)")
ax.set_ylabel("measured omega")
ax.set_title("Amplitude dependence, axis mode k h = %.3f: s = 1 slope %.2f" % (A["k_h"][0], slope), fontsize=8)
ax.legend()
footer(fig, meta)
save(fig, d, "amplitude")

# ---- findings
sel = (M["diagonals"] == "true") & (M["status"] == "ok")
worst_se = np.nanmax(np.abs(M["rel_err_vs_lattice_se"][sel]))
worst_lat = np.nanmax(np.abs(M["rel_err_vs_lattice"][sel]))
seln = (M["diagonals"] == "false") & (M["status"] == "ok")
worst_se_nd = np.nanmax(np.abs(M["rel_err_vs_lattice_se"][seln])) if seln.any() else np.nan
ax_sel = sel & (M["direction"] == "axis")
kmax = M["k_h"][ax_sel].max()
mem_err_pi = float(M["rel_err_membrane"][ax_sel][np.argmax(M["k_h"][ax_sel])])
wat = np.abs(M["rel_err_water"][ax_sel])
band = wat < 0.1
wband = (M["k_h"][ax_sel][band].min(), M["k_h"][ax_sel][band].max()) if band.any() else (np.nan, np.nan)
d04 = D["dt"] == 0.4
s1 = A[ "s"] == 1.0
om1 = A["omega_measured"][s1 & (A["status"] == "ok")]
a1 = A["amplitude"][s1 & (A["status"] == "ok")]
s8 = (A["s"] == 0.8) & (A["status"] == "ok")
om8 = A["omega_measured"][s8]
report = {
    "title": "dispersion: omega(k) of the pre-tensioned lattice against its theory, the membrane and water",
    "figures": [
        {"file": "omega_k.png",
         "finding": "Measured standing-mode frequencies (s = 0.8, A = 1e-3, dt %g) sit on the lattice theory along the "
                    "axis and the diagonal, with and without diagonal springs: worst |error| %.1e vs the "
                    "symplectic-Euler-corrected theory (%.1e without diagonals), %.1e vs the continuous-time theory."
                    % (dt, worst_se, worst_se_nd, worst_lat)},
        {"file": "relative_error.png",
         "finding": "The membrane c0 k overestimates the lattice by %.0f %% at k h = %.2f (axis); water mapped at %g h "
                    "(%g m/h, depth %g m, %.3g s per time unit) stays within 10 %% of the lattice only for k h in "
                    "[%.2f, %.2f]." % (100 * mem_err_pi, kmax, wm["match_wavelength_h"], wm["metres_per_h"],
                                       wm["depth_m"], wm["seconds_per_time_unit"], wband[0], wband[1])},
        {"file": "dt_sweep.png",
         "finding": "Symplectic Euler raises the frequency by 2asin(w dt/2)/(w dt) - 1: %.2e at the paper's dt = 0.4; "
                    "after that correction the measured frequency agrees to %.1e."
                    % (float(D["rel_err_vs_lattice"][d04][0]), float(abs(D["rel_err_vs_lattice_se"][d04][0])))},
        {"file": "amplitude.png",
         "finding": "s = 1 (the paper): the 'frequency' of the same mode grows from %.3g to %.3g as A goes %g -> %g "
                    "(log-log slope %.2f, ~1 for a cubic force): no linear dispersion relation exists; s = 0.8 is within "
                    "%.1f %% of its lattice value at A = %g and %.0f %% above it at A = %g (its own nonlinearity)."
                    % (om1.min(), om1.max(), a1.min(), a1.max(),
                       np.polyfit(np.log(a1), np.log(om1), 1)[0] if len(a1) > 1 else np.nan,
                       100 * abs(om8[0] / A["omega_lattice"][s8][0] - 1), A["amplitude"][s8][0],
                       100 * (om8[-1] / A["omega_lattice"][s8][-1] - 1), A["amplitude"][s8][-1])},
    ],
    "claims": [
        {"claim": "Waves on the spring grid look like water waves",
         "paper": "visually plausible water (no dispersion relation given)",
         "measured": "s = 1: frequency proportional to amplitude (no linear dispersion); s < 1: lattice dispersion, "
                     "within 10 %% of gravity-capillary water only for k h in [%.2f, %.2f] when matched at %g h"
                     % (wband[0], wband[1], wm["match_wavelength_h"]),
         "against": "lattice theory (physics.md s.2), omega^2 = (g k + sigma k^3/rho) tanh(k d)"},
    ],
}
with open(os.path.join(d, "report.json"), "w") as f:
    json.dump(report, f, indent=2)
print("dispersion plots written")
