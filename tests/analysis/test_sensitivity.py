"""The sensitivity study's table (grains.analysis.sensitivity) and figure, on scans of chains drawn from
known curves: the shift of each variant from the config's own P_1/2, which ones move it, their cost."""

import json

import numpy as np
import pytest
import xarray as xr

from grains.analysis import scan, sensitivity
from grains.analysis.threshold import logistic

SCAN = {"P_DEM": [6.0, 18.0], "width": [0.05, 3.0], "half_width": 0.3, "level": 0.95}


def scanned(centre, rng, n=50, cpu=10.0):
    chains = [xr.Dataset({"P_DEM": ("pulse", np.full(n, P)), "unjammed": ("pulse", rng.random(n) < logistic(P, centre, 0.4))},
                         attrs={"seed": 1, "scan_round": r, "cost": json.dumps({"cpu_s": cpu})})
              for r, P in enumerate(np.round(centre + np.array([-0.75, -0.25, 0.25, 0.75]), 2))]
    return scan.threshold_stage(chains, SCAN)


def test_the_table_shifts_and_flags_the_variants_that_move_the_threshold(tmp_path):
    """The config's own at 13.2, a variant at the same curve (inside its interval: not moved) and one at 10.5
    (moved, by about -2.7); the pulses and CPU seconds are those of the chains (4 x 50, 4 x 10 s)."""
    from grains.figures import fig_sensitivity
    from tests.helpers import check_written

    rng = np.random.default_rng(3)
    thresholds = [scanned(13.2, rng), scanned(13.2, rng), scanned(10.5, rng)]
    labels = [{"variant": "base", "choice": "", "value": "base", "patch": {}, "label": "this config"},
              {"variant": "T_on-T5", "choice": "T_on", "value": "T5", "patch": {"pulses.T_on": 5.0}, "label": "T_on"},
              {"variant": "focus_height-z2.5", "choice": "focus_height", "value": "z2.5",
               "patch": {"dem.focus.z0": 2.5}, "label": "focus height"}]
    ds = sensitivity.sensitivity_stage(thresholds, labels, 0.3)
    assert ds.variant.values.tolist() == ["base", "T_on-T5", "focus_height-z2.5"]
    assert float(ds.P_half_shift[0]) == 0.0 and abs(float(ds.P_half_shift[2]) + 2.7) < 0.15
    assert ds.moved.values.tolist() == [False, False, True]
    assert ds.resolved.values.all() and ds.pulses.values.tolist() == [200] * 3
    np.testing.assert_allclose(ds.cpu_s, 40.0)
    assert json.loads(str(ds.patch.values[2])) == {"dem.focus.z0": 2.5}
    for name, var in ds.variables.items():
        assert "long_name" in var.attrs and "units" in var.attrs, name
    fig = fig_sensitivity.build(ds)
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["this config", "T_on = T5", "focus_height = z2.5"]
    assert ax.lines[0].get_xdata()[0] == pytest.approx(10.0)          # the paper's intermittent amplitude
    check_written(tmp_path, fig, "fig_sensitivity")


def test_the_statistics_are_taken_at_the_posterior_mean_on_the_scan_grid():
    """The amplitude of a variant's series: its threshold's posterior mean after the last round, rounded to
    the scan's resolution (13.36 -> 13.25 on a 0.25 grid, 13.4 -> 13.5); defined where the ML P_1/2 is not."""
    def threshold(mean):
        return xr.Dataset({"posterior_mean_after": ("scan_round", [12.0, mean]), "P_half": np.nan})

    assert sensitivity.intermittent_amplitude(threshold(13.36), 0.25) == 13.25
    assert sensitivity.intermittent_amplitude(threshold(13.4), 0.25) == 13.5
    assert sensitivity.intermittent_amplitude(threshold(8.9), 0.5) == 9.0


def test_the_statistics_table_sets_each_series_beside_its_variants_threshold():
    """Per-grain statistics of two series (one row per variant, jammed and unjammed columns): the values are
    those of the series, phi = unjamming rest states / all, the P_1/2 and moved flag those of the table."""
    from grains.analysis import maps

    rng = np.random.default_rng(5)
    thresholds = [scanned(13.2, rng), scanned(10.5, rng)]
    labels = [{"variant": "base", "choice": "", "value": "base", "patch": {}, "label": "this config"},
              {"variant": "pile_height-n4000", "choice": "pile_height", "value": "n4000",
               "patch": {"dem.grains.n": 4000}, "label": "pile"}]
    study = sensitivity.sensitivity_stage(thresholds, labels, 0.3)
    stats = {}
    for name, P, unjammed in (("base", 13.25, [1, 0, 1, 1, 0, 0]), ("pile_height-n4000", 10.5, [0, 1, 1, 1, 1, 0])):
        Pi = rng.gamma(2.0, 40.0, size=(6, 300))
        stats[name] = maps.pressure_statistics(Pi, np.array(unjammed), np.arange(1, 7), P, {}, bins=10)
    ds = sensitivity.moved_statistics_stage(study, stats)
    assert ds.variant.values.tolist() == ["base", "pile_height-n4000"]
    for name in stats:
        for var in ("C_mean", "C_sd", "n_pairs", "dPi_mean", "dPi_sd", "n_rest"):    # NaN where no pair has it
            np.testing.assert_array_equal(ds[var].sel(variant=name).values,
                                          stats[name][var].sel(outcome=["jammed", "unjammed"]).values)
    np.testing.assert_allclose(ds.phi, [3 / 6, 4 / 6])
    np.testing.assert_array_equal(ds.P_DEM, [13.25, 10.5])
    assert ds.moved.values.tolist() == [False, True]
    assert float(ds.P_half[1]) == float(study.P_half[1])
    for name, var in ds.variables.items():
        assert "long_name" in var.attrs and "units" in var.attrs, name
