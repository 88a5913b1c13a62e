"""C(n_p) and the increments dPi against the definition of Pi(r, n_p) and its coarse-graining width
(Sec. IV.A, Fig. 7): which definition gives the paper's <C> and sd(dPi)?

The paper's Pi(r, n_p) is the trace of the stress tensor at a point r of the packing at rest; only its
Fig. 6(b) averages over x. Three definitions [m g / d^2], compression positive as in the maps:

* ``grain``: Pi_i = tr sigma_i of the per-grain Love-Weber stress (:mod:`grains.analysis.stress`); the
  points r are the grains, which keep their identity from one rest state to the next, so C(n_p) is
  taken over grains and dPi grain by grain. It does not depend on the width (its values are repeated
  along ``width``). It is the stress inside the solid: its mean is that of the fields over the packing
  fraction, about 1.6 times larger.
* ``field``: tr sigma(r) of the 3-D coarse-grained field (:func:`coarse_grain.field`) at width w.
* ``x_averaged``: its average over x (:func:`coarse_grain.x_averaged`, Fig. 6(b)); at the maps'
  width and spacing, the maps of :func:`maps.stress_maps` (Fig. 6(b)) and their C, dPi.

Choices:

* Cells: the box tiled with spacing h(w) = min(w, spacing), ``spacing`` the maps' (0.5 d): a cell no
  wider than the kernel, and no finer than needed where the kernel is wider than the maps' cells.
  Cell averages are exact integrals of the kernel, so h = w samples it without aliasing.
* Points r inside the packing: the cells whose packing fraction, coarse-grained on the same cells with
  the maps' width w_ref (1 d) rather than w, is at least ``phi_min`` in every rest state of the series,
  (3-D for ``field``, averaged over x for ``x_averaged``).
  With w_ref fixed, the region of space is the same at every width and a change of w changes the
  smoothing only; at w < d it includes the voids between grains, where Pi falls towards 0.
* Per pair of successive rest states (its outcome: :func:`increments.outcome_between`): C over the
  points, and the mean, sd and count of dPi; <C> and sd(C) by outcome from the pairs' C, the mean and
  sd of dPi by outcome pooled exactly from the pairs' (:func:`pooled`).

Cost: the fields are made one rest state at a time and only the previous state's points are kept, so
memory is one field (plus :func:`coarse_grain.field`'s n nx ny operand: 200 MB for 7,500 grains at
0.25 d in the paper's 10 x 20 x 50 d box, 640,000 cells). Each grid costs one pass for its region and
one per width: about 1 s a state at 0.25 d and 0.2 s at 0.5 d for 7,500 grains, i.e. some 10 min for
the default widths over 200 rest states; the x-averaged maps and the grains take a few seconds.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis import maps
from grains.analysis.coarse_grain import Grid, field, x_averaged
from grains.analysis.correlation import successive_correlation
from grains.analysis.increments import increments, moments, outcome_between, split_by_outcome
from grains.analysis.rest_records import rest_arrays
from grains.dem.params import DEMParams
from grains.io import plain, reduced

LOG = logging.getLogger("grains")
DEFINITIONS = ("grain", "field", "x_averaged")
DEFAULTS = {"widths": (0.25, 0.5, 1.0, 2.0), "spacing": 0.5, "reference_width": 1.0, "phi_min": 0.3}  # [d], [1]
_KERNEL = {"field": field, "x_averaged": x_averaged}


def cell_spacing(width: float, spacing: float) -> float:
    """The cell size h(w) = min(w, spacing) of the grid of width w [d]."""
    return min(float(width), float(spacing))


def region(definition: str, x, volume, grid: Grid, reference_width: float, phi_min: float) -> np.ndarray:
    """Cells inside the packing in every rest state: packing fraction at ``reference_width`` [d] >= phi_min.

    x (pulse, grain, 3) [d]; volume (grain,) [d^3]. A mask (nx, ny, nz) for ``field``, (nz, ny) for
    ``x_averaged``.
    """
    kernel = _KERNEL[definition]
    inside = None
    for x_p in np.asarray(x, float):
        here = kernel(x_p, volume, grid, reference_width) >= phi_min
        inside = here if inside is None else inside & here
    return inside


def pressures(definition: str, x, Pi_grain, volume, grid: Grid | None = None, width: float | None = None,
              inside=None) -> Iterator[np.ndarray]:
    """Pi at the points r of each rest state in turn, one 1-D array a state [m g / d^2].

    ``grain``: Pi_grain (pulse, grain) itself. ``field``, ``x_averaged``: the coarse-grained trace at
    ``width`` on the cells of ``grid`` where ``inside`` (:func:`region`) holds, made when asked for.
    """
    if definition == "grain":
        yield from np.asarray(Pi_grain, float)
        return
    kernel = _KERNEL[definition]
    volume = np.asarray(volume, float)
    for x_p, Pi_p in zip(np.asarray(x, float), np.asarray(Pi_grain, float)):
        yield kernel(x_p, volume * Pi_p, grid, width)[inside]


def pooled(n, mean, sd) -> tuple[float, float]:
    """Mean and sd (ddof = 1) of the union of groups of n values with means ``mean`` and sds ``sd``:
    sum (n - 1) s^2 + sum n (m - M)^2 over N - 1, exactly those of the values pooled. NaN if N < 2."""
    n, mean, sd = (np.asarray(a, float) for a in (n, mean, sd))
    total = n.sum()
    if total < 2:
        return np.nan, np.nan
    grand = float((n * mean).sum() / total)
    square = ((n - 1.0) * np.where(n > 1, sd, 0.0) ** 2).sum() + (n * (mean - grand) ** 2).sum()
    return grand, float(np.sqrt(square / (total - 1.0)))


def pair_statistics(states: Iterable[np.ndarray], between) -> dict:
    """C, dPi moments and the mean Pi of a stream of rest states, keeping two states at a time.

    states: Pi at the same points of each rest state in order (:func:`pressures`); between (pair,): the
    outcome of the pulse between states n_p and n_p + 1 (0, 1; -1: left out of both groups). Returns
    ``C`` (pair,), ``C_mean``, ``C_sd``, ``dPi_mean``, ``dPi_sd`` (outcome,) for jammed, unjammed and
    both (:data:`maps.OUTCOMES`), ``Pi_mean`` over points and states, ``n_points``.
    """
    between = np.asarray(between)
    C, d_n, d_mean, d_sd = [], [], [], []
    previous, total, count = None, 0.0, 0
    for Pi in states:
        total, count = total + float(Pi.sum()), count + Pi.size
        if previous is not None:
            pair = np.stack([previous, Pi])
            C.append(successive_correlation(pair)[0])
            m, s = moments(increments(pair)[0])
            d_n.append(Pi.size)
            d_mean.append(m)
            d_sd.append(s)
        previous = Pi
    C = np.array(C)
    if C.shape != between.shape:
        raise ValueError(f"{C.size} pairs of rest states, {between.size} outcomes between them: must be equal")
    per_pair = np.stack([C, d_n, d_mean, d_sd], axis=1) if C.size else np.zeros((0, 4))
    jam, unjam = (g.reshape(-1, 4) for g in split_by_outcome(per_pair, between))
    groups = (jam, unjam, np.concatenate([jam, unjam]))
    return {
        "C": C,
        "C_mean": np.array([moments(g[:, 0])[0] for g in groups]),
        "C_sd": np.array([moments(g[:, 0])[1] for g in groups]),
        **dict(zip(("dPi_mean", "dPi_sd"), np.array([pooled(*g[:, 1:].T) for g in groups]).T)),
        "Pi_mean": total / count if count else np.nan,
        "n_points": int(previous.size) if previous is not None else 0,
    }


def resolution(x, radius, stress, unjammed, P_DEM: float, lower, upper, widths=DEFAULTS["widths"],
               spacing: float = DEFAULTS["spacing"], reference_width: float = DEFAULTS["reference_width"],
               phi_min: float = DEFAULTS["phi_min"], n_p=None) -> xr.Dataset:
    """C(n_p), <C>, sd(C), mean and sd of dPi by outcome, and <Pi>, for each definition and width.

    x (pulse, grain, 3) [d] and stress (pulse, grain, 3, 3 or 6) [m g / d^2] of the rest states, inside
    the box [lower, upper] [d]; radius (grain,) [d]; unjammed (pulse,): outcome of the pulse that led to
    each state (0, 1; -1 none); widths w [d]; spacing [d], reference_width w_ref [d], phi_min [1]: the
    cells and the region of the module docstring; n_p (pulse,) pulse numbers, default 0, 1, ...
    """
    x = np.asarray(x, float)
    Pi_grain = maps.grain_pressure(stress)
    unjammed = np.asarray(unjammed)
    if Pi_grain.shape != x.shape[:2] or unjammed.shape != x.shape[:1]:
        raise ValueError(f"x {x.shape}, stress {np.shape(stress)}, unjammed {unjammed.shape}: need "
                         "(pulse, grain, 3), (pulse, grain, 3, 3 or 6), (pulse,), same pulse, grain counts")
    widths = np.array([float(w) for w in widths])
    volume = units.grain_volume(radius)
    between = outcome_between(unjammed)
    grain = pair_statistics(pressures("grain", x, Pi_grain, volume), between)
    rows = {"grain": [grain] * widths.size, "field": [], "x_averaged": []}
    regions = {}
    for w in widths:
        grid = Grid(tuple(lower), tuple(upper), cell_spacing(w, spacing))
        for definition in ("field", "x_averaged"):
            key = (definition, grid.spacing)
            if key not in regions:
                regions[key] = region(definition, x, volume, grid, reference_width, phi_min)
            stats = pair_statistics(pressures(definition, x, Pi_grain, volume, grid, w, regions[key]), between)
            rows[definition].append(stats)
            LOG.info("%s at w = %g d (cells %g d, %d inside): <C> = %.4f, sd(dPi) = %.3g m g/d^2", definition, w,
                     grid.spacing, stats["n_points"], stats["C_mean"][2], stats["dPi_sd"][2])

    def table(name):
        return np.array([[r[name] for r in rows[d]] for d in DEFINITIONS])

    by = ("definition", "width", "outcome")
    n_pairs = [np.count_nonzero(between == k) for k in (0, 1)] + [np.count_nonzero(between >= 0)]
    n_p = np.arange(x.shape[0]) if n_p is None else np.asarray(n_p)
    return xr.Dataset(
        data_vars={
            "C": (("definition", "width", "pair"), table("C"),
                  plain("correlation coefficient C(n_p) of successive rest states, Eq. (correl)")),
            "C_mean": (by, table("C_mean"), plain("mean of C(n_p) over the pairs")),
            "C_sd": (by, table("C_sd"), plain("standard deviation of C(n_p) over the pairs")),
            "dPi_mean": (by, table("dPi_mean"), reduced("mean pressure increment dPi", units.STRESS)),
            "dPi_sd": (by, table("dPi_sd"), reduced("standard deviation of the pressure increments dPi",
                                                   units.STRESS)),
            "Pi_mean": (by[:2], table("Pi_mean"), reduced("mean Pi over the points and rest states", units.STRESS)),
            "n_points": (by[:2], table("n_points"), plain("points r: grains, or cells inside the packing")),
            "n_pairs": ("outcome", np.array(n_pairs), plain("number of pairs of successive rest states")),
            "unjammed_between": ("pair", between.astype("i1"),
                                 maps._outcome_attrs("pulse n_p + 1, between rest states n_p and n_p + 1, "
                                                     "unjammed")),
        },
        coords={
            "definition": ("definition", np.array(DEFINITIONS),
                           plain("definition of Pi(r): per grain (independent of the width), 3-D field, "
                                 "field averaged over x")),
            "width": ("width", widths, reduced("coarse-graining width w (Gaussian, cut off at 3 w)", units.LENGTH)),
            "spacing": ("width", [cell_spacing(w, spacing) for w in widths],
                        reduced("cell size h = min(w, maps spacing) of the fields", units.LENGTH)),
            "outcome": ("outcome", np.array(maps.OUTCOMES), plain("outcome of the pulse between the two states")),
            "pair": ("pair", n_p[:-1], plain("pulse number n_p of the first state of the pair")),
            "P_DEM": ((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
            "reference_width": ((), float(reference_width),
                                reduced("width w_ref of the packing fraction that selects the cells", units.LENGTH)),
            "phi_min": ((), float(phi_min), plain("cells kept: packing fraction at w_ref >= phi_min in every state")),
        },
    )


def resolution_stage(rest: xr.Dataset, summary: xr.Dataset, dem: dict, resolution_cfg: dict) -> xr.Dataset:
    """:func:`resolution` of the rest states of one series (files of :mod:`grains.analysis.rest_records`).

    resolution_cfg: ``widths`` [d], ``spacing`` [d] and ``reference_width`` [d] (the maps' spacing and
    width), ``phi_min`` [1] (of the statistics); defaults :data:`DEFAULTS`.
    """
    cfg = {**DEFAULTS, **resolution_cfg}
    box = DEMParams.from_dict(dem).box
    x, stress, unjammed, P_DEM = rest_arrays(rest, summary, maps.COMPONENTS)
    out = resolution(x, rest.radius.values, stress, unjammed, P_DEM, box.lower, box.upper, cfg["widths"],
                     float(cfg["spacing"]), float(cfg["reference_width"]), float(cfg["phi_min"]),
                     n_p=rest.pulse.values)
    out.attrs.update(io.provenance({"dem": dem, "resolution": resolution_cfg},
                                   title=f"C and dPi against the definition of Pi at P_DEM = {P_DEM:g}"))
    return out
