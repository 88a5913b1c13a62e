"""Force kernel: every contact force and body force on every grain, summed in a fixed order.

Each grain i owns the pairs (i, j > i) of its half list: its thread computes them once, adds
them to i, and stores the force and the torque on j in the pair's slot. A second pass adds to
each grain the pairs in which it is the second member, in increasing order of the first member.
Every grain's sum therefore has one order (body, walls 0-5, partners above, partners below),
whatever the thread count and the rebuild history.
"""

import math

from numba import njit, prange

from grains.dem._jit import KERNEL
from grains.dem.body_forces import focused_force, weight
from grains.dem.contacts import contact_force
from grains.dem.walls import N_WALLS, wall_gap


# Per-grain status codes written by the kernels (0: fine).
NOT_FINITE = 1
OUTSIDE_BOX = 2
OVERLAP = 3
COINCIDENT = 4


@njit(parallel=True, **KERNEL)
def compute_forces(x, v, w, r, m, f, tq, status,
                   start, partner, xi, touch, eta_pair, pf, ptj,
                   wxi, wf, wmask, eta_wall,
                   lower, upper, dt, k_n, k_t, damping_t, mu, gravity,
                   F, sx, sy, sz, max_overlap):
    """Forces f and torques tq on every grain from body forces, walls and the pairs it owns.

    Updates the tangential springs xi (pairs) and wxi (grain-wall, row 6 i + k) in place, stores
    per-pair force on i (pf) and torque on j (ptj), and per grain-wall force on the grain (wf).
    Flags status[i] on an overlap beyond max_overlap x the smaller radius or coincident centres.
    """
    n = x.shape[0]
    for i in prange(n):
        xi0 = x[i, 0]
        xi1 = x[i, 1]
        xi2 = x[i, 2]
        f0 = 0.0
        f1 = 0.0
        f2 = weight(m[i], gravity)
        if F != 0.0:
            f2 += focused_force(xi0, xi1, xi2, F, sx, sy, sz)
        t0 = 0.0
        t1 = 0.0
        t2 = 0.0
        ri = r[i]
        mask = wmask[i]
        for k in range(N_WALLS):
            axis = k >> 1
            q = N_WALLS * i + k
            gap, sign = wall_gap(x[i, axis], lower[axis], upper[axis], k & 1)
            if gap < ri:
                delta = ri - gap
                if delta > max_overlap * ri:
                    status[i] = OVERLAP
                n0 = sign if axis == 0 else 0.0
                n1 = sign if axis == 1 else 0.0
                n2 = sign if axis == 2 else 0.0
                eta_n = eta_wall[i]
                _, g0, g1, g2, c0, c1, c2 = contact_force(
                    wxi, q, n0, n1, n2, delta, gap, 0.0, v[i, 0], v[i, 1], v[i, 2],
                    w[i, 0], w[i, 1], w[i, 2], 0.0, 0.0, 0.0, dt, k_n, eta_n, k_t, damping_t * eta_n, mu)
                wf[q, 0] = g0
                wf[q, 1] = g1
                wf[q, 2] = g2
                f0 += g0
                f1 += g1
                f2 += g2
                t0 -= gap * c0
                t1 -= gap * c1
                t2 -= gap * c2
                mask |= 1 << k
            elif mask & (1 << k):
                mask &= ~(1 << k)
                for a in range(3):
                    wxi[q, a] = 0.0
                    wf[q, a] = 0.0
        wmask[i] = mask
        for p in range(start[i], start[i + 1]):
            j = partner[p]
            d0 = xi0 - x[j, 0]
            d1 = xi1 - x[j, 1]
            d2 = xi2 - x[j, 2]
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            reach = ri + r[j]
            if r2 < reach * reach:
                if r2 == 0.0:
                    status[i] = COINCIDENT
                    continue
                dist = math.sqrt(r2)
                n0 = d0 / dist
                n1 = d1 / dist
                n2 = d2 / dist
                delta = reach - dist
                if delta > max_overlap * min(ri, r[j]):
                    status[i] = OVERLAP
                l_i = ri - 0.5 * delta
                l_j = r[j] - 0.5 * delta
                eta_n = eta_pair[p]
                _, g0, g1, g2, c0, c1, c2 = contact_force(
                    xi, p, n0, n1, n2, delta, l_i, l_j,
                    v[i, 0] - v[j, 0], v[i, 1] - v[j, 1], v[i, 2] - v[j, 2],
                    w[i, 0], w[i, 1], w[i, 2], w[j, 0], w[j, 1], w[j, 2],
                    dt, k_n, eta_n, k_t, damping_t * eta_n, mu)
                pf[p, 0] = g0
                pf[p, 1] = g1
                pf[p, 2] = g2
                ptj[p, 0] = -l_j * c0
                ptj[p, 1] = -l_j * c1
                ptj[p, 2] = -l_j * c2
                f0 += g0
                f1 += g1
                f2 += g2
                t0 -= l_i * c0
                t1 -= l_i * c1
                t2 -= l_i * c2
                touch[p] = 1
            elif touch[p]:
                touch[p] = 0
                xi[p, 0] = 0.0
                xi[p, 1] = 0.0
                xi[p, 2] = 0.0
        f[i, 0] = f0
        f[i, 1] = f1
        f[i, 2] = f2
        tq[i, 0] = t0
        tq[i, 1] = t1
        tq[i, 2] = t2
