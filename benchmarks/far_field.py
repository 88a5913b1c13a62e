"""The far field of a pulse (issue 15, part 3): how much the grains far from the focus move, how much
of the focused force they feel, and how much their stress changes from one rest state to the next.

Runs ``--pulses`` pulses of amplitude ``--P-DEM`` from a packing at rest with
:func:`grains.pulses.protocol.run_pulse` and the config's ``pulses`` rules, one pulse after the
other as a series does, and looks at every frame (every call of ``Simulation.advance`` that
run_pulse and the rest test make is one frame of ``pulses.frame``). Grains are binned by their
position at the rest state before the pulse: by the focal distance rho = |x / sigma| (the focused
force is F exp(-rho^2 / 2)), by the distance |x| to the focus (the centre of the bottom wall), by the
height z and by the horizontal distance sqrt(x^2 + y^2). Per bin it prints:

* during the pulse, force on and force off apart: the share of grain-frames whose displacement over
  one frame exceeds 1e-2 d (the V_f rule), 1e-3, 1e-4 and 1e-5 d; the share of grains that never
  exceed 1e-4 d in a frame of the pulse; the largest speed, net force and focused force;
* between the rest states before and after the pulse: the grains' displacement and the change of
  their Love-Weber pressure Pi_i = tr sigma_i; and for the x-averaged pressure map of Figs. 6-7
  (grains.analysis.maps, the config's ``stress`` settings) the increments dPi by focal distance of
  the cell, and what C and sd(dPi) would be had the grains beyond a focal distance been held at
  their previous rest state (positions and stress frozen: what sleeping them would do at best);
* the upper bound of what sleeping could save: the share of grain-frames and of contact-frames (both
  grains of a contact of the rest state) below each threshold, weighted by the cost of a step's
  passes (docs/performance.md); and of what cutting the focused force where it is below a bound
  would skip.

``--ab-rounds N`` also times, in one process, rounds of ``--ab-steps`` steps at rest with the focused
force off (F = 0: the drift skips the exponential) and at F = 1e-30 m g (the exponential evaluated for
every grain, no physical effect): the most that evaluating the force only where it matters can save.

    python benchmarks/far_field.py --packing PACKING.nc --config CONFIG.yaml --P-DEM 6.0 --pulses 3

Prints figures, asserts nothing.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from grains import config as config_mod
from grains import io
from grains.analysis import maps
from grains.analysis.coarse_grain import Grid
from grains.analysis.correlation import correlation
from grains.analysis.stress import grain_stress
from grains.dem.integrate import Simulation
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.pulses.protocol import PulseProtocol, run_pulse

from dem_throughput import commit, machine

THRESHOLDS = (1e-2, 1e-3, 1e-4, 1e-5)  # displacement over one frame [d]; 1e-2 is pulses.motion (V_f)
NEVER = 2                               # index of the threshold of the "never moved" column (1e-4 d)
FREEZE = (3.0, 5.0, 7.0, 10.0)          # focal distances beyond which grains are held (counterfactual) [sigma]
FORCE_BOUNDS = (1e-9, 1e-6, 1e-3)       # bounds below which the focused force would be left out [m g]
# ns per grain per step of the three passes at rest, 7,500 grains, 1 thread (docs/performance.md)
DRIFT_NS, PAIR_NS, KICK_NS = 18.0, 107.0, 3.0
SCHEMES = {  # name: (label, bin edges in the scheme's unit, unit)
    "rho": ("focal distance rho = |x/sigma|", (0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 12, 15, 20, 40), "sigma"),
    "r": ("distance |x| to the focus", (0, 1, 2, 3, 4, 6, 8, 10, 13, 16, 20, 25, 30, 40, 60), "d"),
    "z": ("height z", (0, 1, 2, 3, 4, 6, 8, 10, 13, 16, 20, 25, 30, 40, 60), "d"),
    "h": ("horizontal distance sqrt(x^2+y^2)", (0, 1, 2, 3, 4, 5, 6, 8, 10, 12), "d"),
}
WINDOWS_ON = (0.0, 0.1, 0.5, 1.0, 2.0, 5.0, np.inf)    # time windows after switch-on [sqrt(d/g)]
WINDOWS_OFF = (0.0, 0.1, 0.5, 1.0, 2.0, 5.0, np.inf)   # time windows after switch-off [sqrt(d/g)]
FAR = (4.0, 8.0)                                       # rho bounds of the time profile [sigma]


def focal_distance(x, params: DEMParams) -> np.ndarray:
    """rho = sqrt((x/s_x)^2 + (y/s_y)^2 + (z/s_z)^2) [sigma]: the focused force is F exp(-rho^2/2)."""
    s = np.array([params.focus.sigma_x, params.focus.sigma_y, params.focus.sigma_z])
    return np.sqrt(np.einsum("ij,ij->i", x / s, x / s))


def coordinates(x, params: DEMParams) -> dict:
    """The binning coordinate of each scheme, per grain."""
    return {"rho": focal_distance(x, params), "r": np.linalg.norm(x, axis=1), "z": x[:, 2],
            "h": np.hypot(x[:, 0], x[:, 1])}


def bin_index(values, edges) -> np.ndarray:
    """Bin of each value among ``edges`` (the last bin open), clipped to the table."""
    return np.clip(np.digitize(values, edges[1:-1]), 0, len(edges) - 2)


class ObservedSimulation(Simulation):
    """A Simulation whose ``advance`` hands itself to ``observer`` after each call: run_pulse and the
    rest test advance one frame per call, so the observer sees every frame."""

    observer = None

    def advance(self, n_steps: int) -> None:
        super().advance(n_steps)
        if self.observer is not None:
            self.observer(self)


class PulseFrames:
    """Per-bin tallies of the frames of one pulse, started at the rest state before it."""

    def __init__(self, sim: Simulation, params: DEMParams, rest: GrainState, T_on: float):
        self.params = params
        self.x_prev = sim.x.copy()
        self.t0 = sim.t
        self.t_off = sim.t + T_on
        self.coord = coordinates(self.x_prev, params)
        self.bins = {k: bin_index(self.coord[k], np.asarray(SCHEMES[k][1], float)) for k in SCHEMES}
        self.nb = {k: len(SCHEMES[k][1]) - 1 for k in SCHEMES}
        # grains sorted by bin, and where each non-empty bin starts: per-bin maxima by one reduceat
        self.order = {k: np.argsort(self.bins[k], kind="stable") for k in SCHEMES}
        self.filled = {k: np.unique(self.bins[k]) for k in SCHEMES}
        self.starts = {k: np.searchsorted(self.bins[k][self.order[k]], self.filled[k]) for k in SCHEMES}
        self.ci, self.cj = rest.contact_i, rest.contact_j
        branch = rest.x[self.ci] - rest.x[self.cj]
        self.normal = branch / np.linalg.norm(branch, axis=1)[:, None]                # from j to i
        self.f_n = np.abs(np.einsum("ij,ij->i", rest.contact_force, self.normal))    # [m g]
        n, nt = sim.n, len(THRESHOLDS)
        self.tally = {phase: {k: {"frames": np.zeros(self.nb[k]), "above": np.zeros((self.nb[k], nt)),
                                  "speed": np.zeros(self.nb[k]), "net": np.zeros(self.nb[k]),
                                  "focused": np.zeros(self.nb[k])}
                              for k in SCHEMES} for phase in ("on", "off")}
        self.ever = np.zeros((n, nt), bool)
        self.lost = np.zeros((nt, n, 3))   # per threshold: sum of the frame displacements below it [d]
        self.grain_frames = {"on": 0, "off": 0}
        self.slow_grain = {"on": np.zeros(nt), "off": np.zeros(nt)}
        self.slow_pair = {"on": np.zeros(nt), "off": np.zeros(nt)}
        self.contact_frames = {"on": 0, "off": 0}
        # adding less than a quarter of an ulp of the grain's weight to it leaves it unchanged, fused or not
        self.quarter_ulp = 0.25 * np.spacing(sim.m * params.numerics.gravity)
        self.cut = {"frames": 0, "grain_frames": 0, "exact": 0, "skipped": np.zeros(len(FORCE_BOUNDS)),
                    "omitted": np.zeros(len(FORCE_BOUNDS)), "total": 0.0}
        far = [self.coord["rho"] >= b for b in FAR]
        self.far = np.stack(far)                                                   # (far, grain)
        self.profile = {"on": np.zeros((len(WINDOWS_ON) - 1, len(FAR), nt + 1)),  # last column: grain-frames
                        "off": np.zeros((len(WINDOWS_OFF) - 1, len(FAR), nt + 1))}
        self.window_frames = {"on": np.zeros(len(WINDOWS_ON) - 1), "off": np.zeros(len(WINDOWS_OFF) - 1)}

    def __call__(self, sim: Simulation) -> None:
        phase = "on" if sim.F != 0.0 else "off"
        step = sim.x - self.x_prev
        disp = np.linalg.norm(step, axis=1)
        self.x_prev = sim.x.copy()
        above = disp[:, None] > np.asarray(THRESHOLDS)[None, :]                    # (grain, threshold)
        self.ever |= above
        for j in range(len(THRESHOLDS)):
            self.lost[j] += np.where(above[:, j, None], 0.0, step)
        speed = np.linalg.norm(sim.v, axis=1)
        net = np.linalg.norm(sim.f, axis=1)
        rho = focal_distance(sim.x, self.params)
        focused = sim.F * np.exp(-0.5 * rho**2)
        for k in SCHEMES:
            t, b, nb = self.tally[phase][k], self.bins[k], self.nb[k]
            t["frames"] += np.bincount(b, minlength=nb)
            for j in range(len(THRESHOLDS)):
                t["above"][:, j] += np.bincount(b, weights=above[:, j], minlength=nb)
            for name, value in (("speed", speed), ("net", net), ("focused", focused)):
                top = np.maximum.reduceat(value[self.order[k]], self.starts[k])
                t[name][self.filled[k]] = np.maximum(t[name][self.filled[k]], top)
        self.grain_frames[phase] += sim.n
        self.slow_grain[phase] += np.count_nonzero(~above, axis=0)
        both_slow = ~above[self.ci] & ~above[self.cj]
        self.slow_pair[phase] += np.count_nonzero(both_slow, axis=0)
        self.contact_frames[phase] += len(self.ci)
        if phase == "on":
            self.cut["frames"] += 1
            self.cut["grain_frames"] += sim.n
            self.cut["total"] += float(np.sum(focused))
            self.cut["exact"] += np.count_nonzero(focused < self.quarter_ulp)
            for j, bound in enumerate(FORCE_BOUNDS):
                low = focused < bound
                self.cut["skipped"][j] += np.count_nonzero(low)
                self.cut["omitted"][j] = max(self.cut["omitted"][j], float(np.sum(focused[low])))
            windows, t_rel = WINDOWS_ON, sim.t - self.t0
        else:
            windows, t_rel = WINDOWS_OFF, sim.t - self.t_off
        w = int(np.clip(np.searchsorted(windows, t_rel - 1e-9, side="right") - 1, 0, len(windows) - 2))
        self.window_frames[phase][w] += 1
        for f in range(len(FAR)):
            self.profile[phase][w, f, :-1] += np.count_nonzero(above[self.far[f]], axis=0)
            self.profile[phase][w, f, -1] += np.count_nonzero(self.far[f])


def rest_change(state0: GrainState, state1: GrainState, params: DEMParams, P_DEM: float, unjammed: bool,
                maps_cfg: dict, phi_min: float) -> dict:
    """Displacement and pressure change of every grain between two rest states; the x-averaged
    pressure maps of both (Figs. 6-7), C and sd(dPi) over the cells inside the packing, and the same
    with the grains beyond each focal distance of :data:`FREEZE` held at their first rest state."""
    lower, upper = params.box.lower, params.box.upper
    s0, s1 = grain_stress(state0, lower, upper), grain_stress(state1, lower, upper)
    Pi0, Pi1 = np.trace(s0, axis1=1, axis2=2), np.trace(s1, axis1=1, axis2=2)
    grid = Grid(lower, upper, float(maps_cfg["spacing"]))
    width = float(maps_cfg["width"])
    rho = focal_distance(state0.x, params)

    def pressure_maps(x1, s1_):
        ds = maps.stress_maps(np.stack([state0.x, x1]), state0.radius, np.stack([s0, s1_]),
                              np.array([-1, int(unjammed)]), P_DEM, grid, width=width)
        return ds.Pi.values, ds.phi.values

    Pi_map, phi_map = pressure_maps(state1.x, s1)
    inside = phi_map.min(axis=0) >= phi_min
    dPi = Pi_map[1] - Pi_map[0]
    out = {"disp": np.linalg.norm(state1.x - state0.x, axis=1), "dPi_grain": Pi1 - Pi0, "Pi_grain": Pi0,
           "C": correlation(Pi_map[0], Pi_map[1], inside), "dPi_sd": float(np.std(dPi[inside], ddof=1)),
           "dPi_med": float(np.median(np.abs(dPi[inside]))),
           "Pi_sd": float(np.std(Pi_map[0][inside], ddof=1)), "inside": inside, "dPi_map": dPi,
           "Pi_map": Pi_map[0], "y": grid.centres(1), "z": grid.centres(2), "freeze": []}
    for cut in FREEZE:
        held = rho >= cut
        x1f = np.where(held[:, None], state0.x, state1.x)
        s1f = np.where(held[:, None, None], s0, s1)
        Pif, _ = pressure_maps(x1f, s1f)
        dPif = Pif[1] - Pif[0]
        out["freeze"].append({"cut": cut, "held": float(np.mean(held)),
                              "C": correlation(Pif[0], Pif[1], inside),
                              "dPi_sd": float(np.std(dPif[inside], ddof=1)),
                              "dPi_med": float(np.median(np.abs(dPif[inside])))})
    return out


def run(args) -> None:
    cfg = config_mod.load(args.config)
    params = DEMParams.from_dict(cfg["dem"])
    proto = PulseProtocol.from_dict(cfg["pulses"])
    stress_cfg = cfg["stress"]
    state = GrainState.from_dataset(io.read(args.packing))
    print(f"machine: {machine()}")
    print(f"commit: {commit()}; packing {args.packing}; config {args.config}; threads {args.threads}")
    print(f"scene: {state.n} grains, box {params.box.L_x:g} x {params.box.L_y:g} x {params.box.L_z:g}, "
          f"dt = {params.numerics.dt:g}, focus sigma = ({params.focus.sigma_x:g}, {params.focus.sigma_y:g}, "
          f"{params.focus.sigma_z:g}) at the centre of the bottom wall; P_DEM = {args.P_DEM:g} "
          f"(F = {args.P_DEM**2:g} m g), T_on = {proto.T_on:g}, frame = {proto.frame:g}, {args.pulses} pulses")
    if args.ab_rounds:
        force_ab(params, state, args)
    sim = ObservedSimulation(params, state, threads=args.threads)
    pulses = []
    for k in range(args.pulses):
        state0 = sim.state()
        frames = PulseFrames(sim, params, state0, proto.T_on)
        sim.observer = frames
        wall0, cost0 = time.perf_counter(), dict(sim.cost)
        out = run_pulse(sim, args.P_DEM, proto)
        sim.observer = None
        wall = time.perf_counter() - wall0
        state1 = sim.state()
        change = rest_change(state0, state1, params, args.P_DEM, out["unjammed"], stress_cfg["maps"],
                             stress_cfg["statistics"]["phi_min"])
        grain_steps = sim.cost["grain_steps"] - cost0["grain_steps"]
        V_tot = float(np.sum(4.0 / 3.0 * np.pi * state.radius**3))
        print(f"pulse {k + 1}: V/V_tot = {out['V'] / V_tot:.4g}, V_f_max/V_tot = {out['V_f_max'] / V_tot:.4g}, "
              f"unjammed {out['unjammed']} ({out['n_moved']} grains moved > {proto.unjam_distance:g} d), "
              f"at rest {out['off_time']:.2f} after switch-off; C = {change['C']:.5f}, sd(dPi) = "
              f"{change['dPi_sd']:.4g}, sd(Pi) = {change['Pi_sd']:.4g} m g/d^2; {grain_steps:.3g} grain-steps, "
              f"{wall:.0f} s wall ({grain_steps / wall:.3g} grain-steps/s with the observer)", flush=True)
        pulses.append({"out": out, "frames": frames, "change": change})
    report(pulses, params, proto, args)


def force_ab(params: DEMParams, state: GrainState, args) -> None:
    """Rounds of ``ab_steps`` at rest with F = 0 and F = 1e-30, alternating; medians and the per-round
    ratio (the cost of evaluating the focused force at every grain)."""
    sims = {F: Simulation(params, state, threads=args.threads) for F in (0.0, 1e-30)}
    for F, s in sims.items():
        s.F = F
        s.advance(10)
    times = {F: [] for F in sims}
    for r in range(args.ab_rounds):
        for F in (sims if r % 2 == 0 else list(sims)[::-1]):
            w0 = sims[F].cost["wall_s"]
            sims[F].advance(args.ab_steps)
            times[F].append((sims[F].cost["wall_s"] - w0) / (args.ab_steps * state.n) * 1e9)
    ratio = [a / b for a, b in zip(times[1e-30], times[0.0])]
    q = np.quantile(ratio, [0.25, 0.5, 0.75])
    print(f"\nfocused force evaluated everywhere (F = 1e-30) against skipped (F = 0), at rest, {args.ab_rounds} "
          f"rounds of {args.ab_steps} steps: median {statistics.median(times[1e-30]):.1f} against "
          f"{statistics.median(times[0.0]):.1f} ns per grain-step; per-round ratio median {q[1]:.4f} "
          f"[middle half {q[0]:.4f}, {q[2]:.4f}]")


def fmt(v, spec=".2g") -> str:
    return "-" if not np.isfinite(v) else format(v, spec)


def edges_label(k, params: DEMParams) -> list[str]:
    e = SCHEMES[k][1]
    return [f"{e[i]:g}-{e[i + 1]:g}" for i in range(len(e) - 1)]


def report(pulses, params: DEMParams, proto: PulseProtocol, args) -> None:
    thr = " | ".join(f"> {t:g}" for t in THRESHOLDS)
    np_ = len(pulses)
    unj = [p["out"]["unjammed"] for p in pulses]
    print(f"\nsummary: {sum(unj)} of {np_} pulses unjammed; mean over the pulses: C = "
          f"{np.mean([p['change']['C'] for p in pulses]):.5f}, sd(dPi) = "
          f"{np.mean([p['change']['dPi_sd'] for p in pulses]):.4g}, off_time = "
          f"{np.mean([p['out']['off_time'] for p in pulses]):.3g}")
    print(f"\nAll {np_} pulses pooled. Displacement per frame ({proto.frame:g} sqrt(d/g)); a threshold eps d per frame is "
          f"a mean speed eps / {proto.frame:g}. Shares of grain-frames; 'never' is the share of the bin's grains "
          f"(per pulse) that never moved > {THRESHOLDS[NEVER]:g} d in a frame of the pulse.")
    for k, (label, edges, unit) in SCHEMES.items():
        rows = edges_label(k, params)
        print(f"\n### by {label} [{unit}]")
        print(f"| bin [{unit}] | grains | f_foc max | on: {thr} | off: {thr} | never | speed max | net f max |")
        print("|" + "---|" * (6 + 2 * len(THRESHOLDS)))
        grains = sum(np.bincount(p["frames"].bins[k], minlength=len(rows)) for p in pulses) / np_
        never = sum(np.bincount(p["frames"].bins[k], weights=~p["frames"].ever[:, NEVER], minlength=len(rows))
                    for p in pulses) / np_
        on = [p["frames"].tally["on"][k] for p in pulses]
        off = [p["frames"].tally["off"][k] for p in pulses]
        for i, row in enumerate(rows):
            if grains[i] == 0:
                continue
            cells = [row, f"{grains[i]:.0f}", fmt(max(t["focused"][i] for t in on))]
            for tallies in (on, off):
                fr = sum(t["frames"][i] for t in tallies)
                cells += [fmt(sum(t["above"][i, j] for t in tallies) / fr) for j in range(len(THRESHOLDS))]
            sp = max(max(t["speed"][i] for t in on), max(t["speed"][i] for t in off))
            nf = max(max(t["net"][i] for t in on), max(t["net"][i] for t in off))
            cells += [fmt(never[i] / grains[i]), fmt(sp), fmt(nf)]
            print("| " + " | ".join(cells) + " |")

    print(f"\n### far grains by time: share of the grain-frames of the grains at rho >= {FAR} sigma above each "
          "threshold, by time after switch-on (on) and switch-off (off)")
    print("| phase | window | frames | " + " | ".join(f"rho>={f:g}: {thr}" for f in FAR) + " |")
    print("|" + "---|" * (3 + len(FAR) * len(THRESHOLDS)))
    for phase, windows in (("on", WINDOWS_ON), ("off", WINDOWS_OFF)):
        prof = sum(p["frames"].profile[phase] for p in pulses)
        for w in range(len(windows) - 1):
            frames_w = sum(p["frames"].window_frames[phase][w] for p in pulses) / np_
            if frames_w == 0:
                continue
            cells = [phase, f"{windows[w]:g}-{windows[w + 1]:g}", f"{frames_w:.0f}"]
            for f in range(len(FAR)):
                cells += [fmt(prof[w, f, j] / prof[w, f, -1]) if prof[w, f, -1] else "-"
                          for j in range(len(THRESHOLDS))]
            print("| " + " | ".join(cells) + " |")

    print("\n### between the rest states before and after each pulse, by focal distance rho [sigma] "
          "(grain displacement |dx| [d], grain pressure Pi_i = tr sigma_i [m g/d^2], pooled over pulses)")
    print("| bin [sigma] | grains | |dx| median | |dx| 90 % | |dx| max | moved > 1 d | rms dPi_i | rms Pi_i | "
          "rms dPi_i / rms Pi_i |")
    print("|" + "---|" * 9)
    rows = edges_label("rho", params)
    bins = np.concatenate([p["frames"].bins["rho"] for p in pulses])
    disp = np.concatenate([p["change"]["disp"] for p in pulses])
    dPi = np.concatenate([p["change"]["dPi_grain"] for p in pulses])
    Pi = np.concatenate([p["change"]["Pi_grain"] for p in pulses])
    for i, row in enumerate(rows):
        sel = bins == i
        if not sel.any():
            continue
        rms_d, rms_p = np.sqrt(np.mean(dPi[sel] ** 2)), np.sqrt(np.mean(Pi[sel] ** 2))
        print(f"| {row} | {np.count_nonzero(sel) / np_:.0f} | {fmt(np.median(disp[sel]))} | "
              f"{fmt(np.quantile(disp[sel], 0.9))} | {fmt(disp[sel].max())} | "
              f"{np.count_nonzero(disp[sel] > proto.unjam_distance) / np_:.1f} | {fmt(rms_d)} | {fmt(rms_p)} | "
              f"{fmt(rms_d / rms_p)} |")

    print("\n### the x-averaged pressure map (Figs. 6-7): increments dPi of the cells inside the packing, by the "
          "focal distance of the cell rho_yz = |(y/s_y, z/s_z)| [sigma], pooled over pulses")
    print("| bin [sigma] | cells | rms dPi | rms Pi | share of sum dPi^2 |")
    print("|---|---|---|---|---|")
    s_y, s_z = params.focus.sigma_y, params.focus.sigma_z
    cell_b, cell_d, cell_p = [], [], []
    for p in pulses:
        c = p["change"]
        zz, yy = np.meshgrid(c["z"], c["y"], indexing="ij")
        rho_c = np.hypot(yy / s_y, zz / s_z)[c["inside"]]
        cell_b.append(bin_index(rho_c, np.asarray(SCHEMES["rho"][1], float)))
        cell_d.append(c["dPi_map"][c["inside"]])
        cell_p.append(c["Pi_map"][c["inside"]])
    cell_b, cell_d, cell_p = map(np.concatenate, (cell_b, cell_d, cell_p))
    total = np.sum(cell_d**2)
    for i, row in enumerate(rows):
        sel = cell_b == i
        if not sel.any():
            continue
        print(f"| {row} | {np.count_nonzero(sel) / np_:.0f} | {fmt(np.sqrt(np.mean(cell_d[sel] ** 2)))} | "
              f"{fmt(np.sqrt(np.mean(cell_p[sel] ** 2)))} | {fmt(np.sum(cell_d[sel] ** 2) / total)} |")

    print("\n### holding the grains beyond rho_c at their previous rest state (positions and stress): C, "
          "sd(dPi) and median |dPi| of the map against the true ones, per pulse")
    print("| pulse | unjammed | C | sd(dPi) | median abs(dPi) | "
          + " | ".join(f"rho_c = {c:g}: held, C - C_true, sd/sd_true - 1, med/med_true - 1" for c in FREEZE) + " |")
    print("|" + "---|" * (5 + len(FREEZE)))
    for n, p in enumerate(pulses, 1):
        c = p["change"]
        cells = [str(n), str(p["out"]["unjammed"]), f"{c['C']:.5f}", f"{c['dPi_sd']:.4g}", f"{c['dPi_med']:.3g}"]
        cells += [f"{fz['held']:.2f}, {fz['C'] - c['C']:+.2g}, {fz['dPi_sd'] / c['dPi_sd'] - 1:+.2g}, "
                  f"{fz['dPi_med'] / c['dPi_med'] - 1:+.2g}" for fz in c["freeze"]]
        print("| " + " | ".join(cells) + " |")

    print("\n### upper bound of the saving (a grain 'slow' in a frame moved less than eps in it; a contact slow "
          "when both its grains were; contacts of the rest state before the pulse)")
    print("| eps [d/frame] | slow grain-frames on | off | all | slow contact-frames on | off | all | "
          "never above eps (grains) | saving bound, per frame | saving bound, per pulse |")
    print("|" + "---|" * 10)
    step_ns = DRIFT_NS + PAIR_NS + KICK_NS
    for j, eps in enumerate(THRESHOLDS):
        g = {ph: sum(p["frames"].slow_grain[ph][j] for p in pulses) / sum(p["frames"].grain_frames[ph]
                                                                          for p in pulses)
             for ph in ("on", "off")}
        c = {ph: sum(p["frames"].slow_pair[ph][j] for p in pulses) / sum(p["frames"].contact_frames[ph]
                                                                         for p in pulses)
             for ph in ("on", "off")}
        gf = sum(sum(p["frames"].slow_grain[ph][j] for ph in ("on", "off")) for p in pulses)
        gall = gf / sum(sum(p["frames"].grain_frames.values()) for p in pulses)
        cf = sum(sum(p["frames"].slow_pair[ph][j] for ph in ("on", "off")) for p in pulses)
        call = cf / sum(sum(p["frames"].contact_frames.values()) for p in pulses)
        never = np.mean([np.mean(~p["frames"].ever[:, j]) for p in pulses])
        never_pairs = np.mean([np.mean(~p["frames"].ever[p["frames"].ci, j] & ~p["frames"].ever[p["frames"].cj, j])
                               for p in pulses])
        saving = ((DRIFT_NS + KICK_NS) * gall + PAIR_NS * call) / step_ns
        saving_pulse = ((DRIFT_NS + KICK_NS) * never + PAIR_NS * never_pairs) / step_ns
        print(f"| {eps:g} | {fmt(g['on'], '.3f')} | {fmt(g['off'], '.3f')} | {fmt(gall, '.3f')} | "
              f"{fmt(c['on'], '.3f')} | {fmt(c['off'], '.3f')} | {fmt(call, '.3f')} | {fmt(never, '.3f')} | "
              f"{saving:.0%} | {saving_pulse:.0%} |")
    on_frames = sum(p["frames"].grain_frames["on"] for p in pulses)
    all_frames = sum(sum(p["frames"].grain_frames.values()) for p in pulses)
    print(f"(weights: drift + kick {DRIFT_NS + KICK_NS:g}, pairs {PAIR_NS:g} of {step_ns:g} ns per grain-step; "
          f"force-on frames are {on_frames / all_frames:.0%} of the grain-frames)")

    print("\n### leaving the focused force out where it is below a bound b (force-on frames only)")
    print("| b [m g] | share of force-on grain-frames skipped | largest force left out in a frame [m g] | "
          "its share of the frame's total focused force |")
    print("|---|---|---|---|")
    for j, b in enumerate(FORCE_BOUNDS):
        skipped = sum(p["frames"].cut["skipped"][j] for p in pulses) / sum(p["frames"].cut["grain_frames"]
                                                                           for p in pulses)
        omitted = max(p["frames"].cut["omitted"][j] for p in pulses)
        per_frame_total = np.mean([p["frames"].cut["total"] / p["frames"].cut["frames"] for p in pulses])
        print(f"| {b:g} | {skipped:.3f} | {omitted:.3g} | {omitted / per_frame_total:.2g} |")
    exact = sum(p["frames"].cut["exact"] for p in pulses) / sum(p["frames"].cut["grain_frames"] for p in pulses)
    print(f"| ulp(m_i g) / 4 (the sum with the weight unchanged: bit-identical) | {exact:.3f} | 0 | 0 |")

    print("\n### the motion a sleeping rule would drop: per grain, the vector sum of its frame displacements in the "
          "frames where it moved less than eps, against its displacement between the rest states |dx|, by rho "
          "[sigma]; medians over the grains of the bin, pooled over pulses")
    print("| bin [sigma] | median |dx| | " + " | ".join(f"eps = {t:g}: median |lost|, median |lost| / |dx|"
                                                      for t in THRESHOLDS[1:]) + " |")
    print("|" + "---|" * (2 + len(THRESHOLDS) - 1))
    bins = np.concatenate([p["frames"].bins["rho"] for p in pulses])
    disp = np.concatenate([p["change"]["disp"] for p in pulses])
    lost = [np.concatenate([np.linalg.norm(p["frames"].lost[j], axis=1) for p in pulses])
            for j in range(len(THRESHOLDS))]
    for i, row in enumerate(rows):
        sel = bins == i
        if not sel.any():
            continue
        cells = [row, fmt(np.median(disp[sel]))]
        cells += [f"{fmt(np.median(lost[j][sel]))}, {fmt(np.median(lost[j][sel] / disp[sel]))}"
                  for j in range(1, len(THRESHOLDS))]
        print("| " + " | ".join(cells) + " |")
    print("\n### the same motion at the contacts of the rest state before the pulse: k_n |(lost_i - lost_j) . n|, "
          "the normal force a sleeping pair would miss, against the contact's normal force f_n; by the focal "
          "distance of the contact (mean rho of its grains) [sigma], medians over the contacts, pooled")
    print("| bin [sigma] | contacts | median f_n [m g] | " + " | ".join(
        f"eps = {t:g}: median missed [m g], median missed / f_n" for t in THRESHOLDS[1:]) + " |")
    print("|" + "---|" * (3 + len(THRESHOLDS) - 1))
    k_n = params.contact.k_n
    c_bin, c_fn, c_miss = [], [], [[] for _ in THRESHOLDS]
    for p in pulses:
        fr = p["frames"]
        rho_c = 0.5 * (fr.coord["rho"][fr.ci] + fr.coord["rho"][fr.cj])
        c_bin.append(bin_index(rho_c, np.asarray(SCHEMES["rho"][1], float)))
        c_fn.append(fr.f_n)
        for j in range(len(THRESHOLDS)):
            rel = fr.lost[j][fr.ci] - fr.lost[j][fr.cj]
            c_miss[j].append(k_n * np.abs(np.einsum("ij,ij->i", rel, fr.normal)))
    c_bin, c_fn = np.concatenate(c_bin), np.concatenate(c_fn)
    c_miss = [np.concatenate(m) for m in c_miss]
    for i, row in enumerate(rows):
        sel = c_bin == i
        if not sel.any():
            continue
        cells = [row, f"{np.count_nonzero(sel) / np_:.0f}", fmt(np.median(c_fn[sel]))]
        cells += [f"{fmt(np.median(c_miss[j][sel]))}, {fmt(np.median(c_miss[j][sel] / c_fn[sel]))}"
                  for j in range(1, len(THRESHOLDS))]
        print("| " + " | ".join(cells) + " |")

    moved = np.concatenate([p["frames"].coord["rho"][p["change"]["disp"] > proto.unjam_distance] for p in pulses])
    vf_far = [p["frames"].tally["on"]["rho"]["above"][:, 0] for p in pulses]
    print(f"\ngrains moved > {proto.unjam_distance:g} d between rest states: {moved.size} over {np_} pulses, "
          f"focal distance at most {fmt(moved.max() if moved.size else np.nan, '.3g')} sigma; "
          "V_f grain-frames (force on) by rho bin, pooled: "
          + ", ".join(f"{r}: {int(v)}" for r, v in zip(rows, sum(vf_far)) if v > 0))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--packing", type=Path, required=True, help="a packing at rest (python -m grains packing)")
    parser.add_argument("--config", type=Path, required=True, help="the config it was rained with")
    parser.add_argument("--P-DEM", dest="P_DEM", type=float, required=True, help="pulse amplitude sqrt(F / m g)")
    parser.add_argument("--pulses", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--ab-rounds", type=int, default=0, help="rounds of the F = 0 / F = 1e-30 timing (0: none)")
    parser.add_argument("--ab-steps", type=int, default=400)
    run(parser.parse_args())


if __name__ == "__main__":
    main()
