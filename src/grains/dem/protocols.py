"""Pulse protocols of Sec. III: one time-resolved pulse, N pulses at constant amplitude, and the
up-then-down amplitude sweep, all starting from a packing at rest.

One pulse (amplitude P_DEM, F = P_DEM^2 [m g]): the focused force is on for T_on, then off until the
packing is at rest again. Motion is sampled every ``frame`` [sqrt(d/g)]: a grain whose displacement
between two frames exceeds ``motion`` (d/100) is counted in V_f(t) (Fig. 3 caption). The packing is at
rest when the largest translational speed and the mean translational kinetic energy per grain stay
below the criterion for ``hold`` successive frames, at least ``min_off`` after switch-off (spins are
left out: see :class:`grains.dem.params.RestCriterion`). A pulse unjams the packing when more than
``unjam.count`` grains moved farther than ``unjam.distance`` between the rest states before and
after it (Sec. III.B).

A series saves a checkpoint (full restart state and the records so far) atomically after every
pulse, and resumes from it: the engine continues a reloaded state bit-identically, and every pulse,
resumed or not, starts from a Simulation rebuilt from the saved state, so a killed and resumed
series ends bit-identical to one that never stopped.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis import fluidized
from grains.analysis.force_chains import normal_forces
from grains.analysis.stress import coordination, grain_stress
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams, RestCriterion
from grains.dem.rest import is_still
from grains.dem.state import GrainState
from grains.errors import ConfigError, SimulationError
from grains.io import plain, reduced

LOG = logging.getLogger("grains")
VOIGT = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
VOIGT_NAMES = ("xx", "yy", "zz", "yz", "xz", "xy")
CHECKPOINT = "checkpoint.nc"
CONTACT = "rest_contact"   # contacts of all rest states, pulse after pulse (n_contacts per pulse)


@dataclass(frozen=True)
class PulseProtocol:
    """Timing and rules of one pulse; times [sqrt(d/g)], lengths [d]."""

    T_on: float = 2.0
    frame: float = 0.02
    motion: float = 0.01
    min_off: float = 1.0
    rest: RestCriterion = RestCriterion(max_speed=5.0e-2, ke_per_grain=1.0e-6, check_every=0.02, hold=10,
                                        max_time=60.0)
    unjam_distance: float = 1.0
    unjam_count: int = 2
    cell: float = 1.0
    half_width: float = 0.5

    @classmethod
    def from_dict(cls, d: dict) -> "PulseProtocol":
        """From the ``pulses`` config section; the rest checks run at every frame."""
        d = dict(d)
        rest = dict(d.pop("rest", {}))
        unjam = d.pop("unjam", {})
        plane = d.pop("plane", {})
        frame = d.get("frame", cls.frame)
        rest = {"max_speed": cls.rest.max_speed, "ke_per_grain": cls.rest.ke_per_grain, "hold": cls.rest.hold,
                "max_time": cls.rest.max_time, **rest, "check_every": frame}
        proto = cls(rest=RestCriterion(**rest), unjam_distance=unjam.get("distance", 1.0),
                    unjam_count=unjam.get("count", 2), cell=plane.get("cell", 1.0),
                    half_width=plane.get("half_width", 0.5), **d)
        return proto

    def __post_init__(self):
        ratio = self.T_on / self.frame
        if not (self.frame > 0 and ratio >= 1 and abs(ratio - round(ratio)) < 1e-9):
            raise ConfigError(f"pulses.T_on = {self.T_on!r}: must be a whole number (>= 1) of frames of "
                              f"pulses.frame = {self.frame!r}")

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


def run_pulse(sim: Simulation, P_DEM: float, proto: PulseProtocol, field: fluidized.PlaneField | None = None,
              trace: bool = False) -> dict:
    """One pulse on a packing at rest; leaves ``sim`` at rest with the force off.

    Returns V (V_f averaged over the frames of the force-on phase) [d^3], V_f_max [d^3],
    n_moved and unjammed (the rule of Sec. III.B), off_time [sqrt(d/g)] and, with ``trace``, the
    frame times t (from switch-on) and V_f(t).
    """
    n_frame = proto.frame_steps(sim.params.numerics.dt)
    volume = fluidized.grain_volume(sim.r)
    x_rest = sim.x.copy()
    x_prev = x_rest
    t0 = sim.t
    times, V_f = [], []

    def frame(force_on: bool):
        nonlocal x_prev
        sim.advance(n_frame)
        mask = fluidized.moved(x_prev, sim.x, proto.motion)
        if force_on and field is not None:
            field.add(0.5 * (x_prev + sim.x), (sim.x - x_prev) / proto.frame, mask)
        times.append(sim.t - t0)
        V_f.append(float(np.sum(volume[mask])))
        x_prev = sim.x.copy()

    sim.F = amplitude_force(P_DEM)
    for _ in range(proto.on_frames):
        frame(True)
    sim.F = 0.0
    off, held = 0, 0
    while True:
        frame(False)
        off += 1
        held = held + 1 if is_still(sim, proto.rest) else 0
        if held >= proto.rest.hold and off * proto.frame >= proto.min_off - 1e-12:
            break
        if off * proto.frame > proto.rest.max_time:
            raise SimulationError(f"pulse P_DEM = {P_DEM:g}: packing not at rest {proto.rest.max_time:g} sqrt(d/g) "
                                  f"after switch-off (pulses.rest.max_time); largest speed "
                                  f"{np.sqrt(np.max(np.einsum('ij,ij->i', sim.v, sim.v))):.3g}")
    unj, n_moved = fluidized.unjammed(x_rest, sim.x, proto.unjam_distance, proto.unjam_count)
    out = {"V": float(np.mean(V_f[: proto.on_frames])), "V_f_max": max(V_f), "n_moved": n_moved, "unjammed": unj,
           "off_time": off * proto.frame}
    if trace:
        out.update(t=np.array(times), V_f=np.array(V_f))
    return out


def rest_observables(state: GrainState, params: DEMParams) -> dict:
    """What the analyses need of a rest state: positions, velocities, the 6 components of the
    symmetrized per-grain stress (Voigt order xx yy zz yz xz xy), the coordination number, and the
    grain-grain contacts with their normal forces (force histograms, Sec. IV.A)."""
    s = grain_stress(state, params.box.lower, params.box.upper)
    s = 0.5 * (s + np.swapaxes(s, 1, 2))
    return {"x": state.x.copy(), "v": state.v.copy(), "stress": np.stack([s[:, a, b] for a, b in VOIGT], axis=1),
            "Z": coordination(state).astype(np.int32), "contact_i": state.contact_i.astype(np.int32),
            "contact_j": state.contact_j.astype(np.int32), "f_n": normal_forces(state)}


# ------------------------------------------------------------------------------------------ single pulse
def single_pulse(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM: float, threads: int = 1) -> xr.Dataset:
    """Fig. 3(e-h): one pulse with V_f(t) at every frame and the focal-plane field averaged over T_on."""
    params = DEMParams.from_dict(dem)
    proto = PulseProtocol.from_dict(pulses)
    sim = Simulation(params, GrainState.from_dataset(packing), threads=threads)
    field = fluidized.PlaneField(params.box.lower, params.box.upper, proto.cell, proto.half_width)
    wall0 = time.perf_counter()
    out = run_pulse(sim, P_DEM, proto, field=field, trace=True)
    V_tot = float(np.sum(fluidized.grain_volume(sim.r)))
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
    ds["unjammed"] = ((), np.int8(out["unjammed"]), _flag("pulse unjammed the packing"))
    ds["n_moved"] = ((), out["n_moved"], plain("grains moved farther than the unjamming distance"))
    ds.attrs.update(io.provenance({"dem": dem, "pulses": pulses, "P_DEM": P_DEM}, threads=threads,
                                  title="Single pulse, time resolved", extra={"cost": sim.cost_summary()}))
    return ds


def _flag(long_name: str) -> dict:
    return {**plain(long_name), "flag_values": np.array([0, 1], "i1"), "flag_meanings": "jammed unjammed"}


# ------------------------------------------------------------------------------------------ series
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


def pulse_series(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM, threads: int = 1,
                 checkpoint_dir=None, after_pulse=None) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Pulses of amplitudes P_DEM (one per pulse) from a packing at rest.

    Returns (summary, rest, last): per-pulse scalars (V, unjammed, ...), with the cost of the pulses
    run by this call (grain-steps, steps, rebuilds, wall and CPU seconds) in ``summary.attrs["cost"]``;
    per-pulse rest states
    (positions, velocities, stress, coordination); the full restart state after the last pulse.
    ``checkpoint_dir``: where the resumable checkpoint lives (created, resumed from, removed at the end).
    ``after_pulse(k)`` is called after pulse k is checkpointed (tests use it to interrupt a run).
    """
    params = DEMParams.from_dict(dem)
    proto = PulseProtocol.from_dict(pulses)
    P_DEM = np.asarray(P_DEM, float)
    n = P_DEM.size
    start = GrainState.from_dataset(packing)
    x_initial = start.x.copy()
    records: list[dict] = []
    ck = Path(checkpoint_dir) / CHECKPOINT if checkpoint_dir is not None else None
    state = start
    if ck is not None and ck.exists():
        saved = io.read(ck)
        if not np.array_equal(saved["P_DEM"].values, P_DEM[: saved.sizes["pulse"]]):
            raise ConfigError(f"checkpoint {ck} was made with other amplitudes; remove it to start afresh")
        state, records = GrainState.from_dataset(saved), _records_from(saved)
        LOG.info("resuming from %s after pulse %d of %d (t = %.2f)", ck, len(records), n, state.t)
    V_tot = float(np.sum(fluidized.grain_volume(start.radius)))
    wall0, done0 = time.perf_counter(), len(records)
    cost = {"grain_steps": 0, "steps": 0, "rebuilds": 0, "wall_s": 0.0, "cpu_s": 0.0}
    for k in range(len(records), n):
        sim = Simulation(params, state, threads=threads)
        out = run_pulse(sim, P_DEM[k], proto)
        state = sim.state()
        cost = {key: cost[key] + sim.cost[key] for key in cost}
        records.append({**{key: out[key] for key in ("V", "V_f_max", "n_moved", "unjammed", "off_time")},
                        "t": sim.t, **rest_observables(state, params)})
        if ck is not None:
            ck.parent.mkdir(parents=True, exist_ok=True)
            io.write(xr.merge([state.to_dataset(), _records_dataset(records, P_DEM, V_tot)], compat="override"), ck)
        wall = time.perf_counter() - wall0
        eta = wall / (k + 1 - done0) * (n - k - 1)
        LOG.info("pulse %d of %d: P_DEM = %g, V/V_tot = %.3g, unjammed %s (%d grains moved > d), at rest %.2f "
                 "after switch-off; t = %.2f; wall %.0f s, ETA %.0f s; %.3g grain-steps/s", k + 1, n, P_DEM[k],
                 out["V"] / V_tot, out["unjammed"], out["n_moved"], out["off_time"], sim.t, wall, eta,
                 sim.cost_summary()["grain_steps_per_s"])
        if after_pulse is not None:
            after_pulse(k + 1)
    rec = _records_dataset(records, P_DEM, V_tot)
    per_state = {"grain", CONTACT}
    in_rest = [v for v in rec.data_vars if per_state & set(rec[v].dims) or v == "n_contacts"]
    summary = rec[[v for v in rec.data_vars if v not in in_rest]]
    summary.attrs["cost"] = io.canonical_json({**cost, "pulses_run": n - done0, "threads": threads})
    rest = rec[in_rest]
    rest["x_initial"] = (("grain", "component"), x_initial, reduced("grain centre before the first pulse",
                                                                    units.LENGTH))
    rest["radius"] = ("grain", start.radius, reduced("grain radius", units.LENGTH))
    last = state.to_dataset()
    if ck is not None:
        with contextlib.suppress(FileNotFoundError):
            shutil.rmtree(ck.parent)
    return summary, rest, last


