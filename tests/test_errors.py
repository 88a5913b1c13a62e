"""Every failure a user can cause ends a command-line stage with one line, ``grains STAGE: ...``,
naming the file or argument, what is wrong and what is expected, and exit status 2 (--debug shows the
traceback); a stage refuses an input of another kind or another scene before any step."""

import json
import os

import numpy as np
import pytest
import xarray as xr

from grains import cli, stages
from grains.errors import FileError
from tests.workflow.tiny import ROOT

TINY = ROOT / "tests" / "tiny" / "config" / "config.yaml"
TINY_DEM = {"grains": {"n": 250}, "box": {"L_x": 6.0, "L_y": 6.0, "L_z": 16.0}}


def one_line(capsys, argv):
    """Run the CLI; return (exit status, the one line it printed on stderr)."""
    status = cli.main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    return status, err[-1] if err else ""


def fake(path, variables, n=250, dem=None, **dims):
    """A netCDF at path holding ``variables`` (zeros over a grain axis of n), with provenance of dem."""
    ds = xr.Dataset({v: ("grain", np.zeros(n)) for v in variables})
    if dem is not None:
        ds.attrs["params"] = json.dumps({"dem": dem})
    ds.to_netcdf(path)
    return path


def test_a_text_file_a_truncated_file_and_a_missing_file(tmp_path, capsys):
    text = tmp_path / "notes.nc"
    text.write_text("not a netCDF file")
    status, line = one_line(capsys, ["export", str(text), str(tmp_path / "out.xyz")])
    assert status == 2 and line.startswith(f"grains export: {text}: not a readable netCDF-4 file")
    good = fake(tmp_path / "state.nc", ["x", "v", "radius", "contact_i"])
    truncated = tmp_path / "truncated.nc"
    truncated.write_bytes(good.read_bytes()[:1000])
    status, line = one_line(capsys, ["export", str(truncated), str(tmp_path / "out.xyz")])
    assert status == 2 and f"{truncated}: not a readable netCDF-4 file" in line and "expected a complete" in line
    status, line = one_line(capsys, ["export", str(tmp_path / "nope.nc"), str(tmp_path / "out.xyz")])
    assert status == 2 and line.endswith("nope.nc: no such file; expected a netCDF file written by the workflow")


def test_an_input_of_another_kind_is_named(tmp_path, capsys):
    """phi on a packing: the file holds a state, not a series summary."""
    packing = fake(tmp_path / "packing.nc", ["x", "v", "radius", "contact_i"])
    status, line = one_line(capsys, ["phi", str(packing), str(tmp_path / "phi.nc")])
    assert status == 2
    assert line == (f"grains phi: {packing}: holds a restartable state, not a series or sweep summary "
                    f"(*_summary.nc)")


def test_an_unknown_case_setting_or_amplitude_lists_the_entries(tmp_path, capsys):
    packing = fake(tmp_path / "packing.nc", ["x", "v", "radius", "contact_i"])
    status, line = one_line(capsys, ["single-pulse", "--config", str(TINY), "--case", "nope", str(packing),
                                     str(tmp_path / "out.nc")])
    assert status == 2
    assert line == ("grains single-pulse: --case 'nope': not an entry of single.cases in the config; expected "
                    "one of strong, weak")
    status, line = one_line(capsys, ["tradeoff-packing", "--config", str(TINY), "--setting", "dt9",
                                     str(tmp_path / "out.nc")])
    assert status == 2 and "--setting 'dt9': not an entry" in line and "base" in line


def test_a_file_name_the_stage_cannot_parse(tmp_path, capsys):
    sweep = fake(tmp_path / "my_sweep.nc", ["phi_step", "branch", "V_norm_mean"])
    status, line = one_line(capsys, ["hysteresis", str(sweep), str(tmp_path / "out.nc")])
    assert status == 2 and f"{sweep}: the file name must be seed<k>.nc or seed<k>_summary.nc" in line


