"""Every netCDF the workflow writes passes a CF checker: the IOOS compliance-checker, suite cf:1.11 (the
CF version the files declare), offline: it ships the CF standard-name table (v93) and UDUNITS (through
cf-units), and the test refuses it the network (it would only reach for it to fetch another version of
the table, named by a ``standard_name_vocabulary`` attribute we do not write).

Every message of the checker fails the test (errors, warnings and suggestions alike), with the file,
the variables the message names and the message, except the few in ``ACCEPTED``, each with why it
stands. A check that crashes fails too, except ``check_coordinate_variables_strict_monotonicity`` on a
file with a string-valued coordinate variable (labels, CF 6.1: the checker takes np.diff of strings),
where :func:`own_monotonicity` does that check on the numeric coordinate variables instead.
"""

from __future__ import annotations

import fnmatch
import re
import socket
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest
from compliance_checker.base import BaseCheck
from compliance_checker.cf.cf_1_11 import CF1_11Check
from compliance_checker.runner import CheckSuite

from grains import acoustics, io
from grains.analysis import resolution, series
from grains.analysis.force_field import force_field_stage
from grains.dem.params import DEMParams
from grains.dem.state import GrainState
from grains.model import two_state
from tests.helpers import SYNTH_DEM, files_like

SUITE = "cf:1.11"
LEVEL = {BaseCheck.HIGH: "error", BaseCheck.MEDIUM: "warning", BaseCheck.LOW: "suggestion"}
MONOTONIC = "check_coordinate_variables_strict_monotonicity"


@dataclass(frozen=True)
class Accepted:
    """A message of the checker that stands: where (file glob under results/), section, message (regex)."""

    where: str
    section: str
    message: str
    why: str


ACCEPTED = (
    Accepted("pulses/single/*.nc", "§5.1", r"Coordinate variable 'time' should have standard_name='time'",
             "the checker asks a dimension named 'time' for standard_name 'time' (a rule on the name; CF "
             "gives names no meaning). This time is reduced, units '1' (sqrt(d/g) in reduced_units), and "
             "CF's 'time' must be in units of time: the standard_name would be wrong (and fail §3.3)"),
    Accepted("model/phi.nc", "§2.4", r"phi_realization's spatio-temporal dimensions are not in the "
             r"recommended order .*sigma_p \(Z\)",
             "CF 4.3 reads a coordinate in units of pressure as vertical, so the pulse stress sigma_p [MPa] "
             "counts as Z and the recommendation (a 'should') wants realization on its left; the order is "
             "the layout of the model's output, not an attribute"),
    Accepted("statistics/pressure_statistics.nc", "§7.1", r"Dimension d?Pi_bin_bounds of boundary variable "
             r"\(for d?Pi_bin_centre\) must have at least 3 elements to form a simplex",
             "each regime has its own 1-D bins, stacked as (regime, bin): a cell is an interval of one "
             "quantity, 2 vertices (CF 7.1 asks a trailing dimension of the number of vertices, no more); "
             "the checker takes the cells of an n-D coordinate for n-D simplices"),
)


@pytest.fixture
def offline(monkeypatch):
    """No connection leaves the process while the checker runs; the attempts are listed."""
    tried = []

    def refuse(self, address, *args):
        tried.append(address)
        raise OSError(f"test_cf: no network (tried {address})")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket, "create_connection", lambda address, *a, **k: refuse(None, address))
    yield tried
    assert not tried, f"the CF checker tried the network: {tried}"


def own_monotonicity(nc) -> list[tuple[str, str]]:
    """(variable, message) for each numeric coordinate variable (1-D, named as its dimension) that is
    not strictly monotonic (CF 1.3, 5)."""
    out = []
    for name, var in nc.variables.items():
        if var.dimensions != (name,) or var.dtype == str or np.dtype(var.dtype).kind not in "iuf":
            continue
        step = np.diff(np.asarray(var[:], dtype=float))
        if not (np.all(step > 0) or np.all(step < 0)):
            out.append((name, f'Coordinate variable "{name}" must be strictly monotonic'))
    return out


