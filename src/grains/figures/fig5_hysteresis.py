"""Fig. 5 (fig:hysteresis), simulated branch: V / V_max per amplitude step of the measured cycle, up
then down, pooled over the packings swept (:func:`grains.analysis.hysteresis.loop`); error bars are
the standard deviation over the pulses of a step (N per packing), thin lines each packing's mean."""

from __future__ import annotations

import numpy as np

from grains.figures import style

BRANCHES = ((1, "^", "increasing $P_{DEM}$"), (0, "v", "decreasing $P_{DEM}$"))


def draw_cycle(ax, loop):
    """Mean V / V_max per step against P_DEM, up triangles going up, down triangles coming down, error
    bars the sd over the pulses; each packing's branches as thin lines when there are several."""
    P, V, sd, branch = (loop[k].values for k in ("P_DEM_step", "V_norm_mean", "V_norm_sd", "branch"))
    lines = style.branch_lines(branch)
    n_seeds = loop.sizes["seed"]
    for flag, marker, text in BRANCHES:
        color = style.UNJAMMED if flag else style.JAMMED
        if n_seeds > 1:
            for V_seed in loop.V_norm_seed.values:
                ax.plot(P[lines[flag]], V_seed[lines[flag]], color=color, linewidth=0.4, alpha=0.35)
        ax.plot(P[lines[flag]], V[lines[flag]], color=color, linewidth=0.8)
        on = branch == flag
        ax.errorbar(P[on], V[on], yerr=sd[on], marker=marker, markersize=4, mfc="none", color=color,
                    linestyle="none", capsize=1.5, label=text)
    ax.set_ylim(-0.05, 1.1)
    cycles = int(loop.cycles)
    which = f"cycle {cycles} of {cycles}" if cycles > 1 else "one cycle"
    packings = f"{n_seeds} packings" if n_seeds > 1 else "1 packing"
    ax.legend(frameon=False, loc="upper left", title_fontsize=6,
              title=f"DEM, N = {int(loop.N)} pulses per step, {packings}, {which}")
    ax.text(0.03, 0.6, _loop_text(loop), transform=ax.transAxes, ha="left", va="top", fontsize=6)
    return style.label(ax, x="$P_{DEM}$", y="$V / V_{max}$")


def _loop_text(loop) -> str:
    """P+ and P- (phi = 1/2 on each branch) and the signed loop areas, +- their standard error
    between packings when there are several."""
    def fmt(value):
        return f"{value:.2f}" if np.isfinite(value) else "none"

    def area(name):
        sem = float(loop[f"{name}_sem"])
        return f"{float(loop[name]):.2f}" + (f" $\\pm$ {sem:.2f}" if np.isfinite(sem) else "")
    return (f"$\\phi = 1/2$: $P^+$ = {fmt(float(loop.P_plus))}, $P^-$ = {fmt(float(loop.P_minus))}\n"
            f"$\\int(\\phi_\\downarrow - \\phi_\\uparrow)\\,dP_{{DEM}}$ = {area('area_phi')}\n"
            f"$\\int(V_\\downarrow - V_\\uparrow)/V_{{max}}\\,dP_{{DEM}}$ = {area('area_V')}")


def build(loop):
    fig, ax = style.figure(width="column")
    draw_cycle(ax, loop)
    return fig
