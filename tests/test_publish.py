"""The committed result (grains.publish): copies with their sha256 and the run's code and config, and
stale() naming every way a folder differs from what the present code and config would make."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from grains import io, publish, stages
from grains.errors import FileError
from grains.io import plain


@pytest.fixture
def folder(tmp_path):
    src = tmp_path / "results"
    io.write(xr.Dataset({"a": ("n", np.arange(3.0), plain("a number"))}), src / "statistics" / "phi.nc")
    (src / "figures").mkdir()
    (src / "figures" / "fig.png").write_bytes(b"\x89PNG fake")
    out = src / "paper-scene"
    sources = [src / "statistics" / "phi.nc", src / "figures" / "fig.png"]
    targets = [out / "statistics" / "phi.nc", out / "figures" / "fig.png"]
    codes = {"stage:phi": "aaaa", "figure:fig": "bbbb"}
    config = {"dem": {"dt": 2.0e-3}}
    io.write(publish.publish(sources, targets, codes, config, out), out / publish.PROVENANCE)
    return out, codes, config


def test_a_fresh_copy_is_not_stale_and_its_record_names_every_file(folder):
    out, codes, config = folder
    assert publish.stale(out, codes, config) == []
    record = io.read(out / publish.PROVENANCE)
    assert record.file.values.tolist() == ["statistics/phi.nc", "figures/fig.png"]
    assert record.sha256.values[1] == publish.sha256(out / "figures" / "fig.png")
    assert io.read(out / "statistics" / "phi.nc").a.values.tolist() == [0.0, 1.0, 2.0]
    assert record.attrs["title"] == f"The committed result {out.as_posix()}"    # no publish.title in the config
    assert record.attrs["cpu_model"] and record.attrs["cpu_libm"]


def test_the_record_is_titled_after_its_config(tmp_path):
    config = {"publish": {"folder": "results/x", "title": "config/x.yaml: the x scene"}}
    assert publish.publish([], [], {}, config, tmp_path).attrs["title"] == "config/x.yaml: the x scene"


def test_every_difference_is_named(folder):
    out, codes, config = folder
    (out / "figures" / "fig.png").write_bytes(b"\x89PNG other")
    (out / "statistics" / "phi.nc").unlink()
    found = publish.stale(out, {"stage:phi": "cccc", "stage:new": "dddd"}, {"dem": {"dt": 5.0e-4}})
    assert found == ["stage:new: made by code absent, the present code is dddd",
                     "stage:phi: made by code aaaa, the present code is cccc",
                     "figure:fig: in the record, not a stage or figure of the present run",
                     "the config: the record's differs from the present config/config.yaml",
                     "statistics/phi.nc: in the record, missing from the folder",
                     "figures/fig.png: its bytes differ from the record's sha256"]


def test_a_folder_without_a_record_is_refused_by_name(tmp_path):
    with pytest.raises(FileError, match="provenance.nc: no such file"):
        publish.stale(tmp_path, {}, {})


def test_the_record_covers_what_the_default_run_makes_and_nothing_on_demand():
    """run_codes: the scan's stages and fig_scan exactly where the config scans, Movie 3's where it
    publishes, never the publisher itself, the export or the speed/accuracy study."""
    def names(config):
        return set(stages.run_codes(config))

    bare, full = names({}), names({"scan": {}, "publish": {}})
    scan = {"stage:scan-chain", "stage:scan-design", "stage:scan-threshold", "figure:fig_scan"}
    assert full - bare == scan | {"stage:movie-pulse", "stage:movie"}
    assert names({"scan": {}}) - bare == scan
    on_demand = {"stage:publish", "stage:export", "stage:tradeoff-packing", "stage:tradeoff-series",
                 "stage:tradeoff-collect", "figure:fig_tradeoff"}
    assert not full & on_demand
    assert {"stage:packing", "stage:pulse-series", "figure:fig7_stats"} <= bare
    figures = [n.removeprefix("figure:") for n in stages.run_codes({}) if n.startswith("figure:")]
    assert stages.main_figures({}) == figures


def test_the_record_names_the_commit_whatever_its_own_folder_holds(tmp_path, monkeypatch, caplog):
    """The published folder's own files do not make the checkout dirty (Snakemake deletes them before the job,
    the copies change them): the record's source is checkout_state(folder); from a checkout dirty elsewhere, a
    warning says the record names no commit."""
    src, out = tmp_path / "fig.png", tmp_path / "paper-scene"
    src.write_bytes(b"\x89PNG fake")
    target = out / "figures" / "fig.png"
    asked = []
    monkeypatch.setattr(publish, "checkout_state", lambda folder: asked.append(folder) or "abc1234")
    record = publish.publish([src], [target], {"figure:fig": "bbbb"}, {}, out)
    assert "git abc1234)" in record.attrs["source"] and asked == [out]
    monkeypatch.setattr(publish, "checkout_state", lambda folder: "abc1234-dirty")
    with caplog.at_level("WARNING", logger="grains"):
        publish.publish([src], [target], {"figure:fig": "bbbb"}, {}, out)
    assert "uncommitted changes" in caplog.text


def test_checkout_state_leaves_the_folder_out():
    """In this checkout: the commit is io.git_describe's; with the whole checkout left out nothing can be
    dirty, and outside a checkout the state is unknown."""
    root = Path(__file__).parents[1]
    assert publish.checkout_state(root) == io.git_describe().removesuffix("-dirty") != "unknown"
    assert publish.checkout_state("/") == "unknown"          # not inside the checkout
