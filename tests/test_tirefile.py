"""The tire record, its TOML file and ``--tire FILE`` on the commands.

Checked against: the closed forms of the groups (Eq. 17, ``S = 12 p_i a^3/(E h^3)``, the load
scale by its two routes), unit factors written out by hand (inch, psi from the pound-force),
write -> read identity on random tires, and the JSON of each command with the same values
spelled out as options.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from tireshell.band.tire import Tire
from tireshell.cli import main
from tireshell.cli.parser import build_parser
from tireshell.common.errors import ParameterError
from tireshell.io.files import all_or_nothing
from tireshell.io.tirefile import LAYOUT, read_tire, write_tire

ROOT = Path(__file__).resolve().parents[1]
PASSENGER = ROOT / "examples" / "passenger.toml"
#: The README's passenger-car band, spelled out as options.
A, B, H, E, RHO, K_F, K_T, P_I = 0.316, 0.19, 0.01, 150e6, 1100.0, 600e3, 150e3, 220e3
BAND = [
    "--radius", "316mm", "--thickness", "10mm", "--width", "190mm", "--modulus", "150MPa",
    "--density", "1100", "--foundation-modulus", "600kPa", "--pressure", "220kPa",
]  # fmt: skip
INCH = 0.0254
PSI = 4.4482216152605 / INCH**2  # a pound-force per square inch [Pa]


def k_ratio(a: float, h: float, e: float, k: float) -> float:
    """Eq. (17), written out."""
    return 12.0 * (k / e) * (a / h) ** 3


# ------------------------------------------------------------------------- the record


def test_groups_from_the_dimensions_are_the_closed_forms():
    tire = read_tire(PASSENGER)
    assert tire.K_value() == pytest.approx(k_ratio(A, H, E, K_F), rel=1e-14)
    assert tire.S_value() == pytest.approx(12 * P_I * A**3 / (E * H**3), rel=1e-14)
    assert tire.load_scale_value() == pytest.approx(B * E * H**3 / (12 * A**2), rel=1e-14)
    # the load scale by the foundation route, b k a/K (Eq. 17), is the same force
    by_k = Tire(radius=A, width=B, foundation_modulus=K_F, K=tire.K_value())
    assert by_k.load_scale_value() == pytest.approx(tire.load_scale_value(), rel=1e-13)
    assert tire.band_parameters().K == pytest.approx(tire.K_value(), rel=1e-15)
    assert Tire().S_value() == 0.0 and Tire().tread_compliance_value() == 0.0


def test_groups_given_without_dimensions():
    tire = Tire(K=336.0, S=2.0, load_scale=266.9, radius=0.3665)
    assert (tire.K_value(), tire.S_value(), tire.load_scale_value()) == (336.0, 2.0, 266.9)
    assert tire.band_parameters().K == 336.0
    with pytest.raises(ParameterError, match=r"^K = None"):
        Tire(radius=A).K_value()
    with pytest.raises(ParameterError, match=r"^S = None"):
        Tire(inflation_pressure=P_I).S_value()
    with pytest.raises(ParameterError, match=r"^load_scale = None"):
        Tire(radius=A, width=B).load_scale_value()


@pytest.mark.parametrize(
    ("extra", "name"),
    [
        ({"K": k_ratio(A, H, E, K_F) * (1 + 1e-7)}, "K"),
        ({"inflation_pressure": P_I, "S": 12 * P_I * A**3 / (E * H**3) * (1 - 1e-7)}, "S"),
        ({"width": B, "load_scale": B * E * H**3 / (12 * A**2) * 1.001}, "load_scale"),
        ({"tread_stiffness": 2e8, "tread_compliance": 1e-3}, "tread_compliance"),
    ],
)
def test_a_group_the_dimensions_contradict_is_refused(extra, name):
    dims = {"radius": A, "thickness": H, "modulus": E, "foundation_modulus": K_F}
    with pytest.raises(ParameterError, match=rf"^{name} = .* of the dimensions given"):
        Tire(**dims, **extra)


def test_a_group_the_dimensions_agree_with_is_kept():
    K = k_ratio(A, H, E, K_F) * (1 + 1e-12)
    tire = Tire(radius=A, thickness=H, modulus=E, foundation_modulus=K_F, K=K)
    assert tire.K_value() == K


@pytest.mark.parametrize(
    ("fields", "name"),
    [
        ({"radius": -1.0}, "radius"),
        ({"radius": 0.1, "thickness": 0.1}, "thickness"),
        ({"damping": -1.0}, "damping"),
        ({"density": True}, "density"),
        ({"S": math.nan}, "S"),
        ({"size": 205}, "size"),
        ({"fit": [1, 2]}, "fit"),
    ],
)
def test_bad_fields_are_named(fields, name):
    with pytest.raises(ParameterError, match=rf"^{name} "):
        Tire(**fields)


def test_the_foundation_grows_linearly_with_the_inflation():
    tire = Tire(foundation_modulus=K_F, inflation_pressure=P_I, foundation_pressure_slope=0.8)
    assert tire.foundation_modulus_at(P_I) == K_F
    assert tire.foundation_modulus_at(P_I + 5e4) == pytest.approx(K_F + 0.8 * 5e4, rel=1e-15)
    with pytest.raises(ParameterError, match=r"^pressure = .*k\(p\)"):
        tire.foundation_modulus_at(P_I - K_F / 0.8 - 1.0)
    with pytest.raises(ParameterError, match=r"^inflation_pressure"):
        Tire(foundation_modulus=K_F, foundation_pressure_slope=0.8).foundation_modulus_at(P_I)
    # without k the one K implies with the band, K E h^3/(12 a^3) (Eq. 17)
    by_K = Tire(K=500.0, radius=A, thickness=H, modulus=E)
    assert by_K.foundation_modulus_at(P_I) == pytest.approx(500 * E * H**3 / (12 * A**3))


# ------------------------------------------------------------------------- the file

positive = st.floats(1e-6, 1e9, allow_nan=False, allow_infinity=False)
maybe = st.none() | positive
fit_values = st.recursive(
    st.booleans() | st.integers(-(2**63), 2**63 - 1) | st.floats(allow_nan=False) | st.text(),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(), inner, max_size=3),
    max_leaves=8,
)


@given(
    name=st.text(),
    size=st.none() | st.text(),
    dims=st.fixed_dictionaries(
        {n: maybe for n in ("radius", "width", "thickness", "modulus", "density")}
    ),
    more=st.fixed_dictionaries(
        {
            n: maybe
            for n in (
                "inflation_pressure",
                "foundation_modulus",
                "tread_stiffness",
                "tread_compliance",
                "K",
                "S",
                "load_scale",
            )
        }
    ),
    zeros=st.fixed_dictionaries(
        {
            "foundation_pressure_slope": st.floats(-10, 10),
            "tangential_foundation_modulus": st.just(0.0) | positive,
            "damping": st.just(0.0) | positive,
        }
    ),
    fit=st.dictionaries(st.text(), fit_values, max_size=4),
)
def test_write_then_read_is_the_identity(tmp_path_factory, name, size, dims, more, zeros, fit):
    try:
        tire = Tire(name=name, size=size, fit=fit, **dims, **more, **zeros)
    except ParameterError:
        assume(False)  # a contradictory tire (K beside the band implying another): not one
    path = tmp_path_factory.mktemp("tire") / "tire.toml"
    write_tire(tire, path)
    assert read_tire(path) == tire


def test_the_file_is_si_numbers_under_a_unit_header(tmp_path):
    path = tmp_path / "tire.toml"
    write_tire(read_tire(PASSENGER), path)
    text = path.read_text(encoding="utf-8")
    header = [line for line in text.splitlines() if line.startswith("#")]
    for table, key, _, unit in LAYOUT.values():
        assert any(key in line and f"[{unit}]" in line for line in header), (table, key)
    assert "radius = 0.316\n" in text and "modulus = 150000000.0\n" in text


def test_units_in_the_file_are_honoured(tmp_path):
    path = tmp_path / "tire.toml"
    path.write_text(
        'inflation_pressure = "24psi"\n'
        '[band]\nradius = "14.4in"\nthickness = "0.3 in"\nmodulus = "1e6psi"\n'
        'density = "1.1g/cm**3"\n'
        '[foundation]\nmodulus = "30psi"\ndamping = "2kPa*s"\n'
        '[tread]\nstiffness = "1500psi/in"\n[groups]\nload_scale = "50lbf"\n',
        encoding="utf-8",
    )
    tire = read_tire(path)
    assert tire.inflation_pressure == pytest.approx(24 * PSI, rel=1e-12)
    assert tire.radius == pytest.approx(14.4 * INCH, rel=1e-14)
    assert tire.thickness == pytest.approx(0.3 * INCH, rel=1e-14)
    assert tire.modulus == pytest.approx(1e6 * PSI, rel=1e-12)
    assert tire.density == pytest.approx(1100.0, rel=1e-14)
    assert tire.foundation_modulus == pytest.approx(30 * PSI, rel=1e-12)
    assert tire.damping == pytest.approx(2000.0, rel=1e-14)
    assert tire.tread_stiffness == pytest.approx(1500 * PSI / INCH, rel=1e-12)
    assert tire.load_scale == pytest.approx(50 * 4.4482216152605, rel=1e-12)


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            '[band]\nradius = "3kg"\n',
            r"\[band\] radius = '3kg' is invalid: must be a unit of length",
        ),
        ("[band]\nradiu = 0.3\n", r"\[band\] radiu = 0.3 is invalid: must be a key of \[band\]"),
        ("[bands]\nradius = 0.3\n", r"bands = .* must be a key of the top level"),
        ("[band]\nradius = true\n", r"\[band\] radius = True is invalid: must be a number in SI"),
        ("[band]\nradius = [0.3]\n", r"\[band\] radius = .* must be a number in SI"),
        ("band = 3\n", r"band = 3 is invalid: must be a table \[band\]"),
        ("name = 3\n", r"name = 3 is invalid: must be a quoted text"),
        ("[groups]\nK = -336\n", r"\[groups\] K = -336.0 is invalid: must be > 0"),
        ("[groups]\nK = 1" + "0" * 400, r"\[groups\] K = 'an integer of 401 digits'"),
        ("[groups]\nK = 1" + "0" * 5000, r" = 'a value' is invalid: must be TOML that Python"),
        ("[band]\nradius = nan\n", r"\[band\] radius = nan is invalid: must be a finite"),
        (
            'name = "a"\n\n[band]\nradius 0.3\n',
            r"\(line 4\) = 'radius 0.3' is invalid: must be TOML",
        ),
        ("[band]\nradius = 0.3\nradius = 0.4\n", r"\(line 3\) = .* must be TOML"),
    ],
)
def test_bad_files_are_named_with_the_key_or_line(tmp_path, body, message):
    path = tmp_path / "tire.toml"
    path.write_text(body, encoding="utf-8")
    with pytest.raises(ParameterError, match=rf"^{path}.*{message}"):
        read_tire(path)


def test_a_file_that_is_not_text_is_refused(tmp_path):
    path = tmp_path / "tire.toml"
    path.write_bytes(b"\x00\x01binary")
    with pytest.raises(ParameterError, match="binary data"):
        read_tire(path)
    with pytest.raises(ParameterError, match="readable file"):
        read_tire(tmp_path / "missing.toml")


def test_writing_is_all_or_nothing(tmp_path):
    path = tmp_path / "tire.toml"
    with pytest.raises(RuntimeError), all_or_nothing():
        write_tire(Tire(radius=A), path)
        raise RuntimeError("a later failure of the command")
    assert not path.exists()
    with pytest.raises(ParameterError, match="existing folder"):
        write_tire(Tire(radius=A), tmp_path / "no" / "tire.toml")
    with pytest.raises(ParameterError, match=r"^fit = .*TOML values"):
        write_tire(Tire(fit={"bad": None}), path)
    assert not path.exists()


# ------------------------------------------------------------------------- --tire FILE


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict:
    code = main([*argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    payload = json.loads(out)
    payload.pop("solve_seconds", None)  # a timing, not a result
    return payload


def refused(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    try:
        code = main(list(argv))
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    return err.strip()


def same(a: object, b: object, rel: float = 1e-12) -> bool:
    """Equal, floats within ``rel`` (a K computed as the formula in the test differs from the
    library's product of powers in the last bits)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k], rel) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y, rel) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=rel, abs_tol=1e-300)
    return a == b


@pytest.fixture
def passenger(tmp_path: Path) -> str:
    return str(shutil.copy(PASSENGER, tmp_path / "passenger.toml"))


def test_the_report_model_leaves_the_files_tangential_foundation_unused(capsys, passenger):
    # the file describes the tire; the report model has no tangential foundation to use, so
    # it runs as if the file had none (a value typed on the command line is still refused)
    assert run_json(capsys, "modes", "--tire", passenger) == run_json(capsys, "modes", *BAND)
    err = refused(capsys, "modes", "--tire", passenger, "--tangential-foundation-modulus", "1kPa")
    assert err.startswith("tireshell modes: error: --tangential-foundation-modulus = 1kPa")


def test_modes_from_the_file_is_modes_spelled_out(capsys, passenger):
    by_file = run_json(capsys, "modes", "--tire", passenger, "--model", "inextensible")
    spelled = ["--tangential-foundation-modulus", "150kPa", "--model", "inextensible"]
    assert by_file == run_json(capsys, "modes", *BAND, *spelled)


def test_contact_from_the_file_has_K_from_eq17(capsys, passenger):
    by_file = run_json(capsys, "contact", "--tire", passenger, "--deflection", "20mm")
    K = k_ratio(A, H, E, K_F)
    dims = ["--radius", "316mm", "--width", "190mm", "--thickness", "10mm", "--modulus", "150MPa"]
    spelled = run_json(
        capsys, "contact", *dims, "--pressure", "220kPa", "--K", repr(K), "--deflection", "20mm"
    )
    assert same(by_file, spelled)
    assert by_file["load_N"] > 0  # the width, thickness and modulus came too


def test_rolling_from_the_file_is_rolling_spelled_out(capsys, passenger):
    run = ["--speed", "80km/h", "--deflection", "20mm", "--damping", "1.5kPa*s"]
    by_file = run_json(capsys, "rolling", "--tire", passenger, *run)
    assert by_file == run_json(capsys, "rolling", *BAND, *run)


def test_the_command_line_overrides_the_file(capsys, passenger):
    model = ["--model", "inextensible", "--tangential-foundation-modulus", "150kPa"]
    by_file = run_json(capsys, "modes", "--tire", passenger, "--pressure", "100kPa", *model[:2])
    spelled = [*BAND[:-2], "--pressure", "100kPa", *model]
    assert by_file == run_json(capsys, "modes", *spelled)
    # K follows the radius given: the file's foundation over the band as the options set it
    by_file = run_json(capsys, "contact", "--tire", passenger, "--deflection=20mm", "--radius=0.3")
    assert by_file["K"] == pytest.approx(k_ratio(0.3, H, E, K_F), rel=1e-13)
    assert by_file["radius_m"] == 0.3


def test_an_option_of_a_group_leaves_the_group_to_the_command_line(capsys, passenger, tmp_path):
    # --K given: the file's foundation modulus is not also set (modes takes exactly one)
    # (and the report model: no tangential foundation, the file's given back as 0)
    by_file = run_json(
        capsys, "modes", "--tire", passenger, "--K", "1000", "--tangential-foundation-modulus=0"
    )
    assert by_file == run_json(capsys, "modes", *BAND[:10], *BAND[12:], "--K", "1000")
    # --tension-group given: the file's pressure is not also set
    by_file = run_json(
        capsys, "contact", "--tire", passenger, "--deflection=20mm", "--tension-group=3"
    )
    assert by_file["tension_group_S"] == 3.0
    # the tread: a compliance in the file, a stiffness on the command line
    path = tmp_path / "tread.toml"
    path.write_text('[band]\nradius = "316mm"\n[groups]\nK = 1500\n[tread]\ncompliance = 1e-3\n')
    with_file = run_json(capsys, "contact", "--tire", str(path), "--deflection", "20mm")
    assert with_file["tread_compliance_c"] == 1e-3
    dims = ["--thickness", "10mm", "--modulus", "150MPa", "--tread-stiffness", "200MPa/m"]
    overridden = run_json(capsys, "contact", "--tire", str(path), "--deflection", "20mm", *dims)
    c = E * H**3 / (12 * A**4 * 2e8)
    assert overridden["tread_compliance_c"] == pytest.approx(c, rel=1e-13)


def test_groups_without_dimensions_set_K_and_the_tension_group(capsys, tmp_path):
    path = tmp_path / "fitted.toml"
    path.write_text('[band]\nradius = "14.43in"\n[groups]\nK = 336\nS = 2.5\n')
    by_file = run_json(capsys, "contact", "--tire", str(path), "--deflection", "1in")
    spelled = ["--radius", "14.43in", "--K", "336", "--tension-group", "2.5", "--deflection", "1in"]
    assert by_file == run_json(capsys, "contact", *spelled)
    assert run_json(capsys, "patch", "--tire", str(path), "--deflection", "1in")["K"] == 336


def test_the_file_never_fixes_what_a_command_fits(capsys, tmp_path):
    path = tmp_path / "tire.toml"
    path.write_text(
        '[band]\nradius = "14.43in"\nwidth = "6in"\nthickness = "0.3in"\nmodulus = "1e6psi"\n'
        "[groups]\nK = 100\n"
    )
    loads = str(ROOT / "examples" / "loads.csv")
    fitted = run_json(capsys, "calibrate-load", "--tire", str(path), "--data", loads)
    spelled = ["--radius", "14.43in", "--width", "6in", "--data", loads]
    assert fitted == run_json(capsys, "calibrate-load", *spelled)
    assert fitted["K"] != 100.0
    # calibrate takes --width only with --fit-tension-group: without it, not from the file
    one = ["--deflection", "1in", "--patch-length", "8in"]
    assert run_json(capsys, "calibrate", "--tire", str(path), *one)["K"] > 0


def test_the_joint_fit_takes_no_inflation_from_the_file(capsys, tmp_path):
    path = tmp_path / "tire.toml"
    path.write_text(
        'inflation_pressure = "24psi"\n[band]\nradius = "14.43in"\nwidth = "6in"\n'
        'thickness = "0.3in"\nmodulus = "1e6psi"\n'
    )
    data = ["--data", str(ROOT / "examples" / "inflated_footprints.csv")]
    loads = ["--fit-tension-group", "--loads", str(ROOT / "examples" / "inflated_loads.csv")]
    by_file = run_json(capsys, "calibrate", "--tire", str(path), *data, *loads)
    spelled = ["--radius", "14.43in", "--width", "6in", *data, *loads]
    assert by_file == run_json(capsys, "calibrate", *spelled)
    assert "inflation_pressure_Pa" in by_file  # the file's width came


def test_errors_about_a_value_from_the_file_name_the_file_and_key(capsys, passenger):
    path = Path(passenger)
    path.write_text(path.read_text().replace('"220kPa"', '"900MPa"'))
    err = refused(capsys, "modes", "--tire", passenger)
    assert err.startswith(
        f"tireshell modes: error: --pressure (from {passenger} inflation_pressure) = 900MPa "
        "(9e+08 Pa) is invalid"
    )
    path.write_text(path.read_text().replace('"900MPa"', '"220kPa"'))
    err = refused(capsys, "contact", "--tire", passenger, "--deflection", "1mm", "--radius", "1cm")
    assert f"--thickness (from {passenger} [band] thickness) = 10mm (0.01 m)" in err


def test_bad_files_on_the_command_line(capsys, tmp_path):
    path = tmp_path / "tire.toml"
    path.write_text('[band]\nradius = "3kg"\n')
    err = refused(capsys, "patch", "--tire", str(path), "--deflection", "1mm")
    assert err.startswith(f"tireshell patch: error: --tire {path} [band] radius = '3kg'")
    path.write_text("[band]\nradius = 0.3\n[groups\nK = 3\n")
    assert "(line 3)" in refused(capsys, "patch", "--tire", str(path), "--deflection", "1mm")
    err = refused(capsys, "patch", "--tire", str(tmp_path / "none.toml"), "--deflection", "1mm")
    assert err.startswith("tireshell patch: error: --tire = ")
    # a required option the file does not give is still required
    path.write_text("[groups]\nK = 336\n")
    assert "--radius" in refused(capsys, "patch", "--tire", str(path), "--deflection", "1mm")


def test_every_command_with_band_options_takes_a_tire_file():
    _, subparsers = build_parser()
    for name, p in subparsers.items():
        has_band = any(d in p.options for d in ("radius", "thickness", "K"))
        assert ("tire" in p.options) == has_band, name
