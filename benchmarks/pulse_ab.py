"""Two settings of the pulse protocol from the same packings, side by side: A against B.

For each packing, N pulses at one amplitude per setting, each setting going on from its own last rest
state; the two settings alternate pulse by pulse (A B, B A, A B, ...) so that the load of other processes
weighs on both alike. Each setting is a list of config files, layered as the workflow layers them, and
runs its pulses exactly as they say (time step, T_on, ``pulses.rest_on``, ...). Prints, per setting,
pooled over the packings: phi (the fraction of unjamming pulses, with its 95 % Wilson interval), the mean
V / V_tot, V_f(t) (when it peaks with the force on and off, and the last force-on frame with V_f > 0),
the skipped force-on time, the CPU seconds per pulse (the whole pulse: integration, frames, rest tests)
and the integrated and skipped steps, jammed and unjamming pulses apart, and <C> and sd(dPi) of the
pressure maps of the successive rest states (grains.analysis.series.stress_maps_stage with A's
``stress.maps``, as the speed/accuracy study measures them; pairs within one packing's series); then
B - A of phi with its 95 % Newcombe interval and Fisher's exact two-sided p, and how many pulses of the
two settings stayed bit-identical. Prints the machine; asserts nothing.

    python benchmarks/pulse_ab.py --a config/paper.yaml benchmarks/paper_dt2e-3.yaml \\
        --b config/paper.yaml benchmarks/paper_dt2e-3.yaml benchmarks/rest_on.yaml \\
        --packings P1.nc P2.nc --P-DEM 13.5 [--pulses 16] [--save out.json]
    python benchmarks/pulse_ab.py --pool out1.json out2.json     # one process per packing, pooled

Packings: ``python -m grains packing``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.stats import binomtest, fisher_exact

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

SETTINGS = ("A", "B")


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
    row = {"unjammed": bool(out["unjammed"]), "V": float(out["V"]), "skipped_time": float(out["skipped_time"]),
           "cpu_s": cpu, "steps": int(sim.cost["steps"]), "skipped_steps": int(out["skipped_steps"]),
           "t_peak_on": float(t[on][np.argmax(V_f[on])]), "t_peak_off": float(t[~on][np.argmax(V_f[~on])]),
           "t_last_moving_on": float(t[moving[-1]]) if moving.size else 0.0}
    return row, rest_records.record(out, sim.t, after, params), after


def map_statistics(records, P_DEM, radius, dem, maps_cfg):
    """C of every pair of successive rest states and dPi of every cell and pair, of one packing's series."""
    V_tot = float(np.sum(units.grain_volume(radius)))
    P = np.full(len(records), P_DEM)
    summary, rest = rest_records.split(rest_records.records_dataset(records, P, V_tot))
    rest["radius"] = ("grain", radius)
    Pi = series_analysis.stress_maps_stage(rest, summary, dem, maps_cfg).Pi.values
    return successive_correlation(Pi), increments(Pi).ravel()


def wilson(k, n):
    ci = binomtest(int(k), int(n)).proportion_ci(0.95, method="wilson")
    return ci.low, ci.high


def report(name, rows, C, dPi, V_tot, T_on):
    n = len(rows)
    unj = np.array([r["unjammed"] for r in rows], bool)
    low, high = wilson(unj.sum(), n)
    col = {k: np.array([r[k] for r in rows], float) for k in rows[0]}
    print(f"\n== {name}: {n} pulses")
    print(f"phi = {unj.mean():.3f} ({unj.sum()}/{n}), 95 % Wilson interval [{low:.3f}, {high:.3f}]")
    print(f"V / V_tot: mean {col['V'].mean() / V_tot:.4g}, sd {col['V'].std(ddof=1) / V_tot:.3g}")
    print(f"V_f(t): force-on peak at t = {np.median(col['t_peak_on']):.3g} (median; mean "
          f"{col['t_peak_on'].mean():.3g}), after switch-off at t = {np.median(col['t_peak_off']):.3g}; "
          f"last force-on frame with V_f > 0 at t = {np.median(col['t_last_moving_on']):.3g} (median, "
          f"T_on = {T_on:g})")
    skipped = col["skipped_time"]
    print(f"skipped force-on time: mean {skipped.mean():.3g} sqrt(d/g) ({skipped.mean() / T_on:.1%} of "
          f"T_on), in {np.count_nonzero(skipped)} of {n} pulses")
    for label, mask in (("jammed", ~unj), ("unjamming", unj), ("all", np.ones(n, bool))):
        if mask.any():
            print(f"  {label:9s} ({mask.sum():2d}): CPU {col['cpu_s'][mask].mean():.3f} s/pulse, integrated "
                  f"{col['steps'][mask].mean():.0f} steps/pulse, skipped "
                  f"{col['skipped_steps'][mask].mean():.0f}, skipped time {skipped[mask].mean():.3g}")
    C_sd = np.std(C, ddof=1) if C.size > 1 else np.nan
    print(f"<C> = {np.mean(C):.4f} over {C.size} pairs (sd {C_sd:.3g}); sd(dPi) = "
          f"{np.std(dPi, ddof=1):.4g} m g/d^2 over {dPi.size} cells x pairs")
    return col, unj


def newcombe(k1, n1, k2, n2):
    """95 % Newcombe (hybrid Wilson) interval of p2 - p1."""
    p1, p2 = k1 / n1, k2 / n2
    l1, u1 = wilson(k1, n1)
    l2, u2 = wilson(k2, n2)
    d = p2 - p1
    return d - np.hypot(p2 - l2, u1 - p1), d + np.hypot(u2 - p2, p1 - l1)


