"""What the open modelling choices do to the threshold: P_1/2 of every variant of the sensitivity study
(grains.analysis.sensitivity) with its credible interval, one row per value, grouped by choice; the
config's own P_1/2 and its credible interval as a grey band, the paper's intermittent amplitude (P_DEM = 10,
Sec. III) as a dashed line. Open markers: a scan that stopped before reaching the asked width."""

from __future__ import annotations

import numpy as np

from grains.figures import style

PAPER_INTERMITTENT = 10.0   # the paper's intermittent regime, P_DEM (Sec. III.B; its trio 9 / 10 / 11)


def build(study):
    rows = study.sizes["variant"]
    fig, ax = style.figure(width="column", aspect=max(0.5, 0.09 * rows))
    own = study.isel(variant=0)
    ax.axvspan(float(own.posterior_low), float(own.posterior_high), color="0.9", zorder=0,
               label=f"this config: {float(own.P_half):.3g} [{float(own.posterior_low):.3g}, "
                     f"{float(own.posterior_high):.3g}]")
    ax.axvline(PAPER_INTERMITTENT, color="k", linestyle="--", linewidth=0.8, label="the paper's intermittent 10")
    y = np.arange(rows)[::-1]
    P = study.P_half.values
    err = np.abs(np.vstack([P - study.posterior_low.values, study.posterior_high.values - P]))
    err[~np.isfinite(err)] = 0.0
    for done, mfc in ((True, style.UNJAMMED), (False, "none")):
        mask = study.resolved.values == done
        if mask.any():
            ax.errorbar(P[mask], y[mask], xerr=err[:, mask], marker="o", markersize=3.5, linestyle="none",
                        capsize=1.5, color=style.UNJAMMED, mfc=mfc,
                        label=None if done else "interval wider than asked")
    names = [f"{c} = {v}" if c else "this config" for c, v in zip(study.choice.values, study.value.values)]
    ax.set_yticks(y, names, fontsize="x-small")
    ax.set_ylim(-0.7, rows - 0.3)
    ax.legend(frameon=False, loc="lower left", fontsize="x-small", bbox_to_anchor=(0.0, 1.0))
    style.label(ax, x="threshold $P_{1/2}$ ($P_{DEM}$)")
    return fig
