"""Frozen parameters of a DEM run, checked once, with derived quantities computed by functions.

All values are in the paper's reduced units (Sec. II.D): lengths in d, masses in m, time in
sqrt(d/g), forces in m g. The allowed ranges are checked here, next to the physics, and every
refusal names the field, the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from grains.dem.restitution import contact_masses, continuous_damping_ratio, discrete_damping_ratio
from grains.errors import ConfigError
from grains.pinned import cube


def _require(ok: bool, name: str, value, allowed: str) -> None:
    if not ok:
        raise ConfigError(f"{name} = {value!r}: must be {allowed}")


def _number(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"{name} = {value!r}: must be a finite number")
    return float(value)


@dataclass(frozen=True)
class ContactParams:
    """The contact law of Sec. II.D, shared by grain-grain and grain-wall contacts.

    k_n [m g / d] normal stiffness; e [1] restitution, in (0, 1]; mu [1] Coulomb friction;
    k_t [m g / d] tangential stiffness, 2/7 k_n when None (equal normal and tangential
    oscillation frequencies of a solid sphere); damping_t [1] tangential dashpot as a fraction
    of the normal one of the same contact (LAMMPS gran/hooke/history uses 1/2); mu_wall [1]
    Coulomb friction of the grain-wall contacts, mu when None (the cell's walls need not be of
    the grains' material); mu_floor [1] that of the floor (the bottom wall) alone, mu_wall when
    None (the experiments' floor is the membrane the ultrasound crosses, their side walls the cell's).
    """

    k_n: float = 1.0e4
    e: float = 0.86
    mu: float = 0.1
    k_t: float | None = None
    damping_t: float = 0.5
    mu_wall: float | None = None
    mu_floor: float | None = None

    def __post_init__(self):
        _require(_number("dem.contact.k_n", self.k_n) > 0, "dem.contact.k_n", self.k_n, "> 0")
        _require(0 < _number("dem.contact.e", self.e) <= 1, "dem.contact.e", self.e, "in (0, 1]")
        _require(_number("dem.contact.mu", self.mu) >= 0, "dem.contact.mu", self.mu, ">= 0")
        if self.k_t is not None:
            _require(_number("dem.contact.k_t", self.k_t) > 0, "dem.contact.k_t", self.k_t, "> 0 (or null)")
        _require(_number("dem.contact.damping_t", self.damping_t) >= 0, "dem.contact.damping_t",
                 self.damping_t, ">= 0")
        if self.mu_wall is not None:
            _require(_number("dem.contact.mu_wall", self.mu_wall) >= 0, "dem.contact.mu_wall", self.mu_wall,
                     ">= 0 (or null)")
        if self.mu_floor is not None:
            _require(_number("dem.contact.mu_floor", self.mu_floor) >= 0, "dem.contact.mu_floor",
                     self.mu_floor, ">= 0 (or null)")

    @property
    def k_tangential(self) -> float:
        """k_t [m g / d]: the configured value, or 2/7 k_n."""
        return self.k_n * 2.0 / 7.0 if self.k_t is None else float(self.k_t)

    @property
    def wall_friction(self) -> float:
        """Coulomb friction of the grain-wall contacts [1]: mu_wall, or mu."""
        return float(self.mu if self.mu_wall is None else self.mu_wall)

    @property
    def floor_friction(self) -> float:
        """Coulomb friction of the grain-floor contacts [1]: mu_floor, or the walls' friction."""
        return self.wall_friction if self.mu_floor is None else float(self.mu_floor)

    def normal_damping(self, m_eff: float) -> float:
        """eta_n = 2 beta sqrt(m_eff k_n) with which the damped spring, integrated exactly, rebounds
        with e from a contact of effective mass m_eff [m sqrt(g/d)]; m_eff [m]. The engine applies the
        damping of its time step instead (grains.dem.restitution), of which this is the dt -> 0 limit."""
        return 2.0 * continuous_damping_ratio(self.e) * math.sqrt(m_eff * self.k_n)

    def collision_time(self, m_eff: float) -> float:
        """Duration of a binary collision of the damped linear spring, pi / sqrt(k/m - (eta/2m)^2)
        [sqrt(d/g)], the continuous law's; m_eff [m]."""
        eta = self.normal_damping(m_eff)
        return math.pi / math.sqrt(self.k_n / m_eff - (eta / (2.0 * m_eff)) ** 2)


@dataclass(frozen=True)
class GrainParams:
    """Number of grains and their Gaussian diameter distribution (mean 1 d), truncated to
    [d_min, d_max]. A grain of diameter D has mass D^3 [m]."""

    n: int = 7500
    d_sd: float = 0.11
    d_min: float = 0.8
    d_max: float = 1.2

    def __post_init__(self):
        _require(isinstance(self.n, int) and not isinstance(self.n, bool) and self.n >= 1,
                 "dem.grains.n", self.n, "an integer >= 1")
        _require(_number("dem.grains.d_sd", self.d_sd) >= 0, "dem.grains.d_sd", self.d_sd, ">= 0")
        _require(0 < _number("dem.grains.d_min", self.d_min) <= 1, "dem.grains.d_min", self.d_min, "in (0, 1]")
        _require(_number("dem.grains.d_max", self.d_max) >= 1, "dem.grains.d_max", self.d_max, ">= 1")
        if self.d_sd > 0:   # rejection sampling needs a window of non-zero width
            _require(self.d_min < self.d_max, "dem.grains.d_min", self.d_min,
                     f"< dem.grains.d_max = {self.d_max!r} when d_sd > 0")


@dataclass(frozen=True)
class BoxParams:
    """The cell: x in [-L_x/2, L_x/2], y in [-L_y/2, L_y/2], z in [0, L_z]; origin at the centre of
    the bottom wall [d]."""

    L_x: float = 10.0
    L_y: float = 20.0
    L_z: float = 50.0

    def __post_init__(self):
        for name in ("L_x", "L_y", "L_z"):
            value = getattr(self, name)
            _require(_number(f"dem.box.{name}", value) > 0, f"dem.box.{name}", value, "> 0")

    @property
    def lower(self) -> tuple[float, float, float]:
        return (-0.5 * self.L_x, -0.5 * self.L_y, 0.0)

    @property
    def upper(self) -> tuple[float, float, float]:
        return (0.5 * self.L_x, 0.5 * self.L_y, self.L_z)

    @property
    def volume(self) -> float:
        return self.L_x * self.L_y * self.L_z


@dataclass(frozen=True)
class FocusedForce:
    """The localized force of Sec. II.D on the centre of each grain of diameter D,
    f = F (D/d)^k exp(-x^2/2s_x^2 - y^2/2s_y^2 - (z - z0)^2/2s_z^2) e_z, origin at the centre of the
    bottom wall. F [m g]; sigma [d]; z0 [d] height of the focus (the paper's: 0); size_exponent k
    [1], in [0, 3]: 0 the same force on every grain (the paper's), 2 a force on the cross-section
    (Sec. II.C's Pi_rad pi r^2), 3 one on the volume; a grain of the mean diameter gets F at the
    focus whatever k. P_DEM = sqrt(F)."""

    sigma_x: float = 1.0
    sigma_y: float = 1.0
    sigma_z: float = 2.5
    z0: float = 0.0
    size_exponent: float = 0.0

    def __post_init__(self):
        for name in ("sigma_x", "sigma_y", "sigma_z"):
            value = getattr(self, name)
            _require(_number(f"dem.focus.{name}", value) > 0, f"dem.focus.{name}", value, "> 0")
        _require(_number("dem.focus.z0", self.z0) >= 0, "dem.focus.z0", self.z0,
                 ">= 0 (and below dem.box.L_z)")
        _require(0 <= _number("dem.focus.size_exponent", self.size_exponent) <= 3, "dem.focus.size_exponent",
                 self.size_exponent, "in [0, 3] (2: a force on the cross-section, 3: on the volume)")


@dataclass(frozen=True)
class NumericsParams:
    """Time step and guards.

    dt [sqrt(d/g)]; skin [d] Verlet skin of the neighbour list; max_dt_fraction [1]: dt must
    not exceed this fraction of the shortest collision time; max_overlap [1]: a run stops when an
    overlap exceeds this fraction of the smaller radius of the contact; gravity [g] along -z.
    """

    dt: float = 5.0e-4
    skin: float = 0.2
    max_dt_fraction: float = 0.05
    max_overlap: float = 0.25
    gravity: float = 1.0

    def __post_init__(self):
        _require(_number("dem.numerics.dt", self.dt) > 0, "dem.numerics.dt", self.dt, "> 0")
        _require(_number("dem.numerics.skin", self.skin) > 0, "dem.numerics.skin", self.skin, "> 0")
        _require(0 < _number("dem.numerics.max_dt_fraction", self.max_dt_fraction) <= 0.3,
                 "dem.numerics.max_dt_fraction", self.max_dt_fraction,
                 "in (0, 0.3] (0.3 t_c < 1/omega_0, half the stability limit of an undamped spring)")
        _require(0 < _number("dem.numerics.max_overlap", self.max_overlap) < 1,
                 "dem.numerics.max_overlap", self.max_overlap, "in (0, 1)")
        _require(_number("dem.numerics.gravity", self.gravity) >= 0, "dem.numerics.gravity",
                 self.gravity, ">= 0")


@dataclass(frozen=True)
class RestCriterion:
    """When a packing is "at rest": the largest translational speed below max_speed [sqrt(g d)]
    and the mean translational kinetic energy per grain below ke_per_grain [m g d], checked every
    check_every [sqrt(d/g)], for hold consecutive checks; a run that is not at rest after
    max_time [sqrt(d/g)] stops with an error.

    Two kinds of rattler never stop in this contact model (no rolling or twisting resistance):
    a grain on a single contact spinning about its normal (so spins are left out), and a grain
    alone on a wall rolling without slipping (in the 7,500-grain packing, one grain rolled on the
    floor at 1.25e-3 sqrt(g d) for 60 sqrt(d/g) while the kinetic energy per grain was 1.6e-10).
    The default max_speed, 5e-3, lets such a grain move 0.05 d during a 10 sqrt(d/g) rest, far
    below the displacement d of the unjamming rule.

    max_force [m g], if set, also requires every grain's net force to be below it: static
    equilibrium itself, which a rolling rattler satisfies. Since the wall forces balance the
    weight up to sum_i f_i, it bounds that residual by n max_force.
    """

    max_speed: float = 5.0e-3
    ke_per_grain: float = 1.0e-8
    check_every: float = 0.25
    hold: int = 2
    max_time: float = 200.0
    max_force: float | None = None

    def __post_init__(self):
        for name in ("max_speed", "ke_per_grain", "check_every", "max_time"):
            value = getattr(self, name)
            _require(_number(f"rest.{name}", value) > 0, f"rest.{name}", value, "> 0")
        _require(isinstance(self.hold, int) and self.hold >= 1, "rest.hold", self.hold, "an integer >= 1")
        if self.max_force is not None:
            _require(_number("rest.max_force", self.max_force) > 0, "rest.max_force", self.max_force,
                     "> 0 (or null)")


@dataclass(frozen=True)
class DEMParams:
    """Everything that defines the physics and numerics of a run."""

    contact: ContactParams = field(default_factory=ContactParams)
    grains: GrainParams = field(default_factory=GrainParams)
    box: BoxParams = field(default_factory=BoxParams)
    focus: FocusedForce = field(default_factory=FocusedForce)
    numerics: NumericsParams = field(default_factory=NumericsParams)

    def __post_init__(self):
        check_box_holds_grains(self.box, self.grains)
        _require(self.focus.z0 < self.box.L_z, "dem.focus.z0", self.focus.z0,
                 f"below the top wall, dem.box.L_z = {self.box.L_z:g}")
        check_time_step(self.numerics, self.contact, self.grains)

    @classmethod
    def from_dict(cls, d: dict) -> "DEMParams":
        """Build from a nested dict (a config section); unknown keys are refused."""
        parts = {"contact": ContactParams, "grains": GrainParams, "box": BoxParams,
                 "focus": FocusedForce, "numerics": NumericsParams}
        unknown = set(d) - set(parts)
        if unknown:
            raise ConfigError(f"dem: unknown keys {sorted(unknown)}; allowed: {sorted(parts)}")
        return cls(**{key: _built(kind, f"dem.{key}", d.get(key, {})) for key, kind in parts.items()})

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def _built(kind, name: str, d: dict):
    """kind(**d) from the config section called name; keys that are not fields of kind are refused."""
    names = {f.name for f in dataclasses.fields(kind)}
    bad = set(d) - names
    if bad:
        raise ConfigError(f"{name}: unknown keys {sorted(bad)}; allowed: {sorted(names)}")
    return kind(**d)


def check_box_holds_grains(box: BoxParams, grains: GrainParams) -> None:
    """The box must fit the largest grain along each axis and hold the grains' volume at a random
    close packing fraction of 0.64."""
    for name in ("L_x", "L_y", "L_z"):
        value = getattr(box, name)
        if value <= grains.d_max:
            raise ConfigError(f"dem.box.{name} = {value:g}: must exceed the largest diameter "
                              f"dem.grains.d_max = {grains.d_max:g}")
    grain_volume = grains.n * math.pi / 6.0 * (1.0 + 3.0 * grains.d_sd**2)  # <D^3> ~ 1 + 3 sd^2
    if grain_volume > 0.64 * box.volume:
        raise ConfigError(f"dem.grains.n = {grains.n}: {grain_volume:.4g} d^3 of grains cannot fit in "
                          f"the {box.L_x:g} x {box.L_y:g} x {box.L_z:g} box (at most 0.64 x "
                          f"{box.volume:.4g} d^3)")


def shortest_collision(contact: ContactParams, grains: GrainParams) -> tuple[float, str]:
    """Shortest collision time among the contacts the size range allows [sqrt(d/g)], and which:
    two grains of diameter d_min (m_eff = d_min^3 / 2) collide faster than one such grain and a wall."""
    m_light, _ = contact_masses(grains.d_min, grains.d_max)
    return contact.collision_time(m_light), f"two grains of diameter d_min = {grains.d_min:g}"


def verlet_stability_limit(omega: float, beta: float) -> float:
    """Largest stable time step of the engine's velocity Verlet on a linear spring with a dashpot
    [sqrt(d/g)]: 2 (sqrt(1 + beta^2) - beta) / omega, which is 2 / omega without damping.

    The dashpot reads the half-step velocity, so one step maps (x_n, dt v_(n-1/2)) by a matrix
    of trace 2 - w^2 - 2 beta w and determinant 1 - 2 beta w (w = omega dt); Jury's conditions
    give stability for w < 2 (sqrt(1 + beta^2) - beta). omega [sqrt(g/d)]; beta [1] damping ratio.
    """
    return 2.0 * (math.sqrt(1.0 + beta**2) - beta) / omega


def applied_damping_ratio(contact: ContactParams, m_eff: float, dt: float) -> float:
    """The damping ratio the engine applies to a contact of effective mass m_eff [m] at time step dt
    [sqrt(d/g)] (grains.dem.restitution.discrete_damping_ratio) [1]. ValueError where dt is so large
    that no oscillating step map rebounds with e."""
    return discrete_damping_ratio(contact.e, math.sqrt(contact.k_n / m_eff) * dt)


def stability_limit(contact: ContactParams, grains: GrainParams, dt: float) -> tuple[float, str]:
    """The stability limit of the stiffest, lightest contact, two grains of diameter d_min
    (m_eff = d_min^3 / 2; a wall contact has m_eff = m, twice as heavy) [sqrt(d/g)], with the damping
    the engine applies at time step dt [sqrt(d/g)], and which spring sets it.

    Normal spring: omega_n = sqrt(k_n / m_eff), damping ratio beta_d(e, omega_n dt)
    (:func:`applied_damping_ratio`). Tangential spring, stuck: the contact point has effective mass
    2/7 m_eff once the spins are counted, so omega_t = sqrt(7 k_t / (2 m_eff)) (= omega_n for
    k_t = 2/7 k_n) and the damping ratio is 7/2 damping_t beta_d omega_n / omega_t. The smaller of the
    two limits is returned.
    """
    m_eff, _ = contact_masses(grains.d_min, grains.d_max)
    beta = applied_damping_ratio(contact, m_eff, dt)
    omega_n = math.sqrt(contact.k_n / m_eff)
    omega_t = math.sqrt(3.5 * contact.k_tangential / m_eff)
    normal = verlet_stability_limit(omega_n, beta)
    tangential = verlet_stability_limit(omega_t, 3.5 * contact.damping_t * beta * omega_n / omega_t)
    spring = "normal" if normal <= tangential else "tangential"
    return min(normal, tangential), f"the {spring} spring of two grains of diameter d_min = {grains.d_min:g}"


def largest_dt_fraction(contact: ContactParams, grains: GrainParams) -> float:
    """The largest max_dt_fraction :func:`check_time_step` admits: f = 0.5 t_s(f t_c) / t_c, so that
    every admitted dt is within half the stability limit t_s of the stiffest, lightest contact, with
    the damping applied at that dt [1]. The applied damping changes t_s by a few percent at most, so
    the fixed point is reached in a few iterations; it is returned 1e-9 below, inside the check."""
    t_c, _ = shortest_collision(contact, grains)
    fraction = 1e-3                          # from near the continuous damping, the dt -> 0 limit
    for _ in range(50):
        t_s, _ = stability_limit(contact, grains, fraction * t_c)
        fraction, last = 0.5 * t_s / t_c, fraction
        if abs(fraction - last) < 1e-12 * fraction:
            break
    return fraction * (1.0 - 1e-9)


def check_time_step(numerics: NumericsParams, contact: ContactParams, grains: GrainParams) -> None:
    """Refuse a max_dt_fraction that would admit a dt beyond half the stability limit, then a
    dt > max_dt_fraction x the shortest collision time, naming the pair and both limits.

    The stability limit t_s is that of the damping the engine applies at the largest admitted dt,
    max_dt_fraction x t_c (:func:`stability_limit`). Every admitted dt is therefore at most half the
    stability limit of the stiffest, lightest contact; for e = 0.86 and k_t = 2/7 k_n that bound is
    0.29 t_c (0.32 t_c for e = 1, 0.04 t_c for e = 1e-3, whose collisions last long compared with
    1 / omega_n).
    """
    t_c, pair = shortest_collision(contact, grains)
    limit = numerics.max_dt_fraction * t_c
    try:
        t_s, spring = stability_limit(contact, grains, limit)
    except ValueError as error:
        raise ConfigError(f"dem.numerics.max_dt_fraction = {numerics.max_dt_fraction:g}: admits dt up to "
                          f"{limit:.4g}, where no damping rebounds with dem.contact.e = {contact.e:g} ({error}); "
                          f"must be <= {largest_dt_fraction(contact, grains):.4g}") from None
    law = f"k_n = {contact.k_n:g}, k_t = {contact.k_tangential:g}, e = {contact.e:g}, " \
          f"damping_t = {contact.damping_t:g}"
    if limit > 0.5 * t_s:
        raise ConfigError(f"dem.numerics.max_dt_fraction = {numerics.max_dt_fraction:g}: must be <= "
                          f"{largest_dt_fraction(contact, grains):.4g}, so that dt stays within half the stability limit "
                          f"{t_s:.4g} of {spring} (collision time {t_c:.4g}; {law})")
    if numerics.dt > limit:
        raise ConfigError(f"dem.numerics.dt = {numerics.dt:g}: must be <= {limit:.4g}, "
                          f"{numerics.max_dt_fraction:g} x the collision time {t_c:.4g} of {pair} "
                          f"(stability limit {t_s:.4g}, of {spring}; {law})")


# ------------------------------------------------------------------ preparation (grains.dem.packing)
@dataclass(frozen=True)
class RainParams:
    """layer [d]: thickness of the insertion layer below the top wall; fraction [1]: volume
    fraction of grains in a freshly inserted batch."""

    layer: float = 10.0
    fraction: float = 0.2

    def __post_init__(self):
        _require(_number("packing.rain.layer", self.layer) > 0, "packing.rain.layer", self.layer, "> 0")
        _require(0 < _number("packing.rain.fraction", self.fraction) <= 0.3, "packing.rain.fraction",
                 self.fraction, "in (0, 0.3] (random sequential addition jams near 0.38)")


@dataclass(frozen=True)
class FillParams:
    """fraction [1]: volume fraction of the dilute random fill, every grain placed at once, at rest,
    in a column of the box's section."""

    fraction: float = 0.1

    def __post_init__(self):
        _require(0 < _number("packing.fill.fraction", self.fraction) <= 0.3, "packing.fill.fraction",
                 self.fraction, "in (0, 0.3] (random sequential addition jams near 0.38)")


METHODS = ("rain", "fill")


@dataclass(frozen=True)
class PackingParams:
    """How a packing is prepared (grains.dem.packing): method "rain" (batches rained from the top,
    rain) or "fill" (a dilute random fill left to settle, fill); mu [1] the friction of every
    contact, grains and walls, while the packing is poured and settles (None: the run's)."""

    method: str = "rain"
    mu: float | None = None
    rain: RainParams = field(default_factory=RainParams)
    fill: FillParams = field(default_factory=FillParams)

    def __post_init__(self):
        _require(self.method in METHODS, "packing.method", self.method, f"one of {list(METHODS)}")
        if self.mu is not None:
            _require(_number("packing.mu", self.mu) >= 0, "packing.mu", self.mu, ">= 0 (or null)")

    @classmethod
    def from_dict(cls, packing: dict) -> "PackingParams":
        """From a config's packing section (its seeds and rest criterion are read elsewhere)."""
        given = {key: packing[key] for key in ("method", "mu") if key in packing}
        return cls(rain=rain_params_from_dict(packing.get("rain", {})),
                   fill=_built(FillParams, "packing.fill", packing.get("fill", {})), **given)


def with_friction(params: DEMParams, mu: float | None) -> DEMParams:
    """params with Coulomb friction mu [1] on every contact, grains, walls and floor; params itself for None."""
    if mu is None:
        return params
    return dataclasses.replace(params, contact=dataclasses.replace(params.contact, mu=mu, mu_wall=None,
                                                                   mu_floor=None))


def same_friction(a: ContactParams, b: ContactParams) -> bool:
    """Whether two contact laws have the same grain-grain, grain-wall and grain-floor friction."""
    return a.mu == b.mu and a.wall_friction == b.wall_friction and a.floor_friction == b.floor_friction


def draw_diameters(grains: GrainParams, rng: np.random.Generator) -> np.ndarray:
    """n diameters from N(1, d_sd^2) truncated to [d_min, d_max] by rejection  [d]."""
    if grains.d_sd == 0:
        return np.ones(grains.n)
    out = np.empty(0)
    while out.size < grains.n:
        draw = rng.normal(1.0, grains.d_sd, size=2 * (grains.n - out.size) + 16)
        out = np.concatenate([out, draw[(draw >= grains.d_min) & (draw <= grains.d_max)]])
    return out[: grains.n]


def check_rain_fits(params: DEMParams, rain: RainParams, diameters: np.ndarray) -> None:
    """The settled pile (at a packing fraction of 0.55, a loose bound) must stay below the layer."""
    box = params.box
    height = np.sum(np.pi / 6.0 * cube(diameters)) / (0.55 * box.L_x * box.L_y)
    layer_bottom = box.L_z - rain.layer
    if height > layer_bottom - 1.0:
        raise ConfigError(f"dem.box.L_z = {box.L_z:g}: {len(diameters)} grains pile up to about {height:.3g} d, "
                          f"which reaches the insertion layer (packing.rain.layer = {rain.layer:g} d below "
                          f"the top); make the box taller or the layer thinner")


def rain_params_from_dict(d: dict) -> RainParams:
    return _built(RainParams, "packing.rain", d)
