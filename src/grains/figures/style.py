"""Shared figure style: revtex widths, the paper's jammed/unjammed colours, labels from attrs, atomic save.

Matplotlib runs on the Agg backend without usetex; PDF and PNG metadata are fixed (no creation date,
fixed creator) so that the same data give byte-identical files.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMN = 3.4  # revtex column width [in]
PAGE = 7.0  # revtex page width [in]
JAMMED = "tab:blue"  # blue: jammed pulses, experiments (Figs. 4, 5, 7)
UNJAMMED = "tab:red"  # red: unjamming pulses, simulations
POINTS = {"marker": "o", "markersize": 3, "linestyle": "none", "capsize": 1.5}

RC = {
    "font.size": 8,
    "axes.labelsize": 8,
    "axes.titlesize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "lines.linewidth": 1.0,
    "axes.linewidth": 0.6,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "text.usetex": False,
    "savefig.dpi": 300,
    "pdf.fonttype": 42,
    "svg.hashsalt": "grains",
}
PDF_METADATA = {"Creator": "grains", "Producer": "grains", "CreationDate": None, "ModDate": None}
PNG_METADATA = {"Software": "grains"}


def context():
    """The project's rc settings, as a context manager."""
    return plt.rc_context(RC)


def figure(width: str = "column", rows: int = 1, cols: int = 1, aspect: float = 0.75, **kwargs):
    """A figure of the revtex ``width`` ("column" 3.4 in or "page" 7.0 in); height = aspect x width x rows / cols."""
    widths = {"column": COLUMN, "page": PAGE}
    if width not in widths:
        raise ValueError(f"width = {width!r}: must be one of {sorted(widths)}")
    w = widths[width]
    fig, axes = plt.subplots(rows, cols, figsize=(w, aspect * w * rows / cols), layout="constrained", **kwargs)
    return fig, axes


def _text(quantity) -> str:
    """'long_name [units]' from an xarray variable's attrs; a plain string is returned as is."""
    if isinstance(quantity, str):
        return quantity
    attrs = quantity.attrs
    name = attrs.get("long_name", quantity.name or "")
    unit = attrs.get("reduced_units") or attrs.get("units", "1")
    return name if unit in ("1", "") else f"{name} [{unit}]"


def branch_lines(branch) -> dict:
    """Masks of the steps each branch's line of a sweep joins, {1: increasing, 0: decreasing}: the
    decreasing line starts at the top step (the last of the increasing branch), which closes the loop."""
    up = np.asarray(branch) == 1
    down = ~up
    down[np.flatnonzero(up)[-1]] = True
    return {1: up, 0: down}


def label(ax, x=None, y=None):
    """Axis labels from ``long_name`` and ``reduced_units`` (else ``units``) of x and y, or given strings."""
    if x is not None:
        ax.set_xlabel(_text(x))
    if y is not None:
        ax.set_ylabel(_text(y))
    return ax


def panel_letters(fig, letters, axes=None, x: float = 0.02, y: float = 0.98):
    """Write (a), (b), ... in the top-left corner of each axes (default: the figure's axes in order)."""
    axes = fig.axes if axes is None else axes
    for ax, letter in zip(axes, letters):
        ax.text(x, y, f"({letter})", transform=ax.transAxes, ha="left", va="top", fontweight="bold")
    return fig


def save(fig, pdf_path, png_path) -> tuple[Path, Path]:
    """Write the figure to PDF and PNG, each to a temporary name in the target folder, then rename."""
    paths = []
    for path, fmt, metadata in ((pdf_path, "pdf", PDF_METADATA), (png_path, "png", PNG_METADATA)):
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
        try:
            fig.savefig(tmp, format=fmt, metadata=metadata)
            os.replace(tmp, path)
        finally:
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
        paths.append(path)
    return paths[0], paths[1]
