"""The laws of one contact (Sec. II.D): linear damped normal spring [Schafer 1996] and Cundall
tangential spring with history [Cundall & Strack 1979], capped at the Coulomb limit.

Conventions: n is the unit normal pointing from the partner (grain j or a wall) to grain i;
delta = r_i + r_j - |x_i - x_j| > 0 is the overlap; the contact point lies at mid-overlap, at
lever l_i = r_i - delta/2 from the centre of i (for a wall, on the wall plane). The relative
velocity of the contact point of i with respect to its partner is

    v_c = v_i - v_j + n x (l_i w_i + l_j w_j),

so that a rigid rotation of a touching pair gives v_c = 0 exactly. Forces returned act on i.
"""

import math

import numpy as np
from numba import njit

from grains.dem._jit import EXACT, INLINE


@njit(**INLINE)
def normal_damping(k_n, m_eff, dt, omega0, step, beta):
    """Dashpot coefficient with which the engine's collisions of effective mass m_eff rebound with e
    at time step dt (grains.dem.restitution):

    eta_n = 2 beta_d(Omega) sqrt(m_eff k_n),  Omega = sqrt(k_n / m_eff) dt,
    beta_d interpolated linearly in the table beta[k] at Omega = omega0 + k step.
    k_n [m g / d], m_eff [m], dt [sqrt(d/g)]  ->  eta_n [m sqrt(g / d)]
    """
    x = (math.sqrt(k_n / m_eff) * dt - omega0) / step
    k = min(max(int(math.floor(x)), 0), beta.shape[0] - 2)
    ratio = beta[k] + (x - k) * (beta[k + 1] - beta[k])
    return 2.0 * ratio * math.sqrt(m_eff * k_n)


@njit(**EXACT)
def wall_damping(m, k_n, dt, omega0, step, beta):
    """eta_n [m sqrt(g/d)] of each grain's wall contacts (m_eff = m [m]), as :func:`normal_damping`."""
    eta = np.empty(m.shape[0])
    for i in range(m.shape[0]):
        eta[i] = normal_damping(k_n, m[i], dt, omega0, step, beta)
    return eta


@njit(**INLINE)
def normal_force(delta, v_n, k_n, eta_n):
    """Linear damped spring: F_n = k_n delta - eta_n v_n  [m g], along n.

    delta [d] overlap; v_n [sqrt(g d)] normal relative velocity v_c . n (< 0 when closing).
    Not clipped at zero: the closed forms for e and t_c hold for this law.
    """
    return k_n * delta - eta_n * v_n


@njit(**INLINE)
def tangential_force(x0, x1, x2, n0, n1, n2, t0, t1, t2, twist, dt, k_t, eta_t, mu, f_n):
    """Cundall spring with history: from the spring (x0, x1, x2) of the last step, returns F_t on i
    [m g] and the new spring, (F0, F1, F2, xi0, xi1, xi2).

    1. carry the spring into the current tangent plane: remove its normal part, turn it about n by
       the mean spin of the two bodies about n (twist [1], an angle), and restore its length, so a
       rigid rotation of the pair leaves it unchanged in length and attached to both bodies;
    2. add the tangential slip v_t dt  (v_t = (t0, t1, t2) [sqrt(g d)], dt [sqrt(d/g)]);
    3. F_t = -k_t xi - eta_t v_t, capped at mu |F_n|; when capped, the spring is reset to the
       length that gives exactly the capped force: xi = -(F_t + eta_t v_t) / k_t.

    xi [d]; n unit normal; k_t [m g / d]; eta_t [m sqrt(g/d)]; mu [1]; f_n [m g].
    """
    length2 = x0 * x0 + x1 * x1 + x2 * x2
    if length2 > 0.0:
        s = x0 * n0 + x1 * n1 + x2 * n2
        x0 -= s * n0
        x1 -= s * n1
        x2 -= s * n2
        if twist != 0.0:
            c0 = n1 * x2 - n2 * x1
            c1 = n2 * x0 - n0 * x2
            c2 = n0 * x1 - n1 * x0
            x0 += twist * c0
            x1 += twist * c1
            x2 += twist * c2
        projected2 = x0 * x0 + x1 * x1 + x2 * x2
        if projected2 > 0.0:
            scale = math.sqrt(length2 / projected2)
            x0 *= scale
            x1 *= scale
            x2 *= scale
    x0 += t0 * dt
    x1 += t1 * dt
    x2 += t2 * dt
    f0 = -k_t * x0 - eta_t * t0
    f1 = -k_t * x1 - eta_t * t1
    f2 = -k_t * x2 - eta_t * t2
    f_t = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
    limit = mu * abs(f_n)
    if f_t > limit:
        if f_t > 0.0:
            scale = limit / f_t
            f0 *= scale
            f1 *= scale
            f2 *= scale
        x0 = -(f0 + eta_t * t0) / k_t
        x1 = -(f1 + eta_t * t1) / k_t
        x2 = -(f2 + eta_t * t2) / k_t
    return f0, f1, f2, x0, x1, x2


@njit(**INLINE)
def contact_force(x0, x1, x2, n0, n1, n2, delta, l_i, l_j, dv0, dv1, dv2, wi0, wi1, wi2, wj0, wj1, wj2,
                  dt, k_n, eta_n, k_t, eta_t, mu):
    """Total force on i (normal + tangential), the moment arm product c = n x F_t, and the new
    tangential spring, from the spring (x0, x1, x2) [d] of the last step.

    dv = v_i - v_j [sqrt(g d)]; w_i, w_j spins [sqrt(g/d)] (zero for a wall); l_i, l_j levers [d].
    Returns (F_n, F0, F1, F2, c0, c1, c2, xi0, xi1, xi2): torque on i is -l_i c, on j it is -l_j c
    [m g d]. A pure function: the batch kernel of grains.dem.forces vectorizes it.
    """
    a0 = l_i * wi0 + l_j * wj0
    a1 = l_i * wi1 + l_j * wj1
    a2 = l_i * wi2 + l_j * wj2
    u0 = dv0 + (n1 * a2 - n2 * a1)
    u1 = dv1 + (n2 * a0 - n0 * a2)
    u2 = dv2 + (n0 * a1 - n1 * a0)
    v_n = u0 * n0 + u1 * n1 + u2 * n2
    t0 = u0 - v_n * n0
    t1 = u1 - v_n * n1
    t2 = u2 - v_n * n2
    f_n = normal_force(delta, v_n, k_n, eta_n)
    twist = 0.5 * dt * ((wi0 + wj0) * n0 + (wi1 + wj1) * n1 + (wi2 + wj2) * n2)
    g0, g1, g2, x0, x1, x2 = tangential_force(x0, x1, x2, n0, n1, n2, t0, t1, t2, twist, dt, k_t, eta_t,
                                              mu, f_n)
    c0 = n1 * g2 - n2 * g1
    c1 = n2 * g0 - n0 * g2
    c2 = n0 * g1 - n1 * g0
    return f_n, f_n * n0 + g0, f_n * n1 + g1, f_n * n2 + g2, c0, c1, c2, x0, x1, x2
