"""Correlation coefficient between two pressure maps at rest, Eq. (correl) of Sec. IV.A.

    C(n_p) = <Pi~(r, n_p) Pi~(r, n_p + 1)> / sqrt(<Pi~^2(r, n_p)> <Pi~^2(r, n_p + 1)>)      [1]

Pi~ = Pi - <Pi>, averages over the map cells r. C is the Pearson coefficient of the two maps over
their cells: 1 for identical maps, unchanged by adding a constant to a map or scaling it by a
positive factor, -1 for a negated map. Rest state n_p is the packing after n_p pulses, so C(n_p)
spans pulse n_p + 1.
"""

from __future__ import annotations

import numpy as np


def correlation(a, b, mask=None) -> float:
    """C of two maps a, b of the same shape [any unit], over the cells where ``mask`` is True."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        raise ValueError(f"maps of shapes {a.shape} and {b.shape}: must be equal")
    if mask is not None:
        a, b = a[mask], b[mask]
    da, db = a - a.mean(), b - b.mean()
    return float(np.mean(da * db) / np.sqrt(np.mean(da**2) * np.mean(db**2)))


def successive_correlation(Pi, mask=None) -> np.ndarray:
    """C(n_p) between the maps of rest states n_p and n_p + 1, for a stack Pi (pulse, ...), (pulse - 1,)."""
    Pi = np.asarray(Pi, float)
    return np.array([correlation(Pi[k], Pi[k + 1], mask) for k in range(Pi.shape[0] - 1)])
