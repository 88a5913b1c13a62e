"""The force-on skip at rest under the force (``pulses.rest_on``, docs/pulses.md) against the protocol
that integrates all of T_on: the same pulses from the same packings, with the option off and on.

For each packing, N pulses at one amplitude per setting, each setting going on from its own last rest
state; the two settings alternate pulse by pulse (off on, on off, off on, ...) so that the load of
other processes weighs on both alike. Prints, per setting, pooled over the packings: phi (the fraction
of unjamming pulses, with its 95 % Wilson interval), the mean V / V_tot, V_f(t) (when it peaks with the
force on and off, and the last force-on frame with V_f > 0), the skipped force-on time, the CPU seconds
per pulse (the whole pulse: integration, frames, rest tests) and the integrated and skipped steps,
jammed and unjamming pulses apart, and <C> and sd(dPi) of the pressure maps of the successive rest
states (grains.analysis.series.stress_maps_stage with the config's ``stress.maps``, as the
speed/accuracy study measures them; pairs within one packing's series). Also how many pulses of the two
settings stayed bit-identical (they are until the first skip). Prints the machine; asserts nothing.

    python benchmarks/pulse_rest_on.py --config config/config.yaml [more.yaml ...] \\
        --packings P1.nc P2.nc --P-DEM 6.0 [--pulses 16]

The config files are layered as the workflow layers them; ``pulses.rest_on`` gives the test's
thresholds (its ``enabled`` is set off and on here). ``--off-config`` gives the "off" setting its own
config files (default: those of ``--config``), to time today's protocol against a new one, e.g. the
paper's dt = 5e-4 against dt = 2e-3 with the skip (docs/performance.md, "The cost of a pulse").
Packings: ``python -m grains packing``.
"""

from __future__ import annotations

import argparse
import datetime
import sys
import time
from pathlib import Path

import numpy as np
from scipy.stats import binomtest

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(Path(__file__).resolve().parent)]    # this tree's grains first

from dem_throughput import commit, machine

from grains import config as grains_config
from grains import io, units
from grains.analysis import rest_records
from grains.analysis import series as series_analysis
from grains.analysis.correlation import successive_correlation
from grains.analysis.increments import increments
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.pulses.protocol import PulseProtocol, run_pulse
from grains.pulses.series import protocol_section

SETTINGS = ("off", "on")


def pulse(params, proto, state, P_DEM):
    """One pulse from ``state``: (its row, its rest record, the state after it). The whole pulse is timed
    (CPU of the process), its rest tests and frames included."""
    sim = Simulation(params, state, threads=1)
    cpu0 = time.process_time()
    out = run_pulse(sim, P_DEM, proto, trace=True)
    cpu = time.process_time() - cpu0
    after = sim.state()
    t, V_f = out["t"], out["V_f"]
    on = np.arange(t.size) < proto.on_frames
    moving = np.flatnonzero(on & (V_f > 0))
    row = {"unjammed": out["unjammed"], "V": out["V"], "skipped_time": out["skipped_time"], "cpu_s": cpu,
           "steps": sim.cost["steps"], "skipped_steps": out["skipped_steps"],
           "t_peak_on": t[on][np.argmax(V_f[on])], "t_peak_off": t[~on][np.argmax(V_f[~on])],
           "t_last_moving_on": t[moving[-1]] if moving.size else 0.0}
    return row, rest_records.record(out, sim.t, after, params), after


def map_statistics(records, P_DEM, radius, dem, maps_cfg):
    """C of every pair of successive rest states and dPi of every cell and pair, of one packing's series."""
    V_tot = float(np.sum(units.grain_volume(radius)))
    P = np.full(len(records), P_DEM)
    summary, rest = rest_records.split(rest_records.records_dataset(records, P, V_tot))
    rest["radius"] = ("grain", radius)
    Pi = series_analysis.stress_maps_stage(rest, summary, dem, maps_cfg).Pi.values
    return successive_correlation(Pi), increments(Pi).ravel()


