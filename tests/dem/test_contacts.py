"""The contact law against closed forms (Sec. II.D; MFiX DEM01-05 and LAMMPS analytic checks)."""

import dataclasses
import math

import numpy as np
import pytest

from grains.dem import forces
from grains.dem.contacts import contact_force
from grains.dem.integrate import Simulation
from grains.dem.kernel_state import Law
from grains.dem.params import ContactParams
from grains.dem.scenes import head_on, scene
from grains.dem.walls import FLOOR, N_WALLS
from tests.helpers import pair_overlap, through_contact

E = 0.86
K_N = 1.0e4
# the normal of each wall (grains.dem.walls.NAMES), pointing into the box
WALL_NORMALS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)


@pytest.mark.parametrize("r_i, r_j", [(0.5, 0.5), (0.4, 0.6), (0.4, 0.4), (0.6, 0.45)])
@pytest.mark.parametrize("speed", [0.1, 1.0, 4.0])
def test_head_on_rebound_gives_e_and_the_collision_time_for_any_pair(r_i, r_j, speed):
    """Every pair rebounds with e whatever the sizes (per-contact damping from m_eff).

    e within 1 % (the finite time step shifts e by ~0.3 % at dt = 5e-4, dem.md sec. 2.3);
    contact duration within 2 dt of pi / sqrt(k/m_eff - (eta/2 m_eff)^2) (contact starts and ends
    between steps); momentum conserved to rounding (1e-12 relative): each pair force is applied
    once to i and its negative to j.
    """
    sim = head_on(r_i, r_j, speed, contact=ContactParams(k_n=K_N, e=E, mu=0.1))
    m_i, m_j = sim.m
    p0 = m_i * sim.v[0, 0] + m_j * sim.v[1, 0]
    dt = sim.params.numerics.dt
    steps_in_contact = through_contact(sim, lambda s: pair_overlap(s) > 0)
    rebound = (sim.v[1, 0] - sim.v[0, 0]) / speed
    assert rebound == pytest.approx(E, rel=1e-2)
    m_eff = m_i * m_j / (m_i + m_j)
    t_c = ContactParams(k_n=K_N, e=E).collision_time(m_eff)
    assert abs(steps_in_contact * dt - t_c) <= 2 * dt
    p1 = m_i * sim.v[0, 0] + m_j * sim.v[1, 0]
    assert abs(p1 - p0) <= 1e-12 * (m_i + m_j) * speed


@pytest.mark.parametrize("radius", [0.5, 0.4])
def test_wall_bounce_heights_follow_e_squared(radius):
    """MFiX DEM02: h_k = r + e^(2k) (h_0 - r). 1.5 % as in LAMMPS' dem02 check (gravity acts
    during the contact, and the apex is sampled once per step)."""
    h0 = 5.0
    sim = scene([[0, 0, h0]], [radius], contact=ContactParams(k_n=K_N, e=E, mu=0.1))
    apexes, rising, previous = [], False, h0
    while len(apexes) < 3:
        sim.advance(1)
        z = sim.x[0, 2]
        if sim.v[0, 2] > 0:
            rising = True
        elif rising:
            apexes.append(max(z, previous))
            rising = False
        previous = z
    for k, h in enumerate(apexes, start=1):
        assert h == pytest.approx(radius + E ** (2 * k) * (h0 - radius), rel=1.5e-2)


def _sliding_on_the_floor(u0, r, contact):
    """A grain of radius r [d] resting on the floor at its static overlap m g / k_n, sliding along x at
    u0 [sqrt(g d)] without spin."""
    z_rest = r - (2 * r) ** 3 / K_N
    return scene([[-8, 0, z_rest]], [r], v=[[u0, 0, 0]], contact=contact)


@pytest.mark.parametrize("mu, mu_wall, mu_floor", [(0.1, None, None), (0.5, 0.05, None), (0.02, 0.2, None),
                                                   (0.1, 0.0, 0.1), (0.1, 0.5, 0.03)])
