"""Fig. 2 (fig:dem): (a) the initial packing; (b) the focused force field f(x, y, z) in dB."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr
from matplotlib.collections import EllipseCollection

from grains import units
from grains.figures import style
from grains.io import plain, reduced


def force_field(params, cell: float = 0.1) -> xr.Dataset:
    """f / F on the planes x = 0 (over y, z) and y = 0 (over x, z) of the box, in dB = 10 log10(f / F)
    (a force, like an acoustic intensity, scales as P^2)."""
    fc, box = params.focus, params.box
    x = np.arange(box.lower[0], box.upper[0] + 0.5 * cell, cell)
    y = np.arange(box.lower[1], box.upper[1] + 0.5 * cell, cell)
    z = np.arange(0.0, box.upper[2] + 0.5 * cell, cell)
    g = lambda u, s: -0.5 * (u / s) ** 2 / np.log(10.0) * 10.0  # noqa: E731  10 log10 of a Gaussian factor
    return xr.Dataset(
        {
            "f_dB_x0": (("z", "y"), g(z, fc.sigma_z)[:, None] + g(y, fc.sigma_y)[None, :],
                        plain("focused force f / F on the plane x = 0, 10 log10", "dB")),
            "f_dB_y0": (("z", "x"), g(z, fc.sigma_z)[:, None] + g(x, fc.sigma_x)[None, :],
                        plain("focused force f / F on the plane y = 0, 10 log10", "dB")),
        },
        coords={"x": ("x", x, reduced("x", units.LENGTH)), "y": ("y", y, reduced("y", units.LENGTH)),
                "z": ("z", z, reduced("z, height above the bottom wall", units.LENGTH))},
    )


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
    return style.label(ax, x="y [d]", y="z [d]")


def draw_force_field(ax, field, floor_db: float = -30.0):
    """f / F on the plane x = 0 in dB, clipped at floor_db."""
    im = ax.pcolormesh(field.y, field.z, np.maximum(field.f_dB_x0, floor_db), cmap="inferno", vmin=floor_db,
                       vmax=0.0, shading="nearest", rasterized=True)
    ax.set_aspect("equal")
    ax.figure.colorbar(im, ax=ax, label="f / F [dB]", shrink=0.8)
    return style.label(ax, x="y [d]", y="z [d]")


def build(packing, field):
    fig, (ax_a, ax_b) = style.figure(width="column", cols=2, aspect=0.9)
    draw_packing(ax_a, packing)
    draw_force_field(ax_b, field)
    ax_b.set_ylim(ax_a.get_ylim())
    style.panel_letters(fig, "ab", axes=[ax_a, ax_b], x=-0.02, y=1.1)
    return fig
