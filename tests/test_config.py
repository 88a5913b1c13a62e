"""The config schema, the cross-field checks and the layering of an override file over a shipped
config: every shipped config passes; bad ones are refused before any job starts, every error at once,
each with the key path, the value and what is allowed; what an override replaces and what it merges."""

import copy
from pathlib import Path

import pytest
import yaml

from grains import config
from grains.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [ROOT / "config" / "config.yaml", ROOT / "config" / "small.yaml", ROOT / "config" / "paper.yaml", ROOT / "tests" / "tiny" / "config" / "config.yaml"]


def small():
    return yaml.safe_load((ROOT / "config" / "small.yaml").read_text())


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.parent.name + "/" + p.name)
def test_shipped_configs_validate(path):
    cfg = config.load(path)
    assert cfg["pulses"]["rest"]["hold"] >= 1  # defaults were filled in
    assert set(cfg["sweep"]["seeds"]) <= set(cfg["packing"]["seeds"]) and cfg["sweep"]["cycles"] >= 1


def _refused(cfg, *fragments, source=None):
    with pytest.raises(ConfigError) as info:
        config.validate(cfg, source=source)
    for fragment in fragments:
        assert fragment in str(info.value)
    return str(info.value)


def test_unknown_key_lists_the_keys_allowed_there_and_not_the_section():
    cfg = small()
    cfg["pulses"]["T_onn"] = 2.0
    text = _refused(cfg, "1 error in the config", "pulses.T_onn = 2.0: unknown key; allowed in pulses: seed, T_on, "
                    "frame, motion, min_off, rest, rest_on, unjam, plane")
    assert "hold" not in text and "0.05" not in text  # the section's values (defaults filled) are not shown


def test_unknown_top_level_key_does_not_dump_the_config():
    cfg = small()
    cfg["seriess"] = {"n_pulses": 5}
    text = _refused(cfg, "seriess = {'n_pulses': 5}: unknown key; allowed at the top level: dem, packing,")
    assert len(text) < 400 and "s625" not in text and "k_n" not in text


def test_every_schema_error_is_reported_at_once_each_with_its_path():
    cfg = small()
    cfg["dem"]["contact"]["e"] = 1.3
    cfg["pulses"]["T_onn"] = 2.0
    cfg["series"]["cases"]["bad name"] = 5.0
    text = _refused(cfg, "3 errors in the config from my.yaml", source="my.yaml")
    lines = text.splitlines()
    assert len(lines) == 4
    assert lines[1].startswith("  dem.contact.e = 1.3 is greater than the maximum of 1 (restitution")
    assert lines[2].startswith("  pulses.T_onn = 2.0: unknown key")
    assert lines[3].startswith("  series.cases: key 'bad name' does not match")


def test_cross_field_errors_are_reported_at_once():
    cfg = small()
    cfg["series"]["intermittent"] = "nowhere"
    cfg["sweep"]["P_DEM"] = [4.0, 3.0]
    cfg["model"]["sigma_max"] = 0.1
    text = _refused(cfg, "3 errors in the config", "series.intermittent = 'nowhere'", "sweep.P_DEM", "model.sigma_max")
    assert len(text.splitlines()) == 4


def test_a_long_value_is_cut():
    cfg = small()
    cfg["sweep"]["P_DEM"] = [float(i) for i in range(200)]
    cfg["packing"]["seeds"] = "one, two"
    text = _refused(cfg, "packing.seeds = 'one, two' is not of type 'array'")
    assert len(text) < 600


def test_missing_sections_point_to_layering():
    text = _refused({"series": {"n_pulses": 5}}, "dem: missing, a required key (physics and numerics",
                    "series.cases: missing", "--configfile config/config.yaml my.yaml (config/README.md)")
    assert text.startswith("7 errors")


def test_yaml_float_pitfall_is_refused_as_a_wrong_type():
    """1e4 without a dot loads as the string '1e4' in YAML 1.1."""
    cfg = small()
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
    cfg = small()
    node = cfg
    for key in keys[:-1]:
        node = node[key]
    node[keys[-1]] = value
    _refused(copy.deepcopy(cfg), *fragments)


def test_case_names_must_be_file_name_safe():
    cfg = small()
    cfg["single"]["cases"] = {"5.5 pulses": 5.5}
    _refused(cfg, "single.cases: key '5.5 pulses' does not match")


# ----------------------------------------------------------------------------- layering
def paper():
    return yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())


