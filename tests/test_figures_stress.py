"""The builders of Figs. 6 and 7, one test each, on small synthetic datasets in the layout the workflow
feeds them (force_chains.chains_dataset and maps.mean_map for Fig. 6; the stacked statistics of
series.pressure_statistics_stage, one regime at a time, for Fig. 7; resolution.resolution_stage for
fig_resolution): the panels, their labels and titles, and the data on the axes."""

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection, QuadMesh

from grains.analysis import force_chains, maps, resolution, series
from grains.dem.state import GrainState
from grains.figures import fig6_chains, fig7_stats, fig_resolution
from tests.helpers import SYNTH_DEM, check_written, files_like


def _letters(ax):
    return [t.get_text() for t in ax.texts]


def _chains():
    """Four grains the plane x = 0 cuts (one off-centre, at x = 0.3: a section of radius 0.4) and two it
    misses; contacts 0-1, 0-2, 0-3 cross the slab |x| <= 0.5 with f_n = 2, 1, 0.5 [m g], contact 4-5 (the
    largest force, 3) lies beyond it."""
    x = np.array([[0, 0, 0.5], [0, 0, 1.5], [0, 1, 0.5], [0.3, -0.95, 0.5], [2, 0, 0.5], [3, 0, 0.5]], float)
    state = GrainState.at_rest(x, np.full(6, 0.5))
    i, j, f_n = np.array([0, 0, 0, 4]), np.array([1, 2, 3, 5]), np.array([2.0, 1.0, 0.5, 3.0])
    n = (x[i] - x[j]) / np.linalg.norm(x[i] - x[j], axis=1)[:, None]
    state.contact_i, state.contact_j = i, j
    state.contact_xi, state.contact_force = np.zeros((4, 3)), f_n[:, None] * n    # force on i by j
    return force_chains.chains_dataset(state)


def test_fig6_draws_the_chains_and_the_mean_pressure_map(tmp_path, regime_maps):
    """(a): one circle per grain section, one segment per contact of the slab from centre to centre,
    widths MAX_WIDTH f_n / max f_n, in the window of (b); (b): <Pi>(y, z) cell for cell, a colour bar,
    stress trajectories, P_DEM and the number of rest states in the title; both panels lettered; the files
    are written."""
    chains = _chains()
    mean = maps.mean_map(regime_maps["intermittent"])
    fig = fig6_chains.build(chains, mean)
    ax_a, ax_b = fig.axes
    (bar,) = ax_b.child_axes                              # the colour bar, an inset of (b)
    patches = [c for c in ax_a.collections if isinstance(c, PatchCollection)]
    assert len(patches) == 1 and len(patches[0].get_paths()) == chains.sizes["section"] == 4
    (segments,) = [c for c in ax_a.collections if isinstance(c, LineCollection)]
    ends = np.stack([np.stack([chains.y_i, chains.z_i], -1), np.stack([chains.y_j, chains.z_j], -1)], 1)
    np.testing.assert_array_equal(np.array(segments.get_segments()), ends)
    np.testing.assert_allclose(segments.get_linewidths(), fig6_chains.MAX_WIDTH * np.array([1.0, 0.5, 0.25]))
    assert ax_a.get_title(loc="right") == "plane $x$ = 0\none state"
    assert ax_a.get_xlim() == ax_b.get_xlim() and ax_a.get_ylim() == ax_b.get_ylim()
    (mesh,) = [c for c in ax_b.collections if isinstance(c, QuadMesh)]
    np.testing.assert_array_equal(np.asarray(mesh.get_array()).reshape(mean.Pi.shape), mean.Pi.values)
    streamlines = [c for c in ax_b.collections if isinstance(c, LineCollection)]
    assert streamlines and all(len(c.get_segments()) for c in streamlines)
    assert bar.get_ylabel() == "$\\langle\\Pi\\rangle$ [$m\\,g/d^2$]"
    fig.draw_without_rendering()                          # the bar is the height of the map, beside it
    box, bar_box = ax_b.get_position(), bar.get_position()
    assert np.isclose(bar_box.y0, box.y0) and np.isclose(bar_box.y1, box.y1) and bar_box.x0 > box.x1
    assert box.height > 0.5                               # the maps fill the canvas, less titles and labels
    assert ax_b.get_title(loc="right") == "$P_{DEM}$ = 10\n20 states"
    (b_letter,) = [t for t in ax_b.texts if t.get_text() == "(b)"]   # the letter clear of the title
    assert b_letter.get_window_extent().x1 < ax_b._right_title.get_window_extent().x0
    for ax, letter in ((ax_a, "(a)"), (ax_b, "(b)")):
        assert (ax.get_xlabel(), ax.get_ylabel()) == ("$y$ [$d$]", "$z$ [$d$]") and letter in _letters(ax)
    check_written(tmp_path, fig, "fig6")


