"""Fig. 2 (fig:dem): (a) the initial packing; (b) the focused force field f(x, y, z) in dB."""

from __future__ import annotations

import json

import numpy as np
from matplotlib.collections import EllipseCollection

from grains import units
from grains.figures import style


def draw_packing(ax, packing):
    """The grains seen along x (projection on the y-z plane), shaded by depth: nearer grains darker."""
    x, r = packing.x.values, packing.radius.values
    order = np.argsort(-x[:, 0])  # far (large x) first, near grains drawn on top
    depth = (x[order, 0] - x[:, 0].min()) / max(np.ptp(x[:, 0]), 1e-9)
    colors = [(0.15 + 0.6 * d, 0.25 + 0.55 * d, 0.55 + 0.4 * d) for d in depth]
    ax.add_collection(EllipseCollection(2 * r[order], 2 * r[order], np.zeros(len(r)), units="xy",
                                        offsets=x[order][:, 1:], offset_transform=ax.transData,
                                        facecolors=colors, edgecolors="k", linewidths=0.1))
    try:
        box_y = float(json.loads(packing.attrs["params"])["dem"]["box"]["L_y"])
    except (KeyError, ValueError):
        box_y = float(np.ptp(x[:, 1]) + 2 * r.max())
    ax.set_xlim(-0.5 * box_y, 0.5 * box_y)
    ax.set_ylim(0.0, x[:, 2].max() + 2 * r.max())
    ax.set_aspect("equal")
    return style.label(ax, x=style.axis_text("$y$", units.LENGTH), y=style.axis_text("$z$", units.LENGTH))


def draw_force_field(ax, field, floor_db: float = -30.0):
    """f / F on the plane x = 0 in dB, clipped at floor_db."""
    im = ax.pcolormesh(field.y, field.z, np.maximum(field.f_dB_x0, floor_db), cmap="inferno", vmin=floor_db,
                       vmax=0.0, shading="nearest", rasterized=True)
    ax.set_aspect("equal")
    ax.figure.colorbar(im, ax=ax, label=style.axis_text("$f / F$", "dB", reduced=False), shrink=0.8)
    return style.label(ax, x=style.axis_text("$y$", units.LENGTH), y=style.axis_text("$z$", units.LENGTH))


def build(packing, field):
    fig, (ax_a, ax_b) = style.figure(width="column", cols=2, aspect=0.9)
    draw_packing(ax_a, packing)
    draw_force_field(ax_b, field)
    ax_b.set_ylim(ax_a.get_ylim())
    style.panel_letters(fig, "ab", axes=[ax_a, ax_b])
    return fig
