"""Units at the boundary and CSV tables with units in the header."""

from __future__ import annotations

import os

import numpy as np
import pytest

from tireshell._validation import ParameterError
from tireshell.reference import INCH, PSI
from tireshell.tables import read_table, write_table
from tireshell.units import from_si, si_factor, to_si


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("14.4in", "length", 14.4 * INCH),
        ("0.366m", "length", 0.366),
        ("366 mm", "length", 0.366),
        ("24psi", "pressure", 24 * PSI),
        ("165kPa", "pressure", 165e3),
        ("0.25", "length", 0.25),
        ("1200lbf", "force", 1200 * 4.4482216152605),
        ("6%", "dimensionless", 0.06),
    ],
)
def test_to_si(text, kind, expected):
    assert to_si(text, kind, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    ("text", "kind"),
    [("3foo", "length"), ("24psi", "length"), ("inf", "length"), ("1in", "pressure")],
)
def test_to_si_rejects(text, kind):
    with pytest.raises(ParameterError, match="--radius"):
        to_si(text, kind, "--radius")


def test_round_trip_and_factor():
    assert from_si(to_si("7.5in", "length", "x"), "in") == pytest.approx(7.5, rel=1e-14)
    assert si_factor("psi", "pressure", "x") == pytest.approx(PSI, rel=1e-12)


def test_table_round_trip(tmp_path):
    path = tmp_path / "curve.csv"
    h = np.linspace(0.01, 0.05, 5)
    write_table(path, {"deflection": ("mm", h), "load": ("lbf", 1000 * h), "K": ("", 0 * h + 3)})
    assert path.read_text().splitlines()[0] == "deflection [mm],load [lbf],K [-]"
    back = read_table(path, {"deflection": "length", "load": "force", "K": "dimensionless"})
    assert np.allclose(back["deflection"], h, rtol=1e-9)
    assert np.allclose(back["load"], 1000 * h, rtol=1e-9)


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
    with pytest.raises(ParameterError, match="line 2"):
        read_table(path, {"deflection": "length", "patch_length": "length"})
