"""``tireshell rolling``: the steady rolling contact at the command line, in SI and named errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.cli import main

BAND = [
    "--radius", "0.3m", "--thickness", "12mm", "--width", "150mm", "--modulus", "200MPa",
    "--density", "1200kg/m**3", "--foundation-modulus", "360kPa",
]  # fmt: skip
A, H, B, E, RHO, k = 0.3, 0.012, 0.15, 2.0e8, 1200.0, 3.6e5


def status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def run_json(capsys: pytest.CaptureFixture[str], command: str, *argv: str) -> dict:
    code = main([command, *argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def test_json_keys_and_the_power_balance(capsys):
    out = run_json(
        capsys, "rolling", *BAND, "--damping", "2kPa*s", "--speed", "40km/h",
        "--deflection", "25mm",
    )  # fmt: skip
    for key in (
        "load_N", "horizontal_load_N", "rolling_resistance_coefficient", "zones_rad",
        "pressure_centroid_m", "dissipated_power_W", "critical_speed_m_s", "solve_seconds",
    ):  # fmt: skip
        assert key in out
    assert out["horizontal_load_N"] < 0.0 < out["load_N"]
    assert out["rolling_resistance_coefficient"] == pytest.approx(
        -out["horizontal_load_N"] / out["load_N"], rel=1e-12
    )
    assert out["pressure_centroid_m"] > 0.0  # the pressure leans forward
    # the exact discrete identity in watts, and -F_x V to the order of the linear theory
    assert out["pressure_power_W"] == pytest.approx(out["dissipated_power_W"], rel=1e-9)
    beta = max(abs(t) for zone in out["zones_rad"] for t in zone)
    balance = out["horizontal_power_W"] * (1 - 0.025 / A)
    assert balance == pytest.approx(out["dissipated_power_W"], rel=2 * beta**2)


def test_at_rest_it_is_the_contact_command(capsys):
    K = 12 * (k / E) * (A / H) ** 3
    rolling = run_json(
        capsys, "rolling", *BAND[:-2], "--K", repr(K), "--speed", "0", "--deflection", "25mm"
    )
    contact = run_json(
        capsys, "contact", "--radius", "0.3m", "--deflection", "25mm", "--K", repr(K),
        "--width", "150mm", "--thickness", "12mm", "--modulus", "200MPa",
    )  # fmt: skip
    for key in ("load_N", "zones_rad", "patch_length_m", "line_loads", "regime"):
        assert rolling[key] == contact[key]
    assert rolling["horizontal_load_N"] == 0.0
    assert rolling["dissipated_power_W"] == 0.0


def test_rolling_resistance_from_the_damping_alone(capsys):
    # the groups carry c and V only through D = 12 c V a^2/(E h^3): doubling c at half the
    # speed, with no inertia (density as small as allowed), gives the same contact
    slow = run_json(
        capsys, "rolling", *BAND[:-4], "--density", "1e-9kg/m**3", *BAND[-2:],
        "--damping", "4kPa*s", "--speed", "5m/s", "--deflection", "25mm",
    )  # fmt: skip
    fast = run_json(
        capsys, "rolling", *BAND[:-4], "--density", "1e-9kg/m**3", *BAND[-2:],
        "--damping", "2kPa*s", "--speed", "10m/s", "--deflection", "25mm",
    )  # fmt: skip
    assert slow["rolling_resistance_coefficient"] == pytest.approx(
        fast["rolling_resistance_coefficient"], rel=1e-9
    )
    # the damper's power goes with V^2 c: twice as much at twice the speed and half the c
    assert fast["dissipated_power_W"] == pytest.approx(2 * slow["dissipated_power_W"], rel=1e-9)


def test_at_or_above_the_standing_wave_speed_the_speed_is_refused(capsys):
    out = run_json(capsys, "rolling", *BAND, "--speed", "1", "--deflection", "25mm")
    critical = out["critical_speed_m_s"]
    code = status(["rolling", *BAND, "--speed", repr(critical * 1.0001), "--deflection", "25mm"])
    err = capsys.readouterr().err
    assert code == 2
    assert "--speed" in err and f"{critical:.6g} m/s" in err and "standing-wave" in err


@pytest.mark.parametrize(
    ("option", "value", "named"),
    [
        ("--damping", "-1Pa*s", "--damping"),
        ("--density", "-1kg/m**3", "--density"),
        ("--pressure", "-1psi", "--pressure"),
        ("--speed", "-1m/s", "--speed"),
    ],
)
def test_bad_input_is_named(capsys, option, value, named):
    argv = ["rolling", *BAND, "--speed", "10m/s", "--deflection", "25mm"]
    if option in argv:
        argv[argv.index(option) + 1] = value
    else:
        argv += [option, value]
    assert status(argv) == 2
    err = capsys.readouterr().err
    assert named in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_the_drum_and_the_plots(capsys, tmp_path):
    plot, sweep = tmp_path / "p.png", tmp_path / "s.svg"
    out = run_json(
        capsys, "rolling", *BAND, "--damping", "2kPa*s", "--speed", "30km/h",
        "--deflection", "25mm", "--surface", "drum", "--drum-radius", "0.854m",
        "--plot", str(plot), "--speed-plot", str(sweep),
    )  # fmt: skip
    assert out["surface"] == {"type": "drum", "drum_radius_m": 0.854}
    assert plot.stat().st_size > 0 and sweep.stat().st_size > 0
    assert out["plots"] == [str(plot), str(sweep)]
    start, end = out["zones_rad"][0]
    assert end > -start  # the contact moves forward


def test_text_output_in_engineering_units(capsys):
    code = main(["rolling", *BAND, "--damping", "2kPa*s", "--speed", "40km/h", "--deflection",
                 "1in"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0
    assert "km/h" in out and " W (" in out and "lbf" in out
    assert np.isfinite(float(out.split("rolling resistance f_r")[1].split()[0]))


def test_tread_options_and_their_errors(capsys):
    out = run_json(
        capsys, "rolling", *BAND, "--damping", "2kPa*s", "--speed", "40km/h",
        "--deflection", "25mm", "--tread-stiffness", "200MPa/m",
    )  # fmt: skip
    c = E * H**3 / (12 * A**4 * 2e8)
    assert out["tread_compliance_c"] == pytest.approx(c, rel=1e-12)
    assert out["line_loads"] == []
    code = status(["rolling", *BAND, "--speed", "1", "--deflection", "25mm",
                   "--tread-compliance", "-1"])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and "--tread-compliance" in err


@pytest.mark.parametrize("command", ["rolling", "modes"])
def test_a_band_far_outside_the_thin_ring_is_refused_at_once(capsys, command):
    # h = 1e-30 in makes K ~ 1e92: the standing-wave scan over ~K^(1/4) orders would never
    # end; the groups are checked first and the error names the options that set them
    argv = [command, *BAND, "--speed", "20m/s"]
    argv[argv.index("--thickness") + 1] = "1e-30in"
    if command == "rolling":
        argv += ["--deflection", "10mm"]
    assert status(argv) == 2
    err = capsys.readouterr().err
    assert "--foundation-modulus" in err and "K = 12 (k/E) (a/h)^3" in err and "--thickness" in err