def _records_dataset(records: list[dict], P_DEM: np.ndarray, V_tot: float) -> xr.Dataset:
    k = len(records)
    ragged = ("contact_i", "contact_j", "f_n")
    col = {key: np.array([r[key] for r in records]) for key in records[0] if key not in ragged}
    contacts = {key: np.concatenate([r[key] for r in records]) for key in ragged}
    n_grains = col["x"].shape[1]
    return xr.Dataset(
        {
            "V": ("pulse", col["V"] / V_tot, plain("fluidized volume averaged over the force-on phase, V / V_tot")),
            "V_f_max": ("pulse", col["V_f_max"] / V_tot, plain("largest V_f / V_tot over the frames of the pulse")),
            "n_moved": ("pulse", col["n_moved"].astype(np.int64),
                        plain("grains moved farther than the unjamming distance between rest states")),
            "unjammed": ("pulse", col["unjammed"].astype("i1"), _flag("pulse unjammed the packing")),
            "off_time": ("pulse", col["off_time"], reduced("time from switch-off to rest", units.TIME)),
            "t_rest": ("pulse", col["t"], reduced("simulated time at the rest state after the pulse", units.TIME)),
            "x_rest": (("pulse", "grain", "component"), col["x"], reduced("grain centre at rest after the pulse",
                                                                          units.LENGTH)),
            "v_rest": (("pulse", "grain", "component"), col["v"], reduced("grain velocity at rest after the pulse",
                                                                          units.VELOCITY)),
            "stress": (("pulse", "grain", "stress_component"), col["stress"],
                       reduced("per-grain Love-Weber stress at rest, compression positive, symmetrized",
                               units.STRESS)),
            "Z": (("pulse", "grain"), col["Z"], plain("grain-grain contacts of the grain at rest")),
            "n_contacts": ("pulse", np.array([len(r["f_n"]) for r in records], np.int64),
                           plain(f"grain-grain contacts of the rest state, consecutive along {CONTACT}")),
            "rest_contact_i": (CONTACT, contacts["contact_i"], plain("first grain of the contact (i < j)")),
            "rest_contact_j": (CONTACT, contacts["contact_j"], plain("second grain of the contact")),
            "rest_f_n": (CONTACT, contacts["f_n"], reduced("normal contact force at rest, > 0 in compression",
                                                            units.FORCE)),
        },
        coords={
            "pulse": ("pulse", np.arange(1, k + 1), plain("pulse number n_p")),
            "P_DEM": ("pulse", P_DEM[:k], plain("pulse amplitude P_DEM = sqrt(F / m g)")),
            "grain": ("grain", np.arange(n_grains), plain("grain index")),
            "component": ("component", np.array(["x", "y", "z"]), plain("Cartesian component")),
            "stress_component": ("stress_component", np.array(VOIGT_NAMES), plain("stress tensor component")),
            "V_tot": ((), V_tot, reduced("total volume of the grains V_tot", "d3")),
        },
    )


