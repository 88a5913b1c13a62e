"""Rest under the force (pulses.rest_on, issue 15): the force-on phase skipped once the packing is at rest
under the force, what the skip leaves in a pulse's record, why it is harmless, and the config checks.

The scene is the session's settled packing (tests/conftest.py: 250 grains in 6 x 6 x 16 d, static
equilibrium to 1e-4 m g); pushed by P_DEM = 1.5 it is at rest under the force (the default test:
1e-2 sqrt(g d), 1e-7 m g d, 0.1 m g, 25 frames) 1.5 sqrt(d/g) after switch-on, at P_DEM = 2.5 after
11 sqrt(d/g) of slow creep.
"""

import dataclasses
import json

import numpy as np
import pytest
import xarray as xr

from grains import config as grains_config
from grains.analysis import fluidized
from grains.dem.integrate import Simulation
from grains.dem.rest import settle
from grains.errors import ConfigError
from grains.pulses.protocol import PulseProtocol, amplitude_force, run_pulse
from grains.pulses.series import pulse_series
from tests.workflow.tiny import ROOT

PULSES = {"T_on": 4.0, "min_off": 0.3,
          "rest": {"max_speed": 5.0e-2, "ke_per_grain": 1.0e-5, "max_time": 30.0}}
SKIPPED = 10.0   # [sqrt(d/g)] integrated on in the harmlessness test: the paper's T_on, longer than any skip


def _pulse(settled, P_DEM, pulses):
    """run_pulse from the settled packing with a focal-plane field and the trace; (result, sim, field)."""
    sim = Simulation(settled.params, settled.state(), threads=1)
    proto = PulseProtocol.from_dict(pulses)
    box = settled.params.box
    field = fluidized.PlaneField(box.lower, box.upper, proto.cell, proto.half_width)
    return run_pulse(sim, P_DEM, proto, field=field, trace=True), sim, field


def _assert_same(a, b):
    """Two pulses' results, simulations and fields, bit for bit (no tolerance: the same steps ran)."""
    (out_a, sim_a, field_a), (out_b, sim_b, field_b) = a, b
    assert out_a.keys() == out_b.keys()
    for key in out_a:
        np.testing.assert_array_equal(out_a[key], out_b[key], err_msg=key)
    for name in ("x", "v", "w", "f", "tq"):
        np.testing.assert_array_equal(getattr(sim_a, name), getattr(sim_b, name), err_msg=name)
    assert (sim_a.t, sim_a.step, sim_a.cost["steps"]) == (sim_b.t, sim_b.step, sim_b.cost["steps"])
    for name in ("sum_v", "count", "fluid"):
        np.testing.assert_array_equal(getattr(field_a, name), getattr(field_b, name), err_msg=name)


def test_with_the_option_off_the_pulse_is_the_one_that_integrates_every_step(settled):
    """Off (the default, or enabled: false), run_pulse is the protocol that integrates all of T_on:
    the same bits as with a test that is on but never met (max_speed 1e-12 sqrt(g d)), so the test
    itself reads the state without touching it, and nothing is skipped (skipped_time 0). Against the
    code before the option, a series and a single pulse on the 1,000-grain packing were compared by
    hand, every array bit for bit (docs/pulses.md)."""
    default = _pulse(settled, 1.5, PULSES)
    off = _pulse(settled, 1.5, {**PULSES, "rest_on": {"enabled": False}})
    never = _pulse(settled, 1.5, {**PULSES, "rest_on": {"enabled": True, "max_speed": 1.0e-12}})
    assert default[0]["skipped_time"] == 0.0 and default[0]["skipped_steps"] == 0
    _assert_same(default, off)
    _assert_same(default, never)


