"""Movie 3 of the paper (its "Supplementary movies"): one pulse seen in a cut through the middle of the
cell, the grains of the slab |x| < half_width around the focal plane x = 0, to show how locally the
focused force moves the grains in the bulk.

The pulse is the protocol of the single-pulse stage (:func:`grains.pulses.protocol.run_pulse`: force on
for T_on, then off until the packing is at rest), from the packing at rest. Its per-frame hook reads the
slab at every ``stride``-th V_f frame (``pulses.frame``), at switch-off and at the last frame; frame 0 is
the packing at rest before switch-on. Each recorded frame keeps, for every grain then in the slab, its
position, its translational speed |v| and its distance from its position at rest before switch-on.
"""

from __future__ import annotations

import logging
import time

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis.rest_records import unjammed_flag
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import plain, reduced
from grains.pulses.protocol import PulseProtocol, run_pulse
from grains.pulses.series import protocol_section

LOG = logging.getLogger("grains")
OUTSIDE = "NaN where the grain is outside the slab at that frame"


class SlabRecorder:
    """The grains of the slab |x| < half_width [d] of ``sim`` at the frames it is called for, each frame
    as (frame number, time since switch-on, force on, grain indices, positions, speeds, displacements)."""

    def __init__(self, sim, half_width: float):
        self.sim = sim
        self.half_width = half_width
        self.x_rest = sim.x.copy()
        self.t0 = sim.t
        self.frames: list[tuple] = []

    def __call__(self, k: int, force_on: bool) -> None:
        x = self.sim.x
        inside = np.flatnonzero(np.abs(x[:, 0]) < self.half_width)
        speed = np.linalg.norm(self.sim.v[inside], axis=1)
        moved = np.linalg.norm(x[inside] - self.x_rest[inside], axis=1)
        self.frames.append((k, self.sim.t - self.t0, force_on, inside, x[inside].copy(), speed, moved))

    @property
    def last(self) -> int:
        return self.frames[-1][0] if self.frames else -1

    def dataset(self) -> xr.Dataset:
        """(frame, grain) arrays over every grain that is in the slab at some recorded frame, NaN where
        it is not; grain: its index in the packing."""
        grain = np.unique(np.concatenate([f[3] for f in self.frames]))
        shape = (len(self.frames), grain.size)
        x, speed, moved = np.full(shape + (3,), np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
        for i, (_, _, _, inside, xi, si, di) in enumerate(self.frames):
            col = np.searchsorted(grain, inside)
            x[i, col], speed[i, col], moved[i, col] = xi, si, di
        dims = ("frame", "grain")
        return xr.Dataset(
            {
                "x": (dims, x[..., 0], {**reduced("x, across the focal plane", units.LENGTH), "comment": OUTSIDE}),
                "y": (dims, x[..., 1], {**reduced("y, across the cell", units.LENGTH), "comment": OUTSIDE}),
                "z": (dims, x[..., 2], {**reduced("height above the bottom wall", units.LENGTH), "comment": OUTSIDE}),
                "speed": (dims, speed, {**reduced("translational speed |v| of the grain", units.VELOCITY),
                                        "comment": OUTSIDE}),
                "displacement": (dims, moved, {**reduced("distance from the grain's position at rest before "
                                                         "switch-on", units.LENGTH), "comment": OUTSIDE}),
                "force_on": ("frame", np.array([f[2] for f in self.frames], "i1"),
                             {"long_name": "focused force on during the frame", "units": "1",
                              "flag_values": np.array([0, 1], "i1"), "flag_meanings": "off on"}),
            },
            coords={
                "frame": ("frame", np.array([f[0] for f in self.frames]),
                         plain("V_f frame number from switch-on (0: at rest before switch-on)")),
                "time": ("frame", np.array([f[1] for f in self.frames]),
                         reduced("time since switch-on", units.TIME)),
                "grain": ("grain", grain, plain("grain index in the packing")),
                "slab_half_width": ((), self.half_width, reduced("half width of the slab |x| < w", units.LENGTH)),
            },
        )


def movie_pulse(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM: float, stride: int, half_width: float,
                threads: int = 1) -> xr.Dataset:
    """Movie 3: one pulse of amplitude P_DEM from ``packing``, the slab |x| < half_width recorded at frame
    0 (at rest), every ``stride``-th frame, switch-off and the last frame."""
    params = DEMParams.from_dict(dem)
    proto = PulseProtocol.from_dict(pulses)
    sim = Simulation(params, GrainState.from_dataset(packing), threads=threads)
    slab = SlabRecorder(sim, half_width)
    slab(0, False)

    def on_frame(k: int, force_on: bool) -> None:
        if k % stride == 0 or k == proto.on_frames:
            slab(k, force_on)

    wall0 = time.perf_counter()
    out = run_pulse(sim, P_DEM, proto, trace=True, progress=True, on_frame=on_frame)
    if slab.last != out["t"].size:          # the last frame, at rest again
        slab(out["t"].size, False)
    LOG.info("movie pulse P_DEM = %g: %d frames of the slab |x| < %g recorded (every %d of %d), %d grains moved "
             "> d; %.1f s wall; cost %s", P_DEM, len(slab.frames), half_width, stride, out["t"].size,
             out["n_moved"], time.perf_counter() - wall0, sim.cost_summary())
    ds = slab.dataset()
    box, focus = params.box, params.focus
    ds["radius"] = ("grain", sim.r[ds.grain.values], reduced("grain radius", units.LENGTH))
    ds["unjammed"] = ((), np.int8(out["unjammed"]), unjammed_flag())
    ds["n_moved"] = ((), out["n_moved"], plain("grains moved farther than the unjamming distance"))
    ds = ds.assign_coords(
        P_DEM=((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
        T_on=((), proto.T_on, reduced("force-on duration T_on", units.TIME)),
        frame_interval=((), proto.frame, reduced("interval between V_f frames (pulses.frame)", units.TIME)),
        stride=((), int(stride), plain("V_f frames per recorded frame")),
        L_y=((), box.L_y, reduced("box width along y; the box spans |y| < L_y / 2", units.LENGTH)),
        L_z=((), box.L_z, reduced("box height", units.LENGTH)),
        sigma_y=((), focus.sigma_y, reduced("focal width along y", units.LENGTH)),
        sigma_z=((), focus.sigma_z, reduced("focal depth", units.LENGTH)),
        z0=((), focus.z0, reduced("height of the focus above the bottom wall", units.LENGTH)),
    )
    cost = {**sim.cost_summary(), "skipped_steps": out["skipped_steps"]}
    ds.attrs.update(io.provenance({"dem": dem, "pulses": pulses, "P_DEM": P_DEM, "stride": stride,
                                   "half_width": half_width}, threads=threads,
                                  title="Movie 3: one pulse in the slab around the focal plane",
                                  extra={"cost": cost}))
    return ds


def movie_pulse_stage(packing: xr.Dataset, dem: dict, pulses: dict, movie: dict, threads: int = 1) -> xr.Dataset:
    """The slab of Movie 3 (``movie``: P_DEM, stride, half_width, case, from the movie config section)."""
    ds = movie_pulse(packing, dem, protocol_section(pulses), movie["P_DEM"], movie["stride"], movie["half_width"],
                     threads=threads)
    ds.attrs["case"] = movie["case"]
    return ds
