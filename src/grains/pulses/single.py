"""One time-resolved pulse (Fig. 3(e-h)): V_f(t) at every frame and the focal-plane velocity field
averaged over T_on."""

from __future__ import annotations

import logging
import time

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis import fluidized
from grains.analysis.rest_records import unjammed_flag
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import plain, reduced
from grains.pulses.protocol import PulseProtocol, run_pulse
from grains.pulses.series import protocol_section

LOG = logging.getLogger("grains")


def single_pulse(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM: float, threads: int = 1) -> xr.Dataset:
    """Fig. 3(e-h): one pulse with V_f(t) at every frame and the focal-plane field averaged over T_on."""
    params = DEMParams.from_dict(dem)
    proto = PulseProtocol.from_dict(pulses)
    sim = Simulation(params, GrainState.from_dataset(packing), threads=threads)
    field = fluidized.PlaneField(params.box.lower, params.box.upper, proto.cell, proto.half_width)
    wall0 = time.perf_counter()
    out = run_pulse(sim, P_DEM, proto, field=field, trace=True, progress=True)
    V_tot = float(np.sum(units.grain_volume(sim.r)))
    LOG.info("single pulse P_DEM = %g: V/V_tot = %.3g, %d grains moved > d, at rest %.2f after switch-off; "
             "%.1f s wall; cost %s", P_DEM, out["V"] / V_tot, out["n_moved"], out["off_time"],
             time.perf_counter() - wall0, sim.cost_summary())
    ds = field.dataset()
    ds["V_f"] = ("time", out["V_f"] / V_tot, plain("fluidized volume fraction V_f / V_tot"))
    ds = ds.assign_coords(
        time=("time", out["t"], reduced("time since switch-on", units.TIME)),
        P_DEM=((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
        T_on=((), proto.T_on, reduced("force-on duration T_on", units.TIME)),
        frame=((), proto.frame, reduced("interval between frames", units.TIME)),
        motion=((), proto.motion, reduced("displacement between frames counted in V_f", units.LENGTH)),
    )
    ds["V"] = ((), out["V"] / V_tot, plain("fluidized volume averaged over the force-on phase, V / V_tot"))
    ds["unjammed"] = ((), np.int8(out["unjammed"]), unjammed_flag())
    ds["n_moved"] = ((), out["n_moved"], plain("grains moved farther than the unjamming distance"))
    ds["skipped_time"] = ((), out["skipped_time"], reduced(
        "force-on time not integrated, at rest under the force (pulses.rest_on): its frames count V_f = 0",
        units.TIME))
    cost = {**sim.cost_summary(), "skipped_steps": out["skipped_steps"]}
    ds.attrs.update(io.provenance({"dem": dem, "pulses": pulses, "P_DEM": P_DEM}, threads=threads,
                                  title="Single pulse, time resolved", extra={"cost": cost}))
    return ds


def single_pulse_stage(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM: float, threads: int = 1) -> xr.Dataset:
    """Stage 2a: one time-resolved pulse (Fig. 3(e-h))."""
    return single_pulse(packing, dem, protocol_section(pulses), P_DEM, threads=threads)
