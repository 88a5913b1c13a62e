"""Datasets of Sec. IV.A: maps from rest states, their statistics, and the static observables."""

import numpy as np
import pytest
import xarray as xr

from grains import io
from grains.analysis import maps as M
from grains.analysis.coarse_grain import Grid
from grains.analysis.stress import grain_stress
from tests.helpers import LOWER, UPPER, synthetic_series


@pytest.fixture(scope="module")
def series_maps():
    x, radius, stress, unjammed, P_DEM = synthetic_series()
    return M.stress_maps(x, radius, stress, unjammed, P_DEM, Grid(LOWER, UPPER, 0.5), width=1.0)


def test_maps_integrate_to_the_grain_moments_and_round_trip(series_maps, tmp_path):
    """sum_cells Pi L_x h_y h_z = sum_i V_i tr(sigma_i) per rest state (exact kernel masses: 1e-12); the
    dataset names units and long_name everywhere and survives a netCDF round trip identically."""
    x, radius, stress, unjammed, _ = synthetic_series()
    volume = 4.0 / 3.0 * np.pi * radius**3
    expected = np.einsum("i,kiaa->k", volume, stress)
    h = 0.5 * 0.5
    got = series_maps.Pi.sum(("z", "y")).values * 6.0 * h
    assert np.allclose(got, expected, rtol=1e-12)
    io.check_attributes(series_maps)
    back = io.read(io.write(series_maps, tmp_path / "maps.nc"))
    xr.testing.assert_identical(back, series_maps)


def test_grain_statistics_split_by_the_pulse_between_states():
    """The synthetic grain stresses shift by +-0.5 I after a jammed (unjamming) pulse, so every Pi_i shifts
    by +-1.5: the increment means per outcome recover it (+- 0.05, four times the noise of the redrawn
    grains), unjamming pairs decorrelate more (C lower), PDFs integrate to 1 (rounding), AUCs lie in
    [0, 1], the points are the grains, and every variable has units and a long_name."""
    x, radius, stress, unjammed, P_DEM = synthetic_series()
    st = M.grain_statistics(x[1:], stress[1:], unjammed[1:], P_DEM, n_p=np.arange(1, x.shape[0]))
    io.check_attributes(st)
    mean = st.dPi_mean.to_series()
    assert mean["jammed"] == pytest.approx(1.5, abs=0.05)
    assert mean["unjammed"] == pytest.approx(-1.5, abs=0.05)
    assert st.C_mean.sel(outcome="unjammed") < st.C_mean.sel(outcome="jammed")
    between = unjammed[2:]
    assert np.array_equal(st.unjammed_between.values, between)
    assert int(st.n_pairs.sel(outcome="unjammed")) == between.sum() and int(st.n_points) == radius.size
    for name in ("Pi", "dPi"):
        width = np.diff(st[f"{name}_bin_bounds"].values, axis=1)[:, 0]
        assert np.allclose((st[f"{name}_pdf"] * width).sum(f"{name}_bin"), 1.0, atol=1e-12)
    assert set(st.tail_selected.values) <= {"exponential", "power_law", "gaussian", ""}
    assert np.all((st.AUC >= 0) & (st.AUC <= 1))


def test_grain_pressure_is_the_trace_in_both_layouts():
    """Pi_i = tr sigma_i from the 3 x 3 tensor and from its six Voigt components, the same to rounding."""
    s = np.random.default_rng(1).normal(size=(5, 7, 3, 3))
    np.testing.assert_allclose(M.grain_pressure(M.voigt(s)), np.trace(s, axis1=-2, axis2=-1), rtol=0, atol=1e-14)


def test_mean_map_has_unit_in_plane_directions_for_a_vertical_load(series_maps):
    """Hydrostatic plus noise: the mean map is built, its most compressive axis lies in [0, 90] degrees of
    the vertical and its projection has length <= 1 (a unit vector projected)."""
    mean = M.mean_map(series_maps)
    io.check_attributes(mean)
    assert np.all(np.hypot(mean.u_y, mean.u_z) <= 1 + 1e-12)
    assert np.all((mean.theta >= 0) & (mean.theta <= 90))


def test_voigt_round_trip():
    """tensor(voigt(s)) returns the symmetric part of s (exact)."""
    s = np.random.default_rng(0).normal(size=(4, 3, 3))
    assert np.allclose(M.tensor(M.voigt(s)), 0.5 * (s + np.swapaxes(s, 1, 2)), rtol=0, atol=1e-15)


def test_identical_rest_states_show_no_signature(settled):
    """The same packing repeated as every rest state: each observable takes one value, so AUC = 0.5 exactly
    (all ties) whatever the outcomes; force PDFs integrate to 1; the per-grain pressure of identical states
    correlates exactly (C = 1) and does not change (sd(dPi) = 0)."""
    state = settled.state()
    box = settled.params.box
    unjammed = np.array([-1, 1, 0, 1, 0, 0])
    st = M.structure_statistics([state] * 6, unjammed, box.lower, box.upper, P_DEM=10.0)
    io.check_attributes(st)
    assert np.all(st.AUC.values == 0.5)
    width = np.diff(st.f_bin_bounds.values, axis=1)[:, 0]
    assert np.allclose((st.f_pdf * width).sum("f_bin"), 1.0, atol=1e-12)
    sigma = grain_stress(state, box.lower, box.upper)
    same = M.grain_statistics(np.array([state.x] * 3), np.array([sigma] * 3), unjammed[:3], 10.0)
    np.testing.assert_allclose(same.C.values, 1.0, rtol=0, atol=1e-12)
    assert np.all(same.dPi_sd.sel(outcome=["jammed", "unjammed"]).values == 0.0)
