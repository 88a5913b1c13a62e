"""Packing preparation (Sec. II.D, "left to rest under gravity"): by rainfall or by a dilute fill.

Grain diameters are drawn from a Gaussian of mean 1 and standard deviation d_sd, truncated to
[d_min, d_max]. Rainfall (packing.method "rain"): grains are inserted in batches, without overlap,
at rest, in a layer at the top of the box; each batch falls, and the next is inserted once the layer
is clear. Dilute fill ("fill"): every grain is placed at once, without overlap, at rest, in a column
of the box's section at the volume fraction packing.fill.fraction, and left to fall. When all grains
are in, the packing settles until the rest criterion holds; where packing.mu sets another friction
for the preparation, it then settles again with the run's. The grains are then numbered by position
(grains.dem.neighbours.spatial_order): every run from the packing reads its neighbours from cache.
"""

from __future__ import annotations

import dataclasses
import logging
import time

import numpy as np
import xarray as xr
from numba import njit

from grains import io, units
from grains.dem.integrate import Simulation
from grains.dem.neighbours import spatial_order
from grains.dem.params import (BoxParams, DEMParams, FillParams, PackingParams, RainParams, RestCriterion,
                               check_rain_fits, draw_diameters, same_friction, with_friction)
from grains.dem.rest import settle
from grains.dem.state import GrainState
from grains.errors import SimulationError
from grains.pinned import cube

LOG = logging.getLogger("grains")


@njit(cache=True)
def _overlaps(point, radius, xs, rs, count):
    """Whether a sphere of radius [d] at point overlaps any of the first count spheres (xs, rs)."""
    for q in range(count):
        d2 = 0.0
        for a in range(3):
            d = point[a] - xs[q, a]
            d2 += d * d
        if d2 < (radius + rs[q]) ** 2:
            return True
    return False


@njit(cache=True)
def _place_without_overlap(candidates, radii, old_x, old_r):
    """Random sequential addition: accept candidates (in order) that overlap neither the accepted
    ones nor the old grains; radii[k] is tried at the next candidate until one fits. Returns the
    accepted positions (len(radii) at most)."""
    out = np.empty((radii.shape[0], 3))
    k = 0
    for c in range(candidates.shape[0]):
        if k == radii.shape[0]:
            break
        point = candidates[c]
        if not _overlaps(point, radii[k], old_x, old_r, old_x.shape[0]) and \
                not _overlaps(point, radii[k], out, radii, k):
            out[k] = point
            k += 1
    return out[:k]


def rainfall(params: DEMParams, rain: RainParams, rest: RestCriterion, seed: int, threads: int = 1):
    """Rain params.grains.n grains into the box and let them settle; returns the Simulation at rest,
    its grains numbered by position, with ``phase_cost`` holding the costs of pouring and of settling.

    Random numbers come from np.random.default_rng(seed) only, drawn in Python (never in a
    parallel loop): the same seed, parameters and thread count give the same packing.
    """
    rng = np.random.default_rng(seed)
    diameters = draw_diameters(params.grains, rng)
    check_rain_fits(params, rain, diameters)
    box = params.box
    radii = 0.5 * diameters
    layer_bottom = box.L_z - rain.layer
    lo, hi = _centres_inside(box, radii.max(), layer_bottom, box.L_z)
    layer_volume = box.L_x * box.L_y * rain.layer
    batch = max(1, int(rain.fraction * layer_volume / (np.pi / 6.0 * np.mean(cube(diameters)))))

    sim = None
    placed = 0
    wall0 = time.perf_counter()
    wait_limit = rest.max_time
    while placed < len(radii):
        want = radii[placed: placed + batch]
        candidates = rng.uniform(lo, hi, size=(40 * len(want), 3))
        if sim is None:
            old_x, old_r = np.zeros((0, 3)), np.zeros(0)
        else:
            near = sim.x[:, 2] + sim.r > layer_bottom
            old_x, old_r = sim.x[near], sim.r[near]
        x = _place_without_overlap(candidates, want, old_x, old_r)
        if len(x) == 0:
            raise SimulationError(f"rainfall: no room for grain {placed} in the insertion layer "
                                  f"z in [{layer_bottom:g}, {box.L_z:g}]")
        new_r = want[: len(x)]
        if sim is None:
            sim = Simulation(params, GrainState.at_rest(x, new_r), threads=threads)
            sim.f[:, 2] = -units.grain_mass(new_r) * params.numerics.gravity
        else:
            sim.add_grains(x, new_r)
        placed += len(x)
        wall = time.perf_counter() - wall0
        LOG.info("rainfall: %d of %d grains inserted at t = %.2f; wall %.0f s, insertion ETA %.0f s", placed,
                 len(radii), sim.t, wall, wall / placed * (len(radii) - placed))
        if placed < len(radii):
            chunk = max(1, int(round(0.25 / params.numerics.dt)))
            t0 = sim.t
            while np.max(sim.x[:, 2] + sim.r) > layer_bottom:
                sim.advance(chunk)
                if sim.t - t0 > wait_limit:
                    raise SimulationError(f"rainfall: the insertion layer z > {layer_bottom:g} did not clear "
                                          f"within rest.max_time = {wait_limit:g}")
    poured = dict(sim.cost)
    sim.phase_cost = {"pour": poured, "settle": _settled(sim, rest, "rainfall packing")}
    return sim


FILL_MARGIN = 1.0   # [d] between the dilute column and the top wall