def test_fig7_draws_the_pdfs_the_correlations_and_the_increment_pdfs(tmp_path, regime_series):
    """(a): the PDFs of Pi of the intermittent amplitude by outcome, counts in the legend; (b): C(n_p) of
    every pair, split by the pulse between the two maps (all finite); (c): 2 + 2 increment PDFs (jammed
    and fluidized all pairs, intermittent split by outcome) on a log axis, titled by P_DEM, empty bins
    left out; three panels lettered; the files are written."""
    stacked = series.pressure_statistics_stage(regime_series, {})
    jammed, intermittent, fluidized = (series.regime_statistics(stacked, r) for r in series.REGIMES)
    fig = fig7_stats.build(jammed, intermittent, fluidized)
    ax_a, ax_b, ax_c = fig.axes
    assert [line.get_label() for line in ax_a.get_lines()] == [
        f"{o} ({int(intermittent.n_rest.sel(outcome=o))})" for o in ("unjammed", "jammed")]
    for line, outcome in zip(ax_a.get_lines(), ("unjammed", "jammed")):
        np.testing.assert_array_equal(line.get_xdata(), intermittent.Pi_bin.values)
        np.testing.assert_array_equal(line.get_ydata(), intermittent.Pi_pdf.sel(outcome=outcome).values)
    assert ax_a.get_legend().get_title().get_text() == "$P_{DEM}$ = 10"
    assert np.isfinite(intermittent.C.values).all()
    split = intermittent.unjammed_between.values
    for points, flag in zip(ax_b.get_lines(), (1, 0)):
        np.testing.assert_array_equal(points.get_xdata(), intermittent.pair.values[split == flag])
        np.testing.assert_array_equal(points.get_ydata(), intermittent.C.values[split == flag])
    assert sum(len(points.get_xdata()) for points in ax_b.get_lines()) == intermittent.sizes["pair"]
    lines = ax_c.get_lines()
    assert len(lines) == 4 and ax_c.get_yscale() == "log"
    assert [line.get_label() for line in lines] == ["$P_{DEM}$ = 9", "$P_{DEM}$ = 11",
                                                     "$P_{DEM}$ = 10, unjammed", "$P_{DEM}$ = 10, jammed"]
    for line, (stats, outcome) in zip(lines, ((jammed, "all"), (fluidized, "all"), (intermittent, "unjammed"),
                                              (intermittent, "jammed"))):
        pdf = stats.dPi_pdf.sel(outcome=outcome).values
        np.testing.assert_array_equal(line.get_ydata(), np.where(pdf > 0, pdf, np.nan))
    labels = [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes]
    pdf = "PDF [$(m\\,g/d^2)^{-1}$]"
    assert labels == [("$\\Pi$ [$m\\,g/d^2$]", pdf), ("$n_p$", "$\\mathcal{C}(n_p)$"),
                      ("$\\delta\\Pi$ [$m\\,g/d^2$]", pdf)]
    means = [t.get_text() for t in ax_b.get_legend().get_texts()]   # (b) says which colour has which <C>
    assert [m.split(":")[0] for m in means] == ["unjammed", "jammed"]
    for text, outcome in zip(means, ("unjammed", "jammed")):
        assert f"{float(intermittent.C_mean.sel(outcome=outcome)):.3f}" in text
    fig.draw_without_rendering()
    for ax in fig.axes:                                   # each legend lies above all the data of its panel
        points = [np.column_stack([line.get_xdata(), line.get_ydata()]) for line in ax.get_lines()]
        top = max(np.nanmax(ax.transData.transform(xy)[:, 1]) for xy in points if np.isfinite(xy[:, 1]).any())
        assert ax.get_legend().get_window_extent().y0 > top
    assert all(letter in _letters(ax) for ax, letter in zip(fig.axes, ("(a)", "(b)", "(c)")))
    check_written(tmp_path, fig, "fig7")


