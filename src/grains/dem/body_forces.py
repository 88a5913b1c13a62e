"""Body forces on a grain's centre (Sec. II.D): gravity along -z and the focused force."""

import math

from numba import njit

from grains.dem._jit import INLINE


@njit(**INLINE)
def focused_force(x, y, z, F, sx, sy, sz):
    """f_z = F exp(-x^2/2s_x^2 - y^2/2s_y^2 - z^2/2s_z^2), the vertical force standing in for the
    acoustic radiation force  [m g].

    x, y, z [d] from the centre of the bottom wall; F [m g] amplitude (P_DEM = sqrt(F)); s [d].
    """
    return F * math.exp(-0.5 * ((x / sx) ** 2 + (y / sy) ** 2 + (z / sz) ** 2))


@njit(**INLINE)
def weight(m, g):
    """Vertical component of gravity on a grain of mass m [m]: -m g  [m g]."""
    return -m * g
