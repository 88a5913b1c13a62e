"""Stress trajectories of headless axis fields against their closed-form integral curves."""

import numpy as np
import pytest

from grains.analysis import trajectories

CENTRES = np.arange(41) * 0.5 - 10.0                 # cell centres [d], -10 to 10 by 0.5


def flipped(u, v, seed=0):
    """The same axes with random signs: a headless field as eigen-decomposition returns it."""
    sign = np.random.default_rng(seed).choice([-1.0, 1.0], size=u.shape)
    return sign * u, sign * v


def polar_angle():
    """The polar angle atan2(z, y) of every cell centre (z rows, y columns)."""
    z, y = np.meshgrid(CENTRES, CENTRES, indexing="ij")
    return np.arctan2(z, y)


def test_trajectories_of_concentric_axes_are_circles():
    """Axes tangent to circles around the origin (a +1 defect), signs random: every trajectory keeps
    its radius to 1e-3 d (midpoint rule, step 0.1 d), closes on itself instead of winding twice, and
    the lines fill the field."""
    theta = polar_angle()
    u, v = flipped(-np.sin(theta), np.cos(theta))
    lines = trajectories.stress_trajectories(CENTRES, CENTRES, u, v, spacing=1.0)
    assert len(lines) > 10
    for line in lines:
        radius = np.hypot(*line.T)
        if radius.min() > 1.5:                               # off the defect's core
            assert np.ptp(radius) < 1e-3 * radius.mean()
            turned = np.unwrap(np.arctan2(line[:, 1], line[:, 0]))
            assert np.ptp(turned) < 2 * np.pi + 0.5          # at most one turn: a loop ends the line


def test_trajectories_cross_the_seam_of_a_half_integer_defect():
    """The axis at half the polar angle (a +1/2 defect) has no continuous orientation; its integral
    curves are the parabolas r - y = constant. Traced on the randomly signed field, every trajectory
    keeps r - y to 1e-3 d, never turns back (successive steps point the same way), and the lines that
    pass left of the defect cross the line y < 0, z = 0 where the field's angle jumps by pi."""
    theta = polar_angle()
    u, v = flipped(np.cos(theta / 2), np.sin(theta / 2))
    lines = trajectories.stress_trajectories(CENTRES, CENTRES, u, v, spacing=1.0)
    crossings = 0
    for line in lines:
        radius = np.hypot(*line.T)
        if radius.min() < 1.5:
            continue
        invariant = radius - line[:, 0]
        assert np.ptp(invariant) < 1e-3 * (1 + invariant.mean())
        steps = np.diff(line, axis=0)
        assert np.all(np.einsum("ij,ij->i", steps[1:], steps[:-1]) > 0)
        left = line[:, 0] < -1
        crossings += np.any(np.diff(np.sign(line[left, 1])) != 0)
    assert crossings >= 3


def test_no_trajectory_enters_a_cell_without_an_axis():
    """Cells with NaN axes (above the pile) end the lines next to them."""
    z, _ = np.meshgrid(CENTRES, CENTRES, indexing="ij")
    u, v = np.zeros_like(z), np.ones_like(z)                 # vertical axes
    u[z > 5], v[z > 5] = np.nan, np.nan
    lines = trajectories.stress_trajectories(CENTRES, CENTRES, u, v, spacing=1.0)
    assert lines and all(line[:, 1].max() <= 5.0 + 1e-9 for line in lines)
    assert all(np.allclose(line[:, 0], line[0, 0]) for line in lines)   # vertical lines stay vertical


@pytest.mark.parametrize("spacing", [0.5, 2.0])
def test_spacing_sets_the_number_of_lines(spacing):
    """Uniform vertical axes on the 20 d wide field: one line per column of squares, seeded at the
    squares' centres, spacing apart, each the field's full height."""
    shape = (CENTRES.size, CENTRES.size)
    lines = trajectories.stress_trajectories(CENTRES, CENTRES, np.zeros(shape), np.ones(shape), spacing)
    columns = np.unique(np.round([line[0, 0] for line in lines], 9))
    assert len(lines) == len(columns) == int(20 // spacing)
    np.testing.assert_allclose(np.diff(columns), spacing)
    assert all(np.ptp(line[:, 1]) > 20 - 2 * 0.1 for line in lines)
