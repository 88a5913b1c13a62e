"""The unjamming threshold of the paper's scene in an independent engine: LAMMPS (GRANULAR package).

A witness for this repository's engine (docs/cross-check.md): the same packing, contact law, body forces
and unjamming rule, integrated by LAMMPS instead of grains.dem. Runs in its own environment
(benchmarks/lammps-requirements.txt); it imports nothing of grains, and reads the config and the packing
with PyYAML and xarray. Reduced units throughout (LAMMPS `units lj` with d = m = g = 1): lengths in d,
masses in m (density 6/pi, so a grain of diameter D has mass D^3), time in sqrt(d/g), forces in m g.

The model, term by term (docs/engine.md):

- normal: `pair_style granular`, `hooke k_n e` with `damping coeff_restitution`: F_n = k_n delta - eta_n v_n,
  eta_n = 2 beta sqrt(m_eff k_n) per contact from its effective mass, beta = -ln e / sqrt(pi^2 + ln^2 e)
  (the continuous damping ratio; the engine applies the discrete beta_d(Omega) instead, within 0.05 % of
  e on the mean at dt = 2e-3: docs/engine.md), not clipped at zero (`limit_damping` off);
- tangential: `linear_history k_t damping_t mu`: Cundall spring with history, dashpot damping_t eta_n,
  spring + dashpot capped at mu |F_n|, spring reset to the capped force;
- walls: the same law on the six planes (`fix wall/gran`, m_eff = m_i), with the friction mu_wall on the
  four side walls and the top and mu_floor on the bottom wall (`dem.contact`; null: mu_wall, then mu);
- gravity -z (`fix gravity`); the focused force F (D/d)^k exp(-x^2/2s_x^2 - y^2/2s_y^2 - (z - z0)^2/2s_z^2)
  e_z on each grain's centre, F = P_DEM^2 m g, k = `dem.focus.size_exponent` (0: the same force whatever
  the grain), z0 = `dem.focus.z0` (`fix addforce` with an atom-style variable), origin at the centre of the
  bottom wall;
- velocity Verlet on translations and rotations, I = 2/5 m r^2 (`fix nve/sphere`).

Subcommands (each prints the machine and the LAMMPS version; asserts nothing):

    python benchmarks/lammps_threshold.py collisions --config config/config.yaml [--dt 2e-3]
    python benchmarks/lammps_threshold.py rest --config config/config.yaml --packing seed1.nc [--time 5]
    python benchmarks/lammps_threshold.py pulses --config config/config.yaml --packing seed1.nc \\
        --P-DEM 11 --pulses 8 [--dt 2e-3] [--save out.json]
    python benchmarks/lammps_threshold.py pool out1.json out2.json     # phi pooled over runs

Each of the first three takes --variant <choice>-<value>: one variant of the config's sensitivity study, its
patch set over the config (the packing is then the variant's, results/sensitivity/<variant>/packing/).

``collisions``: head-on collisions of two grains and of a grain on the floor, no gravity, over entry
phases: restitution and contact time against the closed forms. ``rest``: the packing with no force for
--time: largest displacement. ``pulses``: N pulses at P_DEM one after the other from the packing, each: force
on for T_on, off until at rest (pulses.rest: largest speed and kinetic energy per grain below their bounds
at `hold` successive frames, at least `min_off` after switch-off, at most `max_time`), then the grains
moved farther than `unjam.distance` between the rest states before and after (unjammed: more than
`unjam.count`).
"""

from __future__ import annotations

import argparse
import ctypes
import datetime
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

import host

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "src" / "grains" / "config.schema.yaml"


def _load_lammps():
    """The lammps module; the wheel's liblammps needs the MPI library of the `mpich` wheel, which lives in
    the environment's lib/ and is not on the loader's path: load it first."""
    for name in ("libmpi.so.12", "libmpi.so"):
        path = Path(sys.prefix) / "lib" / name
        if path.exists():
            ctypes.CDLL(str(path), mode=ctypes.RTLD_GLOBAL)
            break
    import lammps
    return lammps


