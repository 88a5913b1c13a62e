"""N pulses from a packing at rest, one amplitude per pulse (Fig. 4 at constant amplitude; the sweep
of grains.pulses.sweep runs its steps through the same loop), resumable after every pulse."""

from __future__ import annotations

import logging
import time

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis import rest_records
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import reduced
from grains.pulses import checkpoint
from grains.pulses.protocol import PulseProtocol, run_pulse

LOG = logging.getLogger("grains")
COST_KEYS = ("grain_steps", "steps", "rebuilds", "wall_s", "cpu_s", "skipped_steps")


def pulse_series(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM, threads: int = 1,
                 checkpoint_dir=None, after_pulse=None) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Pulses of amplitudes P_DEM (one per pulse) from a packing at rest.

    Returns (summary, rest, last): per-pulse scalars (V, unjammed, ...), with the cost of every pulse of
    the series, resumed or not (grain-steps, steps, rebuilds, wall and CPU seconds, and skipped_steps:
    the steps not integrated at rest under the force; pulses_run, and attempts: the pulses completed by each
    attempt that completed any, one entry for a series never stopped) in ``summary.attrs["cost"]``;
    per-pulse rest states (grains.analysis.rest_records); the full restart state after the last pulse.
    ``checkpoint_dir``: where the resumable checkpoint lives (created, resumed from, removed at the end).
    ``after_pulse(k)`` is called after pulse k is checkpointed (tests use it to interrupt a run).
    """
    params = DEMParams.from_dict(dem)
    proto = PulseProtocol.from_dict(pulses)
    P_DEM = np.asarray(P_DEM, float)
    n = P_DEM.size
    start = GrainState.from_dataset(packing)
    V_tot = float(np.sum(units.grain_volume(start.radius)))
    with checkpoint.attempt_log(checkpoint_dir):
        state, records, before, attempts = checkpoint.resume(checkpoint_dir, P_DEM, start)
        wall0, done0 = time.perf_counter(), len(records)
        cost = {key: before.get(key, 0) for key in COST_KEYS}
        for k in range(len(records), n):
            sim = Simulation(params, state, threads=threads)
            out = run_pulse(sim, P_DEM[k], proto)
            state = sim.state()
            cost = {key: cost[key] + (out if key == "skipped_steps" else sim.cost)[key] for key in COST_KEYS}
            records.append(rest_records.record(out, sim.t, state, params))
            checkpoint.save(checkpoint_dir, state, rest_records.records_dataset(records[-1:], P_DEM[k:], V_tot),
                            k + 1, cost, attempts + [k + 1 - done0])
            wall = time.perf_counter() - wall0
            eta = wall / (k + 1 - done0) * (n - k - 1)
            LOG.info("pulse %d of %d: P_DEM = %g, V/V_tot = %.3g, unjammed %s (%d grains moved > d), at rest %.2f "
                     "after switch-off, %.2f of the force-on phase skipped at rest; t = %.2f; wall %.0f s, "
                     "ETA %.0f s; %.3g grain-steps/s", k + 1, n, P_DEM[k], out["V"] / V_tot, out["unjammed"],
                     out["n_moved"], out["off_time"], out["skipped_time"], sim.t, wall, eta,
                     sim.cost_summary()["grain_steps_per_s"])
            if after_pulse is not None:
                after_pulse(k + 1)
    summary, rest = rest_records.split(rest_records.records_dataset(records, P_DEM, V_tot))
    summary.attrs["cost"] = io.canonical_json({**cost, "pulses_run": n, "attempts": attempts + [n - done0],
                                               "threads": threads})
    rest["x_initial"] = (("grain", "component"), start.x.copy(), reduced("grain centre before the first pulse",
                                                                         units.LENGTH))
    rest["radius"] = ("grain", start.radius, reduced("grain radius", units.LENGTH))
    last = state.to_dataset()
    checkpoint.remove(checkpoint_dir)
    return summary, rest, last


def protocol_section(pulses: dict) -> dict:
    """The ``pulses`` config section without the packing seed (which names files, not physics)."""
    return {k: v for k, v in pulses.items() if k != "seed"}


def with_provenance(datasets, params: dict, threads: int, title: str) -> tuple[xr.Dataset, ...]:
    """(summary, rest, last) of a series, each with the provenance of ``params``."""
    names = ("summary", "rest states", "last rest state (restart)")
    out = []
    for ds, name in zip(datasets, names):
        ds = ds.copy()
        ds.attrs.update(io.provenance(params, threads=threads, title=f"{title}: {name}"))
        out.append(ds)
    return tuple(out)


def series_stage(packing: xr.Dataset, dem: dict, pulses: dict, case: dict, threads: int = 1,
                 checkpoint=None) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Stage 2b: case["n_pulses"] pulses at case["P_DEM"] (Fig. 4); (summary, rest states, last state)."""
    P = np.full(int(case["n_pulses"]), float(case["P_DEM"]))
    out = pulse_series(packing, dem, protocol_section(pulses), P, threads=threads, checkpoint_dir=checkpoint)
    return with_provenance(out, {"dem": dem, "pulses": pulses, "case": case}, threads,
                           "Pulse series at constant amplitude")
