"""Fig. 8 (fig:model): (a) intermittent sequence of the two-state model at constant sigma_p;
(b) hysteresis cycle averaged over realizations, with one realization in an inset."""

from __future__ import annotations

from grains.figures import style

BRANCHES = ((1, "^", "increasing $\\sigma_p$"), (0, "v", "decreasing $\\sigma_p$"))


def draw_sequence(ax, series, realization: int = 0):
    """m_i against pulse number i for one realization of the constant-sigma_p protocol."""
    m = series.m.sel(realization=realization)
    ax.step(series.pulse, m, where="mid", color=style.UNJAMMED, linewidth=0.6)
    ax.set_ylim(-0.1, 1.1)
    ax.set_yticks([0, 1])
    ax.set_xlim(series.pulse.values[0], series.pulse.values[-1])
    unit = style.unit_text(style.unit_of(series.sigma_p))
    ax.set_title(f"$\\sigma_p$ = {float(series.sigma_p):g} {unit}", loc="right")
    return style.label(ax, x=series.pulse, y="$m_i$")


def _draw_branches(ax, sigma_p, phi, branch, markersize):
    for flag, marker, text in BRANCHES:
        on = branch == flag
        color = style.UNJAMMED if flag == 1 else style.JAMMED
        ax.plot(sigma_p[on], phi[on], marker=marker, markersize=markersize, color=color, linewidth=0.6,
                label=text)


def draw_cycle(ax, cycle, realization: int = 0):
    """Mean fraction of fluidizing pulses per step against sigma_p, both branches; inset: one realization."""
    sigma_p, branch = cycle.sigma_p.values, cycle.branch.values
    _draw_branches(ax, sigma_p, cycle.phi.values, branch, markersize=3)
    ax.set_ylim(-0.05, 1.05)
    ax.legend(frameon=False, loc="lower right", title=f"mean of {cycle.sizes['realization']} realizations",
              title_fontsize=6)
    inset = ax.inset_axes([0.16, 0.5, 0.36, 0.36])
    _draw_branches(inset, sigma_p, cycle.phi_step.sel(realization=realization).values, branch, markersize=1.5)
    inset.set_ylim(-0.1, 1.1)
    inset.tick_params(labelsize=5)
    inset.text(0.04, 0.9, "one realization", transform=inset.transAxes, fontsize=5, va="top")
    return style.label(ax, x=cycle.sigma_p, y="fraction fluidized")


def build(series, cycle, sequence_realization: int = 0, cycle_realization: int = 0):
    fig, (ax_a, ax_b) = style.figure(width="column", rows=2, aspect=0.55)
    draw_sequence(ax_a, series, sequence_realization)
    draw_cycle(ax_b, cycle, cycle_realization)
    style.panel_letters(fig, "ab", axes=[ax_a, ax_b])
    return fig
