"""Small scenes of explicit grains: a few grains at given positions, radii and velocities in a box, for
the engine's tests and the head-on collision of the speed/accuracy study (grains.tradeoff.collision).

The size range of a scene is that of its radii, widened to include the mean diameter 1 d that
GrainParams requires; no diameter is drawn from it (d_sd = 0), it only bounds the grains the time
step is checked for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from grains.dem.integrate import Simulation
from grains.dem.params import BoxParams, ContactParams, DEMParams, GrainParams, NumericsParams
from grains.dem.state import GrainState


def size_range(radius) -> GrainParams:
    """The GrainParams of a scene of grains of these radii [d]: d_min = min(1, 2 r_min), d_max =
    max(1, 2 r_max) [d], d_sd = 0."""
    radius = np.asarray(radius, float)
    return GrainParams(n=radius.size, d_sd=0.0, d_min=min(1.0, 2.0 * float(radius.min())),
                       d_max=max(1.0, 2.0 * float(radius.max())))


def scene(x, radius, v=None, w=None, *, contact: ContactParams | None = None, box=(20.0, 20.0, 20.0),
          threads: int = 1, **numerics) -> Simulation:
    """A Simulation of the given grains at t = 0: positions x [d], radii [d], velocities v [sqrt(g d)]
    and spins w [sqrt(g/d)] (default at rest), in a box of sides box [d] (grains.dem.params.BoxParams).

    contact: the contact law (default ContactParams()); numerics: fields of NumericsParams (dt
    [sqrt(d/g)], gravity [g], max_dt_fraction, ...), its defaults for the others. The forces at
    t = 0 are the weights alone, for the first half kick.
    """
    radius = np.asarray(radius, float)
    params = DEMParams(contact=ContactParams() if contact is None else contact, grains=size_range(radius),
                       box=BoxParams(*box), numerics=NumericsParams(**numerics))
    state = GrainState.at_rest(x, radius)
    if v is not None:
        state.v[:] = v
    if w is not None:
        state.w[:] = w
    sim = Simulation(params, state, threads=threads)
    sim.f[:, 2] = -sim.m * params.numerics.gravity
    return sim


def head_on(r_i, r_j, speed, gap=0.1, *, box=(20.0, 20.0, 20.0), **kwargs) -> Simulation:
    """Two grains of radii r_i, r_j [d], their surfaces gap [d] apart on the x axis at mid-height of the
    box (sides box [d]), closing at speed [sqrt(g d)] (each at half of it, towards the other), without
    gravity. kwargs: those of :func:`scene` (contact, threads, NumericsParams fields but gravity)."""
    z = 0.5 * box[2]
    return scene([[-r_i - 0.5 * gap, 0.0, z], [r_j + 0.5 * gap, 0.0, z]], [r_i, r_j],
                 v=[[0.5 * speed, 0.0, 0.0], [-0.5 * speed, 0.0, 0.0]], box=box, gravity=0.0, **kwargs)


def entry_gaps(speed: float, dt: float, phases: int, steps: int = 3) -> np.ndarray:
    """Gaps [d] from which a contact closing at ``speed`` [sqrt(g d)] without forces starts after
    ``steps`` steps of dt [sqrt(d/g)], collision k with entry phase s_k = (k + 1/2) / phases: the
    overlap is -s_k speed dt after steps - 1 drifts and (1 - s_k) speed dt after ``steps``
    (grains.dem.restitution: the phase s of a collision)."""
    s = (np.arange(phases) + 0.5) / phases
    return (steps - s) * speed * dt


@dataclass
class Collisions:
    """Independent collisions in one Simulation: collision k is grains i[k] and j[k] head-on along x, or
    grain i[k] falling onto the floor (j[k] = -1), closing at ``speed`` [sqrt(g d)] without gravity."""

    sim: Simulation
    i: np.ndarray
    j: np.ndarray
    speed: float

    @property
    def m_eff(self) -> float:
        """Effective mass of the collisions [m]: m_i m_j / (m_i + m_j), or m_i on the floor."""
        m_i = float(self.sim.m[self.i[0]])
        if self.j[0] < 0:
            return m_i
        m_j = float(self.sim.m[self.j[0]])
        return m_i * m_j / (m_i + m_j)

    @property
    def omega_dt(self) -> float:
        """Omega = sqrt(k_n / m_eff) dt [1] of the collisions (grains.dem.restitution)."""
        return math.sqrt(self.sim.params.contact.k_n / self.m_eff) * self.sim.params.numerics.dt

    def overlaps(self) -> np.ndarray:
        """Overlap of each collision [d] (< 0: apart)."""
        x, r = self.sim.x, self.sim.r
        pair = self.j >= 0
        out = r[self.i] - x[self.i, 2]
        out[pair] = (r[self.i] + r[self.j] - np.linalg.norm(x[self.j] - x[self.i], axis=1))[pair]
        return out

    def rebound(self) -> np.ndarray:
        """Separating speed of each collision over the closing speed [1]."""
        v = self.sim.v
        out = v[self.i, 2] / self.speed
        pair = self.j >= 0
        out[pair] = ((v[self.j, 0] - v[self.i, 0]) / self.speed)[pair]
        return out

    def run(self, max_steps: int) -> dict:
        """Advance step by step until every collision has started and ended (at most max_steps steps).

        Returns arrays over the collisions: ``e`` the rebound [1]; ``phase`` s, read from the last
        overlap before contact and the first in it; ``t_c`` [sqrt(d/g)] between the overlap's sign
        changes, each interpolated linearly between steps; ``steps`` in contact.
        """
        dt = self.sim.params.numerics.dt
        before = self.overlaps()
        t_in = np.full(before.size, np.nan)
        t_out = np.full(before.size, np.nan)
        phase = np.full(before.size, np.nan)
        steps = np.zeros(before.size, np.int64)
        for n in range(1, max_steps + 1):
            self.sim.advance(1)
            now = self.overlaps()
            enter = (before <= 0) & (now > 0) & np.isnan(t_in)
            phase[enter] = -before[enter] / (now[enter] - before[enter])
            t_in[enter] = n - 1 + phase[enter]
            leave = (before > 0) & (now <= 0) & np.isnan(t_out)
            t_out[leave] = n - 1 + before[leave] / (before[leave] - now[leave])
            steps += now > 0
            before = now
            if not np.isnan(t_out).any():
                return {"e": self.rebound(), "phase": phase, "t_c": (t_out - t_in) * dt, "steps": steps}
        raise RuntimeError(f"collisions at dt = {dt:g}: {int(np.isnan(t_out).sum())} of {t_out.size} had not "
                           f"ended after {max_steps} steps")


def phased_collisions(radii, speed: float, phases: int, *, dt: float, **kwargs) -> Collisions:
    """``phases`` copies of one collision, copy k entering contact with phase (k + 1/2) / phases
    (:func:`entry_gaps`), closing at ``speed`` [sqrt(g d)] without gravity: two grains of radii
    (r_i, r_j) [d] head-on along x, or one grain of radius (r,) [d] falling onto the floor.
    kwargs: those of :func:`scene` (contact, NumericsParams fields but dt and gravity)."""
    radii = [float(r) for r in radii]
    gaps = entry_gaps(speed, dt, phases)
    pitch = 2.0 * max(radii) + 1.0
    side = int(np.ceil(np.sqrt(phases)))
    cell = np.array([(k % side, k // side) for k in range(phases)], float) * pitch + pitch
    if len(radii) == 2:
        r_i, r_j = radii
        z = pitch
        x_i = np.column_stack([-r_i - 0.5 * gaps, cell[:, 0], cell[:, 1] + z])
        x_j = np.column_stack([r_j + 0.5 * gaps, cell[:, 0], cell[:, 1] + z])
        x = np.stack([x_i, x_j], axis=1).reshape(-1, 3)
        radius = np.tile(radii, phases)
        v = np.tile([[0.5 * speed, 0.0, 0.0], [-0.5 * speed, 0.0, 0.0]], (phases, 1))
        i, j = 2 * np.arange(phases), 2 * np.arange(phases) + 1
    else:
        (r,) = radii
        x = np.column_stack([cell[:, 0], cell[:, 1], r + gaps])
        radius = np.full(phases, r)
        v = np.tile([0.0, 0.0, -speed], (phases, 1))
        i, j = np.arange(phases), np.full(phases, -1)
    span = 2.0 * pitch + side * pitch
    box = (2.0 * (span + 4.0 * max(radii)), 2.0 * span, 2.0 * span)
    x = x + np.array([0.0, -0.5 * box[1] + 0.5 * pitch, 0.0])
    sim = scene(x, radius, v=v, box=box, dt=dt, gravity=0.0, **kwargs)
    return Collisions(sim=sim, i=i, j=j, speed=speed)
