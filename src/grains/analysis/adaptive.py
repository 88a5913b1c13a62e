"""The adaptive threshold design: where the next round of chains narrows P_1/2 most.

The scan (grains.analysis.scan) models the fraction of unjamming pulses by the logistic of
grains.analysis.threshold, phi(P) = 1 / (1 + exp(-(P - c) / w)), and holds a posterior over its
centre c = P_1/2 [1] and width w [1] on a grid: flat in c over the scan's range, flat in log w
over its width range (a scale parameter), times the binomial likelihood of every chain's pulses
counted as independent (the convention of the fixed scan it replaces). This is the Psi method of
psychophysics (Kontsevich & Tyler 1999, Vision Res. 39, 2729): each next observation goes where
the expected posterior variance of the threshold after it is least.

A round is one chain of n pulses per packing, run side by side. Its amplitudes are chosen one
packing after the other (greedy), each given the outcomes of those already chosen, with every
joint outcome of the round enumerated (k = 0..n pulses unjamming per chain), so two chains of a
round never duplicate the information of one. A packing never repeats an amplitude: a chain from
the same state at the same amplitude repeats itself pulse for pulse (the engine is deterministic).
Its exponentials are grains.pinned's: the amplitudes it chooses are the next chains' inputs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import log_expit
from scipy.stats import binom

from grains.errors import ConfigError
from grains.pinned import exp


@dataclass(frozen=True)
class Prior:
    """The grid posterior's support: centre c in [P_low, P_high] (flat), width w in [w_low, w_high]
    (flat in log w); n_c x n_w grid points. Amplitudes in P_DEM units [1]."""

    P_low: float
    P_high: float
    w_low: float
    w_high: float
    n_c: int = 241
    n_w: int = 41

    def __post_init__(self):
        if not self.P_high > self.P_low > 0:
            raise ConfigError(f"scan.P_DEM = [{self.P_low!r}, {self.P_high!r}]: must be two amplitudes 0 < low < high")
        if not self.w_high > self.w_low > 0:
            raise ConfigError(f"scan.width = [{self.w_low!r}, {self.w_high!r}]: must be two widths 0 < low < high")

    @classmethod
    def of(cls, scan: dict) -> Prior:
        """The prior of a config's scan section (scan.P_DEM, scan.width)."""
        (P_low, P_high), (w_low, w_high) = scan["P_DEM"], scan["width"]
        return cls(float(P_low), float(P_high), float(w_low), float(w_high))

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        """(c, w), each of shape (n_c * n_w,): the hypotheses, c-major."""
        c, w = np.meshgrid(np.linspace(self.P_low, self.P_high, self.n_c),
                           np.geomspace(self.w_low, self.w_high, self.n_w), indexing="ij")
        return c.ravel(), w.ravel()


def posterior(prior: Prior, P, k, N) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(c, w, p): the hypotheses and their posterior probabilities (summing to 1) given k unjamming
    pulses of N at amplitudes P (arrays of one entry per chain or per amplitude; empty: the prior)."""
    c, w = prior.grid()
    log_p = np.zeros(c.size)
    for P_j, k_j, N_j in zip(np.ravel(P), np.ravel(k), np.ravel(N), strict=True):
        z = (P_j - c) / w
        log_p += k_j * log_expit(z) + (N_j - k_j) * log_expit(-z)
    p = exp(log_p - log_p.max())
    return c, w, p / p.sum()


def centre_interval(c, p, level: float = 0.95) -> tuple[float, float, float]:
    """(mean, low, high) of the centre's marginal posterior: its mean and equal-tailed credible interval
    at ``level`` [1], read off the grid's cumulative sum (to the grid's spacing)."""
    values, where = np.unique(c, return_inverse=True)
    marginal = np.bincount(where, weights=p)
    cdf = np.cumsum(marginal)
    tail = 0.5 * (1.0 - level)
    low = values[np.searchsorted(cdf, tail)]
    high = values[min(np.searchsorted(cdf, 1.0 - tail), values.size - 1)]
    return float(np.sum(values * marginal)), float(low), float(high)


def outcome_likelihoods(P: float, n: int, c, w) -> np.ndarray:
    """(n + 1, H): the probability that k = 0..n of a chain's n pulses at amplitude P unjam, under
    each hypothesis (c, w)."""
    phi = 1.0 / (1.0 + exp(-(P - c) / w))
    return binom.pmf(np.arange(n + 1)[:, None], n, phi[None, :])


def with_chain(joint, P: float, n: int, c, w) -> np.ndarray:
    """The joint outcome likelihoods of a round (outcomes x hypotheses) with one more chain of n pulses
    at amplitude P: every earlier outcome times each k = 0..n of the new chain."""
    return (joint[:, None, :] * outcome_likelihoods(P, n, c, w)[None]).reshape(-1, c.size)


def expected_variance(joint, c, p) -> float:
    """The posterior variance of the centre c [1^2] expected over the outcomes y of a round whose joint
    outcome likelihoods are ``joint`` (outcomes x hypotheses):
    E_y Var(c | y) = E[c^2] - sum_y (sum_h p_h L(y|h) c_h)^2 / sum_h p_h L(y|h)."""
    evidence = joint @ p
    first = joint @ (p * c)
    keep = evidence > 0
    return float(np.sum(p * c * c) - np.sum(first[keep] ** 2 / evidence[keep]))


def candidates(prior: Prior, resolution: float) -> np.ndarray:
    """The amplitudes a chain may run at: the multiples of ``resolution`` in the prior's range."""
    first = np.ceil(prior.P_low / resolution - 1e-9)
    last = np.floor(prior.P_high / resolution + 1e-9)
    return np.round(np.arange(first, last + 1) * resolution, 10)


def next_round(prior: Prior, P, k, N, run: list[set[float]], n_pulses: int,
               resolution: float) -> np.ndarray:
    """The amplitudes of the next round, one per packing (the order of ``run``, which holds the
    amplitudes each packing has run already), chosen greedily to minimise the expected posterior
    variance of P_1/2 after the whole round. NaN for a packing that has run every candidate."""
    c, w, p = posterior(prior, P, k, N)
    amps = candidates(prior, resolution)
    joint = np.ones((1, c.size))
    chosen = []
    for done in run:
        free = [a for a in amps if not any(np.isclose(a, d) for d in done)]
        if not free:
            chosen.append(np.nan)
            continue
        best = free[int(np.argmin([expected_variance(with_chain(joint, a, n_pulses, c, w), c, p) for a in free]))]
        chosen.append(float(best))
        joint = with_chain(joint, best, n_pulses, c, w)
    return np.array(chosen)
