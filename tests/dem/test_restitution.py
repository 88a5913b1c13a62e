"""Restitution of the discrete collision (grains.dem.restitution): the closed form against the step map
iterated, the damping that rebounds with e at any time step, and the engine against both."""


import numpy as np
import pytest

from grains.dem import restitution
from grains.dem.params import ContactParams, largest_dt_fraction, shortest_collision
from grains.dem.restitution import collision, continuous_damping_ratio, damping_ratios, mean_restitution
from grains.dem.scenes import phased_collisions, size_range

K_N = 1.0e4
CONTACTS = {"d_min pair": (0.4, 0.4), "d_min, d_max pair": (0.4, 0.6), "d_max pair": (0.6, 0.6),
            "d_min on a wall": (0.4,), "d_max on a wall": (0.6,)}
GRAINS = size_range([0.4, 0.6])      # diameters 0.8 to 1.2, as the paper's


def _iterated(beta, omega_dt, s):
    """The step map of a contact iterated collision by collision: (e, t_c [steps]) per phase."""
    e, t_c = [], []
    for phase in s:
        delta, w, n, t_in = -phase, 1.0, 0, phase
        while True:
            before, delta = delta, delta + w
            n += 1
            if delta > 0:
                w = (1.0 - 2.0 * beta * omega_dt) * w - omega_dt**2 * delta
            elif before > 0:
                e.append(-w)
                t_c.append(n - 1 + before / (before - delta) - t_in)
                break
    return np.array(e), np.array(t_c)


