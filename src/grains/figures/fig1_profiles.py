"""Fig. 1(b), bottom: theoretical profiles P(x,0,0) / P_max and P(0,0,z) / P_max, Eqs. (Px) and (Pz)."""

from __future__ import annotations

from grains.figures import style


def _draw_profile(ax, coord, P, edges):
    ax.plot(coord.values * 1e3, P.values, color=style.UNJAMMED)
    level = float(P.level)
    lo, hi = (float(e) * 1e3 for e in edges)
    ax.axhline(level, color="0.5", linestyle=":", linewidth=0.8)
    for e in (lo, hi):
        ax.axvline(e, color="0.5", linestyle="--", linewidth=0.6)
    ax.text(0.5 * (lo + hi), 0.35, f"{hi - lo:.2f} mm", ha="center", va="center", fontsize=6)
    ax.set_ylim(-0.3, 1.1)
    ax.set_xlim(coord.values[0] * 1e3, coord.values[-1] * 1e3)
    return style.label(ax, x=style.axis_text(f"${coord.attrs['long_name']}$", "mm"),
                       y=P.attrs["long_name"].replace(", 0, 0", "").replace("0, 0, ", ""))


def draw_lateral(ax, ds):
    """P(x,0,0) / P_max against x [mm]; dashed lines at the -3 dB edges, the width written between them."""
    return _draw_profile(ax, ds.x, ds.Px, ds.x_edge.values)


def draw_axial(ax, ds):
    """P(0,0,z) / P_max against z [mm]; dashed lines at the -3 dB edges, the depth written between them."""
    return _draw_profile(ax, ds.z, ds.Pz, ds.z_edge.values)


def build(ds):
    fig, (ax_x, ax_z) = style.figure(width="column", cols=2, aspect=0.85)
    draw_lateral(ax_x, ds)
    draw_axial(ax_z, ds)
    return fig
