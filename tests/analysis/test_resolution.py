"""C(n_p) and dPi against the definition of Pi and the width (grains.analysis.resolution, Sec. IV.A): exact
identities of the Pearson coefficient and of the increments under every definition, the pooled moments,
the identity <field>_x = x_averaged of coarse_grain.py, closed forms for independent per-grain pressures,
and the x-averaged definition at the maps' width against the Fig. 7 statistics."""

import numpy as np
import pytest

from grains.analysis import maps, resolution, series
from grains.analysis.coarse_grain import Grid
from grains.analysis.correlation import successive_correlation
from grains.analysis.increments import moments
from grains.units import grain_volume
from tests.helpers import LOWER, SYNTH_DEM, UPPER, files_like, synthetic_series

WIDTHS = (0.5, 1.0)
RTOL = 1e-12          # identities: rounding of sums over a few thousand cells


def _stats(x, radius, stress, unjammed, widths=WIDTHS, **kw):
    return resolution.resolution(x, radius, stress, unjammed, 10.0, LOWER, UPPER, widths, **kw)


def _series(n_pulse=4, n_grain=300, seed=0):
    x, radius, stress, unjammed, _ = synthetic_series(n_pulse=n_pulse, n_grain=n_grain, seed=seed)
    return x, radius, stress, unjammed


def test_identical_states_give_C_one_and_zero_increments_under_every_definition():
    """Eq. (correl): C = 1 for two identical rest states, and dPi = 0, per grain and for both fields at every
    width (two pairs of each outcome)."""
    x, radius, stress, _ = _series(n_pulse=5)
    unjammed = np.array([-1, 0, 1, 0, 1])
    x, stress = np.repeat(x[:1], 5, axis=0), np.repeat(stress[:1], 5, axis=0)
    out = _stats(x, radius, stress, unjammed)
    np.testing.assert_allclose(out.C.values, 1.0, rtol=0, atol=RTOL)
    for outcome in ("jammed", "unjammed", "all"):
        np.testing.assert_allclose(out.C_mean.sel(outcome=outcome), 1.0, rtol=0, atol=RTOL)
        assert (out.dPi_mean.sel(outcome=outcome) == 0).all() and (out.dPi_sd.sel(outcome=outcome) == 0).all()
    assert (out.n_points.sel(definition="grain") == radius.size).all()
    assert (out.n_points.sel(definition=["field", "x_averaged"]) > 0).all()


@pytest.mark.parametrize("definition", resolution.DEFINITIONS)
def test_scaling_a_state_leaves_C_and_scales_the_increments(definition):
    """Pi -> lambda Pi in one state (lambda = 1.7, the positions kept): C(n_p) is unchanged, and against the
    unscaled state itself dPi = (lambda - 1) Pi, so its mean and sd are (lambda - 1) times those of Pi."""
    x, radius, stress, _ = _series(n_pulse=2)
    x = np.repeat(x[:1], 2, axis=0)
    lam, unjammed, w = 1.7, np.array([-1, 0]), 1.0
    scaled = stress.copy()
    scaled[1] *= lam
    plain, stretched = (_stats(x, radius, s, unjammed, widths=(w,)).sel(definition=definition, width=w)
                        for s in (stress, scaled))
    np.testing.assert_allclose(stretched.C.values, plain.C.values, rtol=RTOL)
    twin = np.stack([stress[0], lam * stress[0]])
    out = _stats(x, radius, twin, unjammed, widths=(w,)).sel(definition=definition, width=w, outcome="jammed")
    grid = Grid(LOWER, UPPER, resolution.cell_spacing(w, resolution.DEFAULTS["spacing"]))
    volume = grain_volume(radius)
    inside = None if definition == "grain" else resolution.region(definition, x, volume, grid, 1.0, 0.3)
    Pi = next(resolution.pressures(definition, x, maps.grain_pressure(stress), volume, grid, w, inside))
    mean, sd = moments(Pi)
    np.testing.assert_allclose(out.C, 1.0, rtol=RTOL)
    np.testing.assert_allclose([out.dPi_mean, out.dPi_sd], [(lam - 1) * mean, (lam - 1) * sd], rtol=1e-10)