# ------------------------------------------------------------------ config

def _defaults(node):
    """The defaults of a JSON-schema node: its `default`, with those of its properties merged under it."""
    props = node.get("properties")
    if props is None:
        return node.get("default")
    out = dict(node.get("default") or {})
    for key, sub in props.items():
        value = _defaults(sub)
        if isinstance(value, dict):
            out[key] = _merge(value, out.get(key) or {})
        elif value is not None or "default" in sub:
            out.setdefault(key, value)
    return out


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def load_config(paths) -> dict:
    """The config files layered in order (later keys win, mappings merged), over the schema's defaults."""
    cfg = _defaults(yaml.safe_load(SCHEMA.read_text()))
    for path in paths:
        cfg = _merge(cfg, yaml.safe_load(Path(path).read_text()) or {})
    return cfg


def with_variant(cfg: dict, variant: str | None) -> dict:
    """The config with the dotted keys of one sensitivity variant set (`sensitivity.choices.<choice>.values.
    <value>`, named `<choice>-<value>` as in results/sensitivity/); unchanged for None."""
    if variant is None:
        return cfg
    table = {f"{c}-{v}": patch for c, node in cfg.get("sensitivity", {}).get("choices", {}).items()
             for v, patch in node["values"].items()}
    if variant not in table:
        raise SystemExit(f"--variant {variant!r}: must be one of {', '.join(table) or '(the config has none)'}")
    out = json.loads(json.dumps(cfg))
    for key, value in table[variant].items():
        node, *path = out, *key.split(".")
        for part in path[:-1]:
            node = node.setdefault(part, {})
        node[path[-1]] = value
    return out


def model(cfg: dict, dt: float | None) -> dict:
    """The numbers LAMMPS needs, from the `dem` and `pulses` sections [reduced units]."""
    dem, p = cfg["dem"], cfg["pulses"]
    f = dem["focus"]
    return dict(**contact_law(dem["contact"]), L=(dem["box"]["L_x"], dem["box"]["L_y"], dem["box"]["L_z"]),
                sigma=(f["sigma_x"], f["sigma_y"], f["sigma_z"]), z0=float(f["z0"]), k=float(f["size_exponent"]),
                g=float(dem["numerics"]["gravity"]), dt=float(dt if dt is not None else dem["numerics"]["dt"]),
                skin=float(dem["numerics"]["skin"]),
                T_on=float(p["T_on"]), frame=float(p["frame"]), min_off=float(p["min_off"]),
                rest=dict(p["rest"]), unjam=dict(p["unjam"]))


def contact_law(c: dict) -> dict:
    """The contact law's numbers from a `dem.contact` section, its nulls resolved as the engine's
    ContactParams does: k_t null is 2/7 k_n, mu_wall null is mu (the side walls' and top's friction),
    mu_floor null is mu_wall [reduced units]."""
    mu_wall = float(c["mu"] if c.get("mu_wall") is None else c["mu_wall"])
    return dict(k_n=float(c["k_n"]), e=float(c["e"]), mu=float(c["mu"]),
                k_t=float(c["k_t"] if c.get("k_t") is not None else 2.0 / 7.0 * c["k_n"]),
                damping_t=float(c["damping_t"]), mu_wall=mu_wall,
                mu_floor=float(mu_wall if c.get("mu_floor") is None else c["mu_floor"]))


def continuous_beta(e: float) -> float:
    """beta = -ln e / sqrt(pi^2 + ln^2 e) [1], the damping ratio of LAMMPS' coeff_restitution for hooke."""
    return -math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2)


# ------------------------------------------------------------------ LAMMPS set-up

def machine() -> str:
    return host.machine({"numpy": np.__version__})


