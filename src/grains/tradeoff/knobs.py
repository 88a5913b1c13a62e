"""The knobs of the speed/accuracy study and how each one changes a configuration.

A setting is the reference configuration (the ``dem``, ``packing`` and ``pulses`` sections of the
workflow config) with one knob turned to one value; settings are named ``<knob><index>`` after the
position of the value in the config list (``dt0``, ``L_x1``, ...), and ``base`` is the reference
itself. What each knob changes, in reduced units:

* ``seed`` [1]: the rainfall seed: the same physics and numerics, another packing. Its errors are the
  spread between realizations, the floor below which no other knob's error is resolved by one packing.
* ``dt`` [sqrt(d/g)]: the time step; the guard is opened to ``open_dt_fraction`` of the shortest
  collision, or to the largest fraction the time-step check admits (dt within half the stability
  limit) if that is smaller, so that steps up to half the stability limit can be measured.
* ``k_n`` [m g / d]: the normal stiffness, with dt scaled as k_n^-1/2 so that the steps per
  collision stay those of the reference (the collision time scales as k_n^-1/2), rounded down to
  a whole number of steps per V_f frame (``pulses.frame``).
* ``n`` [1]: the number of grains at fixed box section, i.e. the column height; L_z grows with n
  (never below the reference's) so that the rain layer keeps its headroom.
* ``L_x`` [d]: the box width, with L_y = 2 L_x as in the paper's 10 x 20 cell and n scaled with
  L_x L_y so that the column height stays that of the reference.
* ``skin`` [d]: the Verlet skin (cost only: the forces are the same whatever the skin).
* ``rest`` [sqrt(g d)]: the largest speed of a packing "at rest" (``packing.rest.max_speed``),
  with ``ke_per_grain`` scaled with its square.
* ``T_on`` [sqrt(d/g)]: the force-on duration of a pulse.
* ``pulse_rest`` [sqrt(g d)]: the largest speed at rest between pulses (``pulses.rest.max_speed``),
  ``ke_per_grain`` scaled with its square.
* ``rest_on`` [sqrt(g d)]: the rest test under the force turned on (``pulses.rest_on``, the rest of the
  force-on phase skipped once it holds), with this largest speed, ``ke_per_grain`` scaled with its
  square, the net force and the hold as configured. The config's own value is 0 where it has the
  test off: the limit in which no packing is still enough, i.e. nothing is skipped.
"""

from __future__ import annotations

import copy
import math

from grains.dem.params import DEMParams
from grains.dem.params import largest_dt_fraction as params_largest_dt_fraction
from grains.errors import ConfigError

PACKING_KNOBS = ("seed", "dt", "k_n", "n", "L_x", "skin", "rest")
PULSE_ONLY_KNOBS = ("T_on", "pulse_rest", "rest_on")
KNOBS = PACKING_KNOBS + PULSE_ONLY_KNOBS
UNITS = {
    "seed": "1",
    "dt": "sqrt(d/g)",
    "k_n": "m g/d",
    "n": "1",
    "L_x": "d",
    "skin": "d",
    "rest": "sqrt(g d)",
    "T_on": "sqrt(d/g)",
    "pulse_rest": "sqrt(g d)",
    "rest_on": "sqrt(g d)",
}
BASE = "base"


def reference_value(config: dict, knob: str) -> float:
    """The knob's value in the reference configuration."""
    dem, packing, pulses = config["dem"], config["packing"], config["pulses"]
    return float(
        {
            "seed": lambda: config["tradeoff"]["seed"],
            "dt": lambda: dem["numerics"]["dt"],
            "k_n": lambda: dem["contact"]["k_n"],
            "n": lambda: dem["grains"]["n"],
            "L_x": lambda: dem["box"]["L_x"],
            "skin": lambda: dem["numerics"]["skin"],
            "rest": lambda: packing["rest"]["max_speed"],
            "T_on": lambda: pulses["T_on"],
            "pulse_rest": lambda: pulses["rest"]["max_speed"],
            "rest_on": lambda: pulses["rest_on"]["max_speed"] if pulses["rest_on"]["enabled"] else 0.0,
        }[knob]()
    )


def largest_dt_fraction(dem: dict) -> float:
    """The largest max_dt_fraction the time-step check admits for a ``dem`` section: dt stays within
    half the stability limit t_s of the stiffest, lightest contact (:func:`check_time_step`), i.e.
    0.5 t_s / t_c, rounded down to 3 digits."""
    params = DEMParams.from_dict({k: v for k, v in dem.items() if k != "numerics"})
    return math.floor(1000.0 * params_largest_dt_fraction(params.contact, params.grains)) / 1000.0


def _scaled_rest(rest: dict, speed: float) -> dict:
    ratio = speed / rest["max_speed"]
    return {**rest, "max_speed": speed, "ke_per_grain": rest["ke_per_grain"] * ratio**2}


