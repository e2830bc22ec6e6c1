"""``tireshell response``: units in, SI out, the library's numbers, CSV and plot, errors named."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from tireshell.band.groups import foundation_ratio, load_scale
from tireshell.band.operator import BandOperator
from tireshell.cli import main
from tireshell.dynamics.modes import natural_frequencies

A, H, B, E, RHO, K_FOUND = 0.316, 0.01, 0.19, 1.5e8, 1100.0, 6.0e5
BAND = [
    "--radius", "316mm", "--thickness", "10mm", "--width", "190mm", "--modulus", "150MPa",
    "--density", "1.1g/cm**3", "--foundation-modulus", "600kPa",
]  # fmt: skip
RANGE = ["--f-min", "20Hz", "--f-max", "0.2kHz", "--points", "81"]


def status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict:
    code = main(["response", *argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def test_force_input_static_values_are_the_greens_function_and_the_whole_load(capsys):
    out = run_json(capsys, *BAND, *RANGE, "--damping", "300Pa*s", "--angle", "90deg")
    assert (out["model"], out["input"], out["points"]) == ("report", "force", 81)
    assert out["angle_rad"] == pytest.approx(np.pi / 2)
    assert (out["f_min_Hz"], out["f_max_Hz"]) == (20.0, 200.0)
    K = float(foundation_ratio(A, H, E, K_FOUND))
    green = BandOperator(K).green_function(np.array([0.0, np.pi / 2]))
    receptance = A * green / load_scale(A, B, thickness=H, modulus=E)  # [m/N]
    functions = out["transfer_functions"]
    assert functions["band_at_0"]["unit"] == "m/N"
    assert functions["band_at_0"]["static_m_per_N"] == pytest.approx(receptance[0], rel=1e-8)
    assert functions["band_at_angle"]["static_m_per_N"] == pytest.approx(
        receptance[1], abs=1e-8 * receptance[0]
    )
    assert functions["hub_force"]["unit"] == "N/N"
    assert functions["hub_force"]["static"] == pytest.approx(1.0, rel=1e-12)
    assert out["truncation_bound"] <= 1e-9 and out["orders"] > 100


def test_natural_frequencies_in_the_range_and_the_hub_peak(capsys):
    band = {"radius": A, "thickness": H, "modulus": E, "density": RHO}
    out = run_json(
        capsys, *BAND, "--f-min", "10Hz", "--f-max", "150Hz", "--points", "1001",
        "--model", "inextensible", "--tangential-foundation-modulus", "150kPa",
        "--damping", "20Pa*s",
    )  # fmt: skip
    listed = out["natural_frequencies"]
    n = np.array([m["n"] for m in listed])
    f = natural_frequencies(n, foundation_modulus=K_FOUND, tangential_modulus=1.5e5,
                            model="inextensible", **band)  # fmt: skip
    assert np.allclose([m["frequency_Hz"] for m in listed], f, rtol=1e-12)
    assert all(10.0 <= x <= 150.0 for x in f)
    assert [m["excited"] for m in listed] == [int(i) != 0 for i in n]  # n = 0 is the rotation
    f1 = listed[[int(i) for i in n].index(1)]["frequency_Hz"]
    step = np.log(150.0 / 10.0) / 1000  # the log spacing of the points
    peak = out["transfer_functions"]["hub_force"]["peak_frequency_Hz"]
    assert abs(np.log(peak / f1)) <= step


def test_displacement_input_is_the_band_following_the_hub(capsys):
    out = run_json(capsys, *BAND, *RANGE, "--input", "displacement", "--damping", "300")
    functions = out["transfer_functions"]
    assert functions["band_at_0"]["unit"] == "m/m"
    assert functions["band_at_0"]["static"] == pytest.approx(1.0, rel=1e-14)
    assert functions["band_at_angle"]["static"] == pytest.approx(-1.0)  # 180 degrees
    assert functions["hub_force"]["unit"] == "N/m"
    assert functions["hub_force"]["static_N_per_m"] == 0.0
    assert [m["excited"] for m in out["natural_frequencies"]] == [
        m["n"] == 1 for m in out["natural_frequencies"]
    ]
    assert out["orders"] == 1 and out["truncation_bound"] == 0.0


def test_csv_columns_units_and_values(capsys, tmp_path: Path):
    target = tmp_path / "response.csv"
    out = run_json(capsys, *BAND, *RANGE, "--damping", "300", "--out", str(target))
    assert out["out"] == str(target)
    rows = list(csv.reader(target.open()))
    head = rows[0]
    assert head[0] == "frequency [Hz]"
    for name, unit in (("band_at_0", "m/N"), ("band_at_angle", "m/N"), ("hub_force", "N/N")):
        for part, u in (("magnitude", unit), ("phase", "deg"), ("real", unit), ("imag", unit)):
            assert f"{name}_{part} [{u}]" in head
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (81, 13)
    assert np.allclose(data[:, 0], np.geomspace(20.0, 200.0, 81), rtol=1e-9)
    col = {h.split(" ")[0]: data[:, i] for i, h in enumerate(head)}
    h = col["hub_force_real"] + 1j * col["hub_force_imag"]
    assert np.allclose(col["hub_force_magnitude"], np.abs(h), rtol=1e-9)
    assert np.allclose(col["hub_force_phase"], np.degrees(np.angle(h)), atol=1e-7)
    peak = out["transfer_functions"]["band_at_0"]["peak_magnitude_m_per_N"]
    assert np.max(col["band_at_0_magnitude"]) == pytest.approx(peak, rel=1e-9)


def test_plot_is_written(capsys, tmp_path: Path):
    target = tmp_path / "bode.svg"
    out = run_json(capsys, *BAND, *RANGE, "--damping", "300", "--plot", str(target))
    assert out["plots"] == [str(target)]
    svg = target.read_text()
    assert all(f'id="{kind}-{name}"' in svg for kind in ("magnitude", "phase")
               for name in ("band_at_0", "band_at_angle", "hub_force"))  # fmt: skip


def test_text_output(capsys):
    assert main(["response", *BAND, *RANGE, "--damping", "300"]) == 0
    text = capsys.readouterr().out
    assert "hub_force" in text and "natural frequencies" in text and "modes summed" in text


def test_quantities_take_units(capsys):
    a = run_json(capsys, *BAND, "--f-min", "0.02kHz", "--f-max", "200", "--points", "5")
    b = run_json(capsys, *BAND, "--f-min", "20", "--f-max", "200Hz", "--points", "5")
    assert a == b


@pytest.mark.parametrize(
    "extra, option",
    [
        (["--f-min", "0"], "--f-min"),
        (["--f-min", "-5Hz"], "--f-min"),
        (["--f-min", "100Hz", "--f-max", "100Hz"], "--f-max"),
        (["--f-max", "3m"], "--f-max"),
        (["--damping", "-1Pa*s"], "--damping"),
        (["--points", "1"], "--points"),
        (["--angle", "3m"], "--angle"),
        (["--out", "x.txt"], "--out"),
        (["--plot", "x.txt"], "--plot"),
        (["--K", "300"], "--K"),
        (["--tangential-foundation-modulus", "1e4"], "--tangential"),
        (["--input", "velocity"], "--input"),
        (["--model", "rotating"], "--model"),
        (["--density", "-5"], "--density"),
        (["--pressure", "-1kPa"], "--pressure"),
    ],
)
def test_bad_input_is_one_line_naming_the_option(capsys, tmp_path: Path, extra, option):
    assert status(["response", *BAND, *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert option in err and "Traceback" not in err and len(err.splitlines()) == 1


def test_nothing_is_written_when_the_command_fails(capsys, tmp_path: Path):
    target = tmp_path / "r.csv"
    argv = ["response", *BAND, "--f-min", "10", "--f-max", "5", "--out", str(target)]
    assert status(argv) == 2
    assert not target.exists()


def test_a_frequency_range_beyond_the_modal_sum_is_refused_not_crashed(capsys):
    # a band of astronomic density puts 300 Hz at an order beyond any modal sum: the count of
    # orders must be refused before it is cast to an integer (it overflowed and crashed)
    argv = [
        "response", "--radius", "254mm", "--width", "0.15", "--thickness", "0.25in",
        "--modulus", "2e8", "--density", "1.7976931348623157e308",
        "--foundation-modulus", "165kPa", "--f-max=300Hz", "--model", "inextensible",
    ]  # fmt: skip
    try:
        code = main(argv)
    except SystemExit as exc:
        code = int(exc.code or 0)
    err = capsys.readouterr().err
    assert code == 2 and "--f-max" in err and "internal error" not in err