def granular_law(m: dict, mu: float | None = None) -> str:
    """The contact law as pair_style granular / fix wall/gran arguments, with the friction mu [1] (default
    the grains')."""
    return (f"hooke {m['k_n']!r} {m['e']!r} tangential linear_history {m['k_t']!r} {m['damping_t']!r} "
            f"{m['mu'] if mu is None else mu!r} damping coeff_restitution")


def _row(values) -> str:
    return " ".join(f"{float(c):.17g}" for c in values)


def start(lammps, m: dict, x, v, w, radius, gravity: bool = True):
    """A LAMMPS instance holding the grains (ids 1..n in the order given) in the walled box, with the
    contact law, walls, gravity and integrator; no focused force yet."""
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    Lx, Ly, Lz = m["L"]
    pad = 0.5   # the simulation box reaches beyond the wall planes, so no centre meets its edge
    n = len(radius)
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "grains.data"
        with open(data, "w") as fh:
            fh.write(f"grains\n\n{n} atoms\n1 atom types\n\n")
            fh.write(f"{-Lx / 2 - pad:.17g} {Lx / 2 + pad:.17g} xlo xhi\n{-Ly / 2 - pad:.17g} {Ly / 2 + pad:.17g} ylo yhi\n"
                     f"{-pad:.17g} {Lz + pad:.17g} zlo zhi\n\nAtoms # sphere\n\n")
            for i in range(n):
                fh.write(f"{i + 1} 1 {2 * radius[i]:.17g} {6 / math.pi:.17g} {_row(x[i])}\n")
            fh.write("\nVelocities\n\n")
            for i in range(n):
                fh.write(f"{i + 1} {_row(v[i])} {_row(w[i])}\n")
        for cmd in ("units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
                    "comm_modify vel yes", f"read_data {data}"):
            lmp.command(cmd)
    law, side, floor = granular_law(m), granular_law(m, m["mu_wall"]), granular_law(m, m["mu_floor"])
    for cmd in (f"pair_style granular", f"pair_coeff * * {law}",
                f"neighbor {m['skin']!r} bin", "neigh_modify delay 0 every 1 check yes",
                f"timestep {m['dt']!r}",
                f"fix walls_x all wall/gran granular {side} xplane {-Lx / 2!r} {Lx / 2!r}",
                f"fix walls_y all wall/gran granular {side} yplane {-Ly / 2!r} {Ly / 2!r}",
                f"fix floor all wall/gran granular {floor} zplane 0.0 NULL",
                f"fix top all wall/gran granular {side} zplane NULL {Lz!r}",
                "fix step all nve/sphere", "thermo_modify lost error", "thermo 0"):
        lmp.command(cmd)
    if gravity:
        lmp.command(f"fix weight all gravity {m['g']!r} vector 0 0 -1")
    sx, sy, sz = m["sigma"]
    size = f"*(2*radius)^{m['k']!r}" if m["k"] != 0 else ""
    lmp.command(f"variable f_focus atom v_F_amp{size}*exp(-0.5*((x/{sx!r})^2+(y/{sy!r})^2"
                f"+((z-{m['z0']!r})/{sz!r})^2))")
    lmp.command("variable F_amp equal 0.0")
    return lmp


def by_id(lmp, name: str) -> np.ndarray:
    """A per-atom array in the order of the atom ids (LAMMPS sorts its atoms in memory)."""
    ids = np.asarray(lmp.numpy.extract_atom("id")[: lmp.get_natoms()], np.int64)
    values = np.array(lmp.numpy.extract_atom(name)[: len(ids)])
    out = np.empty_like(values)
    out[ids - 1] = values
    return out


def motion(lmp) -> tuple[float, float]:
    """Largest translational speed [sqrt(g d)] and mean translational kinetic energy per grain [m g d]."""
    v, mass = by_id(lmp, "v"), by_id(lmp, "rmass")
    speed2 = np.einsum("ij,ij->i", v, v)
    return float(np.sqrt(speed2.max())), float(0.5 * np.sum(mass * speed2) / len(mass))


