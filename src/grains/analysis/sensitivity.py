"""What each open modelling choice does to the threshold: the variants' scans side by side.

Each variant (grains.variants) has its own adaptive scan (grains.analysis.scan); the config's own value
of every choice is the main scan. For each variant: P_1/2 with its profile-likelihood interval and the
posterior's credible interval, the logistic width w, the pulses and CPU time its scan took, whether it
was resolved to the asked width, and its shift from the config's own P_1/2. A variant "moves" the
threshold when the config's own P_1/2 lies outside the variant's credible interval: the interval that
keeps its coverage when a scan stops adaptively (benchmarks/scan_design.py: 0.97 against the profile
interval's 0.82 at a nominal 0.95). Amplitudes in P_DEM [1].
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from grains import io
from grains.io import plain

FROM_SCAN = (
    ("P_half", "P_1/2: amplitude where the fitted phi = 1/2"),
    ("P_half_low", "P_1/2, lower end of its profile-likelihood interval"),
    ("P_half_high", "P_1/2, upper end of its profile-likelihood interval"),
    ("w", "width w of the logistic fit"),
)


def sensitivity_stage(thresholds: list[xr.Dataset], labels: list[dict], half_width: float) -> xr.Dataset:
    """One row per variant, the first the config's own (``labels[0]``, variant ``base``): the scans'
    P_1/2, intervals, width and cost, each variant's shift from the first and whether it moves it."""
    rows = {name: np.array([float(t[name]) for t in thresholds]) for name, _ in FROM_SCAN}
    last = {name: np.array([float(t[f"{name}_after"][-1]) for t in thresholds])
            for name in ("posterior_low", "posterior_high")}
    pulses = np.array([int(t.pulses_after[-1]) for t in thresholds])
    cpu = np.array([float(t.cpu_s_after[-1]) for t in thresholds])
    base = rows["P_half"][0]
    shift = rows["P_half"] - base
    moved = (base < last["posterior_low"]) | (base > last["posterior_high"])
    resolved = (rows["P_half_high"] - rows["P_half_low"] <= 2 * half_width + 1e-9) & \
               (last["posterior_high"] - last["posterior_low"] <= 2 * half_width + 1e-9)
    text = {key: np.array([str(lab[key]) for lab in labels]) for key in ("choice", "value", "label")}
    ds = xr.Dataset(
        {
            **{name: ("variant", rows[name], plain(long)) for name, long in FROM_SCAN},
            "posterior_low": ("variant", last["posterior_low"], plain("lower end of the centre's credible interval")),
            "posterior_high": ("variant", last["posterior_high"], plain("upper end of the centre's credible interval")),
            "P_half_shift": ("variant", shift, plain("P_1/2 minus the config's own P_1/2")),
            "moved": ("variant", moved, plain("the config's own P_1/2 lies outside the variant's credible interval")),
            "resolved": ("variant", resolved, plain(f"both intervals within +-{half_width:g}")),
            "pulses": ("variant", pulses, plain("pulses of the variant's scan")),
            "cpu_s": ("variant", cpu, {"units": "s", "long_name": "CPU time of the variant's scan's chains"}),
            "choice": ("variant", text["choice"], plain("the open choice varied ('' for the config's own)")),
            "value": ("variant", text["value"], plain("the value of the choice")),
            "label": ("variant", text["label"], plain("what the choice is")),
            "patch": ("variant", np.array([json.dumps(lab["patch"], sort_keys=True) for lab in labels]),
                      plain("the config keys the variant changes, JSON")),
        },
        coords={"variant": ("variant", np.array([lab["variant"] for lab in labels]), plain("variant of the study"))},
    )
    ds.attrs.update(io.provenance({"labels": labels, "half_width": half_width},
                                  title="Sensitivity of the threshold to the open modelling choices"))
    return ds


def intermittent_amplitude(threshold: xr.Dataset, resolution: float) -> float:
    """The amplitude a variant's statistics are taken at: the posterior mean of its threshold after its
    scan's last round (defined where the maximum-likelihood P_1/2 is not, as on a scan that stayed on
    one side), on the scan's grid of step ``resolution`` [P_DEM]."""
    centre = float(threshold.posterior_mean_after[-1])
    return float(np.round(centre / resolution) * resolution)


STATISTICS = (
    ("C_mean", "mean of C(n_p) of the per-grain pressure"),
    ("C_sd", "standard deviation of C(n_p) of the per-grain pressure"),
    ("n_pairs", "pairs of successive rest states"),
    ("dPi_mean", "mean increment of the per-grain pressure"),
    ("dPi_sd", "standard deviation of the increments of the per-grain pressure"),
)


def moved_statistics_stage(study: xr.Dataset, stats: dict[str, xr.Dataset]) -> xr.Dataset:
    """Fig. 7's per-grain statistics by outcome (jammed, unjammed) of one series per row of ``study``
    (sensitivity_stage) named in ``stats`` ({variant: grains.analysis.series.series_grain_statistics of its
    series}; the config's own, ``study``'s first row, its intermittent series), beside each variant's
    P_1/2 and whether it moves it; the series' amplitude and fraction of unjamming pulses. C in [1], dPi
    in m g / d^2."""
    names = list(stats)
    outcomes = ("jammed", "unjammed")
    rows = study.sel(variant=names)
    data = {}
    for name, long in STATISTICS:
        attrs = dict(stats[names[0]][name].attrs) | {"long_name": long}
        data[name] = (("variant", "outcome"), np.array([[float(stats[v][name].sel(outcome=o)) for o in outcomes]
                                                        for v in names]), attrs)
    rest = np.array([[int(stats[v].n_rest.sel(outcome=o)) for o in outcomes] for v in names])
    data["n_rest"] = (("variant", "outcome"), rest, plain("rest states, by the outcome of the pulse before"))
    data["phi"] = ("variant", rest[:, 1] / rest.sum(axis=1), plain("fraction of the series' pulses that unjammed"))
    data["P_DEM"] = ("variant", np.array([float(stats[v].P_DEM) for v in names]),
                     plain("amplitude of the series, P_DEM = sqrt(F / m g)"))
    for name in ("P_half", "posterior_low", "posterior_high", "moved", "label", "choice", "value"):
        data[name] = ("variant", rows[name].values, rows[name].attrs)
    ds = xr.Dataset(data, coords={"variant": ("variant", np.array(names), plain("variant of the study")),
                                  "outcome": ("outcome", np.array(outcomes), plain("outcome of the pulse"))})
    ds.attrs.update(io.provenance({"variants": names}, title="Per-grain pressure statistics at each variant's "
                                                             "own intermittent amplitude"))
    return ds
