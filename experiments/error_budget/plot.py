"""error_budget plots: the budget (each part's L2 and max height error in
metres, beside the total and the water surface's own size) and the order
panels (each part's error against its refinement variable, with the fitted
slope; the nonlinearity part also against dt and h, where it should not
depend on either). Writes report.json with the findings and the budget table, computed
from budget.csv, convergence.csv and meta.json."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import numpy as np  # noqa: E402
from plot_style import csv_rows, footer, out_dir, plt, read_csv, read_meta, save, write_report  # noqa: E402

d = out_dir()
meta = read_meta(d)
rows = {r["component"]: r for r in csv_rows(read_csv(os.path.join(d, "budget.csv")))}
conv = read_csv(os.path.join(d, "convergence.csv"))
parts = ["nonlinearity", "time_stepping", "lattice", "model"]
nl_disc = ["nonlinearity_in_dt", "nonlinearity_in_h"]  # the nonlinearity part against the discretisation
label = {"nonlinearity": "nonlinearity\n(A vs A/2)", "time_stepping": "time stepping\n(scheme vs lattice)",
         "lattice": "lattice\n(lattice vs membrane)", "model": "model\n(membrane vs water)",
         "total": "total\n(simulation vs water)"}
var_label = {"amplitude_m": "hump amplitude A (m)", "dt_s": "time step dt (s)", "h_m": "grid step h (m)"}
mp = meta["mapping"]

fig = plt.figure(figsize=(12, 7), constrained_layout=True)
gs = fig.add_gridspec(2, 3)
ax = fig.add_subplot(gs[0, :])
names = parts + ["total"]
x = np.arange(len(names))
l2 = [rows[n]["error_l2_m"] for n in names]
mx = [rows[n]["error_max_m"] for n in names]
ax.bar(x - 0.2, l2, 0.4, label="L2 (RMS over the grid)", color=["C0"] * len(parts) + ["0.3"])
ax.bar(x + 0.2, mx, 0.4, label="max over the grid", color=["C1"] * len(parts) + ["0.6"])
for q, n in enumerate(names):
    ax.annotate("%.2g m" % rows[n]["error_l2_m"], (q - 0.2, rows[n]["error_l2_m"]), textcoords="offset points",
                xytext=(0, 3), ha="center", fontsize=7)
ax.axhline(meta["water_l2_m"], color="k", ls="--", lw=1, label="the water surface itself (L2)")
ax.set_yscale("log")
ax.set_xticks(x)
ax.set_xticklabels([label[n] for n in names], fontsize=8)
ax.set_ylabel("height error at t_end (m)")
ax.legend(fontsize=7)
ax.set_title("Error budget at the scene's own amplitude, dt and grid (%d x %d)" % (
    meta["scene"]["grid"]["nx"], meta["scene"]["grid"]["ny"]))
for q, (comp, colour) in enumerate((("time_stepping", "C2"), ("lattice", "C3"), ("nonlinearity", "C4"))):
    a = fig.add_subplot(gs[1, q])
    series = [comp] + {"time_stepping": ["nonlinearity_in_dt"], "lattice": ["model", "nonlinearity_in_h"]}.get(comp, [])
    for c, col in zip(series, (colour, "C5" if comp == "lattice" else "C4", "C4")):
        k = conv["component"] == c
        v, e = conv["value"][k], conv["error_l2_m"][k]
        name = "nonlinearity" if c in nl_disc else c.replace("_", " ")
        a.loglog(v, e, "s--" if c in nl_disc else "o-", color=col,
                 label="%s: order %.2f +- %.1g" % (name, rows[c]["order"], rows[c]["order_se"]))
        a.loglog(v, e[0] * (v / v[0]) ** rows[c]["order"], ":", color=col, lw=1)
    a.xaxis.set_minor_formatter(plt.NullFormatter())  # the decade labels only: minor ones overlap
    a.set_xlabel(var_label[rows[comp]["order_in"]])
    a.set_ylabel("L2 height error (m)")
    a.legend(fontsize=7)
    a.set_title("Order in %s" % {"dt_s": "dt", "h_m": "h", "amplitude_m": "amplitude"}[rows[comp]["order_in"]])
fig.suptitle("Pre-tensioned spring-mass lattice (s = %g) mapped to water %g m deep: %.4g m per h, %.4g s per time "
             "unit (fit on %g - %g m wavelengths); symplectic Euler; t_end = %.3g s" % (
                 meta["scene"]["model"]["s"], mp["depth_m"], mp["metres_per_h"], mp["seconds_per_unit"],
                 mp["fit_band_m"][0], mp["fit_band_m"][1], meta["t_end_s"]), fontsize=8)
footer(fig, meta)
save(fig, d, "error_budget")

largest = max(parts, key=lambda n: rows[n]["error_l2_m"])
cols = ["component", "compares", "L2 (m)", "max (m)", "of water's L2", "order", "in"]
table = [[n, rows[n]["compares"], "%.3g" % rows[n]["error_l2_m"], "%.3g" % rows[n]["error_max_m"],
          "%.3g" % rows[n]["rel_l2_of_water"],
          ("%.3f +- %.3f" if n in nl_disc else "%.2f +- %.2f") % (rows[n]["order"], rows[n]["order_se"])
          if n in parts + nl_disc else "-",
          rows[n]["order_in"] if n in parts + nl_disc else "-"]
         for n in parts + nl_disc + ["total", "unmatched_damping"]]
rep = {
    "title": "Error budget of the pre-tensioned scene mapped to water",
    "figures": [
        {"file": "error_budget.png",
         "finding": "Against linear water %g m deep the simulation is %.3g m (L2) off, %.3g of the surface's own L2, "
                    "%.2g of the sum of its parts' sizes (they partly cancel: each is a phase error, of either sign); "
                    "the largest part is the %s (%.3g m), then %s. Orders: time stepping %.2f in dt, lattice %.2f in "
                    "h, model %.2f in h (it does not vanish with refinement), nonlinearity %.2f in the amplitude and "
                    "%.3f +- %.3f in dt (%s), %.3f +- %.3f in h (%s): %s. "
                    "Left undamped, the water reference would differ from the exact lattice by %.3g m instead of "
                    "%.3g m." % (
                        mp["depth_m"], rows["total"]["error_l2_m"], rows["total"]["rel_l2_of_water"],
                        rows["total"]["error_l2_m"] / meta["sum_of_parts_l2_m"],
                        largest.replace("_", " "), rows[largest]["error_l2_m"],
                        ", ".join("%s %.3g m" % (n.replace("_", " "), rows[n]["error_l2_m"])
                                  for n in sorted(parts, key=lambda n: -rows[n]["error_l2_m"])[1:]),
                        rows["time_stepping"]["order"], rows["lattice"]["order"], rows["model"]["order"],
                        rows["nonlinearity"]["order"],
                        rows["nonlinearity_in_dt"]["order"], rows["nonlinearity_in_dt"]["order_se"],
                        rows["nonlinearity_in_dt"]["compares"].replace("the nonlinearity part at", "measured at"),
                        rows["nonlinearity_in_h"]["order"], rows["nonlinearity_in_h"]["order_se"],
                        rows["nonlinearity_in_h"]["compares"].replace("the nonlinearity part at", "measured at"),
                        "an amplitude effect, independent of the discretisation (both slopes within 0.5 of 0)"
                        if all(abs(rows[c]["order"]) < 0.5 for c in nl_disc) else
                        "it depends on the discretisation (a slope beyond 0.5), not only on the amplitude",
                        meta["undamped_lattice_vs_water_l2_m"],
                        meta["matched_lattice_vs_water_l2_m"])},
    ],
    "tables": [{"caption": "Error budget at t_end, heights in metres (budget.csv; orders from convergence.csv)",
                "columns": cols, "rows": table}],
}
write_report(d, rep)
print("error_budget plots written")
