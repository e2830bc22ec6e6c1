"""``tireshell modes``: units in, SI out, the same numbers as the library, errors named."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tireshell.cli import main

BAND = [
    "--radius", "300mm", "--thickness", "8mm", "--width", "180mm",
    "--modulus", "200MPa", "--density", "1.1g/cm**3",
]  # fmt: skip
A, H, B, E, RHO = 0.3, 0.008, 0.18, 2.0e8, 1100.0


def status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict:
    code = main(["modes", *argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def test_json_keys_and_the_rigid_translation(capsys):
    out = run_json(capsys, *BAND, "--foundation-modulus", "250kPa", "--max-order", "4")
    assert out["model"] == "report"
    assert [m["n"] for m in out["modes"]] == [0, 1, 2, 3, 4]
    # n = 1, radial inertia only: the band mass on the springs k/a per unit area
    f1 = np.sqrt(2.5e5 / (A * RHO * H)) / (2 * np.pi)
    assert out["modes"][1]["frequency_Hz"] == pytest.approx(f1, rel=1e-12)
    assert out["band_mass_kg"] == pytest.approx(2 * np.pi * A * B * H * RHO)
    assert isinstance(out["critical_order"], int)
    assert out["critical_speed_m_s"] > 0


def test_K_and_foundation_modulus_agree_by_eq17(capsys):
    k = 2.5e5
    K = 12 * (k / E) * (A / H) ** 3
    by_k = run_json(capsys, *BAND, "--foundation-modulus", str(k), "--model", "inextensible")
    by_K = run_json(capsys, *BAND, "--K", repr(K), "--model", "inextensible")
    for m1, m2 in zip(by_k["modes"], by_K["modes"], strict=True):
        assert m1["frequency_Hz"] == pytest.approx(m2["frequency_Hz"], rel=1e-12)
    assert by_k["critical_speed_m_s"] == pytest.approx(by_K["critical_speed_m_s"], rel=1e-12)


def test_free_ring_and_the_tangential_foundation(capsys):
    out = run_json(capsys, *BAND, "--K", "0", "--model", "inextensible", "--max-order", "3")
    hoppe = np.sqrt(E * H**2 / (12 * RHO * A**4) * 4 * 9 / 5) / (2 * np.pi)
    assert out["modes"][2]["frequency_Hz"] == pytest.approx(hoppe, rel=1e-12)
    kt = run_json(
        capsys, *BAND, "--K", "0", "--model", "inextensible",
        "--tangential-foundation-modulus", "40kPa",
    )  # fmt: skip
    rotation = np.sqrt(4.0e4 / (RHO * H * A)) / (2 * np.pi)  # the ring turning on k_t
    assert kt["modes"][0]["frequency_Hz"] == pytest.approx(rotation, rel=1e-12)


def test_speed_is_compared_with_the_critical_speed(capsys):
    base = [*BAND, "--foundation-modulus", "600kPa", "--pressure", "200kPa"]
    critical = run_json(capsys, *base)["critical_speed_m_s"]
    slow = run_json(capsys, *base, "--speed", f"{critical * 3.6 * 0.9}km/h")
    fast = run_json(capsys, *base, "--speed", f"{critical * 1.01}m/s")
    assert slow["below_critical"] is True and fast["below_critical"] is False
    assert slow["speed_m_s"] == pytest.approx(0.9 * critical)


def test_damping_ratio_of_the_translation(capsys):
    out = run_json(capsys, *BAND, "--foundation-modulus", "250kPa", "--damping", "2kPa*s")
    expected = (2.0e3 / A) / (2 * np.sqrt(2.5e5 / A * RHO * H))
    assert out["modes"][1]["damping_ratio"] == pytest.approx(expected, rel=1e-12)


def test_plot_is_written(capsys, tmp_path: Path):
    target = tmp_path / "modes.png"
    out = run_json(capsys, *BAND, "--K", "300", "--plot", str(target))
    assert out["plots"] == [str(target)]
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("model", ["report", "inextensible", "rotating"])
def test_shapes_plot_draws_modes_0_to_5(capsys, tmp_path: Path, model: str):
    target = tmp_path / "shapes.svg"
    speed = ["--speed", "10m/s"] if model == "rotating" else []
    out = run_json(
        capsys, *BAND, "--K", "300", "--model", model, *speed, "--shapes-plot", str(target)
    )
    assert out["plots"] == [str(target)]
    svg = target.read_text()
    assert all(f'id="shape-{n}"' in svg for n in range(6)) and 'id="shape-6"' not in svg


def test_text_output(capsys):
    assert main(["modes", *BAND, "--K", "300", "--max-order", "2"]) == 0
    text = capsys.readouterr().out
    assert "n = 2" in text and "standing-wave speed" in text


@pytest.mark.parametrize(
    "extra, option",
    [
        (["--K", "300", "--density", "-5"], "--density"),
        (["--K", "300", "--damping", "-1Pa*s"], "--damping"),
        (["--K", "300", "--pressure", "-1kPa"], "--pressure"),
        (["--K", "300", "--foundation-modulus", "1e5"], "--K"),
        ([], "--K"),
        (["--K", "300", "--model", "rolling"], "--model"),
        (["--K", "300", "--max-order", "2.5"], "--max-order"),
        (["--K", "300", "--speed", "-3m/s"], "--speed"),
        (["--K", "300", "--density", "3m"], "--density"),
        (["--K", "300", "--tangential-foundation-modulus", "1e4"], "--tangential"),
        (["--K", "300", "--plot", "x.txt"], "--plot"),
        (["--K", "300", "--shapes-plot", "x.txt"], "--shapes-plot"),
    ],
)
def test_bad_input_is_one_line_naming_the_option(capsys, extra, option):
    assert status(["modes", *BAND, *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert option in err and "Traceback" not in err and len(err.splitlines()) == 1


ROTATING = [
    *BAND, "--foundation-modulus", "600kPa", "--tangential-foundation-modulus", "150kPa",
    "--model", "rotating", "--max-order", "12",
]  # fmt: skip


def test_rotating_waves_and_the_standing_wave(capsys):
    still = run_json(capsys, *ROTATING[:-4], "--model", "inextensible", "--max-order", "12")
    full = run_json(capsys, *ROTATING, "--speed", "30m/s")
    assert full["critical_speed_m_s"] is None and full["critical_order"] is None
    # the rigid translation is not changed by the spin in the road frame
    assert full["modes"][1]["forward_Hz"] == pytest.approx(still["modes"][1]["frequency_Hz"])
    assert full["modes"][1]["backward_Hz"] == pytest.approx(still["modes"][1]["frequency_Hz"])
    none = run_json(capsys, *ROTATING, "--speed", "30m/s", "--tension-fraction", "0")
    v, n = none["critical_speed_m_s"], none["critical_order"]
    assert n >= 2
    # at the standing-wave speed the backward wave of that order stands still in the road frame
    at = run_json(capsys, *ROTATING, "--speed", repr(v), "--tension-fraction", "0")
    assert abs(at["modes"][n]["backward_Hz"]) < 1e-6 * at["modes"][n]["forward_Hz"]
    assert all(m["backward_Hz"] > 0 for m in at["modes"][2:] if m["n"] != n)


def test_rotating_needs_a_speed_and_a_fraction_in_range(capsys):
    assert status(["modes", *ROTATING]) == 2
    assert "--speed" in capsys.readouterr().err
    assert status(["modes", *ROTATING, "--speed", "1", "--tension-fraction", "1.5"]) == 2
    assert "--tension-fraction" in capsys.readouterr().err


def test_a_pressure_that_leaves_no_stiff_mode_is_named_as_the_option(capsys):
    from tireshell.cli import main

    argv = [
        "modes", "--radius", "316mm", "--thickness", "10mm", "--width", "190mm",
        "--modulus", "150MPa", "--density", "1100", "--foundation-modulus", "600kPa",
        "--pressure", "1e30psi",
    ]  # fmt: skip
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("tireshell modes: error: --pressure")
