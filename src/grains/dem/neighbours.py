"""Neighbour search: a cell list feeding a Verlet list with a skin, and contact histories carried
across rebuilds.

The list is a half list in CSR form: for grain i, ``partner[start[i]:start[i+1]]`` holds the
grains j > i whose surfaces are closer than ``skin``, in increasing order. It stays valid until
some grain has moved by more than skin / 2 since the build. The order is canonical (it does not
depend on when the list was built nor on the thread count), so forces are summed in the same
order whatever the rebuild history: a run continued from a saved state is bit-identical to one
that never stopped.
"""

import numpy as np
from numba import njit, prange

from grains.dem._jit import EXACT
from grains.dem.contacts import normal_damping


@njit(**EXACT)
def _cell_grid(x, lower, upper, cell_min):
    """Cells of width >= cell_min [d] covering the box; returns (dims, width, cell index per grain)."""
    n = x.shape[0]
    dims = np.empty(3, np.int64)
    width = np.empty(3)
    for a in range(3):
        length = upper[a] - lower[a]
        dims[a] = max(1, int(length / cell_min))
        width[a] = length / dims[a]
    cell = np.empty(n, np.int64)
    for i in range(n):
        c = 0
        for a in range(3):
            k = int((x[i, a] - lower[a]) / width[a])
            k = min(max(k, 0), dims[a] - 1)
            c = c * dims[a] + k
        cell[i] = c
    return dims, width, cell


@njit(**EXACT)
def _sort_into_cells(cell, n_cells):
    """Counting sort of grains by cell: grains of cell c are order[cell_start[c]:cell_start[c+1]],
    in increasing index."""
    n = cell.shape[0]
    cell_start = np.zeros(n_cells + 1, np.int64)
    for i in range(n):
        cell_start[cell[i] + 1] += 1
    for c in range(n_cells):
        cell_start[c + 1] += cell_start[c]
    fill = cell_start[:-1].copy()
    order = np.empty(n, np.int64)
    for i in range(n):
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return cell_start, order


