"""The models experiment's absorbing-edge figure (sponge.csv, experiments/
models/sponge.hpp): the reflection coefficient |R| of each model's sponge
layer against its width in wavelengths of water, per grid step, and the
finding computed from the same rows."""
import os

import numpy as np
from plot_style import csv_rows, footer, plt, read_csv, save


def sponge_figure(d, meta):
    """Draws sponge_reflection.png; returns its figure entry for report.json
    (None when the run has no sponge.csv)."""
    path = os.path.join(d, "sponge.csv")
    if not os.path.exists(path):
        return None
    rows = csv_rows(read_csv(path))
    ok = [r for r in rows if r["status"] == "completed"]
    hs = sorted({r["h"] for r in ok}, reverse=True)
    variants = list(dict.fromkeys(r["variant"] for r in ok))
    fig, ax = plt.subplots(figsize=(6.4, 4.4), constrained_layout=True)
    for q, v in enumerate(variants):
        for hi, h in enumerate(hs):
            pts = sorted([r for r in ok if r["variant"] == v and r["h"] == h], key=lambda r: r["width_wavelengths"])
            if pts:
                ax.semilogy([r["width_wavelengths"] for r in pts], [r["r_abs"] for r in pts],
                            "o-" if hi == len(hs) - 1 else "s--", color="C%d" % q, ms=4,
                            label="%s, h %g m (%s)" % (v, h, pts[0]["integrator"]))
    ax.set_xlabel("sponge width / water wavelength at the period")
    ax.set_ylabel("|R| = |reflected| / |incident| (two-wave fit)")
    first = rows[0] if rows else {}
    ax.set_title("absorbing edge: damping rate %g /s at the wall, ramp (1 - dist/w)^2" % first.get("sponge_rate", np.nan),
                 fontsize=8)
    ax.legend(fontsize=6)
    footer(fig, meta)
    save(fig, d, "sponge_reflection")
    parts = []
    finest = hs[-1] if hs else None
    for v in variants:
        pts = sorted([r for r in ok if r["variant"] == v and r["h"] == finest], key=lambda r: r["width_wavelengths"])
        if pts:
            parts.append("%s |R| %s" % (v, ", ".join("%.3g at %g" % (r["r_abs"], r["width_wavelengths"]) for r in pts)))
    others = sorted({(r["variant"], r["status"], r["reason"].split(" (")[0]) for r in rows if r["status"] != "completed"})
    worst_k = max((abs(r["k_fit"] - r["k_model"]) / r["k_model"] for r in ok), default=np.nan)
    worst_res = max((r["fit_residual"] for r in ok), default=np.nan)
    finding = ("Sponge layers, a wave train of period %g s into the east edge, h %g m (width in water wavelengths): %s. "
               "Method: the harmonic amplitude along the channel split into incident and reflected plane waves; "
               "the fitted k equals each model's own k(omega) within %.2g (relative) and the two waves leave at most "
               "%.2g of the field. Not measured: %s." % (
                   ok[0]["period_s"] if ok else np.nan, finest if finest else np.nan,
                   "; ".join(parts), worst_k, worst_res,
                   "; ".join("%s (%s: %s)" % o for o in others) if others else "none"))
    return {"file": "sponge_reflection.png", "finding": finding}
