"""Force kernels: every contact force and body force on every grain, summed in a fixed order.

``body_and_walls`` gives a grain's body forces and walls 0-5, before any pair. The contact law
then runs once on every touching pair (i, j > i) of the half list, in batches the compiler
vectorizes, and adds its results to both grains at once, pair after pair in increasing order, so
that each grain receives its partners below (increasing i), then above (increasing j).

On several threads each owns a contiguous range of grains (about equal numbers of pairs) and
adds to its own grains only. The pairs crossing to a later range (1.7 % of the pairs of the paper's
packing on 2 threads, numbered by position; 5.3 % in insertion order) are computed first and stored
(``crossing_forces``); then each thread adds the crossing pairs its grains receive, runs its other
pairs, and adds its own crossing pairs last (``pair_forces``): the same additions in the same order
as on one thread.

Every grain's sum therefore has one order (body, walls, partners below, partners above), and
every contact one result (batches hold whole contacts), whatever the thread count and the rebuild
history: 1 and 2 threads give the same numbers bit for bit.
"""

import math

import numpy as np
from numba import njit, prange

from grains.dem._jit import INLINE, KERNEL
from grains.dem.body_forces import focused_force, weight
from grains.dem.contacts import contact_force
from grains.dem.walls import FLOOR, N_WALLS, wall_gap


# Per-grain status codes written by the kernels (0: fine).
NOT_FINITE = 1
OUTSIDE_BOX = 2
OVERLAP = 3
COINCIDENT = 4

BLOCK = 64      # grains per batch sweep of the pair kernels


# A batch of the contact law: row k of contact c at k * CHUNK + c, so that every row is a
# contiguous run at a fixed distance from the others (the compiler vectorizes contact_batch).
CHUNK = 128
(D0, D1, D2, R_I, R_J, DV0, DV1, DV2, WI0, WI1, WI2, WJ0, WJ1, WJ2, ETA, XI0, XI1, XI2,   # inputs
 F0, F1, F2, TI0, TI1, TI2, TJ0, TJ1, TJ2, DELTA) = range(28)                           # outputs
ROWS = 28


@njit(**INLINE)
def at(row, c):
    """Index of contact c's entry in row ``row`` of a batch."""
    return row * CHUNK + c


@njit(**INLINE)
def _release(p, pairs):
    """Forget the spring of pair p and zero its stored force and torques (it stopped touching)."""
    for a in range(3):
        pairs.xi[p, a] = 0.0
        pairs.pf[p, a] = 0.0
        pairs.pti[p, a] = 0.0
        pairs.ptj[p, a] = 0.0


@njit(**INLINE)
def _block_pairs(lo, hi, m1, batch, grains, pairs, law, added):
    """The contact law on the touching pairs among listed pairs lo..hi-1, in increasing order: those
    whose second grain lies below m1 (added True), or the crossing ones, from m1 on (added False).

    A first sweep marks the pairs whose surfaces overlap (touch), releases those that stopped
    touching, and lists the touching ones in ``contact[lo:]`` without a branch per pair; then,
    CHUNK contacts at a time, their inputs are copied into ``batch``, the contact law runs on the
    batch (``contact_batch``) and its results are copied out: the spring (xi) and the
    force on i (pf) to the pair's slot, and then either the torques on i (pti) and j (ptj) to the
    slot too (added False), or force and torques added at once to f and tq of both grains (added
    True). Flags status[i] on an overlap beyond max_overlap x the smaller radius or coincident
    centres.
    """
    x = grains.x
    first = pairs.first
    partner = pairs.partner
    reach = pairs.reach
    touch = pairs.touch
    contact = pairs.contact
    k = lo
    for p in range(lo, hi):
        j = partner[p]
        if (j < m1) != added:
            continue
        i = first[p]
        d0 = x[i, 0] - x[j, 0]
        d1 = x[i, 1] - x[j, 1]
        d2 = x[i, 2] - x[j, 2]
        now = d0 * d0 + d1 * d1 + d2 * d2 < reach[p] * reach[p]
        if touch[p] > now:
            _release(p, pairs)
        touch[p] = now
        contact[k] = p
        k += now
    for q0 in range(lo, k, CHUNK):
        count = min(CHUNK, k - q0)
        for c in range(count):
            _stage(batch, c, contact[q0 + c], grains, pairs)
        contact_batch(batch, count, law)
        for c in range(count):
            p = contact[q0 + c]
            for a in range(3):
                pairs.xi[p, a] = batch[at(XI0 + a, c)]
                pairs.pf[p, a] = batch[at(F0 + a, c)]
            if not added:
                for a in range(3):
                    pairs.pti[p, a] = batch[at(TI0 + a, c)]
                    pairs.ptj[p, a] = batch[at(TJ0 + a, c)]
            _check(batch, c, first[p], grains.status, law.max_overlap)
        if added:
            _add_to_grains(batch, count, contact[q0:q0 + count], pairs, grains)


