"""Restitution and contact time of the engine's collisions against the configured law, per contact and
time step: the damping applied now (grains.dem.restitution) beside the continuous one it replaced.

For each contact of the paper's size range (pairs of d_min = 0.8 and d_max = 1.2, each on a wall), each
e and each dt: the mean rebound over 256 entry phases run by the engine, and, from the closed form of
the step map (which the tests show the engine follows), the mean and the smallest and largest rebound
over the phases with the applied damping and with the continuous one, and the mean contact time
against the continuous t_c. Prints a Markdown table; asserts nothing.

    python benchmarks/restitution.py [--e 0.86 0.5] [--dt 5e-4 2e-3]
"""

from __future__ import annotations

import argparse

import numpy as np

from grains.dem import restitution
from grains.dem.params import ContactParams, largest_dt_fraction, shortest_collision
from grains.dem.scenes import phased_collisions, size_range

CONTACTS = {"0.8-0.8": (0.4, 0.4), "0.8-1.2": (0.4, 0.6), "1.2-1.2": (0.6, 0.6), "0.8-wall": (0.4,),
            "1.2-wall": (0.6,)}


def row(e: float, dt: float, name: str, radii, phases: int) -> str:
    contact = ContactParams(e=e)
    grains = size_range([0.4, 0.6])
    t_c, _ = shortest_collision(contact, grains)
    largest = min(0.3, largest_dt_fraction(contact, grains))
    if dt > largest * t_c:
        return f"| {e:g} | {dt:g} | {name} | beyond the guard (largest dt {largest * t_c:.3g}) | | | | |"
    scene = phased_collisions(radii, 1.0, phases, dt=dt, contact=contact, max_dt_fraction=max(0.05, dt / t_c))
    m_eff, omega_dt = scene.m_eff, scene.omega_dt
    s = (np.arange(4096) + 0.5) / 4096
    applied = restitution.discrete_damping_ratio(e, omega_dt)
    e_new, steps = restitution.collision(applied, omega_dt, s)
    e_old, _ = restitution.collision(restitution.continuous_damping_ratio(e), omega_dt, s)
    engine = scene.run(20000)
    t_err = steps.mean() * dt / contact.collision_time(m_eff) - 1.0
    return (f"| {e:g} | {dt:g} | {name} | {omega_dt:.3f} | {engine['e'].mean() / e - 1:+.2e} | "
            f"[{e_new.min() / e - 1:+.3f}, {e_new.max() / e - 1:+.3f}] | {e_old.mean() / e - 1:+.2e} "
            f"[{e_old.min() / e - 1:+.3f}, {e_old.max() / e - 1:+.3f}] | {t_err:+.4f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--e", type=float, nargs="+", default=[0.1, 0.5, 0.86, 0.99])
    parser.add_argument("--dt", type=float, nargs="+", default=[5.0e-4, 1.0e-3, 2.0e-3, 4.0e-3])
    parser.add_argument("--phases", type=int, default=256)
    args = parser.parse_args()
    print("| e | dt | contact | omega dt | engine mean e / e - 1 (applied damping) | spread over phases, applied "
          "| continuous damping: mean, spread | mean t_c / t_c - 1 |")
    print("|---|---|---|---|---|---|---|---|")
    for e in args.e:
        for dt in args.dt:
            for name, radii in CONTACTS.items():
                print(row(e, dt, name, radii, args.phases))


if __name__ == "__main__":
    main()