def read_packing(path):
    with xr.open_dataset(path) as ds:
        return (ds["x"].values.astype(float), ds["v"].values.astype(float), ds["w"].values.astype(float),
                ds["radius"].values.astype(float), ds.attrs.get("params"))


def check_params(m: dict, params_attr) -> list[str]:
    """Where the packing's recorded `dem` parameters differ from the config's (they should not)."""
    if not params_attr:
        return ["packing records no params"]
    pairs = contact_law(json.loads(params_attr)["dem"]["contact"])
    return [f"{k}: packing {pairs[k]!r}, config {m[k]!r}" for k in pairs if not math.isclose(pairs[k], m[k])]


# ------------------------------------------------------------------ collisions

def collision(lammps, m: dict, d_i: float, d_j: float | None, s: float, u: float = 1.0):
    """One head-on collision along z, no gravity, the spring and dashpot of the config. d_j = None: a
    grain of diameter d_i falls on the floor. The grains close at u [sqrt(g d)] and first overlap at a
    fraction s of a time step after a step. Returns (e, t_c, largest overlap)."""
    dt = m["dt"]
    z0 = 0.5 * m["L"][2]
    if d_j is None:    # grain onto the floor at z = 0: centre at r_i + gap, falling at u
        gap = (3.0 + (1.0 - s)) * u * dt       # first overlap (1 - s) of a step after step 3
        x = np.array([[0.0, 0.0, 0.5 * d_i + gap]])
        v = np.array([[0.0, 0.0, -u]])
        radius = np.array([0.5 * d_i])
    else:              # two grains closing at u, each at u/2
        gap = (3.0 + (1.0 - s)) * u * dt
        x = np.array([[0.0, 0.0, z0 - 0.5 * (0.5 * (d_i + d_j) + gap)],
                      [0.0, 0.0, z0 + 0.5 * (0.5 * (d_i + d_j) + gap)]])
        v = np.array([[0.0, 0.0, 0.5 * u], [0.0, 0.0, -0.5 * u]])
        radius = np.array([0.5 * d_i, 0.5 * d_j])
    lmp = start(lammps, m, x, v, np.zeros_like(x), radius, gravity=False)
    overlaps, speeds = [], []
    lmp.command("run 0")
    for _ in range(400):
        lmp.command("run 1 pre no post no")
        xs, vs = by_id(lmp, "x"), by_id(lmp, "v")
        if d_j is None:
            overlaps.append(radius[0] - xs[0, 2])
            speeds.append(vs[0, 2])
        else:
            overlaps.append(radius.sum() - (xs[1, 2] - xs[0, 2]))
            speeds.append(vs[0, 2] - vs[1, 2])
        if len(overlaps) > 5 and overlaps[-1] < 0.0 and max(overlaps) > 0.0:
            break
    lmp.close()
    o = np.array(overlaps)
    inside = np.flatnonzero(o > 0)
    a, b = inside[0], inside[-1]
    # contact time between the overlap's sign changes, each interpolated linearly between steps
    t_in = (a - 1 + (-o[a - 1]) / (o[a] - o[a - 1])) * dt
    t_out = (b + o[b] / (o[b] - o[b + 1])) * dt
    v_after = -speeds[-1] if d_j is not None else speeds[-1]
    return v_after / u, t_out - t_in, float(o.max())


