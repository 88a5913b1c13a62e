"""A binary head-on collision as the engine integrates it, against the closed form of the damped
linear spring (README "Speed against accuracy"; the e and t_c columns of the study).

Two grains of diameter D (mass D^3 [m], m_eff = D^3 / 2) approach at relative speed u [sqrt(g d)]
with no gravity, at ``PHASES`` entry phases spread evenly over a step (a contact starts and ends
between steps, so one collision samples one phase of e(s): grains.dem.restitution). The closed form:
restitution e, contact time t_c = pi / sqrt(k_n / m_eff - (eta_n / 2 m_eff)^2) [sqrt(d/g)]
(:meth:`ContactParams.collision_time`). The contact durations interpolate the overlap's sign
changes linearly between steps, so they resolve t_c better than one dt.
"""

from __future__ import annotations

import time

from grains.dem import scenes
from grains.dem.params import ContactParams, largest_dt_fraction

PHASES = 64


def head_on(contact: ContactParams, dt: float, D: float = 1.0, speed: float = 1.0) -> dict:
    """Restitution and contact time of head-on collisions of two grains of diameter D [d] at relative
    speed ``speed`` [sqrt(g d)] with time step dt [sqrt(d/g)], over PHASES entry phases.

    Returns {"e" (mean over phases), "e_low", "e_high" (smallest and largest), "t_c" (mean), "steps"
    (most steps in contact), "cpu_s"} and the closed forms {"e_exact", "t_c_exact"}.
    """
    r = 0.5 * D
    # every dt within half the stability limit is admitted: the study probes the step, not the check
    fraction = min(0.3, largest_dt_fraction(contact, scenes.size_range([r, r])))
    t_exact = contact.collision_time(0.5 * D**3)
    cpu0 = time.process_time()
    collisions = scenes.phased_collisions((r, r), speed, PHASES, dt=dt, contact=contact, max_dt_fraction=fraction)
    out = collisions.run(int(10 * t_exact / dt) + 10)
    return {
        "e": float(out["e"].mean()),
        "e_low": float(out["e"].min()),
        "e_high": float(out["e"].max()),
        "t_c": float(out["t_c"].mean()),
        "steps": int(out["steps"].max()),
        "cpu_s": time.process_time() - cpu0,
        "e_exact": contact.e,
        "t_c_exact": t_exact,
    }