def turned(config: dict, knob: str, value: float, open_dt_fraction: float = 0.3) -> dict:
    """A copy of the {dem, packing, pulses} sections of ``config`` with ``knob`` set to ``value``."""
    if knob not in KNOBS:
        raise ConfigError(f"tradeoff knob {knob!r}: must be one of {list(KNOBS)}")
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ConfigError(f"tradeoff.knobs.{knob}: value {value!r} must be a finite number > 0")
    out = {key: copy.deepcopy(config[key]) for key in ("dem", "packing", "pulses")}
    dem = out["dem"]
    ref = reference_value(config, knob)
    if knob == "seed":  # the same physics, another rainfall: the spread between realizations
        if value != int(value):
            raise ConfigError(f"tradeoff.knobs.seed: value {value!r} must be an integer")
    elif knob == "dt":
        dem["numerics"].update(
            dt=float(value),
            max_dt_fraction=max(
                min(open_dt_fraction, largest_dt_fraction(dem)), dem["numerics"]["max_dt_fraction"]
            ),
        )
    elif knob == "k_n":
        dem["contact"]["k_n"] = float(value)
        frame = out["pulses"]["frame"]  # a whole number of steps per frame, at most the scaled dt
        dem["numerics"]["dt"] = frame / math.ceil(
            frame / (dem["numerics"]["dt"] * math.sqrt(ref / value)) - 1e-9
        )
    elif knob == "n":
        if value != int(value):
            raise ConfigError(f"tradeoff.knobs.n: value {value!r} must be an integer number of grains")
        dem["grains"]["n"] = int(value)
        dem["box"]["L_z"] = dem["box"]["L_z"] * max(1.0, value / ref)
    elif knob == "L_x":
        area = value * 2.0 * value / (dem["box"]["L_x"] * dem["box"]["L_y"])
        dem["box"].update(L_x=float(value), L_y=2.0 * value)
        dem["grains"]["n"] = int(round(dem["grains"]["n"] * area))
    elif knob == "skin":
        dem["numerics"]["skin"] = float(value)
    elif knob == "rest":
        out["packing"]["rest"] = _scaled_rest(out["packing"]["rest"], float(value))
    elif knob == "T_on":
        out["pulses"]["T_on"] = float(value)
    elif knob == "pulse_rest":
        out["pulses"]["rest"] = _scaled_rest(out["pulses"]["rest"], float(value))
    elif knob == "rest_on":
        out["pulses"]["rest_on"] = {**_scaled_rest(out["pulses"]["rest_on"], float(value)), "enabled": True}
    return out


def settings(tradeoff: dict) -> dict[str, tuple[str, float]]:
    """{setting name: (knob, value)} for every value of every knob of the ``tradeoff.knobs`` section,
    plus ``base`` (knob "", value NaN)."""
    out = {BASE: ("", math.nan)}
    for knob, spec in tradeoff["knobs"].items():
        for i, value in enumerate(spec["values"]):
            out[f"{knob}{i}"] = (knob, float(value))
    return out


def packing_seed(name: str, tradeoff: dict) -> int:
    """The rainfall seed of a setting's packing: the knob's value for the seed knob, else tradeoff.seed."""
    knob, value = settings(tradeoff)[name]
    return int(value) if knob == "seed" else int(tradeoff["seed"])


def packing_setting(name: str, tradeoff: dict) -> str:
    """The setting whose packing a setting's pulses start from: itself for a packing knob, ``base``
    for a knob of the pulses only."""
    knob, _ = settings(tradeoff)[name]
    return name if knob in PACKING_KNOBS else BASE


def reference_setting(tradeoff: dict, knob: str, config: dict) -> str:
    """The setting a knob's errors are measured against: the value named ``reference`` (``base`` when it
    is the configuration's own value)."""
    ref = float(tradeoff["knobs"][knob]["reference"])
    if math.isclose(ref, reference_value(config, knob), rel_tol=1e-12):
        return BASE
    for i, value in enumerate(tradeoff["knobs"][knob]["values"]):
        if math.isclose(float(value), ref, rel_tol=1e-12):
            return f"{knob}{i}"
    raise ValueError(
        f"tradeoff.knobs.{knob}.reference = {ref}: must be one of its values or the config's "
        f"{reference_value(config, knob)}"
    )


def setting_config(config: dict, setting: str) -> dict:
    """The {dem, packing, pulses} sections of one setting of the study, the packing section without
    its ``seeds`` (they name the main workflow's packings; a setting's seed is packing_seed), so
    that adding a packing to the main workflow reruns none of the study."""
    tradeoff = config["tradeoff"]
    knob, value = settings(tradeoff)[setting]
    if setting == BASE:
        sections = {key: config[key] for key in ("dem", "packing", "pulses")}
    else:
        sections = turned(config, knob, value, tradeoff["open_dt_fraction"])
    return {**sections, "packing": {k: v for k, v in sections["packing"].items() if k != "seeds"}}


def label(config: dict, setting: str) -> dict:
    """{"setting", "knob", "value"} of a setting (knob "" and value None for ``base``)."""
    knob, value = settings(config["tradeoff"])[setting]
    return {"setting": setting, "knob": knob, "value": None if setting == BASE else value}
