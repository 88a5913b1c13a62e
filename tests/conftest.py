"""Fixtures shared by all test folders."""

import pytest

from grains.dem.packing import RainParams, rainfall
from grains.dem.params import BoxParams, DEMParams, GrainParams, RestCriterion

SMALL = DEMParams(grains=GrainParams(n=250), box=BoxParams(6.0, 6.0, 16.0))
RAIN = RainParams(layer=5.0)
STRICT_REST = RestCriterion(max_speed=1.0e-5, ke_per_grain=1.0e-12, check_every=0.25, hold=2, max_time=200.0)


@pytest.fixture(scope="session")
def settled():
    """A small packing rained and settled to a strict rest (max speed 1e-5 sqrt(g d)), built once
    per test session."""
    return rainfall(SMALL, RAIN, STRICT_REST, seed=7, threads=1)
