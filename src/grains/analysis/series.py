"""Stages from the pulse-series files (:func:`grains.pulses.series.series_stage`; layout in :mod:`grains.analysis.rest_records`) to the small datasets
of Figs. 6 and 7 and the structural AUCs of Sec. IV.A.

Inputs, per constant-amplitude series: ``summary`` (per pulse: unjammed, P_DEM, ...), ``rest`` (per
pulse: x_rest, stress in Voigt order xx yy zz yz xz xy [m g / d^2], Z; radius) and ``last`` (the full
restart state of the last rest state, contacts included).

Labelling (:mod:`grains.analysis.maps`): rest state n_p is the packing after pulse n_p, so the rest
states of a series are n_p = 1..N, and ``unjammed[n_p]`` = summary.unjammed at pulse n_p. The packing
before the first pulse (n_p = 0) has no stress in the rest file and is left out.

* :func:`stress_maps_stage`: pressure maps (pulse, z, y) of the focal region (Fig. 6(b)).
* :func:`pressure_statistics_stage`: the statistics of the per-grain pressure
  (:func:`maps.grain_statistics`) for the jammed, intermittent and fluidized series, stacked along
  ``regime`` in one dataset (Fig. 7);
  :func:`regime_statistics` gives one regime back in the layout ``fig7_stats`` reads.
* :func:`force_chains_stage`: the force chains of the last rest state across x = 0 (Fig. 6(a)).
* :func:`structure_stage`: AUC of focal-region observables for the next pulse's outcome, from the
  per-grain data of the rest file (no contact list per rest state: the force histogram and f_cv are
  left out, and Z counts grain-grain contacts only).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from grains import io
from grains.analysis import maps, principal, structure
from grains.analysis.coarse_grain import Grid
from grains.analysis.force_chains import chains_dataset
from grains.analysis.increments import outcome_between
from grains.analysis.pdf import centres, density
from grains.analysis.rest_records import rest_arrays, rest_contacts
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import plain, reduced

REGIMES = ("jammed", "intermittent", "fluidized")  # Fig. 7(c): P_DEM = 9, 10, 11 in the paper
MAPS_DEFAULTS = {"spacing": 0.5, "width": 1.0}  # [d]; region: y_half, z_max [d] (default: box, packing top)
STATISTICS_DEFAULTS = {"bins": 60, "tail_quantile": 0.9, "phi_min": 0.3, "focal_k": 2.0}
CHAINS_DEFAULTS = {"x0": 0.0, "half_width": 0.5}  # [d]
BINS = ("Pi_bin", "dPi_bin")  # per-regime bin coordinates, stacked as "<bin>_centre" (regime, bin)


def stress_maps_stage(rest: xr.Dataset, summary: xr.Dataset, dem: dict, maps_cfg: dict) -> xr.Dataset:
    """Coarse-grained stress maps, averaged over x, of every rest state of a series (Fig. 6(b)).

    maps_cfg: ``spacing`` (cell size h [d], default 0.5), ``width`` (kernel width w [d], default 1),
    ``y_half`` (map |y| <= y_half [d], default the box half width) and ``z_max`` (map z <= z_max [d],
    default the top of the highest grain over the rest states). The kernel is computed on the whole box
    (its wall reflections need the walls) and the map cropped to the region afterwards.
    """
    cfg = {**MAPS_DEFAULTS, **maps_cfg}
    box = DEMParams.from_dict(dem).box
    x, stress, unjammed, P_DEM = rest_arrays(rest, summary, maps.COMPONENTS)
    radius = rest.radius.values
    grid = Grid(box.lower, box.upper, float(cfg["spacing"]))
    out = maps.stress_maps(x, radius, stress, unjammed, P_DEM, grid, width=float(cfg["width"]),
                           n_p=rest.pulse.values)
    y_half = float(cfg.get("y_half", 0.5 * box.L_y))
    z_max = float(cfg.get("z_max", np.max(x[..., 2] + radius[None, :])))
    out = out.isel(y=np.abs(out.y.values) <= y_half, z=out.z.values <= z_max)
    out = out.assign_coords(
        y_half=((), y_half, reduced("half width of the mapped region, |y| <= y_half", "d")),
        z_max=((), z_max, reduced("top of the mapped region, z <= z_max", "d")),
        spacing=((), grid.step(1), reduced("map cell size along y", "d")),
    )
    out.attrs.update(io.provenance({"dem": dem, "maps": maps_cfg}, title=f"Pressure maps at P_DEM = {P_DEM:g}"))
    return out


def pressure_statistics_stage(series_by_regime: dict[str, tuple[xr.Dataset, xr.Dataset]], statistics_cfg: dict,
                              cases: dict[str, str] | None = None) -> xr.Dataset:
    """Fig. 7: :func:`maps.grain_statistics` of the jammed, intermittent and fluidized series, stacked.

    series_by_regime: {regime: (rest, summary)} for each of :data:`REGIMES`; statistics_cfg: ``bins``,
    ``tail_quantile``, ``focal_k`` [1] (defaults :data:`STATISTICS_DEFAULTS`; ``phi_min`` concerns map
    cells, not grains); cases: {regime: series case name}, recorded in the ``case`` coordinate. The series
    must have the same pulse numbers. Each regime keeps its own bins, stored as ``Pi_bin_centre``,
    ``dPi_bin_centre`` (regime, bin); :func:`regime_statistics` restores one regime.
    """
    missing = [r for r in REGIMES if r not in series_by_regime]
    if missing:
        raise ValueError(f"series for regimes {missing} missing: need {list(REGIMES)}")
    pulses = {r: series_by_regime[r][0].pulse.values.tolist() for r in REGIMES}
    if any(p != pulses[REGIMES[0]] for p in pulses.values()):
        raise ValueError(f"pulse numbers differ between regimes ({ {r: len(p) for r, p in pulses.items()} } "
                         "rest states): series.n_pulses must be common")
    stats = [series_grain_statistics(*series_by_regime[r], statistics_cfg) for r in REGIMES]
    out = xr.concat(stats, dim="regime", data_vars="all", coords="different", compat="equals", join="exact")
    names = [(cases or {}).get(r, "") for r in REGIMES]
    out = out.assign_coords(regime=("regime", np.array(REGIMES), plain("regime of the series (Fig. 7(c))")),
                            case=("regime", np.array(names), plain("series case of the regime")))
    out.attrs = io.provenance({"statistics": statistics_cfg, "cases": cases or {}},
                              title="Statistics of the per-grain pressure, jammed / intermittent / fluidized")
    return out


def series_grain_statistics(rest: xr.Dataset, summary: xr.Dataset, statistics_cfg: dict) -> xr.Dataset:
    """:func:`maps.grain_statistics` of the rest states of one series (the per-grain Pi of Fig. 7), its bins
    kept as ``<bin>_centre`` variables so that series of other amplitudes stack; statistics_cfg as
    :func:`pressure_statistics_stage`'s."""
    cfg = {**STATISTICS_DEFAULTS, **statistics_cfg}
    x, stress, unjammed, P_DEM = rest_arrays(rest, summary, maps.COMPONENTS)
    s = maps.grain_statistics(x, stress, unjammed, P_DEM, n_p=rest.pulse.values, bins=int(cfg["bins"]),
                              tail_quantile=float(cfg["tail_quantile"]), focal_k=float(cfg["focal_k"]))
    for b in BINS:
        s[f"{b}_centre"] = (b, s[b].values, s[b].attrs)
        s = s.drop_vars(b)
    return s


