"""The six planar walls of the box: geometry of a grain-wall contact.

Walls are numbered k = 2 a + s for axis a in (x, y, z) and side s (0: the wall at the lower
bound, whose inward normal is +e_a; 1: the wall at the upper bound, normal -e_a). A wall is a
partner of zero radius and infinite mass: the contact law of :mod:`grains.dem.contacts` applies
with m_eff = m_i, lever l_i = distance from the centre to the plane, and l_j = 0.
"""

import numpy as np
from numba import njit

from grains.dem._jit import INLINE

N_WALLS = 6
NAMES = ("x_low", "x_high", "y_low", "y_high", "bottom", "top")
FLOOR = NAMES.index("bottom")   # the wall with friction dem.contact.mu_floor; the others have mu_wall


@njit(**INLINE)
def wall_gap(coord, lower, upper, side):
    """Distance from a centre at coordinate coord [d] to wall side (0 lower, 1 upper) along its axis,
    and the sign of the wall's inward normal along that axis."""
    if side == 0:
        return coord - lower, 1.0
    return upper - coord, -1.0


def wall_normals() -> np.ndarray:
    """Inward unit normals of the six walls, (6, 3)."""
    normals = np.zeros((N_WALLS, 3))
    for k in range(N_WALLS):
        normals[k, k // 2] = 1.0 if k % 2 == 0 else -1.0
    return normals