def _records_from(ds: xr.Dataset) -> list[dict]:
    V_tot = float(ds["V_tot"])
    ends = np.cumsum(ds.n_contacts.values)
    out = []
    for k in range(ds.sizes["pulse"]):
        p = ds.isel(pulse=k)
        c = slice(int(ends[k] - ds.n_contacts.values[k]), int(ends[k]))
        out.append({"V": float(p.V) * V_tot, "V_f_max": float(p.V_f_max) * V_tot, "n_moved": int(p.n_moved),
                    "unjammed": bool(p.unjammed), "off_time": float(p.off_time), "t": float(p.t_rest),
                    "x": p.x_rest.values, "v": p.v_rest.values, "stress": p.stress.values, "Z": p.Z.values,
                    "contact_i": ds.rest_contact_i.values[c], "contact_j": ds.rest_contact_j.values[c],
                    "f_n": ds.rest_f_n.values[c]})
    return out


def with_steps(summary: xr.Dataset, n_per_step: int, branch: np.ndarray, cycle: np.ndarray | None = None
               ) -> xr.Dataset:
    """Sweep summary: V / V_max averaged per step, sd over its N pulses, and the fraction of them that
    unjam. V_max is the largest V of the last cycle (the measured one: earlier cycles prepare the
    packing, Sec. III.C), so V / V_max may exceed 1 in a preparation cycle."""
    branch = np.asarray(branch)
    cycle = np.zeros(branch.size, "i1") if cycle is None else np.asarray(cycle)
    last = np.repeat(cycle == cycle.max(), n_per_step)
    V = summary.V.values / summary.V.values[last].max()
    steps = V.reshape(-1, n_per_step)
    P = summary.P_DEM.values.reshape(-1, n_per_step)[:, 0]
    out = summary.assign_coords(step_of_pulse=("pulse", np.repeat(np.arange(steps.shape[0]), n_per_step),
                                               plain("amplitude step of the pulse")))
    out["V_norm_mean"] = ("step", steps.mean(axis=1), plain("V / V_max, mean over the N pulses of the step "
                                                            "(V_max: largest V of the last cycle)"))
    out["V_norm_sd"] = ("step", steps.std(axis=1), plain("V / V_max, standard deviation over the N pulses"))
    out["phi_step"] = ("step", summary.unjammed.values.reshape(-1, n_per_step).mean(axis=1),
                       plain("fraction of the N pulses of the step that unjam"))
    return out.assign_coords(
        step=("step", np.arange(steps.shape[0]), plain("amplitude step of the sweep")),
        P_DEM_step=("step", P, plain("pulse amplitude P_DEM = sqrt(F / m g)")),
        branch=("step", branch.astype("i1"), {**plain("branch of the sweep"), "flag_values": np.array([0, 1], "i1"),
                                              "flag_meanings": "decreasing increasing"}),
        cycle=("step", cycle.astype("i1"), plain("up-then-down cycle of the step (the last one is measured)")),
        N=((), int(n_per_step), plain("pulses per amplitude step, N")),
    )


