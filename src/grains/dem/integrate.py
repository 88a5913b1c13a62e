"""Velocity-Verlet integration of translations and rotations, and the driver that advances a run.

One step (dt [sqrt(d/g)]):
    v += dt/2 f/m,  w += dt/2 tq/I,  x += dt v        (drift; checks NaN, box, list validity)
    f, tq = body and wall forces(x, v_half, w_half)   (same pass, per grain)
    f, tq += pair forces(x, v_half, w_half)           (grains.dem.forces, once per touching pair)
    v += dt/2 f/m,  w += dt/2 tq/I                    (kick)

The compiled loop returns to Python only when the neighbour list must be rebuilt, when a guard
trips, or when the requested steps are done; the driver rebuilds, explains errors, counts costs.
The kernels share the kernel state: the bundles of grains.dem.kernel_state.
"""

from __future__ import annotations

import logging
import math
import os
import time
from operator import attrgetter

import numba
import numpy as np
from numba import njit, prange

from grains.dem._jit import KERNEL
from grains.dem import contacts, neighbours, restitution
from grains.dem import forces as _forces
from grains.dem.kernel_state import Body, Grains, Law, Pairs, Walls
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.dem.walls import N_WALLS, NAMES as WALL_NAMES
from grains.errors import ConfigError, SimulationError
from grains.units import grain_inertia, grain_mass

LOG = logging.getLogger("grains")

DONE = 0
REBUILD = 1
FAILED = 2          # a guard tripped in the force stage of the last completed step
FAILED_DRIFT = 3    # a guard tripped in the drift of the step after the last completed one


@njit(parallel=True, **KERNEL)
def drift(grains, pairs, walls, law, body):
    """First half kick and drift, then the forces that need no neighbour list (body forces and
    walls, grains.dem.forces.body_and_walls) into f, tq; returns the largest squared displacement
    since the list was built [d^2] and the number of grains flagged (not finite, or centre outside
    the box). A wall overlap beyond the guard flags status but is counted by ``kick``."""
    h = 0.5 * law.dt
    max_disp2 = 0.0
    bad = 0
    for i in prange(grains.x.shape[0]):
        x = grains.x
        v = grains.v
        w = grains.w
        disp2 = 0.0
        for a in range(3):
            v[i, a] += h * grains.f[i, a] * grains.inv_m[i]
            w[i, a] += h * grains.tq[i, a] * grains.inv_I[i]
            x[i, a] += law.dt * v[i, a]
            d = x[i, a] - pairs.x_ref[i, a]
            disp2 += d * d
        flag = 0
        for a in range(3):
            if not (math.isfinite(x[i, a]) and math.isfinite(v[i, a]) and math.isfinite(w[i, a])):
                flag = _forces.NOT_FINITE
            elif x[i, a] < walls.lower[a] or x[i, a] > walls.upper[a]:
                flag = _forces.OUTSIDE_BOX
        if flag != 0:
            grains.status[i] = flag
            bad += 1
        else:
            f0, f1, f2, t0, t1, t2 = _forces.body_and_walls(i, grains, walls, law, body)
            _forces.store_force(grains.f, grains.tq, i, f0, f1, f2, t0, t1, t2)
        max_disp2 = max(max_disp2, disp2)
    return max_disp2, bad


@njit(parallel=True, **KERNEL)
def kick(grains, dt):
    """Second half kick; returns the number of grains flagged by the force kernels."""
    h = 0.5 * dt
    bad = 0
    for g in prange(grains.v.shape[0]):
        for a in range(3):
            grains.v[g, a] += h * grains.f[g, a] * grains.inv_m[g]
            grains.w[g, a] += h * grains.tq[g, a] * grains.inv_I[g]
        if grains.status[g] != 0:
            bad += 1
    return bad