def regime_statistics(stats: xr.Dataset, regime: str) -> xr.Dataset:
    """One regime of :func:`pressure_statistics_stage`, in the layout of :func:`maps.pressure_statistics`."""
    s = stats.sel(regime=regime)
    for b in BINS:
        centre = s[f"{b}_centre"]
        s = s.drop_vars(f"{b}_centre").assign_coords({b: (b, centre.values, centre.attrs)})
    return s


def force_chains_stage(last: xr.Dataset, dem: dict, chains_cfg: dict | None = None) -> xr.Dataset:
    """Fig. 6(a): contacts and grain sections of the last rest state of a series across x = x0.

    chains_cfg: ``x0`` [d] (default 0, the focal plane), ``half_width`` [d] of the contact slab (0.5).
    """
    cfg = {**CHAINS_DEFAULTS, **(chains_cfg or {})}
    state = GrainState.from_dataset(last)
    n = DEMParams.from_dict(dem).grains.n
    if state.x.shape[0] != n:
        raise ValueError(f"last state holds {state.x.shape[0]} grains, dem.grains.n = {n}: not the same scene")
    out = chains_dataset(state, float(cfg["x0"]), float(cfg["half_width"]))
    out.attrs.update(io.provenance({"dem": dem, "chains": chains_cfg or {}}, title="Force chains across x = x0"))
    return out


