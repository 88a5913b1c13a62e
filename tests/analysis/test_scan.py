"""The threshold scan (grains.analysis.scan): Wilson intervals against their closed form and scipy's,
the bracket and the fine amplitudes by construction, the pooled fit on chains drawn from a known curve,
and the config's checks of the scan section."""

from pathlib import Path

import numpy as np
import pytest
import yaml
import xarray as xr
from scipy.stats import binomtest

from grains import config as grains_config
from grains import stages
from grains.analysis import scan
from grains.analysis.threshold import logistic
from grains.errors import ConfigError

TINY = Path(__file__).resolve().parents[1] / "tiny" / "config" / "config.yaml"


def tiny_config():
    cfg = yaml.safe_load(TINY.read_text())
    cfg.pop("scan", None)
    return cfg


@pytest.mark.parametrize(("k", "N"), [(0, 8), (3, 8), (8, 8), (17, 40)])
def test_wilson_interval_is_scipys(k, N):
    """The closed form equals scipy's Wilson interval to 1e-12, and holds 0 (k = 0) or 1 (k = N)."""
    low, high = scan.wilson_interval(k, N, 0.95)
    ci = binomtest(k, N).proportion_ci(0.95, method="wilson")
    assert low == pytest.approx(ci.low, abs=1e-12) and high == pytest.approx(ci.high, abs=1e-12)
    assert low <= k / N <= high
    if k == 0:
        assert low == pytest.approx(0.0, abs=1e-15)
    if k == N:
        assert high == pytest.approx(1.0, abs=1e-15)


def test_pooled_sums_the_chains_of_an_amplitude():
    amps, k, N = scan.pooled([6.0, 5.0, 6.0], [[1, 0, 1], [0, 0], [1, 1, 1, 0]])
    assert amps.tolist() == [5.0, 6.0] and k.tolist() == [0, 5] and N.tolist() == [2, 7]


def test_bracket_is_the_last_zero_and_the_first_one():
    """phi = 0, 0, 0.25, 0 (noise), 1, 1 at increasing P: P_0 is the last zero before the first nonzero (2),
    P_1 the first phi = 1 at or after it (5)."""
    assert scan.bracket([1, 2, 3, 4, 5, 6], [0, 0, 1, 0, 4, 4], [4] * 6) == (2.0, 5.0)
    assert scan.bracket([3, 1], [4, 0], [4, 4]) == (1.0, 3.0)       # any order


@pytest.mark.parametrize(("k", "what"), [([1, 4, 4], "add a lower amplitude"), ([0, 2, 3], "add a higher amplitude")])
def test_a_bracket_without_its_ends_is_refused_by_name(k, what):
    with pytest.raises(ConfigError, match=rf"scan\.bracket\.P_DEM = \[10.0, 12.0, 14.0\].*{what}"):
        scan.bracket([10.0, 12.0, 14.0], k, [4, 4, 4])


def test_refine_amplitudes_lie_evenly_inside_and_on_the_resolution():
    fine = scan.refine_amplitudes(12.0, 14.0, 3, 0.05)
    assert fine.tolist() == [12.5, 13.0, 13.5]
    fine = scan.refine_amplitudes(12.0, 13.0, 4, 0.25)       # 12.2, 12.4, 12.6, 12.8 -> 12.25, 12.5, 12.75
    assert fine.tolist() == [12.25, 12.5, 12.75]
    assert scan.refine_amplitudes(1.0, 1.1, 3, 0.5).size == 0   # no multiple of 0.5 strictly inside


def chain(P, outcomes, seed, scan_pass):
    n = len(outcomes)
    return xr.Dataset({"P_DEM": ("pulse", np.full(n, P)), "unjammed": ("pulse", np.asarray(outcomes, bool))},
                      attrs={"seed": seed, "scan_pass": scan_pass})