def last_cycle(sweep: xr.Dataset) -> xr.Dataset:
    """The steps of a sweep summary's last (measured) cycle."""
    return sweep.isel(step=sweep.cycle.values == sweep.cycle.values.max())


# ------------------------------------------------------------------------------------------ stages
def protocol_section(pulses: dict) -> dict:
    """The ``pulses`` config section without the packing seed (which names files, not physics)."""
    return {k: v for k, v in pulses.items() if k != "seed"}


def sweep_section(sweep: dict) -> dict:
    """The ``sweep`` config section without its packing seeds (which name files, not physics)."""
    return {k: v for k, v in sweep.items() if k != "seeds"}


def checkpoint_dir(root, rule: str, name: str, params: dict) -> Path:
    """Where a resumable run keeps its checkpoint: root/rule/name/<hash of its params and code>."""
    key = hashlib.sha256(io.canonical_json(params).encode()).hexdigest()[:16]
    return Path(root) / rule / name / key


def single_pulse_stage(packing: xr.Dataset, dem: dict, pulses: dict, P_DEM: float, threads: int = 1) -> xr.Dataset:
    """Stage 2a: one time-resolved pulse (Fig. 3(e-h))."""
    return single_pulse(packing, dem, protocol_section(pulses), P_DEM, threads=threads)