def test_sliding_grain_starts_rolling_at_5_7_of_its_speed(mu, mu_wall, mu_floor):
    """MFiX DEM04: a grain sliding on the floor decelerates at mu_f g until t_s = 2 u0 / (7 mu_f g),
    then rolls at u = 5/7 u0 with omega = u / r; mu_f is the floor's friction dem.contact.mu_floor, the
    walls' dem.contact.mu_wall where that is null, the grains' mu where both are (the grains' mu and,
    under a mu_floor of its own, the walls' play no part otherwise). 1 % (the tangential spring rings
    after sticking with an amplitude of ~mu_f g / omega_t ~ 1e-3 u0)."""
    u0, r = 1.0, 0.5
    mu_f = mu_floor if mu_floor is not None else mu if mu_wall is None else mu_wall
    contact = ContactParams(k_n=K_N, e=E, mu=mu, mu_wall=mu_wall, mu_floor=mu_floor)
    assert contact.floor_friction == mu_f
    sim = _sliding_on_the_floor(u0, r, contact)
    dt = sim.params.numerics.dt
    t_s = 2 * u0 / (7 * mu_f)
    sim.advance(int(round(0.5 * t_s / dt)))
    assert sim.v[0, 0] == pytest.approx(u0 - mu_f * 0.5 * t_s, rel=1e-2)
    slip_end = None
    while sim.t < 1.5 * t_s:
        sim.advance(1)
        slip = sim.v[0, 0] - sim.x[0, 2] * sim.w[0, 1]   # contact point speed; the lever is the gap z
        if slip_end is None and abs(slip) < 1e-3 * u0:
            slip_end = sim.t
    assert slip_end == pytest.approx(t_s, rel=1e-2)
    u = sim.v[0, 0]
    assert u == pytest.approx(5 / 7 * u0, rel=1e-2)
    assert sim.w[0, 1] * r == pytest.approx(u, rel=1e-2)


def test_a_grain_slides_on_a_frictionless_floor_at_constant_speed():
    """mu_wall = 0 (the grains' mu = 0.5): the floor exerts no tangential force, so a grain sliding
    without spin keeps its speed and gets no spin, exactly (the Coulomb cap is 0), over 4 sqrt(d/g)."""
    u0 = 1.0
    sim = _sliding_on_the_floor(u0, 0.5, ContactParams(k_n=K_N, e=E, mu=0.5, mu_wall=0.0))
    sim.advance(8000)
    assert sim.v[0, 0] == u0
    assert not np.any(sim.w)


def test_grain_contacts_keep_mu_where_the_walls_and_the_floor_have_their_own(settled):
    """mu = 0.3 between grains, mu_wall = 0.05 on the side walls, mu_floor = 0.15 on the floor, in the
    test packing stirred by a focused force of 40 m g: over 10 samples 100 steps apart, the largest
    |F_t| / |F_n| of the grain-grain contacts is mu, that of the side-wall contacts mu_wall and that of
    the floor contacts mu_floor, to rounding (1e-9): sliding contacts of each kind sit on their own
    Coulomb cap (were one kind's friction to reach another's, one of the three would be off by a
    factor of 2 to 6)."""
    contact = ContactParams(mu=0.3, mu_wall=0.05, mu_floor=0.15)
    sim = Simulation(dataclasses.replace(settled.params, contact=contact), settled.state())
    sim.F = 40.0
    pair_ratio, side_ratio, floor_ratio = 0.0, 0.0, 0.0
    for _ in range(10):
        sim.advance(100)
        state = sim.state()
        pair_ratio = max(pair_ratio, np.max(_coulomb_ratios(state.contact_force, sim.x[state.contact_i]
                                                            - sim.x[state.contact_j])))
        wall = _coulomb_ratios(state.wall_force.reshape(-1, 3),
                               np.tile(WALL_NORMALS, (sim.n, 1))).reshape(sim.n, N_WALLS)
        floor_ratio = max(floor_ratio, np.max(wall[:, FLOOR]))
        side_ratio = max(side_ratio, np.max(np.delete(wall, FLOOR, axis=1)))
    assert pair_ratio == pytest.approx(contact.mu, rel=1e-9)
    assert side_ratio == pytest.approx(contact.mu_wall, rel=1e-9)
    assert floor_ratio == pytest.approx(contact.mu_floor, rel=1e-9)


def _coulomb_ratios(force, normal) -> np.ndarray:
    """|F_t| / |F_n| of contacts of forces force [m g] along the normals normal (not unit), 0 for
    contacts without a normal force."""
    n = normal / np.linalg.norm(normal, axis=1)[:, None]
    f_n = np.einsum("ij,ij->i", force, n)
    f_t = np.linalg.norm(force - f_n[:, None] * n, axis=1)
    return np.divide(f_t, np.abs(f_n), out=np.zeros_like(f_t), where=f_n != 0)


@pytest.mark.parametrize("vx, vz", [(1.0, 0.5), (2.0, 0.3)])
def test_oblique_wall_impact_in_gross_sliding(vx, vz):
    """LAMMPS oblique_impact: when v_x / v_z > 7/2 mu (1+e) the grain slides through the whole
    contact: v_x' = v_x - mu (1+e) v_z and omega' = 5/2 mu (1+e) v_z / r. 1 % (friction acts
    against |F_n|, which includes the short attractive tail of the damped spring)."""
    mu, r = 0.1, 0.5
    assert vx / vz > 3.5 * mu * (1 + E)
    sim = scene([[-5, 0, r + 0.02]], [r], v=[[vx, 0, -vz]], gravity=0.0,
                contact=ContactParams(k_n=K_N, e=E, mu=mu))
    through_contact(sim, lambda s: s.x[0, 2] < r)
    assert sim.v[0, 2] == pytest.approx(E * vz, rel=1e-2)
    assert sim.v[0, 0] == pytest.approx(vx - mu * (1 + E) * vz, rel=1e-2)
    assert sim.w[0, 1] == pytest.approx(2.5 * mu * (1 + E) * vz / r, rel=1e-2)


