"""Stability at the extremes: each extreme setting either runs stably and correctly (checked against a
closed form, with its tolerance) or is refused before the run by a message naming the field, the
value and the limit."""

import math
import re

import numpy as np
import pytest

from grains.dem.integrate import Simulation
from grains.dem.packing import rainfall
from grains.dem.params import RainParams, draw_diameters
from grains.dem.params import (BoxParams, ContactParams, DEMParams, GrainParams, NumericsParams,
                               RestCriterion, applied_damping_ratio, largest_dt_fraction, shortest_collision,
                               stability_limit, verlet_stability_limit)
from grains.dem.restitution import continuous_damping_ratio
from grains.dem.rest import settle
from grains.dem.scenes import head_on, phased_collisions, scene
from grains.dem.state import GrainState
from grains.errors import ConfigError, SimulationError
from tests.helpers import pair_overlap, through_contact


BETA = continuous_damping_ratio(0.86)
# Static equilibrium of a few grains: net forces below 1e-7 m g, speeds below 1e-6 sqrt(g d).
STILL = RestCriterion(max_speed=1.0e-6, ke_per_grain=1.0e-13, max_force=1.0e-7, check_every=0.5, hold=2,
                      max_time=400.0)


def _resting(**contact) -> Simulation:
    """One grain (r = 0.5, m = 1) on the floor at its static overlap m g / k_n, with that state's
    (zero) net force as the last evaluation: an exact equilibrium of a persistent contact."""
    sim = scene([[0, 0, 0.5 - 1.0e-4]], [0.5], contact=ContactParams(**contact))
    sim.f[:] = 0.0
    return sim


def _past_the_check(sim, dt, beta):
    """Set dt without the time-step check, to show what that check protects against, and the grains'
    wall dashpots to the damping ratio beta: beyond the admitted steps the engine's table of damping
    (grains.dem.restitution) does not reach, and the stability of the step map is a property of the
    damping ratio it is given."""
    object.__setattr__(sim.params.numerics, "dt", dt)
    sim.walls.eta_wall[:] = 2.0 * beta * np.sqrt(sim.m * sim.params.contact.k_n)


# ----------------------------------------------------------------------------- time step
@pytest.mark.parametrize("factor", [0.98, 1.02])
def test_normal_spring_is_stable_below_the_verlet_limit_and_diverges_above(factor):
    """Grain on the floor, omega = sqrt(k_n / m) = 100, damping ratio beta(0.86): the limit
    2 (sqrt(1 + beta^2) - beta) / omega (params.verlet_stability_limit) is sharp. A kick of
    1e-4 sqrt(g d) (amplitude 1e-6 d) dies out at 0.98 of it (step multiplier 0.91: rounding after
    200 steps) and grows at 1.02 (multiplier 1.38) until the grain bounces off the floor."""
    sim = _resting()
    z_rest = sim.x[0, 2]
    sim.v[0, 2] = 1.0e-4
    _past_the_check(sim, factor * verlet_stability_limit(100.0, BETA), BETA)
    deviation = []
    for _ in range(200):
        sim.advance(1)
        deviation.append(abs(sim.x[0, 2] - z_rest))
    if factor < 1:
        assert max(deviation[-20:]) < 1.0e-12
    else:
        assert max(deviation) > 1.0e4 * 1.0e-6


@pytest.mark.parametrize("factor", [0.98, 1.02])
def test_stuck_tangential_spring_is_stable_below_its_verlet_limit_and_diverges_above(factor):
    """The stuck tangential spring (mu = 1e3) of the same grain: the contact point has effective mass
    2/7 m, so omega_t = sqrt(7 k_t / 2 m) = omega for k_t = 2/7 k_n, and damping ratio
    7/4 beta (damping_t = 1/2); its limit is 3.5 % below the normal one, so it sets dt. A slip of
    1e-4 sqrt(g d) rings down into rolling at 5/7 of it (1e-3: the decay is complete) at 0.98,
    and grows past 100 times itself within 60 steps at 1.02."""
    sim = _resting(mu=1.0e3)
    u0 = 1.0e-4
    sim.v[0, 0] = u0
    _past_the_check(sim, factor * verlet_stability_limit(100.0, 1.75 * BETA), BETA)
    slip = []
    for _ in range(300):
        sim.advance(1)
        slip.append(abs(sim.v[0, 0] - sim.x[0, 2] * sim.w[0, 1]))   # lever: the gap z
    if factor < 1:
        assert slip[-1] < 1.0e-12 * u0
        assert sim.v[0, 0] == pytest.approx(5 / 7 * u0, rel=1e-3)
    else:
        assert max(slip[:60]) > 100 * u0


