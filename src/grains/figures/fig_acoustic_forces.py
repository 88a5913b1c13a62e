"""Sec. II.C orders of magnitude: radiation, streaming-inertia and streaming-drag forces on a grain vs P."""

from __future__ import annotations

from grains import units
from grains.figures import style

CURVES = (("F_rad_mg", "radiation, $\\Pi_{rad}\\pi r^2$", style.UNJAMMED, "-"),
          ("F_drag_mg", "streaming drag", style.JAMMED, "--"),
          ("F_inertia_mg", "streaming inertia", style.JAMMED, ":"))


def draw_forces(ax, ds):
    """The three forces in grain weights against P [MPa], log-log; one grain weight as a grey line."""
    P_MPa = ds.P.values * 1e-6
    for name, text, color, linestyle in CURVES:
        ax.loglog(P_MPa, ds[name].values, color=color, linestyle=linestyle, label=text)
    ax.axhline(1.0, color="0.6", linewidth=0.6)
    ax.legend(frameon=False, loc="lower right")
    return style.label(ax, x=style.axis_text("acoustic pressure amplitude at focus, $P$", "MPa"),
                       y=style.axis_text("force on one grain", units.FORCE))


def build(ds):
    fig, ax = style.figure(width="column")
    draw_forces(ax, ds)
    return fig
