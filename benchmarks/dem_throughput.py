"""Throughput of the DEM engine on the paper's scene (Sec. II.D): grain-steps per second.

7,500 grains in the 10 x 20 x 50 box at dt = 5e-4: the rainfall (pouring, then settling to rest)
and the packing at rest, with the focused force off and on, on 1 and 2 threads. Prints the
machine, and medians over repeats; asserts nothing. The reference quoted in the README is LAMMPS
gran/hooke/history on the same scene: ~6.2e6 grain-steps/s on one core at rest, 5.6e6 while
pouring, 1.2e7 on two MPI ranks.

    python benchmarks/dem_throughput.py [--packing results/bench/pack7500.nc] [--steps 2000]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
from pathlib import Path

import numba
import numpy as np

import host

from grains import io
from grains.dem.integrate import Simulation
from grains.dem.packing import rainfall
from grains.dem.params import RainParams
from grains.dem.params import DEMParams, RestCriterion
from grains.dem.state import GrainState


def machine() -> str:
    """The CPU model, cores, load average and versions, for every benchmark's header."""
    return host.machine({"numba": numba.__version__, "numpy": np.__version__})


def commit() -> str:
    """git describe of this tree (``-dirty`` with uncommitted changes), or "unknown"."""
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True, text=True,
                              cwd=Path(__file__).parent, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def rate(cost: dict) -> float:
    return cost["grain_steps"] / cost["wall_s"]


def time_rainfall(params: DEMParams, threads: int, packing: Path) -> dict:
    """Rain the scene once; grain-steps/s while pouring and while settling; save the packing."""
    sim = rainfall(params, RainParams(), RestCriterion(), seed=1, threads=threads)
    io.write(sim.state().to_dataset(), packing)
    return {phase: rate(cost) for phase, cost in sim.phase_cost.items()}


def time_static(params: DEMParams, state: GrainState, threads: int, F: float, steps: int, repeats: int) -> float:
    """Median grain-steps/s over repeats of ``steps`` steps from the packing at rest."""
    rates = []
    for _ in range(repeats):
        sim = Simulation(params, state, threads=threads)
        sim.F = F
        sim.advance(10)                      # compiled already; touch the arrays once
        start = dict(sim.cost)
        sim.advance(steps)
        rates.append((sim.cost["grain_steps"] - start["grain_steps"]) / (sim.cost["wall_s"] - start["wall_s"]))
    return statistics.median(rates)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--packing", type=Path, default=Path("results/bench/pack7500.nc"))
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--force", type=float, default=100.0, help="F [m g] when the force is on (P_DEM = 10)")
    parser.add_argument("--rain", action="store_true", help="also time the rainfall (minutes)")
    args = parser.parse_args()
    params = DEMParams()
    print(f"machine: {machine()}")
    print(f"scene: {params.grains.n} grains, box {params.box.L_x:g} x {params.box.L_y:g} x {params.box.L_z:g}, "
          f"dt = {params.numerics.dt:g}, skin = {params.numerics.skin:g}")
    if args.rain or not args.packing.exists():
        for threads in (1, 2):
            phases = time_rainfall(params, threads, args.packing)
            print(f"rainfall  threads={threads}: " + ", ".join(f"{k} {v:.3g}" for k, v in phases.items())
                  + " grain-steps/s")
    state = GrainState.from_dataset(io.read(args.packing))
    for F in (0.0, args.force):
        results = {}
        for threads in (1, 2):
            results[threads] = time_static(params, state, threads, F, args.steps, args.repeats)
        label = "static, force off" if F == 0 else f"from rest, force on (F = {F:g})"
        print(f"{label:32s} 1 thread {results[1]:.3g}, 2 threads {results[2]:.3g} grain-steps/s "
              f"(x{results[2] / results[1]:.2f}); median of {args.repeats} x {args.steps} steps")
    print(f"numba threading layer: {numba.threading_layer()}; load average at the end: "
          f"{', '.join(f'{v:.2f}' for v in os.getloadavg())} (other processes share the cores)")


if __name__ == "__main__":
    main()