@pytest.mark.parametrize("dt", [5.0e-4, 2.0e-3])
def test_stability_limit_is_that_of_the_stiffest_lightest_pair_with_the_damping_applied(dt):
    """Two grains of d_min = 0.8 (m_eff = 0.256): omega = sqrt(k_n / m_eff); the tangential spring
    (damping ratio 7/4 beta_d) is the stricter one, beta_d the damping the engine applies at dt
    (params.applied_damping_ratio), not the continuous beta. A wall contact (m_eff = m) allows
    sqrt(2) more at the same damping ratio."""
    t_s, spring = stability_limit(ContactParams(), GrainParams(), dt)
    assert spring == "the tangential spring of two grains of diameter d_min = 0.8"
    beta = applied_damping_ratio(ContactParams(), 0.256, dt)
    assert beta != pytest.approx(BETA, rel=1e-6)
    b = 1.75 * beta
    assert t_s == pytest.approx(2 * (math.sqrt(1 + b**2) - b) * math.sqrt(0.256 / 1.0e4), rel=1e-12)
    wall = verlet_stability_limit(math.sqrt(1.0e4 / 0.8**3), b)
    assert wall == pytest.approx(math.sqrt(2) * t_s, rel=1e-12)


@pytest.mark.parametrize("ratio", [1.0, 1.5])
def test_time_step_at_or_beyond_the_stability_limit_is_refused_naming_pair_and_limits(ratio):
    """Default law and sizes: resolution limit 0.05 t_c = 0.0007957; the stability limit quoted is the
    one with the damping applied at that dt, 0.009308 (0.009306 with the continuous damping)."""
    t_s, _ = stability_limit(ContactParams(), GrainParams(), 0.0007957)
    dt = ratio * t_s
    with pytest.raises(ConfigError, match=rf"dem.numerics.dt = {dt:g}: must be <= 0.0007957, 0.05 x the "
                                          r"collision time 0.01591 of two grains of diameter d_min = 0.8 "
                                          r"\(stability limit 0.009308, of the tangential spring"):
        DEMParams(numerics=NumericsParams(dt=dt))


@pytest.mark.parametrize("e", [1.0, 0.86, 0.1, 1.0e-3])
def test_max_dt_fraction_is_refused_where_it_would_admit_half_the_stability_limit(e):
    """The allowed max_dt_fraction f solves f t_c = t_s(f t_c) / 2, t_s with the damping applied at
    f t_c. With the continuous damping it would be (sqrt(1 + b^2) - b) sqrt(1 - beta^2) / pi,
    b = 7/4 beta (k_t = 2/7 k_n, damping_t = 1/2): 1/pi for e = 1, 0.292 for the paper's 0.86, 0.038
    for e = 1e-3, whose collisions are long compared with 1/omega; the applied damping is lighter and
    moves it by less than 15 %. Just below: accepted; just above: refused with the largest allowed
    value."""
    beta = continuous_damping_ratio(e)
    b = 1.75 * beta
    continuous = (math.sqrt(1 + b**2) - b) * math.sqrt(1 - beta**2) / math.pi
    contact = ContactParams(e=e)
    allowed = largest_dt_fraction(contact, GrainParams())
    t_c, _ = shortest_collision(contact, GrainParams())
    t_s, _ = stability_limit(contact, GrainParams(), allowed * t_c)
    assert allowed * t_c == pytest.approx(0.5 * t_s, rel=1e-8)
    assert allowed == pytest.approx(continuous, rel=0.15)
    ok = min(0.3, 0.999 * allowed)
    DEMParams(contact=contact, numerics=NumericsParams(dt=ok * t_c, max_dt_fraction=ok))
    if 1.001 * allowed <= 0.3:
        bad = 1.001 * allowed
        with pytest.raises(ConfigError, match=rf"dem.numerics.max_dt_fraction = {bad:g}: must be <= "
                                              rf"{allowed:.4g}, so that dt stays within half the stability"):
            DEMParams(contact=contact, numerics=NumericsParams(dt=1.0e-6, max_dt_fraction=bad))