@njit(**EXACT)
def _scan_neighbours(i, x, r, skin, dims, cell, cell_start, order, out, write):
    """Count (and, if write, store into out from 0) the grains j > i within skin of i's surface."""
    c = cell[i]
    cz = c % dims[2]
    cy = (c // dims[2]) % dims[1]
    cx = c // (dims[2] * dims[1])
    count = 0
    for ax in range(max(cx - 1, 0), min(cx + 2, dims[0])):
        for ay in range(max(cy - 1, 0), min(cy + 2, dims[1])):
            for az in range(max(cz - 1, 0), min(cz + 2, dims[2])):
                cc = (ax * dims[1] + ay) * dims[2] + az
                for q in range(cell_start[cc], cell_start[cc + 1]):
                    j = order[q]
                    if j <= i:
                        continue
                    d0 = x[i, 0] - x[j, 0]
                    d1 = x[i, 1] - x[j, 1]
                    d2 = x[i, 2] - x[j, 2]
                    reach = r[i] + r[j] + skin
                    if d0 * d0 + d1 * d1 + d2 * d2 < reach * reach:
                        if write:
                            out[count] = j
                        count += 1
    return count


@njit(parallel=True, **EXACT)
def build_pairs(x, r, lower, upper, skin):
    """Half Verlet list of all pairs closer than skin [d] between surfaces: (start (n+1), partner).

    Cells are at least 2 max(r) + skin wide, so the 27 cells around a grain hold all its
    candidates; each grain's partners are sorted in increasing index.
    """
    n = x.shape[0]
    cell_min = 2.0 * r.max() + skin
    dims, width, cell = _cell_grid(x, lower, upper, cell_min)
    cell_start, order = _sort_into_cells(cell, dims[0] * dims[1] * dims[2])
    counts = np.zeros(n + 1, np.int64)
    dummy = np.empty(0, np.int64)
    for i in prange(n):
        counts[i + 1] = _scan_neighbours(i, x, r, skin, dims, cell, cell_start, order, dummy, False)
    start = np.cumsum(counts)
    partner = np.empty(start[n], np.int64)
    for i in prange(n):
        seg = partner[start[i]:start[i + 1]]
        _scan_neighbours(i, x, r, skin, dims, cell, cell_start, order, seg, True)
        seg.sort()
    return start, partner


@njit(parallel=True, **EXACT)
def carry_history(old_start, old_partner, old_values, old_touch, start, partner):
    """Copy each pair's per-pair values (its tangential spring, and at a restart its last force)
    and contact flag from the old list to the new one.

    Both lists are sorted per grain, so a merge walk finds each pair (i, j) in O(list length).
    Pairs new to the list start at zero (they were not in contact).
    """
    n = start.shape[0] - 1
    values = np.zeros((partner.shape[0], old_values.shape[1]))
    touch = np.zeros(partner.shape[0], np.uint8)
    for i in prange(n):
        q = old_start[i]
        q_end = old_start[i + 1]
        for p in range(start[i], start[i + 1]):
            j = partner[p]
            while q < q_end and old_partner[q] < j:
                q += 1
            if q < q_end and old_partner[q] == j:
                for a in range(old_values.shape[1]):
                    values[p, a] = old_values[q, a]
                touch[p] = old_touch[q]
    return values, touch


@njit(**EXACT)
def transpose(start, partner):
    """For each grain g, the pairs in which g is the second member: (tstart (n+1), tpair), with the
    pairs of each grain in increasing order of the first member."""
    n = start.shape[0] - 1
    tstart = np.zeros(n + 1, np.int64)
    for p in range(partner.shape[0]):
        tstart[partner[p] + 1] += 1
    for g in range(n):
        tstart[g + 1] += tstart[g]
    fill = tstart[:-1].copy()
    tpair = np.empty(partner.shape[0], np.int64)
    for i in range(n):
        for p in range(start[i], start[i + 1]):
            j = partner[p]
            tpair[fill[j]] = p
            fill[j] += 1
    return tstart, tpair


@njit(parallel=True, **EXACT)
def pair_constants(start, partner, r, m, k_n, dt, omega0, step, beta):
    """What the force kernel needs of each listed pair between rebuilds: (first, reach, eta_n).

    first: the pair's first grain i; reach = r_i + r_j [d]; eta_n the dashpot from the effective
    mass m_i m_j / (m_i + m_j) at time step dt [m sqrt(g/d)] (grains.dem.contacts.normal_damping,
    its table omega0, step, beta).
    """
    n = start.shape[0] - 1
    first = np.empty(partner.shape[0], np.int64)
    reach = np.empty(partner.shape[0])
    eta = np.empty(partner.shape[0])
    for i in prange(n):
        for p in range(start[i], start[i + 1]):
            j = partner[p]
            first[p] = i
            reach[p] = r[i] + r[j]
            eta[p] = normal_damping(k_n, m[i] * m[j] / (m[i] + m[j]), dt, omega0, step, beta)
    return first, reach, eta


def spatial_order(x, lower, width: float = 1.0) -> np.ndarray:
    """An order of the grains by position: layers of cells of ``width`` [d] from the bottom (z),
    then rows (y), then cells along x; the grains of one cell keep their order. Grains in contact
    then have near indices, so the force pass reads its partners from cache, and the threads'
    contiguous ranges of grains are horizontal slabs that share one layer of pairs. Returns the
    order: the new grain k is the old grain order[k]."""
    cell = np.floor((np.asarray(x) - np.asarray(lower)) / width).astype(np.int64)
    return np.lexsort((cell[:, 0], cell[:, 1], cell[:, 2]))


def thread_ranges(start, threads: int) -> np.ndarray:
    """Grain boundaries 0 = split[0] <= ... <= split[threads] = n of contiguous ranges of grains
    holding about equal numbers of listed pairs: the share of each thread in the force pass."""
    n = start.shape[0] - 1
    inner = np.searchsorted(start, np.arange(1, threads) * (start[n] / threads))
    return np.concatenate([[0], np.minimum(inner, n), [n]]).astype(np.int64)


@njit(**EXACT)
def crossing_pairs(start, partner, split):
    """For each grain i, cross[i]: the first of its listed pairs whose second member lies beyond the
    range of split holding i (a later thread's grain), or start[i+1] if none. Partners are sorted,
    so the crossing pairs of i are its last ones, cross[i]..start[i+1]-1."""
    cross = np.empty(start.shape[0] - 1, np.int64)
    for u in range(split.shape[0] - 1):
        for i in range(split[u], split[u + 1]):
            p = start[i + 1]
            while p > start[i] and partner[p - 1] >= split[u + 1]:
                p -= 1
            cross[i] = p
    return cross


@njit(**EXACT)
def crossing_blocks(start, cross, split, block):
    """The work items of the crossing stage: rows (g0, g1, m1) of at most ``block`` consecutive
    grains g0..g1-1 of one thread's range (ending at m1), from the first grain of the range that
    has a crossing pair on; ranges without crossing pairs give none."""
    rows = []
    for u in range(split.shape[0] - 1):
        m1 = split[u + 1]
        g = split[u]
        while g < m1 and cross[g] == start[g + 1]:
            g += 1
        for g0 in range(g, m1, block):
            rows.append((g0, min(g0 + block, m1), m1))
    out = np.empty((len(rows), 3), np.int64)
    for k in range(len(rows)):
        out[k, 0], out[k, 1], out[k, 2] = rows[k]
    return out
