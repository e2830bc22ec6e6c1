"""MF-Tyre/MF-Swift property files: read into SI, written back, the MF formulas, ``tireshell tir``.

The MF formulas are checked against hand computations from the numbers printed in the shipped
files (typed here, not read back through the reader), against finite differences, and against
their own inverses; the units against pint, an independent unit library.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from tireshell.cli.main import main
from tireshell.common.errors import ParameterError
from tireshell.io.tir import (
    UNIT_FACTORS,
    TirFile,
    find_tir,
    read_tir,
    shipped_files,
    write_tir,
)
from tireshell.io.tir_model import nominal_quantities, vertical_parameters
from tireshell.io.units import registry
from tireshell.mf import patch, ring, vertical

SHIPPED = shipped_files()


def _values(tir: TirFile) -> dict[tuple[str, str], object]:
    return {(s, k): v for s, entries in tir.sections.items() for k, v in entries.items()}


# ------------------------------------------------------------------------------- round trip


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_shipped_file_is_written_back_byte_for_byte(tmp_path: Path, name: str) -> None:
    tir = read_tir(SHIPPED[name])
    out = write_tir(tir, tmp_path / "copy.tir")
    assert out.read_bytes() == SHIPPED[name].read_bytes()


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_round_trip_in_other_units_keeps_every_value(tmp_path: Path, name: str) -> None:
    tir = read_tir(SHIPPED[name])
    before, tables = _values(tir), {k: t.rows.copy() for k, t in tir.tables.items()}
    units = {"LENGTH": "inch", "FORCE": "lbf", "ANGLE": "degree", "MASS": "lbm", "TIME": "ms"}
    tir.sections["UNITS"] = {**units, "PRESSURE": "psi"}
    again = read_tir(write_tir(tir, tmp_path / "inch.tir"))
    after = _values(again)
    assert after.keys() - {("UNITS", "PRESSURE")} == before.keys()
    for key, value in before.items():
        if key[0] == "UNITS":
            continue
        if isinstance(value, float):
            assert after[key] == pytest.approx(value, rel=1e-13, abs=1e-300), key
        else:
            assert after[key] == value, key
    for section, rows in tables.items():
        np.testing.assert_allclose(again.tables[section].rows, rows, rtol=1e-13)
    # the file itself is in inches now: R0 written as R0 [m] / 0.0254
    text = (tmp_path / "inch.tir").read_text()
    r0 = before[("DIMENSION", "UNLOADED_RADIUS")]
    assert repr(float(r0) / 0.0254) in text


def test_edits_added_and_removed_keys_and_a_new_section(tmp_path: Path) -> None:
    tir = read_tir(SHIPPED["mf61"])
    tir.sections["VERTICAL"]["VERTICAL_STIFFNESS"] = 250_000.0
    tir.sections["VERTICAL"]["Q_FZ3"] = 0.5
    del tir.sections["VERTICAL"]["Q_CAM"]
    tir.sections["TIRESHELL"] = {"NOTE": "fitted", "K": 336.0}
    path = write_tir(tir, tmp_path / "edited.tir")
    again = read_tir(path)
    assert again.sections["VERTICAL"]["VERTICAL_STIFFNESS"] == 250_000.0
    assert again.sections["VERTICAL"]["Q_FZ3"] == 0.5
    assert "Q_CAM" not in again.sections["VERTICAL"]
    assert again.sections["TIRESHELL"] == {"NOTE": "fitted", "K": 336.0}
    # the new key sits in its section, after the last old one; the comment of the line kept
    lines = path.read_text().splitlines()
    assert lines.index(next(x for x in lines if x.startswith("Q_FZ3"))) == 1 + lines.index(
        next(x for x in lines if x.startswith("BOTTOM_STIFF"))
    )
    assert any("250000" in x and "$Tyre vertical stiffness" in x for x in lines)


def test_edited_table_is_rewritten(tmp_path: Path) -> None:
    tir = read_tir(SHIPPED["fed_40psi"])
    table = tir.tables["DEFLECTION_LOAD_CURVE"]
    table.rows = np.vstack([table.rows, [0.15, 65_000.0]])
    again = read_tir(write_tir(tir, tmp_path / "t.tir"))
    np.testing.assert_array_equal(again.tables["DEFLECTION_LOAD_CURVE"].rows, table.rows)
    assert again.tables["DEFLECTION_LOAD_CURVE"].columns == ("pen", "fz")


# ------------------------------------------------------------------------------------ units

SI_TWIN = """[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
PRESSURE = 'pascal'
[DIMENSION]
UNLOADED_RADIUS = 0.3048
[VERTICAL]
FNOMIN = {fnomin}
VERTICAL_STIFFNESS = {cz}
[OPERATING_CONDITIONS]
NOMPRES = {nompres}
[DEFLECTION_LOAD_CURVE]
{{pen fz}}
0.0 0.0
0.0254 {fnomin}
"""

INCH_FILE = """$ the same tire, in inches and pounds
[UNITS]
LENGTH = 'inch'
FORCE  = "lbf"     ! double quotes and a trailing comment
[DIMENSION]
UNLOADED_RADIUS = 12.0
[VERTICAL]
FNOMIN = 900
VERTICAL_STIFFNESS = 1.0D3  $ lbf/in, Fortran exponent
[OPERATING_CONDITIONS]
NOMPRES = 30   $ no PRESSURE unit: lbf/in^2, psi
[DEFLECTION_LOAD_CURVE]
{pen fz}
0 0
1 900
"""


def test_inch_file_equals_its_si_twin(tmp_path: Path) -> None:
    lbf, inch = 4.4482216152605, 0.0254  # exact by definition
    si = tmp_path / "si.tir"
    si.write_text(
        SI_TWIN.format(fnomin=900 * lbf, cz=1000 * lbf / inch, nompres=30 * lbf / inch**2)
    )
    imperial = tmp_path / "inch.tir"
    imperial.write_text(INCH_FILE)
    a, b = read_tir(si), read_tir(imperial)
    for section in ("DIMENSION", "VERTICAL", "OPERATING_CONDITIONS"):
        for key, value in a.sections[section].items():
            assert b.sections[section][key] == pytest.approx(value, rel=1e-14), key
    np.testing.assert_allclose(
        b.tables["DEFLECTION_LOAD_CURVE"].rows, a.tables["DEFLECTION_LOAD_CURVE"].rows, rtol=1e-14
    )
    assert b.sections["OPERATING_CONDITIONS"]["NOMPRES"] == pytest.approx(30 * 6894.757293168361)
    assert b.units == {"LENGTH": "inch", "FORCE": "lbf"}


def test_mm_file(tmp_path: Path) -> None:
    path = tmp_path / "mm.tir"
    path.write_text(
        "[UNITS]\nLENGTH = 'mm'\nFORCE = 'newton'\n[DIMENSION]\nUNLOADED_RADIUS = 300\n"
        "[VERTICAL]\nVERTICAL_STIFFNESS = 200  $ N/mm\nVERTICAL_DAMPING = 0.5 $ N s/mm\n"
        "[MODEL]\nLONGVL = 16600 $ mm/s\n[STRANGE]\nFOO = 7\n"
    )
    tir = read_tir(path)
    assert tir.sections["DIMENSION"]["UNLOADED_RADIUS"] == pytest.approx(0.3)
    assert tir.sections["VERTICAL"]["VERTICAL_STIFFNESS"] == pytest.approx(200_000.0)
    assert tir.sections["VERTICAL"]["VERTICAL_DAMPING"] == pytest.approx(500.0)
    assert tir.sections["MODEL"]["LONGVL"] == pytest.approx(16.6)
    assert tir.sections["STRANGE"]["FOO"] == 7.0  # unknown: kept as written, and said so
    assert tir.unconverted == [("STRANGE", "FOO")]


@pytest.mark.parametrize("base", sorted(UNIT_FACTORS))
def test_unit_factors_agree_with_pint(base: str) -> None:
    ureg = registry()
    si = {"LENGTH": "m", "FORCE": "N", "ANGLE": "rad", "MASS": "kg", "TIME": "s", "PRESSURE": "Pa"}
    spelled = {"kilo_newton": "kN", "kpound_force": "kip", "kpound_mass": "kilopound",
               "kpascal": "kPa", "mpascal": "MPa", "pound_mass": "lb", "pounds_mass": "lb",
               "lbm": "lb", "ounce_mass": "oz", "mn": "mN", "kn": "kN", "pa": "Pa",
               "kpa": "kPa", "mpa": "MPa", "n": "N", "g": "g", "h": "hour", "min": "minute",
               "megagram": "Mg", "pounds_force": "lbf", "ozf": "ozf",
               "n/m^2": "N/m**2", "n/m**2": "N/m**2", "n/mm^2": "N/mm**2",
               "n/mm**2": "N/mm**2"}  # fmt: skip
    for unit, factor in UNIT_FACTORS[base].items():
        name = spelled.get(unit, unit)
        assert ureg.Quantity(1.0, name).to(si[base]).magnitude == pytest.approx(factor, rel=1e-9), (
            unit
        )


# ------------------------------------------------------------------------------- malformed


def _refused(tmp_path: Path, text: str | bytes) -> str:
    path = tmp_path / "bad.tir"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(ParameterError) as info:
        read_tir(path)
    message = str(info.value)
    assert str(path) in message
    return message


@pytest.mark.parametrize(
    ("text", "line", "says"),
    [
        ("[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS 2e5\n", 3, "KEY = value"),
        ("[VERTICAL\nFNOMIN = 4000\n", 1, "section header"),
        ("[VER TICAL]\nFNOMIN = 4000\n", 1, "section header"),
        ("[UNITS]\nLENGTH = 'meter'\n\n[VERTICAL]\nFNOMIN = four\n", 5, "a number"),
        ("[VERTICAL]\nFNOMIN = 4000 N\n", 2, "a number"),
        ("[VERTICAL]\nFNOMIN = 'heavy'\n", 2, "a number for FNOMIN"),
        ("[VERTICAL]\nFNOMIN = 4000\n$ again\nFNOMIN = 4100\n", 4, "also line 2"),
        ("[VERTICAL]\nFNOMIN = 4000\n[VERTICAL]\nQ_FZ2 = 1\n", 3, "also line 1"),
        ("[UNITS]\nLENGTH = 'furlong'\n", 2, "a length unit"),
        ("FNOMIN = 4000\n", 1, "[SECTION] header first"),
        ("[CURVE]\n{pen fz}\n0 0\n0.01 1000 5\n", 4, "2, as above"),
        ("[CURVE]\n0 0\nKEY = 1\n", 3, "table row"),
        ("[VERTICAL]\nFNOMIN = 'open\n", 2, "closed by the same quote"),
        ("[VERTICAL]\nFNOMIN =\n", 2, "a value after '='"),
        ("[VERTICAL]\nFNOMIN = nan\n", 2, "a number"),
    ],
)
def test_malformed_file_names_the_line(tmp_path: Path, text: str, line: int, says: str) -> None:
    message = _refused(tmp_path, text)
    assert f"line {line}" in message
    assert says in message


@pytest.mark.parametrize("text", ["", "\n\n", "$ only a comment\n! and another\n"])
def test_empty_file_is_refused(tmp_path: Path, text: str) -> None:
    assert "at least one section" in _refused(tmp_path, text)


def test_binary_file_is_refused(tmp_path: Path) -> None:
    assert "binary" in _refused(tmp_path, b"[VERTICAL]\nFNOMIN = \x00\x01\x02\n")


def test_comments_and_quotes(tmp_path: Path) -> None:
    path = tmp_path / "c.tir"
    path.write_text(
        "! header comment\n[MODEL]\nTYRESIDE = 'LEFT $ not a comment'  $ a comment\n"
        'NAME = "it\'s"\nFITTYP = +6.1e1 ! trailing\nX = .5\nY = 5.\n'
    )
    model = read_tir(path).sections["MODEL"]
    assert model == {"TYRESIDE": "LEFT $ not a comment", "NAME": "it's", "FITTYP": 61.0,
                     "X": 0.5, "Y": 5.0}  # fmt: skip


def test_find_tir_by_name_and_path() -> None:
    assert find_tir("fed_95psi") == SHIPPED["fed_95psi"]
    assert find_tir("335_65R22_5_G275MSA_95psi") == SHIPPED["fed_95psi"]
    assert find_tir(str(SHIPPED["mf62"])) == SHIPPED["mf62"]
    with pytest.raises(ParameterError, match="fed_40psi"):
        find_tir("no_such_tire")


def test_shipped_files_are_there_with_their_licences() -> None:
    folder = SHIPPED["mf61"].parent
    for path in SHIPPED.values():
        assert path.is_file()
    for extra in ("LICENSE-chrono.txt", "LICENSE-mfeval.txt", "SOURCES.md"):
        assert (folder / extra).is_file()
    assert "Redistribution and use" in (folder / "LICENSE-chrono.txt").read_text()


# ------------------------------------------------------------------ MF formulas, by hand

# MagicFormula61_Paramerters.tir, as printed in the file
R0, W, FZ0, CZ, QFZ2 = 0.393581, 0.255, 6752.0, 322913.0, 29.19464
QRA1, QRA2, QRB1, QRB2, PFZ1 = 0.5006651, 1.473515, 1.275461, -1.163059, 0.8156607


def test_q_fz1_makes_vertical_stiffness_the_tangent_at_fnomin() -> None:
    q1 = math.sqrt((CZ * R0 / FZ0) ** 2 - 4 * QFZ2)  # by hand: 18.00...
    assert vertical.q_fz1_from_stiffness(CZ, R0, FZ0, QFZ2) == pytest.approx(q1, rel=1e-15)
    kw = {"unloaded_radius": R0, "nominal_load": FZ0, "vertical_stiffness": CZ, "q_fz2": QFZ2}
    x = (-q1 + math.sqrt(q1**2 + 4 * QFZ2)) / (2 * QFZ2)  # the quadratic's root, by hand
    rho = vertical.deflection_at_load(FZ0, **kw)
    assert rho == pytest.approx(x * R0, rel=1e-12)
    h = 1e-6
    slope = (vertical.vertical_force(rho + h, **kw) - vertical.vertical_force(rho - h, **kw)) / (
        2 * h
    )
    assert slope == pytest.approx(CZ, rel=1e-7)  # finite difference, not tangent_stiffness
    assert vertical.tangent_stiffness(rho, **kw) == pytest.approx(CZ, rel=1e-12)


def test_deflection_at_load_inverts_the_force() -> None:
    kw = {"unloaded_radius": R0, "nominal_load": FZ0, "vertical_stiffness": CZ, "q_fz2": QFZ2}
    loads = np.linspace(0.0, 3 * FZ0, 13)
    rho = vertical.deflection_at_load(loads, **kw, factor=1.1)
    np.testing.assert_allclose(
        vertical.vertical_force(rho, **kw, factor=1.1), loads, rtol=1e-12, atol=1e-9
    )


def test_pressure_scales_the_force_by_one_plus_pfz1_dpi() -> None:
    f = vertical.correction_factor(pressure=1.1 * 2.6e5, nominal_pressure=2.6e5, pfz1=PFZ1)
    assert f == pytest.approx(1 + PFZ1 * 0.1, rel=1e-14)
    kw = {"unloaded_radius": R0, "nominal_load": FZ0, "vertical_stiffness": CZ, "q_fz2": QFZ2}
    assert vertical.vertical_force(0.02, **kw, factor=f) / vertical.vertical_force(0.02, **kw) == (
        pytest.approx(1 + PFZ1 * 0.1, rel=1e-14)
    )


def test_speed_and_forces_in_the_correction_factor() -> None:
    speed = {"spin": 50.0, "reference_speed": 16.6, "unloaded_radius": R0, "q_v2": 0.02184794}
    f = vertical.correction_factor(**speed, fx=1000.0, q_fcx=-0.13, nominal_load=FZ0)
    assert f == pytest.approx(1 + 0.02184794 * 50 * R0 / 16.6 - (0.13 * 1000 / FZ0) ** 2)


def test_mf61_contact_patch_by_hand() -> None:
    derived = nominal_quantities(read_tir(SHIPPED["mf61"]))
    xi = FZ0 / (CZ * R0)  # INFLPRES = NOMPRES in the file: Cz as given
    assert derived["contact_length_at_nominal_load_m"] == pytest.approx(
        2 * R0 * (QRA2 * xi + QRA1 * math.sqrt(xi)), rel=1e-13
    )
    assert derived["contact_width_at_nominal_load_m"] == pytest.approx(
        2 * W * (QRB2 * xi + QRB1 * xi ** (1 / 3)), rel=1e-13
    )
    assert derived["vertical_stiffness_N_m"] == pytest.approx(CZ, rel=1e-12)


def test_mf61_at_another_inflation_pressure(tmp_path: Path) -> None:
    tir = read_tir(SHIPPED["mf61"])
    tir.sections["OPERATING_CONDITIONS"]["INFLPRES"] = 3.0e5  # NOMPRES 2.6e5
    derived = nominal_quantities(read_tir(write_tir(tir, tmp_path / "p.tir")))
    cz = CZ * (1 + PFZ1 * (3.0e5 - 2.6e5) / 2.6e5)
    xi = FZ0 / (cz * R0)
    assert derived["contact_length_at_nominal_load_m"] == pytest.approx(
        2 * R0 * (QRA2 * xi + QRA1 * math.sqrt(xi)), rel=1e-13
    )


def test_fed_linear_spring_and_measured_table_by_hand() -> None:
    derived = nominal_quantities(read_tir(SHIPPED["fed_60psi"]))
    assert derived["deflection_at_nominal_load_m"] == pytest.approx(21674 / 5.6519e5, rel=1e-14)
    assert derived["vertical_stiffness_N_m"] == pytest.approx(5.6519e5, rel=1e-14)
    # the table: between (0.040 m, 21124.160 N) and (0.045 m, 24269.190 N)
    by_hand = 0.040 + 0.005 * (21674 - 21124.160) / (24269.190 - 21124.160)
    assert derived["curve_deflection_at_nominal_load_m"] == pytest.approx(by_hand, rel=1e-13)
    assert derived["contact_length_at_nominal_load_m"] is None
    assert any("contact length" in n for n in derived["notes"])


def test_fed_parameters_are_the_files() -> None:
    params = vertical_parameters(read_tir(SHIPPED["fed_95psi"]))
    assert params == {
        **{"unloaded_radius": 0.499, "nominal_load": 29912.0, "vertical_stiffness": 848550.0},
        **{"q_fz2": 0.0, "q_fz1": 0.0, "factor": 1.0},
    }


def test_mf52_contact_length_by_hand() -> None:
    a = patch.half_length_52(2000.0, unloaded_radius=0.3, nominal_load=4000.0, q_a1=0.6, q_a2=1.2)
    assert a == pytest.approx(0.3 * (1.2 * 0.5 + 0.6 * math.sqrt(0.5)), rel=1e-15)


def test_rigid_ring_stiffnesses_by_hand() -> None:
    derived = nominal_quantities(read_tir(SHIPPED["mf62"]))
    assert derived["belt_translation_stiffness_N_m"] == pytest.approx(7 * (2 * math.pi * 80) ** 2)
    assert derived["belt_windup_stiffness_N_m_per_rad"] == pytest.approx(
        0.6 * (2 * math.pi * 70) ** 2
    )
    k = ring.ring_stiffness(80.0, 7.0)
    assert ring.ring_frequency(k, 7.0) == pytest.approx(80.0, rel=1e-14)
    assert ring.ring_damping(0.04, 80.0, 7.0) == pytest.approx(2 * 0.04 * math.sqrt(k * 7.0))


def test_mf_formulas_refuse_bad_input() -> None:
    with pytest.raises(ParameterError, match="Q_FZ2"):
        vertical.q_fz1_from_stiffness(CZ, R0, FZ0, q_fz2=1e6)
    kw = {"unloaded_radius": 0.3, "nominal_load": 4000.0, "vertical_stiffness": 2e5, "q_fz2": -20.0}
    peak = 4000.0 * (15.0**2 + 80.0) / 80.0  # Fz0 q1^2 / (-4 q2), q1^2 = 15^2 - 4 q2
    assert vertical.deflection_at_load(0.999 * peak, **kw) > 0
    with pytest.raises(ParameterError, match="peak"):
        vertical.deflection_at_load(1.001 * peak, **kw)
    with pytest.raises(ParameterError, match="deflection"):
        vertical.vertical_force(-0.01, **kw)
    with pytest.raises(ParameterError, match="NOMPRES"):
        vertical.correction_factor(pressure=2e5)


# ------------------------------------------------------------------------------------- CLI


def test_cli_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tir", "mf61", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["sections"]["VERTICAL"]["VERTICAL_STIFFNESS"] == 322913.0
    assert out["sections"]["DIMENSION"]["UNLOADED_RADIUS"] == 0.393581
    assert set(out["derived"]) >= {
        "vertical_stiffness_N_m",
        "nominal_load_N",
        "deflection_at_nominal_load_m",
        "contact_length_at_nominal_load_m",
        "contact_width_at_nominal_load_m",
    }
    assert out["derived"]["nominal_load_N"] == 6752.0


def test_cli_json_tables_as_columns(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tir", "fed_60psi", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    curve = out["sections"]["DEFLECTION_LOAD_CURVE"]
    assert len(curve["pen"]) == 21 and curve["fz"][-1] == 54758.0
    assert len(out["sections"]["SHAPE"]["rows"]) == 10
    assert out["derived"]["contact_length_at_nominal_load_m"] is None


def test_cli_refuses_a_malformed_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.tir"
    bad.write_text("[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS 2e5\n")
    assert main(["tir", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "line 3" in err and err.count("\n") == 1
