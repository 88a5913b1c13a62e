"""Reduced units of the paper (Sec. II.D) and the SI bridge used by the acoustics.

Lengths in the mean diameter d, masses in m = pi rho d^3 / 6, accelerations in g,
time in sqrt(d / g). Derived scales:

============  ==================  ==========================
quantity      scale               attribute ``reduced_units``
============  ==================  ==========================
length        d                   "d"
mass          m                   "m"
time          sqrt(d / g)         "sqrt(d/g)"
velocity      sqrt(g d)           "sqrt(g d)"
spin          sqrt(g / d)         "sqrt(g/d)"
force         m g                 "m g"
stiffness     m g / d             "m g d-1"
damping       m sqrt(g / d)       "m sqrt(g/d)"
energy        m g d               "m g d"
stress        m g / d^2           "m g d-2"
============  ==================  ==========================

A grain of diameter D (in d) has mass D^3 (in m): the density is fixed by m(d) = 1.
"""

import numpy as np

from grains.pinned import cube

LENGTH = "d"
MASS = "m"
TIME = "sqrt(d/g)"
VELOCITY = "sqrt(g d)"
SPIN = "sqrt(g/d)"
FORCE = "m g"
STIFFNESS = "m g d-1"
DAMPING = "m sqrt(g/d)"
ENERGY = "m g d"
STRESS = "m g d-2"
TORQUE = "m g d"
DIMENSIONLESS = "1"

G_SI = 9.81  # [m s-2] standard gravity used to convert to SI


def grain_mass(radius):
    """Mass of a sphere of radius r [d] at the reference density: m = (2 r)^3  [m] (the C library's pow,
    whatever SIMD numpy dispatches: grains.pinned)."""
    return cube(2.0 * np.asarray(radius, float))


def grain_volume(radius):
    """Volume of a sphere of radius r [d]: 4/3 pi r^3  [d^3]."""
    return 4.0 / 3.0 * np.pi * cube(np.asarray(radius, float))


def grain_inertia(radius):
    """Moment of inertia of a solid sphere, I = 2/5 m r^2  [m d^2]."""
    radius = np.asarray(radius)
    return 0.4 * grain_mass(radius) * radius**2


def grain_weight_si(d, rho):
    """Weight m g of a sphere of diameter d [m] and density rho [kg m-3]  [N]."""
    return np.pi * rho * cube(d) / 6.0 * G_SI


def in_grain_weights(force, d, rho_o):
    """A force [N] on a grain of diameter d [m] and density rho_o [kg m-3], in grain weights  [m g]."""
    return force / grain_weight_si(d, rho_o)
