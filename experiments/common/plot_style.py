"""Shared plotting style and helpers for every experiment's plot script.

Plots are made from result files alone (CSV, .npy, meta.json)."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

plt.rcParams.update({
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.fontsize": 8,
})


def read_csv(path):
    """A tidy CSV as a dict of column -> numpy array (strings kept as str)."""
    import csv
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    out = {}
    for k in rows[0].keys():
        vals = [r[k] for r in rows]
        try:
            out[k] = np.array([float(v) if v != "" else np.nan for v in vals])
        except ValueError:
            out[k] = np.array(vals, dtype=object)
    return out


def csv_rows(table):
    """The rows of a read_csv table as a list of dicts (column -> value)."""
    n = len(next(iter(table.values()))) if table else 0
    return [{k: table[k][i] for k in table} for i in range(n)]


def write_report(d, report):
    """report.json of the experiment (title, figures with findings, claims)."""
    with open(os.path.join(d, "report.json"), "w") as f:
        json.dump(report, f, indent=2)


def read_meta(d):
    with open(os.path.join(d, "meta.json")) as f:
        return json.load(f)


def footer(fig, meta):
    """Provenance line at the bottom of a figure."""
    p = meta.get("provenance", {})
    txt = "wavetank {}  |  {}  |  {}  |  {}".format(
        str(p.get("git_revision", "?"))[:12], p.get("compiler", "?"), p.get("cpu", "?"), p.get("date_utc", "?"))
    fig._wavetank_footer = txt  # drawn by save(), below everything else on the figure


def _draw_footer(fig):
    """The provenance line under the lowest artist of the figure (tick labels,
    axis labels, colour bars), so it never overlaps them. A layout engine
    (constrained_layout, tight_layout) moves the axes when the figure is
    drawn, so the figure is laid out first, the bottom measured on that
    layout, and the layout then held where it is: savefig would otherwise lay
    it out again and move the axis labels down onto the footer (which lies
    outside the axes, below the figure's edge where needed; bbox_inches="tight"
    keeps it in the saved image)."""
    txt = getattr(fig, "_wavetank_footer", None)
    if not txt:
        return
    fig.draw_without_rendering()  # runs the layout engine, as savefig would
    bb = fig.get_tightbbox(fig.canvas.get_renderer())
    if fig.get_layout_engine() is not None:
        fig.set_layout_engine("none")  # keep the layout just measured
    y0 = bb.y0 / fig.get_figheight()  # inches -> figure fraction (may be below 0)
    fig.text(0.01, y0 - 0.01, txt, fontsize=6, color="0.4", ha="left", va="top")
    fig._wavetank_footer = None


def save(fig, d, name):
    """PNG and SVG side by side (the provenance footer drawn first)."""
    _draw_footer(fig)
    fig.savefig(os.path.join(d, name + ".png"), bbox_inches="tight")
    fig.savefig(os.path.join(d, name + ".svg"), bbox_inches="tight")
    plt.close(fig)


def out_dir():
    if len(sys.argv) != 2:
        sys.exit("usage: plot.py RESULT_DIR")
    return sys.argv[1]


def open_result(*tables):
    """What every plot script starts from: the result directory named on the
    command line, its meta.json and the named CSV tables in it (read_csv), as
    (dir, meta, table, ...)."""
    d = out_dir()
    return (d, read_meta(d)) + tuple(read_csv(os.path.join(d, t)) for t in tables)
