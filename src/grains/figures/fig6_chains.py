"""Fig. 6 (fig:chains): (a) force chains across the focal plane x = 0 of a packing at rest; (b) mean
pressure map <Pi>, over x and rest states, with the trajectories of the most compressive principal axis."""

from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle

from grains import units
from grains.analysis import trajectories
from grains.figures import style

BAR_WIDTH = 0.06  # colour bar of (b), in fractions of the map's width
MAP_WIDTH = 1.0  # width of one map [in]: the column less the y labels, tick labels and (b)'s colour bar
FRAME = 0.75  # two-line title, x tick labels and x label above and below a map [in]
MAX_WIDTH = 2.5  # line width of the largest normal force [pt]
PHI_MIN = 0.3  # stress trajectories only inside the packing (mean packing fraction above this)
LINE_SPACING = 0.6  # distance between stress trajectories [d]


def draw_chains(ax, chains):
    """Grain sections as circles, contacts as centre-to-centre segments of width proportional to f_n."""
    circles = [Circle((y, z), r) for y, z, r in zip(chains.y_g.values, chains.z_g.values, chains.r_g.values)]
    ax.add_collection(PatchCollection(circles, facecolor="0.92", edgecolor="0.6", linewidth=0.3))
    segments = np.stack([np.stack([chains.y_i, chains.z_i], -1), np.stack([chains.y_j, chains.z_j], -1)], 1)
    f_n = chains.f_n.values
    widths = MAX_WIDTH * f_n / f_n.max() if f_n.size else []
    ax.add_collection(LineCollection(segments, linewidths=widths, colors=style.UNJAMMED, capstyle="round"))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(f"plane $x$ = {float(chains.x0):g}\none state", loc="right")
    return _label_yz(ax)


def draw_pressure(ax, mean):
    """<Pi>(y, z) in linear colour levels and the trajectories of the most compressive axis, traced on
    the headless axis (analysis.trajectories: no seam where an orientation of the field would flip)."""
    mesh = ax.pcolormesh(mean.y, mean.z, mean.Pi, cmap="viridis", shading="nearest", rasterized=True)
    bar = ax.inset_axes([1.04, 0.0, BAR_WIDTH, 1.0])  # in axes fractions: the bar is the map's height
    ax.figure.colorbar(mesh, cax=bar,
                       label=style.axis_text("$\\langle\\Pi\\rangle$", style.unit_of(mean.Pi, units.STRESS)))
    norm = np.hypot(mean.u_y, mean.u_z).values
    norm[(norm == 0) | (mean.phi.values < PHI_MIN)] = np.nan
    lines = trajectories.stress_trajectories(mean.y.values, mean.z.values, mean.u_y.values / norm,
                                             mean.u_z.values / norm, spacing=LINE_SPACING)
    ax.add_collection(LineCollection(lines, colors="k", linewidths=0.5))
    ax.set_aspect("equal")
    # two short lines: one line ran wider than the map, into the panel letter
    ax.set_title(f"$P_{{DEM}}$ = {float(mean.P_DEM):g}\n{int(mean.n_rest)} states", loc="right")
    return _label_yz(ax)


def _label_yz(ax):
    return style.label(ax, x=style.axis_text("$y$", units.LENGTH), y=style.axis_text("$z$", units.LENGTH))


def map_height(mean) -> float:
    """Figure height [in] that fits two maps of the (y, z) extent of ``mean`` side by side in a column."""
    cells = [float(np.ptp(c.values)) + (float(c.values[1] - c.values[0]) if c.size > 1 else 1.0)
             for c in (mean.y, mean.z)]
    return MAP_WIDTH * cells[1] / max(cells[0], 1e-9) + FRAME


def build(chains, mean):
    # two equal-aspect maps side by side: the figure's height is the maps' height, their width times the
    # z / y extent of the map, plus the titles and the tick labels
    fig, (ax_a, ax_b) = style.figure(width="column", cols=2, aspect=2 * map_height(mean) / style.COLUMN)
    draw_chains(ax_a, chains)
    draw_pressure(ax_b, mean)
    ax_a.set_xlim(ax_b.get_xlim())                                 # the same (y, z) window
    ax_a.set_ylim(ax_b.get_ylim())
    style.panel_letters(fig, "ab", axes=[ax_a, ax_b])
    return fig
