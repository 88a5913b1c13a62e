"""PDFs on shared bins (Fig. 7): normalization and agreement with a known density."""

import numpy as np
import pytest

from grains.analysis import pdf


def test_density_integrates_to_one_on_common_edges():
    """sum p_k w_k = 1 for every sample on the shared edges (all samples inside), to rounding (1e-12)."""
    rng = np.random.default_rng(0)
    a, b = rng.normal(0, 1, 1000), rng.exponential(2.0, 300)
    edges = pdf.common_edges(a, b, np.zeros(0), bins=40)
    for s in (a, b):
        assert np.sum(pdf.density(s, edges) * np.diff(edges)) == pytest.approx(1.0, abs=1e-12)
    assert np.isnan(pdf.density(np.zeros(0), edges)).all()


def test_density_of_a_large_gaussian_sample_matches_the_normal_density():
    """10^6 normal draws on 0.2-wide bins near the mode: within 1 % of the bin-averaged density (the
    Poisson error per bin is ~0.3 %)."""
    rng = np.random.default_rng(1)
    edges = np.linspace(-1, 1, 11)
    p = pdf.density(rng.normal(size=1_000_000), edges)
    from scipy.stats import norm
    expected = np.diff(norm.cdf(edges)) / np.diff(edges)
    assert np.allclose(p, expected, rtol=1e-2)
    assert np.allclose(pdf.centres(edges), np.linspace(-0.9, 0.9, 10))
