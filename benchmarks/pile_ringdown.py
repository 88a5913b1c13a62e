"""The pile's ring-down after one pulse: how its centre of mass z_cm and its kinetic energy per grain decay
after the switch-off, for the config's own scene or one variant of the sensitivity study, on the packing the
scan starts from. It says why a pile takes long to pass the rest test (docs/paper.md, the smooth walls).

    python benchmarks/pile_ringdown.py --config config/config.yaml [--variant wall_friction-smooth] \\
        [--seed 1] [--P-DEM 11] [--time 40] [--results results]

One pulse at P_DEM (force on for pulses.T_on), then --time sqrt(d/g) with the force off, sampled every
pulses.frame. Prints: the period of the vertical oscillation of z_cm (the intervals between upward zero
crossings of the centre of mass's velocity, after the first 3 sqrt(d/g)); per 5 sqrt(d/g) window the largest
|z_cm - <z_cm>| [d] (<z_cm> its mean over the last window) and the largest and smallest kinetic energy per
grain [m g d]; the e-folding times of the windows' largest amplitude and energy (least squares on their
logarithms, the first window left out); and, from the energy's, when its peaks would fall below
pulses.rest.ke_per_grain. Asserts nothing; about 1 CPU min per 40 sqrt(d/g) on the 7,500-grain scene.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src")]    # this tree's grains first

from grains import config as grains_config, io, variants  # noqa: E402
from grains.dem.integrate import Simulation  # noqa: E402
from grains.dem.params import DEMParams  # noqa: E402
from grains.dem.rest import translational_motion  # noqa: E402
from grains.dem.state import GrainState  # noqa: E402
from grains.pulses.protocol import PulseProtocol, amplitude_force  # noqa: E402

WINDOW = 5.0   # [sqrt(d/g)]


def ring_down(sim: Simulation, proto: PulseProtocol, P_DEM: float, duration: float) -> dict:
    """One pulse, then ``duration`` [sqrt(d/g)] off: the frame times t after switch-off [sqrt(d/g)], the
    centre of mass's height z_cm [d] and vertical velocity v_cm [sqrt(g d)], the kinetic energy per grain
    [m g d]."""
    dt = sim.params.numerics.dt
    n_frame = proto.frame_steps(dt)
    sim.F = amplitude_force(P_DEM)
    sim.advance(proto.on_frames * n_frame)
    sim.F = 0.0
    t_off, mass = sim.t, sim.m / sim.m.sum()
    out = {k: [] for k in ("t", "z_cm", "v_cm", "ke")}
    for _ in range(int(round(duration / proto.frame))):
        sim.advance(n_frame)
        out["t"].append(sim.t - t_off)
        out["z_cm"].append(float(mass @ sim.x[:, 2]))
        out["v_cm"].append(float(mass @ sim.v[:, 2]))
        out["ke"].append(translational_motion(sim)[1])
    return {k: np.array(v) for k, v in out.items()}


def e_folding(t_mid: np.ndarray, peak: np.ndarray) -> float:
    """tau of peak ~ exp(-t / tau), least squares on log(peak) [sqrt(d/g)]."""
    slope = np.polyfit(t_mid, np.log(peak), 1)[0]
    return float(-1.0 / slope)


def report(rd: dict, ke_bound: float) -> list[str]:
    t, v, ke = rd["t"], rd["v_cm"], rd["ke"]
    z = rd["z_cm"] - rd["z_cm"][t >= t[-1] - WINDOW].mean()
    late = t > 3.0
    up = t[late][1:][(v[late][:-1] < 0) & (v[late][1:] >= 0)]
    periods = np.diff(up)
    starts = np.arange(0.0, t[-1] - 1e-9, WINDOW)
    windows = [(t >= a) & (t < a + WINDOW) for a in starts]
    amp = np.array([np.abs(z[w]).max() for w in windows])
    ke_hi, ke_lo = np.array([ke[w].max() for w in windows]), np.array([ke[w].min() for w in windows])
    mid = starts + WINDOW / 2
    tau_z, tau_ke = e_folding(mid[1:], amp[1:]), e_folding(mid[1:], ke_hi[1:])
    below = mid[-1] + tau_ke * np.log(ke_hi[-1] / ke_bound)
    lines = [f"period of z_cm: median {np.median(periods):.3g} sqrt(d/g) over {periods.size} oscillations "
             f"[{periods.min():.3g}, {periods.max():.3g}]" if periods.size else "period of z_cm: no oscillation",
             "| window after switch-off | max abs(z_cm - <z_cm>) [d] | KE/grain max | KE/grain min |",
             "|---|---|---|---|"]
    lines += [f"| {a:g}-{a + WINDOW:g} | {z_:.2e} | {h:.2e} | {lo:.2e} |"
              for a, z_, h, lo in zip(starts, amp, ke_hi, ke_lo)]
    lines.append(f"e-folding time of the amplitude {tau_z:.3g}, of the energy's peaks {tau_ke:.3g} sqrt(d/g); at "
                 f"that rate the energy's peaks fall below the rest bound {ke_bound:g} at {below:.3g} after "
                 f"switch-off")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", action="append", required=True, help="config files, layered in order")
    ap.add_argument("--variant", default=variants.BASE, help="a sensitivity variant (default the config's own)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--P-DEM", dest="P_DEM", type=float, default=11.0)
    ap.add_argument("--time", type=float, default=40.0, help="after switch-off [sqrt(d/g)]")
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args()
    config = grains_config.load(*args.config)
    cfg = config if args.variant == variants.BASE else grains_config.variant_config(config, args.variant)
    if args.time < 2 * WINDOW:
        raise SystemExit(f"--time = {args.time!r}: must be at least {2 * WINDOW:g} sqrt(d/g) (two windows)")
    packing = variants.packing_file(config, args.variant, args.seed, str(args.results))
    params, proto = DEMParams.from_dict(cfg["dem"]), PulseProtocol.from_dict(cfg["pulses"])
    sim = Simulation(params, GrainState.from_dataset(io.read(packing)), threads=1)
    cpu0 = time.process_time()
    rd = ring_down(sim, proto, args.P_DEM, args.time)
    c = params.contact
    print(f"{args.variant}: {packing}, {sim.n} grains, mu {c.mu:g}, walls' friction (side, floor) "
          f"{c.wall_friction:g}, {c.floor_friction:g}; one pulse at P_DEM = {args.P_DEM:g}, T_on = "
          f"{proto.T_on:g}, then {args.time:g} off; {time.process_time() - cpu0:.0f} CPU s")
    print("\n".join(report(rd, proto.rest.ke_per_grain)))


if __name__ == "__main__":
    main()