def run_collisions(args, m):
    lammps = _load_lammps()
    beta = continuous_beta(m["e"])
    print(f"head-on collisions, no gravity, dt = {m['dt']:g}, k_n = {m['k_n']:g}, e = {m['e']:g}; "
          f"{args.phases} entry phases each")
    print("| contact | m_eff | omega_n dt | e: mean [min, max] | mean e / e - 1 | t_c mean | "
          "t_c continuous | mean t_c / t_c - 1 |")
    print("|---|---|---|---|---|---|---|---|")
    out = []
    for d_i, d_j in ((1.0, 1.0), (0.8, 0.8), (1.2, 0.8), (1.0, None), (0.8, None)):
        m_i = d_i**3
        m_eff = m_i if d_j is None else m_i * d_j**3 / (m_i + d_j**3)
        omega = math.sqrt(m["k_n"] / m_eff)
        t_c = math.pi / (omega * math.sqrt(1 - beta**2))
        rows = [collision(lammps, m, d_i, d_j, (k + 0.5) / args.phases) for k in range(args.phases)]
        e = np.array([r[0] for r in rows])
        tc = np.array([r[1] for r in rows])
        name = f"{d_i:g}-{'wall' if d_j is None else f'{d_j:g}'}"
        print(f"| {name} | {m_eff:.4g} | {omega * m['dt']:.3f} | {e.mean():.5f} [{e.min():.5f}, {e.max():.5f}] | "
              f"{e.mean() / m['e'] - 1:+.2e} | {tc.mean():.5f} | {t_c:.5f} | {tc.mean() / t_c - 1:+.4f} |")
        out.append(dict(contact=name, m_eff=m_eff, omega_dt=omega * m["dt"], e=e.tolist(), t_c=tc.tolist(),
                        t_c_continuous=t_c))
    return dict(collisions=out, rolling=rolling(lammps, m))


def rolling(lammps, m: dict, u: float = 1.0, d: float = 1.0) -> dict:
    """A grain set sliding along x at u [sqrt(g d)] on the floor under gravity, no spin: it slides with
    deceleration mu_floor g until it rolls, at 5/7 u, at t = 2 u / (7 mu_floor g) (a solid sphere, the Coulomb
    limit of the floor; mu_floor = 0 never rolls, so it is refused). It starts 0.5 d from the -x wall and
    covers 22 u^2 / (49 mu_floor g) by t = 2 t_roll, so u is lowered where the box is too short for that."""
    if m["mu_floor"] <= 0:
        raise SystemExit(f"dem.contact.mu_floor = {m['mu_floor']!r}: the rolling check needs a floor with "
                         "friction, > 0")
    r, L_x = 0.5 * d, m["L"][0]
    u = min(u, math.sqrt(49 * m["mu_floor"] * m["g"] * (L_x - 2 * r - 1.0) / 22))
    x = np.array([[-L_x / 2 + r + 0.5, 0.0, r - d**3 * m["g"] / m["k_n"]]])       # resting on its static overlap
    lmp = start(lammps, m, x, np.array([[u, 0.0, 0.0]]), np.zeros((1, 3)), np.array([r]))
    lmp.command("run 0")
    t_roll_closed = 2 * u / (7 * m["mu_floor"] * m["g"])
    t, t_roll, chunk = 0.0, None, 5
    while t < 2 * t_roll_closed:
        lmp.command(f"run {chunk} pre no post no")
        t += chunk * m["dt"]
        v, w = by_id(lmp, "v")[0], by_id(lmp, "omega")[0]
        slip = v[0] - w[1] * r
        if t_roll is None and abs(slip) < 1e-3 * u:
            t_roll = t
    lmp.close()
    print(f"sliding grain (d = {d:g}) on the floor (mu_floor {m['mu_floor']:g}), u = {u:.5g}: rolls at v = "
          f"{v[0] / u:.5f} u (closed form 5/7 = {5 / 7:.5f}), from t = {t_roll:.3f} (closed form "
          f"{t_roll_closed:.4f}, slip below 1e-3 u, sampled every {chunk * m['dt']:g}); spin {w[1] * r / u:.5f} u")
    return dict(u=u, v_final=float(v[0] / u), spin_final=float(w[1] * r / u), t_roll=t_roll,
                t_roll_closed=t_roll_closed)


# ------------------------------------------------------------------ packing at rest

def started(args, m):
    """LAMMPS set up on the packing of ``args.packing`` (the parameters it differs in printed), run 0:
    (lmp, x, v, w, radius)."""
    lammps = _load_lammps()
    x, v, w, radius, params = read_packing(args.packing)
    for line in check_params(m, params):
        print("param differs:", line)
    lmp = start(lammps, m, x, v, w, radius)
    lmp.command("run 0")
    return lmp, x, v, w, radius


