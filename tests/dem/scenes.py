"""Small scenes shared by the engine tests."""

import numpy as np

from grains.dem.integrate import Simulation
from grains.dem.params import BoxParams, ContactParams, DEMParams, GrainParams, NumericsParams
from grains.dem.state import GrainState


def scene(x, radius, v=None, w=None, *, box=(20.0, 20.0, 20.0), gravity=1.0, dt=5.0e-4, threads=1,
          max_dt_fraction=0.05, **contact) -> Simulation:
    """A Simulation of the given grains (positions [d], radii [d], velocities, spins); the size range
    is that of the radii (and includes 1)."""
    radius = np.asarray(radius, float)
    d_min, d_max = min(1.0, 2 * radius.min()), max(1.0, 2 * radius.max())
    params = DEMParams(
        contact=ContactParams(**contact),
        grains=GrainParams(n=len(radius), d_sd=0.11 if d_min < d_max else 0.0, d_min=d_min, d_max=d_max),
        box=BoxParams(*box),
        numerics=NumericsParams(dt=dt, gravity=gravity, max_dt_fraction=max_dt_fraction),
    )
    state = GrainState.at_rest(x, radius)
    if v is not None:
        state.v[:] = v
    if w is not None:
        state.w[:] = w
    sim = Simulation(params, state, threads=threads)
    sim.f[:, 2] = -sim.m * gravity          # forces at t = 0 for the first half kick
    return sim


def pair_overlap(sim, i=0, j=1) -> float:
    return sim.r[i] + sim.r[j] - float(np.linalg.norm(sim.x[i] - sim.x[j]))


def head_on(r_i, r_j, speed, gap=0.05, **kwargs) -> Simulation:
    """Two grains gap [d] apart on the x axis, closing at speed [sqrt(g d)], without gravity."""
    return scene([[-r_i - gap, 0, 10], [r_j + gap, 0, 10]], [r_i, r_j],
                 v=[[speed / 2, 0, 0], [-speed / 2, 0, 0]], gravity=0.0, **kwargs)


def through_contact(sim, touching) -> int:
    """Advance step by step until touching(sim) has held and ended; returns how many steps it held."""
    steps = 0
    while True:
        sim.advance(1)
        if touching(sim):
            steps += 1
        elif steps:
            return steps
