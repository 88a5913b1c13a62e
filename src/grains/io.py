"""The only netCDF reader and writer of the project.

Every dataset is written to a temporary name in the target folder and renamed, so that a killed
job never leaves a half-written file where a good one was. Every variable must carry ``units``
and ``long_name``; reduced quantities are plain numbers (``units = "1"``) with their scale in the
non-standard attribute ``reduced_units`` (see :mod:`grains.units`). Global attributes record the
provenance: the parameters as canonical JSON, package version and source hash, versions of the
numerical stack, the machine (``cpu_*``: :func:`machine`), seed and thread count.

The files follow CF-1.11 (``tests/test_cf.py`` runs a CF checker on every file of the tiny workflow):

* ``units`` is a UDUNITS string. UDUNITS has no decibel: a level in dB is a ratio, ``units = "1"``,
  its definition and reference in ``comment`` (:func:`decibel`).
* ``standard_name`` only where the CF table has the quantity with units it can take: a reduced
  quantity (``units = "1"``) gets none when the table's canonical units are dimensional (time is
  in s, a length in m; a number of sqrt(d/g) is not a time in UDUNITS' sense), so the DEM's time,
  positions and heights carry none; ``realization`` (canonical units 1) is one that fits.
* A boundary variable (CF 7.1, named by a coordinate's ``bounds``) inherits ``long_name``, ``units``
  and ``standard_name`` from that coordinate; CF-1.11 requires any of them it carries to equal the
  coordinate's, and recommends it carry none. In memory ours carry the coordinate's (:func:`boundary`);
  xarray leaves those out of the file, so there a boundary variable holds only ``comment`` (what it
  is) and ``reduced_units``, and it is the one variable without ``long_name`` and ``units``.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import json
import logging
import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np
import xarray as xr

import grains
from grains import units
from grains.errors import USER_ERRORS, FileError

ENGINE = "netcdf4"
COMPRESSION = {"zlib": True, "complevel": 3, "shuffle": True}
LOG = logging.getLogger("grains")
# CF-1.11 Appendix A, use "BI": what a boundary variable inherits from its coordinate
BOUNDARY_INHERITED = ("long_name", "units", "standard_name", "axis", "positive", "calendar")


def reduced(long_name: str, scale: str) -> dict:
    """Attributes of a quantity in reduced units: ``units = "1"``, scale in ``reduced_units``."""
    return {"long_name": long_name, "units": units.DIMENSIONLESS, "reduced_units": scale}


def plain(long_name: str, unit: str = "1", *, standard_name: str | None = None) -> dict:
    """Attributes of a pure number or an SI quantity (UDUNITS string); ``standard_name`` from the CF
    table, where it has the quantity in units convertible to ``unit``."""
    attrs = {"long_name": long_name, "units": unit}
    if standard_name is not None:
        attrs["standard_name"] = standard_name
    return attrs


def decibel(long_name: str, ratio: str, reference: str, factor: int = 10) -> dict:
    """Attributes of a level L = factor log10(ratio) in dB: a dimensionless number (``units = "1"``;
    UDUNITS has no decibel), the definition and the reference in ``comment``."""
    return {"long_name": long_name, "units": units.DIMENSIONLESS,
            "comment": f"level in decibels, {factor} log10({ratio}), {reference}"}


def boundary(coordinate: dict, comment: str) -> dict:
    """Attributes of the boundary variable (CF 7.1) of a coordinate with attributes ``coordinate``: its
    ``long_name``, ``units`` and ``reduced_units`` unchanged (CF-1.11: an inherited attribute that a
    boundary variable carries must equal the coordinate's; xarray writes none of those equal to the
    coordinate's) and ``comment`` saying what it holds."""
    keep = (*BOUNDARY_INHERITED, "reduced_units")
    return {**{k: v for k, v in coordinate.items() if k in keep}, "comment": comment}


def canonical_json(obj) -> str:
    """Stable JSON: sorted keys, no whitespace, no NaN; numpy scalars become Python numbers."""

    def default(o):
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        raise TypeError(f"cannot write {type(o).__name__} into provenance JSON")

    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False, default=default)


def package_versions() -> dict[str, str]:
    """Versions of the numerical stack that made an output."""
    import matplotlib
    import netCDF4
    import numba

    return {
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "numba": numba.__version__,
        "xarray": xr.__version__,
        "netCDF4": netCDF4.__version__,
        "hdf5": netCDF4.__hdf5libversion__,
        "matplotlib": matplotlib.__version__,
    }


def machine() -> dict[str, str]:
    """What a run's last bits can depend on, beyond the package versions: ``cpu_model`` (the processor, from
    /proc/cpuinfo where there is one), ``cpu_simd`` (the SIMD extensions numpy's dispatch found and uses,
    after NPY_DISABLE_CPU_FEATURES), ``cpu_numba_target`` (the CPU numba compiles the kernels for, and
    whether it fuses multiply-adds) and ``cpu_libm`` (the C library whose transcendentals the engine's
    inputs are pinned to, grains.pinned)."""
    import llvmlite.binding as llvm
    import numba
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    model = platform.processor() or platform.machine()
    with contextlib.suppress(OSError):
        names = [line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                 if line.startswith("model name")]
        model = names[0] if names else model
    named = numba.config.CPU_NAME not in (None, "host")     # NUMBA_CPU_NAME: another target than this CPU
    target = numba.config.CPU_NAME if named else llvm.get_host_cpu_name()
    features = numba.config.CPU_FEATURES if named else llvm.get_host_cpu_features().flatten()
    fma = ("LLVM's features of that CPU" if features is None
           else f"{'with' if '+fma' in features.split(',') else 'without'} fused multiply-add")
    libc = " ".join(platform.libc_ver()).strip() or "unknown"
    return {
        "cpu_model": model,
        "cpu_simd": " ".join(f for f in __cpu_dispatch__ if __cpu_features__.get(f)) or "baseline only",
        "cpu_numba_target": f"{target} ({fma})",
        "cpu_libm": libc,
    }