@njit(**INLINE)
def _add_to_grains(batch, count, contacts, pairs, grains):
    """Add the force and torques of each contact of the batch (pair contacts[c]) to both grains, in
    order: f_i += F, f_j -= F, tq_i += T_i, tq_j += T_j [m g], [m g d]. The contacts of one first
    member i are consecutive, and none of them has i as its second member (j > i), so i's sums run
    in registers from f_i and are stored once: the same additions in the same order as one by one."""
    first = pairs.first
    partner = pairs.partner
    f = grains.f
    tq = grains.tq
    i = -1
    f0 = f1 = f2 = t0 = t1 = t2 = 0.0
    for c in range(count):
        p = contacts[c]
        if first[p] != i:
            if i >= 0:
                store_force(f, tq, i, f0, f1, f2, t0, t1, t2)
            i = first[p]
            f0, f1, f2, t0, t1, t2 = f[i, 0], f[i, 1], f[i, 2], tq[i, 0], tq[i, 1], tq[i, 2]
        j = partner[p]
        f0 += batch[at(F0, c)]
        f1 += batch[at(F1, c)]
        f2 += batch[at(F2, c)]
        t0 += batch[at(TI0, c)]
        t1 += batch[at(TI1, c)]
        t2 += batch[at(TI2, c)]
        for a in range(3):
            f[j, a] -= batch[at(F0 + a, c)]
            tq[j, a] += batch[at(TJ0 + a, c)]
    if i >= 0:
        store_force(f, tq, i, f0, f1, f2, t0, t1, t2)


@njit(**INLINE)
def store_force(f, tq, i, f0, f1, f2, t0, t1, t2):
    """f[i] = (f0, f1, f2) [m g], tq[i] = (t0, t1, t2) [m g d]."""
    f[i, 0] = f0
    f[i, 1] = f1
    f[i, 2] = f2
    tq[i, 0] = t0
    tq[i, 1] = t1
    tq[i, 2] = t2


@njit(parallel=True, **KERNEL)
def crossing_forces(grains, pairs, law):
    """First stage of the pair forces on several threads: the pairs crossing from one thread's range
    of grains to a later one, whose force on i (pf) and torques on i (pti) and j (ptj) are stored
    in the pair's slot for ``pair_forces``. pairs.crossing: rows (g0, g1, m1) of grains g0..g1-1
    whose pairs with a second grain from m1 on cross (grains.dem.neighbours.crossing_blocks);
    shared out between the threads."""
    for b in prange(pairs.crossing.shape[0]):
        batch = np.empty(ROWS * CHUNK)
        g0, g1, m1 = pairs.crossing[b, 0], pairs.crossing[b, 1], pairs.crossing[b, 2]
        _block_pairs(pairs.start[g0], pairs.start[g1], m1, batch, grains, pairs, law, False)


@njit(parallel=True, **KERNEL)
def pair_forces(grains, pairs, law):
    """Every touching listed pair's force and torques added to f [m g] and tq [m g d] of both grains,
    after ``crossing_forces``. Thread u owns grains split[u]..split[u+1]-1: it adds to them the
    stored crossing pairs they are the second member of (first members below its range, increasing),
    then runs the contact law on its other pairs in increasing order, adding each to both grains at
    once (blocks of BLOCK grains), then adds its own stored crossing pairs (increasing j, the last
    partners above). Each grain therefore receives its partners below (increasing first member),
    then above (increasing j), whatever the thread count. pf (force on i) and xi are kept per pair
    for the saved state and the stresses.

    The loop runs as a prange even on one thread: numba compiles a prange body with its arrays
    marked as not aliasing each other, which the batches need to run at full speed (measured: the
    same loop in a plain function is 1.6x slower)."""
    for u in prange(pairs.split.shape[0] - 1):
        batch = np.empty(ROWS * CHUNK)
        start = pairs.start
        m0 = pairs.split[u]
        m1 = pairs.split[u + 1]
        if m0 > 0:
            _add_received(m0, m1, pairs, grains)
        for g0 in range(m0, m1, BLOCK):
            _block_pairs(start[g0], start[min(g0 + BLOCK, m1)], m1, batch, grains, pairs, law, True)
        if m1 < start.shape[0] - 1:
            _add_crossing(m0, m1, pairs, grains)