def test_per_grain_increments_of_known_shifts_pool_by_outcome():
    """Pi_i(n_p + 1) = Pi_i(n_p) + a_i(n_p), a known (a uniform shift plus a random one per grain): the
    grain definition's dPi by outcome has the mean and sd (ddof = 1) of the a of that outcome's pairs."""
    rng = np.random.default_rng(3)
    x, radius, stress, _ = _series(n_pulse=6, n_grain=400)
    unjammed = np.array([-1, 0, 1, 1, 0, 0])
    shifts = np.array([0.0, 0.5, -0.5, -0.5, 0.5, 0.5])[1:, None] + rng.normal(0, 0.3, (5, 400))
    Pi0 = maps.grain_pressure(stress[0])
    Pi = Pi0 + np.concatenate([np.zeros((1, 400)), np.cumsum(shifts, axis=0)])
    diagonal = np.zeros(stress.shape)
    diagonal[..., 0, 0] = Pi                                     # tr = Pi: only xx carries it
    out = _stats(x, radius, diagonal, unjammed).sel(definition="grain", width=WIDTHS[0])
    for outcome, flag in (("jammed", 0), ("unjammed", 1)):
        a = shifts[unjammed[1:] == flag].ravel()
        np.testing.assert_allclose([out.dPi_mean.sel(outcome=outcome), out.dPi_sd.sel(outcome=outcome)],
                                   moments(a), rtol=1e-10)
    np.testing.assert_allclose(out.dPi_sd.sel(outcome="all"), moments(shifts)[1], rtol=1e-10)


def test_pooled_moments_are_those_of_the_values_pooled():
    """Exact to rounding: sum (n - 1) s^2 + sum n (m - M)^2 over N - 1 is the sd of the union; a group of
    one value adds its mean only; fewer than 2 values in all: NaN."""
    rng = np.random.default_rng(1)
    groups = [rng.normal(k, 1 + k, size) for k, size in enumerate((5, 1, 40, 7))]
    stats = np.array([(g.size, *moments(g)) if g.size > 1 else (1, g[0], np.nan) for g in groups])
    np.testing.assert_allclose(resolution.pooled(*stats.T), moments(np.concatenate(groups)), rtol=1e-12)
    assert np.isnan(resolution.pooled([1], [2.0], [np.nan])).all()


def test_field_averaged_over_x_is_the_x_averaged_map_and_agrees_with_it_at_large_width():
    """coarse_grain.py: <sigma>_x = x_averaged at any width, so the field's Pi averaged over its x cells is
    the x-averaged Pi cell for cell (1e-12). At w = 4 L_x (a box 1 d wide) the 3-D field no longer varies
    along x and its C(n_p) is the x-averaged one within 1e-7 (measured 4e-9), while at w = L_x / 4 they
    differ by more than 1e-4 (measured 2e-3); the same cells are kept (phi_min = 0)."""
    x, radius, stress, unjammed = _series(n_pulse=5, n_grain=300)
    narrow_lo, narrow_hi = (-0.5, LOWER[1], LOWER[2]), (0.5, UPPER[1], UPPER[2])
    x = x.copy()
    x[..., 0] = np.clip(x[..., 0] / 6.0, -0.45, 0.45)
    grid, volume, Pi = Grid(narrow_lo, narrow_hi, 0.5), grain_volume(radius), maps.grain_pressure(stress)
    every = {"field": np.ones([grid.cells(a) for a in range(3)], bool),
             "x_averaged": np.ones((grid.cells(2), grid.cells(1)), bool)}
    fields = [resolution.pressures(d, x, Pi, volume, grid, 1.0, every[d]) for d in ("field", "x_averaged")]
    for full, flat in zip(*fields):
        along_x = full.reshape(every["field"].shape).mean(axis=0)          # (ny, nz)
        np.testing.assert_allclose(along_x.T.ravel(), flat, rtol=0, atol=RTOL * np.abs(flat).max())
    out = resolution.resolution(x, radius, stress, unjammed, 10.0, narrow_lo, narrow_hi, (0.25, 4.0), phi_min=0.0)
    gap = np.abs(out.C.sel(definition="field") - out.C.sel(definition="x_averaged")).max("pair")
    assert float(gap.sel(width=4.0)) < 1e-7 and float(gap.sel(width=0.25)) > 1e-4


