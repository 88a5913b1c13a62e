"""Fixtures shared by all test folders."""

import shutil

import numpy as np
import pytest

from grains.analysis import series
from grains.dem.packing import rainfall
from grains.dem.params import BoxParams, DEMParams, GrainParams, RainParams, RestCriterion
from grains.pulses.protocol import sweep_amplitudes
from grains.pulses.sweep import with_steps
from tests.helpers import SYNTH_DEM, files_like, summary_like
from tests.workflow.tiny import ROOT, copy_repo, snakemake

SMALL = DEMParams(grains=GrainParams(n=250), box=BoxParams(6.0, 6.0, 16.0))
RAIN = RainParams(layer=5.0)
# At rest in the sense of statics: every grain's net force below 1e-4 m g (a rolling rattler
# passes), slow translations (1e-3 sqrt(g d)), little kinetic energy.
STRICT_REST = RestCriterion(max_speed=1.0e-3, ke_per_grain=1.0e-9, max_force=1.0e-4, check_every=0.25,
                            hold=2, max_time=200.0)


@pytest.fixture(scope="session")
def settled():
    """A small packing rained and settled to static equilibrium (net forces < 1e-4 m g), built once
    per test session."""
    return rainfall(SMALL, RAIN, STRICT_REST, seed=7, threads=1)


@pytest.fixture(scope="session")
def rainfalls(settled):
    """The same scene rained and settled with seeds 7 (``settled``), 8 and 9: a test of the physics of a
    random packing holds on several realizations, not on one."""
    return {7: settled, **{seed: rainfall(SMALL, RAIN, STRICT_REST, seed=seed, threads=1) for seed in (8, 9)}}


@pytest.fixture(scope="session")
def regime_maps():
    """Stage maps (grains.analysis.series.stress_maps_stage) of three synthetic series, one per regime of
    Fig. 7: unjamming probability 5 %, 50 %, 95 % at P_DEM = 9, 10, 11 (20 rest states, 400 grains)."""
    cases = ((1, 0.05, 9.0), (2, 0.5, 10.0), (3, 0.95, 11.0))  # seed, P(unjam), P_DEM
    return {regime: series.stress_maps_stage(*files_like(seed, p, P), SYNTH_DEM, {})
            for regime, (seed, p, P) in zip(series.REGIMES, cases)}


@pytest.fixture(scope="session")
def regime_series():
    """(rest, summary) files (tests.helpers.files_like) of three synthetic series, one per regime of Fig. 7:
    unjamming probability 5 %, 50 %, 95 % at P_DEM = 9, 10, 11 (20 rest states, 400 grains)."""
    cases = ((1, 0.05, 9.0), (2, 0.5, 10.0), (3, 0.95, 11.0))  # seed, P(unjam), P_DEM
    return {regime: files_like(seed, p, P) for regime, (seed, p, P) in zip(series.REGIMES, cases)}


@pytest.fixture(scope="session")
def dem_like():
    """Pulse outcomes drawn from the two-state model (tests.helpers.FIT_TRUTH) in the layout of the
    series summaries: 6 series of 300 pulses (P_DEM 9-11.5) and two sweeps (two packings) of two cycles
    8 -> 12 -> 8 by 0.5, N = 10."""
    rng = np.random.default_rng(2)
    summaries = {f"s{P:g}": summary_like(np.full(300, P), rng) for P in (9.0, 9.5, 10.0, 10.5, 11.0, 11.5)}
    steps, branch, cycle = sweep_amplitudes(np.arange(8.0, 12.01, 0.5), cycles=2)
    sweeps = [with_steps(summary_like(np.repeat(steps, 10), rng), 10, branch, cycle) for _ in range(2)]
    return summaries, sweeps


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    """The tiny config run end to end once per test session, locally (under 3 minutes on 2 cores, numba
    cache warm or not): the workflow tests and the SLURM test's reference."""
    repo = copy_repo(tmp_path_factory.mktemp("tiny"), ROOT / "tests" / "tiny" / "config" / "config.yaml")
    snakemake(repo)
    yield repo
    shutil.rmtree(repo, ignore_errors=True)