@njit(**INLINE)
def _add_received(m0, m1, pairs, grains):
    """Add to each grain g of m0..m1-1 the stored pairs of which it is the second member and whose
    first member lies below m0, in increasing first member (they come first among its partners). A
    pair not touching stores zeros, so every such listed pair is added, without a branch."""
    tstart = pairs.tstart
    tpair = pairs.tpair
    first = pairs.first
    pf = pairs.pf
    ptj = pairs.ptj
    f = grains.f
    tq = grains.tq
    for g in range(m0, m1):
        q = tstart[g]
        if q == tstart[g + 1] or first[tpair[q]] >= m0:
            continue
        f0, f1, f2, t0, t1, t2 = f[g, 0], f[g, 1], f[g, 2], tq[g, 0], tq[g, 1], tq[g, 2]
        while q < tstart[g + 1] and first[tpair[q]] < m0:
            p = tpair[q]
            f0 -= pf[p, 0]
            f1 -= pf[p, 1]
            f2 -= pf[p, 2]
            t0 += ptj[p, 0]
            t1 += ptj[p, 1]
            t2 += ptj[p, 2]
            q += 1
        store_force(f, tq, g, f0, f1, f2, t0, t1, t2)


@njit(**INLINE)
def _add_crossing(m0, m1, pairs, grains):
    """Add to each grain i of m0..m1-1 its stored crossing pairs cross[i]..start[i+1]-1 (increasing
    j, the last of its partners above)."""
    start = pairs.start
    cross = pairs.cross
    pf = pairs.pf
    pti = pairs.pti
    f = grains.f
    tq = grains.tq
    for i in range(m0, m1):
        if cross[i] == start[i + 1]:
            continue
        f0, f1, f2, t0, t1, t2 = f[i, 0], f[i, 1], f[i, 2], tq[i, 0], tq[i, 1], tq[i, 2]
        for p in range(cross[i], start[i + 1]):
            f0 += pf[p, 0]
            f1 += pf[p, 1]
            f2 += pf[p, 2]
            t0 += pti[p, 0]
            t1 += pti[p, 1]
            t2 += pti[p, 2]
        store_force(f, tq, i, f0, f1, f2, t0, t1, t2)


@njit(**INLINE)
def _stage(batch, c, p, grains, pairs):
    """Copy the inputs of pair p's contact law into entry c of the batch."""
    x = grains.x
    v = grains.v
    w = grains.w
    r = grains.r
    i = pairs.first[p]
    j = pairs.partner[p]
    for a in range(3):
        batch[at(D0 + a, c)] = x[i, a] - x[j, a]
        batch[at(DV0 + a, c)] = v[i, a] - v[j, a]
        batch[at(WI0 + a, c)] = w[i, a]
        batch[at(WJ0 + a, c)] = w[j, a]
        batch[at(XI0 + a, c)] = pairs.xi[p, a]
    batch[at(R_I, c)] = r[i]
    batch[at(R_J, c)] = r[j]
    batch[at(ETA, c)] = pairs.eta_pair[p]


@njit(**INLINE)
def _check(batch, c, i, status, max_overlap):
    """Flag status[i] if contact c of the batch overlaps by more than max_overlap x the smaller
    radius, or if its centres coincide (then its normal is undefined and its results NaN)."""
    if batch[at(DELTA, c)] > max_overlap * min(batch[at(R_I, c)], batch[at(R_J, c)]):
        status[i] = OVERLAP
    if batch[at(D0, c)] == 0.0 and batch[at(D1, c)] == 0.0 and batch[at(D2, c)] == 0.0:
        status[i] = COINCIDENT


