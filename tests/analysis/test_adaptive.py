"""The adaptive threshold design (grains.analysis.adaptive) and the scan's rounds (grains.analysis.scan):
the expected posterior variance against its closed form on two hypotheses and the law of total variance,
where the design puts a round, that a packing never repeats an amplitude, and the stop."""

import numpy as np
import pytest
import xarray as xr

from grains.analysis import adaptive, scan
from grains.errors import ConfigError

PRIOR = adaptive.Prior(10.0, 16.0, 0.05, 3.0)
SCAN = {"seeds": [1, 2], "P_DEM": [10.0, 16.0], "width": [0.05, 3.0], "resolution": 0.25, "n_pulses": 4,
        "half_width": 0.3, "max_rounds": 3, "level": 0.95}


@pytest.mark.parametrize(("args", "name"), [((12.0, 11.0, 0.1, 1.0), r"scan.P_DEM = \[12.0, 11.0\]"),
                                            ((10.0, 12.0, 0.0, 1.0), r"scan.width = \[0.0, 1.0\]")])
def test_a_prior_without_a_range_is_refused_by_name(args, name):
    with pytest.raises(ConfigError, match=name):
        adaptive.Prior(*args)


def test_without_data_the_posterior_is_the_prior_flat_on_the_grid():
    c, w, p = adaptive.posterior(PRIOR, [], [], [])
    assert p.size == PRIOR.n_c * PRIOR.n_w and np.allclose(p, 1.0 / p.size, rtol=1e-12)
    assert (c.min(), c.max()) == (10.0, 16.0) and w.min() == pytest.approx(0.05) and w.max() == pytest.approx(3.0)
    mean, low, high = adaptive.centre_interval(c, p, 0.95)
    assert mean == pytest.approx(13.0, abs=1e-12)
    assert low == pytest.approx(10.15, abs=0.03) and high == pytest.approx(15.85, abs=0.03)   # 2.5 % tails


def test_expected_variance_on_two_hypotheses_is_the_closed_form():
    """c = 0 or 1 with probabilities 0.3, 0.7; one pulse unjams with 0.2 under the first, 0.9 under the
    second. By hand: P(y=1) = 0.69, P(c=1 | y=1) = 0.63/0.69; P(y=0) = 0.31, P(c=1 | y=0) = 0.07/0.31;
    E Var = sum_y P(y) q_y (1 - q_y). To 1e-12."""
    c, p = np.array([0.0, 1.0]), np.array([0.3, 0.7])
    joint = np.array([[0.8, 0.1], [0.2, 0.9]])           # rows: y = 0, 1
    by_hand = sum(py * q * (1 - q) for py, q in ((0.31, 0.07 / 0.31), (0.69, 0.63 / 0.69)))
    assert adaptive.expected_variance(joint, c, p) == pytest.approx(by_hand, abs=1e-12)


def test_an_uninformative_round_leaves_the_variance_and_an_informative_one_lowers_it():
    """Law of total variance: a round whose outcome does not depend on the hypothesis keeps the prior
    variance exactly (to 1e-12); one at the prior's centre lowers it, one far outside the range barely."""
    c, w, p = adaptive.posterior(PRIOR, [], [], [])
    prior_var = np.sum(p * c * c) - np.sum(p * c) ** 2
    flat = np.ones((1, c.size))
    assert adaptive.expected_variance(flat, c, p) == pytest.approx(prior_var, rel=1e-12)
    at_centre = adaptive.expected_variance(adaptive.with_chain(flat, 13.0, 4, c, w), c, p)
    far = adaptive.expected_variance(adaptive.with_chain(flat, 40.0, 4, c, w), c, p)
    assert at_centre < 0.8 * prior_var and far > 0.999 * prior_var
    # the outcomes of a chain of n pulses are a distribution under every hypothesis
    np.testing.assert_allclose(adaptive.outcome_likelihoods(13.0, 4, c, w).sum(axis=0), 1.0, rtol=1e-12)


def test_the_design_goes_where_the_threshold_is_and_never_repeats_a_packing():
    """Chains that put P_1/2 near 13.2 (0/4 at 12.5, 4/4 at 14, 2/4 at 13.25): the next round's chains lie
    within a unit of it; a packing that has run 13.25 does not run it again; a packing that has run every
    candidate gets none (NaN)."""
    P, k, N = [12.5, 14.0, 13.25], [0, 4, 2], [4, 4, 4]
    nxt = adaptive.next_round(PRIOR, P, k, N, [{12.5, 13.25}, {14.0}], 4, 0.25)
    assert np.all(np.abs(nxt - 13.2) <= 1.0) and not np.isclose(nxt[0], 13.25)
    every = set(adaptive.candidates(PRIOR, 0.25).tolist())
    assert len(every) == 25
    nxt = adaptive.next_round(PRIOR, P, k, N, [every, set()], 4, 0.25)
    assert np.isnan(nxt[0]) and np.isfinite(nxt[1])


def chain(P, outcomes, seed, scan_round):
    return xr.Dataset({"P_DEM": ("pulse", np.full(len(outcomes), P)),
                       "unjammed": ("pulse", np.asarray(outcomes, bool))},
                      attrs={"seed": seed, "scan_round": scan_round})


def test_a_round_asks_one_chain_per_packing_until_the_stop():
    """Round 0 (no chains) asks an amplitude of the range from every packing; a threshold pinned by 400
    pulses on each side of 13.1 stops the scan as resolved; round max_rounds stops it whatever the data,
    saying why; the design records the pulses so far and carries units."""
    first = scan.design_stage([], SCAN, 0)
    amps = scan.round_amplitudes(first)
    assert sorted(amps) == [1, 2] and all(10.0 <= P <= 16.0 for P in amps.values()) and first.attrs["stop"] == ""
    sharp = [chain(P, [P > 13.1] * 200, s, 0) for s in (1, 2) for P in (13.0, 13.25)]
    done = scan.design_stage(sharp, SCAN, 1)
    assert scan.round_amplitudes(done) == {} and done.attrs["stop"].startswith("P_1/2 resolved to +-0.3")
    assert int(done.pulses) == 800 and 13.0 <= float(done.P_half) <= 13.25
    loose = [chain(13.0, [1, 0, 0, 1], 1, 0)]
    assert scan.round_amplitudes(scan.design_stage(loose, SCAN, 1))
    last = scan.design_stage(loose, SCAN, 3)
    assert scan.round_amplitudes(last) == {} and "scan.max_rounds = 3 rounds run (4 pulses)" in last.attrs["stop"]
    for name, var in last.variables.items():
        assert "long_name" in var.attrs and "units" in var.attrs, name
