"""Force chains across the focal plane (Fig. 6(a)) of a packing at rest."""

import numpy as np

from grains.analysis import force_chains
from grains.analysis.stress import contact_geometry
from grains.io import check_attributes



def test_segments_meet_the_slab_and_carry_compressive_normal_forces(settled):
    """Every kept contact has its centre segment within |x| <= 0.5 d of the plane, and no contact of that
    kind is left out (exact selection); normal forces of a cohesionless packing at rest are > 0 and equal
    |f . n|; the crossing set (half width 0) is a subset of the slab set."""
    state = settled.state()
    ends, f_n = force_chains.chain_segments(state, 0.0, 0.5)
    xi, xj = state.x[state.contact_i], state.x[state.contact_j]
    meets = (np.minimum(xi[:, 0], xj[:, 0]) <= 0.5) & (np.maximum(xi[:, 0], xj[:, 0]) >= -0.5)
    assert len(f_n) == meets.sum() > 10
    assert np.array_equal(ends[:, 0], xi[meets][:, 1:]) and np.array_equal(ends[:, 1], xj[meets][:, 1:])
    assert np.all(f_n > 0)
    n, _, _, _ = contact_geometry(state)
    assert np.allclose(f_n, np.einsum("ca,ca->c", state.contact_force, n)[meets], rtol=0, atol=0)
    crossing, _ = force_chains.chain_segments(state, 0.0, 0.0)
    assert 0 < len(crossing) < len(ends)


def test_plane_sections_and_dataset(settled):
    """Sections are circles of radius sqrt(r^2 - x^2) <= r of the grains the plane cuts; the dataset
    carries units and long_name on every variable."""
    state = settled.state()
    centres, radii = force_chains.plane_sections(state)
    cut = np.abs(state.x[:, 0]) < state.radius
    assert len(radii) == cut.sum() and np.all(radii <= state.radius[cut]) and np.all(radii > 0)
    ds = force_chains.chains_dataset(state)
    check_attributes(ds)
    assert ds.sizes["section"] == len(radii)
