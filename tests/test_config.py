"""The config schema and the cross-field checks: every shipped config passes; bad ones are refused
before any job starts, with the key path, the value and what is allowed."""

import copy
from pathlib import Path

import pytest
import yaml

from grains import config
from grains.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [ROOT / "config" / "config.yaml", ROOT / "config" / "paper.yaml", ROOT / "tests" / "tiny" / "config" / "config.yaml"]


def default():
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.parent.name + "/" + p.name)
def test_shipped_configs_validate(path):
    cfg = config.load(path)
    assert cfg["pulses"]["rest"]["hold"] >= 1  # defaults were filled in
    assert set(cfg["sweep"]["seeds"]) <= set(cfg["packing"]["seeds"]) and cfg["sweep"]["cycles"] >= 1


def _refused(cfg, *fragments):
    with pytest.raises(ConfigError) as info:
        config.validate(cfg)
    for fragment in fragments:
        assert fragment in str(info.value)
    return str(info.value)


def test_unknown_key_is_refused_with_its_path():
    cfg = default()
    cfg["pulses"]["T_onn"] = 2.0
    _refused(cfg, "config pulses", "T_onn")


def test_yaml_float_pitfall_is_refused_as_a_wrong_type():
    """1e4 without a dot loads as the string '1e4' in YAML 1.1."""
    cfg = default()
    cfg["dem"]["contact"]["k_n"] = yaml.safe_load("k: 1e4")["k"]
    _refused(cfg, "dem.contact.k_n", "'1e4'", "is not of type 'number'")


@pytest.mark.parametrize("keys, value, fragments", [
    (("dem", "contact", "e"), 1.3, ["dem.contact.e = 1.3", "in (0, 1]"]),
    (("pulses", "T_on"), -1.0, ["pulses.T_on = -1.0", "> 0"]),
    (("series", "cases", "s60"), -2.0, ["series.cases.s60 = -2.0", ">= 0"]),
    (("pulses", "unjam", "count"), 1.5, ["pulses.unjam.count = 1.5"]),
    (("pulses", "T_on"), 0.25, ["pulses.T_on = 0.25", "whole number"]),
    (("series", "intermittent"), "nowhere", ["series.intermittent = 'nowhere'", "one of series.cases"]),
    (("sweep", "P_DEM"), [4.0, 3.0], ["sweep.P_DEM", "strictly increasing"]),
    (("pulses", "seed"), 7, ["pulses.seed = 7", "packing.seeds"]),
    (("sweep", "seeds"), [1, 7], ["sweep.seeds = [1, 7]", "each one of packing.seeds = [1, 2, 3]"]),
    (("sweep", "seeds"), [1, 1], ["sweep.seeds = [1, 1]", "non-unique"]),
    (("sweep", "cycles"), 0, ["sweep.cycles = 0", "minimum of 1"]),
])
def test_impossible_values_are_refused_with_path_value_and_range(keys, value, fragments):
    cfg = default()
    node = cfg
    for key in keys[:-1]:
        node = node[key]
    node[keys[-1]] = value
    _refused(copy.deepcopy(cfg), *fragments)


def test_case_names_must_be_file_name_safe():
    cfg = default()
    cfg["single"]["cases"] = {"5.5 pulses": 5.5}
    _refused(cfg, "config single.cases")
