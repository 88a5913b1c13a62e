"""The on-disk record of a pulse series: one rest state after every pulse, and the per-pulse scalars.

Written by the pulse protocols (grains.pulses) after each pulse, read back by the analyses of rest
states (grains.analysis.series), by a resumed series (grains.pulses.checkpoint) and by the viewers
(grains.export). This module is the only one that knows the layout:

* per pulse: V, V_f_max (over V_tot), n_moved, unjammed, off_time, skipped_time, t_rest (the scalars:
  ``summary``);
* per pulse and grain: x_rest, v_rest, stress (Voigt order xx yy zz yz xz xy, symmetrized
  Love-Weber stress, compression positive [m g / d^2]), Z (grain-grain contacts);
* the grain-grain contacts of every rest state, pulse after pulse, along ``rest_contact``
  (n_contacts per pulse): rest_contact_i < rest_contact_j and the normal force rest_f_n [m g].
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from grains import units
from grains.analysis.force_chains import normal_forces
from grains.analysis.stress import coordination, grain_stress
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import plain, reduced

VOIGT = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
VOIGT_NAMES = ("xx", "yy", "zz", "yz", "xz", "xy")
CONTACT = "rest_contact"   # contacts of all rest states, pulse after pulse (n_contacts per pulse)
SCALARS = ("V", "V_f_max", "n_moved", "unjammed", "off_time", "skipped_time")
_RAGGED = ("contact_i", "contact_j", "f_n")


def unjammed_flag(long_name: str = "pulse unjammed the packing") -> dict:
    """CF flag attributes of an int8 jammed (0) / unjammed (1) outcome."""
    return {**plain(long_name), "flag_values": np.array([0, 1], "i1"), "flag_meanings": "jammed unjammed"}


def rest_observables(state: GrainState, params: DEMParams) -> dict:
    """What the analyses need of a rest state: positions, velocities, the 6 components of the
    symmetrized per-grain stress (Voigt order), the coordination number, and the grain-grain
    contacts with their normal forces (force histograms, Sec. IV.A)."""
    s = grain_stress(state, params.box.lower, params.box.upper)
    s = 0.5 * (s + np.swapaxes(s, 1, 2))
    return {"x": state.x.copy(), "v": state.v.copy(), "stress": np.stack([s[:, a, b] for a, b in VOIGT], axis=1),
            "Z": coordination(state).astype(np.int32), "contact_i": state.contact_i.astype(np.int32),
            "contact_j": state.contact_j.astype(np.int32), "f_n": normal_forces(state)}


def record(pulse: dict, t: float, state: GrainState, params: DEMParams) -> dict:
    """One pulse's record: its scalars (:data:`SCALARS`, from the pulse's result), the time of its rest
    state [sqrt(d/g)] and :func:`rest_observables` of that state."""
    return {**{key: pulse[key] for key in SCALARS}, "t": t, **rest_observables(state, params)}


def records_dataset(records: list[dict], P_DEM: np.ndarray, V_tot: float) -> xr.Dataset:
    """The records of pulses 1..len(records) as one dataset; P_DEM: the amplitudes (at least as many),
    V_tot: total grain volume [d^3] (V and V_f_max are stored over it)."""
    k = len(records)
    col = {key: np.array([r[key] for r in records]) for key in records[0] if key not in _RAGGED}
    contacts = {key: np.concatenate([r[key] for r in records]) for key in _RAGGED}
    n_grains = col["x"].shape[1]
    return xr.Dataset(
        {
            "V": ("pulse", col["V"] / V_tot, plain("fluidized volume averaged over the force-on phase, V / V_tot")),
            "V_f_max": ("pulse", col["V_f_max"] / V_tot, plain("largest V_f / V_tot over the frames of the pulse")),
            "n_moved": ("pulse", col["n_moved"].astype(np.int64),
                        plain("grains moved farther than the unjamming distance between rest states")),
            "unjammed": ("pulse", col["unjammed"].astype("i1"), unjammed_flag()),
            "off_time": ("pulse", col["off_time"], reduced("time from switch-off to rest", units.TIME)),
            "skipped_time": ("pulse", col["skipped_time"],
                             reduced("force-on time not integrated, at rest under the force (pulses.rest_on)",
                                     units.TIME)),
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


def records_from(ds: xr.Dataset) -> list[dict]:
    """The records that :func:`records_dataset` wrote, back as a list (a resumed series appends to it)."""
    V_tot = float(ds["V_tot"])
    out = []
    for k in range(ds.sizes["pulse"]):
        p = ds.isel(pulse=k)
        i, j, f_n = rest_contacts(ds, k)
        out.append({"V": float(p.V) * V_tot, "V_f_max": float(p.V_f_max) * V_tot, "n_moved": int(p.n_moved),
                    "unjammed": bool(p.unjammed), "off_time": float(p.off_time),
                    "skipped_time": float(p.skipped_time), "t": float(p.t_rest),
                    "x": p.x_rest.values, "v": p.v_rest.values, "stress": p.stress.values, "Z": p.Z.values,
                    "contact_i": i, "contact_j": j, "f_n": f_n})
    return out


def split(records: xr.Dataset) -> tuple[xr.Dataset, xr.Dataset]:
    """(summary, rest): the per-pulse scalars, and the per-grain and per-contact records."""
    per_state = {"grain", CONTACT}
    in_rest = [v for v in records.data_vars if per_state & set(records[v].dims) or v == "n_contacts"]
    return records[[v for v in records.data_vars if v not in in_rest]], records[in_rest]


def rest_contacts(rest: xr.Dataset, p: int):
    """Contacts (i, j) and normal forces f_n [m g] of rest state number p (0-based) of a rest file."""
    end = int(np.sum(rest.n_contacts.values[: p + 1]))
    c = slice(end - int(rest.n_contacts.values[p]), end)
    return rest.rest_contact_i.values[c], rest.rest_contact_j.values[c], rest.rest_f_n.values[c]


def rest_arrays(rest: xr.Dataset, summary: xr.Dataset, components) -> tuple:
    """x (pulse, grain, 3) [d], stress (pulse, grain, len(components)) [m g / d^2] in the order of
    ``components`` (Voigt names), unjammed (pulse,) and the one P_DEM of a constant-amplitude series."""
    if not np.array_equal(rest.pulse.values, summary.pulse.values):
        raise ValueError(f"rest pulses {rest.pulse.values.tolist()} and summary pulses "
                         f"{summary.pulse.values.tolist()}: must be the same")
    P = np.unique(summary.P_DEM.values)
    if P.size != 1:
        raise ValueError(f"summary P_DEM takes {P.size} values {P.tolist()}: a constant-amplitude series is needed")
    x = rest.x_rest.transpose("pulse", "grain", "component").sel(component=["x", "y", "z"]).values
    stress = rest.stress.transpose("pulse", "grain", "stress_component").sel(
        stress_component=list(components)).values
    return x, stress, summary.unjammed.values.astype(np.int8), float(P[0])


def is_rest_file(ds: xr.Dataset) -> bool:
    """Whether ds holds the rest states of a series (one state per pulse), not one saved state."""
    return "x_rest" in ds


def rest_grains(rest: xr.Dataset, pulse: int) -> dict:
    """x [d], radius [d], v [sqrt(g d)], Z and t_rest [sqrt(d/g)] of rest state n_p = ``pulse``
    (1-based, as the ``pulse`` coordinate) of a rest file; KeyError if the file has no such pulse."""
    p = rest.sel(pulse=pulse)
    return {"x": p.x_rest.values, "radius": rest.radius.values, "v": p.v_rest.values, "Z": p.Z.values,
            "t": float(p.t_rest) if "t_rest" in p else float("nan")}
