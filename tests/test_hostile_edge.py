"""Hostile input at the edge (issue 7): quantity text, data files, output paths, exit statuses.

Every case the fuzzing of issue 7 found at the command line is here, each now a clear one-line
error with status 2 (or the right answer).
"""

from __future__ import annotations

import pytest

from tireshell.common.errors import ParameterError
from tireshell.io.units import si_factor, to_si
from tireshell.report.reference import INCH, PSI

LBF = 4.4482216152605  # [N], exact: 0.45359237 kg times standard gravity 9.80665 m/s^2


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("'5in'", "length"),  # quotes
        ("-", "length"),
        ("(", "length"),
        ("1/0in", "length"),  # arithmetic on numbers
        ("2**2**2**2**2in", "length"),  # a CPU-bound power tower
        ("10**400", "dimensionless"),
        ("５in", "length"),  # a full-width digit
        ("٣in", "length"),  # an Arabic-Indic digit
        ("∞", "length"),
        ("inf", "length"),
        ("nan", "dimensionless"),
        ("1e400", "dimensionless"),  # overflows a float
        ("1e-400in", "length"),  # would silently round to 0
        ("14,43in", "length"),  # a decimal comma
        ("3 36", "dimensionless"),  # an embedded space
        ("3 in in", "length"),
        ("3in 4", "length"),
        ("", "length"),
        ("in", "length"),
        ("3 ft + 2in", "length"),
        ("3*in", "length"),
        ("3in**9", "length"),  # powers are small integers
        ("3in**0.5", "length"),
        ("3degC", "length"),  # an offset unit is not a factor
        ("3foo", "length"),  # no such unit
        ("1km/h", "length"),  # a unit of another kind
        ("3 " + "m" * 80, "length"),  # longer than the grammar allows
        ("3__import__", "length"),  # names are unit names only, never evaluated
        ("3 pi", "dimensionless"),
    ],
)
def test_quantity_grammar_refuses(text, kind):
    with pytest.raises(ParameterError) as info:
        to_si(text, kind, "--radius")
    assert info.value.name == "--radius"
    assert info.value.value == text


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("14.43in", "length", 14.43 * INCH),
        ("366 mm", "length", 0.366),
        ("-1.5e-3m", "length", -1.5e-3),
        (".5in", "length", 0.5 * INCH),
        ("3e4psi", "pressure", 3e4 * PSI),
        ("3e4lbf/in**2", "pressure", 3e4 * PSI),  # the psi spelt out
        ("3e4lbf/in^2", "pressure", 3e4 * PSI),
        ("1500lbf/in", "stiffness", 1500 * LBF / INCH),
        ("260kN/m", "stiffness", 260e3),
        ("6%", "dimensionless", 0.06),
        ("2in/in", "dimensionless", 2.0),
        ("1e-320m", "length", 1e-320),  # subnormal but not rounded to 0
    ],
)
def test_quantity_grammar_accepts(text, kind, expected):
    assert to_si(text, kind, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("value", [None, "x", [1.0], True])
def test_to_si_refuses_other_types(value):
    with pytest.raises(ParameterError, match="radius"):
        to_si(value, "length", "radius")


@pytest.mark.parametrize(
    ("unit", "expected"), [("1/m", 1.0), ("1/in", 1 / INCH), ("N*m**-2", 1.0), ("-", 1.0)]
)
def test_header_units_use_the_same_grammar(unit, expected):
    assert si_factor(unit, None, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("unit", ["1/0", "in+1", "(in)", "in in", "2in", "__class__"])
def test_header_units_refuse_expressions(unit):
    with pytest.raises(ParameterError, match="unit of column"):
        si_factor(unit, None, "unit of column 'x'")