def _rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


@pytest.mark.parametrize("axis", [(0, 0, 1), (1, 0, 0), (1, 2, 3)])
def test_rigidly_rotating_pair_keeps_its_spring(axis):
    """A touching pair turning rigidly (x_i - x_j = dist R(t) n0, v_i - v_j = Omega x (x_i - x_j),
    w_i = w_j = Omega) has zero contact slip; its loaded spring must stay in the tangent plane
    (1e-12 of its length) and keep its length (1e-12, rounding), and turn with the pair (1e-3 rad
    over a quarter turn: the spring is carried by one projection and one small-angle twist per
    step, a first-order rotation)."""
    r_i, r_j, delta = 0.5, 0.4, 0.01
    dist = r_i + r_j - delta
    l_i, l_j = r_i - delta / 2, r_j - delta / 2
    omega = 2.0 * np.asarray(axis, float) / np.linalg.norm(axis)
    n0 = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 1 else np.array([0.0, 1.0, 0.0])
    n0 = n0 - np.dot(n0, omega) * omega / np.dot(omega, omega) + 0.3 * omega / np.linalg.norm(omega)
    n0 /= np.linalg.norm(n0)
    xi0 = np.cross(n0, [0.3, 0.5, 0.7])
    xi0 *= 1e-3 / np.linalg.norm(xi0)
    xi = xi0.reshape(1, 3).copy()
    dt, steps = 1.0e-4, int(round(0.5 * np.pi / np.linalg.norm(omega) / 1.0e-4))
    c = ContactParams(k_n=K_N, e=E, mu=1.0e3)
    for s in range(1, steps + 1):
        n = _rotation(omega, np.linalg.norm(omega) * s * dt) @ n0
        dv = np.cross(omega, dist * n)
        xi[0] = contact_force(*xi[0], n[0], n[1], n[2], delta, l_i, l_j, dv[0], dv[1], dv[2],
                              *omega, *omega, dt, K_N, 0.0, c.k_tangential, 0.0, c.mu)[7:]
    spring = xi[0]
    assert abs(np.dot(spring, n)) <= 1e-12 * np.linalg.norm(xi0)
    assert np.linalg.norm(spring) == pytest.approx(np.linalg.norm(xi0), rel=1e-12)
    expected = _rotation(omega, np.linalg.norm(omega) * steps * dt) @ xi0
    angle = math.acos(min(1.0, np.dot(spring, expected) / np.dot(xi0, xi0)))
    assert angle < 1e-3


def test_a_contact_gets_the_same_result_in_any_place_of_a_batch():
    """The contact law runs on batches, several contacts per instruction with a one-at-a-time
    remainder: a contact's force, torques, spring and overlap must not depend on where it sits
    (otherwise a rebuilt list, which places contacts differently, would change a run). Random
    contacts, each alone in a batch and in every place of a full one: bit-identical."""
    rng = np.random.default_rng(7)
    full = np.zeros(forces.ROWS * forces.CHUNK)
    rows = full.reshape(forces.ROWS, forces.CHUNK)
    rows[forces.D0:forces.D2 + 1] = rng.uniform(-1.0, 1.0, (3, forces.CHUNK))
    rows[[forces.R_I, forces.R_J]] = rng.uniform(0.4, 0.6, (2, forces.CHUNK))
    rows[forces.DV0:forces.WJ2 + 1] = rng.normal(0.0, 1.0, (9, forces.CHUNK))
    rows[forces.ETA] = rng.uniform(1.0, 10.0, forces.CHUNK)
    rows[forces.XI0:forces.XI2 + 1] = rng.normal(0.0, 1e-3, (3, forces.CHUNK))
    c = ContactParams(k_n=K_N, e=E, mu=0.3)
    law = Law(dt=5.0e-4, k_n=c.k_n, k_t=c.k_tangential, damping_t=c.damping_t, mu=c.mu, mu_wall=c.mu,
              mu_floor=c.mu, max_overlap=0.25)
    alone = []
    for k in range(forces.CHUNK):
        one = np.zeros_like(full)
        one.reshape(forces.ROWS, forces.CHUNK)[:, 0] = rows[:, k]
        forces.contact_batch(one, 1, law)
        alone.append(one.reshape(forces.ROWS, forces.CHUNK)[:, 0].copy())
    forces.contact_batch(full, forces.CHUNK, law)
    assert np.all(np.isfinite(rows))
    assert np.array_equal(rows.T.view(np.int64), np.array(alone).view(np.int64))
