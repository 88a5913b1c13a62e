"""Stages from pulse-series files to the datasets of Figs. 6, 7 (grains.analysis.series): on synthetic
rest files (exact checks against the library) and on a real 6-pulse series of the ``settled`` packing."""

import numpy as np
import pytest

from grains import io
from grains.analysis import force_chains, maps, series
from grains.analysis.coarse_grain import Grid
from grains.analysis.rest_records import rest_contacts
from grains.dem.state import GrainState
from grains.pulses.series import series_stage
from tests.helpers import LOWER, SYNTH_DEM, UPPER, files_like, synthetic_series

# the settled fixture (tests/conftest.py): 250 grains in 6 x 6 x 16; P_DEM = 5 unjams it intermittently
DEM = {"grains": {"n": 250}, "box": {"L_x": 6.0, "L_y": 6.0, "L_z": 16.0}}
PULSES = {"T_on": 0.5, "min_off": 0.5, "rest": {"max_speed": 5.0e-2, "ke_per_grain": 1.0e-5, "max_time": 30.0}}


def test_maps_stage_is_the_library_map_on_the_whole_box_and_crops_without_edge_effects():
    """Region = whole box: the stage returns maps.stress_maps on the box grid (same arithmetic: exact).
    A smaller region is the same cells cut out (kernels still reflect at the walls, not at the cut)."""
    rest, summary = files_like()
    whole = series.stress_maps_stage(rest, summary, SYNTH_DEM, {"y_half": 5.0, "z_max": 12.0})
    x, radius, stress, unjammed, _ = synthetic_series(n_pulse=21, n_grain=400, seed=0, p_unjam=0.4)
    ref = maps.stress_maps(x[1:], radius, stress[1:], unjammed[1:], 10.0, Grid(LOWER, UPPER, 0.5), n_p=np.arange(1, 21))
    np.testing.assert_array_equal(whole.Pi.values, ref.Pi.values)
    np.testing.assert_array_equal(whole.unjammed.values, summary.unjammed.values)
    cut = series.stress_maps_stage(rest, summary, SYNTH_DEM, {"y_half": 2.0, "z_max": 6.0})
    assert float(cut.y.max()) <= 2.0 and float(cut.z.max()) <= 6.0
    np.testing.assert_array_equal(cut.Pi.values, whole.Pi.sel(y=cut.y, z=cut.z).values)


def test_maps_stage_refuses_a_sweep_and_misaligned_files():
    rest, summary = files_like(n_pulse=4)
    with pytest.raises(ValueError, match="constant-amplitude"):
        series.stress_maps_stage(rest, summary.assign_coords(P_DEM=("pulse", [1.0, 2.0, 3.0, 4.0])), SYNTH_DEM, {})
    with pytest.raises(ValueError, match="must be the same"):
        series.stress_maps_stage(rest, summary.isel(pulse=slice(0, 3)), SYNTH_DEM, {})


def test_statistics_stage_stacks_the_three_regimes_and_gives_each_back(regime_series, tmp_path):
    """Each regime of the stacked dataset, after a netCDF round trip, equals maps.grain_statistics of its
    rest states (values exactly; NaN where the library gives NaN, e.g. an AUC with one outcome missing)."""
    stats = series.pressure_statistics_stage(regime_series, {"bins": 30},
                                             {"jammed": "a", "intermittent": "b", "fluidized": "c"})
    assert stats.case.values.tolist() == ["a", "b", "c"]
    io.check_attributes(stats)
    back = io.read(io.write(stats, tmp_path / "stats.nc"))
    for regime in series.REGIMES:
        got = series.regime_statistics(back, regime)
        rest, summary = regime_series[regime]
        ref = maps.grain_statistics(rest.x_rest.values, rest.stress.values, summary.unjammed.values,
                                    float(summary.P_DEM[0]), n_p=rest.pulse.values, bins=30)
        for name in ref.data_vars:
            np.testing.assert_array_equal(got[name].values, ref[name].values, err_msg=name)
        np.testing.assert_array_equal(got.Pi_bin.values, ref.Pi_bin.values)
        assert float(got.P_DEM) == float(ref.P_DEM)


