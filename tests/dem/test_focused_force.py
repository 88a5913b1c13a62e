"""The focused force of Sec. II.D on free grains: its peak at the focal height dem.focus.z0 and its
grain-size dependence (D/d)^k, dem.focus.size_exponent, read from the engine's own steps."""

import numpy as np
import pytest

from grains.dem.integrate import Simulation
from grains.dem.params import BoxParams, DEMParams, FocusedForce
from grains.dem.scenes import size_range
from grains.dem.state import GrainState

F = 5.0                      # amplitude [m g]
SIGMA_Z = 2.5                # the default focal depth [d]


def _free_grains(x, diameters, **focus) -> Simulation:
    """Grains of these diameters [d] at rest at x [d], apart from each other and from the walls of a
    20 d box, under gravity and the focused force F (focus: fields of FocusedForce)."""
    radii = 0.5 * np.asarray(diameters, float)
    params = DEMParams(grains=size_range(radii), box=BoxParams(20.0, 20.0, 20.0), focus=FocusedForce(**focus))
    sim = Simulation(params, GrainState.at_rest(x, radii))
    sim.f[:, 2] = -sim.m * params.numerics.gravity
    sim.F = F
    return sim


def _vertical_acceleration(sim) -> tuple[np.ndarray, np.ndarray]:
    """Each grain's vertical acceleration over one step of velocity Verlet, (v_z(t + dt) - v_z(t)) / dt
    [g], after a first step that loads the focused force, and its mean height over that step [d]."""
    sim.advance(1)
    v, z = sim.v[:, 2].copy(), sim.x[:, 2].copy()
    sim.advance(1)
    return (sim.v[:, 2] - v) / sim.params.numerics.dt, 0.5 * (z + sim.x[:, 2])


@pytest.mark.parametrize("z0", [4.0, 10.0])
def test_the_force_peaks_at_the_focal_height_with_the_amplitude_F(z0):
    """Unit grains on the axis at z0 + (-3, -1.5, 0, 1.5, 3) d: m (a + g) = F exp(-(z - z0)^2 / 2 s_z^2),
    largest at z0 where it is F, within 1e-9 relative (rounding: the force is compared at each grain's
    mean height over the step, and at z0 the 1e-6 d a grain moves changes it by 1e-13)."""
    dz = np.array([-3.0, -1.5, 0.0, 1.5, 3.0])
    x = np.column_stack([np.zeros(5), np.zeros(5), z0 + dz])
    sim = _free_grains(x, np.ones(5), z0=z0)
    a, z = _vertical_acceleration(sim)
    force = sim.m * (a + 1.0)
    np.testing.assert_allclose(force, F * np.exp(-0.5 * ((z - z0) / SIGMA_Z) ** 2), rtol=1e-9)
    assert np.argmax(force) == 2
    assert force[2] == pytest.approx(F, rel=1e-9)


@pytest.mark.parametrize("k", [0.0, 2.0, 3.0])
def test_the_force_on_a_grain_scales_as_its_diameter_to_the_size_exponent(k):
    """A free grain of diameter D (mass D^3) at the focus z0 = 6 d accelerates at (F D^k - m g) / m,
    within 1e-9 relative, for D = 0.8, 1, 1.2: the mean grain gets F whatever k; k = 2 (a force on the
    cross-section) gives the 0.8 d grain 0.64 F, k = 3 the same acceleration to every grain."""
    for D in (0.8, 1.0, 1.2):
        sim = _free_grains([[0.0, 0.0, 6.0]], [D], z0=6.0, size_exponent=k)
        a, _ = _vertical_acceleration(sim)
        assert a[0] == pytest.approx((F * D**k - D**3) / D**3, rel=1e-9)


def test_the_field_of_fig_2b_peaks_at_the_focal_height():
    """Fig. 2(b)'s field (grains.analysis.force_field) is 0 dB at (0, 0, z0) and -10 log10(e) / 2 dB one
    sigma_z above and below it, to 1e-12 dB."""
    from grains.analysis.force_field import force_field

    params = DEMParams(box=BoxParams(10.0, 20.0, 50.0), focus=FocusedForce(z0=5.0))
    field = force_field(params, cell=0.5)
    column = field.f_dB_x0.sel(y=0.0)
    assert float(column.idxmax("z")) == 5.0 and float(column.max()) == pytest.approx(0.0, abs=1e-12)
    one_sigma = -5.0 / np.log(10.0)
    np.testing.assert_allclose(column.sel(z=[2.5, 7.5]).values, one_sigma, atol=1e-12)
