"""Which definition of Pi(r, n_p) gives the paper's statistics (Sec. IV.A)? (a) <C> and (b) sd(dPi) by the
outcome of the pulse between the two rest states, against the coarse-graining width w: the 3-D field
(solid) and the x-averaged maps (dashed) at each width, the per-grain pressure at w = 0 (diamonds),
and the paper's values as marks (the sd of C as a band) with their labels
(:mod:`grains.analysis.resolution`)."""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter

from grains import units
from grains.figures import style

OUTCOME_COLOURS = {"unjammed": style.UNJAMMED, "jammed": style.JAMMED}
DEFINITION_LINES = {"field": {"linestyle": "-", "marker": "o"}, "x_averaged": {"linestyle": "--", "marker": "s"}}
GRAIN_MARKER = {"marker": "D", "linestyle": "none"}
DEFINITION_LABELS = {"grain": "per grain", "field": "3-D field", "x_averaged": "$x$-averaged"}
# Sec. IV.A, P_DEM = 10: <C> = mean +- sd after unjamming and jammed pulses; mean, sd of dPi [m g / d^2]
PAPER = {"C_mean": {"unjammed": (0.873, 0.017), "jammed": (0.921, 0.035)},
         "dPi_mean": {"jammed": 0.196, "unjammed": -0.218},
         "dPi_sd": {"jammed": 28.8, "unjammed": 36.0}}


def _paper_mark(ax, value, outcome, text, above, spread=None):
    """A dotted horizontal line at the paper's value (a band of +- spread), labelled at the right edge,
    just above the line or just under it."""
    colour = OUTCOME_COLOURS[outcome]
    ax.axhline(value, color=colour, linestyle=":", linewidth=0.8, label="_paper")
    if spread is not None:
        ax.axhspan(value - spread, value + spread, color=colour, alpha=0.12, linewidth=0)
    ax.annotate(text, xy=(1.0, value), xycoords=("axes fraction", "data"), xytext=(-2, 2 if above else -2),
                textcoords="offset points", ha="right", va="bottom" if above else "top", fontsize=6,
                color=colour)


def _draw(ax, ds, variable, error=None):
    """``variable`` (definition, width, outcome) against width: lines per definition, grain at w = 0."""
    for outcome, colour in OUTCOME_COLOURS.items():
        for definition, line in DEFINITION_LINES.items():
            y = ds[variable].sel(definition=definition, outcome=outcome)
            ax.plot(ds.width, y, color=colour, markersize=3, label=f"{definition}, {outcome}", **line)
        y = ds[variable].sel(definition="grain", outcome=outcome).values[0]
        ax.plot([0.0], [y], color=colour, markersize=3.5, label=f"grain, {outcome}", **GRAIN_MARKER)
        if error is not None:
            for definition in DEFINITION_LINES:
                ax.errorbar(ds.width, ds[variable].sel(definition=definition, outcome=outcome),
                            yerr=ds[error].sel(definition=definition, outcome=outcome), color=colour,
                            linestyle="none", capsize=1.5, linewidth=0.6)
            ax.errorbar([0.0], [y], yerr=[ds[error].sel(definition="grain", outcome=outcome).values[0]],
                        color=colour, linestyle="none", capsize=1.5, linewidth=0.6)
    ax.set_xlim(-0.1 * float(ds.width.max()), 1.05 * float(ds.width.max()))
    return ax


def _width_label(ds):
    return style.axis_text("coarse-graining width $w$", style.unit_of(ds.width, units.LENGTH))


def draw_correlation(ax, ds):
    """<C> by outcome against w, +- sd(C) over the pairs (error bars); the paper's <C> +- sd as bands."""
    _draw(ax, ds, "C_mean", error="C_sd")
    for outcome, (mean, sd) in PAPER["C_mean"].items():
        _paper_mark(ax, mean, outcome, f"paper, {outcome}: {mean:g} $\\pm$ {sd:g}", outcome == "jammed", spread=sd)
    ax.set_title(f"$P_{{DEM}}$ = {float(ds.P_DEM):g}", loc="right", fontsize=7)
    return style.label(ax, x=_width_label(ds), y="$\\langle\\mathcal{C}\\rangle$")


def draw_increments(ax, ds):
    """sd(dPi) by outcome against w, log-y; the paper's values as marks."""
    _draw(ax, ds, "dPi_sd")
    for outcome, sd in PAPER["dPi_sd"].items():
        _paper_mark(ax, sd, outcome, f"paper, {outcome}: {sd:g}", outcome == "unjammed")
    ax.set_yscale("log")
    bottom, top = ax.get_ylim()
    ax.set_ylim(bottom, top * 1.6)                      # room for the upper mark's label
    ax.yaxis.set_major_formatter(FuncFormatter(one_two_five))
    ax.yaxis.set_minor_formatter(FuncFormatter(one_two_five))
    unit = style.unit_of(ds.dPi_sd, units.STRESS)
    return style.label(ax, x=_width_label(ds), y=style.axis_text("sd($\\delta\\Pi$)", unit))


def one_two_five(value, _position=None) -> str:
    """A log axis' tick label: 1, 2 and 5 times a power of ten as plain numbers (2, 5, 10, 20), others blank."""
    if value <= 0:
        return ""
    mantissa = value / 10.0 ** np.floor(np.log10(value))
    return f"{value:g}" if any(np.isclose(mantissa, (1.0, 2.0, 5.0))) else ""


def legend_handles() -> list:
    """The definitions (black) and the outcome of the pulse between the two states (colours)."""
    return ([Line2D([], [], color="k", markersize=3, **DEFINITION_LINES.get(d, GRAIN_MARKER), label=label)
             for d, label in DEFINITION_LABELS.items()]
            + [Line2D([], [], color=c, label=f"{o} pulse") for o, c in OUTCOME_COLOURS.items()])


def build(resolution):
    fig, (ax_a, ax_b) = style.figure(width="column", rows=2, aspect=0.7)
    draw_correlation(ax_a, resolution)
    draw_increments(ax_b, resolution)
    style.panel_letters(fig, "ab", axes=[ax_a, ax_b])
    fig.legend(handles=legend_handles(), loc="outside lower center", ncol=3, frameon=False, fontsize=6,
               handlelength=1.8, columnspacing=0.8, handletextpad=0.4)
    return fig

