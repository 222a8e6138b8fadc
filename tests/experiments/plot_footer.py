#!/usr/bin/env python3
"""The provenance footer of experiments/common/plot_style.py lies under every
axes of a saved figure, their tick and axis labels included, for each way the
experiments lay out a figure: constrained layout (which re-lays the figure
out when it is drawn, and moved the axis labels onto a footer placed before
that), tight_layout, and none. The extents are those of the saved figure (the
renderer of the last savefig), in display units.

usage: plot_footer.py SRC WORK"""
import os
import shutil
import sys

SRC, WORK = sys.argv[1:3]
sys.path.insert(0, os.path.join(SRC, "experiments", "common"))
from plot_style import footer, plt, save  # noqa: E402

META = {"provenance": {"git_revision": "0123456789abcdef", "compiler": "GNU", "cpu": "cpu", "date_utc": "now"}}
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
failures = []


def figure(layout):
    kw = {"constrained_layout": True} if layout == "constrained" else {}
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.5), **kw)
    for ax in axes.flat:
        ax.plot([0, 50], [0, 50])
        ax.set_xlabel("x (grid units)")
        ax.set_ylabel("y")
    fig.suptitle("a title")
    if layout == "tight":
        fig.tight_layout()
    return fig


for layout in ("constrained", "tight", "none"):
    fig = figure(layout)
    footer(fig, META)
    save(fig, WORK, "footer_" + layout)
    r = fig.canvas.get_renderer()
    feet = [t for t in fig.texts if t.get_text().startswith("wavetank 0123456789ab")]
    if len(feet) != 1:
        failures.append("%s: %d footers drawn" % (layout, len(feet)))
        continue
    fb = feet[0].get_window_extent(r)
    for k, ax in enumerate(fig.axes):
        ab = ax.get_tightbbox(r)
        if fb.y1 > ab.y0:  # the footer's top above the lowest label of this axes
            failures.append("%s: footer top %.1f above axes %d's bottom %.1f (its labels)" % (layout, fb.y1, k, ab.y0))
    if not os.path.exists(os.path.join(WORK, "footer_" + layout + ".png")):
        failures.append("%s: no PNG written" % layout)

for f in failures:
    print("FAILED:", f)
print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
