"""From arrays of rest states to the datasets of Sec. IV.A: pressure maps, statistics, static observables.

* :func:`stress_maps`: coarse-grained stress maps averaged over x, (pulse, z, y), for Figs. 6(b), 7.
* :func:`mean_map`: the map averaged over rest states with its principal directions, Fig. 6(b).
* :func:`grain_statistics`: PDFs of the per-grain pressure Pi_i, C(n_p), increments dPi with their
  moments, PDFs and tail fits, and the AUC of rest-state observables, per outcome, Fig. 7
  (:func:`pressure_statistics` at any set of points).
* :func:`structure_statistics`: per-grain observables of the focal region (:mod:`structure`), force
  histograms, and their AUC.

Labelling (see :mod:`grains.analysis.increments`): coordinate ``pulse`` = n_p, the number of pulses
before the rest state; ``unjammed[n_p]`` is the outcome of pulse n_p, the one that led to rest state
n_p (-1: no pulse, n_p = 0). PDFs of rest-state quantities are split by the pulse that led to the
state; pairs (C, dPi) by the pulse between the two states, unjammed[n_p + 1]; AUCs score rest state
n_p against the outcome of the next pulse, unjammed[n_p + 1].
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from grains import units
from grains.analysis import pdf, principal, structure, tails
from grains.analysis.coarse_grain import Grid, x_averaged
from grains.analysis.correlation import successive_correlation
from grains.analysis.increments import increments, moments, outcome_between, split_by_outcome
from grains.analysis.prediction import roc_auc
from grains.dem.state import GrainState
from grains.io import boundary, plain, reduced

COMPONENTS = ("xx", "yy", "zz", "yz", "xz", "xy")  # Voigt order of the six independent components
_INDEX = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
OUTCOMES = ("jammed", "unjammed", "all")
STRESS = units.STRESS


def voigt(sigma) -> np.ndarray:
    """The six components (..., 6) of the symmetric part of sigma (..., 3, 3), order :data:`COMPONENTS`."""
    sigma = np.asarray(sigma, float)
    sym = 0.5 * (sigma + np.swapaxes(sigma, -1, -2))
    return np.stack([sym[..., a, b] for a, b in _INDEX], axis=-1)


def tensor(s6) -> np.ndarray:
    """The symmetric tensor (..., 3, 3) of six components (..., 6), order :data:`COMPONENTS`."""
    s6 = np.asarray(s6, float)
    out = np.empty(s6.shape[:-1] + (3, 3))
    for k, (a, b) in enumerate(_INDEX):
        out[..., a, b] = out[..., b, a] = s6[..., k]
    return out


def _outcome_attrs(long_name: str) -> dict:
    return {**plain(long_name), "flag_values": np.array([-1, 0, 1], "i1"),
            "flag_meanings": "no_pulse jammed unjammed"}


def stress_maps(x, radius, stress, unjammed, P_DEM: float, grid: Grid, width: float = 1.0,
                n_p=None) -> xr.Dataset:
    """Coarse-grained stress maps of rest states, averaged over x (Fig. 6(b)).

    Parameters
    ----------
    x : (pulse, grain, 3) grain centres of each rest state [d], inside the box of ``grid``.
    radius : (grain,) [d].
    stress : (pulse, grain, 3, 3) or (pulse, grain, 6) per-grain stress, compression positive [m g / d^2].
    unjammed : (pulse,) outcome of the pulse that led to each rest state (0, 1; -1 for none).
    P_DEM : pulse amplitude sqrt(F / m g) [1].
    grid : cells tiling the box; only its y and z cells are used (the map is averaged over x).
    width : kernel width w [d] (:mod:`grains.analysis.coarse_grain`).
    n_p : (pulse,) pulse numbers, default 0, 1, ...

    Returns a Dataset with ``sigma`` (pulse, z, y, component) [m g / d^2], ``Pi`` = its trace and the
    packing fraction ``phi`` (pulse, z, y) [1] from the same kernel.
    """
    x = np.asarray(x, float)
    stress = np.asarray(stress, float)
    s6 = voigt(stress) if stress.shape[-2:] == (3, 3) else stress
    n_pulse = x.shape[0]
    unjammed = np.asarray(unjammed)
    if unjammed.shape != (n_pulse,) or s6.shape[:2] != x.shape[:2]:
        raise ValueError(f"x {x.shape}, stress {stress.shape}, unjammed {unjammed.shape}: need "
                         "(pulse, grain, 3), (pulse, grain, 3, 3 or 6), (pulse,), same pulse, grain counts")
    volume = units.grain_volume(radius)
    v = np.broadcast_to(volume[:, None], s6.shape[:2] + (1,))
    moment = np.concatenate([volume[:, None] * s6, v], axis=-1)  # V sigma and V
    maps = np.stack([x_averaged(x[k], moment[k], grid, width) for k in range(n_pulse)])
    sigma, phi = maps[..., :6], maps[..., 6]
    n_p = np.arange(n_pulse) if n_p is None else np.asarray(n_p)
    space = ("pulse", "z", "y")
    return xr.Dataset(
        data_vars={
            "sigma": (space + ("component",), sigma,
                      reduced("coarse-grained stress, averaged over x", STRESS)),
            "Pi": (space, sigma[..., :3].sum(axis=-1),
                   reduced("local pressure Pi, trace of the stress tensor, at rest", STRESS)),
            "phi": (space, phi, reduced("coarse-grained packing fraction, averaged over x", "1")),
            "unjammed": ("pulse", unjammed.astype("i1"), _outcome_attrs("pulse n_p unjammed the packing")),
        },
        coords={
            "pulse": ("pulse", n_p, plain("pulse number n_p, pulses before the rest state")),
            "z": ("z", grid.centres(2), reduced("height above the bottom wall", units.LENGTH)),
            "y": ("y", grid.centres(1), reduced("transverse position y", units.LENGTH)),
            "component": ("component", np.array(COMPONENTS), plain("stress tensor component")),
            "P_DEM": ((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
            "width": ((), float(width), reduced("coarse-graining width w (Gaussian, cut off at 3 w)",
                                                units.LENGTH)),
            "L_x": ((), float(grid.upper[0] - grid.lower[0]),
                    reduced("box width averaged over", units.LENGTH)),
        },
    )


def mean_map(maps: xr.Dataset) -> xr.Dataset:
    """Pressure and stress averaged over rest states, with the principal directions of the mean
    tensor (Fig. 6(b)): the most compressive axis projected on (y, z), oriented by
    :func:`principal.align_signs`."""
    sigma = tensor(maps.sigma.mean("pulse").values)
    u, v = principal.align_signs(*principal.projected_direction(sigma))
    space = ("z", "y")
    return xr.Dataset(
        data_vars={
            "Pi": (space, maps.Pi.mean("pulse").values,
                   reduced("mean local pressure <Pi>, over x and rest states", STRESS)),
            "u_y": (space, u, plain("y component of the most compressive axis")),
            "u_z": (space, v, plain("z component of the most compressive axis")),
            "A": (space, principal.anisotropy(sigma), plain("stress anisotropy (s1 - s3) / (s1 + s2 + s3)")),
            "theta": (space, principal.angle_to_vertical(sigma),
                      plain("angle of the most compressive axis to the vertical", "degree")),
            "phi": (space, maps.phi.mean("pulse").values, plain("mean coarse-grained packing fraction")),
            "n_rest": ((), maps.sizes["pulse"], plain("number of rest states averaged")),
        },
        coords={name: maps[name] for name in ("z", "y", "P_DEM")},
    )


def _split3(values, outcome):
    jam, unjam = split_by_outcome(values, outcome)
    return jam, unjam, np.concatenate([jam, unjam])


def _pdf_vars(name, groups, bins, long_name, scale):
    edges = pdf.common_edges(*groups, bins=bins)
    inverse = "1" if scale == "1" else f"({scale})-1"
    dens = np.stack([pdf.density(g, edges) for g in groups])
    b = f"{name}_bin"
    centre = reduced(long_name, scale)
    return edges, {
        f"{name}_pdf": (("outcome", b), dens, reduced(f"probability density of {long_name}", inverse)),
        f"{name}_bin_bounds": ((b, "bound"), np.stack([edges[:-1], edges[1:]], axis=1),
                               boundary(centre, f"lower and upper edges of the {b} bins")),
    }, {b: (b, pdf.centres(edges), {**centre, "bounds": f"{name}_bin_bounds"})}


def _auc_vars(scores: dict, outcome_next, prefix=""):
    names = list(scores)
    res = np.array([roc_auc(scores[k], outcome_next) for k in names]).reshape(len(names), 2)
    dim = f"{prefix}observable"
    return {
        f"{prefix}AUC": (dim, res[:, 0], plain("ROC AUC of the rest state observable for the next pulse's "
                                                "outcome (0.5: no signature)")),
        f"{prefix}AUC_se": (dim, res[:, 1], plain("Hanley-McNeil standard error of the AUC")),
    }, {dim: (dim, np.array(names), plain("static observable of the rest state"))}


def _tail_vars(groups, quantile):
    fits = [tails.compare_tails(g, quantile, centre=float(np.mean(g)) if g.size else 0.0) for g in groups]
    stack = lambda attr: np.stack([getattr(f, attr) for f in fits])  # noqa: E731
    o, fam = ("outcome",), ("outcome", "family")
    vs = ("outcome", "family", "family_other")
    data = {
        "tail_threshold": (o, stack("threshold"), reduced("tail threshold u on |dPi - mean|", STRESS)),
        "tail_n": (o, stack("n"), plain("number of tail samples above u")),
        "tail_log_likelihood": (fam, stack("log_likelihood"), plain("maximum log-likelihood of the fit")),
        "tail_aic": (fam, stack("aic"), plain("Akaike information criterion of the tail fit")),
        "tail_bic": (fam, stack("bic"), plain("Bayesian information criterion of the tail fit")),
        "tail_scale_exponential": (o, stack("parameter")[:, 0],
                                   reduced("decay length l of the exponential tail", STRESS)),
        "tail_exponent_power_law": (o, stack("parameter")[:, 1], plain("exponent alpha of the power law")),
        "tail_width_gaussian": (o, stack("parameter")[:, 2], reduced("width s of the Gaussian tail", STRESS)),
        "tail_vuong": (vs, stack("vuong"), plain("Vuong statistic, > 0 favours family over family_other")),
        "tail_vuong_p": (vs, stack("p_value"), plain("two-sided p-value of the Vuong statistic")),
        "tail_selected": (o, np.array([f.selected for f in fits]), plain("tail family of smallest AIC")),
        "tail_quantile": ((), float(quantile), plain("quantile of |dPi - mean| above which tails fit")),
    }
    coords = {"family": ("family", np.array(tails.FAMILIES), plain("tail family")),
              "family_other": ("family_other", np.array(tails.FAMILIES), plain("tail family compared"))}
    return data, coords


def grain_pressure(stress) -> np.ndarray:
    """Pi_i = tr sigma_i, (..., grain) [m g / d^2], of per-grain stresses (..., grain, 3, 3) or
    (..., grain, 6) in the Voigt order of :data:`COMPONENTS` (the diagonal first)."""
    stress = np.asarray(stress, float)
    return np.trace(stress, axis1=-2, axis2=-1) if stress.shape[-2:] == (3, 3) else stress[..., :3].sum(axis=-1)


def grain_statistics(x, stress, unjammed, P_DEM: float, n_p=None, bins: int = 60, tail_quantile: float = 0.9,
                     focal_k: float = 2.0) -> xr.Dataset:
    """Statistics of the per-grain pressure of the rest states of one amplitude (Fig. 7), per outcome.

    Pi(r, n_p) is taken at the grains: Pi_i = tr sigma_i (:func:`grain_pressure`) of the Love-Weber stress
    over the grain's own volume (grains.analysis.stress), every grain counted once, rattlers (Pi_i = 0)
    included. The grains keep their identity, so C(n_p) (Eq. correl) is the Pearson coefficient over the
    grains of two successive states and dPi the change grain by grain. x (pulse, grain, 3) [d] and stress
    (pulse, grain, 6 or 3, 3) [m g / d^2] of rest states n_p (``n_p``, default 1..N); ``unjammed``
    (pulse,) the outcome of the pulse that led to each. The tail fits use every grain (neighbours'
    increments are correlated: read their evidence as optimistic). Scored by AUC for
    the next pulse's outcome: ``Pi_focal``, the mean Pi_i of the grains of the focal region
    (:func:`structure.focal_mask`, ``focal_k`` widths of the focused force), and ``Pi_sd``, the spread of
    Pi_i over the grains.
    """
    x = np.asarray(x, float)
    Pi = grain_pressure(stress)
    if Pi.shape != x.shape[:2]:
        raise ValueError(f"stress of shape {np.shape(stress)} for positions {x.shape}: need one tensor per grain "
                         "and rest state")
    scores = {"Pi_focal": np.array([Pi[p][structure.focal_mask(x[p], k=focal_k)].mean() for p in range(Pi.shape[0])]),
              "Pi_sd": Pi.std(axis=1)}
    n_p = np.arange(1, Pi.shape[0] + 1) if n_p is None else np.asarray(n_p)
    return pressure_statistics(Pi, unjammed, n_p, P_DEM, scores, bins=bins, tail_quantile=tail_quantile)


def pressure_statistics(Pi, unjammed, n_p, P_DEM: float, scores: dict, bins: int = 60,
                        tail_quantile: float = 0.9) -> xr.Dataset:
    """PDFs of Pi, C(n_p), the increments dPi with their moments, PDFs and tail fits, and the AUC of the
    ``scores`` (name: one value per rest state), per outcome (jammed, unjammed, all), of the pressures
    Pi (pulse, point) [m g / d^2] at the points of successive rest states n_p; ``unjammed`` (pulse,): the
    outcome of the pulse that led to each state. The tail fits use every point."""
    Pi, unjammed = np.asarray(Pi, float), np.asarray(unjammed)
    between = outcome_between(unjammed)
    _, data, coords = _pdf_vars("Pi", _split3(Pi, unjammed), bins, "local pressure Pi", STRESS)
    n_rest = [np.count_nonzero(unjammed == k) for k in (0, 1)] + [np.count_nonzero(unjammed >= 0)]
    C = successive_correlation(Pi)
    C_groups = _split3(C, between)
    dPi = increments(Pi)
    d_groups = _split3(dPi, between)
    _, d_data, d_coords = _pdf_vars("dPi", d_groups, bins, "pressure increment dPi", STRESS)
    t_data, t_coords = _tail_vars(_split3(dPi, between), tail_quantile)
    a_data, a_coords = _auc_vars({k: np.asarray(v)[:-1] for k, v in scores.items()}, between)
    o = ("outcome",)
    data.update(d_data, **t_data, **a_data)
    data.update({
        "n_rest": (o, np.array(n_rest), plain("number of rest states (split by the pulse that led to them)")),
        "n_points": ((), int(Pi.shape[1]), plain("number of points r per rest state")),
        "C": ("pair", C, plain("correlation coefficient C(n_p) of successive pressure fields, Eq. (correl)")),
        "unjammed_between": ("pair", between.astype("i1"),
                             _outcome_attrs("pulse n_p + 1, between rest states n_p and n_p + 1, unjammed")),
        "C_mean": (o, np.array([moments(g)[0] for g in C_groups]), plain("mean of C(n_p)")),
        "C_sd": (o, np.array([moments(g)[1] for g in C_groups]), plain("standard deviation of C(n_p)")),
        "n_pairs": (o, np.array([g.size for g in C_groups]), plain("number of pairs of successive states")),
        "dPi_mean": (o, np.array([moments(g)[0] for g in d_groups]),
                     reduced("mean pressure increment", STRESS)),
        "dPi_sd": (o, np.array([moments(g)[1] for g in d_groups]),
                   reduced("standard deviation of the pressure increments", STRESS)),
    })
    long_names = {"Pi_focal": "mean Pi of the focal spot", "Pi_sd": "spatial standard deviation of Pi"}
    for name, v in scores.items():
        data[name] = ("pulse", np.asarray(v, float), reduced(long_names.get(name, name), STRESS))
    coords.update(d_coords, **t_coords, **a_coords)
    coords.update({
        "outcome": ("outcome", np.array(OUTCOMES), plain("outcome of the pulse (jammed, unjammed, both)")),
        "pair": ("pair", np.asarray(n_p)[:-1], plain("pulse number n_p of the first state of the pair")),
        "pulse": ("pulse", np.asarray(n_p), plain("rest state n_p: pulses before it")),
        "P_DEM": ((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
    })
    return xr.Dataset(data, coords)


def structure_statistics(states: list[GrainState], unjammed, lower, upper, P_DEM: float, n_p=None,
                         bins: int = 40, focal_k: float = 2.0) -> xr.Dataset:
    """Static observables of the focal region per rest state (:data:`structure.OBSERVABLES`), histograms of
    the normal forces f_n / <f_n> of the whole packing split by the pulse that led to the state, and
    the AUC of each observable for the outcome of the next pulse."""
    unjammed = np.asarray(unjammed)
    if unjammed.shape != (len(states),):
        raise ValueError(f"unjammed of shape {unjammed.shape}: must be ({len(states)},), one per rest state")
    obs = [structure.observables(s, lower, upper, structure.focal_mask(s.x, k=focal_k)) for s in states]
    values = {k: np.array([o[k] for o in obs]) for k in structure.OBSERVABLES}
    forces = [structure.normalized_forces(s) for s in states]
    jam = [f for f, u in zip(forces, unjammed) if u == 0]
    unj = [f for f, u in zip(forces, unjammed) if u == 1]
    groups = [np.concatenate(g) if g else np.zeros(0) for g in (jam, unj, forces)]
    _, data, coords = _pdf_vars("f", groups, bins, "normalized normal force f_n / <f_n>", "1")
    a_data, a_coords = _auc_vars({k: v[:-1] for k, v in values.items()}, outcome_between(unjammed))
    data.update(a_data)
    for k, (long_name, scale) in structure.OBSERVABLES.items():
        attrs = plain(long_name, "degree") if scale == "degree" else reduced(long_name, scale)
        data[k] = ("pulse", values[k], attrs)
    data["unjammed"] = ("pulse", unjammed.astype("i1"), _outcome_attrs("pulse n_p unjammed the packing"))
    coords.update(a_coords)
    coords.update({
        "outcome": ("outcome", np.array(OUTCOMES), plain("outcome of the pulse (jammed, unjammed, both)")),
        "pulse": ("pulse", np.arange(len(states)) if n_p is None else np.asarray(n_p),
                  plain("pulse number n_p, pulses before the rest state")),
        "P_DEM": ((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
        "focal_k": ((), float(focal_k), plain("focal region: ellipsoid of k widths of the focused force")),
    })
    return xr.Dataset(data, coords)
