"""The threshold scan of the scene (grains.analysis.scan): (a) phi(P_DEM) pooled over packings with its
Wilson intervals, the last round's amplitudes apart, each packing's phi, the logistic fit and P_1/2 with
its profile-likelihood interval; (b) P_1/2 and both its intervals after each round against the pulses
run so far, beside the width the scan asks for."""

from __future__ import annotations

import numpy as np

from grains.figures import style


def build(scan):
    fig, (ax, trace) = style.figure(width="column", rows=2, aspect=0.8)
    P = scan.P_DEM.values
    low, high = float(scan.P_half_low), float(scan.P_half_high)
    if np.isfinite(low) and np.isfinite(high):
        ax.axvspan(low, high, color="0.9", zorder=0, label=f"$P_{{1/2}}$ = {float(scan.P_half):.3g} "
                   f"[{low:.3g}, {high:.3g}]")
    ax.plot(scan.P_fit, scan.phi_fit, color="k", linewidth=0.8, label="logistic fit")
    for j in range(scan.sizes["seed"]):
        ax.plot(P, scan.phi_by_seed.values[j], "x", color="0.5", markersize=3, label="one packing" if j == 0 else None)
    yerr = np.vstack([scan.phi - scan.phi_low, scan.phi_high - scan.phi])
    ax.errorbar(P, scan.phi.values, yerr=yerr, marker="s", markersize=3.5, linestyle="none", capsize=1.5,
                color=style.UNJAMMED, mfc=style.UNJAMMED, label="all packings and rounds")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(frameon=False, loc="upper left", fontsize="x-small")   # phi rises left to right: that corner is free
    style.label(ax, x="$P_{DEM}$", y="fraction of unjamming pulses, $\\phi$")

    pulses = scan.pulses_after.values
    half = 0.5 * float(scan.attrs.get("interval_target", np.nan))
    trace.errorbar(pulses, scan.P_half_after.values,
                   yerr=np.abs(np.vstack([scan.P_half_after - scan.P_half_low_after,
                                          scan.P_half_high_after - scan.P_half_after])),
                   marker="o", markersize=3, linestyle="none", capsize=1.5, color="k", label="profile interval")
    trace.errorbar(pulses + 0.8, scan.posterior_mean_after.values,
                   yerr=np.abs(np.vstack([scan.posterior_mean_after - scan.posterior_low_after,
                                          scan.posterior_high_after - scan.posterior_mean_after])),
                   marker="^", markersize=3, linestyle="none", capsize=1.5, color="0.5", label="posterior interval")
    if np.isfinite(half):
        centre = float(scan.P_half)
        trace.axhspan(centre - half, centre + half, color="0.9", zorder=0, label=f"$\\pm${half:g} around the last")
    bounds = np.concatenate([scan[f"{name}_after"].values for name in ("P_half_low", "P_half_high", "posterior_low",
                                                                        "posterior_high")])
    bounds = bounds[np.isfinite(bounds)]
    if bounds.size:
        pad = 0.05 * (bounds.max() - bounds.min() + 1e-9)
        trace.set_ylim(bounds.min() - pad, bounds.max() + pad)
    trace.legend(frameon=False, loc="upper right", fontsize="x-small")
    style.label(trace, x="pulses run", y="$P_{1/2}$")
    style.panel_letters(fig, "ab")
    return fig