class RawSuite(CheckSuite):
    """The checker's suite with its CF-1.11 checker alone, giving back each check's own results (run_all
    groups them by section, and a group's messages then mix in the notes that passing checks leave,
    e.g. §2.7.1's 'found in same group')."""

    checkers: ClassVar[dict] = {SUITE: CF1_11Check}

    def scores(self, raw_scores):
        return raw_scores


def failed(result) -> bool:
    value = result.value
    return value is False or (isinstance(value, tuple) and value[0] < value[1])


def own_flags(nc) -> list[tuple[str, str]]:
    """(variable, message) for each variable with flag_values or flag_masks but no flag_meanings (CF 3.5:
    they go together), which the checker does not take for a flag variable and so does not check."""
    out = []
    for name, var in nc.variables.items():
        flags = [k for k in ("flag_values", "flag_masks") if k in var.ncattrs()]
        if flags and "flag_meanings" not in var.ncattrs():
            out.append((name, f"{name} has {' and '.join(flags)} but no flag_meanings"))
    return out


def cf_check(path: Path, results: Path) -> tuple[list[str], set[Accepted]]:
    """The checker's findings on the file at ``path`` as 'file: variables: [level] section: message'
    (``path`` relative to ``results`` in the text), but for those ``ACCEPTED``; and the accepted ones met."""
    rel = path.relative_to(results).as_posix()
    suite = RawSuite()
    nc = suite.load_dataset(str(path))
    try:
        raw, crashed = suite.run_all(nc, [SUITE])[SUITE]
        found = [(LEVEL.get(r.weight, r.weight), r.name, m) for r in raw if failed(r) for m in r.msgs]
        found += [(LEVEL.get(r.weight, r.weight), r.name, f"{r.check_method.__name__} failed")
                  for r in raw if failed(r) and not r.msgs]
        strings = any(v.dimensions == (n,) and v.dtype == str for n, v in nc.variables.items())
        if MONOTONIC in crashed and strings:
            crashed.pop(MONOTONIC)
            found += [("error", "§1.3/§5 own check", m) for _, m in own_monotonicity(nc)]
        found += [("error", "§3.5 own check", m) for _, m in own_flags(nc)]
        found += [("error", "checker crashed", f"{check}: {exc!r}") for check, (exc, _) in crashed.items()]
        names = list(nc.variables)
        standard = {n: v.getncattr("standard_name") for n, v in nc.variables.items()
                    if "standard_name" in v.ncattrs()}
    finally:
        nc.close()
    failures, met = [], set()
    for level, section, message in found:
        ok = [a for a in ACCEPTED if fnmatch.fnmatch(rel, a.where) and section.startswith(a.section)
              and re.search(a.message, message)]
        if ok:
            met.update(ok)
            continue
        named = [n for n in names if re.search(rf"(?<![\w]){re.escape(n)}(?![\w])", message)
                 or (n in standard and re.search(rf"(?<![\w]){re.escape(str(standard[n]))}(?![\w])", message))]
        failures.append(f"{rel}: {', '.join(named) or '(file)'}: [{level}] {section}: {message}")
    return list(dict.fromkeys(failures)), met


def check_all(paths, results: Path) -> set[Accepted]:
    failures, met = [], set()
    for path in paths:
        f, m = cf_check(path, results)
        failures += f
        met |= m
    assert not failures, f"{len(failures)} CF findings:\n" + "\n".join(failures)
    return met


@pytest.mark.slow
def test_every_netcdf_of_the_tiny_workflow_passes_the_cf_checker(tiny, offline):
    results = tiny / "results"
    published = results / "published"        # byte copies of files checked where they were made, and their record
    paths = sorted(p for p in results.rglob("*.nc") if published not in p.parents)
    paths.append(published / "provenance.nc")
    assert len(paths) >= 20, [p.name for p in paths]
    met = check_all(paths, results)
    # an accepted message no file raises any more is stale: remove it from ACCEPTED
    assert met == set(ACCEPTED), [a.message for a in ACCEPTED if a not in met]


