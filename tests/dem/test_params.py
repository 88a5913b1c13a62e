"""Bad parameters are refused before any work, naming the field, the value and what is allowed."""

import numpy as np
import pytest

from grains.dem.integrate import Simulation
from grains.dem.params import (BoxParams, ContactParams, DEMParams, GrainParams, NumericsParams,
                               PackingParams, shortest_collision)
from grains.dem.state import GrainState
from grains.errors import ConfigError


@pytest.mark.parametrize("kwargs, pattern", [
    ({"k_n": -1.0}, r"dem.contact.k_n = -1.0: must be > 0"),
    ({"k_n": 0.0}, r"dem.contact.k_n = 0.0: must be > 0"),
    ({"e": 0.0}, r"dem.contact.e = 0.0: must be in \(0, 1\]"),
    ({"e": 1.3}, r"dem.contact.e = 1.3: must be in \(0, 1\]"),
    ({"mu": -0.1}, r"dem.contact.mu = -0.1: must be >= 0"),
    ({"k_t": -5.0}, r"dem.contact.k_t = -5.0: must be > 0"),
    ({"e": float("nan")}, r"dem.contact.e = nan: must be a finite number"),
    ({"k_n": "1e4"}, r"dem.contact.k_n = '1e4': must be a finite number"),
])
def test_contact_parameters_out_of_range_are_refused(kwargs, pattern):
    with pytest.raises(ConfigError, match=pattern):
        ContactParams(**kwargs)


def test_zero_grains_are_refused():
    with pytest.raises(ConfigError, match=r"dem.grains.n = 0: must be an integer >= 1"):
        GrainParams(n=0)
    box = BoxParams()
    with pytest.raises(ConfigError, match="0 grains"):
        GrainState.at_rest(np.zeros((0, 3)), np.zeros(0)).check_inside(box)


def test_box_too_small_for_the_grains_is_refused():
    with pytest.raises(ConfigError, match=r"dem.box.L_x = 1: must exceed the largest diameter"):
        DEMParams(box=BoxParams(L_x=1.0))
    with pytest.raises(ConfigError, match=r"dem.grains.n = 7500: .* cannot fit"):
        DEMParams(box=BoxParams(10.0, 20.0, 5.0))


def test_time_step_beyond_the_collision_fraction_is_refused_naming_the_pair():
    t_c, pair = shortest_collision(ContactParams(), GrainParams())
    assert "d_min = 0.8" in pair
    assert t_c == pytest.approx(0.01591, rel=1e-3)          # dem.md sec. 2.2 table
    DEMParams(numerics=NumericsParams(dt=0.05 * t_c))       # at the limit: accepted
    with pytest.raises(ConfigError, match=r"dem.numerics.dt = 0.001: must be <= 0.000795.*two grains of "
                                          r"diameter d_min = 0.8"):
        DEMParams(numerics=NumericsParams(dt=1.0e-3))


def test_unknown_keys_are_refused():
    with pytest.raises(ConfigError, match=r"dem.contact: unknown keys \['kn'\]"):
        DEMParams.from_dict({"contact": {"kn": 1.0}})


def test_grain_outside_the_box_and_bad_thread_counts_are_refused():
    params = DEMParams(grains=GrainParams(n=1), box=BoxParams(4.0, 4.0, 4.0))
    with pytest.raises(ConfigError, match=r"grain 0 at \[0.0, 0.0, 5.0\] is outside the box"):
        Simulation(params, GrainState.at_rest([[0.0, 0.0, 5.0]], [0.5]))
    with pytest.raises(ConfigError, match=r"threads = 0: must be an integer in \[1, "):
        Simulation(params, GrainState.at_rest([[0.0, 0.0, 1.0]], [0.5]), threads=0)


@pytest.mark.parametrize("dem, pattern", [
    ({"focus": {"z0": -1.0}}, r"dem.focus.z0 = -1.0: must be >= 0"),
    ({"focus": {"z0": 50.0}}, r"dem.focus.z0 = 50.0: must be below the top wall, dem.box.L_z = 50"),
    ({"focus": {"z0": 12.0}, "box": {"L_z": 10.0}, "grains": {"n": 100}},
     r"dem.focus.z0 = 12.0: must be below the top wall, dem.box.L_z = 10"),
    ({"focus": {"size_exponent": 3.5}}, r"dem.focus.size_exponent = 3.5: must be in \[0, 3\]"),
    ({"focus": {"size_exponent": -0.5}}, r"dem.focus.size_exponent = -0.5: must be in \[0, 3\]"),
    ({"contact": {"mu_wall": -0.1}}, r"dem.contact.mu_wall = -0.1: must be >= 0"),
    ({"contact": {"mu_wall": "0.2"}}, r"dem.contact.mu_wall = '0.2': must be a finite number"),
    ({"contact": {"mu_floor": -0.1}}, r"dem.contact.mu_floor = -0.1: must be >= 0"),
    ({"contact": {"mu_floor": float("nan")}}, r"dem.contact.mu_floor = nan: must be a finite number"),
])
def test_focus_and_wall_friction_out_of_range_are_refused(dem, pattern):
    """Each refusal is one line naming the field and the value."""
    with pytest.raises(ConfigError, match=pattern) as refused:
        DEMParams.from_dict(dem)
    assert "\n" not in str(refused.value)


@pytest.mark.parametrize("packing, pattern", [
    ({"fill": {"fraction": 0.5}}, r"packing.fill.fraction = 0.5: must be in \(0, 0.3\]"),
    ({"fill": {"fraction": 0.0}}, r"packing.fill.fraction = 0.0: must be in \(0, 0.3\]"),
    ({"fill": {"fractoin": 0.1}}, r"packing.fill: unknown keys \['fractoin'\]"),
    ({"method": "pour"}, r"packing.method = 'pour': must be one of \['rain', 'fill'\]"),
    ({"mu": -0.2}, r"packing.mu = -0.2: must be >= 0"),
    ({"mu": float("inf")}, r"packing.mu = inf: must be a finite number"),
])
def test_packing_preparation_out_of_range_is_refused(packing, pattern):
    """Each refusal is one line naming the field and the value."""
    with pytest.raises(ConfigError, match=pattern) as refused:
        PackingParams.from_dict(packing)
    assert "\n" not in str(refused.value)


def test_the_new_keys_default_to_the_papers_model():
    """z0 = 0 and k = 0 (the force of Sec. II.D), the walls with the grains' friction, rainfall with the
    run's friction."""
    params = DEMParams.from_dict({})
    assert (params.focus.z0, params.focus.size_exponent) == (0.0, 0.0)
    assert params.contact.mu_wall is None and params.contact.wall_friction == params.contact.mu
    assert params.contact.mu_floor is None and params.contact.floor_friction == params.contact.mu
    assert PackingParams.from_dict({"rest": {}, "seeds": [1]}) == PackingParams(method="rain", mu=None)