def run(args):
    """The pulses of every packing, both settings: a JSON-able record (settings, rows, C, dPi)."""
    cfgs = {"A": grains_config.load(*args.a), "B": grains_config.load(*(args.b or args.a))}
    params = {name: DEMParams.from_dict(cfgs[name]["dem"]) for name in SETTINGS}
    protos = {name: PulseProtocol.from_dict(protocol_section(cfgs[name]["pulses"])) for name in SETTINGS}
    head = (f"{datetime.datetime.now():%Y-%m-%d %H:%M}, commit {commit()}, {machine()}\n"
            f"P_DEM = {args.P_DEM:g}, {args.pulses} pulses per packing and setting, packings "
            f"{[str(p) for p in args.packings]}, {cfgs['A']['dem']['grains']['n']} grains")
    for name, files in (("A", args.a), ("B", args.b or args.a)):
        head += (f"\n{name}: {' + '.join(files)}: dt = {params[name].numerics.dt:g}, T_on = {protos[name].T_on:g}, "
                 f"test under the force {protos[name].rest_on}")
    print(head, flush=True)
    out = {"head": head, "T_on": {n: protos[n].T_on for n in SETTINGS},
           "rows": {n: [] for n in SETTINGS}, "C": {n: [] for n in SETTINGS}, "dPi": {n: [] for n in SETTINGS},
           "identical": 0, "V_tot": None}
    wall0 = time.perf_counter()
    for path in args.packings:
        start = GrainState.from_dataset(io.read(path))
        out["V_tot"] = float(np.sum(units.grain_volume(start.radius)))
        state = dict.fromkeys(SETTINGS, start)
        records = {name: [] for name in SETTINGS}
        same = True
        for k in range(args.pulses):
            for name in SETTINGS if k % 2 == 0 else SETTINGS[::-1]:
                row, record, state[name] = pulse(params[name], protos[name], state[name], args.P_DEM)
                out["rows"][name].append(row)
                records[name].append(record)
            same = same and np.array_equal(state["A"].x, state["B"].x)
            out["identical"] += same
            print(f"  {path.name} pulse {k + 1}: " + "; ".join(
                f"{name} unjammed {int(out['rows'][name][-1]['unjammed'])} skipped "
                f"{out['rows'][name][-1]['skipped_time']:.2f} CPU {out['rows'][name][-1]['cpu_s']:.2f} s"
                for name in SETTINGS) + f"; wall {time.perf_counter() - wall0:.0f} s", flush=True)
        for name in SETTINGS:
            c, d = map_statistics(records[name], args.P_DEM, start.radius, cfgs["A"]["dem"],
                                  cfgs["A"]["stress"]["maps"])
            out["C"][name] += c.tolist()
            out["dPi"][name] += d.tolist()
    return out


def pool(records):
    """Several runs' records (one per packing, say) as one."""
    out = {"head": "\n".join(r["head"] for r in records), "T_on": records[0]["T_on"], "V_tot": records[0]["V_tot"],
           "identical": sum(r["identical"] for r in records)}
    for key in ("rows", "C", "dPi"):
        out[key] = {n: sum((r[key][n] for r in records), []) for n in SETTINGS}
    return out


def summarize(out):
    cols = {name: report(name, out["rows"][name], np.array(out["C"][name]), np.array(out["dPi"][name]),
                         out["V_tot"], out["T_on"][name]) for name in SETTINGS}
    (col_a, unj_a), (col_b, unj_b) = cols["A"], cols["B"]
    low, high = newcombe(unj_a.sum(), unj_a.size, unj_b.sum(), unj_b.size)
    p = fisher_exact([[unj_a.sum(), unj_a.size - unj_a.sum()], [unj_b.sum(), unj_b.size - unj_b.sum()]]).pvalue
    print(f"\nphi B - A = {unj_b.mean() - unj_a.mean():+.3f}, 95 % Newcombe interval [{low:+.3f}, {high:+.3f}]; "
          f"Fisher exact p = {p:.3g}")
    print(f"pulses bit-identical between the settings (until they first differ): {out['identical']} of "
          f"{unj_b.size}")
    print(f"CPU per pulse, B / A: {col_b['cpu_s'].mean() / col_a['cpu_s'].mean():.3f}; integrated steps, B / A: "
          f"{col_b['steps'].sum() / col_a['steps'].sum():.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--a", nargs="+", help="config files of setting A, layered")
    ap.add_argument("--b", nargs="+", help="config files of setting B (default: A's)")
    ap.add_argument("--packings", nargs="+", type=Path)
    ap.add_argument("--P-DEM", type=float)
    ap.add_argument("--pulses", type=int, default=16, help="pulses per packing and setting")
    ap.add_argument("--save", type=Path, help="write the pulses' record here (JSON), for --pool")
    ap.add_argument("--pool", nargs="+", type=Path, help="report the records of earlier --save runs, pooled")
    args = ap.parse_args()
    if args.pool:
        out = pool([json.loads(p.read_text()) for p in args.pool])
        print(out["head"])
    else:
        if not (args.a and args.packings and args.P_DEM):
            ap.error("--a, --packings and --P-DEM are required (or --pool)")
        out = run(args)
        if args.save:
            args.save.write_text(json.dumps(out))
    summarize(out)


if __name__ == "__main__":
    main()
