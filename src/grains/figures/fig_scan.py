"""The threshold scan of the scene (grains.analysis.scan): phi(P_DEM) pooled over packings with its
Wilson intervals, the coarse and fine passes apart, each packing's phi, the logistic fit and P_1/2
with its profile-likelihood interval."""

from __future__ import annotations

import numpy as np

from grains.figures import style


def build(scan):
    fig, ax = style.figure(width="column", aspect=0.7)
    P = scan.P_DEM.values
    low, high = float(scan.P_half_low), float(scan.P_half_high)
    if np.isfinite(low) and np.isfinite(high):
        ax.axvspan(low, high, color="0.9", zorder=0, label=f"$P_{{1/2}}$ = {float(scan.P_half):.3g} "
                   f"[{low:.3g}, {high:.3g}]")
    ax.plot(scan.P_fit, scan.phi_fit, color="k", linewidth=0.8, label="logistic fit")
    for j in range(scan.sizes["seed"]):
        ax.plot(P, scan.phi_by_seed.values[j], "x", color="0.5", markersize=3, label="one packing" if j == 0 else None)
    fine = scan.n_pulses_by_pass.sel(scan_pass="refine").values > 0
    yerr = np.vstack([scan.phi - scan.phi_low, scan.phi_high - scan.phi])
    for mask, mfc, name in ((~fine, "none", "coarse pass"), (fine, style.UNJAMMED, "fine pass")):
        if mask.any():
            ax.errorbar(P[mask], scan.phi.values[mask], yerr=yerr[:, mask], marker="s", markersize=3.5,
                        linestyle="none", capsize=1.5, color=style.UNJAMMED, mfc=mfc,
                        label=f"{name}, all packings")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(frameon=False, loc="lower right", fontsize="x-small")   # phi rises left to right: that corner is free
    style.label(ax, x="$P_{DEM}$", y="fraction of unjamming pulses, $\\phi$")
    return fig