@pytest.mark.parametrize("r_i, r_j", [(0.4, 0.4), (0.4, 0.6)])
def test_collision_at_the_largest_admitted_time_step_is_stable(r_i, r_j):
    """At dt = 0.29 t_c of the d_min pair (3-4 steps per collision) the rebound is still e within
    5 % (the contact starts and ends between steps) and finite."""
    t_c, _ = shortest_collision(ContactParams(), GrainParams(d_min=0.8))
    sim = head_on(r_i, r_j, 1.0, dt=0.29 * t_c, max_dt_fraction=0.29)
    through_contact(sim, lambda s: pair_overlap(s) > 0)
    assert np.all(np.isfinite(sim.v))
    assert sim.v[1, 0] - sim.v[0, 0] == pytest.approx(0.86, rel=5e-2)


# ----------------------------------------------------------------------------- contact law
@pytest.mark.parametrize("r_i, r_j", [(0.5, 0.5), (0.4, 0.6)])
def test_perfectly_elastic_collision_returns_the_speed(r_i, r_j):
    """e = 1 exactly (no dashpot): rebound 1 within (omega dt)^2 / 4, the size of velocity Verlet's
    energy error on the spring as the contact starts and ends between steps; contact time pi / omega
    within 2 dt."""
    sim = head_on(r_i, r_j, 1.0, contact=ContactParams(e=1.0))
    m_eff = sim.m[0] * sim.m[1] / (sim.m[0] + sim.m[1])
    omega_dt = math.sqrt(1.0e4 / m_eff) * sim.params.numerics.dt
    steps = through_contact(sim, lambda s: pair_overlap(s) > 0)
    assert abs(sim.v[1, 0] - sim.v[0, 0] - 1.0) <= omega_dt**2 / 4
    assert abs(steps * omega_dt - math.pi) <= 2 * omega_dt


def test_nearly_inelastic_collision_dissipates_the_energy_and_rebounds_with_e_on_average():
    """e = 1e-3 (max_dt_fraction 0.03, allowed 0.043), dt = 5e-4 (omega dt = 0.071): over 256 entry
    phases every rebound is positive and below 1.5 e (the spread over phases, grains.dem.restitution),
    their mean is e within 1 % (the continuous damping gave 1.6e-4 at one phase), and the energy lost,
    1 - e^2, is right to 1e-6; nothing turns negative or NaN."""
    e = 1.0e-3
    out = phased_collisions((0.5, 0.5), 1.0, 256, dt=5.0e-4, contact=ContactParams(e=e),
                            max_dt_fraction=0.03).run(5000)
    assert np.all(np.isfinite(out["e"])) and np.all((out["e"] > 0) & (out["e"] < 1.5 * e))
    assert out["e"].mean() == pytest.approx(e, rel=1e-2)
    assert np.all(np.abs(out["e"] ** 2 - e**2) < 1e-6)


def test_frictionless_oblique_impact_keeps_tangential_velocity_and_spin_exactly():
    """mu = 0: the tangential force is exactly zero, so v_x and the spin are unchanged to the bit;
    the normal rebound is e (1 %, as in test_contacts)."""
    r = 0.5
    sim = scene([[-5, 0, r + 0.02]], [r], v=[[1.0, 0, -0.5]], gravity=0.0, contact=ContactParams(mu=0.0))
    through_contact(sim, lambda s: s.x[0, 2] < r)
    assert sim.v[0, 0] == 1.0 and np.all(sim.w == 0.0)
    assert sim.v[0, 2] == pytest.approx(0.86 * 0.5, rel=1e-2)


