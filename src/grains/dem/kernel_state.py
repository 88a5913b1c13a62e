"""The kernel state: what the step kernels share, in five named bundles.

Each bundle is a named tuple, which numba types as a tuple of its fields: passing one costs what
passing its fields would, and a field is read as ``grains.x`` in compiled and Python code alike.
Arrays are updated in place by the kernels; the bundles themselves are never modified:

- ``Grains`` and ``Walls`` are built when a state is loaded (Simulation._load);
- ``Pairs`` is built with each neighbour list (Simulation._rebuild), whose arrays it replaces;
- ``Law`` and ``Body`` from the parameters at each call of Simulation.advance (the focused force
  amplitude F may be switched between calls).

A new contact parameter is a field of ``Law``, read where the law uses it. The bundles take part
in every compiled kernel, as the @njit modules do: grains._source.kernel_hash keys numba's cache by
the files that mention it, this one included.

The compiled body of a prange loop gets each bundle as its fields and rebuilds it; numba 0.68
then takes the rebuilt bundle's arrays for fresh ones and drops the loop's writes to them as dead
code (numba/numba#7135, unfixed). ``_shares_its_arrays`` below tells its alias analysis otherwise,
and two rules avoid the rest of that trouble:

- a parallel kernel reads the fields of a bundle inside its prange loop, not before it: a field
  taken before the loop reaches the body as a second pointer to an array the bundle also holds,
  which the compiler may take for another array (wrong results, or at least other roundings);
- code that a prange body runs takes arrays one per statement (``x = grains.x``), never several
  in one (``x, v, w, f = ...``): numba loses track of arrays unpacked from a tuple and drops the
  writes to them.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba.core import ir_utils

from grains.dem.params import DEMParams


class Grains(NamedTuple):
    """Per-grain arrays, n grains.

    x, v, w (n, 3): centres [d], velocities [sqrt(g d)], spins [sqrt(g/d)];
    f, tq (n, 3): force [m g] and torque [m g d] of the last force evaluation;
    r, m (n,): radii [d] and masses [m]; inv_m, inv_I (n,): 1/m [1/m] and 1/I [1/(m d^2)];
    status (n,) int8: the guard that flagged the grain (grains.dem.forces; 0: none).
    """

    x: np.ndarray
    v: np.ndarray
    w: np.ndarray
    f: np.ndarray
    tq: np.ndarray
    r: np.ndarray
    m: np.ndarray
    inv_m: np.ndarray
    inv_I: np.ndarray
    status: np.ndarray


class Pairs(NamedTuple):
    """The neighbour list (grains.dem.neighbours), P listed pairs (i, j > i), and the contact
    histories it carries.

    start (n+1,): grain i's pairs are start[i]..start[i+1]-1; first, partner (P,): i and j;
    reach (P,): r_i + r_j [d]; eta_pair (P,): normal dashpot [m sqrt(g/d)];
    xi (P, 3): tangential springs [d]; touch (P,) uint8: 1 while the surfaces overlap;
    pf (P, 3): force on i [m g]; pti, ptj (P, 3): torques on i and j [m g d], crossing pairs only;
    contact (P,): scratch, the touching pairs of a block;
    tstart (n+1,), tpair (P,): grain g's pairs as second member, tpair[tstart[g]..tstart[g+1]-1];
    split (threads+1,): the threads' ranges of grains; cross (n,): grain i's first pair crossing to
    a later range; crossing (B, 3): the blocks (g0, g1, m1) holding crossing pairs (grains.dem.forces);
    x_ref (n, 3): centres at the build [d]; half_skin2: (skin / 2)^2 [d^2], the list is valid while
    no grain is farther than skin / 2 from x_ref.
    """

    start: np.ndarray
    first: np.ndarray
    partner: np.ndarray
    reach: np.ndarray
    eta_pair: np.ndarray
    xi: np.ndarray
    touch: np.ndarray
    pf: np.ndarray
    pti: np.ndarray
    ptj: np.ndarray
    contact: np.ndarray
    tstart: np.ndarray
    tpair: np.ndarray
    split: np.ndarray
    cross: np.ndarray
    crossing: np.ndarray
    x_ref: np.ndarray
    half_skin2: float


class Walls(NamedTuple):
    """The six walls (grains.dem.walls) and each grain's contacts with them.

    wxi, wf (6 n, 3): spring [d] and force on the grain [m g] of grain i and wall k in row 6 i + k;
    wmask (n,) uint8: bit k set while grain i may hold a spring on wall k;
    eta_wall (n,): normal dashpot of a grain-wall contact [m sqrt(g/d)];
    lower, upper (3,): the box bounds [d].
    """

    wxi: np.ndarray
    wf: np.ndarray
    wmask: np.ndarray
    eta_wall: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


class Law(NamedTuple):
    """The contact law's constants (grains.dem.contacts) and the time step.

    dt [sqrt(d/g)]; k_n, k_t [m g / d] normal and tangential stiffness; damping_t [1] tangential
    dashpot as a fraction of the normal one; mu, mu_wall, mu_floor [1] Coulomb friction of the
    grain-grain, the grain-wall (side walls and top) and the grain-floor contacts; max_overlap [1] the overlap guard, as a fraction of the smaller radius.
    """

    dt: float
    k_n: float
    k_t: float
    damping_t: float
    mu: float
    mu_wall: float
    mu_floor: float
    max_overlap: float

    @classmethod
    def of(cls, params: DEMParams) -> Law:
        """The law of a run's parameters."""
        c, nm = params.contact, params.numerics
        return cls(dt=float(nm.dt), k_n=float(c.k_n), k_t=float(c.k_tangential), damping_t=float(c.damping_t),
                   mu=float(c.mu), mu_wall=c.wall_friction, mu_floor=c.floor_friction,
                   max_overlap=float(nm.max_overlap))


class Body(NamedTuple):
    """The body forces' constants (grains.dem.body_forces).

    gravity [g] along -z; F [m g] focused force amplitude (0: off); sx, sy, sz [d] its widths;
    z0 [d] the height of its focus; k [1] the exponent of its grain-size dependence (D/d)^k.
    """

    gravity: float
    F: float
    sx: float
    sy: float
    sz: float
    z0: float
    k: float

    @classmethod
    def of(cls, params: DEMParams, F: float) -> Body:
        """The body forces of a run's parameters, with the focused force amplitude F [m g]."""
        fc = params.focus
        return cls(gravity=float(params.numerics.gravity), F=float(F), sx=float(fc.sigma_x),
                   sy=float(fc.sigma_y), sz=float(fc.sigma_z), z0=float(fc.z0), k=float(fc.size_exponent))


def _shares_its_arrays(bundle, args, alias_map, arg_aliases):
    """numba alias analysis hook: a bundle built in compiled code (as a prange body rebuilds its
    bundle arguments) holds the arrays of the function's arguments, so writes to them are live."""
    arg_aliases.add(bundle)


for _bundle in (Grains, Pairs, Walls):
    ir_utils.alias_func_extensions[(_bundle.__name__, _bundle.__module__)] = _shares_its_arrays
