"""The model-fit figure built from the fit stage's dataset, with and without a sweep."""

import numpy as np

from grains.figures import fig_model_fit, style
from grains.model import dem_fit
from tests.helpers import FIT_CFG, check_written


def test_model_fit_figure_with_and_without_a_sweep(tmp_path, dem_like):
    """Two panels with a sweep (model lines on both branches), one without; parameter text on (a)."""
    summaries, sweeps = dem_like
    with style.context():
        fig = fig_model_fit.build(dem_fit.fit_stage(summaries, sweeps, FIT_CFG))
        check_written(tmp_path, fig, "fit")
        fig.draw_without_rendering()
    assert len(fig.axes) == 2 and "Sigma" in fig.axes[0].texts[0].get_text()
    for ax in fig.axes:  # each y label on the canvas and no taller than its axes
        label, box = ax.yaxis.label.get_window_extent(), ax.get_window_extent()
        assert fig.bbox.y0 <= label.y0 and label.y1 <= fig.bbox.y1 and label.height <= box.height
        assert ax.texts[-1].get_window_extent().y0 > box.y1      # the letter above the axes, off the data
    assert [t.get_text() for t in (ax.texts[-1] for ax in fig.axes)] == ["(a)", "(b)"]
    fig = fig_model_fit.build(dem_fit.fit_stage(summaries, [], FIT_CFG))
    assert len(fig.axes) == 1 and np.isfinite(float(fig.axes[0].get_xlim()[1]))