@njit(**KERNEL)
def run_steps(n_steps, resume, grains, pairs, walls, law, body):
    """Advance up to n_steps; returns (DONE | REBUILD | FAILED | FAILED_DRIFT, steps completed).

    REBUILD leaves the current step drifted, with its body and wall forces, but without pair
    forces: call again with resume=True after rebuilding the list. resume=True skips the drift of
    the first step.
    """
    for s in range(n_steps):
        if not (resume and s == 0):
            max_disp2, bad = drift(grains, pairs, walls, law, body)
            if bad > 0:
                return FAILED_DRIFT, s
            if max_disp2 > pairs.half_skin2:
                return REBUILD, s
        if pairs.crossing.shape[0] > 0:
            _forces.crossing_forces(grains, pairs, law)
        _forces.pair_forces(grains, pairs, law)
        bad = kick(grains, law.dt)
        if bad > 0:
            return FAILED, s + 1
    return DONE, n_steps


def _fields_as_attributes(**bundles):
    """Class decorator: each field of the bundle attributes (name=bundle class), read-only under its
    own name: sim.x is sim.grains.x, sim.xi is sim.pairs.xi. The kernels update the arrays in place."""
    def expose(cls):
        for attr, kind in bundles.items():
            for name in kind._fields:
                if hasattr(cls, name):
                    raise TypeError(f"{cls.__name__}.{name} exists: {attr}.{name} cannot be exposed")
                setattr(cls, name, property(attrgetter(f"{attr}.{name}"), doc=f"``{attr}.{name}``"))
        return cls
    return expose