def run_rest(args, m):
    lmp, x, v, w, radius = started(args, m)
    steps = int(round(args.time / m["dt"]))
    chunk = max(1, int(round(0.5 / m["dt"])))
    cpu0 = time.process_time()
    print(f"packing {args.packing} ({len(radius)} grains) with no focused force, dt = {m['dt']:g}, "
          f"for {args.time:g} sqrt(d/g); the tangential springs start at zero (not carried over)")
    print("| t | largest displacement [d] | 99.9th percentile | grains moved > 0.01 d | largest speed | KE per grain |")
    print("|---|---|---|---|---|---|")
    done = 0
    while done < steps:
        n = min(chunk, steps - done)
        lmp.command(f"run {n} pre no post no")
        done += n
        disp = np.linalg.norm(by_id(lmp, "x") - x, axis=1)
        speed, ke = motion(lmp)
        print(f"| {done * m['dt']:.2f} | {disp.max():.3e} | {np.quantile(disp, 0.999):.3e} | "
              f"{int(np.sum(disp > 0.01))} | {speed:.3e} | {ke:.3e} |")
    cpu = time.process_time() - cpu0
    print(f"CPU {cpu:.1f} s, {len(radius) * steps / cpu:.3g} grain-steps/s")
    lmp.close()
    return dict(max_displacement=float(disp.max()), cpu_s=cpu, grain_steps_per_s=len(radius) * steps / cpu)


# ------------------------------------------------------------------ pulses

