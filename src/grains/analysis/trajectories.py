"""Stress trajectories: the lines everywhere tangent to a principal axis (Fig. 6(b)'s streamlines).

A principal axis is headless (e and -e are the same axis), and around a half-integer defect no
orientation of the field is continuous: a streamline tool for vector fields runs along the seam where
the chosen orientation flips. Here the line itself carries the orientation: at every evaluation the
grid's axes are flipped to agree with the line's current heading before they are interpolated, so a
trajectory crosses a seam as if it were not there. Lengths are in the grid's units [d].
"""

from __future__ import annotations

import numpy as np


def heading(point, previous, y, z, u, v) -> np.ndarray | None:
    """The unit axis at ``point`` = (y, z), bilinear between the four surrounding cell centres, each of
    whose axes (u, v) [1] is first flipped to agree with ``previous``; None outside the grid, next to a
    cell without an axis (NaN) or where the four cancel."""
    fy = (point[0] - y[0]) / (y[1] - y[0])
    fz = (point[1] - z[0]) / (z[1] - z[0])
    j, i = int(np.floor(fy)), int(np.floor(fz))
    if not (0 <= j < y.size - 1 and 0 <= i < z.size - 1):
        return None
    cu, cv = u[i:i + 2, j:j + 2], v[i:i + 2, j:j + 2]
    if not (np.isfinite(cu).all() and np.isfinite(cv).all()):
        return None
    weight = np.outer([1 - (fz - i), fz - i], [1 - (fy - j), fy - j])
    weight = np.where(cu * previous[0] + cv * previous[1] >= 0, weight, -weight)   # flipped to agree
    total = np.array([(weight * cu).sum(), (weight * cv).sum()])
    length = np.hypot(*total)
    return total / length if length > 1e-12 else None


def trace(seed, start, y, z, u, v, step: float, max_steps: int, claim) -> np.ndarray:
    """Points of one trajectory from ``seed`` along ``start`` (midpoint rule, steps of ``step`` [d]);
    ``claim(point)`` is False where the line must end (off the field, or closing on itself)."""
    points, ahead = [np.asarray(seed, float)], np.asarray(start, float)
    for _ in range(max_steps):
        k1 = heading(points[-1], ahead, y, z, u, v)
        if k1 is None:
            break
        k2 = heading(points[-1] + 0.5 * step * k1, k1, y, z, u, v)
        if k2 is None:
            break
        point = points[-1] + step * k2
        if not claim(point):
            break
        points.append(point)
        ahead = k2
    return np.array(points)


class Squares:
    """Squares of side ``spacing`` [d] over the field, each held by the first trajectory through it."""

    def __init__(self, y0: float, z0: float, shape: tuple[int, int], spacing: float):
        self.origin, self.spacing = np.array([y0, z0]), spacing
        self.owner = np.full(shape, -1)
        self.line, self.current = -1, None

    def of(self, point) -> tuple[int, int]:
        j, i = ((np.asarray(point) - self.origin) // self.spacing).astype(int)
        return int(i), int(j)

    def start(self, line: int, seed) -> None:
        """Begin (or restart from its seed) trajectory ``line``, holding the seed's square."""
        self.line, self.current = line, self.of(seed)
        self.owner[self.current] = line

    def claim(self, point) -> bool:
        """True while ``point`` stays in the current square or enters another (held if free): lines
        run through the squares of others, whole, as matplotlib's ``broken_streamlines=False``; False
        off the field or in a square this line left before (a closed loop)."""
        square = self.of(point)
        if square == self.current:
            return True
        if not (0 <= square[0] < self.owner.shape[0] and 0 <= square[1] < self.owner.shape[1]):
            return False
        owner = self.owner[square]
        if owner == self.line:
            return False
        if owner < 0:
            self.owner[square] = self.line
        self.current = square
        return True


def stress_trajectories(y, z, u, v, spacing: float, step_fraction: float = 0.2,
                        min_points: int = 4) -> list[np.ndarray]:
    """Trajectories of the axis field (u, v) [1] on the cell centres (z rows, y columns, evenly spaced),
    seeded at the centre of every square of side ``spacing`` [d] no line has crossed yet, each traced
    both ways until it leaves the field, reaches a cell without an axis or closes on itself (whole
    lines, which crowd where trajectories converge). Returns one (n, 2) array of (y, z) points [d] per
    trajectory of at least ``min_points``."""
    y, z = np.asarray(y, float), np.asarray(z, float)
    u, v = np.asarray(u, float), np.asarray(v, float)
    shape = (int(np.ptp(z) // spacing) + 1, int(np.ptp(y) // spacing) + 1)
    squares = Squares(y[0], z[0], shape, spacing)
    step = step_fraction * min(y[1] - y[0], z[1] - z[0])
    max_steps = int(4 * (np.ptp(y) + np.ptp(z)) / step)
    lines = []
    for i in range(shape[0]):
        for j in range(shape[1]):
            if squares.owner[i, j] >= 0:
                continue
            seed = np.array([y[0] + (j + 0.5) * spacing, z[0] + (i + 0.5) * spacing])
            start = heading(seed, np.array([0.0, 1.0]), y, z, u, v)
            if start is None:
                continue
            squares.start(len(lines), seed)
            forward = trace(seed, start, y, z, u, v, step, max_steps, squares.claim)
            squares.start(len(lines), seed)
            backward = trace(seed, -start, y, z, u, v, step, max_steps, squares.claim)
            lines.append(np.concatenate([backward[::-1], forward[1:]]))
    return [line for line in lines if len(line) >= min_points]
