"""Per-grain stress: the exact virial identity, sign and symmetry at rest (Sec. IV.A)."""

import numpy as np

from grains import units
from grains.analysis.maps import grain_pressure
from grains.analysis.rest_records import rest_observables
from grains.analysis.stress import grain_moment, grain_stress, wall_contacts


def test_sum_of_grain_moments_equals_wall_and_net_force_moments(settled):
    """sum_i V_i sigma_i = -sum_walls x_c (x) f_w + sum_i x_i (x) F_i (internal contacts cancel
    because both members share the contact point): to rounding, 1e-10 of the largest term."""
    state = settled.state()
    lo, hi = settled.params.box.lower, settled.params.box.upper
    total = grain_moment(state, lo, hi).sum(axis=0)
    g, _, branch, fw = wall_contacts(state, lo, hi)
    x_c = state.x[g] + branch
    net_contact = state.f.copy()
    net_contact[:, 2] += settled.m * settled.params.numerics.gravity      # F_i = f_i - weight
    expected = np.einsum("ca,cb->ab", x_c, fw) - np.einsum("ia,ib->ab", state.x, net_contact)
    # the sum over contacts c of (x_c - x_i) (x) f_c = sum_c x_c (x) f_c - x_i (x) F_i; walls keep x_c
    assert np.allclose(total, expected, rtol=0, atol=1e-10 * np.abs(expected).max())


def test_fig7_per_grain_pressure_weighted_by_grain_volume_sums_to_the_box_virial(settled):
    """The Pi_i of Fig. 7, as the rest record stores them (Voigt, symmetrized) and grain_pressure reads them:
    sum_i V_i Pi_i with V_i = pi D_i^3 / 6 = tr(sum_i x_i (x) F_i - sum_walls x_c (x) f_w), to 1e-10 of
    the largest term (minus the trace of the moment identity above, sigma_i being -moment_i / V_i: the unit
    m g / d^2 and the grain's own volume, nothing else)."""
    state = settled.state()
    lo, hi = settled.params.box.lower, settled.params.box.upper
    Pi = grain_pressure(rest_observables(state, settled.params)["stress"])
    total = float(np.sum(units.grain_volume(state.radius) * Pi))
    g, _, branch, fw = wall_contacts(state, lo, hi)
    net_contact = state.f.copy()
    net_contact[:, 2] += settled.m * settled.params.numerics.gravity
    walls, grains = np.einsum("ca,ca->", state.x[g] + branch, fw), np.einsum("ia,ia->", state.x, net_contact)
    assert abs(total - (grains - walls)) < 1e-10 * max(abs(walls), abs(grains))
    assert total > 0                                                  # compression positive


def test_grain_stress_is_compressive_and_symmetric_at_rest(settled):
    """Pressure Pi = tr(sigma) > 0 for every loaded grain under gravity; the antisymmetric part
    (the grain's torque imbalance) below 1e-3 of the tensor norm at rest (net forces < 1e-4 m g)."""
    state = settled.state()
    sigma = grain_stress(state, settled.params.box.lower, settled.params.box.upper)
    Pi = np.trace(sigma, axis1=1, axis2=2)
    loaded = np.abs(sigma).sum(axis=(1, 2)) > 0
    assert loaded.sum() > 0.9 * settled.n
    assert np.all(Pi[loaded] > 0)
    norm = np.linalg.norm(sigma, axis=(1, 2))
    asym = np.linalg.norm(sigma - np.transpose(sigma, (0, 2, 1)), axis=(1, 2))
    assert np.all(asym[loaded] < 1e-3 * norm[loaded])