@_fields_as_attributes(grains=Grains, pairs=Pairs, walls=Walls)
class Simulation:
    """A DEM run in progress: the arrays of the kernel state (grains.dem.kernel_state: ``grains``,
    ``pairs`` the neighbour list, ``walls``), whose fields read as attributes (``sim.x``), and the
    costs; the constants come from ``params`` at each call of ``advance``.

    ``F`` [m g] is the amplitude of the focused force, switchable between calls of ``advance``.
    ``damping`` is the table of damping ratios with which every contact of the run rebounds with e at
    its dt (grains.dem.restitution.damping_table): the kernels interpolate each pair's and each wall
    contact's dashpot in it.
    """

    def __init__(self, params: DEMParams, state: GrainState, threads: int = 1):
        if not isinstance(threads, int) or threads < 1 or threads > numba.config.NUMBA_NUM_THREADS:
            raise ConfigError(f"threads = {threads!r}: must be an integer in [1, "
                              f"{numba.config.NUMBA_NUM_THREADS}] (cores numba can use)")
        self.params = params
        self.threads = threads
        self.F = 0.0
        self.t = float(state.t)
        self.step = int(state.step)
        self.cost = {"grain_steps": 0, "steps": 0, "rebuilds": 0, "wall_s": 0.0, "cpu_s": 0.0}
        self._load(state)

    # ----------------------------------------------------------------- state in and out
    def _load(self, state: GrainState) -> None:
        state.check_inside(self.params.box)
        r = np.array(state.radius, dtype=np.float64)
        m = grain_mass(r)
        n = len(r)
        x, v, w, f, tq = (np.array(a, dtype=np.float64, order="C")
                          for a in (state.x, state.v, state.w, state.f, state.torque))
        self.grains = Grains(x=x, v=v, w=w, f=f, tq=tq, r=r, m=m, inv_m=1.0 / m, inv_I=1.0 / grain_inertia(r),
                             status=np.zeros(n, np.int8))
        c, dt = self.params.contact, self.params.numerics.dt
        self.damping = restitution.damping_table(c.e, c.k_n, dt, *restitution.contact_masses(
            self.params.grains.d_min, self.params.grains.d_max))
        self.walls = Walls(
            wxi=np.array(state.wall_xi, dtype=np.float64).reshape(N_WALLS * n, 3).copy(),
            wf=np.array(state.wall_force, dtype=np.float64).reshape(N_WALLS * n, 3).copy(),
            wmask=np.full(n, (1 << N_WALLS) - 1, np.uint8),
            eta_wall=contacts.wall_damping(m, c.k_n, dt, *self._table()),
            lower=np.array(self.params.box.lower), upper=np.array(self.params.box.upper))
        # a one-pair-per-contact list of the saved springs and forces, which the real list carries over
        ci = np.asarray(state.contact_i, np.int64)
        cj = np.asarray(state.contact_j, np.int64)
        order = np.lexsort((cj, ci))
        ci, cj = ci[order], cj[order]
        saved = np.hstack([np.reshape(state.contact_xi, (-1, 3)), np.reshape(state.contact_force, (-1, 3))])
        pairs = self._neighbour_list(np.searchsorted(ci, np.arange(n + 1)).astype(np.int64), cj.copy(),
                                     saved[order], np.ones(len(ci), np.uint8))
        self.pairs = pairs._replace(xi=np.ascontiguousarray(pairs.xi[:, :3]),
                                    pf=np.ascontiguousarray(pairs.xi[:, 3:]))
        self._check_start()

    def _check_start(self) -> None:
        """Refuse, before any step, grains outside the size range the time step was checked for,
        coincident centres and overlaps the overlap guard would stop at once."""
        g = self.params.grains
        outside = np.flatnonzero((2.0 * self.r < g.d_min) | (2.0 * self.r > g.d_max))
        if outside.size:
            k = int(outside[0])
            raise ConfigError(f"state: grain {k} has diameter {2.0 * self.r[k]:.6g}, outside "
                              f"[dem.grains.d_min, dem.grains.d_max] = [{g.d_min:g}, {g.d_max:g}] for which "
                              f"the time step was checked")
        limit = self.params.numerics.max_overlap
        i = np.repeat(np.arange(self.n), np.diff(self.start))
        j = self.partner
        dist = np.linalg.norm(self.x[i] - self.x[j], axis=1)
        same = np.flatnonzero(dist == 0.0)
        if same.size:
            p = int(same[0])
            raise ConfigError(f"state: grains {i[p]} and {j[p]} have the same centre "
                              f"{self.x[i[p]].tolist()}; their contact normal is undefined")
        depth = self.r[i] + self.r[j] - dist
        excess = depth - limit * np.minimum(self.r[i], self.r[j])
        gaps = np.concatenate([self.x - self.lower, self.upper - self.x], axis=1)[:, [0, 3, 1, 4, 2, 5]]
        wall_excess = (1.0 - limit) * self.r[:, None] - gaps
        if np.any(excess > 0):
            p = int(np.argmax(excess))
            k, who, worst = int(i[p]), f"grain {j[p]}", depth[p]
        elif np.any(wall_excess > 0):
            k, w = np.unravel_index(int(np.argmax(wall_excess)), wall_excess.shape)
            k, who, worst = int(k), f"the {WALL_NAMES[w]} wall", self.r[k] - gaps[k, w]
        else:
            return
        raise ConfigError(f"state: grain {k} overlaps {who} by {worst:.4g} d, beyond "
                          f"dem.numerics.max_overlap = {limit:g} x the smaller radius; the overlap guard "
                          f"would stop the run at once")

    def _table(self) -> tuple:
        """The damping table's (omega0, step, beta), as the kernels take it."""
        return self.damping.omega0, self.damping.step, self.damping.beta

    @property
    def n(self) -> int:
        return self.x.shape[0]

    def state(self) -> GrainState:
        """A copy of everything needed to continue bit-identically."""
        touching = self.touch.astype(bool)
        i = np.repeat(np.arange(self.n), np.diff(self.start))
        return GrainState(
            x=self.x.copy(), v=self.v.copy(), w=self.w.copy(), f=self.f.copy(), torque=self.tq.copy(),
            radius=self.r.copy(), t=self.t, step=self.step,
            contact_i=i[touching], contact_j=self.partner[touching].copy(),
            contact_xi=self.xi[touching].copy(), contact_force=self.pf[touching].copy(),
            wall_xi=self.wxi.reshape(self.n, N_WALLS, 3).copy(),
            wall_force=self.wf.reshape(self.n, N_WALLS, 3).copy(),
        )

    def add_grains(self, x, radius, v=None) -> None:
        """Insert grains at rest (or with velocities v) at positions x [d] with radii [d]."""
        state = self.state()
        k = len(radius)
        zeros = np.zeros((k, 3))
        state = GrainState(
            x=np.vstack([state.x, x]), v=np.vstack([state.v, zeros if v is None else v]),
            w=np.vstack([state.w, zeros]), f=np.vstack([self.f, zeros]), torque=np.vstack([self.tq, zeros]),
            radius=np.concatenate([state.radius, radius]), t=self.t, step=self.step,
            contact_i=state.contact_i, contact_j=state.contact_j, contact_xi=state.contact_xi,
            contact_force=state.contact_force,
            wall_xi=np.concatenate([state.wall_xi, np.zeros((k, N_WALLS, 3))]),
            wall_force=np.concatenate([state.wall_force, np.zeros((k, N_WALLS, 3))]),
        )
        # the new grains feel their weight from the first half kick on
        state.f[-k:, 2] = -grain_mass(radius) * self.params.numerics.gravity
        self._load(state)

    def renumber(self, order) -> None:
        """Rename grain order[k] k (GrainState.renumbered), with its contact histories; the costs
        carry on. The run goes on as before up to rounding: its forces are summed in a new order."""
        self._load(self.state().renumbered(order))

    # ----------------------------------------------------------------- neighbour list
    def _neighbour_list(self, old_start, old_partner, old_history, old_touch) -> Pairs:
        """A new list at the current positions, carrying each pair's history (rows of old_history,
        springs and possibly more columns) and contact flag over from the old list (start, partner)."""
        numba.set_num_threads(self.threads)
        g = self.grains
        skin = self.params.numerics.skin
        start, partner = neighbours.build_pairs(g.x, g.r, self.walls.lower, self.walls.upper, skin)
        xi, touch = neighbours.carry_history(old_start, old_partner, old_history, old_touch, start, partner)
        tstart, tpair = neighbours.transpose(start, partner)
        split = neighbours.thread_ranges(start, self.threads)
        cross = neighbours.crossing_pairs(start, partner, split)
        first, reach, eta_pair = neighbours.pair_constants(start, partner, g.r, g.m, self.params.contact.k_n,
                                                           self.params.numerics.dt, *self._table())
        size = len(partner)
        return Pairs(
            start=start, first=first, partner=partner, reach=reach, eta_pair=eta_pair, xi=xi, touch=touch,
            pf=np.zeros((size, 3)),        # filled for touching pairs by the next force evaluation
            pti=np.zeros((size, 3)),       # torques on i and j: stored for crossing pairs only
            ptj=np.zeros((size, 3)),
            contact=np.empty(size, np.int64), tstart=tstart, tpair=tpair, split=split, cross=cross,
            crossing=neighbours.crossing_blocks(start, cross, split, _forces.BLOCK), x_ref=g.x.copy(),
            half_skin2=(0.5 * skin) ** 2)

    def _rebuild(self) -> None:
        old = self.pairs
        self.pairs = self._neighbour_list(old.start, old.partner, old.xi, old.touch)
        self.cost["rebuilds"] += 1

    # ----------------------------------------------------------------- stepping
    def advance(self, n_steps: int) -> None:
        """Advance n_steps steps of dt; raise SimulationError at the first guard that trips."""
        numba.set_num_threads(self.threads)
        law, body = Law.of(self.params), Body.of(self.params, self.F)
        wall0, cpu0 = time.perf_counter(), time.process_time()
        done, resume = 0, False
        while done < n_steps:
            code, steps = run_steps(n_steps - done, resume, self.grains, self.pairs, self.walls, law, body)
            done += steps
            self.step += steps
            self.t = self.step_time(steps)
            resume = False
            if code == REBUILD:
                self._rebuild()
                resume = True
            elif code in (FAILED, FAILED_DRIFT):
                self._account(done, wall0, cpu0)
                step = self.step + 1 if code == FAILED_DRIFT else self.step
                raise SimulationError(self._explain_failure(step, self.step_time(step - self.step)))
        self._account(done, wall0, cpu0)

    def skip(self, n_steps: int) -> None:
        """Move the clock on by n_steps steps of dt without integrating them, for a packing at rest under
        constant forces whose state those steps would not change (grains.pulses.protocol, ``rest_on``)."""
        self.t = self.step_time(n_steps)
        self.step += n_steps

    def step_time(self, steps: int) -> float:
        """Simulated time after ``steps`` more steps, accumulated as t + dt per step."""
        t, dt = self.t, self.params.numerics.dt
        for _ in range(steps):
            t += dt
        return t

    def _account(self, steps, wall0, cpu0) -> None:
        self.cost["steps"] += steps
        self.cost["grain_steps"] += steps * self.n
        self.cost["wall_s"] += time.perf_counter() - wall0
        self.cost["cpu_s"] += time.process_time() - cpu0

    def _explain_failure(self, step: int, t: float) -> str:
        g = int(np.flatnonzero(self.status)[0])
        code = int(self.status[g])
        where = f"at step {step} (t = {t:.6g}), grain {g} (radius {self.r[g]:.4g})"
        pos = np.array2string(self.x[g], precision=5)
        vel = np.array2string(self.v[g], precision=5)
        if code == _forces.NOT_FINITE:
            return f"{where}: position {pos} or velocity {vel} is not finite"
        if code == _forces.OUTSIDE_BOX:
            return (f"{where}: centre {pos} left the box {self.params.box.lower}-{self.params.box.upper} "
                    f"with velocity {vel}")
        if code == _forces.COINCIDENT:
            return f"{where}: centre {pos} coincides with another grain's centre"
        limit = self.params.numerics.max_overlap
        worst, partner = self.largest_overlap(g)
        return (f"{where}: overlap {worst:.4g} d with {partner} exceeds dem.numerics.max_overlap = "
                f"{limit:g} x the smaller radius; centre {pos}, velocity {vel} (time step too large or "
                f"force too strong for k_n = {self.params.contact.k_n:g}?)")

    def largest_overlap(self, g: int) -> tuple[float, str]:
        """Largest overlap of grain g [d] and with whom (a grain or a wall)."""
        best, who = 0.0, "nothing"
        for k in range(N_WALLS):
            axis, side = k >> 1, k & 1
            gap = self.x[g, axis] - self.lower[axis] if side == 0 else self.upper[axis] - self.x[g, axis]
            if self.r[g] - gap > best:
                best, who = self.r[g] - gap, f"the {WALL_NAMES[k]} wall"
        d = np.linalg.norm(self.x - self.x[g], axis=1)
        d[g] = np.inf
        overlaps = self.r + self.r[g] - d
        j = int(np.argmax(overlaps))
        if overlaps[j] > best:
            best, who = float(overlaps[j]), f"grain {j}"
        return float(best), who

    # ----------------------------------------------------------------- observables
    def kinetic_energy(self) -> tuple[float, float]:
        """Translational and rotational kinetic energy [m g d]."""
        trans = 0.5 * float(np.sum(self.m * np.einsum("ij,ij->i", self.v, self.v)))
        rot = 0.5 * float(np.sum(grain_inertia(self.r) * np.einsum("ij,ij->i", self.w, self.w)))
        return trans, rot

    def wall_forces(self) -> np.ndarray:
        """Total force exerted by each wall on the grains, (6, 3) [m g], at the last force evaluation."""
        return self.wf.reshape(self.n, N_WALLS, 3).sum(axis=0)

    def cost_summary(self) -> dict:
        """Costs so far, with throughput in grain-steps per wall-clock second."""
        out = dict(self.cost)
        out["grain_steps_per_s"] = out["grain_steps"] / out["wall_s"] if out["wall_s"] > 0 else 0.0
        out["threads"] = self.threads
        out["pid"] = os.getpid()
        return out
