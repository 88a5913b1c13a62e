"""grains.reproduction: a record's summary numbers with their 95 % half-widths, and the verdicts that hold a
rerun against them where the bits differ."""

import math
import shutil
import subprocess
import sys

import numpy as np
import pytest

from grains import io, reproduction
from grains.analysis.scan import wilson_interval
from grains.reproduction import Number, verdict
from tests.workflow.tiny import ROOT

RECORD = ROOT / "results" / "paper-scene"


def test_a_records_numbers_are_its_datasets():
    numbers = {n.name: n for n in reproduction.summary_numbers(RECORD)}
    for path in sorted(RECORD.glob("pulses/series/*/seed*_summary.nc")):
        ds = io.read(path)
        k, n = int(ds.unjammed.sum()), ds.sizes["pulse"]
        low, high = wilson_interval(k, n)
        number = numbers[f"series {path.parent.name} {path.name.split('_')[0]}: unjammed pulses"]
        assert number.value == k and number.half == pytest.approx(n * float(high - low) / 2)
    scan = io.read(RECORD / "scan" / "threshold.nc")
    assert numbers["scan: P_1/2"].value == float(scan.P_half)
    stats = io.read(RECORD / "statistics" / "pressure_statistics.nc").sel(regime="intermittent", outcome="unjammed")
    c = numbers[f"<C> intermittent ({stats.case.item()}), unjammed"]
    assert c.value == float(stats.C_mean)
    assert c.half == pytest.approx(1.96 * float(stats.C_sd) / math.sqrt(int(stats.n_pairs)))
    sweep = io.read(RECORD / "statistics" / "hysteresis.nc")
    assert numbers["sweep: P+"].value == float(sweep.P_plus) and numbers["sweep: P-"].value == float(sweep.P_minus)


def test_a_record_against_itself_is_identical_throughout():
    rows = reproduction.compare(RECORD, RECORD)
    assert rows and all(v == "identical" for *_, v in rows)
    assert reproduction.table(rows).splitlines()[-1].startswith(f"{len(rows)} identical, 0 consistent, 0 differs")


def test_the_verdict_is_a_test_of_two_independent_estimates():
    a = Number("x", 10.0, 0.3)
    assert verdict(a, Number("x", 10.0, 0.4)) == "identical"
    assert verdict(a, Number("x", 10.49, 0.4)) == "consistent"     # |d| = 0.49 <= hypot(0.3, 0.4) = 0.5
    assert verdict(a, Number("x", 10.51, 0.4)) == "differs"
    assert verdict(Number("x", math.nan, 0.1), Number("x", math.nan, 0.1)) == "identical"


def _series_with(folder, source, outcomes):
    ds = io.read(source).load()
    ds["unjammed"].values[:] = outcomes
    io.write(ds, folder / "pulses" / "series" / "P1325" / "seed1_summary.nc")


def test_a_rerun_with_other_outcomes_is_held_to_the_records_interval(tmp_path):
    """A record's 16-pulse series that unjams on 8; a rerun of the same statistics (7 of 16) is consistent,
    one unjamming on all 16 differs; a number the rerun lacks is missing."""
    source = RECORD / "pulses" / "series" / "P1325" / "seed1_summary.nc"
    n = io.read(source).sizes["pulse"]
    record, same, every = tmp_path / "record", tmp_path / "same", tmp_path / "every"
    _series_with(record, source, np.arange(n) % 2 == 0)
    shutil.copytree(RECORD / "scan", record / "scan")
    _series_with(same, source, np.arange(n) < 7)
    _series_with(every, source, np.ones(n, bool))
    name = "series P1325 seed1: unjammed pulses"
    rows = {row[0]: row[3] for row in reproduction.compare(record, same)}
    assert rows == {name: "consistent", "scan: P_1/2": "missing"}
    assert {row[0]: row[3] for row in reproduction.compare(record, every)}[name] == "differs"


def test_the_script_holds_a_run_against_its_record_and_refuses_a_config_without_one(tmp_path):
    script = [sys.executable, str(ROOT / "benchmarks" / "reproduce.py")]
    out = subprocess.run(script + ["--config", str(ROOT / "config" / "config.yaml"), "--results", str(RECORD)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[-1].endswith("0 differs, 0 missing")
    (tmp_path / "c.yaml").write_text("publish: {folder: results/nowhere}\n")
    out = subprocess.run(script + ["--config", str(ROOT / "config" / "config.yaml"), "--config", str(tmp_path / "c.yaml"),
                                   "--results", str(RECORD)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "publish.folder = results/nowhere" in out.stderr