@pytest.mark.parametrize("vx", [1.0, 0.2])
def test_oblique_impact_without_sliding_gives_the_sticking_result(vx):
    """mu = 1e3: the contact never slides, and the contact point's slip u (u0 = v_x) is a damped
    oscillator of mass 2/7 m, frequency omega (k_t = 2/7 k_n) and rate gamma_t = 7/4 beta omega,
    over the normal contact time t_c: u1 = u0 exp(-gamma_t t_c) (cos w_d t_c - gamma_t / w_d sin w_d t_c).
    Then v_x' = v_x + 2/7 (u1 - u0) and w_y' = -5/7 (u1 - u0) / r. 2 % (the lever is the gap r - delta,
    not r; the contact starts and ends between steps)."""
    r, vz, omega = 0.5, 0.5, 100.0
    sim = scene([[-5, 0, r + 0.02]], [r], v=[[vx, 0, -vz]], gravity=0.0, contact=ContactParams(mu=1.0e3))
    through_contact(sim, lambda s: s.x[0, 2] < r)
    gamma = 1.75 * BETA * omega
    w_d = math.sqrt(omega**2 - gamma**2)
    t_c = ContactParams().collision_time(1.0)
    u1 = vx * math.exp(-gamma * t_c) * (math.cos(w_d * t_c) - gamma / w_d * math.sin(w_d * t_c))
    assert sim.v[0, 0] == pytest.approx(vx + 2 / 7 * (u1 - vx), rel=2e-2)
    assert sim.w[0, 1] == pytest.approx(-5 / 7 * (u1 - vx) / r, rel=2e-2)


def test_sliding_grain_rolls_at_once_without_sliding_friction_limit():
    """mu = 1e3: the slip never reaches mu F_n; it rings down as the stuck spring's oscillator,
    envelope exp(-7/4 beta omega t) = 2.2e-4 at t = 1, so from t = 1 on the slip stays below 1e-3 u0
    (against t_s = 2 u0 / 7 mu g = 2.9 at mu = 0.1), and the grain rolls at 5/7 u0 (angular
    momentum about the contact point; 1e-3)."""
    u0 = 1.0
    sim = scene([[-8, 0, 0.5 - 1.0e-4]], [0.5], v=[[u0, 0, 0]], contact=ContactParams(mu=1.0e3))
    sim.advance(int(round(1.0 / sim.params.numerics.dt)))
    for _ in range(1000):
        sim.advance(1)
        assert abs(sim.v[0, 0] - sim.x[0, 2] * sim.w[0, 1]) < 1.0e-3 * u0
    assert sim.v[0, 0] == pytest.approx(5 / 7 * u0, rel=1e-3)


def test_very_stiff_springs_need_a_scaled_time_step():
    """k_n = 1e7: the default dt is refused (t_c shrinks as k_n^(-1/2)); with dt scaled by
    sqrt(1e4 / 1e7) a collision rebounds with e (1 %) and lasts t_c (2 dt), as at k_n = 1e4."""
    with pytest.raises(ConfigError, match=r"dem.numerics.dt = 0.0005: must be <= 2.516e-05, 0.05 x the "
                                          r"collision time 0.0005032 of two grains of diameter d_min = 0.8"):
        DEMParams(contact=ContactParams(k_n=1.0e7))
    dt = 5.0e-4 * math.sqrt(1.0e-3)
    sim = head_on(0.4, 0.6, 1.0, contact=ContactParams(k_n=1.0e7), dt=dt)
    m_eff = sim.m[0] * sim.m[1] / (sim.m[0] + sim.m[1])
    steps = through_contact(sim, lambda s: pair_overlap(s) > 0)
    assert sim.v[1, 0] - sim.v[0, 0] == pytest.approx(0.86, rel=1e-2)
    assert abs(steps * dt - ContactParams(k_n=1.0e7).collision_time(m_eff)) <= 2 * dt


SOFT = ContactParams(k_n=1.0e2, e=0.3)


def _stack(n) -> Simulation:
    """n grains of diameter 1 stacked on the floor at x = y = 0, touching, k_n = 1e2 (soft)."""
    return scene([[0, 0, 0.5 + k] for k in range(n)], [0.5] * n, contact=SOFT, dt=5.0e-3)