def test_fig_resolution_draws_C_and_the_increments_against_the_width_with_the_paper_marks(tmp_path):
    """(a) <C>, (b) sd(dPi) by outcome: one line per outcome and field definition over the widths, the
    grain definition as one point at w = 0; the paper's values as horizontal marks labelled with their
    numbers (bands of +- sd(C) in (a)); (b) log-y; typeset labels, letters, one figure legend; files written."""
    rest, summary = files_like(n_pulse=10)
    ds = resolution.resolution_stage(rest, summary, SYNTH_DEM, {"widths": [0.5, 1.0, 2.0]})
    fig = fig_resolution.build(ds)
    ax_a, ax_b = fig.axes
    for ax, name in ((ax_a, "C_mean"), (ax_b, "dPi_sd")):
        drawn = {line.get_label(): line for line in ax.get_lines()}
        for outcome in ("unjammed", "jammed"):
            for definition in ("field", "x_averaged"):
                line = drawn[f"{definition}, {outcome}"]
                np.testing.assert_array_equal(line.get_xdata(), ds.width.values)
                np.testing.assert_array_equal(line.get_ydata(), ds[name].sel(definition=definition, outcome=outcome))
            point = drawn[f"grain, {outcome}"]
            assert list(point.get_xdata()) == [0.0]
            assert point.get_ydata()[0] == ds[name].sel(definition="grain", outcome=outcome).values[0]  # finite
        marks = sorted(line.get_ydata()[0] for line in ax.get_lines() if line.get_label() == "_paper")
        paper = fig_resolution.PAPER[name]
        expected = sorted(v[0] if isinstance(v, tuple) else v for v in paper.values())
        assert marks == expected
        texts = [t.get_text() for t in ax.texts]
        for outcome, value in paper.items():
            mean = value[0] if isinstance(value, tuple) else value
            assert any(t.startswith(f"paper, {outcome}: {mean:g}") for t in texts)
    assert len(ax_a.patches) == 2 and ax_b.get_yscale() == "log"
    assert ax_a.get_ylabel() == "$\\langle\\mathcal{C}\\rangle$"
    assert ax_b.get_ylabel() == "sd($\\delta\\Pi$) [$m\\,g/d^2$]"
    assert ax_a.get_xlabel() == ax_b.get_xlabel() == "coarse-graining width $w$ [$d$]"
    assert ax_a.get_title(loc="right") == "$P_{DEM}$ = 10"
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == ["per grain", "3-D field", "$x$-averaged",
                                                         "unjammed pulse", "jammed pulse"]
    assert all(letter in _letters(ax) for ax, letter in zip(fig.axes, ("(a)", "(b)")))
    check_written(tmp_path, fig, "fig_resolution")


def test_the_log_axis_of_the_increments_labels_one_two_five_as_plain_numbers():
    labels = [fig_resolution.one_two_five(v) for v in (1.0, 2.0, 3.0, 5.0, 7.0, 10.0, 20.0, 50.0, 60.0, 0.2, 0.0)]
    assert labels == ["1", "2", "", "5", "", "10", "20", "50", "", "0.2", ""]
