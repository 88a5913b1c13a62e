"""Paired unjamming fractions (grains.analysis.paired): Newcombe's method-10 interval and McNemar's test."""

import numpy as np
import pytest

from grains.analysis.paired import paired_difference, pairs_for_half_width
from grains.analysis.scan import wilson_interval
from grains.errors import ConfigError


def table(both, b_only, a_only, neither):
    """Outcome arrays (a, b) with the given 2 x 2 counts."""
    a = [True] * both + [False] * b_only + [True] * a_only + [False] * neither
    b = [True] * both + [True] * b_only + [False] * a_only + [False] * neither
    return np.array(a), np.array(b)


def test_uncorrelated_outcomes_give_the_unpaired_newcombe_interval():
    """With the correlation phi = 0 (both x neither = a_only x b_only), method 10 is the unpaired hybrid
    Wilson interval of the two marginals, to rounding."""
    a, b = table(6, 3, 4, 2)                      # 6 x 2 = 4 x 3
    pd = paired_difference(a, b)
    (la, lb), (ua, ub) = wilson_interval(np.array([a.sum(), b.sum()]), a.size)
    pa, pb = a.mean(), b.mean()
    assert pd.difference == pytest.approx(pb - pa, abs=1e-15)
    assert pd.low == pytest.approx(pb - pa - np.hypot(pb - lb, ua - pa), abs=1e-12)
    assert pd.high == pytest.approx(pb - pa + np.hypot(ub - pb, pa - la), abs=1e-12)


def test_swapping_the_settings_negates_the_interval_and_keeps_the_test():
    a, b = table(20, 9, 3, 32)
    fwd, back = paired_difference(a, b), paired_difference(b, a)
    assert (back.difference, back.low, back.high) == pytest.approx((-fwd.difference, -fwd.high, -fwd.low), abs=1e-12)
    assert back.p_value == pytest.approx(fwd.p_value, rel=1e-12)
    assert fwd.difference == pytest.approx(6 / 64) and fwd.discordance == pytest.approx(12 / 64)


def test_mcnemar_exact_p_is_the_binomial_tail_of_the_discordant_pairs():
    """6 discordant pairs all one way: p = 2 / 2^6; none discordant: p = 1 and the interval holds 0."""
    assert paired_difference(*table(10, 0, 6, 10)).p_value == pytest.approx(2 / 2**6, rel=1e-12)
    same = paired_difference(*table(30, 0, 0, 34))
    assert same.p_value == 1.0 and same.difference == 0.0 and same.low < 0.0 < same.high


def test_pairing_narrows_the_interval_when_outcomes_agree():
    """Strongly correlated pairs (few discordant) give a much narrower interval than phi = 0 at the same
    marginals: the reason for the paired design."""
    paired = paired_difference(*table(30, 2, 0, 32))
    unpaired_like = paired_difference(*table(16, 16, 14, 18))   # marginals 30/64 and 32/64, phi ~ 0
    assert paired.high - paired.low < 0.5 * (unpaired_like.high - unpaired_like.low)


def test_interval_covers_the_true_difference_at_its_level():
    """Monte Carlo: 64 pairs, phi_A = 0.45, phi_B = 0.55, 30 % discordant; 3,000 draws cover the true 0.10
    in 95 % +- 2.5 % of them (the binomial spread of the estimate is 0.4 %)."""
    rng = np.random.default_rng(7)
    p = {"both": 0.35, "b_only": 0.20, "a_only": 0.10, "neither": 0.35}
    cover = 0
    for _ in range(3000):
        counts = rng.multinomial(64, list(p.values()))
        pd = paired_difference(*table(*counts))
        cover += pd.low <= 0.10 <= pd.high
    assert 0.925 <= cover / 3000 <= 0.975


def test_states_needed_for_a_half_width():
    """n = z^2 q / h^2: at 25 % discordance, +-0.1 needs 97 states; 4 x as many for half the width."""
    assert pairs_for_half_width(0.25, 0.1) == 97
    assert pairs_for_half_width(0.25, 0.05) == 385


def test_unequal_or_empty_outcomes_are_refused():
    with pytest.raises(ConfigError, match="3 and 2 pulses"):
        paired_difference([1, 0, 1], [1, 0])
    with pytest.raises(ConfigError, match="0 and 0 pulses"):
        paired_difference([], [])