def test_statistics_stage_needs_all_regimes_with_common_pulses(regime_series):
    with pytest.raises(ValueError, match="missing"):
        series.pressure_statistics_stage({"jammed": regime_series["jammed"]}, {})
    short = {**regime_series, "fluidized": tuple(ds.isel(pulse=slice(0, 10)) for ds in regime_series["fluidized"])}
    with pytest.raises(ValueError, match="n_pulses"):
        series.pressure_statistics_stage(short, {})


@pytest.fixture(scope="module")
def real_series(settled):
    """6 pulses at P_DEM = 5 on the settled packing (~5 s): (summary, rest, last)."""
    return series_stage(settled.state().to_dataset(), DEM, PULSES, {"P_DEM": 5.0, "n_pulses": 6})


def test_real_series_maps_hold_the_grain_moments(real_series):
    """Whole box: sum_cells Pi L_x h_y h_z = sum_i V_i tr(sigma_i) per rest state (rel 1e-10: exact kernel
    masses); the default region spans the box in y and reaches the top grain; Pi > 0 at the bottom."""
    summary, rest, _ = real_series
    full = series.stress_maps_stage(rest, summary, DEM, {"z_max": 16.0})
    h_y, h_z = float(full.y[1] - full.y[0]), float(full.z[1] - full.z[0])
    V = 4.0 / 3.0 * np.pi * rest.radius.values ** 3
    moment = np.einsum("g,pg->p", V, rest.stress.sel(stress_component=["xx", "yy", "zz"]).sum("stress_component").values)
    np.testing.assert_allclose(full.Pi.sum(("z", "y")).values * 6.0 * h_y * h_z, moment, rtol=1e-10)
    region = series.stress_maps_stage(rest, summary, DEM, {})
    assert region.sizes["y"] == full.sizes["y"]
    assert float(region.z_max) >= float(rest.x_rest.sel(component="z").max())
    assert (region.Pi.isel(z=0).values > 0).all()


def test_real_series_structure_observables_and_chains(real_series):
    """Focal-region observables are physical (Z in [2, 8] grain-grain contacts, Pi > 0, A in [0, 1],
    theta in [0, 90], f_cv > 0); an AUC is NaN or in [0, 1]; the force PDFs integrate to 1 up to the
    forces beyond 6 <f_n> (at most 2 %); the contacts stored for the last rest state are those of the
    restart file, force for force; the chains are those of force_chains on the last state."""
    summary, rest, last = real_series
    st = series.structure_stage(rest, summary)
    assert st.sizes["pulse"] == 6 and st.observable.values.tolist() == ["Z", "Pi", "A", "theta", "f_cv"]
    assert (st.f_cv > 0).all()
    width = np.diff(series.FORCE_BINS)
    for pdf in st.force_pdf.values:
        if np.all(np.isfinite(pdf)):
            assert 0.98 <= np.sum(pdf * width) <= 1.0 + 1e-12
    i, j, f_n = rest_contacts(rest, rest.sizes["pulse"] - 1)
    final = GrainState.from_dataset(last)
    np.testing.assert_array_equal(i, final.contact_i)
    np.testing.assert_array_equal(j, final.contact_j)
    np.testing.assert_array_equal(f_n, force_chains.normal_forces(final))
    assert ((st.Z > 2) & (st.Z < 8)).all() and (st.Pi > 0).all() and (st.n_focal > 10).all()
    assert ((st.A >= 0) & (st.A <= 1)).all() and ((st.theta >= 0) & (st.theta <= 90)).all()
    auc = st.AUC.values
    assert np.all(np.isnan(auc) | ((auc >= 0) & (auc <= 1)))
    chains = series.force_chains_stage(last, DEM)
    ref = force_chains.chains_dataset(GrainState.from_dataset(last), 0.0, 0.5)
    np.testing.assert_array_equal(chains.f_n.values, ref.f_n.values)
    with pytest.raises(ValueError, match="grains.n"):
        series.force_chains_stage(last, {**DEM, "grains": {"n": 100}})
