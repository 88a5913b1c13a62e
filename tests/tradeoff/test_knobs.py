"""Knobs of the speed/accuracy study: what each one changes, and the config checks made before any run."""

import copy
import math

import pytest

from grains import config as grains_config
from grains.dem.params import ContactParams, DEMParams
from grains.errors import ConfigError
from grains.tradeoff import knobs
from tests.workflow.tiny import ROOT

DEFAULT = grains_config.load(ROOT / "config" / "small.yaml")


def collision_steps(cfg):
    params = DEMParams.from_dict(cfg["dem"])
    return params.contact.collision_time(0.5) / params.numerics.dt


@pytest.mark.parametrize("k_n", [3.0e3, 3.0e4, 1.0e5])
def test_stiffness_knob_keeps_the_steps_per_collision(k_n):
    """t_c scales as k_n^-1/2 (at fixed e), and so does dt: steps per collision stay those of the
    reference, up to the rounding of dt to a whole number of steps per frame (at most one in
    frame / dt, i.e. 1 / 22 here)."""
    cfg = knobs.turned(DEFAULT, "k_n", k_n)
    ratio = collision_steps(cfg) / collision_steps(DEFAULT)
    assert 1.0 <= ratio < 1.0 + cfg["dem"]["numerics"]["dt"] / DEFAULT["pulses"]["frame"] + 1e-12
    steps = DEFAULT["pulses"]["frame"] / cfg["dem"]["numerics"]["dt"]
    assert steps == pytest.approx(round(steps), abs=1e-9)
    assert ContactParams(k_n=k_n).collision_time(0.5) == pytest.approx(
        ContactParams().collision_time(0.5) * math.sqrt(1.0e4 / k_n), rel=1e-12
    )


def test_height_knob_scales_grains_and_box_height_together():
    cfg = knobs.turned(DEFAULT, "n", 2000)
    assert cfg["dem"]["grains"]["n"] == 2000 and cfg["dem"]["box"]["L_z"] == 2 * DEFAULT["dem"]["box"]["L_z"]


def test_width_knob_keeps_the_column_height():
    """L_y = 2 L_x and n scaled with the section: grains per unit floor area unchanged to one grain."""
    cfg = knobs.turned(DEFAULT, "L_x", 8.0)
    box, n = cfg["dem"]["box"], cfg["dem"]["grains"]["n"]
    ref = DEFAULT["dem"]["box"]
    assert box["L_y"] == 16.0
    assert n / (box["L_x"] * box["L_y"]) == pytest.approx(
        DEFAULT["dem"]["grains"]["n"] / (ref["L_x"] * ref["L_y"]), abs=1.0 / (box["L_x"] * box["L_y"])
    )


def test_rest_knob_scales_the_energy_threshold_with_the_speed_squared():
    cfg = knobs.turned(DEFAULT, "rest", 2.5e-3)
    rest, ref = cfg["packing"]["rest"], DEFAULT["packing"]["rest"]
    assert rest["ke_per_grain"] / ref["ke_per_grain"] == pytest.approx((2.5e-3 / ref["max_speed"]) ** 2)


def test_rest_on_knob_turns_the_skip_on_and_its_reference_is_the_config_with_it_off():
    """rest_on: the value is pulses.rest_on.max_speed with the test on, ke_per_grain scaled with its
    square (net force and hold as configured); the config has the test off, its value 0, so the
    reference 0 is the base setting."""
    cfg = knobs.turned(DEFAULT, "rest_on", 5.0e-3)
    on, ref = cfg["pulses"]["rest_on"], DEFAULT["pulses"]["rest_on"]
    assert on["enabled"] and not ref["enabled"] and on["max_speed"] == 5.0e-3
    assert on["ke_per_grain"] / ref["ke_per_grain"] == pytest.approx((5.0e-3 / ref["max_speed"]) ** 2)
    assert (on["max_force"], on["hold"]) == (ref["max_force"], ref["hold"])
    assert knobs.reference_value(DEFAULT, "rest_on") == 0.0
    assert knobs.reference_setting(DEFAULT["tradeoff"], "rest_on", DEFAULT) == knobs.BASE
    assert knobs.packing_setting("rest_on0", DEFAULT["tradeoff"]) == knobs.BASE  # pulses only


def test_turning_a_knob_leaves_the_config_untouched():
    before = copy.deepcopy(DEFAULT)
    for name in knobs.settings(DEFAULT["tradeoff"]):
        knobs.setting_config(DEFAULT, name)
    assert DEFAULT == before


def test_the_main_workflow_s_packing_seeds_are_not_part_of_any_setting():
    """Seeds name the main workflow's files: another packing there leaves every setting (the study's
    rerun params) as it was."""
    more = copy.deepcopy(DEFAULT)
    more["packing"]["seeds"] = [1, 2, 3, 4, 5]
    for name in knobs.settings(DEFAULT["tradeoff"]):
        assert "seeds" not in knobs.setting_config(DEFAULT, name)["packing"]
        assert knobs.setting_config(more, name) == knobs.setting_config(DEFAULT, name), name


def test_seed_knob_changes_only_the_rainfall_seed():
    assert knobs.setting_config(DEFAULT, "seed0") == knobs.setting_config(DEFAULT, knobs.BASE)
    assert knobs.packing_seed("seed0", DEFAULT["tradeoff"]) == 2
    assert knobs.packing_seed("dt0", DEFAULT["tradeoff"]) == DEFAULT["tradeoff"]["seed"]
    assert knobs.packing_setting("seed1", DEFAULT["tradeoff"]) == "seed1"
    assert knobs.packing_setting("T_on0", DEFAULT["tradeoff"]) == knobs.BASE


def test_every_setting_names_its_own_values():
    settings = knobs.settings(DEFAULT["tradeoff"])
    assert settings["dt1"] == ("dt", 2.5e-4) and knobs.BASE in settings
    assert knobs.reference_setting(DEFAULT["tradeoff"], "skin", DEFAULT) == knobs.BASE
    assert knobs.reference_setting(DEFAULT["tradeoff"], "dt", DEFAULT) == "dt0"


def _with(change):
    cfg = grains_config.load(ROOT / "config" / "small.yaml")
    change(cfg["tradeoff"])
    return cfg


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda t: t["knobs"]["dt"].update(reference=3.0e-4), r"tradeoff.knobs.dt.reference = 0.0003"),
        (lambda t: t["pulses"].update(stats="a999"), r"tradeoff.pulses.stats = 'a999'"),
        (
            lambda t: (
                t["pulses"].update(
                    knobs=["seed", "k_n", "skin", "T_on", "rest", "n", "L_x", "dt", "pulse_rest"]
                )
                or t["knobs"].pop("rest")
            ),
            r"tradeoff.pulses.knobs = 'rest'",
        ),
        (
            lambda t: t["knobs"]["dt"].update(values=[1.0e-2], reference=1.0e-2),
            r"setting dt0 .*dem.numerics.dt = 0.01: must be <=",
        ),
        (lambda t: t["knobs"].update(viscosity={"values": [1.0], "reference": 1.0}), r"tradeoff.knobs"),
        (  # a test under the force looser than the one after switch-off (5e-2 sqrt(g d))
            lambda t: t["knobs"]["rest_on"].update(values=[1.0e-1]),
            r"setting rest_on0 .*pulses.rest_on.max_speed = 0.1: must be <= pulses.rest.max_speed = 0.05",
        ),
    ],
)
def test_bad_study_configs_are_refused_before_any_run(change, match):
    with pytest.raises(ConfigError, match=match):
        grains_config.validate(_with(change))
