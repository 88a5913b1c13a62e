"""The force-chain network of a packing at rest across the focal plane x = x0 (Fig. 6(a)).

A grain-grain contact is drawn when the segment joining the two centres meets the slab
|x - x0| <= half_width (half_width = 0: the segments that cross the plane). It is drawn as that
segment projected on the (y, z) plane, with its normal force

    f_n = f . n        [m g],   n the unit normal from j to i, f the force on i by j,

positive in compression, for a width proportional to f_n. Grains are drawn as their sections by the
plane: circles of radius sqrt(r^2 - (x - x0)^2) for the grains the plane cuts.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from grains import units
from grains.analysis.stress import contact_geometry
from grains.dem.state import GrainState
from grains.io import reduced


def normal_forces(state: GrainState) -> np.ndarray:
    """Normal force f_n = f . n of every grain-grain contact, (c,)  [m g], > 0 in compression."""
    n, _, _, _ = contact_geometry(state)
    return np.einsum("ca,ca->c", state.contact_force, n)


def chain_segments(state: GrainState, x0: float = 0.0, half_width: float = 0.5):
    """Contacts whose centre segment meets the slab |x - x0| <= half_width [d].

    Returns the (y, z) end points (k, 2, 2) [d] (grain i then grain j) and the normal forces (k,) [m g].
    """
    xi, xj = state.x[state.contact_i], state.x[state.contact_j]
    lo, hi = np.minimum(xi[:, 0], xj[:, 0]), np.maximum(xi[:, 0], xj[:, 0])
    keep = (lo <= x0 + half_width) & (hi >= x0 - half_width)
    ends = np.stack([xi[keep][:, 1:], xj[keep][:, 1:]], axis=1)
    return ends, normal_forces(state)[keep]


def plane_sections(state: GrainState, x0: float = 0.0):
    """Centres (y, z) (k, 2) [d] and radii (k,) [d] of the circles the plane x = x0 cuts from the grains."""
    gap = state.x[:, 0] - x0
    cut = np.abs(gap) < state.radius
    return state.x[cut][:, 1:], np.sqrt(state.radius[cut] ** 2 - gap[cut] ** 2)


def chains_dataset(state: GrainState, x0: float = 0.0, half_width: float = 0.5) -> xr.Dataset:
    """Segments, normal forces and grain sections of the focal plane, for Fig. 6(a)."""
    ends, f_n = chain_segments(state, x0, half_width)
    centres, radii = plane_sections(state, x0)
    length = units.LENGTH
    return xr.Dataset(
        data_vars={
            "y_i": ("contact", ends[:, 0, 0], reduced("y of the centre of grain i", length)),
            "z_i": ("contact", ends[:, 0, 1], reduced("z of the centre of grain i", length)),
            "y_j": ("contact", ends[:, 1, 0], reduced("y of the centre of grain j", length)),
            "z_j": ("contact", ends[:, 1, 1], reduced("z of the centre of grain j", length)),
            "f_n": ("contact", f_n, reduced("normal contact force", units.FORCE)),
            "y_g": ("section", centres[:, 0], reduced("y of the grain centre", length)),
            "z_g": ("section", centres[:, 1], reduced("z of the grain centre", length)),
            "r_g": ("section", radii, reduced("radius of the grain section by the plane", length)),
        },
        coords={
            "x0": ((), float(x0), reduced("position of the plane x = x0", length)),
            "half_width": ((), float(half_width), reduced("half thickness of the contact slab", length)),
        },
    )