def test_a_packing_at_rest_under_the_force_skips_the_rest_of_the_on_phase(settled):
    """At P_DEM = 1.5 the default test holds 1.5 sqrt(d/g) after switch-on: the other 2.5 of T_on = 4 are
    not integrated. The trace keeps every frame at the times the full pulse has (bit for bit: the
    clock adds dt per step either way), the skipped frames count V_f = 0 as they do in the full
    pulse, so V is the same bits; the clock and the step count end where the full pulse's switch-off
    is plus the off phase; the cost counts only the steps integrated; the field averages all frames."""
    (full, sim_full, field_full) = _pulse(settled, 1.5, PULSES)
    (skip, sim_skip, field_skip) = _pulse(settled, 1.5, {**PULSES, "rest_on": {"enabled": True}})
    proto = PulseProtocol.from_dict({**PULSES, "rest_on": {"enabled": True}})
    n_on, n_frame = proto.on_frames, proto.frame_steps(settled.params.numerics.dt)
    skipped = round(skip["skipped_time"] / proto.frame)
    assert 0 < skipped <= n_on - proto.rest_on.hold and skip["skipped_steps"] == skipped * n_frame
    np.testing.assert_array_equal(skip["t"][:n_on], full["t"][:n_on])
    tail = slice(n_on - skipped, n_on)
    assert np.all(skip["V_f"][tail] == 0.0) and np.all(full["V_f"][tail] == 0.0)
    assert skip["V"] == full["V"]
    off_checks = round(skip["off_time"] / proto.frame)
    assert skip["t"].size == n_on + off_checks
    assert sim_skip.step - settled.step == (n_on + off_checks) * n_frame
    assert sim_skip.cost["steps"] == (n_on + off_checks - skipped) * n_frame
    assert field_skip.frames == field_full.frames == n_on
    # same outcome; the rest states after switch-off differ by less than the V_f threshold d/100
    # (measured 1.1e-4 d; 2.46 of the 4 sqrt(d/g) are skipped)
    assert not skip["unjammed"] and not full["unjammed"]
    assert np.abs(sim_skip.x - sim_full.x).max() < proto.motion


class Interrupt(Exception):
    pass


def test_a_killed_series_with_skips_resumes_bit_identical(settled, tmp_path):
    """The skip moves the clock and step count, which the checkpoint's restart state carries: a series of
    3 pulses (the first two skip 2.5 sqrt(d/g)), killed after pulse 2 and rerun, ends with the same bits
    as one that never stopped (no tolerance; cost aside); the cost counts the skipped steps."""
    dem = {"grains": {"n": 250}, "box": {"L_x": 6.0, "L_y": 6.0, "L_z": 16.0}}   # the settled packing's scene
    pulses = {**PULSES, "rest_on": {"enabled": True}}
    packing, P = settled.state().to_dataset(), [1.5, 1.5, 1.5]
    ref = pulse_series(packing, dem, pulses, P, threads=1)

    def kill(k):
        if k == 2:
            raise Interrupt

    with pytest.raises(Interrupt):
        pulse_series(packing, dem, pulses, P, threads=1, checkpoint_dir=tmp_path / "ck", after_pulse=kill)
    resumed = pulse_series(packing, dem, pulses, P, threads=1, checkpoint_dir=tmp_path / "ck")
    assert np.all(ref[0].skipped_time.values[:2] > 0)   # pulses 1 and 2, through the checkpoint, skip
    assert json.loads(ref[0].attrs["cost"])["skipped_steps"] == round(
        float(ref[0].skipped_time.sum()) / settled.params.numerics.dt)
    for a, b in zip(ref, resumed):
        a.attrs.pop("cost", None), b.attrs.pop("cost", None)  # wall and CPU seconds differ by nature
        xr.testing.assert_identical(a, b)


def _contact_forces(state) -> dict:
    """{(i, j): force vector [m g]} of the grain-grain contacts of a state."""
    return {(int(i), int(j)): f for i, j, f in zip(state.contact_i, state.contact_j, state.contact_force)}