def dilute_fill(params: DEMParams, fill: FillParams, rest: RestCriterion, seed: int, threads: int = 1):
    """Place params.grains.n grains at once, without overlap, at rest, uniformly at random in a column
    of the box's section, of height H = grain volume / (L_x L_y fill.fraction) [d], and let them fall
    and settle; returns the Simulation at rest in params' box, its grains numbered by position, with
    ``phase_cost`` holding the costs of settling.

    Where H + FILL_MARGIN exceeds L_z, the fill runs in a box raised to that height, and the packing
    at rest must lie below L_z. Random numbers as in :func:`rainfall` (the same seed draws the same
    diameters).
    """
    rng = np.random.default_rng(seed)
    diameters = draw_diameters(params.grains, rng)
    radii = 0.5 * diameters
    r_max = radii.max()
    height = max(fill_height(params.box, fill, diameters), 2.0 * r_max)    # at least one grain tall
    lo, hi = _centres_inside(params.box, r_max, 0.0, height)
    x = _place_without_overlap(rng.uniform(lo, hi, size=(40 * len(radii), 3)), radii, np.zeros((0, 3)),
                               np.zeros(0))
    if len(x) < len(radii):
        raise SimulationError(f"dilute fill: only {len(x)} of {len(radii)} grains fit without overlap in the "
                              f"column z in [0, {height:.4g}] (packing.fill.fraction = {fill.fraction:g}); "
                              f"lower the fraction")
    tall = _raised(params, height + FILL_MARGIN)
    sim = Simulation(tall, GrainState.at_rest(x, radii), threads=threads)
    sim.f[:, 2] = -units.grain_mass(radii) * params.numerics.gravity
    phase_cost = {"settle": _settled(sim, rest, "dilute fill")}
    if tall is not params:
        top = sim.x[:, 2] + sim.r
        g = int(np.argmax(top))
        if top[g] > params.box.L_z:
            raise SimulationError(f"dilute fill: at rest, grain {g} reaches z = {top[g]:.4g}, above the top "
                                  f"wall dem.box.L_z = {params.box.L_z:g} of the scene; make the box taller")
        sim = _continued(sim, params)
    sim.phase_cost = phase_cost
    return sim


def fill_height(box: BoxParams, fill: FillParams, diameters: np.ndarray) -> float:
    """Height of the column of the box's section that holds the grains of these diameters [d] at the
    volume fraction fill.fraction [d]."""
    return float(np.sum(np.pi / 6.0 * cube(diameters)) / (box.L_x * box.L_y * fill.fraction))


def prepared(params: DEMParams, packing: PackingParams, rest: RestCriterion, seed: int, threads: int = 1):
    """A packing made by packing.method (:func:`rainfall` or :func:`dilute_fill`) with the friction
    packing.mu on every contact (the run's where None), returned at rest with the run's parameters:
    where the friction differs, the packing at rest settles again with the run's (``phase_cost``
    "resettle"), and its grains are numbered by position again."""
    making = with_friction(params, packing.mu)
    if packing.method == "rain":
        sim = rainfall(making, packing.rain, rest, seed, threads)
    else:
        sim = dilute_fill(making, packing.fill, rest, seed, threads)
    if same_friction(making.contact, params.contact):
        return sim
    phase_cost = sim.phase_cost
    sim = _continued(sim, params)
    phase_cost["resettle"] = _settled(sim, rest, "packing with the run's friction")
    sim.phase_cost = phase_cost
    return sim


def _centres_inside(box: BoxParams, r_max: float, bottom: float, top: float) -> tuple[np.ndarray, np.ndarray]:
    """Bounds (lo, hi) [d] of the centres of grains of radius up to r_max [d] lying inside the box
    between the heights bottom and top [d]."""
    lo = np.array(box.lower) + r_max
    hi = np.array(box.upper) - r_max
    lo[2] = bottom + r_max
    hi[2] = top - r_max
    return lo, hi


def _raised(params: DEMParams, L_z: float) -> DEMParams:
    """params in a box raised to the height L_z [d] where that is taller than its own, else params."""
    if L_z <= params.box.L_z:
        return params
    return dataclasses.replace(params, box=dataclasses.replace(params.box, L_z=L_z))


def _continued(sim: Simulation, params: DEMParams) -> Simulation:
    """The run of sim going on from its state with other parameters (friction, box); the costs carry on."""
    out = Simulation(params, sim.state(), threads=sim.threads)
    out.cost = sim.cost
    return out


def _settled(sim: Simulation, rest: RestCriterion, what: str) -> dict:
    """Settle sim until the rest criterion holds (grains.dem.rest.settle), then number its grains by
    position; returns the costs of settling (grain_steps, steps, rebuilds, wall_s, cpu_s)."""
    before = dict(sim.cost)
    checks = settle(sim, rest, what=what)
    sim.renumber(spatial_order(sim.x, sim.lower))
    LOG.info("%s: at rest at t = %.2f after settling for %.2f", what, sim.t, checks * rest.check_every)
    return {k: sim.cost[k] - before[k] for k in before}


TITLES = {"rain": "Rainfall packing at rest", "fill": "Dilute-fill packing at rest"}


def packing_stage(dem: dict, packing: dict, seed: int, threads: int = 1) -> xr.Dataset:
    """Stage 1: a packing rained, or filled dilute, and settled under gravity (Sec. II.D), as a
    restartable state; its attributes record the config and the method."""
    params = DEMParams.from_dict(dem)
    making = PackingParams.from_dict(packing)
    sim = prepared(params, making, RestCriterion(**packing.get("rest", {})), seed=seed, threads=threads)
    cost = sim.cost_summary()
    LOG.info("packing seed %d: %d grains at rest at t = %.2f; cost %s", seed, sim.n, sim.t, cost)
    ds = sim.state().to_dataset()
    ds.attrs.update(io.provenance({"dem": dem, "packing": packing}, seed=seed, threads=threads,
                                  title=TITLES[making.method], extra={"cost": cost, "method": making.method}))
    return ds
