"""A packing at rest (Yade checkWeight; force balance at rest), rained or filled dilute."""

import numpy as np
import pytest

from grains.dem.packing import prepared
from grains.dem.params import RainParams, check_rain_fits, draw_diameters
from grains.dem.params import BoxParams, DEMParams, FillParams, GrainParams, PackingParams, RestCriterion
from grains.dem.rest import is_still
from grains.dem.walls import NAMES
from grains.errors import ConfigError, SimulationError
from tests.conftest import STRICT_REST

# the packings at rest under STRICT_REST: the rainfall (tests/conftest.py) and the dilute fill of the same
# scene and seed
AT_REST = ["settled", "filled"]
# the rest criterion of config/config.yaml (packing.rest): a frictionless packing never reaches STRICT_REST
CONFIG_REST = RestCriterion(max_speed=1.0e-2, ke_per_grain=1.0e-6)


@pytest.fixture(scope="module")
def filled(settled):
    """The rainfall's scene (250 grains, 6 x 6 x 16 d) and seed filled dilute at the default fraction
    0.1: a 37 d column, so in a raised box; settled to the rainfall's static equilibrium."""
    return prepared(settled.params, PackingParams(method="fill"), STRICT_REST, seed=7)


@pytest.fixture(params=AT_REST)
def packing(request):
    return request.getfixturevalue(request.param)


def _packing_fraction(sim) -> float:
    """Grain volume over the box's section times the mean height of the 20 highest centres [1]."""
    box = sim.params.box
    z_top = np.sort(sim.x[:, 2])[-20:].mean()
    return float(np.sum(4 / 3 * np.pi * sim.r**3) / (box.L_x * box.L_y * z_top))


def test_wall_forces_carry_the_weight_at_rest(packing):
    """Sum over the six walls of the vertical force on the grains = total weight, within 1e-4
    (the residual is sum_i f_i, below n x 1e-4 m g by the fixture's rest criterion)."""
    weight = packing.m.sum()
    assert packing.wall_forces()[:, 2].sum() == pytest.approx(weight, rel=1e-4)


