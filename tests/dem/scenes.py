"""Small scenes shared by the engine tests."""

import numpy as np

from grains.dem.integrate import Simulation
from grains.dem.params import BoxParams, ContactParams, DEMParams, GrainParams, NumericsParams
from grains.dem.state import GrainState


def scene(x, radius, v=None, w=None, *, box=(20.0, 20.0, 20.0), gravity=1.0, dt=5.0e-4, threads=1,
          **contact) -> Simulation:
    """A Simulation of the given grains (positions [d], radii [d], velocities, spins)."""
    radius = np.asarray(radius, float)
    params = DEMParams(
        contact=ContactParams(**contact),
        grains=GrainParams(n=len(radius), d_min=min(1.0, 2 * radius.min()), d_max=max(1.0, 2 * radius.max())),
        box=BoxParams(*box),
        numerics=NumericsParams(dt=dt, gravity=gravity, max_dt_fraction=0.3),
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