def wilson(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def pulse(lmp, m: dict, P_DEM: float) -> dict:
    """One pulse from the rest state LAMMPS holds; leaves it at rest (or at max_time) with the force off."""
    dt, rest = m["dt"], m["rest"]
    n_frame = int(round(m["frame"] / dt))
    n_on = int(round(m["T_on"] / m["frame"])) * n_frame
    x_rest = by_id(lmp, "x")
    cpu0, wall0 = time.process_time(), time.perf_counter()
    lmp.command(f"variable F_amp equal {float(P_DEM) ** 2!r}")
    lmp.command("fix focus all addforce 0.0 0.0 v_f_focus")
    lmp.command(f"run {n_on}")
    lmp.command("unfix focus")
    lmp.command("variable F_amp equal 0.0")
    lmp.command(f"run {n_frame}")             # the first frame off, with a set-up after the unfix
    frames, held, at_rest = 1, 0, False
    while True:
        speed, ke = motion(lmp)
        held = held + 1 if (speed < rest["max_speed"] and ke < rest["ke_per_grain"]) else 0
        if held >= rest["hold"] and frames * m["frame"] >= m["min_off"] - 1e-12:
            at_rest = True
            break
        if frames * m["frame"] > rest["max_time"]:
            break
        lmp.command(f"run {n_frame} pre no post no")
        frames += 1
    disp = np.linalg.norm(by_id(lmp, "x") - x_rest, axis=1)
    n_moved = int(np.sum(disp > m["unjam"]["distance"]))
    return dict(P_DEM=P_DEM, unjammed=int(n_moved > m["unjam"]["count"]), n_moved=n_moved,
                max_displacement=float(disp.max()), off_time=frames * m["frame"], at_rest=at_rest,
                cpu_s=time.process_time() - cpu0, wall_s=time.perf_counter() - wall0,
                steps=n_on + frames * n_frame)


def run_pulses(args, m):
    lmp, x, v, w, radius = started(args, m)
    print(f"packing {args.packing} ({len(radius)} grains), P_DEM = {args.P_DEM:g} (F = {args.P_DEM ** 2:g} m g), "
          f"T_on = {m['T_on']:g}, dt = {m['dt']:g}, {args.pulses} pulses one after the other")
    print("| pulse | unjammed | moved > d | largest displacement [d] | time to rest | steps | CPU s |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for k in range(args.pulses):
        row = pulse(lmp, m, args.P_DEM)
        rows.append(row)
        note = "" if row["at_rest"] else " (not at rest at max_time)"
        print(f"| {k + 1} | {row['unjammed']} | {row['n_moved']} | {row['max_displacement']:.3f} | "
              f"{row['off_time']:.2f}{note} | {row['steps']} | {row['cpu_s']:.1f} |", flush=True)
    lmp.close()
    k = sum(r["unjammed"] for r in rows)
    low, high = wilson(k, len(rows))
    print(f"phi = {k / len(rows):.3f} ({low:.2f}-{high:.2f}), {k}/{len(rows)}; "
          f"CPU {np.mean([r['cpu_s'] for r in rows]):.1f} s per pulse")
    return dict(packing=str(args.packing), P_DEM=args.P_DEM, rows=rows)


def run_pool(args):
    by_amp: dict[float, list] = {}
    for path in args.files:
        out = json.loads(Path(path).read_text())
        by_amp.setdefault(out["result"]["P_DEM"], []).append(out["result"])
    print("| P_DEM | phi (95 % Wilson) | unjammed / pulses | packings | CPU s per pulse |")
    print("|---|---|---|---|---|")
    for P, runs in sorted(by_amp.items()):
        rows = [r for run in runs for r in run["rows"]]
        k = sum(r["unjammed"] for r in rows)
        low, high = wilson(k, len(rows))
        names = ", ".join(sorted({Path(run["packing"]).stem for run in runs}))
        print(f"| {P:g} | {k / len(rows):.2f} ({low:.2f}-{high:.2f}) | {k}/{len(rows)} | {names} | "
              f"{np.mean([r['cpu_s'] for r in rows]):.1f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    for name in ("collisions", "rest", "pulses"):
        p = sub.add_parser(name)
        p.add_argument("--config", nargs="+", default=[str(ROOT / "config" / "config.yaml")])
        p.add_argument("--dt", type=float, default=None, help="time step [sqrt(d/g)]; default the config's")
        p.add_argument("--variant", default=None, help="a variant of the config's sensitivity study, e.g. "
                       "wall_friction-smooth: its patch over the config")
        p.add_argument("--save", type=Path, default=None, help="write the results as JSON")
        if name != "collisions":
            p.add_argument("--packing", type=Path, required=True)
    sub.choices["collisions"].add_argument("--phases", type=int, default=16)
    sub.choices["rest"].add_argument("--time", type=float, default=5.0, help="[sqrt(d/g)]")
    sub.choices["pulses"].add_argument("--P-DEM", dest="P_DEM", type=float, required=True)
    sub.choices["pulses"].add_argument("--pulses", type=int, default=8)
    pool = sub.add_parser("pool")
    pool.add_argument("files", nargs="+", type=Path)
    args = ap.parse_args()
    if args.what == "pool":
        run_pool(args)
        return
    m = model(with_variant(load_config(args.config), args.variant), args.dt)
    lammps = _load_lammps()
    probe = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    version = probe.version()
    granular = probe.has_package("GRANULAR")
    probe.close()
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    print(f"{started}; {machine()}; LAMMPS {version} (GRANULAR {'yes' if granular else 'NO'}), "
          f"lammps module {lammps.__version__}")
    print(f"model: {granular_law(m)}; walls mu {m['mu_wall']:g}, floor mu {m['mu_floor']:g}; gravity "
          f"{m['g']:g}; focus sigma {m['sigma']}, z0 {m['z0']:g}, size exponent {m['k']:g}; dt {m['dt']:g}; "
          f"skin {m['skin']:g}")
    result = {"collisions": run_collisions, "rest": run_rest, "pulses": run_pulses}[args.what](args, m)
    if args.save is not None:
        args.save.write_text(json.dumps(dict(started=started, machine=machine(), lammps=version, model=m,
                                             argv=sys.argv[1:], result=result), indent=1))


if __name__ == "__main__":
    main()