def test_soft_stack_settles_to_the_static_overlaps():
    """k_n = 1e2: grain k of a stack of 6 carries the 5 - k grains above it, so the floor overlap is
    6 m g / k_n = 0.06 d and contact (k, k+1) overlaps (5 - k) m g / k_n; 1e-6 relative (rest: net
    forces below 1e-7 m g). 0.06 d is half the overlap guard's 0.125 d, so the fall from touching
    (overshoot below 2x) does not trip it."""
    sim = _stack(6)
    settle(sim, STILL)
    assert 0.5 - sim.x[0, 2] == pytest.approx(6 / 1.0e2, rel=1e-6)
    for k in range(5):
        assert 1.0 - (sim.x[k + 1, 2] - sim.x[k, 2]) == pytest.approx((5 - k) / 1.0e2, rel=1e-6)


def test_soft_stack_beyond_the_overlap_guard_is_stopped_or_refused():
    """A stack of 14 would rest on 0.14 d > 0.25 r = 0.125 d: falling from touching, the guard stops
    it at the first step beyond (the step moves 0.1 x 5e-3 d); placed at its static overlaps, it is
    refused before the run."""
    sim = _stack(14)
    with pytest.raises(SimulationError, match=r"overlap 0.125\d* d with the bottom wall exceeds "
                                              r"dem.numerics.max_overlap = 0.25"):
        sim.advance(20000)
    z = 0.5 - 14 / 1.0e2 + np.concatenate([[0.0], np.cumsum(1.0 - np.arange(13, 0, -1) / 1.0e2)])
    with pytest.raises(ConfigError, match=r"state: grain 0 overlaps grain 1 by 0.13 d, beyond "
                                          r"dem.numerics.max_overlap = 0.25 x the smaller radius"):
        scene(np.column_stack([np.zeros(14), np.zeros(14), z]), [0.5] * 14, contact=SOFT, dt=5.0e-3)


# ----------------------------------------------------------------------------- size distribution
def test_monodisperse_packing_has_unit_diameters_and_balances_its_weight():
    """d_sd = 0: every diameter is exactly 1; 40 grains rain and settle, and the walls carry the
    weight (net forces below 1e-4 m g each: 1e-4 relative). A Gaussian on a window of zero width
    would never be sampled: refused."""
    grains = GrainParams(n=40, d_sd=0.0)
    assert np.all(draw_diameters(grains, np.random.default_rng(1)) == 1.0)
    params = DEMParams(grains=grains, box=BoxParams(4.0, 4.0, 10.0))
    sim = rainfall(params, RainParams(layer=4.0), RestCriterion(max_speed=1e-3, ke_per_grain=1e-9,
                                                                max_force=1e-4), seed=1)
    assert np.all(sim.r == 0.5)
    assert sim.wall_forces()[:, 2].sum() == pytest.approx(40.0, rel=1e-4)
    with pytest.raises(ConfigError, match=r"dem.grains.d_min = 1.0: must be < dem.grains.d_max = 1.0 when "
                                          r"d_sd > 0"):
        GrainParams(d_sd=0.11, d_min=1.0, d_max=1.0)


def test_wide_polydispersity_checks_the_time_step_on_the_smallest_pair():
    """d_sd = 0.3 truncated to [0.2, 3]: diameters fill the window; the smallest pair (m_eff =
    0.004) collides in t_c = 1.99e-3, so the default dt is refused naming it; at the admitted
    0.05 t_c, two such grains, and one with the largest (m_eff ratio 1e-3), rebound with e (1 %)."""
    grains = GrainParams(n=20000, d_sd=0.3, d_min=0.2, d_max=3.0)
    d = draw_diameters(grains, np.random.default_rng(2))
    assert d.min() >= 0.2 and d.max() <= 3.0 and d.min() < 0.25
    box = BoxParams(40.0, 40.0, 40.0)
    with pytest.raises(ConfigError, match=r"dem.numerics.dt = 0.0005: must be <= 9.946e-05, 0.05 x the "
                                          r"collision time 0.001989 of two grains of diameter d_min = 0.2"):
        DEMParams(grains=grains, box=box)
    t_c, _ = shortest_collision(ContactParams(), grains)
    for r_j in (0.1, 1.5):
        sim = head_on(0.1, r_j, 1.0, dt=0.05 * t_c)
        through_contact(sim, lambda s: pair_overlap(s) > 0)
        assert sim.v[1, 0] - sim.v[0, 0] == pytest.approx(0.86, rel=1e-2)


