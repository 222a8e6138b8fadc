"""dispersion plots: omega(k) measured vs lattice / membrane / water along the
axis and the diagonal; relative errors; the dt sweep; the amplitude dependence
(s = 1 vs s = 0.8). From modes.csv, dt_sweep.csv, amplitude.csv, meta.json."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import csv_rows, footer, open_result, plt, read_csv, save, write_report  # noqa: E402

d, meta, M, D, A = open_result("modes.csv", "dt_sweep.csv", "amplitude.csv")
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

# ---- water: GSL fit of the lattice, errors per band, measured modes and the ocean synthesis mapped
WF = read_csv(os.path.join(d, "water_fit.csv"))
WC = read_csv(os.path.join(d, "water_fit_curves.csv"))
OC = read_csv(os.path.join(d, "ocean_modes.csv"))
fits = csv_rows(WF)
gs = [f for f in fits if f["band"] == "gravity_shallow"][0]
Lm, Ts = gs["metres_per_h"], gs["seconds_per_unit_s08"]
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
ax = axes[0]
c = WC["band"] == "gravity_shallow"
ax.loglog(WC["lambda_m"][c], WC["omega_water_rad_s"][c], "k-", lw=1.2, label="water, depth %g m" % gs["depth_m"])
okc = c & (WC["status"] == "ok")
ax.loglog(WC["lambda_m"][okc], WC["omega_lattice_fit_rad_s"][okc], "C0-", lw=1,
          label="lattice fitted on %g-%g m (axis): L = %.4g m/h, kappa = %.4g /s^2"
          % (gs["lambda_lo_m"], gs["lambda_hi_m"], Lm, gs["kappa_per_s2"]))
ma = (M["direction"] == "axis") & (M["diagonals"] == "true") & (M["status"] == "ok")
ax.loglog(2 * np.pi / M["k_h"][ma] * Lm, M["omega_measured"][ma] / Ts, "o", color="C0", mfc="none", ms=4,
          label="lattice simulation modes (s 0.8, axis), mapped: T = %.4g s per unit" % Ts)
oko = OC["status"] == "ok"
ax.loglog(OC["lambda_m"][oko], OC["omega_ocean_rad_s"][oko], "^", color="C2", ms=3,
          label="ocean spectral synthesis (Phillips), measured modes")
ax.axvline(2 * Lm, color="C0", ls=":", lw=0.8)
ax.text(2 * Lm, ax.get_ylim()[0] * 1.5, " 2L: Brillouin zone", fontsize=6, color="C0")
ax.axvspan(gs["band5_lo_m"], gs["band5_hi_m"], color="C0", alpha=0.08, label="fit within 5 %")
ax.set_xlabel("wavelength (m)")
ax.set_ylabel("omega (rad/s)")
ax.invert_xaxis()
ax.legend(fontsize=6)
ax.set_title("omega against wavelength: water, fitted lattice, simulation, ocean", fontsize=8)
ax = axes[1]
for f, col in zip(fits, ("C0", "C1", "C3", "C4")):
    c = (WC["band"] == f["band"]) & (WC["status"] == "ok")
    ax.loglog(WC["lambda_m"][c], np.abs(WC["rel_err"][c]) + 1e-12, "-", color=col, lw=1,
              label="%s band %.3g-%.3g m: worst %.1f %%" % (f["band"], f["lambda_lo_m"], f["lambda_hi_m"],
                                                            100 * f["max_rel_err"]))
    ax.axvspan(f["lambda_lo_m"], f["lambda_hi_m"], color=col, alpha=0.06)
ax.axhline(0.05, color="k", ls="--", lw=0.8, label="5 %")
ax.set_ylim(1e-5, 10)
ax.invert_xaxis()
ax.set_xlabel("wavelength (m)  (curves end at 2L: no shorter lattice wave)")
ax.set_ylabel("|omega_lattice / omega_water - 1|")
ax.legend(fontsize=6)
ax.set_title("GSL least-squares fit (gsl_multifit_nlinear) per band", fontsize=8)
fig.suptitle("Lattice (diagonals, axis) fitted to linear gravity-capillary water, g 9.81, sigma 0.0728, rho 1000; "
             "simulation: " + tag, fontsize=7)
footer(fig, meta)
save(fig, d, "water_fit")

# ---- circular waves: simulation, exact lattice, water, in metres and seconds
CF = read_csv(os.path.join(d, "circular_fronts.csv"))
CP = read_csv(os.path.join(d, "circular_profiles.csv"))
CS = csv_rows(read_csv(os.path.join(d, "circular_summary.csv")))
cm = meta["circular"]
fig, axes = plt.subplots(1, 2, figsize=(11, 3.9), constrained_layout=True)
sty = {"lattice_simulation": ("C0", "-", "spring-mass simulation (SE dt 0.4)"),
       "lattice_exact": ("k", "--", "exact linear lattice"),
       "water": ("C2", "-", "linear water (LinearReference water)")}
for src, (col, ls, lab) in sty.items():
    m = (CF["source"] == src) & np.isfinite(CF["r_m"])
    row = [r for r in CS if r["source"] == src][0]
    axes[0].plot(CF["t_s"][m], CF["r_m"][m], ls, color=col, lw=1.2,
                 label="%s: %.3g m/s" % (lab, row["front_speed_m_per_s"]) +
                 ("" if row["status"] == "ok" else " (%s)" % row["status"]))
    mp = CP["source"] == src
    axes[1].plot(CP["x_m"][mp], CP["z"][mp], ls, color=col, lw=1.1, label=lab)
axes[0].set_xlabel("t (s)")
axes[0].set_ylabel("axis front radius (m)")
axes[0].legend(fontsize=7)
axes[0].set_title("Front (10 %% of max |z|) of a Gaussian hump, R = %g h = %.3g m" % (cm["hump_radius_h"],
                  cm["hump_radius_h"] * cm["metres_per_h"]), fontsize=8)
axes[1].set_xlabel("distance from the centre along x (m)")
axes[1].set_ylabel("z (h)")
axes[1].set_title("Profile at t = %.3g s" % (cm["t_profile"] * cm["seconds_per_unit"]), fontsize=8)
axes[1].legend(fontsize=7)
fig.suptitle("Cauchy-Poisson circular waves, s %g, gamma 0, periodic %dx%d, A %g; mapping L = %.4g m/h, T = %.4g s/unit, "
             "depth %g m (gravity_shallow fit)" % (cm["s"], cm["grid"], cm["grid"], cm["amplitude"], cm["metres_per_h"],
                                                   cm["seconds_per_unit"], cm["depth_m"]), fontsize=7)
footer(fig, meta)
save(fig, d, "circular")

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
# the fitted lattice against water on the ocean synthesis' own modes (its longest and shortest wavelength):
# where the spectral method keeps water's dispersion and the lattice does not
oc_ok = [r for r in csv_rows(OC) if r["status"] == "ok"]
oc_long = max(oc_ok, key=lambda r: r["lambda_m"])
oc_short = min(oc_ok, key=lambda r: r["lambda_m"])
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
        {"file": "water_fit.png",
         "finding": "GSL fit of the lattice to water (depth %g m) on %g-%g m: L = %.4g m/h, kappa = c(1-s)/m = %.4g "
                    "/s^2 (T = %.4g s per unit for s = 0.8), worst error %.2f %% (rms %.1f %%), within 5 %% for wavelengths "
                    "%.3g-%.3g m; it cannot match deep gravity waves (3-20 cm: %.0f %% left), capillary waves (2-17 mm: "
                    "%.0f %%) nor the band "
                    "5 mm-2 m (%.0f %%); no lattice wave is shorter than 2L = %.3g m. The ocean synthesis follows "
                    "water to %.1e at every mode, capillary included, where the fitted lattice is off water by "
                    "%.1f %% at the ocean grid's longest wavelength (%.3g m) and %.1f %% at its shortest (%.3g m)."
                    % (gs["depth_m"], gs["lambda_lo_m"], gs["lambda_hi_m"], Lm, gs["kappa_per_s2"], Ts,
                       100 * gs["max_rel_err"], 100 * gs["rms_rel_err"], gs["band5_lo_m"],
                       gs["band5_hi_m"], 100 * [f for f in fits if f["band"] == "gravity_deep"][0]["max_rel_err"],
                       100 * [f for f in fits if f["band"] == "capillary"][0]["max_rel_err"],
                       100 * [f for f in fits if f["band"] == "gravity_capillary"][0]["max_rel_err"], 2 * Lm,
                       meta["ocean"]["worst_rel_err_vs_water"],
                       100 * abs(oc_long["rel_err_lattice_vs_water"]), oc_long["lambda_m"],
                       100 * abs(oc_short["rel_err_lattice_vs_water"]), oc_short["lambda_m"])},
        {"file": "circular.png",
         "finding": "Gaussian hump R = %g h: front speed %.3g m/s simulated, %.3g m/s exact lattice, %.3g m/s water; "
                    "arrival at r = %g h: simulation %+.2f %% vs exact lattice, %+.1f %% vs water."
                    % (cm["hump_radius_h"], cm["sources"]["lattice_simulation"]["front_speed_m_per_s"],
                       cm["sources"]["lattice_exact"]["front_speed_m_per_s"],
                       cm["sources"]["water"]["front_speed_m_per_s"], cm["r_stop_h"],
                       100 * cm["arrival_rel_diff_sim_vs_exact"], 100 * cm["arrival_rel_diff_sim_vs_water"])},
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
         "against": "lattice theory (docs/theory.md s.2), omega^2 = (g k + sigma k^3/rho) tanh(k d)"},
        {"claim": "The spring grid can stand in for water (contrasted with spectral ocean synthesis)",
         "paper": "spring model preferred to spectral methods for interaction",
         "measured": "best two-parameter fit within 5 %% of water for %.3g-%.3g m at depth %g m (L = %.3g m/h); "
                     "capillary waves cannot be matched (%.0f %% left); the spectral synthesis follows water to %.0e"
                     % (gs["band5_lo_m"], gs["band5_hi_m"], gs["depth_m"], Lm,
                        100 * [f for f in fits if f["band"] == "capillary"][0]["max_rel_err"],
                        meta["ocean"]["worst_rel_err_vs_water"]),
         "against": "GSL gsl_multifit_nlinear fit to omega^2 = (g k + sigma k^3/rho) tanh(k d); ocean modes measured"},
    ],
}
write_report(d, report)
print("dispersion plots written")
