"""dPi(r, n_p) = Pi(r, n_p + 1) - Pi(r, n_p) and the outcome labelling of pairs (Sec. IV.A)."""

import numpy as np
import pytest

from grains.analysis.increments import increments, moments, outcome_between, split_by_outcome


def test_increments_and_pair_outcome_follow_the_pulse_between_the_states():
    """Rest state n_p after n_p pulses; unjammed[n_p] the outcome of pulse n_p; the pair (n_p, n_p + 1)
    takes the outcome of pulse n_p + 1. Exact (integers)."""
    Pi = np.array([[1.0, 2.0], [4.0, 4.0], [4.0, 1.0], [0.0, 0.0]])
    unjammed = np.array([-1, 1, 0, 1])
    d = increments(Pi)
    assert np.array_equal(d, [[3, 2], [0, -3], [-4, -1]])
    between = outcome_between(unjammed)
    assert np.array_equal(between, [1, 0, 1])
    jam, unjam = split_by_outcome(d, between)
    assert np.array_equal(jam, [0, -3]) and np.array_equal(unjam, [3, 2, -4, -1])


def test_split_drops_no_pulse_and_refuses_bad_outcomes():
    """-1 (no pulse) is in neither group; a length mismatch or an unknown flag is refused."""
    jam, unjam = split_by_outcome(np.arange(3.0), np.array([-1, 0, 1]))
    assert jam.tolist() == [1.0] and unjam.tolist() == [2.0]
    with pytest.raises(ValueError, match="one per item"):
        split_by_outcome(np.arange(3.0), np.array([0, 1]))
    with pytest.raises(ValueError, match="0, 1 or -1"):
        split_by_outcome(np.arange(2.0), np.array([0, 2]))


def test_moments_of_a_known_sample():
    """Mean and sd (ddof 1) of 1..5: 3 and sqrt(2.5), exact; NaN for one value."""
    assert moments([1, 2, 3, 4, 5]) == (3.0, pytest.approx(np.sqrt(2.5), abs=1e-15))
    assert all(np.isnan(moments([1.0])))
