"""Coarse-grained stress (Sec. IV.A): integral identity, flat field of a uniform packing, convergence."""

import numpy as np
import pytest
from scipy.special import ndtr

from grains.analysis.coarse_grain import CUTOFF, Grid, field, x_averaged
from grains.analysis.stress import grain_stress


BOX = ((-3.0, -3.0, 0.0), (3.0, 3.0, 8.0))


def _moments(settled):
    state = settled.state()
    box = settled.params.box
    volume = 4.0 / 3.0 * np.pi * state.radius**3
    return state.x, volume[:, None, None] * grain_stress(state, box.lower, box.upper), box


def test_map_integrated_over_the_box_equals_sum_of_grain_moments(settled):
    """sum_cells sigma h^3 = sum_i V_i sigma_i: every kernel (walls reflected) integrates to 1 over the
    box and is integrated exactly over each cell, so the identity holds to rounding, 1e-12 of the largest
    component, for a grid (0.5 d) that does not resolve the kernel well."""
    x, moment, box = _moments(settled)
    grid = Grid(box.lower, box.upper, 0.5)
    total = moment.sum(axis=0)
    sigma = field(x, moment, grid, width=1.0)
    integral = sigma.sum(axis=(0, 1, 2)) * grid.cell_volume
    assert np.allclose(integral, total, rtol=0, atol=1e-12 * np.abs(total).max())


def test_x_average_is_the_mean_of_the_3d_field_over_x(settled):
    """<sigma>_x of the 2D shortcut equals the 3D map averaged over its x cells, to rounding (1e-12)."""
    x, moment, box = _moments(settled)
    grid = Grid(box.lower, box.upper, 0.5)
    full = field(x, moment, grid, width=1.0).mean(axis=0)          # (ny, nz, 3, 3)
    flat = x_averaged(x, moment, grid, width=1.0)                  # (nz, ny, 3, 3)
    scale = np.abs(full).max()
    assert np.allclose(np.swapaxes(flat, 0, 1), full, rtol=0, atol=1e-12 * scale)


def _lattice():
    axes = [np.arange(lo + 0.5, hi, 1.0) for lo, hi in zip(*BOX)]
    return np.stack([a.ravel() for a in np.meshgrid(*axes, indexing="ij")], axis=1)


@pytest.mark.parametrize("spacing", [0.5, 0.25, 0.1])
def test_uniform_lattice_gives_a_flat_map_up_to_the_walls(spacing):
    """A simple cubic lattice (spacing 1 d, half a spacing from each wall) with identical isotropic tensors
    s I gives sigma = s I / d^3 on every cell, walls included (their mirror images continue the lattice).
    1 %: the ripple of the lattice sum of a Gaussian cut off at 3 w (its jump there is 1 % of the peak)."""
    x = _lattice()
    s = 2.5
    moment = np.broadcast_to(s * np.eye(3), (len(x), 3, 3))
    sigma = field(x, moment, Grid(*BOX, spacing), width=1.0)
    assert np.allclose(sigma, s * np.eye(3), rtol=0, atol=1e-2 * s)
    off = sigma - np.trace(sigma, axis1=-2, axis2=-1)[..., None, None] / 3 * np.eye(3)
    assert np.abs(off).max() < 1e-12 * s                           # isotropic exactly


def _point_field(x, m, grid, width):
    """The continuous field at the cell centres, and the cells that no cut-off plane crosses."""
    exact = np.zeros(tuple(grid.cells(a) for a in range(3)))
    smooth = np.ones(exact.shape, bool)
    norm = ndtr(CUTOFF) - ndtr(-CUTOFF)
    for xi, mi in zip(x, m):
        factors = []
        for a in range(3):
            c, e = grid.centres(a), grid.edges(a)
            lo, hi = e[0], e[-1]
            g, straddle = np.zeros_like(c), np.zeros(c.size, bool)
            for centre in (xi[a], 2 * lo - xi[a], 2 * hi - xi[a]):
                inside = np.abs(c - centre) <= CUTOFF * width
                g += np.where(inside, np.exp(-0.5 * ((c - centre) / width) ** 2), 0.0)
                for cut in (centre - CUTOFF * width, centre + CUTOFF * width):
                    straddle |= (e[:-1] < cut) & (e[1:] > cut)
            factors.append(g / (width * np.sqrt(2 * np.pi) * norm))
            shape = [1, 1, 1]
            shape[a] = -1
            smooth &= ~straddle.reshape(shape)
        exact += mi * np.einsum("x,y,z->xyz", *factors)
    return exact, smooth


def test_cell_averages_converge_to_the_field_at_second_order():
    """Cell averages approach the continuous field at the cell centres as h^2 (midpoint rule), on the cells
    that no cut-off plane crosses: the error falls monotonically with h, by 4 per halving; tolerance: each
    ratio in [3, 5] (the largest h, 0.25 d = w / 4, is not yet asymptotic at 1 %)."""
    rng = np.random.default_rng(1)
    x = np.column_stack([rng.uniform(-2.7, 2.7, 5), rng.uniform(-2.7, 2.7, 5), rng.uniform(0.3, 7.7, 5)])
    m = rng.uniform(0.5, 1.5, 5)
    errors = []
    for h in (0.25, 0.125, 0.0625):
        grid = Grid(*BOX, h)
        exact, smooth = _point_field(x, m, grid, 1.0)
        errors.append(np.abs(field(x, m, grid, 1.0) - exact)[smooth].max())
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.0) & (ratios < 5.0)), (errors, ratios)


def test_grid_tiles_the_box_exactly():
    """L / spacing rounds to whole cells whose edges end on the walls (to rounding)."""
    grid = Grid((-5.0, -10.0, 0.0), (5.0, 10.0, 50.0), 0.3)
    assert [grid.cells(a) for a in range(3)] == [33, 67, 167]
    assert grid.edges(2)[-1] == pytest.approx(50.0, abs=1e-12)
    with pytest.raises(ValueError, match="spacing"):
        Grid((0, 0, 0), (1, 1, 1), 0.0)