# ----------------------------------------------------------------------------- strong forcing
@pytest.mark.parametrize("P_DEM", [0.0, 5.0, 10.0, 15.0, 20.0, 30.0])
def test_strong_focused_force_never_tunnels_a_grain_through_a_wall(settled, P_DEM):
    """P_DEM = 0 to 30 (F = P_DEM^2 m g) on the 250-grain packing, 2 sqrt(d/g): from P_DEM = 10 on
    grains hit the top wall. Every step, every centre stays in the box; either the run ends with
    every overlap within max_overlap (0.25 r) or the overlap guard stops it at the first step beyond,
    i.e. with an overlap of at most 0.25 r + 2 v_max dt, far from the 1 r a centre needs to cross the
    wall. Which of the two happens from P_DEM = 10 on depends on rounding (the same code tripped the
    guard at 15, on a pair squeezed against the top wall, on an AMD EPYC host, and first at 20 on an
    Intel Xeon one): only grains pushed against the top wall may trip it."""
    sim = Simulation(settled.params, settled.state(), threads=1)
    sim.F = P_DEM**2
    dt, limit, lz = sim.params.numerics.dt, sim.params.numerics.max_overlap, sim.params.box.L_z
    top_hits = 0
    try:
        for _ in range(4000):
            v_max = float(np.abs(sim.v).max())
            sim.advance(1)
            assert np.all(sim.x[:, 2] < lz) and np.all(sim.x[:, 2] > 0)
            top_hits += int(np.any(sim.x[:, 2] + sim.r > lz))
            assert np.all(sim.r - (lz - sim.x[:, 2]) <= limit * sim.r)
    except SimulationError as err:
        assert P_DEM >= 10
        assert re.search(r"overlap [\d.]+ d with .* exceeds dem.numerics.max_overlap = 0.25", str(err))
        g = int(np.flatnonzero(sim.status)[0])
        worst, who = sim.largest_overlap(g)
        smaller = min(sim.r[g], sim.r[int(who.split()[1])]) if who.startswith("grain") else sim.r[g]
        assert limit * smaller < worst <= limit * smaller + 2 * v_max * dt
        assert np.all(sim.x[:, 2] + (1 - 2 * limit) * sim.r < lz)
    else:
        assert (top_hits > 0) == (P_DEM >= 10)


# ----------------------------------------------------------------------------- geometry
@pytest.mark.parametrize("direction", [(-1, 0, 0), (0, 1, 0), (0, 0, -1), (-1, -1, -1), (1, 1, 1)])
@pytest.mark.parametrize("distance", [0.99, 1.1])
def test_grain_on_a_cell_corner_finds_its_neighbour_with_the_same_force(direction, distance):
    """Box 20^3, r = 0.5, skin 0.2: 16 cells of 1.25 d per axis, so (0, 0, 10) is a corner of eight
    cells. The partner, in any direction, is listed; the force is k_n delta n exactly as for the same
    pair shifted off the cell boundaries by (0.3, 0.4, 0.35), to rounding (1e-12 of k_n delta); within
    the skin but apart (distance 1.1), it is listed with zero force."""
    u = np.asarray(direction, float) / np.linalg.norm(direction)
    forces = []
    for shift in (np.zeros(3), np.array([0.3, 0.4, 0.35])):
        centre = np.array([0.0, 0.0, 10.0]) + shift
        sim = scene([centre, centre + distance * u], [0.5, 0.5], gravity=0.0)
        assert sim.partner[sim.start[0]:sim.start[1]].tolist() == [1]
        sim.advance(1)                              # at rest without gravity: forces at these positions
        forces.append(sim.f.copy())
    delta = max(0.0, 1.0 - distance)
    expected = 1.0e4 * delta * -u
    for f in forces:
        np.testing.assert_allclose(f[0], expected, rtol=0, atol=1e-12 * 1.0e4 * 0.01)
        np.testing.assert_allclose(f[1], -expected, rtol=0, atol=1e-12 * 1.0e4 * 0.01)
    np.testing.assert_allclose(forces[0], forces[1], rtol=0, atol=1e-12 * 1.0e4 * 0.01)