@njit(**KERNEL)
def contact_batch(batch, count, law):
    """The contact law (grains.dem.contacts.contact_force) on the first ``count`` contacts of a
    batch: geometry (normal, overlap, levers) from the centre distance and radii, then force on i,
    torques on i and j, new spring (in place) and overlap. No branch the compiler cannot turn into
    a select: the loop runs several contacts per instruction."""
    for c in range(count):
        d0 = batch[at(D0, c)]
        d1 = batch[at(D1, c)]
        d2 = batch[at(D2, c)]
        r_i = batch[at(R_I, c)]
        r_j = batch[at(R_J, c)]
        dist = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        delta = r_i + r_j - dist
        l_i = r_i - 0.5 * delta
        l_j = r_j - 0.5 * delta
        eta_n = batch[at(ETA, c)]
        _, g0, g1, g2, c0, c1, c2, x0, x1, x2 = contact_force(
            batch[at(XI0, c)], batch[at(XI1, c)], batch[at(XI2, c)], d0 / dist, d1 / dist, d2 / dist,
            delta, l_i, l_j, batch[at(DV0, c)], batch[at(DV1, c)], batch[at(DV2, c)],
            batch[at(WI0, c)], batch[at(WI1, c)], batch[at(WI2, c)],
            batch[at(WJ0, c)], batch[at(WJ1, c)], batch[at(WJ2, c)],
            law.dt, law.k_n, eta_n, law.k_t, law.damping_t * eta_n, law.mu)
        batch[at(XI0, c)] = x0
        batch[at(XI1, c)] = x1
        batch[at(XI2, c)] = x2
        batch[at(F0, c)] = g0
        batch[at(F1, c)] = g1
        batch[at(F2, c)] = g2
        batch[at(TI0, c)] = -l_i * c0
        batch[at(TI1, c)] = -l_i * c1
        batch[at(TI2, c)] = -l_i * c2
        batch[at(TJ0, c)] = -l_j * c0
        batch[at(TJ1, c)] = -l_j * c1
        batch[at(TJ2, c)] = -l_j * c2
        batch[at(DELTA, c)] = delta


@njit(**INLINE)
def body_and_walls(i, grains, walls, law, body):
    """Force and torque on grain i from its body forces, then walls 0-5: (f0, f1, f2, t0, t1, t2)
    [m g], [m g d].

    Runs the contact law of each touching wall, with friction law.mu_floor on the floor and law.mu_wall
    on the five others: updates its spring wxi (row 6 i + k) and its force wf in place. Flags
    status[i] on a wall overlap beyond max_overlap x the radius.
    """
    x = grains.x
    v = grains.v
    w = grains.w
    wxi = walls.wxi
    wf = walls.wf
    xi0 = x[i, 0]
    xi1 = x[i, 1]
    xi2 = x[i, 2]
    ri = grains.r[i]
    f0 = 0.0
    f1 = 0.0
    f2 = weight(grains.m[i], body.gravity)
    if body.F != 0.0:
        f2 += focused_force(xi0, xi1, xi2, 2.0 * ri, body)
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    mask = walls.wmask[i]
    for k in range(N_WALLS):
        axis = k >> 1
        q = N_WALLS * i + k
        gap, sign = wall_gap(x[i, axis], walls.lower[axis], walls.upper[axis], k & 1)
        if gap < ri:
            delta = ri - gap
            if delta > law.max_overlap * ri:
                grains.status[i] = OVERLAP
            n0 = sign if axis == 0 else 0.0
            n1 = sign if axis == 1 else 0.0
            n2 = sign if axis == 2 else 0.0
            eta_n = walls.eta_wall[i]
            _, g0, g1, g2, c0, c1, c2, wxi[q, 0], wxi[q, 1], wxi[q, 2] = contact_force(
                wxi[q, 0], wxi[q, 1], wxi[q, 2], n0, n1, n2, delta, gap, 0.0, v[i, 0], v[i, 1], v[i, 2],
                w[i, 0], w[i, 1], w[i, 2], 0.0, 0.0, 0.0, law.dt, law.k_n, eta_n, law.k_t,
                law.damping_t * eta_n, law.mu_floor if k == FLOOR else law.mu_wall)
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
    walls.wmask[i] = mask
    return f0, f1, f2, t0, t1, t2
