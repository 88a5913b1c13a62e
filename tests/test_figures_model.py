"""Figure builders of Figs. 1(b), 8 and the Sec. II.C forces run on small datasets and write files."""

import numpy as np
import pytest

from grains import acoustics
from grains.figures import fig1_profiles, fig8_model, fig_acoustic_forces, style
from grains.model import two_state as ts
from tests.helpers import check_written


@pytest.fixture(scope="module")
def model_data():
    rng = np.random.default_rng(0)
    return ts.constant_series(0.8, 100, ts.PAPER, rng, 2), ts.hysteresis_cycle(ts.PAPER, rng, 3, n_per_step=2)


def test_fig1_profiles(tmp_path):
    ds = acoustics.beam_profiles(n=101)
    check_written(tmp_path, fig1_profiles.build(ds), "fig1")


def test_fig8_model(tmp_path, model_data):
    series, cycle = model_data
    fig = fig8_model.build(series, cycle, sequence_realization=1, cycle_realization=2)
    check_written(tmp_path, fig, "fig8")


def test_forces_figure(tmp_path):
    fig = fig_acoustic_forces.build(acoustics.acoustic_forces(np.geomspace(1e5, 1.2e6, 5)))
    check_written(tmp_path, fig, "forces")


def test_pdf_is_deterministic(tmp_path, model_data):
    """Fixed metadata: the same data give the same PDF bytes."""
    series, cycle = model_data
    a = check_written(tmp_path / "a", fig8_model.build(series, cycle), "f")[0].read_bytes()
    b = check_written(tmp_path / "b", fig8_model.build(series, cycle), "f")[0].read_bytes()
    assert a == b


def test_label_uses_long_name_and_units():
    fig, ax = style.figure()
    ds = acoustics.acoustic_forces([1e6])
    style.label(ax, x=ds.P, y=ds.F_rad_mg)
    assert ax.get_xlabel() == "acoustic pressure amplitude at focus [$\\mathrm{Pa}$]"
    assert ax.get_ylabel().endswith("[$m\\,g$]")