STRUCTURE = {  # name: (long_name, reduced units), from the per-grain data and contacts of the rest file
    "Z": ("mean grain-grain contact number of the focal grains (walls left out)", "1"),
    "Pi": structure.OBSERVABLES["Pi"],
    "A": structure.OBSERVABLES["A"],
    "theta": structure.OBSERVABLES["theta"],
    "f_cv": ("coefficient of variation of the normal forces of the contacts of the focal grains", "1"),
}
FORCE_BINS = np.linspace(0.0, 6.0, 31)   # f_n / <f_n> of one rest state  [1]


def structure_stage(rest: xr.Dataset, summary: xr.Dataset, structure_cfg: dict | None = None) -> xr.Dataset:
    """Sec. IV.A: do static observables of rest state n_p announce the outcome of pulse n_p + 1?

    Per rest state, over the focal grains (:func:`structure.focal_mask`, k = ``focal_k``, default 2):
    Z, Pi, A, theta of :data:`STRUCTURE`, and their ROC AUC (with Hanley-McNeil se) for the outcome
    unjammed[n_p + 1]; and the histogram of f_n / <f_n> over the focal contacts of the rest states
    before an unjamming and before a jammed pulse (the force histograms the paper compared).
    """
    k = float((structure_cfg or {}).get("focal_k", STATISTICS_DEFAULTS["focal_k"]))
    x, stress, unjammed, P_DEM = rest_arrays(rest, summary, maps.COMPONENTS)
    sigma = maps.tensor(stress)
    radius, Z = rest.radius.values, rest.Z.transpose("pulse", "grain").values
    values = {name: np.empty(x.shape[0]) for name in STRUCTURE}
    n_focal = np.empty(x.shape[0], np.int64)
    forces = []
    for p in range(x.shape[0]):
        mask = structure.focal_mask(x[p], k=k)
        n_focal[p] = mask.sum()
        t = structure.region_tensor(sigma[p], radius, mask) if mask.any() else np.full((3, 3), np.nan)
        values["Z"][p] = Z[p][mask].mean() if mask.any() else np.nan
        values["Pi"][p] = np.trace(t)
        values["A"][p] = principal.anisotropy(t)
        values["theta"][p] = principal.angle_to_vertical(t)
        i, j, f_n = rest_contacts(rest, p)
        f = f_n[(mask[i] | mask[j]) & (f_n > 0)]
        values["f_cv"][p] = f.std(ddof=1) / f.mean() if f.size > 1 else np.nan
        forces.append(f / f.mean() if f.size else f)
    outcome_next = outcome_between(unjammed)
    data, coords = maps._auc_vars({name: v[:-1] for name, v in values.items()}, outcome_next)
    pdf = [density(np.concatenate([forces[p] for p in range(len(outcome_next)) if outcome_next[p] == o] or
                                  [np.zeros(0)]), FORCE_BINS) for o in (0, 1)]
    data["force_pdf"] = (("next_outcome", "force_bin"), np.array(pdf),
                         plain("PDF of f_n / <f_n> over the focal contacts of the rest states before a pulse"))
    coords["next_outcome"] = ("next_outcome", np.array([0, 1], "i1"),
                              {**plain("outcome of the next pulse"), "flag_values": np.array([0, 1], "i1"),
                               "flag_meanings": "jammed unjammed"})
    coords["force_bin"] = ("force_bin", centres(FORCE_BINS), plain("normal force over its mean, f_n / <f_n>"))
    for name, (long_name, scale) in STRUCTURE.items():
        attrs = plain(long_name, "degree") if scale == "degree" else reduced(long_name, scale)
        data[name] = ("pulse", values[name], attrs)
    data["n_focal"] = ("pulse", n_focal, plain("grains in the focal region"))
    data["unjammed"] = ("pulse", unjammed, maps._outcome_attrs("pulse n_p unjammed the packing"))
    coords.update({
        "pulse": ("pulse", rest.pulse.values, rest.pulse.attrs),
        "P_DEM": ((), P_DEM, plain("pulse amplitude P_DEM = sqrt(F / m g)")),
        "focal_k": ((), k, plain("focal region: ellipsoid of k widths of the focused force")),
    })
    out = xr.Dataset(data, coords)
    out.attrs.update(io.provenance({"structure": structure_cfg or {}},
                                   title=f"Static observables and their AUC at P_DEM = {P_DEM:g}"))
    return out