def test_an_output_that_cannot_be_written_is_refused_before_the_stage_runs(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    sweep = fake(tmp_path / "seed1_summary.nc", ["phi_step", "branch", "V_norm_mean"])
    status, line = one_line(capsys, ["hysteresis", str(sweep), str(blocker / "sub" / "out.nc")])
    assert status == 2 and "out.nc: cannot be written" in line and "expected a path in a writable folder" in line


def test_a_missing_or_malformed_config(tmp_path, capsys):
    status, line = one_line(capsys, ["model", "--config", str(tmp_path / "none.yaml"), "a", "b", "c"])
    assert status == 2 and "none.yaml: no such file" in line
    bad = tmp_path / "bad.yaml"
    bad.write_text("dem: {grains: [1, 2}\n")
    status, line = one_line(capsys, ["model", "--config", str(bad), "a", "b", "c"])
    assert status == 2 and "bad.yaml: not valid YAML at line 1, column 20" in line


def test_a_repeated_config_is_layered_as_the_workflow_layers_it(tmp_path, capsys):
    """--config A --config B: B over A, as snakemake --configfile A B; a case only B names is found."""
    extra = tmp_path / "extra.yaml"
    extra.write_text("single:\n  cases: {extra: 2.5}\n")
    packing = fake(tmp_path / "packing.nc", ["x", "v", "radius", "contact_i"])
    status, line = one_line(capsys, ["single-pulse", "--config", str(TINY), "--config", str(extra), "--case",
                                     "weak", str(packing), str(tmp_path / "out.nc")])
    assert status == 2 and line == ("grains single-pulse: --case 'weak': not an entry of single.cases in the "
                                    "config; expected one of extra")


def test_debug_shows_the_traceback(tmp_path):
    """--debug re-raises, and for this call only: it once set GRAINS_DEBUG for the rest of the process,
    so every later workflow test's jobs ran in debug mode."""
    with pytest.raises(FileError, match="no such file"):
        cli.main(["--debug", "export", str(tmp_path / "nope.nc"), str(tmp_path / "out.xyz")])
    assert "GRAINS_DEBUG" not in os.environ


# ----------------------------------------------------------------------------- scenes
OTHER_BOX = {**TINY_DEM, "box": {"L_x": 6.0, "L_y": 12.0, "L_z": 16.0}}
STATE = ["x", "v", "radius", "contact_i"]


@pytest.mark.parametrize("stage, case", [("single-pulse", "weak"), ("pulse-series", "high"), ("sweep", None)])
def test_a_pulse_stage_refuses_a_packing_of_another_scene(tmp_path, stage, case):
    """Named by the first field that differs, with both values, before any step."""
    from grains import config

    cfg = config.load(TINY)
    packing = fake(tmp_path / "packing.nc", STATE, dem=OTHER_BOX)
    options = {"case": case, "seed": 1} if case else {"seed": 1}
    params = stages.stage(stage).params(cfg, **options)
    outputs = [tmp_path / f"{k}.nc" for k in stages.stage(stage).outputs]
    with pytest.raises(FileError, match=r"made with dem.box.L_y = 12.0, the config has 6.0"):
        stages.run(stage, {"packing": str(packing)}, outputs, params, options)
    with pytest.raises(FileError, match=r"holds 1000 grains, the config's scene dem.grains.n = 250"):
        stages.run(stage, {"packing": str(fake(tmp_path / "big.nc", STATE, n=1000))}, outputs, params, options)
    assert not any(p.exists() for p in outputs)


def test_stress_maps_refuse_rest_states_of_another_contact_law(tmp_path):
    from grains import config

    cfg = config.load(TINY)
    other = {**TINY_DEM, "contact": {"k_n": 2.0e4}}
    rest = fake(tmp_path / "seed1_rest.nc", ["x_rest", "stress", "radius", "n_contacts"], dem=other)
    summary = fake(tmp_path / "seed1_summary.nc", ["V", "unjammed", "P_DEM", "n_moved"], dem=TINY_DEM)
    with pytest.raises(FileError, match=r"seed1_rest.nc: made with dem.contact.k_n = 20000.0, the config has 10000.0"):
        stages.run("stress-maps", {"rest": str(rest), "summary": str(summary)}, [tmp_path / "maps.nc"],
                   stages.stage("stress-maps").params(cfg), {})


def test_deliberate_reuse_with_another_time_step_or_protocol_passes_the_scene_check(tmp_path):
    """A packing pulsed with another dt or T_on is of the same scene: the check compares grains, box,
    contact law and focus only."""
    from grains import inputs

    recorded = {**TINY_DEM, "numerics": {"dt": 2.0e-3}}
    packing = fake(tmp_path / "packing.nc", STATE, dem=recorded)
    assert inputs.read(packing, "state", TINY_DEM).sizes["grain"] == 250
