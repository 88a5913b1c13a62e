"""The unjamming threshold of a scene located by measurement: a coarse bracket, then a fine pass.

A chain is n pulses at one amplitude P_DEM from a packing at rest (a series, grains.pulses.series).
The coarse pass runs a chain at each amplitude of a bracket on every packing; pooled over packings,
phi(P) = k / N is the fraction of its pulses that unjammed. The fine pass runs longer chains at
n_points amplitudes evenly inside the open interval (P_0, P_1), where P_0 is the coarse pass's last
amplitude with phi = 0 below its first with phi > 0, and P_1 the first amplitude at or above that
one with phi = 1: the interval where 0 < phi < 1 can be. Pooling both passes gives phi(P) with
Wilson intervals, and P_1/2 with the profile-likelihood interval of grains.analysis.threshold.

Amplitudes are dimensionless (P_DEM, the focused force's amplitude in m g); phi is a fraction [1].
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy.stats import norm

from grains import io
from grains.analysis.threshold import logistic, unjamming_threshold
from grains.errors import ConfigError
from grains.io import plain

PASSES = ("bracket", "refine")
PHI_LEVELS = (0.1, 0.5, 0.9)     # where the fitted phi(P) is read off: jammed / intermittent / unjamming analogs


def wilson_interval(k, N, level: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """Wilson score interval of a binomial fraction k / N at ``level`` (arrays of the shape of k):
    (p + z^2/2N -+ z sqrt(p(1-p)/N + z^2/4N^2)) / (1 + z^2/N), z the normal quantile of (1+level)/2."""
    k, N = np.asarray(k, float), np.asarray(N, float)
    z = norm.ppf(0.5 * (1.0 + level))
    p = k / N
    centre = p + z**2 / (2.0 * N)
    half = z * np.sqrt(p * (1.0 - p) / N + z**2 / (4.0 * N**2))
    return (centre - half) / (1.0 + z**2 / N), (centre + half) / (1.0 + z**2 / N)


def pooled(P, unjammed) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(amplitudes, k, N): the pulses of every chain pooled by amplitude, amplitudes increasing.
    ``P``: one amplitude per chain; ``unjammed``: one boolean array of pulse outcomes per chain."""
    amps = np.unique(np.asarray(P, float))
    k = np.zeros(amps.size, int)
    N = np.zeros(amps.size, int)
    for p, out in zip(P, unjammed, strict=True):
        i = np.searchsorted(amps, p)
        k[i] += int(np.count_nonzero(out))
        N[i] += int(np.size(out))
    return amps, k, N


def bracket(P, k, N) -> tuple[float, float]:
    """(P_0, P_1): the last amplitude with phi = 0 below the first with phi > 0, and the first with
    phi = 1 from that one on. ConfigError naming scan.bracket.P_DEM when the bracket holds no such
    pair (phi never 0 at its low end or never 1 at its high end)."""
    P, k, N = (np.asarray(a) for a in (P, k, N))
    order = np.argsort(P)
    P, k, N = P[order].astype(float), k[order], N[order]
    moving = np.flatnonzero(k > 0)
    phis = ", ".join(f"{p:g}: {a}/{b}" for p, a, b in zip(P, k, N))
    if moving.size == 0 or moving[0] == 0:
        raise ConfigError(f"scan.bracket.P_DEM = {P.tolist()}: no amplitude below the first one that unjams "
                          f"has phi = 0 (unjamming pulses per amplitude {phis}); add a lower amplitude")
    full = np.flatnonzero((k == N) & (np.arange(P.size) >= moving[0]))
    if full.size == 0:
        raise ConfigError(f"scan.bracket.P_DEM = {P.tolist()}: no amplitude has every pulse unjamming "
                          f"(unjamming pulses per amplitude {phis}); add a higher amplitude")
    return float(P[moving[0] - 1]), float(P[full[0]])


def refine_amplitudes(P_0: float, P_1: float, n_points: int, resolution: float) -> np.ndarray:
    """n_points amplitudes evenly inside (P_0, P_1), rounded to multiples of ``resolution``, distinct and
    strictly inside (fewer where the interval holds fewer multiples)."""
    inner = np.linspace(P_0, P_1, n_points + 2)[1:-1]
    rounded = np.unique(np.round(np.round(inner / resolution) * resolution, 10))
    return rounded[(rounded > P_0) & (rounded < P_1)]


