"""Runs of the speed/accuracy study: per setting of ``config["tradeoff"]`` a packing, and short pulse
series at the study's amplitudes (README "Speed against accuracy"). :mod:`grains.tradeoff.table`
turns them into errors and costs.
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from grains import io, units
from grains.analysis import series as series_analysis
from grains.analysis.correlation import successive_correlation
from grains.analysis.increments import increments
from grains.dem import packing
from grains.io import plain, reduced
from grains.pulses.series import protocol_section, pulse_series


def _label_coords(label: dict) -> dict:
    return {
        "setting": ((), label["setting"], plain("setting of the study: knob and index, or base")),
        "knob": ((), label["knob"], plain("knob turned (empty for the reference configuration)")),
        "value": (
            (),
            np.nan if label["value"] is None else float(label["value"]),
            plain("value of the knob (NaN for the reference configuration)"),
        ),
    }


def packing_stage(setting: dict, seed: int, label: dict, threads: int = 1) -> xr.Dataset:
    """A packing rained and settled with one setting's {dem, packing} (:func:`grains.dem.packing.packing_stage`)."""
    ds = packing.packing_stage(setting["dem"], setting["packing"], seed=seed, threads=threads)
    return ds.assign_coords(_label_coords(label))


def series_stage(
    packing: xr.Dataset, setting: dict, P_DEM: float, n_pulses: int, maps: dict, label: dict, threads: int = 1
) -> xr.Dataset:
    """``n_pulses`` pulses of amplitude P_DEM on a setting's packing: per pulse the outcome and V, per
    pair of successive rest states C, and the moments of dPi over the pressure maps of the focal region
    (``maps``: the ``stress.maps`` section); the cost in ``attrs["cost"]``."""
    summary, rest, _ = pulse_series(
        packing,
        setting["dem"],
        protocol_section(setting["pulses"]),
        np.full(int(n_pulses), float(P_DEM)),
        threads=threads,
    )
    Pi = series_analysis.stress_maps_stage(rest, summary, setting["dem"], maps).Pi.values
    dPi = increments(Pi)
    out = xr.Dataset(
        {
            "unjammed": summary.unjammed,
            "V": summary.V,
            "skipped_time": summary.skipped_time,
            "C": (
                "pair",
                successive_correlation(Pi),
                plain("correlation C(n_p) of the maps at rest n_p, n_p + 1"),
            ),
            "dPi_mean": (
                (),
                float(dPi.mean()),
                reduced("mean pressure increment dPi over cells and pairs", units.STRESS),
            ),
            "dPi_sd": (
                (),
                float(dPi.std(ddof=1)),
                reduced("standard deviation of dPi over cells and pairs", units.STRESS),
            ),
            "dPi_pair_sd": (
                "pair",
                dPi.reshape(dPi.shape[0], -1).std(axis=1, ddof=1),
                reduced("standard deviation of dPi over the cells of one pair", units.STRESS),
            ),
        },
        coords={
            "pair": ("pair", summary.pulse.values[:-1], plain("first rest state n_p of the pair")),
            "P_DEM": ((), float(P_DEM), plain("pulse amplitude P_DEM = sqrt(F / m g)")),
            **_label_coords(label),
        },
    )
    out.attrs.update(
        io.provenance(
            {"setting": setting, "P_DEM": P_DEM, "n_pulses": n_pulses, "maps": maps},
            threads=threads,
            title=f"Trade-off series {label['setting']} at P_DEM = {P_DEM:g}",
            extra={"cost": json.loads(summary.attrs["cost"])},
        )
    )
    return out
