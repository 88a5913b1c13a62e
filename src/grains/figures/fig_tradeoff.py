"""Speed against accuracy: for every quantity the figures show, the error of each setting against the
cost that buys it (a Pareto view), one curve per knob; and the statistical knob, the pulses per
amplitude N. Errors of exactly 0 (the reference itself; the skin, which changes no force) have no
place on a log scale and are drawn on the bottom axis as open markers. A dashed line marks the
largest error of the seed knob, the spread between packings of the same scene: a single packing per
setting cannot resolve errors below it (the collision panels have an exact reference and no such
floor). Infinite errors (a threshold outside the amplitudes) are left out."""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import LogLocator, NullFormatter

from grains.figures import style
from grains.tradeoff.table import QUANTITIES

COST = {
    "collision": ("collision_steps", "steps per collision"),
    "packing": ("packing_cpu_s", style.axis_text("packing CPU", "s")),
    "pulses": ("pulses_cpu_s", style.axis_text("pulse series CPU", "s")),
}
MARKERS = "os^vD<>ph*"
SPREAD = "seed"  # the knob whose errors are the realization spread
TITLES = {
    "e": "restitution $e$ (smallest pair)",
    "t_c": "contact time $t_c$ (smallest pair)",
    "phi_bulk": r"bulk packing fraction",
    "Z_mean": r"coordination $\langle Z\rangle$",
    "overlap_mean": r"mean overlap $\delta / r$",
    "bottom_share": "weight share on the bottom",
    "P_half": r"threshold $P_{1/2}$",
    "C_mean": r"$\langle C\rangle$",
    "dPi_sd": r"sd($\delta\Pi$)",
}


def _log_axes(ax):
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(numticks=4))
        axis.set_minor_formatter(NullFormatter())


def draw_quantity(ax, table, q, colors):
    """Error of quantity q against its cost, one line per knob (points sorted by the knob's value)."""
    long_name, _, kind, stage = QUANTITIES[q]
    cost_var, cost_label = COST[stage]
    err = table[f"{q}_error"].values
    floor = np.nanmin(err[err > 0]) / 3.0 if np.any(err > 0) else 1e-6
    seeds = err[(table.knob.values == SPREAD) & np.isfinite(err)]
    if stage != "collision" and seeds.size and seeds.max() > 0:  # errors below the spread are not resolved
        ax.axhline(seeds.max(), color="0.5", linestyle="--", linewidth=0.6, label="between packings (seed)")
    for i, knob in enumerate(dict.fromkeys(table.knob.values)):
        on = (table.knob.values == knob) & np.isfinite(table[cost_var].values) & np.isfinite(err)
        if not on.any():
            continue
        c, e = table[cost_var].values[on], err[on]
        m = MARKERS[i % len(MARKERS)]
        ax.plot(c, np.where(e > 0, e, np.nan), marker=m, markersize=3, color=colors[knob], label=knob)
        ax.plot(
            c[e == 0],
            np.full((e == 0).sum(), floor),
            marker=m,
            markersize=3,
            mfc="none",
            linestyle="none",
            color=colors[knob],
        )
    _log_axes(ax)
    ax.set_title(TITLES.get(q, long_name), fontsize=7)
    return style.label(ax, x=cost_label, y=f"{kind} error")


def draw_pulses_per_amplitude(ax, stats):
    """Statistical error against N: the P_half interval half-width and the standard errors."""
    N = stats.N.values
    half = 0.5 * (stats.P_half_high.values - stats.P_half_low.values)
    ax.plot(
        N, np.where(np.isfinite(half), half, np.nan), marker="o", markersize=3, label="$P_{1/2}$ interval / 2"
    )
    ax.plot(N, stats.phi_se.values, marker="s", markersize=3, label=r"$\phi$ s.e.")
    ax.plot(N, stats.C_se.values, marker="^", markersize=3, label=r"$\langle C\rangle$ s.e.")
    ax.plot(N, stats.dPi_sd_se.values, marker="v", markersize=3, label=r"sd($\delta\Pi$) rel. s.e.")
    _log_axes(ax)
    ax.set_title("pulses per amplitude $N$", fontsize=7)
    ax.legend(frameon=False, fontsize=5)
    return style.label(ax, x="N", y="statistical error")


def build(table, stats):
    quantities = [q for q in QUANTITIES if f"{q}_error" in table]
    n = len(quantities) + 1
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axes = style.figure(width="page", rows=rows, cols=cols, aspect=0.8)
    axes = np.atleast_1d(axes).ravel()
    knobs = list(dict.fromkeys(table.knob.values))
    palette = [f"C{i}" for i in range(10)]
    colors = {k: palette[i % 10] for i, k in enumerate(knobs)}
    for ax, q in zip(axes, quantities):
        draw_quantity(ax, table, q, colors)
    draw_pulses_per_amplitude(axes[len(quantities)], stats)
    for ax in axes[n:]:
        ax.set_visible(False)
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes[1 : len(quantities)]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), frameon=False, fontsize=6)
    return fig
