"""Settings of the pulse protocol compared pulse by pulse from the same rest states: a paired design.

One pile history, the reference chain: N pulses at one amplitude from a packing, each from the rest state
the one before left (the workflow's series, bit for bit, when the chain's config is the series' own). From
every rest state k of that chain (k = 0 is the packing), each arm runs one pulse of its own setting, and
the chain's own pulse k + 1 is the reference's. An arm is a list of config files layered as the workflow
layers them (another time step, say); the arm ``control`` is the chain's own setting from the state with
every grain centre moved by 1e-9 d in a random direction (seed 0), so that its discordance with the
reference measures what rounding alone does to a pulse's outcome.

Per arm against the reference, printed and saved (JSON, rewritten after every state, with the chain's
restart state beside it, so a run stopped early keeps its states and the same command resumes it): phi_arm - phi_ref with Newcombe's paired 95 % interval and McNemar's exact p
(grains.analysis.paired), the discordance, the paired difference of V / V_tot (mean, 95 % t interval),
the fraction of grains whose displacement over the pulse differs from the reference's by more than d/10
(|x_arm - x_ref| of the rest states after the pulse; jammed and unjamming reference pulses apart), and the
CPU per pulse. Prints the machine; asserts nothing.

    python benchmarks/pulse_paired.py --chain config/paper.yaml --packing P1.nc --P-DEM 12.75 --states 64 \\
        --arm dt5e-4 config/paper.yaml benchmarks/dt5e-4.yaml --arm dt2.5e-3 config/paper.yaml \\
        benchmarks/dt2.5e-3.yaml --arm control --save paired_1275.json
    python benchmarks/pulse_paired.py --report paired_1275.json [paired_1325.json ...]

Packings: ``python -m grains packing``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import sys
import time
from pathlib import Path

import numpy as np
from scipy import stats

sys.path[:0] = [str(Path(__file__).resolve().parents[1] / "src"), str(Path(__file__).resolve().parent)]

from dem_throughput import commit, machine
from pulse_ab import pulse

from grains import config as grains_config
from grains import io, units
from grains.analysis.paired import paired_difference, pairs_for_half_width
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.pulses.protocol import PulseProtocol
from grains.pulses.series import protocol_section

CONTROL = "control"
NUDGE = 1.0e-9        # [d], the control arm's displacement of every centre
MOVED = 0.1           # [d], a grain's displacement "differs" beyond this


def setting(files):
    cfg = grains_config.load(*files)
    return DEMParams.from_dict(cfg["dem"]), PulseProtocol.from_dict(protocol_section(cfg["pulses"]))


def nudged(state: GrainState, rng) -> GrainState:
    """The state with every centre moved by NUDGE in a random direction; nothing else changed."""
    u = rng.normal(size=state.x.shape)
    x = state.x + NUDGE * u / np.linalg.norm(u, axis=1, keepdims=True)
    return GrainState(**{**vars(state), "x": x})


def save(path: Path, out: dict) -> None:
    tmp = path.with_suffix(path.suffix + ".part")
    tmp.write_text(json.dumps(out))
    os.replace(tmp, path)


def run(args) -> dict:
    chain = setting(args.chain)
    arms = {name: (setting(args.chain) if name == CONTROL else setting(files)) for name, *files in args.arm}
    head = (f"{datetime.datetime.now():%Y-%m-%d %H:%M}, commit {commit()}, {machine()}\n"
            f"P_DEM = {args.P_DEM:g}, {args.states} rest states of one chain from {args.packing}; reference "
            f"{' + '.join(args.chain)}: dt = {chain[0].numerics.dt:g}")
    for name, *files in args.arm:
        head += f"\narm {name}: " + (f"the reference's setting, every centre moved by {NUDGE:g} d" if name == CONTROL
                                     else f"{' + '.join(files)}: dt = {arms[name][0].numerics.dt:g}")
    print(head, flush=True)
    state = GrainState.from_dataset(io.read(args.packing))
    out = {"head": head, "P_DEM": args.P_DEM, "V_tot": float(np.sum(units.grain_volume(state.radius))),
           "reference": [], "arms": {name: [] for name in arms}}
    rng = np.random.default_rng(0)
    done = 0
    restart = args.save.with_suffix(".state.nc") if args.save else None
    if restart is not None and restart.exists():       # resume: the states the restart file has passed
        saved = io.read(restart)
        done = int(saved.attrs["states_done"])
        old = json.loads(args.save.read_text())
        out["reference"] = old["reference"][:done]
        out["arms"] = {name: old["arms"][name][:done] for name in arms}
        state = GrainState.from_dataset(saved)
        rng = np.random.default_rng(0)
        rng.normal(size=(done,) + state.x.shape)          # the control's draws so far, skipped
        print(f"resuming after {done} states from {restart}", flush=True)
    wall0 = time.perf_counter()
    for k in range(done, args.states):
        ref, _, ref_after = pulse(*chain, state, args.P_DEM)
        out["reference"].append(ref)
        line = f"state {k}: reference unjammed {int(ref['unjammed'])} CPU {ref['cpu_s']:.1f} s"
        for name, (params, proto) in arms.items():
            start = nudged(state, rng) if name == CONTROL else state
            row, _, after = pulse(params, proto, start, args.P_DEM)
            row["differs"] = float(np.mean(np.linalg.norm(after.x - ref_after.x, axis=1) > MOVED))
            out["arms"][name].append(row)
            line += f"; {name} {int(row['unjammed'])} (differs {row['differs']:.3f}, CPU {row['cpu_s']:.1f} s)"
        print(line + f"; wall {time.perf_counter() - wall0:.0f} s", flush=True)
        state = ref_after
        if args.save:
            save(args.save, out)
            restart_state = state.to_dataset()
            restart_state.attrs["states_done"] = k + 1
            io.write(restart_state, restart)
    return out


TABLE = ("| P_DEM | arm | states | phi ref. | phi arm | arm - ref. (95 % paired) | McNemar p | discordant | "
         "V / V_ref - 1, mean [95 %] | grains differing > d/10, median (jammed / unjamming ref.) | CPU / ref. | "
         "states for +-0.1 |\n|---|---|---|---|---|---|---|---|---|---|---|---|")


def summarize(out: dict) -> list[str]:
    """Prints the comparison of every arm with the reference; returns its rows of :data:`TABLE`."""
    ref = out["reference"]
    n = min(len(ref), *(len(rows) for rows in out["arms"].values()))
    ref_unj = np.array([r["unjammed"] for r in ref[:n]], bool)
    ref_V = np.array([r["V"] for r in ref[:n]]) / out["V_tot"]
    ref_cpu = np.median([r["cpu_s"] for r in ref[:n]])
    print(f"\n== P_DEM = {out['P_DEM']:g}: {n} rest states; reference phi = {ref_unj.mean():.3f} "
          f"({ref_unj.sum()}/{n}), median CPU {ref_cpu:.1f} s/pulse")
    table = []
    for name, rows in out["arms"].items():
        rows = rows[:n]
        unj = np.array([r["unjammed"] for r in rows], bool)
        pd = paired_difference(ref_unj, unj)
        dV = np.array([r["V"] for r in rows]) / out["V_tot"] - ref_V
        t = stats.t.ppf(0.975, n - 1) * dV.std(ddof=1) / np.sqrt(n) if n > 1 else np.nan
        differs = np.array([r["differs"] for r in rows])
        cpu = np.median([r["cpu_s"] for r in rows])
        print(f"-- {name}: phi = {unj.mean():.3f} ({unj.sum()}/{n}); phi - phi_ref = {pd.difference:+.3f}, "
              f"95 % paired interval [{pd.low:+.3f}, {pd.high:+.3f}], McNemar exact p = {pd.p_value:.3g}; "
              f"discordant {pd.b_only + pd.a_only} of {n} ({pd.b_only} arm only, {pd.a_only} reference only)")
        print(f"   V / V_tot - reference: mean {dV.mean():+.3g} [{dV.mean() - t:+.3g}, {dV.mean() + t:+.3g}] "
              f"(reference mean {ref_V.mean():.3g}); |dV| / V_ref median {np.median(np.abs(dV) / ref_V):.3g}")
        for label, mask in (("jammed", ~ref_unj), ("unjamming", ref_unj)):
            if mask.any():
                print(f"   grains whose displacement differs by > {MOVED:g} d, after {label} reference pulses "
                      f"({mask.sum()}): median {np.median(differs[mask]):.4f}, mean {differs[mask].mean():.4f}, "
                      f"max {differs[mask].max():.4f}")
        print(f"   median CPU {cpu:.1f} s/pulse, {cpu / ref_cpu:.2f} x the reference's")
        rel = dV.mean() / ref_V.mean(), t / ref_V.mean()
        med = [f"{np.median(differs[m]):.4f}" if m.any() else "-" for m in (~ref_unj, ref_unj)]
        table.append(f"| {out['P_DEM']:g} | {name} | {n} | {ref_unj.sum()}/{n} | {unj.sum()}/{n} | "
                     f"{pd.difference:+.3f} [{pd.low:+.3f}, {pd.high:+.3f}] | {pd.p_value:.2g} | "
                     f"{pd.b_only} + {pd.a_only} | {rel[0]:+.3f} [{rel[0] - rel[1]:+.3f}, {rel[0] + rel[1]:+.3f}] | "
                     f"{med[0]} / {med[1]} | {cpu / ref_cpu:.2f} | {pairs_for_half_width(pd.discordance, 0.1)} |")
        print(f"   states for a +-0.1 interval at this discordance ({pd.discordance:.3f}): "
              f"{pairs_for_half_width(pd.discordance, 0.1)}; for +-0.05: {pairs_for_half_width(pd.discordance, 0.05)}")
    return table


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--chain", nargs="+", help="config files of the reference chain, layered")
    ap.add_argument("--arm", nargs="+", action="append", default=[],
                    help=f"NAME FILE...: an arm and its config files; '{CONTROL}' alone: the nudged reference")
    ap.add_argument("--packing", type=Path)
    ap.add_argument("--P-DEM", type=float)
    ap.add_argument("--states", type=int, default=64, help="rest states of the chain, each branched")
    ap.add_argument("--save", type=Path, help="write the record here (JSON) after every state")
    ap.add_argument("--report", nargs="+", type=Path, help="summarize earlier --save records")
    args = ap.parse_args()
    if args.report:
        table = []
        for path in args.report:
            out = json.loads(path.read_text())
            print(out["head"])
            table += summarize(out)
    else:
        if not (args.chain and args.arm and args.packing and args.P_DEM):
            ap.error("--chain, --arm, --packing and --P-DEM are required (or --report)")
        table = summarize(run(args))
    print("\n" + TABLE + "\n" + "\n".join(table))


if __name__ == "__main__":
    main()
