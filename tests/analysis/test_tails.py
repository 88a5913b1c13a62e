"""Tail fits of the increments (Sec. IV.A): the method tells exponential, power-law, Gaussian tails apart."""

import numpy as np
import pytest

from grains.analysis import tails

N = 5000          # samples per draw: 500 excesses above the 0.9 quantile
SEEDS = range(20)
DRAWS = {
    "exponential": lambda rng: rng.laplace(0.0, 3.0, N),
    "power_law": lambda rng: rng.choice([-1.0, 1.0], N) * rng.pareto(2.0, N),   # Lomax: |x|^-3 tail
    "gaussian": lambda rng: rng.normal(0.0, 30.0, N),
}


@pytest.mark.parametrize("family", tails.FAMILIES)
def test_method_picks_the_family_that_drew_the_sample(family):
    """20 fixed seeds of 5000 draws: the smallest AIC names the right family in at least 18 (the rate
    measured is 19-20 of 20; a wrong pick happens for the closest pair, Gaussian vs exponential)."""
    picks = [tails.compare_tails(DRAWS[family](np.random.default_rng(s))).selected for s in SEEDS]
    assert picks.count(family) >= 18, picks


def test_closed_form_fits_and_vuong_sign():
    """Exponential excesses of scale 2 give l = 2 (+- 5 % at 4000 excesses); Pareto alpha = 3 gives 3
    (+- 5 %); the Vuong statistic favours the true family (V > 2, p < 0.05) and is antisymmetric."""
    rng = np.random.default_rng(5)
    u = 1.0
    a = u + rng.exponential(2.0, 4000)
    assert tails.fit("exponential", a, u) == pytest.approx(2.0, rel=0.05)
    assert tails.fit("power_law", u * (1 + rng.pareto(2.0, 4000)), u) == pytest.approx(3.0, rel=0.05)
    res = tails.compare_tails(rng.laplace(0, 1, 20000))
    i, j = tails.FAMILIES.index("exponential"), tails.FAMILIES.index("gaussian")
    assert res.vuong[i, j] > 2 and res.p_value[i, j] < 0.05
    assert res.vuong[j, i] == pytest.approx(-res.vuong[i, j], abs=1e-12)


def test_gaussian_fit_recovers_the_width():
    """Tail of N(0, 30) above its 0.9 quantile: s = 30 within 5 % (2000 excesses)."""
    u, a = tails.tail_sample(np.random.default_rng(2).normal(0, 30, 20000), 0.9)
    assert tails.fit("gaussian", a, u) == pytest.approx(30.0, rel=0.05)


def test_short_tail_gives_no_fit():
    """Fewer than 10 excesses: NaN fits and no selection."""
    res = tails.compare_tails(np.arange(50.0), 0.9)
    assert res.selected == "" and np.isnan(res.aic).all()
