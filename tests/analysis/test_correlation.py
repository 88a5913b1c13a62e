"""Eq. (correl): C of two pressure maps is 1 for identical maps, invariant to offset and positive scale."""

import numpy as np
import pytest

from grains.analysis.correlation import correlation, successive_correlation


@pytest.fixture
def maps():
    rng = np.random.default_rng(3)
    return rng.normal(50, 10, (4, 12, 8))


def test_identity_offset_scale_and_sign(maps):
    """C(a, a) = 1, C(a, 3 a + 7) = 1, C(a, -a) = -1, C(a + c, b) = C(a, b): to rounding (1e-12)."""
    a, b = maps[0], maps[1]
    assert correlation(a, a) == pytest.approx(1.0, abs=1e-12)
    assert correlation(a, 3.0 * a + 7.0) == pytest.approx(1.0, abs=1e-12)
    assert correlation(a, -a) == pytest.approx(-1.0, abs=1e-12)
    assert correlation(a + 100.0, 0.5 * b) == pytest.approx(correlation(a, b), abs=1e-12)
    assert abs(correlation(a, b)) < 0.3                            # independent maps of 96 cells: |C| ~ 0.1


def test_known_mixture_and_mask(maps):
    """b = a + noise of the same variance: C = 1 / sqrt(2) for large maps (10^5 cells: +- 0.005);
    a mask restricts the average to its cells (a mask of the cells where the maps agree gives 1)."""
    rng = np.random.default_rng(4)
    a = rng.normal(size=100_000)
    assert correlation(a, a + rng.normal(size=a.size)) == pytest.approx(2**-0.5, abs=0.005)
    b = maps[1].copy()
    mask = np.zeros(b.shape, bool)
    mask[:6] = True
    b[:6] = maps[0][:6]
    assert correlation(maps[0], b, mask) == pytest.approx(1.0, abs=1e-12)


def test_successive_correlation_pairs_rest_states_n_and_n_plus_1(maps):
    """C(n_p) correlates map n_p with map n_p + 1: one fewer value than maps, exact on rounding."""
    stack = maps.copy()
    stack[2] = 2.0 * stack[1] + 1.0                                # pair (1, 2) identical up to scale
    C = successive_correlation(stack)
    assert C.shape == (3,)
    assert C[1] == pytest.approx(1.0, abs=1e-12)
    assert C[0] == pytest.approx(correlation(stack[0], stack[1]), abs=1e-15)
