"""Principal stresses and directions of a stress tensor, compression positive (Sec. IV.A, Fig. 6(b)).

sigma_1 >= sigma_2 >= sigma_3 are the eigenvalues of the symmetric part of sigma [m g / d^2]; with
compression positive, e_1 is the most compressive axis. A principal direction is headless (e and
-e are the same axis): angles are folded into [0, 90] degrees, and a direction field is given one
consistent orientation (:func:`align_signs`) before streamlines are drawn through it.
"""

from __future__ import annotations

import heapq

import numpy as np


def principal(sigma) -> tuple[np.ndarray, np.ndarray]:
    """Principal stresses in decreasing order (..., 3) [m g / d^2] and the unit axes as columns
    (..., 3, 3), e[..., :, 0] the most compressive, of the symmetric part of sigma (..., 3, 3)."""
    sigma = np.asarray(sigma, float)
    values, vectors = np.linalg.eigh(0.5 * (sigma + np.swapaxes(sigma, -1, -2)))
    return values[..., ::-1], vectors[..., ::-1]


def anisotropy(sigma) -> np.ndarray:
    """Deviatoric ratio (sigma_1 - sigma_3) / (sigma_1 + sigma_2 + sigma_3)  [1]; NaN where the trace is 0."""
    s, _ = principal(sigma)
    trace = s.sum(axis=-1)
    out = np.full(trace.shape, np.nan)
    np.divide(s[..., 0] - s[..., 2], trace, out=out, where=trace != 0)
    return out


def angle_to_vertical(sigma) -> np.ndarray:
    """Angle between the most compressive axis e_1 and the vertical z, in [0, 90] degrees."""
    _, e = principal(sigma)
    return np.degrees(np.arccos(np.clip(np.abs(e[..., 2, 0]), 0.0, 1.0)))


def projected_direction(sigma) -> tuple[np.ndarray, np.ndarray]:
    """(y, z) components of the most compressive axis e_1 [1], of length |e_1| projected on the
    (y, z) plane (1 in plane, 0 along x); the sign is arbitrary (see :func:`align_signs`)."""
    _, e = principal(sigma)
    return e[..., 1, 0], e[..., 2, 0]


def align_signs(u, v) -> tuple[np.ndarray, np.ndarray]:
    """Orient a headless direction field (u, v) on a (row, column) grid consistently.

    Grows a maximum spanning tree of the 4-neighbour grid from the longest vector, the weight of an edge
    being |u_a u_b + v_a v_b|: each cell joins through its most confidently aligned neighbour and is
    flipped to agree with it. Seams, unavoidable around a defect (a point around which the axis turns by
    180 degrees), fall where neighbours are least aligned. Cells with a NaN component are left alone.
    """
    u, v = np.array(u, float), np.array(v, float)
    rows, cols = u.shape
    valid = np.isfinite(u) & np.isfinite(v)
    done = ~valid
    heap = []
    while not done.all():
        length = np.where(done, -1.0, np.hypot(u, v))
        start = np.unravel_index(np.argmax(length), u.shape)
        heap.append((0.0, start, start))
        while heap:
            _, (i, j), (pi, pj) = heapq.heappop(heap)
            if done[i, j]:
                continue
            if u[i, j] * u[pi, pj] + v[i, j] * v[pi, pj] < 0:
                u[i, j], v[i, j] = -u[i, j], -v[i, j]
            done[i, j] = True
            for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
                if 0 <= a < rows and 0 <= b < cols and not done[a, b]:
                    heapq.heappush(heap, (-abs(u[a, b] * u[i, j] + v[a, b] * v[i, j]), (a, b), (i, j)))
    return u, v
