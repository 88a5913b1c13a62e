"""Paired binary outcomes: the difference of two unjamming fractions measured on the same rest states.

Two settings A and B run one pulse each from every one of n rest states; each pair is a 2 x 2 cell
(A unjams, B unjams). Only the discordant pairs carry the difference: with b pairs where B unjams and
A does not and c the reverse, phi_B - phi_A = (b - c) / n. Its interval is Newcombe's hybrid score
interval for paired proportions (R. G. Newcombe, Stat. Med. 17, 2635 (1998), method 10): the Wilson
intervals of the two marginal fractions, combined with their correlation phi (no continuity
correction). The exact test is McNemar's: b ~ Binomial(b + c, 1/2) under "no difference".

All fractions are dimensionless [1].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.stats import binomtest, norm

from grains.analysis.scan import wilson_interval
from grains.errors import ConfigError


@dataclass(frozen=True)
class PairedDifference:
    """phi_B - phi_A over n pairs, its interval at ``level``, McNemar's exact two-sided p, and the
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


def paired_difference(a, b, level: float = 0.95) -> PairedDifference:
    """phi_B - phi_A of paired outcomes ``a``, ``b`` (booleans, one per rest state) with Newcombe's
    method-10 interval at ``level`` and McNemar's exact p. ConfigError when the arrays differ in
    length or are empty."""
    a, b = np.asarray(a, bool).ravel(), np.asarray(b, bool).ravel()
    if a.size != b.size or a.size == 0:
        raise ConfigError(f"paired outcomes: {a.size} and {b.size} pulses; a paired difference needs the same "
                          "number (>= 1) of pulses in both settings")
    n = a.size
    both, b_only = int(np.sum(a & b)), int(np.sum(b & ~a))
    a_only, neither = int(np.sum(a & ~b)), int(np.sum(~a & ~b))
    p_a, p_b = (both + a_only) / n, (both + b_only) / n
    (l_a, l_b), (u_a, u_b) = wilson_interval(np.array([both + a_only, both + b_only]), n, level)
    margins = (both + a_only) * (b_only + neither) * (both + b_only) * (a_only + neither)
    phi = (both * neither - a_only * b_only) / np.sqrt(margins) if margins > 0 else 0.0
    lower = np.sqrt(max((p_b - l_b) ** 2 - 2 * phi * (p_b - l_b) * (u_a - p_a) + (u_a - p_a) ** 2, 0.0))
    upper = np.sqrt(max((u_b - p_b) ** 2 - 2 * phi * (u_b - p_b) * (p_a - l_a) + (p_a - l_a) ** 2, 0.0))
    d = p_b - p_a
    discordant = b_only + a_only
    p = binomtest(b_only, discordant, 0.5).pvalue if discordant else 1.0
    return PairedDifference(n=n, both=both, b_only=b_only, a_only=a_only, neither=neither, difference=d,
                            low=d - lower, high=d + upper, p_value=float(p), level=level)


def pairs_for_half_width(discordance: float, half_width: float, level: float = 0.95) -> int:
    """Rest states needed for a paired difference near 0 to be resolved to +- ``half_width``, given the
    fraction of discordant pairs: n = z^2 q / h^2 (the normal approximation of b - c ~ n q at d = 0)."""
    z = norm.ppf(0.5 * (1.0 + level))
    return int(np.ceil(z**2 * discordance / half_width**2))
