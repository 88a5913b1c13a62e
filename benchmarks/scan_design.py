"""The threshold scan's designs side by side on a known curve: pulses to the answer and honesty of the interval.

Pulses are drawn independently from phi(P) = logistic(P; centre, width), the convention both scans'
intervals rest on, so the designs differ only in where they put their pulses:

* fixed: the two passes the scan used before the adaptive design (a coarse bracket of 4-pulse chains at
  P_DEM = 10, 12, 14, 16 on each packing, then 8-pulse chains at 4 amplitudes evenly inside the bracket's
  last phi = 0 and first phi = 1, rounded to 0.25): 96 pulses on 2 packings;
* adaptive: the workflow's scan (grains.analysis.scan.design_stage), rounds of one chain per packing until
  P_1/2 is resolved to +-half_width or max_rounds have run.

For each, over R replicates: the pulses run, the fraction resolved, the median half-width of P_1/2's
profile-likelihood interval, and how often it holds the true centre (its coverage). Beside them the
Cramer-Rao bound: the pulses no unbiased design can go below, for a known width (every pulse at the
centre) and for an unknown one (pulses at the D-optimal centre +- 1.54 w).

    python benchmarks/scan_design.py [--replicates 40] [--centre 13.29] [--width 0.52] [--half-width 0.3]

The default curve is the default scene's scan of 2026-12-18 (P_1/2 = 13.29, w = 0.52). Prints a table.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import xarray as xr
from scipy.stats import norm

from grains.analysis import scan
from grains.analysis.threshold import logistic


def chain(P, n, rng, centre, width, seed, scan_round):
    """One chain of n independent pulses at P from the known curve, as the scan reads it."""
    out = rng.random(n) < logistic(P, centre, width)
    return xr.Dataset({"P_DEM": ("pulse", np.full(n, P)), "unjammed": ("pulse", out)},
                      attrs={"seed": seed, "scan_round": scan_round})


def fixed_scan(rng, centre, width, seeds=(1, 2)):
    """The two fixed passes: the chains, and P_1/2's profile result on all of them."""
    chains = [chain(P, 4, rng, centre, width, s, 0) for s in seeds for P in (10.0, 12.0, 14.0, 16.0)]
    amps, k, N = scan.pooled(*scan.chain_outcomes(chains))
    moving = np.flatnonzero(k > 0)
    full = np.flatnonzero((k == N) & (np.arange(amps.size) >= (moving[0] if moving.size else amps.size)))
    low = amps[max(moving[0] - 1, 0)] if moving.size else amps[-1]
    high = amps[full[0]] if full.size else amps[-1] + 2.0
    inner = np.unique(np.round(np.linspace(low, high, 6)[1:-1] / 0.25) * 0.25)
    chains += [chain(P, 8, rng, centre, width, s, 1) for s in seeds for P in inner if low < P < high]
    return chains


def adaptive_scan(rng, centre, width, config):
    chains = []
    for r in range(config["max_rounds"] + 1):
        amplitudes = scan.round_amplitudes(scan.design_stage(chains, config, r))
        if not amplitudes:
            return chains
        chains += [chain(P, config["n_pulses"], rng, centre, width, s, r) for s, P in amplitudes.items()]
    return chains


def summary(chains, centre, config):
    P, unjammed = scan.chain_outcomes(chains)
    P, k, N = scan.chain_counts(list(range(len(chains))), P, unjammed)
    result = scan.resolved(P, k, N, config)
    return (sum(N), result["resolved"], 0.5 * (result["high"] - result["low"]), result["low"] <= centre <= result["high"],
            0.5 * (result["posterior_high"] - result["posterior_low"]),
            result["posterior_low"] <= centre <= result["posterior_high"])


def cramer_rao(width, half_width, level):
    """Pulses for a +-half_width interval at the Fisher information of the best design: known width, every
    pulse at the centre (phi (1 - phi) = 1/4); unknown width, half the pulses at c -+ 1.54 w each."""
    z = norm.ppf(0.5 * (1.0 + level))
    needed = (z * width / half_width) ** 2
    phi = logistic(1.54, 0.0, 1.0)
    return needed / 0.25, needed / (phi * (1.0 - phi))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--replicates", type=int, default=40)
    parser.add_argument("--centre", type=float, default=13.29)
    parser.add_argument("--width", type=float, default=0.52)
    parser.add_argument("--half-width", type=float, default=0.3)
    parser.add_argument("--n-pulses", type=int, default=4)
    parser.add_argument("--max-rounds", type=int, default=12)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    config = {"seeds": [1, 2], "P_DEM": [10.0, 16.0], "width": [0.05, 3.0], "resolution": 0.25,
              "n_pulses": args.n_pulses, "half_width": args.half_width, "max_rounds": args.max_rounds, "level": 0.95}
    rng = np.random.default_rng(args.seed)
    print(f"curve: P_1/2 = {args.centre:g}, w = {args.width:g}; target +-{args.half_width:g}; "
          f"{args.replicates} replicates; adaptive: {args.n_pulses} pulses per chain, at most {args.max_rounds} rounds")
    print("| design | pulses, median [min, max] | resolved | half-width, median: profile / posterior | coverage: "
          "profile / posterior | CPU s per scan |")
    print("|---|---|---|---|---|---|")
    for name, run in (("fixed", lambda: fixed_scan(rng, args.centre, args.width)),
                      ("adaptive", lambda: adaptive_scan(rng, args.centre, args.width, config))):
        t0 = time.process_time()
        rows = np.array([summary(run(), args.centre, config) for _ in range(args.replicates)], float)
        cpu = (time.process_time() - t0) / args.replicates
        pulses = rows[:, 0]
        print(f"| {name} | {np.median(pulses):.0f} [{pulses.min():.0f}, {pulses.max():.0f}] | {rows[:, 1].mean():.2f} "
              f"| {np.median(rows[:, 2]):.2f} / {np.median(rows[:, 4]):.2f} | {rows[:, 3].mean():.2f} / "
              f"{rows[:, 5].mean():.2f} | {cpu:.1f} |")
    known, unknown = cramer_rao(args.width, args.half_width, 0.95)
    print(f"Cramer-Rao: {known:.0f} pulses for +-{args.half_width:g} with the width known, {unknown:.0f} with it "
          "estimated (the best design's information per pulse)")


if __name__ == "__main__":
    main()
