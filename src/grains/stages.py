"""What each workflow stage computes, from plain config sections to a dataset with provenance.

The Snakemake scripts and the command line (``python -m grains``) both call these functions,
so every stage runs with or without Snakemake.
"""

from __future__ import annotations

import logging
import re
from pathlib import Path

import numpy as np
import xarray as xr

from grains import io
from grains.dem.packing import rain_params_from_dict, rainfall
from grains.dem.params import DEMParams, RestCriterion

LOG = logging.getLogger("grains")


def packing(dem: dict, packing: dict, seed: int, threads: int = 1) -> xr.Dataset:
    """Stage 1: a packing rained and settled under gravity (Sec. II.D), as a restartable state."""
    params = DEMParams.from_dict(dem)
    sim = rainfall(params, rain_params_from_dict(packing.get("rain", {})),
                   RestCriterion(**packing.get("rest", {})), seed=seed, threads=threads)
    cost = sim.cost_summary()
    LOG.info("packing seed %d: %d grains at rest at t = %.2f; cost %s", seed, sim.n, sim.t, cost)
    ds = sim.state().to_dataset()
    ds.attrs.update(io.provenance({"dem": dem, "packing": packing}, seed=seed, threads=threads,
                                  title="Rainfall packing at rest", extra={"cost": cost}))
    return ds


def model_curves(model: dict) -> tuple[xr.Dataset, xr.Dataset, xr.Dataset]:
    """Stage 5: the two-state model (Sec. IV.B): phi(sigma_p), the sequence of Fig. 8(a), the cycle of Fig. 8(b)."""
    from grains.model import two_state

    params = two_state.TwoStateParams(Sigma0=model["Sigma0"], omega=model["omega"], beta_f=model["beta_f"],
                                      beta_j=model["beta_j"])
    rng = np.random.default_rng(model["seed"])
    sigma = np.linspace(model["sigma_min"], model["sigma_max"], model["n_sigma"])
    phi = two_state.fluidized_fraction(sigma, model["n_pulses"], params, rng, model["n_realizations"])
    phi = phi.assign_coords(sigma_half=((), two_state.crossing(sigma, phi.phi.values),
                                        io.plain("sigma_p where phi crosses 1/2", two_state.UNIT)))
    sequence = two_state.constant_series(model["sequence_sigma_p"], model["n_pulses"], params, rng)
    cycle = two_state.hysteresis_cycle(params, rng, model["cycle_realizations"], model["cycle_n_per_step"])
    out = []
    for ds, title in ((phi, "phi(sigma_p)"), (sequence, "constant sigma_p sequence"), (cycle, "cycle")):
        ds = ds.copy()
        ds.attrs.update(io.provenance({"model": model}, seed=model["seed"], title=f"Two-state model: {title}"))
        out.append(ds)
    return tuple(out)


def model_study(model: dict) -> tuple[xr.Dataset, xr.Dataset]:
    """Stage 5: how phi(sigma_p) and the loop shift with beta_f, beta_j and N (one at a time, by the
    factors and N values of ``model.study``), and with the distribution of Sigma (Sec. IV.B)."""
    from grains.model import two_state

    params = two_state.TwoStateParams(Sigma0=model["Sigma0"], omega=model["omega"], beta_f=model["beta_f"],
                                      beta_j=model["beta_j"])
    study = model["study"]
    rng = np.random.default_rng(model["seed"])
    sigma = np.linspace(model["sigma_min"], model["sigma_max"], model["n_sigma"])
    factors = np.asarray(study["factors"], float)
    parameters = two_state.parameter_study(
        params, rng, beta_f_values=params.beta_f * factors, beta_j_values=params.beta_j * factors,
        N_values=study["N"], sigma_p=sigma, n_pulses=model["n_pulses"], n_realizations=model["n_realizations"],
        n_cycles=study["cycle_realizations"])
    distributions = two_state.distribution_study(
        params, rng, sigma, model["n_pulses"], model["n_realizations"], study["cycle_realizations"],
        model["cycle_n_per_step"])
    out = []
    for ds, title in ((parameters, "parameter study"), (distributions, "distributions of Sigma")):
        ds = ds.copy()
        ds.attrs.update(io.provenance({"model": model}, seed=model["seed"], title=f"Two-state model: {title}"))
        out.append(ds)
    return tuple(out)


def acoustic_fields(acoustics: dict) -> tuple[xr.Dataset, xr.Dataset]:
    """Stage 5: Fig. 1(b) pressure profiles and the Sec. II.C force estimates against P."""
    from grains import acoustics as ac
    from grains.figures import fig1_profiles

    P = np.geomspace(acoustics["P_min"], acoustics["P_max"], acoustics["n_P"])
    out = []
    for ds, title in ((fig1_profiles.profiles(), "pressure profiles of the focused beam"),
                      (ac.acoustic_forces(P), "forces on a grain against focal pressure")):
        ds = ds.copy()
        ds.attrs.update(io.provenance({"acoustics": acoustics}, title=title))
        out.append(ds)
    return tuple(out)


def force_field(dem: dict, cell: float = 0.1) -> xr.Dataset:
    """Fig. 2(b): f(x, y, z) / F of Sec. II.D on the planes x = 0 and y = 0, in dB (10 log10 f / F)."""
    from grains.figures import fig2_packing

    ds = fig2_packing.force_field(DEMParams.from_dict(dem), cell)
    ds.attrs.update(io.provenance({"dem": dem}, title="Focused force field"))
    return ds


def hysteresis(sweep_files) -> xr.Dataset:
    """Stage 4: the measured cycle of the sweeps, pooled over their packings (Fig. 5); the seed of
    each sweep is read from its file name, ``seed<k>_summary.nc``."""
    from grains.analysis import hysteresis as loop

    sweeps = {}
    for path in map(Path, sweep_files):
        match = re.fullmatch(r"seed(\d+)_summary\.nc", path.name)
        if match is None:
            raise ValueError(f"hysteresis: {path} is not named seed<k>_summary.nc")
        sweeps[int(match.group(1))] = io.read(path)
    ds = loop.loop(sweeps)
    ds.attrs.update(io.provenance({"inputs": [str(p) for p in sweep_files]},
                                  title="Hysteresis loop of the amplitude sweep"))
    LOG.info("hysteresis over seeds %s: P+ = %.3g, P- = %.3g, A_phi = %.3g, A_V = %.3g", sorted(sweeps),
             float(ds.P_plus), float(ds.P_minus), float(ds.area_phi), float(ds.area_V))
    return ds

