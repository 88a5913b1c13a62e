"""Coarse-grained stress field of a packing at rest on a grid of cells (Sec. IV.A, Fig. 6(b)).

    sigma(r) = sum_i V_i sigma_i phi_i(r)        [m g / d^2]

with V_i sigma_i [m g d] the per-grain Love-Weber moment (:mod:`grains.analysis.stress`) and
phi_i [d^-3] a normalized kernel centred on grain i. The choice made here:

* phi_i is a Gaussian of width w [d], cut off where |r_a - x_ia| > 3 w on any axis a (a cube, so
  that phi_i factorizes into three one-dimensional kernels), as MercuryCG's default Gauss kernel.
* Walls: the kernel mass a grain near a wall would put outside the box is reflected back inside
  (mirror images of the grain in the walls, the boundary correction of kernel density estimation),
  so that int_box phi_i = 1 for every grain and a uniform packing that is symmetric about a wall
  gives a flat field up to the wall. (Restricting phi_i to the box and renormalizing it would also
  conserve the integral, but depletes the field at the wall to ln 2 of its bulk value and boosts it
  just inside.) Where a box is narrower than 3 w the reflected mass can cross the opposite wall;
  the kernel is then renormalized to its mass inside the box.
* A map value is the average of sigma(r) over a cell, the kernel being integrated exactly over
  each cell (erf), so that sum_cells sigma(cell) h_x h_y h_z = sum_i V_i sigma_i to rounding. Cell
  averages differ from the field at the cell centre by O(h^2) away from the cut-off planes.
* The cells tile the box exactly: L_a / spacing is rounded to the nearest integer number of cells.

The average over x (Fig. 6(b): maps in the (y, z) plane) needs no x cells: since every grain's
kernel integrates to one over the box width, <sigma>_x(y, z) = (1 / L_x) sum_i V_i sigma_i
phi_i^y(y) phi_i^z(z).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr

CUTOFF = 3.0  # kernel cut-off, in widths w


@dataclass(frozen=True)
class Grid:
    """Cells tiling the box [lower, upper] [d] with a spacing close to ``spacing`` [d] on each axis."""

    lower: tuple[float, float, float]
    upper: tuple[float, float, float]
    spacing: float

    def __post_init__(self):
        if not self.spacing > 0:
            raise ValueError(f"grid spacing = {self.spacing!r}: must be > 0 [d]")
        if any(not hi > lo for lo, hi in zip(self.lower, self.upper)):
            raise ValueError(f"grid lower = {self.lower}, upper = {self.upper}: "
                             "need upper > lower on each axis")

    def cells(self, axis: int) -> int:
        """Number of cells along ``axis`` (0 = x, 1 = y, 2 = z)."""
        return max(1, int(round((self.upper[axis] - self.lower[axis]) / self.spacing)))

    def edges(self, axis: int) -> np.ndarray:
        """Cell edges along ``axis`` [d]."""
        return np.linspace(self.lower[axis], self.upper[axis], self.cells(axis) + 1)

    def centres(self, axis: int) -> np.ndarray:
        """Cell centres along ``axis`` [d]."""
        e = self.edges(axis)
        return 0.5 * (e[1:] + e[:-1])

    def step(self, axis: int) -> float:
        """Actual cell size along ``axis`` [d]."""
        return (self.upper[axis] - self.lower[axis]) / self.cells(axis)

    @property
    def cell_volume(self) -> float:
        """h_x h_y h_z [d^3]."""
        return self.step(0) * self.step(1) * self.step(2)


def axis_weights(x, edges, width: float) -> np.ndarray:
    """Cell averages of the one-dimensional kernel of each grain, (n, cells)  [d^-1].

    phi^a(s) = [g(s - x) + g(s - (2 lo - x)) + g(s - (2 hi - x))] / N on [lo, hi], with g a Gaussian of
    width w cut off at 3 w, lo and hi the first and last edges (the walls), and N the mass of the bracket
    on [lo, hi] (the mass of g, 0.9973, unless the box is narrower than 3 w).
    x [d] grain coordinates (n,); edges [d] (cells + 1,); width w [d].
    """
    x = np.asarray(x, float)[:, None]
    edges = np.asarray(edges, float)
    mass = 0.0
    for centre in (x, 2.0 * edges[0] - x, 2.0 * edges[-1] - x):
        cut = np.clip(edges[None, :], centre - CUTOFF * width, centre + CUTOFF * width)
        mass = mass + np.diff(ndtr((cut - centre) / width), axis=1)
    return mass / (mass.sum(axis=1, keepdims=True) * np.diff(edges)[None, :])


def field(x, moment, grid: Grid, width: float) -> np.ndarray:
    """Coarse-grained field on every cell, (nx, ny, nz, ...)  [moment / d^3].

    x [d] (n, 3) grain centres inside the grid's box; moment (n, ...) per-grain extensive quantity,
    V_i sigma_i [m g d] for the stress (or V_i [d^3] for the packing fraction); width w [d].
    """
    x = np.asarray(x, float)
    w_x, w_y, w_z = (axis_weights(x[:, a], grid.edges(a), width) for a in range(3))
    moment = np.asarray(moment, float)
    flat = moment.reshape(moment.shape[0], -1)
    n, shape = x.shape[0], (w_x.shape[1], w_y.shape[1], w_z.shape[1])
    # one matrix product over grains, (x y, i) @ (i, z k): BLAS, about 16 times faster than the einsum
    # path numpy picks; the (i, x y) operand holds n nx ny floats (200 MB for 7,500 grains at 0.25 d)
    xy = (w_x[:, :, None] * w_y[:, None, :]).reshape(n, -1)
    zk = (w_z[:, :, None] * flat[:, None, :]).reshape(n, -1)
    out = (xy.T @ zk).reshape(shape + (flat.shape[1],))
    return out.reshape(shape + moment.shape[1:])


def x_averaged(x, moment, grid: Grid, width: float) -> np.ndarray:
    """Coarse-grained field averaged over the box width in x, (nz, ny, ...)  [moment / d^3].

    <sigma>_x(y, z) = (1 / L_x) sum_i moment_i phi_i^y(y) phi_i^z(z); same arguments as :func:`field`.
    """
    x = np.asarray(x, float)
    w_y = axis_weights(x[:, 1], grid.edges(1), width)
    w_z = axis_weights(x[:, 2], grid.edges(2), width)
    moment = np.asarray(moment, float)
    flat = moment.reshape(moment.shape[0], -1)
    out = np.tensordot(w_z[:, :, None] * flat[:, None, :], w_y, axes=(0, 0))  # (nz, k, ny)
    out = np.moveaxis(out, 2, 1) / (grid.upper[0] - grid.lower[0])
    return out.reshape(out.shape[:2] + moment.shape[1:])
