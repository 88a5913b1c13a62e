"""What the workflow's file names say: a series file ``.../<case>/seed<k>_summary.nc`` names its case by
its folder and its packing seed by its name. The Snakemake scripts and the command line read them here,
the one place that knows the pattern."""

from __future__ import annotations

import re
from pathlib import Path

from grains.errors import ConfigError

_SEED = re.compile(r"seed(\d+)(?:_(?:summary|rest|last))?\.nc")


def seed_of(path) -> int:
    """The packing seed k of a file named ``seed<k>.nc`` or ``seed<k>_{summary,rest,last}.nc``."""
    match = _SEED.fullmatch(Path(path).name)
    if match is None:
        raise ConfigError(f"{path}: the file name must be seed<k>.nc or seed<k>_summary.nc (k the packing "
                          f"seed), as the workflow writes them")
    return int(match.group(1))


def case_of(path) -> str:
    """The case of a series file: the name of its folder (``results/pulses/series/<case>/...``)."""
    case = Path(path).parent.name
    if not re.fullmatch(r"[A-Za-z0-9_-]+", case):
        raise ConfigError(f"{path}: its folder {case!r} must be a case name of series.cases "
                          f"(letters, digits, _ and -), as in results/pulses/series/<case>/seed<k>_summary.nc")
    return case


def amplitude_name(P: float) -> str:
    """The file-name form of an amplitude (``results/scan/<pass>/P<amplitude>/``): the shortest decimal of
    P (``12``, ``12.35``)."""
    return f"{float(P):g}"
