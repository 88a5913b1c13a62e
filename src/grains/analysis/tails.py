"""Tails of the distribution of pressure increments: exponential, power law or Gaussian? (Sec. IV.A)

The paper reads the tails of the PDF of dPi by eye: exponential in the intermittent regime, close
to a power law when jammed, close to a Gaussian when fluidized. Here the evidence is a number.
Method: take a = |dPi - centre| (both tails pooled; centre 0 by default), keep the a above the
threshold u = quantile q of a (default q = 0.9), and fit to those excesses by maximum likelihood
each of three one-parameter families conditioned on a > u:

* exponential  p(a) = exp(-(a - u) / l) / l                    scale l [sample unit]
* power law    p(a) = (alpha - 1) / u (a / u)^-alpha            exponent alpha [1] (Pareto)
* Gaussian     p(a) = exp(-a^2 / 2 s^2) / (s sqrt(2 pi) Q(u / s))  width s [sample unit],

Q the standard normal upper tail (a zero-mean Gaussian truncated at u). Each family has one
parameter, so AIC = 2 - 2 ln L and BIC = ln n - 2 ln L rank them identically; the selected family
has the smallest AIC. Vuong's test (1989) for non-nested models compares two families with the
per-sample log-likelihood ratios l_k: V = sqrt(n) mean(l) / sd(l), asymptotically N(0, 1) when
both fit equally well; V > 0 favours the first, two-sided p = 2 Phi(-|V|).

The likelihoods assume independent samples. Map cells closer than the kernel width, and neighbouring
grains, are correlated, so the caller should thin the points or read the evidence as optimistic
(Fig. 7's fits, :func:`maps.grain_statistics`, use every grain).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.special import log_ndtr, ndtr

FAMILIES = ("exponential", "power_law", "gaussian")
MIN_TAIL = 10  # fewer excesses than this: no fit


def tail_sample(samples, quantile: float = 0.9, centre: float = 0.0) -> tuple[float, np.ndarray]:
    """Threshold u = quantile of |samples - centre| and the |samples - centre| above it
    (NaN and none for an empty sample)."""
    if not 0.0 < quantile < 1.0:
        raise ValueError(f"tail quantile = {quantile!r}: must be in (0, 1)")
    a = np.abs(np.asarray(samples, float).ravel() - centre)
    if a.size == 0:
        return np.nan, a
    u = float(np.quantile(a, quantile))
    return u, a[a > u]


def log_density(family: str, parameter: float, a, u: float) -> np.ndarray:
    """ln p(a | a > u) of every excess a under ``family`` with its ``parameter`` (module docstring)."""
    a = np.asarray(a, float)
    if family == "exponential":
        return -np.log(parameter) - (a - u) / parameter
    if family == "power_law":
        return np.log(parameter - 1.0) - np.log(u) - parameter * np.log(a / u)
    if family == "gaussian":
        s = parameter
        return -0.5 * (a / s) ** 2 - np.log(s) - 0.5 * np.log(2 * np.pi) - log_ndtr(-u / s)
    raise ValueError(f"tail family = {family!r}: must be one of {FAMILIES}")


def fit(family: str, a, u: float) -> float:
    """Maximum-likelihood parameter of ``family`` for the excesses a > u (closed form but Gaussian)."""
    a = np.asarray(a, float)
    if family == "exponential":
        return float(np.mean(a - u))
    if family == "power_law":
        return float(1.0 + a.size / np.sum(np.log(a / u)))
    if family == "gaussian":
        lo, hi = np.log(max(u, 1e-300)) - 7.0, np.log(a.max()) + 7.0
        res = minimize_scalar(lambda t: -np.sum(log_density("gaussian", np.exp(t), a, u)),
                              bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
        return float(np.exp(res.x))
    raise ValueError(f"tail family = {family!r}: must be one of {FAMILIES}")


@dataclass(frozen=True)
class TailComparison:
    """Fits of the three families (order of FAMILIES) to one tail sample; NaN and "" when too short."""

    threshold: float           # u [sample unit]
    n: int                     # number of excesses
    parameter: np.ndarray      # (3,) l, alpha, s
    log_likelihood: np.ndarray  # (3,)
    aic: np.ndarray            # (3,)
    bic: np.ndarray            # (3,)
    vuong: np.ndarray          # (3, 3) V of row family against column family, > 0 favours the row
    p_value: np.ndarray        # (3, 3) two-sided
    selected: str              # family with the smallest AIC


def vuong(l_a, l_b) -> tuple[float, float]:
    """Vuong statistic of the per-sample log-likelihoods l_a, l_b, and its two-sided p-value."""
    l = np.asarray(l_a, float) - np.asarray(l_b, float)
    sd = l.std(ddof=1)
    if sd == 0:
        return 0.0, 1.0
    v = float(np.sqrt(l.size) * l.mean() / sd)
    return v, float(2.0 * ndtr(-abs(v)))


def compare_tails(samples, quantile: float = 0.9, centre: float = 0.0) -> TailComparison:
    """Fit the three families to the tail of ``samples`` above ``quantile`` and rank them (see module)."""
    u, a = tail_sample(samples, quantile, centre)
    k = len(FAMILIES)
    if a.size < MIN_TAIL or not u > 0:
        nan, nan2 = np.full(k, np.nan), np.full((k, k), np.nan)
        return TailComparison(u, int(a.size), nan, nan, nan, nan, nan2, nan2.copy(), "")
    params = np.array([fit(f, a, u) for f in FAMILIES])
    logp = np.array([log_density(f, p, a, u) for f, p in zip(FAMILIES, params)])
    ln_l = logp.sum(axis=1)
    aic, bic = 2.0 - 2.0 * ln_l, np.log(a.size) - 2.0 * ln_l
    v, p = np.zeros((k, k)), np.ones((k, k))
    for i in range(k):
        for j in range(k):
            if i != j:
                v[i, j], p[i, j] = vuong(logp[i], logp[j])
    return TailComparison(u, int(a.size), params, ln_l, aic, bic, v, p, FAMILIES[int(np.argmin(aic))])
