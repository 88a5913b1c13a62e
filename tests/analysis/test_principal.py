"""Principal stresses and directions (Sec. IV.A, Fig. 6(b)): known tensors, headless directions."""

import numpy as np
import pytest

from grains.analysis import principal


def _rotated(values, angle):
    """diag(values) rotated by ``angle`` about x (in the (y, z) plane)."""
    c, s = np.cos(angle), np.sin(angle)
    r = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    return r @ np.diag(values) @ r.T


def test_principal_values_axes_anisotropy_and_angle_of_a_rotated_tensor():
    """diag(1, 2, 5) with 5 along z, tilted 30 degrees about x: s = (5, 2, 1), e_1 at 30 degrees from z,
    A = (5 - 1) / 8; to rounding (1e-12)."""
    sigma = _rotated([1.0, 2.0, 5.0], np.radians(30))
    s, e = principal.principal(sigma)
    assert np.allclose(s, [5, 2, 1], atol=1e-12)
    assert np.allclose(sigma @ e[:, 0], 5 * e[:, 0], atol=1e-12)
    assert abs(principal.anisotropy(sigma) - 0.5) < 1e-12
    assert abs(principal.angle_to_vertical(sigma) - 30.0) < 1e-10
    u, v = principal.projected_direction(sigma)
    assert np.hypot(u, v) == pytest.approx(1.0, abs=1e-12)        # in the (y, z) plane
    assert np.degrees(np.arccos(abs(v))) == pytest.approx(30.0, abs=1e-10)


def test_anisotropy_is_nan_for_an_empty_cell_and_angle_is_headless():
    """Zero tensor: A undefined (NaN); a tensor and its axis flipped give the same angle (headless)."""
    assert np.isnan(principal.anisotropy(np.zeros((3, 3))))
    a = principal.angle_to_vertical(_rotated([1, 1, 3], np.radians(100)))
    assert abs(a - 80.0) < 1e-10                                   # 100 degrees from z is 80 from -z


def test_align_signs_makes_a_randomly_flipped_smooth_field_consistent():
    """A smooth field (axis turning slowly, arch-like) with random signs flipped back: every pair of
    neighbours has a positive dot product after alignment (exact, a sign test)."""
    z, y = np.meshgrid(np.linspace(0, 1, 20), np.linspace(-1, 1, 30), indexing="ij")
    angle = 0.8 * y * (1 - z)                                      # tilt from the vertical
    rng = np.random.default_rng(0)
    sign = rng.choice([-1.0, 1.0], size=angle.shape)
    u, v = principal.align_signs(sign * np.sin(angle), sign * np.cos(angle))
    assert np.all(u[:, 1:] * u[:, :-1] + v[:, 1:] * v[:, :-1] > 0)
    assert np.all(u[1:] * u[:-1] + v[1:] * v[:-1] > 0)
