"""models plots: a model-precision diagram per scene (error against cost, one
line per model across grid steps), the table of the cheapest model per scene
and error level (cheapest.csv), the models that cannot run a scene and why.
Writes report.json with findings computed from models.csv."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import csv_rows, footer, open_result, plt, read_csv, save, write_report  # noqa: E402
from plot_sponge import sponge_figure  # noqa: E402

d, meta = open_result()
rows = csv_rows(read_csv(os.path.join(d, "models.csv")))
scenes = list(dict.fromkeys(r["scene"] for r in rows))
variants = list(dict.fromkeys(r["variant"] for r in rows))
ran = [r for r in rows if r["status"] == "completed"]


cheap = csv_rows(read_csv(os.path.join(d, "cheapest.csv")))
agree = csv_rows(read_csv(os.path.join(d, "advise_agreement.csv")))
LEVELS = sorted({r["error_level_rel_l2"] for r in cheap}, reverse=True)


ncol = min(3, len(scenes))
nrow = (len(scenes) + ncol - 1) // ncol
fig, axes = plt.subplots(nrow, ncol, figsize=(5.4 * ncol, 4.2 * nrow), constrained_layout=True, squeeze=False)
for ax in axes.flat[len(scenes):]:
    ax.set_visible(False)


def error_label(scene):
    """The y axis says what the error is measured against (models.csv's error_against)."""
    ag = next((r["error_against"] for r in ran if r["scene"] == scene), "")
    if "shoaling" in ag:
        return "max relative amplitude error against linear shoaling K_s"
    if "MacCamy" in ag:
        return "max amplitude error / A_0 against MacCamy-Fuchs"
    if "dam break" in ag:
        return "relative L1 depth error against %s" % ag.split(" ")[0]
    return "relative l2 error against exact linear water"


for ax, s in zip(axes.flat, scenes):
    for q, v in enumerate(variants):
        pts = sorted([r for r in ran if r["scene"] == s and r["variant"] == v], key=lambda r: -r["h"])
        if not pts:
            continue
        ax.loglog([r["cost_s_per_sim_s"] for r in pts], [r["err_rel_l2"] for r in pts], "o-", color="C%d" % q,
                  label="%s (%s)" % (v, pts[0]["integrator"]))
        for r in pts:
            ax.annotate("h %g" % r["h"], (r["cost_s_per_sim_s"], r["err_rel_l2"]), fontsize=6,
                        textcoords="offset points", xytext=(3, 3))
    for lv in LEVELS:
        ax.axhline(lv, color="0.85", lw=0.8, zorder=0)
    amp = [r["amplitude_m"] for r in ran if r["scene"] == s]
    ax.set_title("%s (peak %.2g m)" % (s, max(amp) if amp else np.nan))
    ax.set_xlabel("wall seconds per simulated second (1 thread, double)")
    ax.set_ylabel(error_label(s), fontsize=8)
    ax.legend(fontsize=6)
fig.suptitle("Model-precision: each model at three grid steps, max error over t = k t_end/4; step: a fixed "
             "fraction of each model's stability limit", fontsize=8)
footer(fig, meta)
save(fig, d, "model_precision")

figures = [{"file": "model_precision.png", "finding": ""}]
sponge = sponge_figure(d, meta)  # plot_sponge.py: each model's absorbing edge against its width
findings = []
for s in scenes:
    parts = []
    for r in cheap:
        if r["scene"] == s:
            parts.append("%g: %s" % (r["error_level_rel_l2"], "%s h %g (%.3g s/s)" % (
                r["variant"], r["h"], r["cost_s_per_sim_s"]) if r["variant"] != "none reaches it" else "none"))
    findings.append("%s, cheapest per error level: %s" % (s, "; ".join(parts)))
n_agree = sum(1 for r in agree if r["agree"] == "yes")
n_border = sum(1 for r in agree if r["agree"] == "no" and r["borderline"] == "yes")
figures[0]["finding"] = " | ".join(findings) + (
    ". wavetank advise (prediction from each model's dispersion relation, no run) picks the measured cheapest in "
    "%d of %d scene/grid/level cases; %d differ at a borderline error" % (n_agree, len(agree), n_border))
# diffraction: |eta| / A_0 around the cylinder and behind it, each model at its
# finest grid against MacCamy-Fuchs, one column per k a
dpath = os.path.join(d, "diffraction_profile.csv")
dif = csv_rows(read_csv(dpath)) if os.path.exists(dpath) else []
dscenes = list(dict.fromkeys(r["scene"] for r in dif))
if dscenes:
    fig, axes = plt.subplots(2, len(dscenes), figsize=(5.4 * len(dscenes), 7.6), constrained_layout=True,
                             squeeze=False)
    worst = []
    for col, s in enumerate(dscenes):
        rs = [r for r in dif if r["scene"] == s]
        ka = rs[0]["ka"]
        for row, where in enumerate(("ring", "behind")):
            ax = axes[row][col]
            ex = sorted({(r["coord"], r["maccamy_fuchs"]) for r in rs if r["where"] == where})
            scale = 180 / np.pi if where == "ring" else 1.0
            ax.plot([c * scale for c, _ in ex], [e for _, e in ex], "k-", lw=2, label="MacCamy-Fuchs")
            for q, v in enumerate(variants):
                vr = [r for r in rs if r["variant"] == v]
                if not vr:
                    continue
                hmin = min(r["h"] for r in vr)
                pts = sorted([r for r in vr if r["h"] == hmin and r["where"] == where], key=lambda r: r["coord"])
                ax.plot([r["coord"] * scale for r in pts], [r["amplitude_over_incident"] for r in pts], "o-",
                        ms=2.5, color="C%d" % q, label="%s, h %g m" % (v, hmin))
                if where == "ring":
                    err = max(abs(r["amplitude_over_incident"] - r["maccamy_fuchs"]) for r in pts)
                    worst.append("%s k a %.2f %s h %g: %.3g" % (s, ka, v, hmin, err))
            ax.set_title("%s (k a %.2f): %s" % (s, ka, "ring r = a + lambda/4" if where == "ring" else
                                                  "line behind the cylinder"), fontsize=8)
            ax.set_xlabel("theta (degrees; 0 behind, 180 in front)" if where == "ring" else
                          "distance behind the centre (m)")
            ax.set_ylabel("|eta| / A_0")
            ax.legend(fontsize=6)
    fig.suptitle("Diffraction by a reflecting cylinder: harmonic amplitude over the last two periods, finest grid "
                 "of each model", fontsize=8)
    footer(fig, meta)
    save(fig, d, "diffraction")
    figures.append({"file": "diffraction.png",
                    "finding": "largest |A/A_0 - |eta_MF|| on the ring, finest grid: " + "; ".join(worst)})

refused = sorted({(r["scene"], r["variant"], r["status"], r["reason"]) for r in rows if r["status"] != "completed"})
claims = []
for s in scenes:
    best = min((r for r in ran if r["scene"] == s), key=lambda r: r["err_rel_l2"], default=None)
    if best:
        claims.append({"claim": "The most accurate model on %s" % s, "paper": "-",
                       "measured": "%s at h %g: error %.3g (RMS %.3g m), %.3g s per simulated s" % (
                           best["variant"], best["h"], best["err_rel_l2"], best["err_rms_m"],
                           best["cost_s_per_sim_s"]),
                       # the error's definition and reference are the scene's (models.csv error_against)
                       "against": "%s; %s, dt %.3g (%s), double, 1 thread" % (
                           best["error_against"], best["integrator"], best["dt"], best["step_rule"])})
for s, v, st, why in refused:
    claims.append({"claim": "%s cannot run %s" % (v, s), "paper": "-", "measured": st, "against": why})
if sponge:
    figures.append(sponge)
write_report(d, {"title": "Models: which model a scene needs", "figures": figures, "claims": claims})
print("models plots written")
