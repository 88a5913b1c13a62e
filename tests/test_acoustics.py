"""Sec. II.B-C: transducer field, radiation pressure, streaming, and the forces on one grain."""

import numpy as np
import pytest
from scipy import special

from grains import acoustics as ac
from grains.errors import ConfigError

T = ac.TRANSDUCER
LAM = T.wavelength(ac.WATER)


def test_wavelength_is_300_um():
    """lambda = c_f / f = 1500 / 5e6 (exact)."""
    assert LAM == pytest.approx(300e-6, rel=1e-12)


def test_profiles_equal_P_max_at_focus():
    """Eq. (Px) at x -> 0 (2 J1(u) / u -> 1) and Eq. (Pz) at z = 0 give P_max (to rounding)."""
    assert ac.pressure_x(0.0, 2.5, T.a, T.l_f, LAM) == pytest.approx(2.5, rel=1e-12)
    assert ac.pressure_x(1e-12, 2.5, T.a, T.l_f, LAM) == pytest.approx(2.5, rel=1e-9)
    assert ac.pressure_z(0.0, 2.5, T.a, T.l_f, LAM) == pytest.approx(2.5, rel=1e-12)


def test_first_zero_of_the_lateral_profile():
    """Eq. (Px) vanishes at the first zero of J1: x = j_1,1 lambda l_f / (2 pi a) (to 1e-12 of P_max)."""
    x0 = special.jn_zeros(1, 1)[0] * LAM * T.l_f / (2 * np.pi * T.a)
    assert abs(ac.pressure_x(x0, 1.0, T.a, T.l_f, LAM)) < 1e-12


def test_focal_depth_fixes_the_sinc_convention():
    """Sec. II.B: -3 dB depth "2 mm". The normalized sinc gives 2.12 mm (paper's 2 mm rounded to one figure:
    within 1.5-2.5 mm); sin(u) / u would give 6.5 mm, outside."""
    assert 1.5e-3 < ac.focal_depth(T.a, T.l_f, LAM) < 2.5e-3
    k = T.a**2 / (2 * LAM * T.l_f)
    z = np.linspace(-5e-3, 8e-3, 130001)
    s = k * z / (z + T.l_f)
    unnormalized = T.l_f / (z + T.l_f) * np.where(s == 0, 1.0, np.sin(s) / np.where(s == 0, 1.0, s))
    inside = z[unnormalized >= 10 ** (-3 / 20)]
    assert inside[-1] - inside[0] > 6e-3


def test_focal_width_from_Px():
    """-3 dB width of Eq. (Px): u = 1.6163 where 2 J1(u) / u = 10^(-3/20), width 2 u lambda l_f / (2 pi a) =
    0.3082 mm (4 figures). Sec. II.B quotes a 0.6 mm spot diameter, which Eq. (Px) does not give."""
    assert ac.focal_width(T.a, T.l_f, LAM) == pytest.approx(0.3082e-3, rel=1e-3)


def test_focal_edges_are_at_minus_3_dB():
    """At the returned edges the profiles equal 10^(-3/20) (brentq tolerance, 1e-9)."""
    z_minus, z_plus = ac.focal_extent_z(T.a, T.l_f, LAM)
    half = ac.focal_width(T.a, T.l_f, LAM) / 2
    level = 10 ** (-3 / 20)
    for P in (ac.pressure_z(z_minus, 1, T.a, T.l_f, LAM), ac.pressure_z(z_plus, 1, T.a, T.l_f, LAM),
              ac.pressure_x(half, 1, T.a, T.l_f, LAM)):
        assert P == pytest.approx(level, abs=1e-9)
    with pytest.raises(ConfigError, match="level_db"):
        ac.focal_width(T.a, T.l_f, LAM, level_db=3.0)


def test_radiation_pressure_matched_impedance_limit():
    """Z_o = Z_f: R = 0, T = 1, Pi_rad = (1 - c_f / c_o) P^2 / (2 rho_f c_f^2) (exact to rounding)."""
    P, rho_f, c_f, c_o = 1e6, 1e3, 1500.0, 3000.0
    rho_o = rho_f * c_f / c_o
    expected = (1 - c_f / c_o) * P**2 / (2 * rho_f * c_f**2)
    assert ac.radiation_pressure(P, rho_f, c_f, rho_o, c_o) == pytest.approx(expected, rel=1e-12)


def test_radiation_pressure_rigid_limit():
    """Z_o -> infinity: R -> 1, T -> 0, Pi_rad -> 2 P^2 / (2 rho_f c_f^2) = P^2 / (rho_f c_f^2) (1e-6)."""
    assert ac.radiation_pressure(1e6, 1e3, 1500.0, 1e12, 1e6) == pytest.approx(1e12 / (1e3 * 1500.0**2), rel=1e-6)


def test_radiation_force_on_a_grain_matches_Sec_IIC():
    """Sec. II.C: f_rad ~ 1e-4 N ("~": factor 1.5 either way) and 35 m g (two figures: 34.5-35.5) at 1 MPa,
    d = 0.6 mm. Measured 9.78e-5 N, 35.3 m g."""
    table = ac.force_table(1.0e6)
    F, F_mg = (float(table[v].sel(force="F_rad")) for v in ("F", "F_mg"))
    assert 1e-4 / 1.5 < F < 1.5e-4
    assert 34.5 <= F_mg < 35.5


def test_streaming_velocity_matches_Sec_IIC():
    """Eq. (vs): v_s ~ 2 cm/s at 1 MPa, l_x = 0.3 mm, l_z = 2 mm (one figure: 1.5-2.5 cm/s); 2.10 cm/s with
    zeta / eta = 2.4. v_s scales as P^2 (exact)."""
    v = ac.streaming_velocity(1e6, T.f, ac.L_X, ac.L_Z)
    assert 0.015 <= v < 0.025
    assert ac.streaming_velocity(2e6, T.f, ac.L_X, ac.L_Z) == pytest.approx(4 * v, rel=1e-12)


def test_streaming_forces_match_Sec_IIC():
    """Eqs. (streaming), (drag): ~0.01 and ~0.04 m g at 1 MPa ("~": factor 2); measured 0.013, 0.043."""
    table = ac.force_table(1.0e6)
    inertia, drag = (float(table.F_mg.sel(force=f)) for f in ("F_inertia", "F_drag"))
    assert 0.005 < inertia < 0.02
    assert 0.02 < drag < 0.08
    assert float(table.F_mg.sel(force="F_rad")) / drag > 100  # "two orders of magnitude" smaller


def test_force_scalings_with_P():
    """f_rad, f_drag ~ P^2 and f_inertia ~ P^4 (exact to rounding)."""
    ds = ac.acoustic_forces([0.5e6, 1e6])
    r = ds.isel(P=1) / ds.isel(P=0)
    assert float(r.F_rad) == pytest.approx(4.0, rel=1e-12)
    assert float(r.F_drag) == pytest.approx(4.0, rel=1e-12)
    assert float(r.F_inertia) == pytest.approx(16.0, rel=1e-12)


def test_force_dataset_attrs_and_bad_input():
    ds = ac.acoustic_forces(np.geomspace(1e5, 1.2e6, 5))
    for name, var in ds.variables.items():
        assert {"units", "long_name"} <= set(var.attrs), name
    assert ds.F_rad_mg.attrs["reduced_units"] == "m g"
    with pytest.raises(ConfigError, match="P ="):
        ac.acoustic_forces([-1.0])
