"""One pulse of the focused force (Sec. II.D, III) and the amplitude programme of a sweep.

One pulse (amplitude P_DEM, F = P_DEM^2 [m g]): the focused force is on for T_on, then off until the
packing is at rest again. Motion is sampled every ``frame`` [sqrt(d/g)]: a grain whose displacement
between two frames exceeds ``motion`` (d/100) is counted in V_f(t) (Fig. 3 caption). The packing is at
rest when the largest translational speed and the mean translational kinetic energy per grain stay
below the criterion for ``hold`` successive frames, at least ``min_off`` after switch-off (spins are
left out: see :class:`grains.dem.params.RestCriterion`). A pulse unjams the packing when more than
``unjam.count`` grains moved farther than ``unjam.distance`` between the rest states before and
after it (Sec. III.B).

With ``rest_on`` (config ``pulses.rest_on``, off by default), the packing is also tested at every frame of
the force-on phase, on the stricter criterion of rest under the force (translational motion and the
largest net force on a grain, for ``rest_on.hold`` frames): once it holds, the frames left of the
force-on phase are not integrated. The clock jumps to switch-off as if their steps had run, and each of
them is recorded as a frame of no motion (V_f = 0, zero velocities in the focal-plane field); the pulse
then goes on as before. Why this is harmless: docs/pulses.md, "Rest under the force".

This module imports no compiled kernel: the config check and the scheduler requests read it.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from grains import schema, units
from grains.analysis import fluidized
from grains.dem.params import RestCriterion
from grains.dem.rest import is_still, settle
from grains.errors import ConfigError

LOG = logging.getLogger("grains")


@dataclass(frozen=True)
class PulseProtocol:
    """Timing and rules of one pulse; times [sqrt(d/g)], lengths [d]. Build it with :meth:`from_dict`,
    whose defaults are the schema's (``pulses`` section of config.schema.yaml). ``rest_on``: the rest
    test under the force after which the force-on phase is skipped (None: never skipped)."""

    T_on: float
    frame: float
    motion: float
    min_off: float
    rest: RestCriterion
    unjam_distance: float
    unjam_count: int
    cell: float
    half_width: float
    rest_on: RestCriterion | None = None

    @classmethod
    def from_dict(cls, d: dict) -> "PulseProtocol":
        """From the ``pulses`` config section (keys it leaves out take the schema's defaults); the rest
        checks run at every frame. The packing seed, which names files, is ignored."""
        p = schema.with_defaults({k: v for k, v in d.items() if k != "seed"}, "pulses")
        on = {k: v for k, v in p["rest_on"].items() if k != "enabled"}   # max_time T_on: never reached
        return cls(T_on=p["T_on"], frame=p["frame"], motion=p["motion"], min_off=p["min_off"],
                   rest=RestCriterion(**p["rest"], check_every=p["frame"]),
                   unjam_distance=p["unjam"]["distance"], unjam_count=p["unjam"]["count"],
                   cell=p["plane"]["cell"], half_width=p["plane"]["half_width"],
                   rest_on=(RestCriterion(**on, check_every=p["frame"], max_time=p["T_on"])
                            if p["rest_on"]["enabled"] else None))

    def __post_init__(self):
        ratio = self.T_on / self.frame
        if not (self.frame > 0 and ratio >= 1 and abs(ratio - round(ratio)) < 1e-9):
            raise ConfigError(f"pulses.T_on = {self.T_on!r}: must be a whole number (>= 1) of frames of "
                              f"pulses.frame = {self.frame!r}")
        if self.rest_on is not None:
            self._check_rest_on()

    def _check_rest_on(self) -> None:
        """The test under the force is the stricter one: no threshold looser than after switch-off, the
        net force tested, held at least as long, and shorter than the force-on phase."""
        on, off = self.rest_on, self.rest
        stricter = " (the rest test under the force is the stricter one)"
        problems = [f"pulses.rest_on.{name} = {getattr(on, name)!r}: must be <= pulses.rest.{name} = "
                    f"{getattr(off, name)!r}{stricter}"
                    for name in ("max_speed", "ke_per_grain") if getattr(on, name) > getattr(off, name)]
        if on.max_force is None:
            problems.append("pulses.rest_on.max_force = None: must be a number > 0 [m g] (rest under the "
                            "force is static equilibrium: the largest net force on a grain is tested)")
        elif off.max_force is not None and on.max_force > off.max_force:
            problems.append(f"pulses.rest_on.max_force = {on.max_force!r}: must be <= "
                            f"pulses.rest.max_force = {off.max_force!r}{stricter}")
        if on.hold < off.hold:
            problems.append(f"pulses.rest_on.hold = {on.hold!r}: must be >= pulses.rest.hold = {off.hold!r}"
                            f"{stricter}")
        if on.hold >= self.on_frames:
            problems.append(f"pulses.rest_on.hold = {on.hold!r}: must be fewer than the {self.on_frames} "
                            f"frames of pulses.T_on = {self.T_on!r} (else nothing is ever skipped)")
        if problems:
            raise ConfigError("; ".join(problems))

    def frame_steps(self, dt: float) -> int:
        n = int(round(self.frame / dt))
        if n < 1 or abs(n * dt - self.frame) > 1e-9 * self.frame:
            raise ConfigError(f"pulses.frame = {self.frame!r}: must be a whole number of time steps "
                              f"dem.numerics.dt = {dt!r}")
        return n

    @property
    def on_frames(self) -> int:
        return int(round(self.T_on / self.frame))


def amplitude_force(P_DEM: float) -> float:
    """F = P_DEM^2 [m g] (Sec. II.D: P_DEM = sqrt(F / m g))."""
    return float(P_DEM) ** 2


def sweep_amplitudes(P_up, cycles: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Steps of the sweep: P_up in order, then back down without repeating the top, ``cycles`` times
    back to back (a later cycle starts again from the bottom of P_up). Returns (P_DEM per step,
    branch per step: 1 up, 0 down, cycle per step: 0, 1, ...)."""
    up = np.asarray(P_up, float)
    down = up[-2::-1]
    one = np.concatenate([up, down])
    branch = np.concatenate([np.ones(up.size, "i1"), np.zeros(down.size, "i1")])
    return (np.tile(one, cycles), np.tile(branch, cycles),
            np.repeat(np.arange(cycles, dtype="i1"), one.size))


def run_pulse(sim, P_DEM: float, proto: PulseProtocol, field: fluidized.PlaneField | None = None,
              trace: bool = False, progress: bool = False,
              on_frame: Callable[[int, bool], None] | None = None) -> dict:
    """One pulse on a packing at rest (``sim``: a :class:`grains.dem.integrate.Simulation`); leaves
    ``sim`` at rest with the force off.

    Returns V (V_f averaged over the frames of the force-on phase) [d^3], V_f_max [d^3],
    n_moved and unjammed (the rule of Sec. III.B), off_time [sqrt(d/g)], skipped_time (force-on time
    not integrated, at rest under the force: ``proto.rest_on``) [sqrt(d/g)] and skipped_steps (the
    time steps it stands for) and, with ``trace``, the frame times t (from switch-on) and V_f(t), every
    frame of the force-on phase included, skipped or not. With ``progress``, the force-on phase logs its
    frames (ten times) with an ETA, and the skip; the off phase logs as :func:`grains.dem.rest.settle`
    does.
    """
    n_frame = proto.frame_steps(sim.params.numerics.dt)
    volume = units.grain_volume(sim.r)
    x_rest = sim.x.copy()
    x_prev = x_rest
    t0 = sim.t
    times, V_f = [], []

    def record(force_on: bool):
        nonlocal x_prev
        mask = fluidized.moved(x_prev, sim.x, proto.motion)
        if force_on and field is not None:
            field.add(0.5 * (x_prev + sim.x), (sim.x - x_prev) / proto.frame, mask)
        times.append(sim.t - t0)
        V_f.append(float(np.sum(volume[mask])))
        x_prev = sim.x.copy()
        if on_frame is not None:
            on_frame(len(times), force_on)

    sim.F = amplitude_force(P_DEM)
    wall0, every = time.perf_counter(), max(1, proto.on_frames // 10)
    held, skipped = 0, 0
    for k in range(1, proto.on_frames + 1):
        sim.advance(n_frame)
        record(True)
        if progress and (k % every == 0 or k == proto.on_frames):
            wall = time.perf_counter() - wall0
            LOG.info("pulse P_DEM = %g: frame %d of %d with the force on, t = %.2f, V_f = %.4g d^3; wall %.0f s, "
                     "force-on ETA %.0f s", P_DEM, k, proto.on_frames, sim.t - t0, V_f[-1], wall,
                     wall / k * (proto.on_frames - k))
        if proto.rest_on is not None:
            held = held + 1 if is_still(sim, proto.rest_on) else 0
            if held >= proto.rest_on.hold:
                skipped = proto.on_frames - k
                break
    if skipped and progress:
        LOG.info("pulse P_DEM = %g: at rest under the force at t = %.2f (pulses.rest_on, %d frames); the %d "
                 "frames left of the force-on phase are not integrated", P_DEM, sim.t - t0, held, skipped)
    for _ in range(skipped):   # the clock as the steps would have left it; a frame of no motion
        sim.skip(n_frame)
        record(True)
    sim.F = 0.0
    off = settle(sim, proto.rest, what=f"pulse P_DEM = {P_DEM:g}, after switch-off: packing", min_time=proto.min_off,
                 after_check=lambda: record(False))
    unj, n_moved = fluidized.unjammed(x_rest, sim.x, proto.unjam_distance, proto.unjam_count)
    out = {"V": float(np.mean(V_f[: proto.on_frames])), "V_f_max": max(V_f), "n_moved": n_moved, "unjammed": unj,
           "off_time": off * proto.frame, "skipped_time": skipped * proto.frame,
           "skipped_steps": skipped * n_frame}
    if trace:
        out.update(t=np.array(times), V_f=np.array(V_f))
    return out