def test_two_grains_at_the_same_centre_are_refused_before_the_run():
    with pytest.raises(ConfigError, match=r"state: grains 0 and 1 have the same centre \[1.0, 2.0, 5.0\]; "
                                          r"their contact normal is undefined"):
        scene([[1.0, 2.0, 5.0], [1.0, 2.0, 5.0]], [0.5, 0.4])


@pytest.mark.parametrize("mu", [0.0, 0.5])
@pytest.mark.parametrize("offset", [(0.6, 0.0), (0.6, 0.6)])
def test_grain_wedged_in_a_corner_carries_the_closed_form_wall_forces(offset, mu):
    """Grain A sits in the corner of the floor and the x_low wall (and y_low for a diagonal offset:
    three walls); grain B rests on A and leans on the opposite wall(s), its centre offset by (o_x, o_y)
    (box 1 + o_x wide). Frictionless: B's weight along the A-B contact pushes each side wall with
    m g o_a / h_z (h the centre-to-centre vector, 0.75 m g for o = (0.6, 0)), the floor carries 2 m g;
    1e-6 m g (rest: net forces below 1e-7 m g). With mu = 0.5 the statics is indeterminate, but the
    walls still carry the weight (1e-6) with zero net horizontal force, and every wall contact is
    within Coulomb, |F_t| <= mu F_n."""
    o_x, o_y = offset
    wide = (1.0 + o_x, 1.0 + o_y if o_y else 4.0, 4.0)
    a = np.array([-wide[0] / 2 + 0.5, -wide[1] / 2 + 0.5 if o_y else 0.0, 0.5])
    b = a + [o_x, o_y, math.sqrt(1.0 - o_x**2 - o_y**2)]
    sim = scene([a, b], [0.5, 0.5], box=wide, contact=ContactParams(mu=mu))
    settle(sim, STILL)
    walls = sim.wf.reshape(2, 6, 3)
    np.testing.assert_allclose(walls.sum(axis=(0, 1)), [0.0, 0.0, 2.0], atol=1e-6)
    for g in range(2):
        for k in range(6):
            axis = k // 2
            f_t = np.linalg.norm(np.delete(walls[g, k], axis))
            assert f_t <= mu * abs(walls[g, k, axis]) * (1 + 1e-9) + 1e-12
    if mu == 0:
        h = sim.x[1] - sim.x[0]
        for axis in (0, 1):                                 # A on the low wall, B on the high wall
            assert walls[0, 2 * axis, axis] == pytest.approx(h[axis] / h[2], abs=1e-6)
            assert walls[1, 2 * axis + 1, axis] == pytest.approx(-h[axis] / h[2], abs=1e-6)
        assert walls[0, 4, 2] == pytest.approx(2.0, abs=1e-6)


def test_one_grain_rains_and_rests_on_the_floor():
    """n = 1: inserted, falls, bounces and rests with overlap m g / k_n on the floor (1e-6 relative:
    net force below 1e-7 m g), the floor carrying its weight."""
    params = DEMParams(grains=GrainParams(n=1), box=BoxParams(3.0, 3.0, 6.0))
    sim = rainfall(params, RainParams(layer=2.0), STILL, seed=1)
    m = sim.m[0]
    assert sim.r[0] - sim.x[0, 2] == pytest.approx(m / 1.0e4, rel=1e-6)
    np.testing.assert_allclose(sim.wall_forces()[4], [0.0, 0.0, m], atol=1e-6 * m)


def test_a_simulation_of_zero_grains_is_refused():
    """dem.grains.n = 0 is refused by the parameters (test_params); an empty state by the Simulation."""
    with pytest.raises(ConfigError, match=r"state: 0 grains; a run needs at least one grain"):
        Simulation(DEMParams(grains=GrainParams(n=1), box=BoxParams(4.0, 4.0, 4.0)),
                   GrainState.at_rest(np.zeros((0, 3)), np.zeros(0)))


