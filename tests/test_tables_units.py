"""Units at the boundary and CSV tables with units in the header."""

from __future__ import annotations

import os

import numpy as np
import pytest

from tireshell.common.errors import ParameterError
from tireshell.io.tables import parse_header, read_table, write_table
from tireshell.io.units import from_si, si_factor, to_si
from tireshell.report.reference import INCH, PSI

LBF = 4.4482216152605  # [N], exact: 0.45359237 kg times standard gravity 9.80665 m/s^2


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("14.4in", "length", 14.4 * INCH),
        ("0.366m", "length", 0.366),
        ("366 mm", "length", 0.366),
        ("24psi", "pressure", 24 * PSI),
        ("165kPa", "pressure", 165e3),
        ("0.25", "length", 0.25),
        ("1200lbf", "force", 1200 * LBF),
        ("1500lbf/in", "stiffness", 1500 * LBF / INCH),
        ("6%", "dimensionless", 0.06),
    ],
)
def test_to_si(text, kind, expected):
    assert to_si(text, kind, "x") == pytest.approx(expected, rel=1e-12)


def test_reference_units_are_the_exact_definitions():
    # the inch is 0.0254 m; the psi is one pound-force on a square inch
    assert INCH == 0.0254
    assert PSI == pytest.approx(LBF / INCH**2, rel=1e-15)


@pytest.mark.parametrize(
    ("text", "kind"),
    [("3foo", "length"), ("24psi", "length"), ("inf", "length"), ("1in", "pressure")],
)
def test_to_si_rejects(text, kind):
    with pytest.raises(ParameterError, match="--radius") as info:
        to_si(text, kind, "--radius")
    assert info.value.name == "--radius"


def test_round_trip_and_factor():
    assert from_si(to_si("7.5in", "length", "x"), "in") == pytest.approx(7.5, rel=1e-14)
    assert si_factor("psi", "pressure", "x") == pytest.approx(PSI, rel=1e-12)


def test_table_round_trip(tmp_path):
    path = tmp_path / "curve.csv"
    h = np.linspace(0.01, 0.05, 5)
    write_table(path, {"deflection": ("mm", h), "load": ("lbf", 1000 * h), "K": ("", 0 * h + 3)})
    lines = path.read_text().splitlines()
    assert lines[0] == "deflection [mm],load [lbf],K [-]"
    # the file holds the values in the units of its header
    first = [float(cell) for cell in lines[1].split(",")]
    np.testing.assert_allclose(first, [h[0] / 1e-3, 1000 * h[0] / LBF, 3.0], rtol=1e-9)
    back = read_table(path, {"deflection": "length", "load": "force", "K": "dimensionless"})
    np.testing.assert_allclose(back["deflection"], h, rtol=1e-9)
    np.testing.assert_allclose(back["load"], 1000 * h, rtol=1e-9)
    np.testing.assert_allclose(back["K"], 3.0, rtol=1e-15)


def test_read_table_converts_to_si(tmp_path):
    path = tmp_path / "footprints.csv"
    path.write_text("deflection [in],patch_length [mm],note\n0.75,165,a\n1.0,203.2,b\n")
    table = read_table(path, {"deflection": "length", "patch_length": "length"})
    np.testing.assert_allclose(table["deflection"], [0.75 * INCH, INCH], rtol=1e-15)
    np.testing.assert_allclose(table["patch_length"], [0.165, 0.2032], rtol=1e-15)
    assert set(table) == {"deflection", "patch_length"}  # other columns are ignored


@pytest.mark.parametrize(
    ("cell", "expected"),
    [
        ("deflection [in]", ("deflection", "in")),
        ("K", ("K", "")),
        (" load [ lbf ] ", ("load", "lbf")),
    ],
)
def test_parse_header(cell, expected):
    assert parse_header(cell, "f.csv") == expected


def test_failed_write_leaves_nothing(tmp_path):
    path = tmp_path / "x.csv"
    with pytest.raises(ParameterError):
        write_table(path, {"a": ("m", [1.0, 2.0]), "b": ("m", [1.0])})
    with pytest.raises(ParameterError):
        write_table(path, {"a": ("furlongs_per_fortnightx", [1.0])})
    assert os.listdir(tmp_path) == []


def test_read_table_nan_rejected(tmp_path):
    path = tmp_path / "n.csv"
    path.write_text("deflection [in],patch_length [in]\n1,nan\n")
    with pytest.raises(ParameterError, match="line 2") as info:
        read_table(path, {"deflection": "length", "patch_length": "length"})
    # the file is the parameter; the line and column are where in it the bad value sits
    assert info.value.name == str(path)
    assert info.value.where == "line 2, column 'patch_length'"


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("deflection,patch_length [in]\n1,8\n", "unit"),  # a length without its unit
        ("deflection [psi],patch_length [in]\n1,8\n", "length"),  # the wrong kind of unit
        ("deflection [in]\n1\n", "patch_length"),  # a missing column
        ("deflection [in],patch_length [in]\n1,8\n2\n", "line 3"),  # a ragged row
        ("deflection [in],patch_length [in]\n", "row"),  # no data
    ],
)
def test_read_table_rejects(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ParameterError, match=match):
        read_table(path, {"deflection": "length", "patch_length": "length"})


def test_angles_and_frequencies_are_their_own_kinds(tmp_path) -> None:
    assert to_si("90deg", "angle", "--angle") == pytest.approx(np.pi / 2, rel=1e-15)
    assert to_si("1.5rad", "angle", "--angle") == 1.5
    assert to_si("1.2kHz", "frequency", "--f-max") == pytest.approx(1200.0)
    for text, kind in (("3deg", "dimensionless"), ("3Hz", "angle"), ("3deg", "frequency")):
        with pytest.raises(ParameterError):
            to_si(text, kind, "x")
    # a phase column: radians in, degrees in the file
    path = write_table(tmp_path / "p.csv", {"phase": ("deg", [np.pi / 2, -np.pi])})
    assert path.read_text().splitlines() == ["phase [deg]", "90", "-180"]
