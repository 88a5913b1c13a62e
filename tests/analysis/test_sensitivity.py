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