def bracket_stage(chains: list[xr.Dataset], refine: dict, level: float) -> xr.Dataset:
    """The coarse pass pooled, and the amplitudes of the fine pass (the checkpoint the fine chains read)."""
    amps, k, N = pooled(*_outcomes(chains))
    P_0, P_1 = bracket(amps, k, N)
    fine = refine_amplitudes(P_0, P_1, int(refine["n_points"]), float(refine["resolution"]))
    ds = _phi_dataset(amps, k, N, level)
    ds["refine_P_DEM"] = ("refine", fine, plain("amplitudes of the fine pass, P_DEM"))
    ds["P_0"] = ((), P_0, plain("last coarse amplitude with phi = 0 below the first with phi > 0"))
    ds["P_1"] = ((), P_1, plain("first coarse amplitude with phi = 1 from that one on"))
    ds.attrs.update(io.provenance({"refine": refine, "level": level}, title="Threshold scan: the coarse pass"))
    return ds


def threshold_stage(chains: list[xr.Dataset], level: float) -> xr.Dataset:
    """phi(P_DEM) pooled over both passes and every packing, with Wilson intervals; phi per packing; the
    logistic fit, P_1/2 with its profile-likelihood interval, and where the fit reads phi = 0.1, 0.5, 0.9."""
    P, unjammed = _outcomes(chains)
    amps, k, N = pooled(P, unjammed)
    ds = _phi_dataset(amps, k, N, level)
    seeds = sorted({int(c.attrs["seed"]) for c in chains})
    by_seed = np.full((len(seeds), amps.size), np.nan)
    for j, s in enumerate(seeds):
        mine = [i for i, c in enumerate(chains) if int(c.attrs["seed"]) == s]
        a, ks, ns = pooled([P[i] for i in mine], [unjammed[i] for i in mine])
        by_seed[j, np.searchsorted(amps, a)] = ks / ns
    ds["phi_by_seed"] = (("seed", "P_DEM"), by_seed, plain("fraction of pulses that unjam, one packing"))
    ds = ds.assign_coords(seed=("seed", np.array(seeds), plain("packing (rainfall) seed")))
    passes = np.zeros((len(PASSES), amps.size), int)
    for c, p, out in zip(chains, P, unjammed, strict=True):
        passes[PASSES.index(c.attrs["scan_pass"]), np.searchsorted(amps, p)] += np.size(out)
    ds["n_pulses_by_pass"] = (("scan_pass", "P_DEM"), passes, plain("pulses at the amplitude, by pass"))
    ds = ds.assign_coords(scan_pass=("scan_pass", np.array(PASSES), plain("pass of the scan")))
    fit = unjamming_threshold(amps, k, N, level=level) if amps.size >= 2 else None
    P_half = fit["P_half"] if fit else np.nan
    w = fit["w"] if fit else np.nan
    ds["P_half"] = ((), P_half, plain("P_1/2: amplitude where the fitted phi = 1/2"))
    ds["P_half_low"] = ((), fit["low"] if fit else np.nan, plain(f"P_1/2, lower end of its {level:.0%} profile-likelihood interval"))
    ds["P_half_high"] = ((), fit["high"] if fit else np.nan, plain(f"P_1/2, upper end of its {level:.0%} profile-likelihood interval"))
    ds["w"] = ((), w, plain("width w of the logistic fit phi = 1 / (1 + exp(-(P - P_1/2) / w))"))
    levels = np.array(PHI_LEVELS)
    ds["P_at_phi"] = ("phi_level", P_half + w * np.log(levels / (1.0 - levels)),
                      plain("amplitude where the fitted phi equals phi_level"))
    ds = ds.assign_coords(phi_level=("phi_level", levels, plain("fraction of pulses that unjam")))
    grid = np.linspace(amps.min(), amps.max(), 201)
    ds["phi_fit"] = ("P_fit", logistic(grid, P_half, w) if np.isfinite(w) else np.full(grid.size, np.nan),
                     plain("fitted phi(P_DEM), logistic"))
    ds = ds.assign_coords(P_fit=("P_fit", grid, plain("amplitude of the fitted curve, P_DEM")))
    ds.attrs.update(io.provenance({"level": level}, title="Threshold scan: phi(P_DEM) and P_1/2"))
    return ds


def _outcomes(chains: list[xr.Dataset]) -> tuple[list[float], list[np.ndarray]]:
    """(amplitude, pulse outcomes) of every chain's summary."""
    P = [float(c.P_DEM.values[0]) for c in chains]
    return P, [np.asarray(c.unjammed.values, bool) for c in chains]


def _phi_dataset(amps, k, N, level: float) -> xr.Dataset:
    low, high = wilson_interval(k, N, level)
    return xr.Dataset(
        {
            "phi": ("P_DEM", k / N, plain("fraction of pulses that unjam, phi")),
            "phi_low": ("P_DEM", low, plain(f"phi, lower end of its {level:.0%} Wilson interval")),
            "phi_high": ("P_DEM", high, plain(f"phi, upper end of its {level:.0%} Wilson interval")),
            "k": ("P_DEM", k, plain("pulses that unjammed")),
            "N": ("P_DEM", N, plain("pulses run")),
        },
        coords={"P_DEM": ("P_DEM", amps, plain("amplitude of the focused force, P_DEM"))},
    )