def series_stage(packing: xr.Dataset, dem: dict, pulses: dict, case: dict, threads: int = 1,
                 checkpoint=None) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Stage 2b: case["n_pulses"] pulses at case["P_DEM"] (Fig. 4); (summary, rest states, last state)."""
    P = np.full(int(case["n_pulses"]), float(case["P_DEM"]))
    out = pulse_series(packing, dem, protocol_section(pulses), P, threads=threads, checkpoint_dir=checkpoint)
    return _with_provenance(out, {"dem": dem, "pulses": pulses, "case": case}, threads,
                            "Pulse series at constant amplitude")


def sweep_stage(packing: xr.Dataset, dem: dict, pulses: dict, sweep: dict, threads: int = 1,
                checkpoint=None) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Stage 2c: sweep.P_DEM up then down, sweep.cycles times back to back on one packing,
    sweep.n_per_step pulses per step (Fig. 5)."""
    sweep = sweep_section(sweep)
    steps, branch, cycle = sweep_amplitudes(sweep["P_DEM"], int(sweep.get("cycles", 1)))
    N = int(sweep.get("n_per_step", 5))
    summary, rest, last = pulse_series(packing, dem, protocol_section(pulses), np.repeat(steps, N),
                                       threads=threads, checkpoint_dir=checkpoint)
    summary = with_steps(summary, N, branch, cycle)
    return _with_provenance((summary, rest, last), {"dem": dem, "pulses": pulses, "sweep": sweep}, threads,
                            "Amplitude sweep up then down")


def _with_provenance(datasets, params: dict, threads: int, title: str):
    names = ("summary", "rest states", "last rest state (restart)")
    out = []
    for ds, name in zip(datasets, names):
        ds = ds.copy()
        ds.attrs.update(io.provenance(params, threads=threads, title=f"{title}: {name}"))
        out.append(ds)
    return tuple(out)


def warmup(threads: int = 1) -> float:
    """Compile (or load from numba's cache) every kernel a DEM job calls, on a 20-grain scene; returns
    the wall time [s]. Run once, serially, before parallel jobs, so that they never race on the cache."""
    from grains.dem.packing import RainParams, rainfall

    wall0 = time.perf_counter()
    params = DEMParams.from_dict({"grains": {"n": 20}, "box": {"L_x": 4.0, "L_y": 4.0, "L_z": 8.0}})
    sim = rainfall(params, RainParams(layer=3.0), RestCriterion(max_speed=1.0e-1, ke_per_grain=1.0e-3,
                                                                max_time=50.0), seed=0, threads=threads)
    run_pulse(sim, 1.0, PulseProtocol(T_on=0.1, min_off=0.0, rest=RestCriterion(
        check_every=0.1, max_speed=1.0e3, ke_per_grain=1.0e3, hold=1)))
    return time.perf_counter() - wall0
