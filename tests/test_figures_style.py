"""The shared figure style: every unit string the datasets carry, typeset once for every axis label."""

import re
from pathlib import Path

import pytest
import xarray as xr

from grains import units
from grains.figures import style

SRC = Path(__file__).resolve().parents[1] / "src" / "grains"

# every unit string set in src/grains (grains.units, reduced(...) / plain(...) literals, the model's MPa,
# the fits' parameter units), and how an axis prints it
TYPESET = {
    "1": "", "": "",
    "d": "$d$", "d3": "$d^3$", "d^3": "$d^3$", "m": "$m$", "m g": "$m\\,g$",
    "m g d-1": "$m\\,g/d$", "m g d-2": "$m\\,g/d^2$", "m g/d^2": "$m\\,g/d^2$",
    "(m g d-2)-1": "$(m\\,g/d^2)^{-1}$", "(m g)-1": "$(m\\,g)^{-1}$",
    "sqrt(d/g)": "$\\sqrt{d/g}$", "sqrt(g d)": "$\\sqrt{g\\,d}$", "sqrt(g/d)": "$\\sqrt{g/d}$",
    "m sqrt(g/d)": "$m\\,\\sqrt{g/d}$", "m g d": "$m\\,g\\,d$",
    "N": "$\\mathrm{N}$", "Pa": "$\\mathrm{Pa}$", "s": "$\\mathrm{s}$", "m s-1": "$\\mathrm{m}/\\mathrm{s}$",
    "degree": "$^\\circ$", "MPa": "$\\mathrm{MPa}$", "MPa-1": "$\\mathrm{MPa}^{-1}$", "mm": "$\\mathrm{mm}$",
    "stress": "$\\mathrm{stress}$", "stress-1": "$\\mathrm{stress}^{-1}$",
}


@pytest.mark.parametrize("unit", list(TYPESET))
def test_unit_text_typesets_each_unit_string(unit):
    assert style.unit_text(unit) == TYPESET[unit]


def test_every_unit_string_of_the_package_is_in_the_table():
    """The constants of grains.units and the literal units of reduced(...) and plain(...) calls."""
    constants = {v for k, v in vars(units).items() if k.isupper() and isinstance(v, str)}
    literal = re.compile(r"\b(?:reduced|plain)\((?:[^()]|\([^()]*\))*?,\s*\"([^\"]*)\"\s*[,)]")
    found = {m for path in SRC.rglob("*.py") for m in literal.findall(path.read_text())}
    assert found, "no unit literal found: the pattern is out of date"
    assert (constants | found) - set(TYPESET) == set()


def test_units_render_in_mathtext():
    """Each typeset unit is valid mathtext: a figure with all of them as labels draws."""
    fig, ax = style.figure()
    ax.set_title(" ".join(t for t in TYPESET.values() if t))
    fig.draw_without_rendering()


def test_reduced_symbols_are_italic_only_in_reduced_units():
    assert style.unit_text("m", reduced=False) == "$\\mathrm{m}$"
    assert style.unit_text("d", reduced=True) == "$d$"
    with pytest.raises(ValueError, match="unit factor"):
        style.unit_text("m g d**")


def test_label_takes_reduced_units_first_and_typesets_them():
    _fig, ax = style.figure()
    Pi = xr.DataArray([1.0], attrs={"long_name": "pressure", "units": "1", "reduced_units": "m g d-2"})
    pure = xr.DataArray([1.0], attrs={"long_name": "fraction", "units": "1"})
    style.label(ax, x=Pi, y=pure)
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("pressure [$m\\,g/d^2$]", "fraction")
    assert style.axis_text("$t$", units.TIME) == "$t$ [$\\sqrt{d/g}$]"
