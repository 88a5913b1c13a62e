"""The full state of a DEM run, and its round trip through an xarray Dataset (restart files).

A state holds everything a continued run needs to be bit-identical to one that never stopped:
positions, velocities, spins, the forces and torques of the last evaluation (velocity Verlet
starts each step with them), radii, time, and the tangential springs of every grain-grain and
grain-wall contact. The contact forces of the last evaluation come along for analyses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from grains import units
from grains.dem.walls import N_WALLS, NAMES as WALL_NAMES
from grains.errors import ConfigError
from grains.io import plain, reduced


@dataclass
class GrainState:
    x: np.ndarray              # positions (n, 3) [d]
    v: np.ndarray              # velocities (n, 3) [sqrt(g d)]
    w: np.ndarray              # angular velocities (n, 3) [sqrt(g/d)]
    f: np.ndarray              # force of the last evaluation (n, 3) [m g]
    torque: np.ndarray         # torque of the last evaluation (n, 3) [m g d]
    radius: np.ndarray         # (n,) [d]
    t: float                   # [sqrt(d/g)]
    step: int
    contact_i: np.ndarray      # (c,) first grain of each grain-grain contact (i < j)
    contact_j: np.ndarray      # (c,)
    contact_xi: np.ndarray     # (c, 3) tangential spring [d]
    contact_force: np.ndarray  # (c, 3) force on i by j [m g]
    wall_xi: np.ndarray        # (n, 6, 3) grain-wall tangential springs [d]
    wall_force: np.ndarray     # (n, 6, 3) force of each wall on each grain [m g]

    @property
    def n(self) -> int:
        return self.x.shape[0]

    @classmethod
    def at_rest(cls, x, radius, t: float = 0.0) -> "GrainState":
        """Grains at positions x [d] with radii [d], no motion, no contact history."""
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        n = x.shape[0]
        zeros = np.zeros((n, 3))
        return cls(x=x.copy(), v=zeros.copy(), w=zeros.copy(), f=zeros.copy(), torque=zeros.copy(),
                   radius=np.asarray(radius, dtype=np.float64).reshape(n).copy(), t=float(t), step=0,
                   contact_i=np.zeros(0, np.int64), contact_j=np.zeros(0, np.int64),
                   contact_xi=np.zeros((0, 3)), contact_force=np.zeros((0, 3)),
                   wall_xi=np.zeros((n, N_WALLS, 3)), wall_force=np.zeros((n, N_WALLS, 3)))

    def check_inside(self, box) -> None:
        """Refuse a state with no grain, a non-positive radius, or a centre outside the box."""
        if self.n == 0:
            raise ConfigError("state: 0 grains; a run needs at least one grain")
        if np.any(~(self.radius > 0)):
            g = int(np.flatnonzero(~(self.radius > 0))[0])
            raise ConfigError(f"state: grain {g} has radius {self.radius[g]!r}; radii must be > 0")
        lower, upper = np.array(box.lower), np.array(box.upper)
        outside = np.any((self.x < lower) | (self.x > upper) | ~np.isfinite(self.x), axis=1)
        if np.any(outside):
            g = int(np.flatnonzero(outside)[0])
            raise ConfigError(f"state: grain {g} at {self.x[g].tolist()} is outside the box "
                              f"{list(box.lower)}-{list(box.upper)}")

    def renumbered(self, order) -> "GrainState":
        """The same packing with grain order[k] renamed k. A contact whose first grain would come
        second is turned round: its spring and its force on the first grain change sign."""
        order = np.asarray(order, np.int64)
        if order.shape != (self.n,) or not np.array_equal(np.sort(order), np.arange(self.n)):
            raise ConfigError(f"renumbering: order of shape {order.shape} is not a permutation of the "
                              f"{self.n} grain indices 0..{self.n - 1}")
        new = np.empty_like(order)
        new[order] = np.arange(len(order))
        ci, cj = new[self.contact_i], new[self.contact_j]
        turn = np.where(ci > cj, -1.0, 1.0)[:, None]
        return GrainState(
            x=self.x[order], v=self.v[order], w=self.w[order], f=self.f[order], torque=self.torque[order],
            radius=self.radius[order], t=self.t, step=self.step,
            contact_i=np.minimum(ci, cj), contact_j=np.maximum(ci, cj),
            contact_xi=turn * self.contact_xi, contact_force=turn * self.contact_force,
            wall_xi=self.wall_xi[order], wall_force=self.wall_force[order])

    # ------------------------------------------------------------ Dataset round trip
    def to_dataset(self) -> xr.Dataset:
        vec = ("grain", "component")
        return xr.Dataset(
            data_vars={
                "x": (vec, self.x, reduced("grain centre position", units.LENGTH)),
                "v": (vec, self.v, reduced("grain velocity", units.VELOCITY)),
                "w": (vec, self.w, reduced("grain angular velocity", units.SPIN)),
                "f": (vec, self.f, reduced("total force on the grain at the last evaluation", units.FORCE)),
                "torque": (vec, self.torque, reduced("total torque on the grain at the last evaluation",
                                                     units.TORQUE)),
                "radius": ("grain", self.radius, reduced("grain radius", units.LENGTH)),
                "contact_i": ("contact", np.asarray(self.contact_i, np.int64),
                              plain("index of the first grain of the contact (i < j)")),
                "contact_j": ("contact", np.asarray(self.contact_j, np.int64),
                              plain("index of the second grain of the contact")),
                "contact_xi": (("contact", "component"), self.contact_xi,
                               reduced("tangential spring of the grain-grain contact", units.LENGTH)),
                "contact_force": (("contact", "component"), self.contact_force,
                                  reduced("force on grain i exerted by grain j", units.FORCE)),
                "wall_xi": (("grain", "wall", "component"), self.wall_xi,
                            reduced("tangential spring of the grain-wall contact", units.LENGTH)),
                "wall_force": (("grain", "wall", "component"), self.wall_force,
                               reduced("force of the wall on the grain", units.FORCE)),
                "t": ((), self.t, reduced("simulated time", units.TIME)),
                "step": ((), np.int64(self.step), plain("time steps since the start of the run")),
            },
            coords={
                "grain": ("grain", np.arange(self.n), plain("grain index")),
                "component": ("component", np.array(["x", "y", "z"]), plain("Cartesian component")),
                "wall": ("wall", np.array(WALL_NAMES), plain("wall of the box")),
            },
        )

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> "GrainState":
        for name in ("x", "v", "w", "f", "torque", "radius", "contact_i", "contact_j", "contact_xi",
                     "wall_xi", "t", "step"):
            if name not in ds:
                raise ConfigError(f"state dataset: variable {name!r} is missing; not a saved DEM state")
        n = ds.sizes["grain"]
        force = ds["contact_force"].values if "contact_force" in ds else np.zeros((ds.sizes["contact"], 3))
        wall_force = ds["wall_force"].values if "wall_force" in ds else np.zeros((n, N_WALLS, 3))
        return cls(
            x=ds["x"].values.astype(np.float64), v=ds["v"].values.astype(np.float64),
            w=ds["w"].values.astype(np.float64), f=ds["f"].values.astype(np.float64),
            torque=ds["torque"].values.astype(np.float64), radius=ds["radius"].values.astype(np.float64),
            t=float(ds["t"].values), step=int(ds["step"].values),
            contact_i=ds["contact_i"].values.astype(np.int64), contact_j=ds["contact_j"].values.astype(np.int64),
            contact_xi=ds["contact_xi"].values.astype(np.float64).reshape(-1, 3),
            contact_force=np.asarray(force, np.float64).reshape(-1, 3),
            wall_xi=ds["wall_xi"].values.astype(np.float64), wall_force=np.asarray(wall_force, np.float64),
        )
