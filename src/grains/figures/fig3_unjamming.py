"""Fig. 3(e-h) (fig:unjamming), simulated half: (e-g) pulse-averaged velocity fields in the focal plane
with the fluidized region outlined; (h) V_f / V_tot against time, one curve per amplitude."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import LogNorm

from grains import units
from grains.figures import style

FLUIDIZED_LEVEL = 0.5  # outline: cells whose grains were counted in V_f during more than half the frames
# bottom of the logarithmic speed scale [sqrt(g d)]: on the paper's scene the pulse-averaged speeds span
# 1e-5 (far from the focus at P_DEM = 6) to 3 (at the focus at 15), the recirculation around the
# focus 1e-3 to 1e-1: a linear scale showed only the focus
SPEED_FLOOR = 1.0e-3


def draw_velocity_field(ax, single, vmax=None, top=None):
    """Speed of the pulse-averaged velocity (colour, logarithmic from :data:`SPEED_FLOOR`: slower is
    white), its direction (arrows), fluidized region (red line)."""
    speed = single.speed.values
    vmax = np.nanmax(speed) if vmax is None else vmax
    colours = LogNorm(vmin=SPEED_FLOOR, vmax=max(vmax, 10.0 * SPEED_FLOOR), clip=True)
    im = ax.pcolormesh(single.y, single.z, speed, cmap="Greys", norm=colours, shading="nearest", rasterized=True)
    Y, Z = np.meshgrid(single.y.values, single.z.values)
    norm = np.where(speed > 0.05 * vmax, speed, np.nan)  # directions only where the grains move
    ax.quiver(Y, Z, single.u_y.values / norm, single.u_z.values / norm, color="tab:blue", angles="xy",
              scale_units="xy", scale=1.4, width=0.006, headwidth=3, pivot="mid")
    frac = np.nan_to_num(single.fluidized_fraction.values, nan=0.0)
    if frac.max() > FLUIDIZED_LEVEL:
        ax.contour(single.y, single.z, frac, levels=[FLUIDIZED_LEVEL], colors=style.UNJAMMED, linewidths=1.0)
    ax.set_ylim(0.0, pile_top(single) if top is None else top)
    ax.set_aspect("equal")
    ax.set_title(f"$P_{{DEM}}$ = {float(single.P_DEM):g}", loc="right")
    style.label(ax, x=style.axis_text("$y$", units.LENGTH), y=style.axis_text("$z$", units.LENGTH))
    return im


def pile_top(single) -> float:
    """Top of the highest occupied cell of the focal plane [d]."""
    occupied = single.samples.values.sum(axis=1) > 0
    return float(single.z.values[occupied].max() + 0.5 * (single.z.values[1] - single.z.values[0]))


COLORS = ("0.5", style.JAMMED, style.UNJAMMED, "k")


def draw_volume_trace(ax, singles):
    """V_f / V_tot against time since switch-on, bottom to top by amplitude; dotted line at switch-off."""
    for k, single in enumerate(sorted(singles, key=lambda s: float(s.P_DEM))):
        ax.plot(single.time, single.V_f, color=COLORS[k % len(COLORS)], label=f"$P_{{DEM}}$ = {float(single.P_DEM):g}")
    ax.axvline(float(singles[0].T_on), color="0.5", linestyle=":", linewidth=0.8)
    ax.set_ylim(bottom=0.0)
    ax.legend(frameon=False, loc="upper right")
    return style.label(ax, x=style.axis_text("$t$ from switch-on", units.TIME), y="$V_f / V_{tot}$")


def build(singles):
    singles = sorted(singles, key=lambda s: float(s.P_DEM))
    n = len(singles)
    fig, axes = style.figure(width="page", cols=n + 1, aspect=0.34 * (n + 1))
    vmax = max(float(np.nanmax(s.speed.values)) for s in singles)
    top = max(pile_top(s) for s in singles)
    for ax, single in zip(axes[:-1], singles):
        im = draw_velocity_field(ax, single, vmax, top)
    fig.colorbar(im, ax=list(axes[:-1]), location="bottom", shrink=0.5,
                 label=style.axis_text("pulse-averaged speed", units.VELOCITY),
                 aspect=40)
    draw_volume_trace(axes[-1], singles)
    letters = "efgh" if n == 3 else "abcdefghij"[: n + 1]
    style.panel_letters(fig, letters, axes=list(axes))
    return fig