def test_threshold_of_chains_drawn_from_a_known_curve():
    """Chains on two packings drawn from phi = logistic(P; 13.2, 0.4), 300 pulses per chain: the pooled
    P_1/2 is within 0.1 of 13.2, inside its interval; the fit reads phi = 0.1 and 0.9 at
    13.2 -+ 0.4 ln 9 within 0.25; the by-pass and by-packing counts add up."""
    rng = np.random.default_rng(7)
    chains = []
    for seed in (1, 2):
        for P, step in [(11.0, "bracket"), (12.0, "bracket"), (14.0, "bracket"), (15.0, "bracket"),
                        (12.5, "refine"), (13.0, "refine"), (13.5, "refine")]:
            chains.append(chain(P, rng.random(300) < logistic(P, 13.2, 0.4), seed, step))
    ds = scan.threshold_stage(chains, 0.95)
    assert abs(float(ds.P_half) - 13.2) < 0.1
    assert float(ds.P_half_low) < float(ds.P_half) < float(ds.P_half_high)
    expect = 13.2 + 0.4 * np.log(np.array([1 / 9, 1.0, 9.0]))
    np.testing.assert_allclose(ds.P_at_phi.values, expect, atol=0.25)
    assert ds.N.values.tolist() == [600] * 7
    assert ds.n_pulses_by_pass.sum("scan_pass").values.tolist() == [600] * 7
    assert ds.n_pulses_by_pass.sel(scan_pass="refine").values.tolist() == [0, 0, 600, 600, 600, 0, 0]
    np.testing.assert_allclose(ds.phi_by_seed.mean("seed"), ds.phi, atol=1e-12)   # equal N per packing
    assert np.all(ds.phi_low <= ds.phi) and np.all(ds.phi <= ds.phi_high)
    for name, var in ds.variables.items():
        assert "long_name" in var.attrs and "units" in var.attrs, name


@pytest.mark.slow
def test_the_profile_interval_covers_the_truth_as_often_as_it_says():
    """40 scans of 2 packings x 5 amplitudes x 40 pulses drawn from logistic(P; 13.2, 0.4): the 95 %
    interval of P_1/2 holds 13.2 in at least 34 (P(fewer) < 1 % at a true coverage of 0.95)."""
    rng = np.random.default_rng(11)
    amps = (12.0, 12.8, 13.2, 13.6, 14.4)
    held = 0
    for _ in range(40):
        chains = [chain(P, rng.random(40) < logistic(P, 13.2, 0.4), s, "refine") for s in (1, 2) for P in amps]
        ds = scan.threshold_stage(chains, 0.95)
        held += float(ds.P_half_low) <= 13.2 <= float(ds.P_half_high)
    assert held >= 34


def test_bracket_stage_gives_the_fine_amplitudes():
    chains = [chain(P, [P > 13] * 4, s, "bracket") for s in (1, 2) for P in (10.0, 12.0, 14.0)]
    ds = scan.bracket_stage(chains, {"n_points": 3, "resolution": 0.05}, 0.95)
    assert (float(ds.P_0), float(ds.P_1)) == (12.0, 14.0)
    assert ds.refine_P_DEM.values.tolist() == [12.5, 13.0, 13.5]


def scan_config(**scan_section):
    cfg = tiny_config()
    cfg["scan"] = scan_section
    return cfg


def test_config_checks_the_scan_section_by_name():
    with pytest.raises(ConfigError) as err:
        grains_config.validate(scan_config(seeds=[7], bracket={"P_DEM": [3.0, 1.0]}))
    assert "scan.seeds = [7]: must be each one of packing.seeds" in str(err.value)
    assert "scan.bracket.P_DEM = [3.0, 1.0]: must be strictly increasing" in str(err.value)
    cfg = grains_config.validate(scan_config(bracket={"P_DEM": [1.0, 3.0]}))
    assert cfg["scan"]["seeds"] == cfg["packing"]["seeds"]
    assert cfg["scan"]["refine"] == {"n_points": 4, "n_pulses": 8, "resolution": 0.05}


def test_a_chain_names_its_amplitude_and_pass():
    cfg = grains_config.validate(scan_config(bracket={"P_DEM": [1.0, 3.5], "n_pulses": 2}))
    chain_stage = stages.stage("scan-chain")
    assert chain_stage.params(cfg, scan_pass="bracket", amplitude="3.5", seed="1")["case"] == {
        "P_DEM": 3.5, "n_pulses": 2, "scan_pass": "bracket"}
    assert chain_stage.params(cfg, scan_pass="refine", amplitude="2.25", seed="1")["case"]["n_pulses"] == 8
    with pytest.raises(ConfigError, match=r"--amplitude '2': not an entry of scan.bracket.P_DEM"):
        chain_stage.params(cfg, scan_pass="bracket", amplitude="2", seed="1")
    with pytest.raises(ConfigError, match=r"--amplitude 'x': must be a number > 0"):
        chain_stage.params(cfg, scan_pass="refine", amplitude="x", seed="1")
    with pytest.raises(ConfigError, match="no scan section"):
        stages.stage("scan-threshold").params(tiny_config())