def test_an_empty_mapping_replaces():
    base = paper()
    cfg = config.layer(base, {"series": {"cases": {}}, "fit": {}})
    assert cfg["series"] == {**base["series"], "cases": {}}   # series merged, its cases emptied
    assert cfg["fit"] == {}
    _refused(cfg, "series.cases = {} should be non-empty")
    tiny = yaml.safe_load((ROOT / "tests" / "tiny" / "config" / "config.yaml").read_text())
    reset = config.validate(config.layer(tiny, {"fit": {}}))["fit"]
    assert tiny["fit"]["n_bins"] == 200 and reset["n_bins"] == 400 and reset["profile"] is True   # schema defaults


@pytest.mark.parametrize("keys", [("series", "cases"), ("single", "cases"), ("tradeoff", "knobs"),
                                  ("tradeoff", "pulses", "amplitudes")], ids=".".join)
def test_a_mapping_of_named_entries_replaces(keys):
    entries = {"dt": {"values": [2.5e-4], "reference": 2.5e-4}} if keys[-1] == "knobs" else {"x1": 6.0}
    override = entries
    for key in reversed(keys):
        override = {key: override}
    node = config.layer(small(), override)
    for key in keys:
        node = node[key]
    assert node == entries


def test_other_mappings_merge_key_by_key():
    base = small()
    cfg = config.layer(base, {"dem": {"box": {"L_x": 8.0}}, "stress": {"regimes": {"jammed": "s45"}},
                              "pulses": {"rest": {"hold": 5}}})
    assert cfg["dem"]["box"] == {**base["dem"]["box"], "L_x": 8.0}
    assert cfg["dem"]["contact"] == base["dem"]["contact"]
    assert cfg["stress"]["regimes"] == {**base["stress"]["regimes"], "jammed": "s45"}   # fixed keys: merged
    assert cfg["pulses"]["rest"] == {**base["pulses"]["rest"], "hold": 5} and cfg["pulses"]["T_on"] == 2.0
    config.validate(cfg)


def test_lists_scalars_and_null_replace_and_new_keys_are_added():
    base = paper()
    cfg = config.layer(base, {"packing": {"seeds": [4]}, "sweep": {"P_DEM": [9.0, 10.0], "seeds": [4]},
                              "dem": {"contact": {"k_t": None}}, "tradeoff": small()["tradeoff"]})
    assert cfg["packing"]["seeds"] == [4] and cfg["sweep"]["P_DEM"] == [9.0, 10.0]
    assert cfg["dem"]["contact"]["k_t"] is None and cfg["dem"]["contact"]["k_n"] == 1.0e+4
    assert cfg["tradeoff"] == small()["tradeoff"] and "tradeoff" not in base
    assert config.layer(base, {}) == base


def test_layering_changes_neither_input():
    base, override = paper(), {"series": {"cases": {"a": 1.0}}, "dem": {"box": {"L_x": 8.0}}}
    before = copy.deepcopy((base, override))
    cfg = config.layer(base, override)
    cfg["dem"]["box"]["L_y"] = 1.0
    cfg["series"]["cases"]["b"] = 2.0
    assert (base, override) == before


def test_load_layers_files_in_order_and_names_them(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a.yaml").write_text("series: {n_pulses: 7, cases: {P120: 12.0, P1275: 12.75}}\n"
                                     "stress: {regimes: {jammed: P120, fluidized: P1275}}\n")
    (tmp_path / "b.yaml").write_text("series: {n_pulses: 9}\n")
    (tmp_path / "empty.yaml").write_text("# nothing\n")
    cfg = config.load(ROOT / "config" / "paper.yaml", "a.yaml", "b.yaml", "empty.yaml")
    assert cfg["series"]["n_pulses"] == 9 and cfg["series"]["cases"] == {"P120": 12.0, "P1275": 12.75}
    assert cfg["stress"]["regimes"] == {"jammed": "P120", "intermittent": "P1275", "fluidized": "P1275"}
    with pytest.raises(ConfigError) as info:
        config.load(ROOT / "config" / "paper.yaml", "a.yaml", overrides={"series": {"cases": {"z": -1.0}}})
    assert str(info.value).splitlines() == [
        f"1 error in the config from {ROOT / 'config' / 'paper.yaml'} + a.yaml + --config "
        f"(schema: src/grains/config.schema.yaml):",
        "  series.cases.z = -1.0 is less than the minimum of 0 (pulse amplitude P_DEM = sqrt(F / m g), >= 0)"]


def test_a_file_that_is_not_a_mapping_is_refused(tmp_path):
    (tmp_path / "list.yaml").write_text("- dem\n- packing\n")
    with pytest.raises(ConfigError, match="list.yaml: must hold a mapping of sections"):
        config.read(tmp_path / "list.yaml")
