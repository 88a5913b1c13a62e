"""One dataset of cost and error for every setting of the speed/accuracy study and every quantity the
figures show, and the statistical knob (README "Speed against accuracy").

Quantities and how their error is measured (``QUANTITIES``):

* e, t_c: head-on collisions of the two smallest grains (the stiffest, lightest pair) integrated
  with the setting's dt and k_n at 64 entry phases (:mod:`grains.tradeoff.collision`), their means'
  relative error against the closed form of the damped spring: here the converged reference is
  exact. ``e_low``, ``e_high``: the smallest and largest rebound over the phases.
* phi_bulk, Z_mean, overlap_mean, bottom_share: the packing at rest (:mod:`grains.analysis.static`),
  relative error against the knob's reference setting.
* P_half: the unjamming threshold (:mod:`grains.analysis.threshold`) from short series at the
  configured amplitudes, absolute error in P_DEM; <C> (absolute) and the standard deviation of dPi
  (relative) from the series at ``tradeoff.pulses.stats``, against the knob's reference setting.

The statistical knob, the number N of pulses per amplitude, needs no new runs: :func:`pulse_statistics`
measures it on the main workflow's series (P_half from their first N pulses) and on the reference
series (standard errors of phi, <C> and sd(dPi) for N independent pulses).
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis.static import static_observables
from grains.analysis.threshold import unjamming_threshold
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.io import plain
from grains.tradeoff import knobs
from grains.tradeoff.collision import head_on

# name: (long name, unit, error kind, stage whose cost buys it)
QUANTITIES = {
    "e": ("restitution of the smallest pair", "1", "relative", "collision"),
    "t_c": ("contact time of the smallest pair", "sqrt(d/g)", "relative", "collision"),
    "phi_bulk": ("bulk packing fraction at rest", "1", "relative", "packing"),
    "Z_mean": ("mean coordination at rest", "1", "relative", "packing"),
    "overlap_mean": ("mean overlap / smaller radius at rest", "1", "relative", "packing"),
    "bottom_share": ("share of the weight on the bottom wall", "1", "relative", "packing"),
    "P_half": ("unjamming threshold P_DEM(phi = 1/2)", "1", "absolute", "pulses"),
    "C_mean": ("mean correlation <C> of successive pressure maps", "1", "absolute", "pulses"),
    "dPi_sd": ("standard deviation of the pressure increments dPi", units.STRESS, "relative", "pulses"),
}


def _cost(ds: xr.Dataset) -> dict:
    return json.loads(ds.attrs["cost"])


def _packing_values(ds: xr.Dataset, cfg: dict) -> dict:
    params = DEMParams.from_dict(cfg["dem"])
    values = static_observables(
        GrainState.from_dataset(ds), params.box.lower, params.box.upper, gravity=params.numerics.gravity
    )
    cost = _cost(ds)
    return {**values, "packing_cpu_s": cost["cpu_s"], "packing_grain_steps": cost["grain_steps"]}


def _collision_values(cfg: dict) -> dict:
    params = DEMParams.from_dict(cfg["dem"])
    hit = head_on(params.contact, params.numerics.dt, D=params.grains.d_min)
    return {
        "e": hit["e"],
        "e_low": hit["e_low"],
        "e_high": hit["e_high"],
        "t_c": hit["t_c"],
        "e_exact": hit["e_exact"],
        "t_c_exact": hit["t_c_exact"],
        "collision_steps": hit["steps"],
    }


def _pulse_values(runs: dict[str, xr.Dataset], stats: str, level: float) -> dict:
    amps = sorted(runs, key=lambda a: float(runs[a].P_DEM))
    P = [float(runs[a].P_DEM) for a in amps]
    k = [int(runs[a].unjammed.sum()) for a in amps]
    N = [runs[a].sizes["pulse"] for a in amps]
    th = unjamming_threshold(P, k, N, level=level)
    costs = [_cost(runs[a]) for a in amps]
    return {
        "P_half": th["P_half"],
        "P_half_low": th["low"],
        "P_half_high": th["high"],
        "C_mean": float(runs[stats].C.mean()),
        "dPi_sd": float(runs[stats].dPi_sd),
        "phi_stats": float(runs[stats].unjammed.mean()),
        "pulses_cpu_s": sum(c["cpu_s"] for c in costs),
        "pulses_grain_steps": sum(c["grain_steps"] for c in costs),
    }


def collect(
    config: dict, packings: dict[str, xr.Dataset], runs: dict[str, dict[str, xr.Dataset]]
) -> xr.Dataset:
    """Cost and error of every setting: packings {setting: packing}, runs {setting: {amplitude: series}}.

    One ``point`` per (knob, value), the reference configuration counted as a value of every knob
    (setting ``base``), so that each knob's points form one curve of error against cost; errors are
    measured against the knob's ``reference`` setting (the closed form for e and t_c).
    """
    tradeoff = config["tradeoff"]
    settings = knobs.settings(tradeoff)
    level = float(tradeoff["pulses"]["level"])
    rows = {}
    for s in settings:
        cfg = knobs.setting_config(config, s)
        row = _collision_values(cfg)
        if s in packings:
            row.update(_packing_values(packings[s], cfg))
        if s in runs:
            row.update(_pulse_values(runs[s], tradeoff["pulses"]["stats"], level))
        rows[s] = row
    points = []  # (knob, setting, value, reference setting)
    for knob in tradeoff["knobs"]:
        ref = knobs.reference_setting(tradeoff, knob, config)
        own = [(knob, s, v, ref) for s, (k, v) in settings.items() if k == knob]
        points += sorted(
            own + [(knob, knobs.BASE, knobs.reference_value(config, knob), ref)], key=lambda p: p[2]
        )
    columns = sorted({c for row in rows.values() for c in row})
    data = {
        c: ("point", np.array([rows[p[1]].get(c, np.nan) for p in points], float), _column_attrs(c))
        for c in columns
    }
    for q, (long_name, unit, kind, _) in QUANTITIES.items():
        if q not in columns:
            continue
        value = data[q][1]
        exact = f"{q}_exact" in columns
        target = data[f"{q}_exact"][1] if exact else np.array([rows[p[3]].get(q, np.nan) for p in points])
        err = np.abs(value - target)
        if kind == "relative":
            err = err / np.abs(target)
        data[f"{q}_error"] = (
            "point",
            err,
            plain(
                f"{kind} error of the {long_name} against "
                + ("the closed form" if exact else "the knob's reference")
            ),
        )
    return xr.Dataset(
        data,
        coords={
            "point": ("point", np.arange(len(points)), plain("point of the study: one (knob, value)")),
            "knob": ("point", np.array([p[0] for p in points]), plain("knob turned")),
            "setting": ("point", np.array([p[1] for p in points]), plain("setting: knob and index, or base")),
            "value": (
                "point",
                np.array([p[2] for p in points], float),
                plain("value of the knob (unit: knob_units)"),
            ),
            "knob_units": (
                "point",
                np.array([knobs.UNITS[p[0]] for p in points]),
                plain("unit of the knob's value"),
            ),
            "reference": (
                "point",
                np.array([p[3] for p in points]),
                plain("setting the errors are measured against"),
            ),
        },
    )


def _column_attrs(c: str) -> dict:
    if c in QUANTITIES:
        return {**plain(QUANTITIES[c][0], QUANTITIES[c][1])}
    base = c.rsplit("_", 1)[0] if c.endswith(("_exact", "_low", "_high")) else None
    if base in QUANTITIES:
        spread = base == "e"   # e_low, e_high: over the entry phases of the collision
        what = {
            "exact": "closed form",
            "low": "smallest over entry phases" if spread else "lower bound of the interval",
            "high": "largest over entry phases" if spread else "upper bound of the interval",
        }
        return plain(f"{QUANTITIES[base][0]}, {what[c.rsplit('_', 1)[1]]}", QUANTITIES[base][1])
    return {
        "phi_stats": plain("fraction of pulses that unjam at the statistics amplitude"),
        "collision_steps": plain("most time steps in contact of the head-on collisions"),
        "packing_cpu_s": plain("CPU time of the packing (rainfall and settling)", "s"),
        "packing_grain_steps": plain("grain-steps of the packing"),
        "pulses_cpu_s": plain("CPU time of the pulse series of the setting", "s"),
        "pulses_grain_steps": plain("grain-steps of the pulse series of the setting"),
        "overlap_max": plain("largest overlap / smaller radius at rest"),
    }[c]


# ------------------------------------------------------------------------------------------ N pulses
def pulse_statistics(
    main_summaries: dict[str, xr.Dataset],
    reference_runs: dict[str, xr.Dataset],
    stats: str,
    N_values,
    level: float = 0.95,
) -> xr.Dataset:
    """The statistical knob: how the number N of pulses per amplitude buys precision.

    P_half(N) and its interval from the first N pulses of the main workflow's series at every
    amplitude ``main_summaries`` {case: summary}; the binomial standard error of phi at the main
    amplitude whose phi is nearest 1/2; standard errors of <C> and sd(dPi) for N independent pulses
    from the spread in the reference series at ``stats`` (pulses in the
    intermittent regime are correlated over a few pulses, so these are lower bounds); the cost of N
    pulses per amplitude from the reference runs' CPU time per pulse.
    """
    cases = sorted(main_summaries, key=lambda c: float(main_summaries[c].P_DEM[0]))
    n_max = min(main_summaries[c].sizes["pulse"] for c in cases)
    N_values = [int(n) for n in N_values if int(n) <= n_max]
    if not N_values:
        raise ValueError(f"tradeoff.pulses.N: no value <= {n_max}, the pulses of the main series")
    P = [float(main_summaries[c].P_DEM[0]) for c in cases]
    th = [
        unjamming_threshold(
            P,
            [int(main_summaries[c].unjammed.values[:n].sum()) for c in cases],
            [n] * len(cases),
            level=level,
        )
        for n in N_values
    ]
    run = reference_runs[stats]
    phis = [float(main_summaries[c].unjammed.mean()) for c in cases]
    phi = min(phis, key=lambda f: abs(f - 0.5))  # the most intermittent main amplitude
    C = run.C.values
    cost = [_cost(r) for r in reference_runs.values()]
    cpu_per_pulse = sum(c["cpu_s"] for c in cost) / sum(r.sizes["pulse"] for r in reference_runs.values())
    N = np.array(N_values, float)
    return xr.Dataset(
        {
            "P_half": ("N", [t["P_half"] for t in th], plain("unjamming threshold from the first N pulses")),
            "P_half_low": ("N", [t["low"] for t in th], plain(f"lower bound of its {level:.0%} interval")),
            "P_half_high": ("N", [t["high"] for t in th], plain(f"upper bound of its {level:.0%} interval")),
            "phi_se": (
                "N",
                np.sqrt(phi * (1.0 - phi) / N),
                plain(f"binomial standard error of phi = {phi:.2f}, the most intermittent main amplitude"),
            ),
            "C_se": (
                "N",
                np.std(C, ddof=1) / np.sqrt(N),
                plain("standard error of <C> for N independent pulses"),
            ),
            "dPi_sd_se": (
                "N",
                np.std(run.dPi_pair_sd.values, ddof=1) / np.sqrt(N) / float(run.dPi_sd),
                plain("relative standard error of sd(dPi) for N independent pulses"),
            ),
            "cpu_s": (
                "N",
                N * cpu_per_pulse * len(cases),
                plain("CPU time of N pulses at each main amplitude", "s"),
            ),
        },
        coords={
            "N": ("N", N_values, plain("pulses per amplitude, N")),
            "amplitudes": ((), len(cases), plain("amplitudes of the main series")),
        },
    )


def collect_stage(
    config: dict, packing_files, series_files, main_summary_files
) -> tuple[xr.Dataset, xr.Dataset]:
    """Read the study's files and return (:func:`collect`, :func:`pulse_statistics`), with provenance."""
    tradeoff = config["tradeoff"]
    packings = {str(ds.setting.values): ds for ds in map(io.read, packing_files)}
    runs: dict[str, dict[str, xr.Dataset]] = {}
    names = {float(P): name for name, P in tradeoff["pulses"]["amplitudes"].items()}
    for ds in map(io.read, series_files):
        runs.setdefault(str(ds.setting.values), {})[names[float(ds.P_DEM)]] = ds
    main = {str(i): ds for i, ds in enumerate(map(io.read, main_summary_files))}
    table = collect(config, packings, runs)
    stats = pulse_statistics(
        main,
        runs[knobs.BASE],
        tradeoff["pulses"]["stats"],
        tradeoff["pulses"]["N"],
        level=float(tradeoff["pulses"]["level"]),
    )
    for ds, title in ((table, "cost and error of every setting"), (stats, "pulses per amplitude")):
        ds.attrs.update(
            io.provenance({"tradeoff": tradeoff}, seed=tradeoff["seed"], title=f"Trade-off: {title}")
        )
    return table, stats


def markdown(table: xr.Dataset, quantities=None) -> str:
    """The study as a Markdown table: one row per (knob, value), its cost and its errors (percent for
    relative errors, P_DEM units for P_half, absolute for <C>); the reference row of each knob marked."""
    quantities = [q for q in (quantities or QUANTITIES) if f"{q}_error" in table]
    head = ["knob", "value", "packing CPU s", "pulses CPU s"] + [
        f"{q} ({'%' if QUANTITIES[q][2] == 'relative' else 'abs'})" for q in quantities
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k in range(table.sizes["point"]):
        p = table.isel(point=k)
        ref = str(p.reference.values) == str(p.setting.values)
        cells = [
            str(p.knob.values),
            f"{float(p.value):.4g}"
            + (" (ref.)" if ref else "")
            + (" (config)" if str(p.setting.values) == knobs.BASE else ""),
        ]
        for c in ("packing_cpu_s", "pulses_cpu_s"):
            cells.append(f"{float(p[c]):.0f}" if c in p and np.isfinite(float(p[c])) else "")
        for q in quantities:
            e = float(p[f"{q}_error"])
            scale = 100.0 if QUANTITIES[q][2] == "relative" else 1.0
            cells.append("" if np.isnan(e) else f"{scale * e:.2g}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
