"""What each workflow stage computes, from plain config sections to a dataset with provenance.

The Snakemake scripts and the command line (``python -m grains``) both call these functions,
so every stage runs with or without Snakemake.
"""

from __future__ import annotations

import logging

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