def test_independent_random_grain_pressures_give_C_zero_and_sd_root_two():
    """Per-grain pressures drawn afresh in every state, i.i.d. N(mu, s^2): C(n_p) is a Pearson coefficient
    of n independent pairs, ~ N(0, 1/n), so <C> over P pairs is within 4 / sqrt(n P) of 0; dPi has
    sd sqrt(2) s, within 4 / sqrt(2 N) relative over the N = n P increments."""
    rng = np.random.default_rng(7)
    n, n_pulse, mu, s = 2000, 11, 40.0, 5.0
    x = np.repeat(rng.uniform(LOWER, UPPER, (1, n, 3)), n_pulse, axis=0)
    stress = np.zeros((n_pulse, n, 6))
    stress[..., 0] = rng.normal(mu, s, (n_pulse, n))
    unjammed = np.r_[-1, rng.integers(0, 2, n_pulse - 1)]
    out = _stats(x, np.full(n, 0.5), stress, unjammed, widths=(1.0,)).sel(definition="grain", width=1.0)
    pairs = n_pulse - 1
    assert abs(float(out.C_mean.sel(outcome="all"))) < 4.0 / np.sqrt(n * pairs)
    assert np.abs(out.C.values).max() < 4.5 / np.sqrt(n)
    assert float(out.dPi_sd.sel(outcome="all")) == pytest.approx(np.sqrt(2) * s, rel=4.0 / np.sqrt(2 * n * pairs))
    assert float(out.Pi_mean) == pytest.approx(mu, abs=4 * s / np.sqrt(n * n_pulse))


def test_the_grain_row_is_fig7_and_the_x_averaged_row_is_the_maps():
    """The stage on rest files: its grain row gives the C(n_p), <C>, sd(C) and dPi moments of Fig. 7's
    statistics (maps.grain_statistics), and its x_averaged row at w = stress.maps.width, h =
    stress.maps.spacing the C(n_p) of series.stress_maps_stage's maps over their cells with phi >= phi_min
    in every state, to rounding; every variable has units and a long_name."""
    rest, summary = files_like(n_pulse=8)
    out = resolution.resolution_stage(rest, summary, SYNTH_DEM, {"widths": [0.5, 1.0]})
    stats = maps.grain_statistics(rest.x_rest.values, rest.stress.values, summary.unjammed.values, 10.0)
    grain = out.sel(definition="grain", width=1.0)
    np.testing.assert_allclose(grain.C.values, stats.C.values, rtol=RTOL)
    for name in ("C_mean", "C_sd", "dPi_mean", "dPi_sd"):
        np.testing.assert_allclose(grain[name].values, stats[name].sel(outcome=grain.outcome).values, rtol=1e-9)
    assert int(grain.n_points) == int(stats.n_points)
    stage_maps = series.stress_maps_stage(rest, summary, SYNTH_DEM, {})
    inside = (stage_maps.phi.min("pulse") >= 0.3).values
    mine = out.sel(definition="x_averaged", width=1.0)
    np.testing.assert_allclose(mine.C.values, successive_correlation(stage_maps.Pi.values, inside), rtol=RTOL)
    assert int(mine.n_points) == int(inside.sum())
    for name, var in out.variables.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    assert out.attrs["title"].startswith("C and dPi") and "grains_source_hash" in out.attrs
    assert list(out.definition.values) == list(resolution.DEFINITIONS)
    np.testing.assert_array_equal(out.spacing.values, [0.5, 0.5])