@pytest.mark.parametrize("e", [0.1, 0.5, 0.86, 0.99])
@pytest.mark.parametrize("omega_dt", [0.05, 0.2, 0.4, 0.8])
def test_closed_form_is_the_step_map_iterated(e, omega_dt):
    """e(s) and t_c(s) from the eigenvalues equal the map iterated step by step to 1e-12, at 97 phases."""
    beta = continuous_damping_ratio(e)
    if beta >= 1.0 - 0.5 * omega_dt:
        pytest.skip("overdamped step map")
    s = np.linspace(0.0, 1.0, 97, endpoint=False)
    e_closed, t_closed = collision(beta, omega_dt, s)
    e_steps, t_steps = _iterated(beta, omega_dt, s)
    np.testing.assert_allclose(e_closed, e_steps, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(t_closed, t_steps, rtol=1e-12)


@pytest.mark.parametrize("e", [0.1, 0.5, 0.86, 0.99])
@pytest.mark.parametrize("omega_dt", [0.01, 0.1, 0.4, 0.8])
def test_applied_damping_rebounds_with_e_on_average_over_entry_phases(e, omega_dt):
    """beta_d: the exact phase mean is e to 1e-12, and 2e5 phases sampled agree with it to 1e-5 (a
    jump of e(s) at each change of the exit step costs the sampling its size / 2e5)."""
    beta = float(damping_ratios(e, np.array([omega_dt]))[0])
    assert float(mean_restitution(beta, omega_dt)) == pytest.approx(e, rel=1e-12)
    sampled, _ = collision(beta, omega_dt, (np.arange(200000) + 0.5) / 200000)
    assert sampled.mean() == pytest.approx(e, rel=1e-5)


@pytest.mark.parametrize("e", [0.1, 0.5, 0.86, 0.99])
def test_applied_damping_tends_to_the_continuous_law_at_first_order(e):
    """beta_d / beta - 1 = c(e) omega dt + O(omega dt^2): within 1e-6 at omega dt = 1e-6, and the same
    c(e) (5 %) at omega dt = 1e-4 and 1e-3 (c = -0.30, -0.11, -0.024, -0.0016 for e = 0.1, 0.5, 0.86,
    0.99: the discrete dashpot dissipates more, so less damping is applied)."""
    beta = continuous_damping_ratio(e)
    tiny, small, larger = damping_ratios(e, np.array([1.0e-6, 1.0e-4, 1.0e-3])) / beta - 1.0
    assert abs(tiny) < 1e-6
    assert small / 1.0e-4 == pytest.approx(larger / 1.0e-3, rel=0.05)
    assert small < 0


@pytest.mark.parametrize("e", [0.1, 0.5, 0.86])
def test_the_spread_over_entry_phases_is_first_order_in_the_step(e):
    """The residual: a contact starts and ends between steps, and its first and last steps apply a whole
    step of spring and dashpot, so e(s) spreads over the entry phases by O(omega dt). The spread
    halves with omega dt (ratio 2 within 25 %), for the damping that makes the mean exact."""
    widths = []
    for omega_dt in (0.2, 0.1, 0.05):
        low, high = restitution.restitution_spread(float(damping_ratios(e, np.array([omega_dt]))[0]), omega_dt)
        widths.append(high - low)
    assert widths[0] / widths[1] == pytest.approx(2.0, rel=0.25)
    assert widths[1] / widths[2] == pytest.approx(2.0, rel=0.25)


def test_the_damping_table_interpolates_the_exact_damping():
    """The kernels interpolate beta_d linearly in 1025 points (restitution.damping_table): e(beta)
    keeps a kink wherever the exit step changes, so the error falls only as 1 / points. Relative error
    on e at 4001 Omega across the range of a run, dt = 2e-3 (the worst of the tested steps): below
    1e-5 for e = 0.86 and 1e-3 for e = 0.1."""
    for e, bound in ((0.86, 1.0e-5), (0.5, 1.0e-4), (0.1, 1.0e-3)):
        table = restitution.damping_table(e, K_N, 2.0e-3, *restitution.contact_masses(0.8, 1.2))
        grid = table.omega0 + table.step * np.arange(table.beta.size)
        omega = np.linspace(grid[0], grid[-1], 4001)
        got = mean_restitution(np.interp(omega, grid, table.beta), omega)
        assert np.abs(got / e - 1.0).max() < bound


def _admitted(e, dt):
    """(dt, max_dt_fraction) admitted for the contact law of restitution e, or None; dt = None: the
    largest dt the guard admits."""
    contact = ContactParams(k_n=K_N, e=e)
    largest = min(0.3, largest_dt_fraction(contact, GRAINS))
    t_c, _ = shortest_collision(contact, GRAINS)
    if dt is None:
        return largest * t_c, largest
    return (dt, max(0.05, dt / t_c)) if dt <= largest * t_c and dt / t_c <= 0.3 else None


@pytest.mark.parametrize("e", [0.1, 0.5, 0.86, 0.99])
@pytest.mark.parametrize("dt", [5.0e-4, 1.0e-3, 2.0e-3, None], ids=["5e-4", "1e-3", "2e-3", "largest"])
def test_engine_rebounds_with_e_for_every_contact_at_any_admitted_step(e, dt):
    """Five contacts (pairs of d_min and d_max, and each on a wall), each colliding at 256 entry phases:
    every engine collision is the closed form at its own phase to the table's interpolation (2e-3
    relative, the e = 0.1 worst case with margin), and their mean is e within 0.5 % (sampling the
    jumps of e(s) at 256 phases). dt = None: the largest step the guard admits (0.11 to 0.32 t_c of
    the d_min pair)."""
    admitted = _admitted(e, dt)
    if admitted is None:
        pytest.skip(f"dt = {dt} is beyond what the guard admits for e = {e}")
    dt, fraction = admitted
    contact = ContactParams(k_n=K_N, e=e, mu=0.1)
    for name, radii in CONTACTS.items():
        scene = phased_collisions(radii, 1.0, 256, dt=dt, contact=contact, max_dt_fraction=fraction)
        omega_dt = scene.omega_dt
        out = scene.run(20000)
        beta = float(damping_ratios(e, np.array([omega_dt]))[0])
        expected, _ = collision(beta, omega_dt, out["phase"])
        np.testing.assert_allclose(out["e"], expected, rtol=2e-3, err_msg=name)
        assert out["e"].mean() == pytest.approx(e, rel=5e-3), name


@pytest.mark.parametrize("speed", [0.1, 4.0])
def test_engine_restitution_does_not_depend_on_the_approach_speed(speed):
    """Without gravity the linear law is scale-free: at 0.1 and 4 sqrt(g d) the same phases rebound as at
    1 sqrt(g d), to 1e-9 (rounding of positions of a few d), pairs and walls."""
    for radii in ((0.4, 0.6), (0.4,)):
        slow, unit = (phased_collisions(radii, u, 16, dt=2.0e-3, max_dt_fraction=0.15).run(5000)
                      for u in (speed, 1.0))
        np.testing.assert_allclose(slow["e"], unit["e"], rtol=1e-9)
        np.testing.assert_allclose(slow["phase"], unit["phase"], atol=1e-6)


@pytest.mark.parametrize("dt", [5.0e-4, 2.0e-3])
def test_engine_contact_time_keeps_its_own_error(dt):
    """t_c of the discrete collision is the closed form's at each phase (1e-5: the table); its mean
    over phases is short of the continuous t_c by at most 0.15 omega dt (measured: 0.3 % at
    omega dt = 0.1, 1.6 % at 0.4 for e = 0.86)."""
    contact = ContactParams(k_n=K_N, e=0.86, mu=0.1)
    for radii in CONTACTS.values():
        scene = phased_collisions(radii, 1.0, 64, dt=dt, contact=contact, max_dt_fraction=0.15)
        out = scene.run(20000)
        omega_dt, m_eff = scene.omega_dt, scene.m_eff
        _, steps = collision(float(damping_ratios(0.86, np.array([omega_dt]))[0]), omega_dt, out["phase"])
        np.testing.assert_allclose(out["t_c"], steps * dt, rtol=1e-5)
        shortfall = 1.0 - out["t_c"].mean() / contact.collision_time(m_eff)
        assert 0 < shortfall <= 0.15 * omega_dt
