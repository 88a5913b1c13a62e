"""Paired binary outcomes: the difference of two unjamming fractions measured on the same rest states.

Two settings A and B run one pulse each from every one of n rest states; each pair is a 2 x 2 cell
(A unjams, B unjams). Only the discordant pairs carry the difference: with b pairs where B unjams and
A does not and c the reverse, Delta = phi_B - phi_A = (b - c) / n. Its interval is Tango's score
interval (T. Tango, Stat. Med. 17, 891 (1998)): the Delta whose score statistic

    T(Delta) = (b - c - n Delta) / sqrt(n (2 q(Delta) + Delta (1 - Delta)))

lies within +-z, q(Delta) being the maximum-likelihood fraction of c-type pairs under that Delta. It
keeps a width where no pair is discordant (+-z^2 / (n + z^2)), as the pulses here mostly are, where
Wald's and Newcombe's hybrid intervals shrink to a point. The exact test is McNemar's: b ~ Binomial(b +
c, 1/2) under "no difference".

All fractions are dimensionless [1].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq
from scipy.stats import binomtest, norm

from grains.errors import ConfigError


@dataclass(frozen=True)
class PairedDifference:
    """phi_B - phi_A over n pairs, its score interval at ``level``, McNemar's exact two-sided p, and the
    table: both (both unjam), b_only (B unjams, A not), a_only (A unjams, B not), neither."""

    n: int
    both: int
    b_only: int
    a_only: int
    neither: int
    difference: float
    low: float
    high: float
    p_value: float
    level: float

    @property
    def discordance(self) -> float:
        """The fraction of pairs whose outcomes differ, (b + c) / n."""
        return (self.b_only + self.a_only) / self.n


def score(b: int, c: int, n: int, delta: float) -> float:
    """Tango's score statistic T(Delta) of b (B only) and c (A only) discordant pairs of n [1]."""
    w = -b - c + (2 * n - b + c) * delta
    q = (np.sqrt(max(w * w + 8.0 * n * c * delta * (1.0 - delta), 0.0)) - w) / (4.0 * n)
    var = n * (2.0 * q + delta * (1.0 - delta))
    num = b - c - n * delta
    if var > 0:
        return num / np.sqrt(var)
    return 0.0 if num == 0 else float(np.copysign(np.inf, num))


def tango_interval(b: int, c: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """The Delta in [-1, 1] with |T(Delta)| <= z, z the normal quantile of (1 + level) / 2."""
    z = norm.ppf(0.5 * (1.0 + level))
    d = (b - c) / n
    edge = 1.0 - 1e-12

    def bound(target, lo, hi):
        f = lambda x: score(b, c, n, x) - target  # noqa: E731
        if f(lo) * f(hi) > 0:
            return lo if abs(f(lo)) < abs(f(hi)) else hi
        return brentq(f, lo, hi, xtol=1e-12)

    low = -1.0 if score(b, c, n, -edge) < z else bound(z, -edge, d)
    high = 1.0 if score(b, c, n, edge) > -z else bound(-z, d, edge)
    return float(low), float(high)


def paired_difference(a, b, level: float = 0.95) -> PairedDifference:
    """phi_B - phi_A of paired outcomes ``a``, ``b`` (booleans, one per rest state) with Tango's score
    interval at ``level`` and McNemar's exact p. ConfigError when the arrays differ in length or are
    empty."""
    a, b = np.asarray(a, bool).ravel(), np.asarray(b, bool).ravel()
    if a.size != b.size or a.size == 0:
        raise ConfigError(f"paired outcomes: {a.size} and {b.size} pulses; a paired difference needs the same "
                          "number (>= 1) of pulses in both settings")
    n = a.size
    both, b_only = int(np.sum(a & b)), int(np.sum(b & ~a))
    a_only, neither = int(np.sum(a & ~b)), int(np.sum(~a & ~b))
    low, high = tango_interval(b_only, a_only, n, level)
    discordant = b_only + a_only
    p = binomtest(b_only, discordant, 0.5).pvalue if discordant else 1.0
    return PairedDifference(n=n, both=both, b_only=b_only, a_only=a_only, neither=neither,
                            difference=(b_only - a_only) / n, low=low, high=high, p_value=float(p), level=level)


def pairs_for_half_width(discordance: float, half_width: float, level: float = 0.95) -> int:
    """Rest states needed for a paired difference near 0 to be resolved to +- ``half_width``, given the
    fraction q of discordant pairs: n = z^2 (q + h) / h^2, the normal approximation of b - c ~ n q at
    Delta = 0 (z^2 q / h^2) plus the floor that no discordance leaves, z^2 / (n + z^2) = h."""
    z = norm.ppf(0.5 * (1.0 + level))
    return int(np.ceil(z**2 * (discordance + half_width) / half_width**2 - z**2))