def test_wall_contacts_obey_coulomb_and_the_top_wall_is_free(packing):
    """Each grain-wall contact: |F_t| <= mu F_n to rounding (1e-12); the top wall touches nothing.
    (The floor's share of the weight depends on the history of a shallow pile, so is not tested.)"""
    normals = np.zeros((6, 3))
    for k in range(6):
        normals[k, k // 2] = 1.0 if k % 2 == 0 else -1.0
    wf = packing.state().wall_force                      # (grain, wall, component)
    f_n = np.einsum("gkc,kc->gk", wf, normals)
    f_t = np.linalg.norm(wf - f_n[..., None] * normals[None], axis=2)
    assert np.all(f_t <= packing.params.contact.mu * np.abs(f_n) * (1 + 1e-12) + 1e-15)
    assert np.count_nonzero(f_n[:, NAMES.index("bottom")]) > 10
    assert not np.any(wf[:, NAMES.index("top")])


def test_no_contact_exceeds_the_coulomb_limit(packing):
    """|F_t| <= mu |F_n| on every grain-grain contact of the packing, to rounding (1e-12)."""
    state = packing.state()
    n = packing.x[state.contact_i] - packing.x[state.contact_j]
    n /= np.linalg.norm(n, axis=1)[:, None]
    f_n = np.einsum("ij,ij->i", state.contact_force, n)
    f_t = np.linalg.norm(state.contact_force - f_n[:, None] * n, axis=1)
    assert len(f_n) > packing.n                     # a connected packing: > 2 contacts per grain
    assert np.all(f_t <= packing.params.contact.mu * np.abs(f_n) * (1 + 1e-12) + 1e-15)


def test_internal_forces_cancel(packing):
    """The grain forces sum to weight plus wall forces: contacts between grains cancel, to
    rounding (1e-10 of the weight)."""
    total = packing.f.sum(axis=0)
    external = packing.wall_forces().sum(axis=0) + np.array([0.0, 0.0, -packing.m.sum()])
    assert np.all(np.abs(total - external) <= 1e-10 * packing.m.sum())


def test_packing_fraction_and_coordination_are_those_of_a_poured_frictional_packing(packing):
    """Agnolin & Roux: 0.59 (mu = 0.3) to 0.64 (frictionless); wall effects in a 6 d wide box
    lower it; contacts per grain between 3 and 6.5 (rattlers included)."""
    state = packing.state()
    assert 0.5 < _packing_fraction(packing) < 0.66
    coordination = 2 * len(state.contact_i) / packing.n
    assert 3.0 < coordination < 6.5


def test_the_preparation_numbers_its_grains_by_position(packing):
    """Layers of unit cells from the bottom, then rows in y, then x (neighbours.spatial_order):
    grains in contact get near indices: half the contacts join grains less than one layer's worth
    of grains apart (random numbering: a third of all grains)."""
    cell = np.floor((packing.x - packing.lower) / 1.0).astype(int)
    key = (cell[:, 2] * 1000 + cell[:, 1]) * 1000 + cell[:, 0]
    assert np.all(np.diff(key) >= 0)
    per_layer = packing.n / len(np.unique(cell[:, 2]))
    state = packing.state()
    assert np.median(state.contact_j - state.contact_i) < per_layer


def test_diameters_follow_the_truncated_gaussian():
    """Mean 1, sd 0.11 before truncation to [0.8, 1.2] (~1.8 sd): the truncated sd is 0.094;
    3 standard errors on 20,000 draws."""
    g = GrainParams(n=20000)
    d = draw_diameters(g, np.random.default_rng(0))
    assert d.min() >= 0.8 and d.max() <= 1.2
    assert abs(d.mean() - 1.0) < 3 * 0.094 / np.sqrt(g.n)
    assert d.std() == pytest.approx(0.0943, rel=0.03)


def test_a_pile_reaching_the_insertion_layer_is_refused():
    params = DEMParams(grains=GrainParams(n=1500), box=BoxParams(6.0, 6.0, 40.0))
    diameters = draw_diameters(params.grains, np.random.default_rng(0))
    with pytest.raises(ConfigError, match="dem.box.L_z = 40"):
        check_rain_fits(params, RainParams(layer=10.0), diameters)


def test_a_dilute_fill_comes_to_rest_in_the_scenes_box_beside_the_rainfall(settled, filled):
    """Raised to 38 d for the fill, the box is the scene's (16 d) again at rest; the packing passes the
    rainfall's rest test, lies inside the box (wall overlaps below 1e-2 d), its pair overlaps are below
    a tenth of the guard (0.25 of the smaller radius; 4.5e-3 of it measured), and its packing fraction
    is the rainfall's within 0.02 (0.585 against 0.587 measured; within 0.006 on seeds 7-10, while a
    frictionless preparation is 0.015 denser)."""
    assert filled.params == settled.params and filled.upper[2] == 16.0
    assert is_still(filled, STRICT_REST)
    assert np.all(filled.x - filled.r[:, None] > filled.lower - 1e-2)
    assert np.all(filled.x + filled.r[:, None] < filled.upper + 1e-2)
    gap = np.linalg.norm(filled.x[:, None] - filled.x[None], axis=2) - (filled.r[:, None] + filled.r[None])
    np.fill_diagonal(gap, np.inf)
    overlap = -gap / np.minimum(filled.r[:, None], filled.r[None])
    assert overlap.max() < 0.1 * filled.params.numerics.max_overlap
    assert _packing_fraction(filled) == pytest.approx(_packing_fraction(settled), abs=0.02)
    assert set(filled.phase_cost) == {"settle"}


@pytest.mark.parametrize("method", ["rain", "fill"])
def test_a_frictionless_preparation_is_returned_at_rest_with_the_runs_friction(rainfalls, method):
    """packing.mu = 0 on every contact while the packing is poured and settles (config/config.yaml's
    rest test: a frictionless packing creeps on below STRICT_REST), then settled again with the run's
    mu = 0.1: at rest under that friction, every contact within its Coulomb cap (1e-12) and some on it,
    on each of three seeds; and denser than the frictional rainfall of the same seed, beyond what
    separates two realizations: the mean gain over the seeds exceeds three standard errors (seeds 7-9:
    gains 0.010-0.016; a 250-grain pile's packing fraction varies by about 0.005 from one realization to
    the next, and seed 7 as rained with AVX-512's last bits gained 0.004 only)."""
    frictionless = PackingParams(method=method, rain=RainParams(layer=5.0), mu=0.0)
    gains = []
    for seed, frictional in rainfalls.items():
        params = frictional.params
        sim = prepared(params, frictionless, CONFIG_REST, seed=seed)
        assert sim.params == params and "resettle" in sim.phase_cost
        assert is_still(sim, CONFIG_REST)
        state = sim.state()
        n = sim.x[state.contact_i] - sim.x[state.contact_j]
        n /= np.linalg.norm(n, axis=1)[:, None]
        f_n = np.einsum("ij,ij->i", state.contact_force, n)
        f_t = np.linalg.norm(state.contact_force - f_n[:, None] * n, axis=1)
        assert np.all(f_t <= params.contact.mu * np.abs(f_n) * (1 + 1e-12) + 1e-15)
        assert np.max(f_t / np.abs(f_n)) > 0.5 * params.contact.mu        # the run's friction is mobilized
        gains.append(_packing_fraction(sim) - _packing_fraction(frictional))
    assert np.mean(gains) > 3.0 * np.std(gains, ddof=1) / np.sqrt(len(gains)), gains


def test_a_fill_that_settles_above_the_top_wall_is_stopped_naming_the_height():
    """80 grains in a 4 x 4 d section: a box 4.4 d high holds their volume (the 0.64 bound) but not the
    settled pile (its top grain reaches 5.4 d), which the fill, run in a raised box, reports."""
    params = DEMParams(grains=GrainParams(n=80), box=BoxParams(4.0, 4.0, 4.4))
    with pytest.raises(SimulationError, match=r"dilute fill: at rest, grain \d+ reaches z = [\d.]+, above "
                                              r"the top wall dem.box.L_z = 4.4"):
        prepared(params, PackingParams(method="fill"), CONFIG_REST, seed=1)


def test_a_fill_too_dense_for_its_column_is_stopped_before_any_step():
    """At fraction 0.3 the 6 x 6 d section leaves the centres of 1.2 d grains 4.8 x 4.8 d: random
    sequential addition would need 0.5, beyond its jamming near 0.38."""
    params = DEMParams(grains=GrainParams(n=250), box=BoxParams(6.0, 6.0, 16.0))
    with pytest.raises(SimulationError, match=r"dilute fill: only \d+ of 250 grains fit .* "
                                              r"\(packing.fill.fraction = 0.3\)"):
        prepared(params, PackingParams(method="fill", fill=FillParams(fraction=0.3)), CONFIG_REST, seed=1)
