"""Body forces on a grain's centre (Sec. II.D): gravity along -z and the focused force."""

import math

from numba import njit

from grains.dem._jit import INLINE


@njit(**INLINE)
def focused_force(x, y, z, D, body):
    """f_z = F (D/d)^k exp(-x^2/2s_x^2 - y^2/2s_y^2 - (z - z0)^2/2s_z^2), the vertical force standing
    in for the acoustic radiation force on a grain of diameter D  [m g].

    x, y, z [d] its centre from the centre of the bottom wall; D [d]; body (grains.dem.kernel_state.Body):
    F [m g] amplitude (P_DEM = sqrt(F)), s [d] widths, z0 [d] focal height, k [1] size exponent, whose
    factor D^k is only computed for k != 0 (so k = 0 is the paper's force, to the bit).
    """
    F = body.F
    if body.k != 0.0:
        F *= D ** body.k
    return F * math.exp(-0.5 * ((x / body.sx) ** 2 + (y / body.sy) ** 2 + ((z - body.z0) / body.sz) ** 2))


@njit(**INLINE)
def weight(m, g):
    """Vertical component of gravity on a grain of mass m [m]: -m g  [m g]."""
    return -m * g
