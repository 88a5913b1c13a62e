"""Fig. 5 (fig:hysteresis), simulated branch: V / V_max per amplitude step, up then down; error bars
are the standard deviation over the N pulses of a step."""

from __future__ import annotations

from grains.figures import style

BRANCHES = ((1, "^", "increasing $P_{DEM}$"), (0, "v", "decreasing $P_{DEM}$"))


def draw_cycle(ax, sweep):
    """Mean V / V_max per step against P_DEM, up triangles going up, down triangles coming down (the
    line of the decreasing branch starts at the top step), error bars the sd over the N pulses."""
    P, V, sd, branch = (sweep[k].values for k in ("P_DEM_step", "V_norm_mean", "V_norm_sd", "branch"))
    up = branch == 1
    top = int(sweep.sizes["step"] - 1 - (~up).sum())
    for flag, marker, text in BRANCHES:
        on = branch == flag
        color = style.UNJAMMED if flag else style.JAMMED
        line = on.copy()
        if not flag:
            line[top] = True
        ax.plot(P[line], V[line], color=color, linewidth=0.6)
        ax.errorbar(P[on], V[on], yerr=sd[on], marker=marker, markersize=4, mfc="none", color=color,
                    linestyle="none", capsize=1.5, label=text)
    ax.set_ylim(-0.05, 1.1)
    ax.legend(frameon=False, loc="upper left", title=f"DEM, N = {int(sweep.N)} pulses per step",
              title_fontsize=6)
    return style.label(ax, x="$P_{DEM}$", y="$V / V_{max}$")


def build(sweep):
    fig, ax = style.figure(width="column")
    draw_cycle(ax, sweep)
    return fig
