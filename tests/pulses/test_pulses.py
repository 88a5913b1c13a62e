"""Pulse protocols (Sec. III): one pulse, series with the unjamming rule, and resume after a kill."""

import json
import shutil

import numpy as np
import pytest
import xarray as xr

from grains import io
from grains.dem.packing import rainfall
from grains.dem.params import DEMParams, RainParams, RestCriterion
from grains.pulses import checkpoint
from grains.pulses.protocol import PulseProtocol, sweep_amplitudes
from grains.pulses.series import pulse_series
from grains.pulses.sweep import sweep_stage
from grains.errors import ConfigError

DEM = {"grains": {"n": 120}, "box": {"L_x": 5.0, "L_y": 5.0, "L_z": 12.0}}
PULSES = {"T_on": 1.0, "min_off": 0.3, "rest": {"max_speed": 5.0e-2, "ke_per_grain": 1.0e-5, "max_time": 30.0}}


@pytest.fixture(scope="module")
def packing():
    """120 grains rained into a 5 x 5 x 12 box and settled (translational rest, 1e-2 sqrt(g d))."""
    sim = rainfall(DEMParams.from_dict(DEM), RainParams(layer=4.0),
                   RestCriterion(max_speed=1.0e-2, ke_per_grain=1.0e-6), seed=3, threads=1)
    return sim.state().to_dataset()


class Interrupt(Exception):
    pass


def test_protocol_refuses_T_on_off_the_frame_grid():
    """T_on must be a whole number of frames, the frame a whole number of time steps."""
    with pytest.raises(ConfigError, match="pulses.T_on"):
        PulseProtocol.from_dict({"T_on": 0.25, "frame": 0.1})
    with pytest.raises(ConfigError, match="pulses.frame"):
        PulseProtocol.from_dict({"frame": 0.10001}).frame_steps(5.0e-4)


def test_sweep_goes_up_then_retraces_down_without_repeating_the_top():
    P, branch, cycle = sweep_amplitudes([1.0, 2.0, 3.0])
    assert P.tolist() == [1.0, 2.0, 3.0, 2.0, 1.0]
    assert branch.tolist() == [1, 1, 1, 0, 0] and cycle.tolist() == [0] * 5


@pytest.mark.slow
def test_zero_amplitude_pulse_moves_nothing_and_a_strong_one_unjams(packing):
    """P_DEM = 0: no grain moves d/100 in a frame (V = 0), none moves d; P_DEM = 5 (F = 25 m g on a
    pile ~3 d high) lifts the focus region: more than 2 grains move farther than d."""
    summary, rest, last = pulse_series(packing, DEM, PULSES, [0.0, 5.0], threads=1)
    assert summary.V.values[0] == 0.0
    assert summary.unjammed.values.tolist() == [0, 1]
    assert summary.n_moved.values[1] > 2
    assert rest.stress.shape == (2, 120, 6) and rest.Z.shape == (2, 120)
    # the restart state is the last rest state
    np.testing.assert_array_equal(last.x.values, rest.x_rest.values[-1])


@pytest.mark.slow
def test_killed_series_resumes_bit_identical(packing, tmp_path):
    """Kill after pulse 2 of 3, rerun: same bits as an uninterrupted run (no tolerance: the engine is
    deterministic and a reloaded state continues bit-identically); the checkpoint is removed. The resumed
    job keeps its history: its log holds the first attempt's pulse lines, marked, before its own, and its
    cost is the whole series' (the same integer step counts as the uninterrupted run's, every pulse once,
    attempts [2, 1])."""
    P = [3.0, 1.0, 3.0]
    ref = pulse_series(packing, DEM, PULSES, P, threads=1)

    def kill(k):
        if k == 2:
            raise Interrupt

    ck = tmp_path / "ck"
    with pytest.raises(Interrupt), io.logging_to(tmp_path / "job.log"):
        pulse_series(packing, DEM, PULSES, P, threads=1, checkpoint_dir=ck, after_pulse=kill)
    assert (ck / checkpoint.CHECKPOINT).exists()
    # one file per pulse record, the restart state without them: a pulse's I/O does not grow with the series
    assert sorted(f.name for f in ck.glob("pulse_*.nc")) == ["pulse_00001.nc", "pulse_00002.nc"]
    assert "x_rest" not in io.read(ck / checkpoint.CHECKPOINT)
    # a kill between pulse 3's record and its state: the orphan record is ignored and pulse 3 runs again
    shutil.copy(ck / "pulse_00002.nc", ck / "pulse_00003.nc")
    with pytest.raises(ConfigError, match="other amplitudes"):   # the first two pulses were at 3 and 1
        pulse_series(packing, DEM, PULSES, [3.0, 2.0, 3.0], threads=1, checkpoint_dir=ck)
    done = []
    with io.logging_to(tmp_path / "job.log"):   # as Snakemake does, the rerun starts a fresh log
        resumed = pulse_series(packing, DEM, PULSES, P, threads=1, checkpoint_dir=ck, after_pulse=done.append)
    assert done == [3]  # only the last pulse ran again
    log = (tmp_path / "job.log").read_text().splitlines()
    first = [i for i, line in enumerate(log) if "attempt 1 | " in line]
    assert any("attempt 1 | " in line and "pulse 2 of 3" in line for line in log)
    assert any("attempt 1 | " in line and "attempt 1 stopped: Interrupt" in line for line in log)
    assert any("attempt 2 | " in line and "other amplitudes" in line for line in log)   # the refused try
    own = [i for i, line in enumerate(log) if "attempt" not in line and "pulse 3 of 3" in line]
    assert first and own and max(first) < own[0]
    assert any("attempt 3 of this job started" in line for line in log)
    cost, cost_ref = (json.loads(ds.attrs["cost"]) for ds in (resumed[0], ref[0]))
    assert cost["attempts"] == [2, 1] and cost["pulses_run"] == cost_ref["pulses_run"] == 3
    for key in ("grain_steps", "steps", "rebuilds", "skipped_steps"):
        assert cost[key] == cost_ref[key], key
    for a, b in zip(ref, resumed):
        a.attrs.pop("cost", None), b.attrs.pop("cost", None)  # wall and CPU seconds differ by nature
        xr.testing.assert_identical(a, b)
    assert not ck.exists()


def test_two_cycles_equal_two_chained_one_cycle_sweeps(packing):
    """A sweep of two cycles is the one-cycle sweep run twice, the second from the first's last state,
    bit for bit (V, n_moved and unjammed of every pulse; no tolerance: a reloaded state continues
    bit-identically); its steps carry cycle 0 then 1, and V_max is the second cycle's. The sweep's
    seeds name files only and do not reach the protocol."""
    sweep = {"P_DEM": [1.0, 3.0], "n_per_step": 1}
    both, _, _ = sweep_stage(packing, DEM, PULSES, {**sweep, "cycles": 2, "seeds": [3]})
    first, _, last = sweep_stage(packing, DEM, PULSES, sweep)
    second, _, _ = sweep_stage(last, DEM, PULSES, sweep)
    for name in ("V", "n_moved", "unjammed"):
        np.testing.assert_array_equal(both[name].values, np.concatenate([first[name].values, second[name].values]))
    assert both.cycle.values.tolist() == [0, 0, 0, 1, 1, 1] and both.branch.values.tolist() == [1, 1, 0] * 2
    np.testing.assert_array_equal(both.V_norm_mean.values[3:], second.V_norm_mean.values)
    assert "seeds" not in both.attrs["params"]