def git_describe() -> str:
    """``git describe --always --dirty`` of the checkout holding the package, or "unknown"."""
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty"],
            cwd=Path(grains.__file__).parent,
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        )
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance(params: dict | None = None, *, seed: int | None = None, threads: int | None = None,
               title: str = "", extra: dict | None = None) -> dict:
    """Global attributes recording what made a dataset (all values strings or numbers)."""
    attrs = {
        "Conventions": "CF-1.11",
        "title": title,
        "source": f"grains {grains.__version__} (source {grains.SOURCE_HASH}, git {git_describe()})",
        "grains_version": grains.__version__,
        "grains_source_hash": grains.SOURCE_HASH,
        "package_versions": canonical_json(package_versions()),
        **machine(),
        "references": "P. Lidon, N. Taberlet, S. Manneville, Grains unchained: local fluidization of a "
        "granular packing by focused ultrasound, Soft Matter (2016)",
        "history": f"{_dt.datetime.now(_dt.timezone.utc).isoformat(timespec='seconds')} grains",
    }
    if params is not None:
        attrs["params"] = canonical_json(params)
    if seed is not None:
        attrs["seed"] = int(seed)
    if threads is not None:
        attrs["threads"] = int(threads)
    for key, value in (extra or {}).items():
        attrs[key] = canonical_json(value) if isinstance(value, (dict, list, tuple)) else value
    return attrs


def check_attributes(ds: xr.Dataset) -> None:
    """Refuse a dataset with a variable or coordinate lacking ``units`` or ``long_name`` (a boundary
    variable, named by a ``bounds`` attribute, may leave them to its coordinate), or a boundary
    variable whose ``long_name``, ``units``, ... differ from its coordinate's (CF 7.1)."""
    parents = {var.attrs["bounds"]: name for name, var in ds.variables.items() if "bounds" in var.attrs}
    missing = [
        f"{name} ({', '.join(k for k in ('units', 'long_name') if k not in var.attrs)})"
        for name, var in ds.variables.items()
        if name not in parents and not {"units", "long_name"} <= set(var.attrs)
    ]
    if missing:
        raise ValueError("variables without units/long_name: " + "; ".join(missing))
    differ = [f"{name}.{k} = {ds[name].attrs[k]!r}, {parent}.{k} = {ds[parent].attrs.get(k)!r}"
              for name, parent in parents.items() if name in ds.variables
              for k in BOUNDARY_INHERITED if k in ds[name].attrs and ds[name].attrs[k] != ds[parent].attrs.get(k)]
    if differ:
        raise ValueError("boundary variables whose attributes differ from their coordinate's (CF 7.1): "
                         + "; ".join(differ))


def write(ds: xr.Dataset, path, *, attrs: dict | None = None) -> Path:
    """Write ``ds`` atomically to ``path`` (temporary file in the same folder, then rename).

    Lossless zlib compression on every numeric variable, no fill value on floats (missing
    values are impossible in our outputs). ``attrs`` are merged into the global attributes.
    """
    check_attributes(ds)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise FileError(f"{path}: cannot be written ({err.strerror} in {err.filename}); expected a path in a "
                        f"writable folder") from None
    ds = ds.copy()
    ds.attrs.update(attrs or {})
    encoding = {}
    for name, var in ds.variables.items():
        enc = {}
        if var.dtype.kind in "fiub" and var.ndim > 0:
            enc.update(COMPRESSION)
        if var.dtype.kind == "f":
            enc["_FillValue"] = None
        encoding[name] = enc
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        ds.to_netcdf(tmp, engine=ENGINE, format="NETCDF4", encoding=encoding)
        os.replace(tmp, path)
    except PermissionError as err:
        raise FileError(f"{path}: cannot be written ({err.strerror}); expected a path in a writable "
                        f"folder") from None
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
    return path


def read(path) -> xr.Dataset:
    """Read a dataset fully into memory and close the file (no lazy handles survive). A missing,
    unreadable or truncated file raises FileError naming it."""
    path = Path(path)
    if not path.is_file():
        raise FileError(f"{path}: no such file; expected a netCDF file written by the workflow")
    try:
        with xr.open_dataset(path, engine=ENGINE, decode_timedelta=False, decode_times=False) as ds:
            return ds.load()
    except (OSError, ValueError, RuntimeError) as err:
        reason = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise FileError(f"{path}: not a readable netCDF-4 file ({reason}); expected a complete netCDF file "
                        f"written by the workflow") from None


@contextlib.contextmanager
def logging_to(path):
    """Send the package's log records (progress, costs) to ``path`` for the duration of a job."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    handler = logging.FileHandler(path, mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    LOG.addHandler(handler)
    LOG.setLevel(logging.INFO)
    try:
        yield LOG
    except USER_ERRORS as err:          # the one line the user reads, last in the log
        LOG.error("%s", err)
        raise
    except BaseException:
        LOG.exception("job failed")
        raise
    finally:
        LOG.removeHandler(handler)
        handler.close()
