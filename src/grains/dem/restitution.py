"""Restitution of the normal contact as the engine integrates it: the damping that rebounds with e at
the run's time step (README "Speed against accuracy", issue "Exact restitution at any time step").

The continuous damped spring m_eff x'' + eta_n x' + k_n x = 0 rebounds with e for the damping ratio
beta = -ln e / sqrt(pi^2 + ln^2 e), eta_n = 2 beta sqrt(m_eff k_n) (:func:`continuous_damping_ratio`).
Velocity Verlet, whose dashpot reads the half-step velocity (grains.dem.integrate), advances a
normal contact by a linear map instead. With Omega = omega_n dt (omega_n = sqrt(k_n / m_eff)), the
overlap delta_n [d] and W_n = dt u_(n+1/2) (u the closing speed [sqrt(g d)]),

    delta_(n+1) = delta_n + W_n,   W_(n+1) = (1 - 2 beta Omega) W_n - Omega^2 delta_(n+1)

while delta_(n+1) > 0: a matrix of trace 2 - 2 beta Omega - Omega^2 and determinant 1 - 2 beta Omega,
whose eigenvalues rho exp(+-i theta) are complex for beta < 1 - Omega / 2. Along a contact
delta_(1+k) = rho^k (A cos k theta + B sin k theta). A collision entering with phase s in [0, 1)
(delta_0 = -s W_0 <= 0 < delta_1) leaves at the first k where this is <= 0 and rebounds with
e(s) = (delta_k - delta_(k+1)) / W_0. For a fixed exit step, A and B and so e(s) are affine in s. The mean
over uniformly distributed entry phases is then exact as a sum over the few exit steps
(:func:`mean_restitution`). The engine's damping ratio beta_d(Omega) solves "mean = e"
(:func:`discrete_damping_ratio`); it tends to the continuous beta as dt -> 0.

The spread of e(s) over entry phases remains: a contact starts and ends between steps, and the
first and last steps of a contact apply a whole step of spring and dashpot. It is first order in
Omega and, at the same Omega, grows as e falls (:func:`restitution_spread`). The eigenvalues alone
give exp(pi ln rho / theta), the decay of the free discrete oscillation over half a period
(:func:`eigenvalue_restitution`). That is the phase mean only to first order: 0.9 % off it at e = 0.5 and
Omega = 0.4.

Its transcendentals are grains.pinned's (the C library's, whatever SIMD numpy dispatches): the table it
builds enters every contact of a run, and one ulp of it is another trajectory.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from grains.pinned import arctan2, cos, exp, log, power, sin, tan


def continuous_damping_ratio(e: float) -> float:
    """beta = -ln(e) / sqrt(pi^2 + ln(e)^2) [1]: the damped linear spring, integrated exactly, rebounds
    with e; eta_n = 2 beta sqrt(m_eff k_n)."""
    ln_e = math.log(e)
    return -ln_e / math.sqrt(math.pi**2 + ln_e**2)


def _step_map(beta, omega_dt):
    """(rho, theta): modulus and phase per step of the eigenvalues of one step of a contact (arrays)."""
    beta, omega_dt = np.asarray(beta, float), np.asarray(omega_dt, float)
    if not np.all((beta >= 0.0) & (beta < 1.0 - 0.5 * omega_dt)):
        raise ValueError(f"damping ratio {beta!r} at omega dt = {omega_dt!r}: the step map has complex "
                         f"eigenvalues only for 0 <= beta < 1 - omega dt / 2")
    rho = np.sqrt(1.0 - 2.0 * beta * omega_dt)
    # 4 det - trace^2 = Omega^2 (4 - (2 beta + Omega)^2), written so for small Omega
    theta = arctan2(omega_dt * np.sqrt(4.0 - (2.0 * beta + omega_dt) ** 2),
                    2.0 - 2.0 * beta * omega_dt - omega_dt**2)
    return rho, theta


def eigenvalue_restitution(beta, omega_dt):
    """exp(pi ln rho / theta) [1]: decay of the free discrete oscillation over half its period."""
    rho, theta = _step_map(beta, omega_dt)
    return exp(np.pi * log(rho) / theta)


def _overlap_coefficients(beta, omega_dt, rho, theta, s):
    """(A, B) of delta_(1+k) = rho^k (A cos k theta + B sin k theta), in units of W_0, for entry phase s."""
    a = 1.0 - s
    second = a * (1.0 - omega_dt**2) + 1.0 - 2.0 * beta * omega_dt     # delta_2 = delta_1 + W_1
    return a, (second / rho - a * cos(theta)) / sin(theta)


def collision(beta, omega_dt, s) -> tuple[np.ndarray, np.ndarray]:
    """Restitution e(s) [1] and contact time t_c(s) [steps] of the discrete collision entering with
    phase s in [0, 1), for damping ratio beta at Omega = omega_n dt (arrays, broadcast together).

    t_c is measured as the engine's study measures it: between the overlap's sign changes, each
    interpolated linearly between steps.
    """
    beta, omega_dt, s = np.broadcast_arrays(*(np.asarray(v, float) for v in (beta, omega_dt, s)))
    rho, theta = _step_map(beta, omega_dt)
    a, b = _overlap_coefficients(beta, omega_dt, rho, theta, s)
    k_exit = np.ceil((arctan2(b, a) + 0.5 * np.pi) / theta)       # first k with delta_(1+k) <= 0

    def overlap(k):
        return power(rho, k) * (a * cos(k * theta) + b * sin(k * theta))

    last, after = overlap(k_exit - 1.0), overlap(k_exit)
    return last - after, k_exit + last / (last - after) - s


PIECES = 4   # exit steps a collision can take over its entry phases (about 2 at any admitted Omega)


def mean_restitution(beta, omega_dt) -> np.ndarray:
    """Mean of e(s) over entry phases s uniform in [0, 1) [1], exact (arrays, broadcast together).

    The exit step k changes where (psi(s) + pi/2) / theta = k, psi = atan2(B, A) growing with s. Between
    those phases e(s) is affine in s, so each piece contributes its length times e at its middle.
    """
    beta, omega_dt = np.broadcast_arrays(np.asarray(beta, float), np.asarray(omega_dt, float))
    rho, theta = _step_map(beta, omega_dt)
    a0, b0 = _overlap_coefficients(beta, omega_dt, rho, theta, np.zeros_like(beta))
    a1, b1 = _overlap_coefficients(beta, omega_dt, rho, theta, np.ones_like(beta))   # a1 = 0, b1 > 0
    first = np.floor((arctan2(b0, a0) + 0.5 * np.pi) / theta) + 1.0
    k = first[..., None] + np.arange(PIECES)
    if np.any(k[..., -1] * theta < np.pi):
        raise ValueError(f"omega dt = {omega_dt!r}: more than {PIECES} exit steps over the entry phases")
    reached = k * theta[..., None] < np.pi
    t = tan(np.where(reached, k * theta[..., None] - 0.5 * np.pi, 0.0))
    # B / A = t on the line (A, B) = (1 - s) (a0, b0) + s (a1, b1)
    cut = (t * a0[..., None] - b0[..., None]) / ((b1 - b0)[..., None] - t * (a1 - a0)[..., None])
    edges = np.concatenate([np.zeros(cut.shape[:-1] + (1,)), np.where(reached, cut, 1.0),
                            np.ones(cut.shape[:-1] + (1,))], axis=-1)
    middles = 0.5 * (edges[..., 1:] + edges[..., :-1])
    e, _ = collision(beta[..., None], omega_dt[..., None], middles)
    return np.sum(np.diff(edges, axis=-1) * e, axis=-1)


def restitution_spread(beta: float, omega_dt: float, phases: int = 4096) -> tuple[float, float]:
    """Smallest and largest e(s) over ``phases`` entry phases, midpoints of [0, 1) [1]."""
    e, _ = collision(beta, omega_dt, (np.arange(phases) + 0.5) / phases)
    return float(e.min()), float(e.max())


def damping_ratios(e: float, omega_dt) -> np.ndarray:
    """beta_d [1] at each Omega = omega_n dt (array): the damping ratio for which the engine's collisions
    rebound with mean restitution e over entry phases (:func:`mean_restitution`), by bisection to
    rounding. 0 for e = 1: the undamped step map is time-reversible, e(s) e(s') = 1 for the reversed
    phase s'."""
    omega_dt = np.asarray(omega_dt, float)
    if e >= 1.0:
        return np.zeros_like(omega_dt)
    limit = 1.0 - 0.5 * omega_dt             # complex eigenvalues below it
    low = np.zeros_like(omega_dt)
    high = np.minimum(continuous_damping_ratio(e), 0.5 * limit)
    for _ in range(60):                      # bracket: halve the distance to the limit until e is passed
        above = mean_restitution(high, omega_dt) > e
        if not above.any():
            break
        low = np.where(above, high, low)
        high = np.where(above, 0.5 * (high + limit), high)
    else:
        raise ValueError(f"restitution {e!r} at omega dt = {omega_dt!r}: not reached by any damping "
                         f"for which the step map oscillates")
    for _ in range(60):                      # mean_restitution falls monotonically with the damping
        mid = 0.5 * (low + high)
        above = mean_restitution(mid, omega_dt) > e
        low, high = np.where(above, mid, low), np.where(above, high, mid)
    return 0.5 * (low + high)


@functools.lru_cache(maxsize=1024)
def discrete_damping_ratio(e: float, omega_dt: float) -> float:
    """beta_d [1] at one Omega = omega_n dt (:func:`damping_ratios`)."""
    return float(damping_ratios(e, np.array([omega_dt]))[0])


@dataclass(frozen=True)
class DampingTable:
    """beta_d at Omega = omega0 + k step, k = 0 .. len(beta) - 1, covering every contact of a run;
    the kernels interpolate it linearly (grains.dem.contacts.normal_damping)."""

    omega0: float
    step: float
    beta: np.ndarray


TABLE_POINTS = 1025


@functools.lru_cache(maxsize=64)
def damping_table(e: float, k_n: float, dt: float, m_light: float, m_heavy: float) -> DampingTable:
    """The table of beta_d for contacts of effective mass in [m_light, m_heavy] [m] with stiffness k_n
    [m g / d] at time step dt [sqrt(d/g)]: TABLE_POINTS values, uniform in Omega = sqrt(k_n / m_eff) dt."""
    low = dt * math.sqrt(k_n / m_heavy)
    high = dt * math.sqrt(k_n / m_light)
    step = (high - low) / (TABLE_POINTS - 1) or 1.0
    beta = damping_ratios(e, low + step * np.arange(TABLE_POINTS))
    beta.flags.writeable = False
    return DampingTable(omega0=low, step=step, beta=beta)


def contact_masses(d_min: float, d_max: float) -> tuple[float, float]:
    """Lightest and heaviest effective mass of a contact between grains of diameters in [d_min, d_max]
    and the walls [m]: two grains of d_min (d_min^3 / 2) and a grain of d_max on a wall (d_max^3)."""
    return 0.5 * math.pow(d_min, 3.0), math.pow(d_max, 3.0)
