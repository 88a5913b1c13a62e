"""Static observables of the focal region (Sec. IV.A) on a packing at rest."""

import numpy as np

from grains.analysis import structure
from grains.analysis.stress import coordination, grain_stress



def test_focal_mask_is_the_ellipsoid_of_the_focused_force():
    """Points on the k = 2 ellipsoid's axes are in, just beyond are out (exact)."""
    x = np.array([[2.0, 0, 0], [2.01, 0, 0], [0, 0, 5.0], [0, 0, 5.01], [1.0, 1.0, 2.5]])
    assert structure.focal_mask(x).tolist() == [True, False, True, False, True]


def test_observables_of_a_packing_at_rest(settled):
    """Over the whole packing: Z is the mean contact number with walls, Pi the trace of the volume-averaged
    tensor (to rounding), 0 <= A <= 1 (compressive), 0 <= theta <= 90, normalized forces have mean 1."""
    state = settled.state()
    box = settled.params.box
    everyone = np.ones(state.n, bool)
    obs = structure.observables(state, box.lower, box.upper, everyone)
    assert obs["Z"] >= coordination(state).mean()
    sigma = grain_stress(state, box.lower, box.upper)
    assert np.isclose(obs["Pi"], np.trace(structure.region_tensor(sigma, state.radius, everyone)), rtol=1e-12)
    assert 0 <= obs["A"] <= 1 and 0 <= obs["theta"] <= 90 and obs["f_cv"] > 0
    f = structure.normalized_forces(state)
    assert abs(f.mean() - 1) < 1e-12
    focal = structure.observables(state, box.lower, box.upper, structure.focal_mask(state.x))
    assert np.isfinite(list(focal.values())).all()
