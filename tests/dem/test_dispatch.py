"""The same bits whatever SIMD paths numpy dispatches and whatever CPU numba compiles for: the tiny config's
packing and a pulse from it, each made in a subprocess with numpy's AVX-512 paths removed, then its AVX2
paths too, then with numba's kernels compiled for the x86-64 baseline, are value for value the default
process's. On a CPU without AVX-512 the numpy cases cannot differ (there X86_V3 and X86_V2 call the same C
library); tests/test_pinned.py's guard holds on any machine."""

import os
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

from tests.workflow.tiny import ROOT

CONFIG = ROOT / "tests" / "tiny" / "config" / "config.yaml"


def without(*prefixes) -> str:
    """NPY_DISABLE_CPU_FEATURES removing the dispatched features this CPU has whose names start so."""
    return " ".join(f for f in __cpu_dispatch__ if __cpu_features__.get(f) and f.startswith(prefixes))


CASES = {
    "numpy without AVX-512": {"NPY_DISABLE_CPU_FEATURES": without("X86_V4", "AVX512")},
    "numpy without AVX2 and AVX-512": {"NPY_DISABLE_CPU_FEATURES": without("X86_V3", "X86_V4", "AVX512")},
    "numba for the x86-64 baseline": {"NUMBA_CPU_NAME": "x86-64"},
}


def make(folder, env: dict) -> tuple[xr.Dataset, xr.Dataset]:
    """The tiny config's packing of seed 1 and its 'strong' single pulse, made by a fresh process."""
    env = {**os.environ, **{k: v for k, v in env.items() if v}}
    run = [sys.executable, "-m", "grains"]
    packing, pulse = folder / "packing.nc", folder / "pulse.nc"
    for args in (["packing", "--config", str(CONFIG), "--seed", "1", str(packing)],
                 ["single-pulse", "--config", str(CONFIG), "--case", "strong", str(packing), str(pulse)]):
        subprocess.run(run + args, check=True, capture_output=True, text=True, env=env, timeout=900)
    return xr.load_dataset(packing), xr.load_dataset(pulse)


def same(a: np.ndarray, b: np.ndarray) -> bool:
    """The same shape and values, NaN (an empty cell of a field) equal to NaN."""
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


def differing(a: xr.Dataset, b: xr.Dataset) -> list[str]:
    return [f"{name} (largest difference {np.nanmax(np.abs(a[name].values - b[name].values)):.3g})"
            if a[name].shape == b[name].shape and a[name].dtype.kind == "f" else name
            for name in a.variables if not same(a[name].values, b[name].values)]


@pytest.fixture(scope="module")
def default(tmp_path_factory):
    return make(tmp_path_factory.mktemp("default"), {})


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(CASES))
def test_a_run_is_bit_identical_under_another_dispatch(default, case, tmp_path):
    env = dict(CASES[case])
    if "NUMBA_CPU_NAME" in env:
        env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba")     # its own compiled kernels
    for name, ours, theirs in zip(("packing", "pulse"), default, make(tmp_path, env), strict=True):
        found = differing(ours, theirs)
        assert not found, f"{case}: the {name} differs from the default process's in {', '.join(found)}"
