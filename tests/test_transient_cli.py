"""``tireshell transient``: the cleat run's JSON, the band's modes, bad input named, no
partial output."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.dynamics.modes import natural_frequencies
from tireshell.dynamics.transient import TransientBand, dominant_frequency

BAND = ["--radius", "14.43in", "--thickness", "0.3in", "--width", "7in", "--modulus", "3e4psi",
        "--density", "1100kg/m^3", "--K", "336", "--deflection", "1in"]  # fmt: skip
CLEAT = ["--cleat-height", "10mm", "--cleat-width", "20mm", "--cleat-position", "200mm"]


def status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def test_the_cleat_run(tmp_path, capsys):
    out_csv = tmp_path / "run.csv"
    argv = ["transient", *BAND, "--damping", "200", "--speed", "40km/h", *CLEAT,
            "--duration", "0.05", "--dt", "2e-4", "--out", str(out_csv), "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    # issue 10: above the static load on the cleat, below it after, F_x of both signs
    assert out["peak_vertical_load_N"] > 1.1 * out["static_load_N"]
    assert out["min_vertical_load_N"] < 0.9 * out["static_load_N"]
    rows = np.loadtxt(out_csv, delimiter=",", skiprows=1)
    assert rows.shape == (out["steps"] + 1, 10)
    assert rows[:, 2].max() > 0.0 > rows[:, 2].min()
    assert out["steps"] == 250 and out["nodes"] == 4096
    assert out["realtime_factor"] == pytest.approx(out["simulated_seconds"] / out["solve_seconds"])


def test_the_time_scale_is_the_band_modes():
    # omega0 sqrt(Lhat(n)) against natural_frequencies, computed from the report's time scale
    b = TransientBand.of_band(0.3665, 0.0076, 2.07e8, 1100.0, 336.0)
    f = natural_frequencies(
        np.arange(4), radius=0.3665, thickness=0.0076, modulus=2.07e8, density=1100.0, K=336.0
    )
    lam = (np.arange(4) ** 2 - 1.0) ** 2 + 336.0
    assert np.allclose(b.omega0 * np.sqrt(lam) / (2 * np.pi), f, rtol=1e-12)


def test_the_dominant_frequency_of_a_known_signal():
    t = np.arange(0, 1.0, 1e-3)
    signal = 3.0 + np.sin(2 * np.pi * 37.0 * t) + 0.2 * np.sin(2 * np.pi * 120.0 * t)
    assert dominant_frequency(t, signal, 0.0) == pytest.approx(37.0, abs=1.0)


@pytest.mark.parametrize(
    ("extra", "named"),
    [
        (["--dt", "0"], "--dt"),
        (["--dt", "0.02"], "--dt"),
        (["--duration", "-1"], "--duration"),
        (["--speed", "2000m/s"], "--speed"),
        (["--rho-inf", "2"], "--rho-inf"),
    ],
)
def test_bad_input_is_named(tmp_path, capsys, extra, named):
    out_csv = tmp_path / "run.csv"
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.01", *extra,
            "--out", str(out_csv)]  # fmt: skip
    assert status(argv) == 2
    assert named in capsys.readouterr().err
    assert not out_csv.exists()


def test_a_profile_shorter_than_the_run_is_refused(tmp_path, capsys):
    profile = tmp_path / "road.csv"
    profile.write_text("x [m],elevation [mm]\n-0.5,0\n0.5,0\n")
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.5",
            "--profile", str(profile)]  # fmt: skip
    assert status(argv) == 2
    err = capsys.readouterr().err
    assert "--profile" in err and "travelled" in err


def test_a_quarter_car_starts_at_rest_and_rides_over_the_cleat(capsys):
    argv = ["transient", *BAND, "--damping", "200", "--speed", "40km/h", *CLEAT,
            "--duration", "0.03", "--dt", "2e-4", "--axle", "quarter-car",
            "--unsprung-mass", "10kg", "--suspension-stiffness", "20kN/m",
            "--suspension-damping", "1000N*s/m", "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    axle = out["axle"]
    # the sprung mass makes the car's weight the tire's load at the start: at rest there
    assert axle["weight_N"] == pytest.approx(axle["start_load_N"], rel=1e-12)
    assert axle["start_load_N"] == pytest.approx(out["static_load_N"], rel=1e-12)
    assert axle["sprung_mass_kg"] == pytest.approx(axle["start_load_N"] / 9.80665 - 10.0)
    # the cleat lifts the axle: the deflection against the level road falls
    assert out["min_deflection_m"] < 0.0254 - 1e-4
    assert out["max_deflection_m"] == pytest.approx(0.0254, abs=1e-6)


def test_a_prescribed_axle_follows_its_file(tmp_path, capsys):
    motion = tmp_path / "axle.csv"
    motion.write_text("time [ms],height [mm]\n0,0\n10,5\n20,0\n")
    argv = ["transient", *BAND, "--speed", "10km/h", "--duration", "0.03", "--dt", "5e-4",
            "--axle", "prescribed", "--axle-motion", str(motion), "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["min_deflection_m"] == pytest.approx(0.0254 - 0.005, abs=1e-12)
    assert out["axle"]["type"] == "prescribed" and out["axle"]["rows"] == 3
    # lifted by 5 mm the tire carries less (the static load curve), back after 20 ms
    assert out["min_vertical_load_N"] < 0.8 * out["static_load_N"]


@pytest.mark.parametrize(
    ("extra", "named"),
    [
        (["--axle", "quarter-car"], "--unsprung-mass"),
        (["--unsprung-mass", "10kg"], "--unsprung-mass"),
        (["--axle", "quarter-car", "--unsprung-mass", "500kg"], "--unsprung-mass"),
        (
            ["--axle", "quarter-car", "--unsprung-mass", "10kg", "--sprung-mass", "-1kg"],
            "--sprung-mass",
        ),
        (
            [
                "--axle",
                "quarter-car",
                "--unsprung-mass",
                "10kg",
                "--suspension-stiffness",
                "-5kN/m",
            ],
            "--suspension-stiffness",
        ),
        (["--axle", "prescribed"], "--axle-motion"),
        (["--axle", "prescribed", "--axle-motion", "missing.csv"], "--axle-motion"),
    ],
)
def test_bad_axle_input_is_named(capsys, extra, named):
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.01", *extra]
    assert status(argv) == 2
    assert named in capsys.readouterr().err


def test_an_axle_motion_with_falling_times_names_its_line(tmp_path, capsys):
    motion = tmp_path / "axle.csv"
    motion.write_text("time [s],height [mm]\n0,0\n0.02,1\n0.01,0\n")
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.01",
            "--axle", "prescribed", "--axle-motion", str(motion)]  # fmt: skip
    assert status(argv) == 2
    err = capsys.readouterr().err
    assert "--axle-motion" in err and "line 4" in err


def test_an_interrupted_run_leaves_no_file(tmp_path, capsys, monkeypatch):
    # Ctrl-C half way through the run (the progress callback raises KeyboardInterrupt, as
    # the signal would between two steps): exit status 130, no CSV, no plot
    import tireshell.cli.commands.transient as command

    real = command.run_transient

    def interrupted(*args, **kwargs):
        def progress(done: float) -> None:
            if done >= 0.5:
                raise KeyboardInterrupt

        kwargs["progress"] = progress
        return real(*args, **kwargs)

    monkeypatch.setattr(command, "run_transient", interrupted)
    out_csv, plot = tmp_path / "run.csv", tmp_path / "run.png"
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.02", "--dt", "1e-4",
            "--out", str(out_csv), "--plot", str(plot)]  # fmt: skip
    assert status(argv) == 130
    assert "interrupted" in capsys.readouterr().err.lower()
    assert not out_csv.exists() and not plot.exists()
    assert list(tmp_path.iterdir()) == []


def test_the_inextensible_band_rolls_over_the_cleat(capsys):
    argv = ["transient", *BAND, "--damping", "200", "--speed", "40km/h", *CLEAT,
            "--duration", "0.03", "--dt", "2e-4", "--tread-compliance", "1e-5",
            "--model", "inextensible", "--tangential-foundation-modulus", "30kPa",
            "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "inextensible"
    expected = natural_frequencies(
        np.arange(6), radius=0.3665, thickness=0.00762, modulus=2.0684e8, density=1100.0,
        K=336.0, tangential_modulus=3e4, model="inextensible",
    )  # fmt: skip
    assert np.allclose(out["mode_frequencies_Hz"], expected, rtol=1e-3)
    assert out["peak_vertical_load_N"] > 1.1 * out["static_load_N"]


def test_a_tangential_foundation_needs_the_inextensible_model(capsys):
    argv = ["transient", *BAND, "--speed", "10", "--duration", "0.01",
            "--tangential-foundation-modulus", "30kPa"]  # fmt: skip
    assert status(argv) == 2
    assert "--tangential-foundation-modulus" in capsys.readouterr().err


def test_the_axle_force_rings_at_the_band_translation_seen_from_the_axle(capsys):
    # only the n = 1 order of the band loads the hub (the foundation's resultant of any other
    # order is zero); from the axle at 40 km/h its mode of 20.7 Hz at rest splits into a
    # forward wave at 25.0 Hz and a backward one at 15.3 Hz: after the cleat the axle force's
    # spectrum peaks between them (to a bin of the window)
    argv = ["transient", *BAND, "--damping", "200", "--speed", "40km/h", *CLEAT,
            "--duration", "0.25", "--dt", "2e-4", "--tread-compliance", "1e-5",
            "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    waves = out["axle_frame_frequencies_Hz"]
    forward, backward = waves["forward"][1], waves["backward"][1]
    assert forward == pytest.approx(25.0, abs=0.1) and backward == pytest.approx(15.3, abs=0.1)
    bin_width = 1.0 / (out["simulated_seconds"] - 0.21 / (40 / 3.6))
    assert backward - bin_width <= out["dominant_frequency_Hz"] <= forward + bin_width
    assert out["mode_frequencies_Hz"][1] == pytest.approx(20.7, abs=0.1)


def test_a_tire_file_serves_both_models(capsys):
    # the file's tangential foundation is the inextensible model's; the report model, which
    # has none, leaves it unused instead of refusing the file
    from pathlib import Path

    tire = str(Path(__file__).resolve().parents[1] / "examples" / "passenger.toml")
    common = ["transient", "--tire", tire, "--deflection", "20mm", "--speed", "30km/h",
              "--duration", "0.004", "--dt", "2e-4", "--json"]  # fmt: skip
    frequencies = {}
    for model in ("report", "inextensible"):
        assert main([*common, "--model", model]) == 0
        frequencies[model] = json.loads(capsys.readouterr().out)["mode_frequencies_Hz"]
    expected = natural_frequencies(
        np.arange(6), radius=0.316, thickness=0.01, modulus=1.5e8, density=1100.0,
        foundation_modulus=6e5, pressure=2.2e5, tangential_modulus=1.5e5, model="inextensible",
    )  # fmt: skip
    assert np.allclose(frequencies["inextensible"], expected, rtol=1e-9)
    assert frequencies["report"] != frequencies["inextensible"]
