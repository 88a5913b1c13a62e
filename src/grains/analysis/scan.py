"""The unjamming threshold of a scene located by measurement: rounds of chains placed adaptively.

A chain is n pulses at one amplitude P_DEM from a packing at rest (a series, grains.pulses.series);
phi(P) = k / N is the fraction of its pulses that unjammed, pooled over chains and packings. The
scan runs in rounds, one chain per packing each, side by side: round r's amplitudes are those where
the posterior over the logistic's centre and width, given the rounds before it, expects the
variance of P_1/2 to fall most (grains.analysis.adaptive). The scan stops once P_1/2's 95 %
profile-likelihood interval (grains.analysis.threshold, the one it reports) and the posterior's
credible interval both lie within +-scan.half_width, or after scan.max_rounds rounds. Pooling every
round gives phi(P) with Wilson intervals and P_1/2 with its interval, and the trace after each round.

Amplitudes are dimensionless (P_DEM, the focused force's amplitude in m g); phi is a fraction [1].
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr
from scipy.stats import norm

from grains import io
from grains.analysis import adaptive
from grains.analysis.threshold import logistic, unjamming_threshold
from grains.errors import ConfigError
from grains.io import plain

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


def resolved(P, k, N, scan: dict) -> dict:
    """The threshold as far as chains with k of N pulses unjamming at amplitudes P locate it: P_1/2 with
    its profile-likelihood interval (grains.analysis.threshold, the interval the scan reports), the
    posterior mean and credible interval of the adaptive design (grains.analysis.adaptive), and whether
    both intervals lie within +-scan.half_width, i.e. are at most 2 half_width wide [1]."""
    level = float(scan["level"])
    fit = {"P_half": np.nan, "low": -np.inf, "high": np.inf, "w": np.nan}
    if np.unique(np.asarray(P, float)).size >= 2:
        fit = unjamming_threshold(P, k, N, level=level)
    c, _, p = adaptive.posterior(adaptive.Prior.of(scan), P, k, N)
    mean, low, high = adaptive.centre_interval(c, p, level)
    width = 2.0 * float(scan["half_width"]) + 1e-9
    done = bool(fit["high"] - fit["low"] <= width and high - low <= width)
    return {**fit, "posterior_mean": mean, "posterior_low": low, "posterior_high": high, "resolved": done}


def design_stage(chains: list[xr.Dataset], scan: dict, round_index: int) -> xr.Dataset:
    """Round ``round_index`` of the adaptive scan: from the chains of the rounds before it, the threshold
    so far and either the amplitudes of this round's chains, one per packing of scan.seeds, or the stop
    (the checkpoint the round's chains read): the interval resolved to +-scan.half_width, or
    scan.max_rounds rounds run, or no amplitude left to any packing."""
    seeds = [int(s) for s in scan["seeds"]]
    P, unjammed = chain_outcomes(chains)
    k = [int(np.count_nonzero(u)) for u in unjammed]
    N = [int(np.size(u)) for u in unjammed]
    now = resolved(P, k, N, scan)
    run = [{p for p, c in zip(P, chains) if int(c.attrs["seed"]) == s} for s in seeds]
    next_P = np.full(len(seeds), np.nan)
    if now["resolved"]:
        stop = f"P_1/2 resolved to +-{scan['half_width']:g} after {sum(N)} pulses"
    elif round_index >= int(scan["max_rounds"]):
        stop = f"scan.max_rounds = {scan['max_rounds']} rounds run ({sum(N)} pulses), P_1/2 not resolved"
    else:
        next_P = adaptive.next_round(adaptive.Prior.of(scan), P, k, N, run, int(scan["n_pulses"]),
                                     float(scan["resolution"]))
        stop = "" if np.isfinite(next_P).any() else "every packing has run every amplitude of the scan"
    if stop:
        next_P[:] = np.nan
    ds = xr.Dataset(
        {
            "next_P_DEM": ("seed", next_P, plain("amplitude of this round's chain from the packing (NaN: none)")),
            "pulses": ((), sum(N), plain("pulses of the rounds before this one")),
            **{name: ((), now[key], plain(text)) for name, key, text in DESIGN_SUMMARY},
        },
        coords={"seed": ("seed", np.array(seeds), plain("packing (rainfall) seed"))},
    )
    ds.attrs.update(io.provenance({"scan": scan}, title=f"Threshold scan: round {round_index}"),
                    scan_round=round_index, stop=stop)
    return ds


DESIGN_SUMMARY = (
    ("P_half", "P_half", "P_1/2 from the rounds before this one"),
    ("P_half_low", "low", "P_1/2, lower end of its profile-likelihood interval"),
    ("P_half_high", "high", "P_1/2, upper end of its profile-likelihood interval"),
    ("posterior_mean", "posterior_mean", "posterior mean of the logistic's centre"),
    ("posterior_low", "posterior_low", "lower end of the centre's credible interval"),
    ("posterior_high", "posterior_high", "upper end of the centre's credible interval"),
)


def round_amplitudes(design: xr.Dataset) -> dict[int, float]:
    """{seed: amplitude} of the chains a round's design asks for (empty once the scan stops)."""
    return {int(s): float(P) for s, P in zip(design.seed.values, design.next_P_DEM.values) if np.isfinite(P)}


def threshold_stage(chains: list[xr.Dataset], scan: dict) -> xr.Dataset:
    """phi(P_DEM) pooled over every round and packing, with Wilson intervals; phi per packing; the
    logistic fit, P_1/2 with its profile-likelihood interval, and where the fit reads phi = 0.1, 0.5, 0.9;
    the pulses per round, and P_1/2 with both intervals after each round (what each round bought)."""
    level = float(scan["level"])
    P, unjammed = chain_outcomes(chains)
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
    rounds = sorted({int(c.attrs["scan_round"]) for c in chains})
    by_round = np.zeros((len(rounds), amps.size), int)
    for c, p, out in zip(chains, P, unjammed, strict=True):
        by_round[rounds.index(int(c.attrs["scan_round"])), np.searchsorted(amps, p)] += np.size(out)
    ds["n_pulses_by_round"] = (("scan_round", "P_DEM"), by_round, plain("pulses at the amplitude, by round"))
    ds = ds.assign_coords(scan_round=("scan_round", np.array(rounds), plain("round of the adaptive scan")))
    trace = [resolved(*chain_counts([i for i, c in enumerate(chains) if int(c.attrs["scan_round"]) <= r], P, unjammed),
                      scan) for r in rounds]
    ds["pulses_after"] = ("scan_round", np.cumsum(by_round.sum(axis=1)), plain("pulses of the scan up to this round"))
    cpu = np.zeros(len(rounds))
    for c in chains:
        cpu[rounds.index(int(c.attrs["scan_round"]))] += json.loads(c.attrs.get("cost", "{}")).get("cpu_s", np.nan)
    ds["cpu_s_after"] = ("scan_round", np.cumsum(cpu), {"units": "s", "long_name": "CPU time of the chains up to this "
                                                        "round (NaN where a chain recorded none)"})
    for name, key, text in DESIGN_SUMMARY:
        ds[f"{name}_after"] = ("scan_round", [t[key] for t in trace], plain(text.replace("the rounds before this one",
                                                                                         "the rounds up to this one")))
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
    ds.attrs.update(io.provenance({"scan": scan}, title="Threshold scan: phi(P_DEM) and P_1/2"),
                    interval_target=2.0 * float(scan["half_width"]))
    return ds


def chain_counts(which: list[int], P, unjammed) -> tuple[list[float], list[int], list[int]]:
    """(P, k, N) of the chains numbered ``which``."""
    return ([P[i] for i in which], [int(np.count_nonzero(unjammed[i])) for i in which],
            [int(np.size(unjammed[i])) for i in which])


def chain_outcomes(chains: list[xr.Dataset]) -> tuple[list[float], list[np.ndarray]]:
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
