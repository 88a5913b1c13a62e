"""What a stage's input file must be before any step runs: readable (grains.io.read), of the kind the
stage reads (a packing, a series summary, rest states, maps, ...), and of the scene of the config the
stage runs with. Each refusal is one line naming the file, what is wrong and what is expected.

The scene of a file is the ``dem`` section recorded in its provenance (``params``): its grains, box,
contact law and focus must equal the config's. The time step and the pulse protocol are not compared,
so a packing may be pulsed with another T_on or dt on purpose, but never one of another scene.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import xarray as xr

from grains import io, schema
from grains.errors import FileError

# kind -> (variables it must hold, what it is)
KINDS = {
    "state": (("x", "v", "radius", "contact_i"), "a restartable state: a packing (results/packing/seed<k>.nc) "
                                                 "or the last state of a series (*_last.nc)"),
    "summary": (("V", "unjammed", "P_DEM", "n_moved"), "a series or sweep summary (*_summary.nc)"),
    "sweep": (("phi_step", "branch", "V_norm_mean"), "a sweep summary (results/pulses/sweep/seed<k>_summary.nc)"),
    "rest": (("x_rest", "stress", "radius", "n_contacts"), "the rest states of a series (*_rest.nc)"),
    "maps": (("Pi", "sigma", "unjammed"), "the pressure maps of a series (results/stress/maps/...)"),
    "scan chain": (("P_DEM", "unjammed"), "a chain of the threshold scan (results/scan/round<r>/P<amplitude>/...)"),
    "scan threshold": (("P_half", "pulses_after", "cpu_s_after"), "the result of a threshold scan "
                                                                  "(results/scan/threshold.nc)"),
    "state or rest": (None, "a saved state (a packing, *_last.nc) or the rest states of a series (*_rest.nc)"),
    "movie slab": (("y", "z", "radius", "force_on", "displacement", "speed"),
                   "the slab of Movie 3 (results/movies/data/slab_seed<k>.nc)"),
    "tradeoff series": (("C", "dPi_sd", "setting"), "a series of the speed/accuracy study "
                                                    "(results/tradeoff/series/...)"),
}
SCENE = ("grains", "box", "contact", "focus")   # the parts of dem that make a scene


def read(path, kind: str, dem: dict | None = None) -> xr.Dataset:
    """The dataset at ``path``, refused unless it is of ``kind`` (:data:`KINDS`) and, with ``dem`` (the
    config's section), of the config's scene (:func:`check_scene`)."""
    ds = io.read(path)
    need, what = KINDS[kind]
    if need is None:
        ok = all(v in ds for v in KINDS["state"][0]) or all(v in ds for v in KINDS["rest"][0])
    else:
        ok = all(v in ds.variables for v in need)
    if not ok:
        raise FileError(f"{path}: {_describe(ds)}, not {what}")
    if dem is not None:
        check_scene(ds, path, dem)
    return ds


def _describe(ds: xr.Dataset) -> str:
    for kind, (need, what) in KINDS.items():
        if need is not None and all(v in ds.variables for v in need):
            return f"holds {re.split(r'[:(]', what)[0].strip()}"
    title = ds.attrs.get("title")
    return f"holds {title!r}" if title else f"holds the variables {sorted(ds.data_vars)[:6]}"


def check_scene(ds: xr.Dataset, path, dem: dict) -> None:
    """Refuse a file of another scene than ``dem`` (the config's section): its recorded grains, box,
    contact law and focus (schema defaults filled on both sides) and its number of grains. A packing
    (a file made without pulses) never felt the focused force, so its focus is not compared: one packing
    serves every placement and law of the force."""
    wanted = schema.with_defaults(dem, "dem")
    if "grain" in ds.sizes and ds.sizes["grain"] != wanted["grains"]["n"]:
        raise FileError(f"{path}: holds {ds.sizes['grain']} grains, the config's scene dem.grains.n = "
                        f"{wanted['grains']['n']}; expected a file made with this config")
    try:
        params = json.loads(ds.attrs["params"])
        recorded = params["dem"]
    except (KeyError, ValueError, TypeError):
        return            # made outside the workflow: only its size can be compared
    recorded = schema.with_defaults(recorded, "dem")
    for part in SCENE if "pulses" in params else tuple(p for p in SCENE if p != "focus"):
        for key in sorted(set(wanted[part]) | set(recorded[part])):
            mine, theirs = wanted[part].get(key), recorded[part].get(key)
            if mine != theirs:
                raise FileError(f"{path}: made with dem.{part}.{key} = {theirs!r}, the config has {mine!r}; "
                                f"expected a file of the config's scene (grains, box, contact law, focus)")


def check_writable(paths_out) -> None:
    """Refuse, before a stage runs, an output whose folder cannot be created or written."""
    for out in map(Path, paths_out):
        folder = out.parent
        while not folder.exists() and folder != folder.parent:
            folder = folder.parent
        if not (folder.is_dir() and os.access(folder, os.W_OK | os.X_OK)):
            raise FileError(f"{out}: cannot be written ({folder} is not a writable folder); expected a path in "
                            f"a writable folder")
