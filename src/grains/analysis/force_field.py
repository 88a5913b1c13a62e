"""The focused force of Sec. II.D on two planes through the focus, as Fig. 2(b) draws it:
f(x, y, z) / F = exp(-x^2/2 sigma_x^2 - y^2/2 sigma_y^2 - (z - z0)^2/2 sigma_z^2), in dB (on a grain of
the mean diameter d, whatever dem.focus.size_exponent)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from grains import io, units
from grains.dem.params import DEMParams
from grains.io import decibel, reduced

REFERENCE = "F the peak force of the focus, at (0, 0, z0) (Sec. II.D: z0 = 0): 0 there, negative elsewhere"


def force_field(params, cell: float = 0.1) -> xr.Dataset:
    """f / F on the planes x = 0 (over y, z) and y = 0 (over x, z) of the box, in dB = 10 log10(f / F)
    (a force, like an acoustic intensity, scales as P^2)."""
    fc, box = params.focus, params.box
    x = np.arange(box.lower[0], box.upper[0] + 0.5 * cell, cell)
    y = np.arange(box.lower[1], box.upper[1] + 0.5 * cell, cell)
    z = np.arange(0.0, box.upper[2] + 0.5 * cell, cell)
    g = lambda u, s: -0.5 * (u / s) ** 2 / np.log(10.0) * 10.0  # noqa: E731  10 log10 of a Gaussian factor
    return xr.Dataset(
        {
            "f_dB_x0": (("z", "y"), g(z - fc.z0, fc.sigma_z)[:, None] + g(y, fc.sigma_y)[None, :],
                        decibel("level of the focused force on the plane x = 0", "f / F", REFERENCE)),
            "f_dB_y0": (("z", "x"), g(z - fc.z0, fc.sigma_z)[:, None] + g(x, fc.sigma_x)[None, :],
                        decibel("level of the focused force on the plane y = 0", "f / F", REFERENCE)),
        },
        coords={"x": ("x", x, reduced("x", units.LENGTH)), "y": ("y", y, reduced("y", units.LENGTH)),
                "z": ("z", z, reduced("z, height above the bottom wall", units.LENGTH))},
    )


def force_field_stage(dem: dict, cell: float = 0.1) -> xr.Dataset:
    """Fig. 2(b): f(x, y, z) / F of Sec. II.D on the planes x = 0 and y = 0, in dB (10 log10 f / F)."""
    ds = force_field(DEMParams.from_dict(dem), cell)
    ds.attrs.update(io.provenance({"dem": dem}, title="Focused force field"))
    return ds