@pytest.mark.parametrize("P_DEM", [1.5, 2.5])
def test_a_packing_at_rest_under_the_force_integrated_on_moves_less_than_the_bounds(settled, P_DEM):
    """Why skipping is harmless: a packing that meets the default test under a constant force
    (1e-2 sqrt(g d), 1e-7 m g d, 0.1 m g, 25 frames), integrated on for 10 sqrt(d/g) (the paper's T_on,
    more than any skip), barely moves:

    * no grain moves d/100 between two frames: the skipped frames count V_f = 0 as integrated ones do
      (the test bounds the speed at 1e-2, 50 times below the 0.5 sqrt(g d) of d/100 per 0.02 frame);
    * no grain moves farther than max_speed x 10 = 0.1 d (a loose bound: a grain still at the speed the
      test allows; measured 4.6e-4 d at P_DEM = 1.5, a floor grain creeping at 5e-5 sqrt(g d), and
      8.2e-3 d at 2.5, where one contact closes during the creep);
    * no contact force (the pair's force vector; contacts that open or close count in full) changes by
      5 % of the mean contact force (measured 2.3 % at 1.5 and 1.7 % at 2.5, i.e. 0.065 and 0.037 m g):
      the residual the test lets a grain carry, max_force = 0.1 m g, is ~4 % of that mean
      (2.1-2.9 m g), and the contacts move by about that residual to balance it.
    """
    on = PulseProtocol.from_dict({"rest_on": {"enabled": True}}).rest_on
    sim = Simulation(settled.params, settled.state(), threads=1)
    sim.F = amplitude_force(P_DEM)
    settle(sim, dataclasses.replace(on, max_time=60.0), what=f"P_DEM = {P_DEM:g}, force on: packing")
    before = sim.state()
    n_frame = round(on.check_every / settled.params.numerics.dt)
    x_prev = sim.x.copy()
    for _ in range(round(SKIPPED / on.check_every)):
        sim.advance(n_frame)
        assert not fluidized.moved(x_prev, sim.x, 0.01).any()
        x_prev = sim.x.copy()
    after = sim.state()
    assert np.linalg.norm(after.x - before.x, axis=1).max() < on.max_speed * SKIPPED
    fa, fb = _contact_forces(before), _contact_forces(after)
    zero = np.zeros(3)
    change = max(np.linalg.norm(fb.get(c, zero) - fa.get(c, zero)) for c in fa.keys() | fb.keys())
    mean = np.mean([np.linalg.norm(f) for f in fa.values()])
    assert change < 0.05 * mean


@pytest.mark.parametrize(
    "rest_on, match",
    [
        ({"max_speed": 0.1}, r"pulses.rest_on.max_speed = 0.1: must be <= pulses.rest.max_speed = 0.05"),
        ({"ke_per_grain": 1.0e-5}, r"pulses.rest_on.ke_per_grain = 1e-05: must be <= pulses.rest.ke_per"),
        ({"hold": 5}, r"pulses.rest_on.hold = 5: must be >= pulses.rest.hold = 10"),
        ({"hold": 100}, r"pulses.rest_on.hold = 100: must be fewer than the 100 frames of pulses.T_on = 2.0"),
    ],
)
def test_a_rest_test_under_the_force_looser_than_after_switch_off_is_refused(rest_on, match):
    with pytest.raises(ConfigError, match=match):
        PulseProtocol.from_dict({"rest_on": {"enabled": True, **rest_on}})
    # off, the same values are not checked: nothing reads them
    assert PulseProtocol.from_dict({"rest_on": {"enabled": False, **rest_on}}).rest_on is None


def test_the_net_force_is_part_of_the_test_and_no_looser_than_after_switch_off():
    proto = PulseProtocol.from_dict({"rest_on": {"enabled": True}})
    with pytest.raises(ConfigError, match=r"pulses.rest_on.max_force = None: must be a number > 0"):
        dataclasses.replace(proto, rest_on=dataclasses.replace(proto.rest_on, max_force=None))
    with pytest.raises(ConfigError, match=r"rest_on.max_force = 0.1: must be <= pulses.rest.max_force = 0.0"):
        PulseProtocol.from_dict({"rest": {"max_force": 1.0e-2}, "rest_on": {"enabled": True}})


def test_the_config_check_names_the_key_of_a_bad_rest_on():
    """At config load: the schema's ranges and types (one line each), then the protocol's checks."""
    cfg = grains_config.read(ROOT / "config" / "config.yaml")
    cfg["pulses"]["rest_on"] = {"enabled": "yes", "max_force": None, "holds": 3}
    with pytest.raises(ConfigError) as info:
        grains_config.validate(cfg)
    text = str(info.value)
    for fragment in ("pulses.rest_on.enabled = 'yes'", "pulses.rest_on.max_force = None",
                     "pulses.rest_on.holds = 3: unknown key"):
        assert fragment in text
    cfg["pulses"]["rest_on"] = {"enabled": True, "max_speed": 6.0e-2}
    with pytest.raises(ConfigError, match=r"pulses.rest_on.max_speed = 0.06: must be <= pulses.rest"):
        grains_config.validate(cfg)
