"""Static observables of a packing (grains.analysis.static) on exact configurations."""

import numpy as np
import pytest

from grains.analysis.static import bottom_share, bulk_packing_fraction, overlaps, static_observables
from grains.dem.state import GrainState


def test_simple_cubic_lattice_has_packing_fraction_pi_over_6():
    """Touching unit spheres on a cubic lattice of spacing 1 fill pi/6 of space; centre counting over a
    region of whole cells is exact."""
    g = np.arange(8) + 0.5
    x = np.array([(a - 4.0, b - 4.0, c) for a in g for b in g for c in g])
    state = GrainState.at_rest(x, np.full(len(x), 0.5))
    phi = bulk_packing_fraction(state, (-4.0, -4.0, 0.0), (4.0, 4.0, 20.0), margin=1.0)
    assert phi == pytest.approx(np.pi / 6.0, rel=1e-12)


def test_overlap_is_the_depth_over_the_smaller_radius():
    state = GrainState.at_rest([[0.0, 0.0, 1.0], [0.99, 0.0, 1.0]], [0.6, 0.4])
    state.contact_i, state.contact_j = np.array([0]), np.array([1])
    state.contact_xi, state.contact_force = np.zeros((1, 3)), np.zeros((1, 3))
    np.testing.assert_allclose(overlaps(state), [(1.0 - 0.99) / 0.4], rtol=1e-12)


def test_floor_and_side_walls_carry_the_weight_together(settled):
    """At static equilibrium (net force below 1e-4 m g on each grain) the walls' vertical forces add up
    to the weight, so the floor's share and the side walls' share add up to 1 within n 1e-4 / weight;
    the side walls' friction may push either way (a share above 1 is possible)."""
    state = settled.state()
    weight = float(np.sum((2.0 * state.radius) ** 3))
    sides = float(np.sum(state.wall_force[:, :4, 2])) / weight
    assert bottom_share(state) + sides == pytest.approx(1.0, abs=settled.n * 1e-4 / weight)


def test_observables_of_the_settled_packing_are_physical(settled):
    state = settled.state()
    p = settled.params
    obs = static_observables(state, p.box.lower, p.box.upper)
    assert 0.55 < obs["phi_bulk"] < 0.66  # random packings of frictional spheres
    assert 3.0 < obs["Z_mean"] < 6.5  # isostatic frictional 4 .. frictionless 6, rattlers lower
    assert 0 < obs["overlap_mean"] < obs["overlap_max"] < p.numerics.max_overlap
    assert 0.5 < obs["bottom_share"] < 1.1


def test_no_bulk_region_is_refused():
    state = GrainState.at_rest([[0.0, 0.0, 0.5]], [0.5])
    with pytest.raises(ValueError, match="no bulk region"):
        bulk_packing_fraction(state, (-1.0, -1.0, 0.0), (1.0, 1.0, 5.0), margin=1.0)