def test_grains_outside_the_checked_size_range_are_refused():
    """The time step was checked for diameters in [d_min, d_max]; a state with a smaller grain would
    collide faster than that check assumed."""
    params = DEMParams(grains=GrainParams(n=2), box=BoxParams(4.0, 4.0, 4.0))
    with pytest.raises(ConfigError, match=r"state: grain 1 has diameter 0.5, outside \[dem.grains.d_min, "
                                          r"dem.grains.d_max\] = \[0.8, 1.2\]"):
        Simulation(params, GrainState.at_rest([[0.0, 0.0, 1.0], [0.0, 0.0, 3.0]], [0.5, 0.25]))


# ----------------------------------------------------------------------------- long run
def _contacts(sim) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(count, i, j): the number of grain and wall contacts of each grain, and the grain pairs in contact."""
    state = sim.state()
    count = np.bincount(state.contact_i, minlength=sim.n) + np.bincount(state.contact_j, minlength=sim.n)
    return count + np.count_nonzero(np.abs(state.wall_force).sum(axis=2), axis=1), state.contact_i, state.contact_j


def held_grains(sim) -> np.ndarray:
    """The grains the contact network holds: three contacts or more (walls counted), none of them with a
    rattler. A sphere on two contacts, the floor and one neighbour, has a rolling mode that keeps both
    (it rolls round the neighbour: nothing resists rolling), and a rattler's neighbour carries what its
    rolling changes in their contact force."""
    count, i, j = _contacts(sim)
    rattler = count < 3
    beside = np.zeros(sim.n, bool)
    beside[i[rattler[j]]] = beside[j[rattler[i]]] = True
    return ~rattler & ~beside


@pytest.mark.slow
@pytest.mark.parametrize("seed", [7, 8])
def test_settled_packing_does_not_creep_over_a_million_steps(rainfalls, seed):
    """1e6 steps (500 sqrt(d/g)) of the 250-grain packing without forcing (about 40 s on one core each),
    seeds 7 and 8. The grains the network holds (held_grains) move less than 5e-6 d: the elastic response to
    the residual net forces that the rest criterion allows is 1e-4 m g / k_n = 1e-8 d per contact (7e-8 d
    measured, collectively, nearly all in the first half: 1e-11 d over the second), and to a rolling
    rattler's changing contact force beyond its neighbours 5e-7 d (seed 7 as rained with AVX-512's last
    bits: a grain on the floor and one neighbour rolls 7e-3 d at 1e-5 sqrt(g d) and drives the grains
    beyond its neighbour by 5e-7 d, as much over the second half as over the first); a drift of 1e-8 d per
    sqrt(d/g), creep, would reach the bound. Rattlers move less than 0.5 d, their rest speed bound 1e-3 times
    the duration. The walls carry the weight (1e-4 relative: net forces below 1e-4 m g per grain) with no
    net horizontal force."""
    sim = Simulation(rainfalls[seed].params, rainfalls[seed].state(), threads=1)
    x0, held = sim.x.copy(), held_grains(sim)
    assert held.sum() > 0.8 * sim.n
    sim.advance(1_000_000)
    moved = np.linalg.norm(sim.x - x0, axis=1)
    assert moved[held].max() < 5.0e-6
    assert moved[~held].max(initial=0.0) < 0.5
    weight = float(sim.m.sum())
    walls = sim.wall_forces()
    assert walls[:, 2].sum() == pytest.approx(weight, rel=1e-4)
    assert abs(walls[:, 0].sum()) < 1e-4 * weight and abs(walls[:, 1].sum()) < 1e-4 * weight


def test_rest_guard_stops_a_run_that_never_comes_to_rest():
    """Nothing resists rolling: a grain rolling on the floor at 1e-2 sqrt(g d) (u = w r, no slip)
    keeps rolling, so a rest criterion asking for 1e-3 fails after rest.max_time, naming the speed."""
    sim = scene([[-8, 0, 0.5 - 1.0e-4]], [0.5], v=[[1.0e-2, 0, 0]], w=[[0, 1.0e-2 / (0.5 - 1.0e-4), 0]])
    sim.f[:] = 0.0
    rest = RestCriterion(max_speed=1.0e-3, max_time=2.0)
    with pytest.raises(SimulationError, match=r"packing not at rest after 2.\d+ sqrt\(d/g\) "
                                              r"\(rest.max_time = 2\): largest speed 0.01 \(grain 0"):
        settle(sim, rest)