def report(name, rows, C, dPi, V_tot, proto):
    n = len(rows)
    unj = np.array([r["unjammed"] for r in rows], bool)
    ci = binomtest(int(unj.sum()), n).proportion_ci(0.95, method="wilson")
    col = {k: np.array([r[k] for r in rows], float) for k in rows[0]}
    print(f"\n== rest_on {name}: {n} pulses")
    print(f"phi = {unj.mean():.3f} ({unj.sum()}/{n}), 95 % Wilson interval [{ci.low:.3f}, {ci.high:.3f}]")
    print(f"V / V_tot: mean {col['V'].mean() / V_tot:.4g}, sd {col['V'].std(ddof=1) / V_tot:.3g}")
    print(f"V_f(t): force-on peak at t = {np.median(col['t_peak_on']):.3g} (median; mean "
          f"{col['t_peak_on'].mean():.3g}), after switch-off at t = {np.median(col['t_peak_off']):.3g}; "
          f"last force-on frame with V_f > 0 at t = {np.median(col['t_last_moving_on']):.3g} (median, "
          f"T_on = {proto.T_on:g})")
    skipped = col["skipped_time"]
    print(f"skipped force-on time: mean {skipped.mean():.3g} sqrt(d/g) ({skipped.mean() / proto.T_on:.1%} of "
          f"T_on), in {np.count_nonzero(skipped)} of {n} pulses")
    for label, mask in (("jammed", ~unj), ("unjamming", unj), ("all", np.ones(n, bool))):
        if mask.any():
            print(f"  {label:9s} ({mask.sum():2d}): CPU {col['cpu_s'][mask].mean():.3f} s/pulse, integrated "
                  f"{col['steps'][mask].mean():.0f} steps/pulse, skipped "
                  f"{col['skipped_steps'][mask].mean():.0f}, skipped time {skipped[mask].mean():.3g}")
    C_sd = np.std(C, ddof=1) if C.size > 1 else np.nan
    print(f"<C> = {np.mean(C):.4f} over {C.size} pairs (sd {C_sd:.3g}); sd(dPi) = "
          f"{np.std(dPi, ddof=1):.4g} m g/d^2 over {dPi.size} cells x pairs")
    return col


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", nargs="+", required=True, help="config files, layered")
    ap.add_argument("--packings", nargs="+", required=True, type=Path)
    ap.add_argument("--P-DEM", type=float, required=True)
    ap.add_argument("--pulses", type=int, default=16, help="pulses per packing and setting")
    ap.add_argument("--off-config", nargs="+", help="config files of the 'off' setting (default: --config)")
    args = ap.parse_args()

    cfgs = {"off": grains_config.load(*(args.off_config or args.config)), "on": grains_config.load(*args.config)}
    cfg = cfgs["on"]
    params = {name: DEMParams.from_dict(cfgs[name]["dem"]) for name in SETTINGS}
    protos = {}
    for name in SETTINGS:
        pulses = protocol_section(cfgs[name]["pulses"])
        protos[name] = PulseProtocol.from_dict({**pulses, "rest_on": {**pulses["rest_on"], "enabled": name == "on"}})
    print(f"{datetime.datetime.now():%Y-%m-%d %H:%M}, commit {commit()}, {machine()}")
    if args.off_config:
        print(f"'off' setting: config {' + '.join(args.off_config)}, dt = {params['off'].numerics.dt:g}; "
              f"'on': dt = {params['on'].numerics.dt:g}")
    print(f"config {' + '.join(args.config)}: {cfg['dem']['grains']['n']} grains, "
          f"T_on = {protos['on'].T_on:g}, P_DEM = {args.P_DEM:g}, {args.pulses} pulses per packing and "
          f"setting, packings {[str(p) for p in args.packings]}; the test under the force: {protos['on'].rest_on}")

    rows = {name: [] for name in SETTINGS}
    C = {name: [] for name in SETTINGS}
    dPi = {name: [] for name in SETTINGS}
    identical = 0
    wall0 = time.perf_counter()
    for path in args.packings:
        start = GrainState.from_dataset(io.read(path))
        state = dict.fromkeys(SETTINGS, start)
        records = {name: [] for name in SETTINGS}
        same = True
        for k in range(args.pulses):
            for name in SETTINGS if k % 2 == 0 else SETTINGS[::-1]:
                row, record, state[name] = pulse(params[name], protos[name], state[name], args.P_DEM)
                rows[name].append(row)
                records[name].append(record)
            same = same and np.array_equal(state["off"].x, state["on"].x)
            identical += same
            last = {name: rows[name][-1] for name in SETTINGS}
            print(f"  {path.name} pulse {k + 1}: " + "; ".join(
                f"{name} unjammed {int(r['unjammed'])} skipped {r['skipped_time']:.2f} CPU {r['cpu_s']:.2f} s"
                for name, r in last.items()) + f"; wall {time.perf_counter() - wall0:.0f} s", flush=True)
        for name in SETTINGS:
            c, d = map_statistics(records[name], args.P_DEM, start.radius, cfg["dem"], cfg["stress"]["maps"])
            C[name].append(c)
            dPi[name].append(d)
    V_tot = float(np.sum(units.grain_volume(start.radius)))
    cols = {name: report(name, rows[name], np.concatenate(C[name]), np.concatenate(dPi[name]), V_tot,
                         protos[name]) for name in SETTINGS}
    print(f"\npulses bit-identical between the settings (until the first skip of a packing): {identical} of "
          f"{len(rows['on'])}")
    cpu = cols["on"]["cpu_s"].mean() / cols["off"]["cpu_s"].mean()
    steps = cols["on"]["steps"].sum() / cols["off"]["steps"].sum()
    print(f"CPU per pulse, on / off: {cpu:.3f}; integrated steps, on / off: {steps:.3f}")


if __name__ == "__main__":
    main()