def _state() -> GrainState:
    s = GrainState.at_rest([[0, 0, 0.5], [0, 0, 1.45], [0, 0, 2.4]], [0.5, 0.5, 0.5], t=3.25)
    s.contact_i, s.contact_j = np.array([0, 1]), np.array([1, 2])
    s.contact_xi, s.contact_force = np.zeros((2, 3)), np.array([[0, 0, -1.0], [0, 0, -0.5]])
    return s


def test_datasets_made_in_memory_pass_the_cf_checker(tmp_path, offline):
    """A saved state, the dB force map, the model's phi, the stacked pressure statistics (bounds, flags,
    string coordinates), the statistics against the width and the acoustics, written where the
    workflow writes them."""
    results = tmp_path / "results"
    rng = np.random.default_rng(0)
    phi = two_state.fluidized_fraction(np.linspace(0.3, 0.9, 5), 20, two_state.TwoStateParams(), rng, 3)
    stacked = series.pressure_statistics_stage(
        {r: files_like(i, p, P, n_pulse=8) for i, (r, p, P) in enumerate(zip(series.REGIMES, (0.1, 0.5, 0.9),
                                                                              (9.0, 10.0, 11.0)))}, {"bins": 10})
    profiles, forces = acoustics.acoustic_fields_stage({"P_min": 1e4, "P_max": 1e7, "n_P": 4})
    datasets = {
        "packing/seed1.nc": (_state().to_dataset(), io.provenance({}, seed=1, title="packing")),
        "figures/data/force_field.nc": (force_field_stage(DEMParams().to_dict(), cell=0.5), None),
        "model/phi.nc": (phi, io.provenance({}, title="phi")),
        "statistics/pressure_statistics.nc": (stacked, None),
        "stress/resolution/high/seed1.nc": (resolution.resolution_stage(*files_like(n_pulse=5), SYNTH_DEM,
                                                                         {"widths": [0.5, 1.0]}), None),
        "acoustics/profiles.nc": (profiles, None),
        "acoustics/forces.nc": (forces, None),
    }
    paths = [io.write(ds, results / rel, attrs=attrs) for rel, (ds, attrs) in datasets.items()]
    check_all(paths, results)


def test_the_checker_reads_our_mistakes(tmp_path, offline):
    """The check is live: a unit UDUNITS lacks (dB), an unknown standard_name, flag_values without
    flag_meanings and a boundary variable whose long_name differs from its coordinate's are each
    reported, with the variable (the file written by xarray alone: io.write refuses the last)."""
    ds = force_field_stage(DEMParams().to_dict(), cell=1.0)
    ds["f_dB_x0"].attrs["units"] = "dB"
    ds["z"].attrs.update(standard_name="height_above_the_grains", bounds="z_bounds")
    ds["z_bounds"] = (("z", "bound"), np.stack([ds.z - 0.5, ds.z + 0.5], axis=1).data,
                      {"long_name": "edges of the z cells"})
    ds["flag"] = ((), np.int8(1), {**io.plain("a flag"), "flag_values": np.array([0, 1], "i1")})
    ds.attrs.update(io.provenance({}, title="bad"))
    with pytest.raises(ValueError, match=r"z_bounds.long_name = 'edges of the z cells', z.long_name"):
        io.check_attributes(ds)
    (tmp_path / "results").mkdir()
    ds.to_netcdf(tmp_path / "results" / "bad.nc", engine=io.ENGINE)
    failures, _ = cf_check(tmp_path / "results" / "bad.nc", tmp_path / "results")
    text = "\n".join(failures)
    assert re.search(r"bad\.nc: f_dB_x0: \[error\] §3\.1 Units: .*\"dB\" are not recognized by UDUNITS", text)
    assert re.search(r"bad\.nc: z: \[error\] §3\.3 Standard Name: .*height_above_the_grains", text), text
    assert re.search(r"bad\.nc: z, z_bounds: \[warning\] §7\.1 Cell Boundaries: .*non matching .*'long_name'",
                     text), text
    assert re.search(r"bad\.nc: flag: \[error\] §3\.5 own check: flag has flag_values but no flag_meanings",
                     text), text
