"""Float64 transcendentals pinned to the C library's scalar results, whatever SIMD paths numpy dispatches.

numpy's float64 ``exp``, ``log``, ``power``, ``tan`` and ``arctan2`` take SVML paths on CPUs with AVX-512
(numpy's X86_V4 dispatch) that round the last bit of a few per cent of their values differently from its
X86_V3 and X86_V2 paths, which call the C library. One ulp in a grain's mass or in the damping table is
enough for a rainfall or a pulse to take another trajectory. Everything on the way into a run (masses,
volumes, the damping table, the rain's batch size, the scan design) computes its transcendentals here
instead: Python's :mod:`math`, element by element, which calls the C library's scalar functions, so they
return what numpy's X86_V3 and X86_V2 paths return, on any x86-64 CPU. Plain Python, no compiled kernel:
the config check reads them (grains.dem.restitution). About 0.2 us a value; the largest user, a run's
damping table, takes under a second.

Products, quotients, ``sqrt``, ``square`` (``x**2``), ``floor``, ``ceil`` and numpy's sums are exact
or dispatch-independent in numpy and need no pinning. ``cube`` is the C library's ``pow(x, 3)``, not
``x * x * x``: the two differ in the last bit for a quarter of the values, and the first is what made
the committed records. ``tests/test_pinned.py`` checks every function against :mod:`math` value for value,
and that no module on the way into a run calls numpy's own.
"""

import math

import numpy as np


def _elementwise(function, twin, nin: int):
    """numpy-broadcasting float64 version of a scalar function of :mod:`math` (a 0-d input gives a numpy
    scalar). Where :mod:`math` raises (an overflow, a value outside the domain), the value is numpy's
    ``twin``'s: inf, -inf or NaN, the same on every machine."""
    def scalar(*x):
        try:
            return function(*x)
        except (OverflowError, ValueError):
            with np.errstate(all="ignore"):
                return float(twin(*x))

    ufunc = np.frompyfunc(scalar, nin, 1)

    def pinned(*args):
        return np.asarray(ufunc(*(np.asarray(a, float) for a in args)), float)[()]

    pinned.__name__ = function.__name__
    pinned.__doc__ = f"{function.__name__} of :mod:`math` (the C library's), element by element [float64]."
    return pinned


exp = _elementwise(math.exp, np.exp, 1)
log = _elementwise(math.log, np.log, 1)
cos = _elementwise(math.cos, np.cos, 1)
sin = _elementwise(math.sin, np.sin, 1)
tan = _elementwise(math.tan, np.tan, 1)
arctan2 = _elementwise(math.atan2, np.arctan2, 2)
power = _elementwise(math.pow, np.power, 2)


def cube(x):
    """x^3, the C library's ``pow(x, 3)`` (what numpy's ``x**3`` gives without AVX-512)."""
    return power(x, 3.0)
