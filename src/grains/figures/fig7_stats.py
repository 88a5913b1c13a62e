"""Fig. 7 (fig:stats), in the paper's point-wise Pi (the per-grain pressure Pi_i = tr sigma_i,
grains.analysis.maps.grain_statistics): (a) PDF of Pi after unjamming and jammed pulses; (b) C(n_p) over
the grains of two successive rest states, coloured by the outcome of the pulse between them; (c) PDFs of
the increments dPi, grain by grain, at a jammed, an intermittent (split) and a fluidized amplitude, log-y."""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import MaxNLocator

from grains import units
from grains.analysis import series
from grains.figures import style

LINES = {"unjammed": {"color": style.UNJAMMED, "linestyle": "-"},
         "jammed": {"color": style.JAMMED, "linestyle": ":"}}


def _positive(p):
    p = np.asarray(p, float).copy()
    p[~(p > 0)] = np.nan  # empty bins off a log axis
    return p


def draw_pressure_pdf(ax, stats):
    """PDF of Pi(r, n_p) over the grains, split by the pulse that led to the rest state."""
    for outcome, line in LINES.items():
        n = int(stats.n_rest.sel(outcome=outcome))
        ax.plot(stats.Pi_bin, stats.Pi_pdf.sel(outcome=outcome), label=f"{outcome} ({n})", **line)
    ax.legend(frameon=False, loc="upper right", title=f"$P_{{DEM}}$ = {float(stats.P_DEM):g}",
              title_fontsize=7)
    return style.label(ax, x=_axis("$\\Pi$", stats, "Pi_bin", units.STRESS),
                       y=_axis("PDF", stats, "Pi_pdf", f"({units.STRESS})-1"))


def _axis(name, stats, variable, default):
    """name [unit of ``variable`` of stats, else ``default``], typeset."""
    quantity = stats[variable] if variable in stats.variables else None
    return style.axis_text(name, style.unit_of(quantity, default))


def draw_correlation(ax, stats):
    """C(n_p) against n_p; red: pulse n_p + 1 unjammed, blue: it did not; each colour's mean +- sd in the
    legend, above the axes (the points span the whole panel)."""
    for flag, outcome in ((1, "unjammed"), (0, "jammed")):
        on = stats.unjammed_between.values == flag
        c_mean, c_sd = float(stats.C_mean.sel(outcome=outcome)), float(stats.C_sd.sel(outcome=outcome))
        ax.plot(stats.pair.values[on], stats.C.values[on], "o", markersize=2.5, color=LINES[outcome]["color"],
                label=f"{outcome}: " + (f"$\\langle\\mathcal{{C}}\\rangle$ = {c_mean:.3f} $\\pm$ {c_sd:.2g}"
                                        if np.isfinite(c_mean) else "no pairs"))
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.legend(frameon=False, loc="upper right", fontsize=6, title="pulse $n_p + 1$", title_fontsize=6,
              handletextpad=0.1)
    return style.label(ax, x="$n_p$", y="$\\mathcal{C}(n_p)$")


def draw_increment_pdfs(ax, jammed, intermittent, fluidized):
    """PDFs of dPi: all pairs of the jammed (black) and fluidized (gray) amplitudes, pairs of the
    intermittent amplitude split by outcome (red, blue)."""
    for stats, color in ((jammed, "k"), (fluidized, "0.6")):
        ax.plot(stats.dPi_bin, _positive(stats.dPi_pdf.sel(outcome="all")), color=color,
                label=f"$P_{{DEM}}$ = {float(stats.P_DEM):g}")
    for outcome, line in LINES.items():
        ax.plot(intermittent.dPi_bin, _positive(intermittent.dPi_pdf.sel(outcome=outcome)),
                label=f"$P_{{DEM}}$ = {float(intermittent.P_DEM):g}, {outcome}", **line)
    ax.set_yscale("log")
    ax.legend(frameon=False, loc="upper right", fontsize=6, handlelength=1.5)
    return style.label(ax, x=_axis("$\\delta\\Pi$", jammed, "dPi_bin", units.STRESS),
                       y=_axis("PDF", jammed, "dPi_pdf", f"({units.STRESS})-1"))


def build(jammed, intermittent, fluidized):
    fig, (ax_a, ax_b, ax_c) = style.figure(width="page", cols=3, aspect=0.95)
    draw_pressure_pdf(ax_a, intermittent)
    draw_correlation(ax_b, intermittent)
    draw_increment_pdfs(ax_c, jammed, intermittent, fluidized)
    style.panel_letters(fig, "abc", axes=[ax_a, ax_b, ax_c])
    for ax in (ax_a, ax_b, ax_c):  # the legends sit in the top right, the data under them
        style.clear_of_legend(ax)
    return fig


def from_statistics(stats):
    """Fig. 7 from the pressure statistics of the three regimes (grains.analysis.series.pressure_statistics_stage)."""
    return build(*(series.regime_statistics(stats, regime) for regime in series.REGIMES))
