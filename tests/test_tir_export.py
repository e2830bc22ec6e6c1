"""A tire's band as MF parameters (issue 9, point 5): fit -> export -> read -> evaluate gives the
band's own stiffness and contact length at FNOMIN; the rigid-ring frequencies are the band's
modes; a merge keeps the other sections; the command's errors are named."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.band.tire import Tire
from tireshell.cli import main
from tireshell.dynamics.modes import natural_frequencies
from tireshell.fitting.mftyre import StaticBand
from tireshell.io.tir import read_tir, shipped_files, write_tir
from tireshell.io.tir_band import tire_to_tir
from tireshell.io.tir_model import nominal_quantities
from tireshell.io.tirefile import write_tire

TIRE = Tire(name="test", radius=0.35, width=0.2, K=336.0, load_scale=300.0)
FNOMIN = 5000.0


def test_export_read_evaluate_gives_the_band_back(tmp_path):
    path = tmp_path / "band.tir"
    write_tir(tire_to_tir(TIRE, FNOMIN), path)
    mf = nominal_quantities(read_tir(path))
    band = StaticBand(0.35, 336.0, load_scale=300.0)
    h = band.deflection(FNOMIN)
    assert mf["vertical_stiffness_N_m"] == pytest.approx(band.stiffness(FNOMIN), rel=1e-3)
    assert mf["contact_length_at_nominal_load_m"] == pytest.approx(band.patch_length(h), rel=1e-3)


def test_the_rigid_ring_frequencies_are_the_band_modes():
    tire = Tire(
        name="ring", radius=0.3, width=0.18, thickness=0.01, modulus=2e8, density=1100.0,
        foundation_modulus=5e5, tangential_foundation_modulus=1e5,
    )  # fmt: skip
    tir = tire_to_tir(tire, 4000.0)
    f = natural_frequencies(
        np.array([0, 1]), radius=0.3, thickness=0.01, modulus=2e8, density=1100.0,
        foundation_modulus=5e5, tangential_modulus=1e5, model="inextensible",
    )  # fmt: skip
    assert tir.sections["STRUCTURAL"]["FREQ_LONG"] == pytest.approx(f[1], rel=1e-12)
    assert tir.sections["STRUCTURAL"]["FREQ_WINDUP"] == pytest.approx(f[0], rel=1e-12)
    mass = 2 * np.pi * 0.3 * 0.18 * 0.01 * 1100.0
    assert tir.sections["INERTIA"]["BELT_MASS"] == pytest.approx(mass, rel=1e-12)
    assert tir.sections["INERTIA"]["BELT_IYY"] == pytest.approx(mass * 0.09, rel=1e-12)


def test_merge_keeps_the_other_sections(tmp_path):
    base = read_tir(shipped_files()["mf61"])
    lateral = dict(base.sections["LATERAL_COEFFICIENTS"])
    merged = tire_to_tir(TIRE, FNOMIN, base)
    path = tmp_path / "merged.tir"
    write_tir(merged, path)
    back = read_tir(path)
    assert back.sections["LATERAL_COEFFICIENTS"] == lateral
    assert back.value("VERTICAL_STIFFNESS") == pytest.approx(
        StaticBand(0.35, 336.0, load_scale=300.0).stiffness(FNOMIN), rel=1e-9
    )


def test_the_command(tmp_path, capsys):
    tire_path, out = tmp_path / "t.toml", tmp_path / "t.tir"
    write_tire(TIRE, tire_path)
    code = main(["export-tir", "--tire", str(tire_path), "--out", str(out),
                 "--nominal-load", "5kN", "--json"])  # fmt: skip
    payload = json.loads(capsys.readouterr().out)
    assert code == 0 and out.is_file()
    assert payload["sections"]["VERTICAL"]["FNOMIN"] == 5000.0
    assert read_tir(out).value("Q_RA1") == pytest.approx(
        payload["sections"]["CONTACT_PATCH"]["Q_RA1"]
    )
    for argv, named in (
        (["--out", str(tmp_path / "x.txt"), "--nominal-load", "5kN"], "--out"),
        (["--out", str(tmp_path / "y.tir")], "--nominal-load"),
    ):
        assert main(["export-tir", "--tire", str(tire_path), *argv]) == 2
        assert named in capsys.readouterr().err


def test_pfz1_is_the_band_stiffness_growth_with_pressure():
    # one band at p_i = 2e5 Pa: S = p a b/Lambda and k(p) = k_i + 0.5 (p - p_i); the exported
    # PFZ1 is the least-squares slope of Cz(p)/Cz(p_i) - 1 over 0.8-1.2 p_i, checked against
    # stiffnesses of bands built here from the same relations
    a, b, scale, p_i, k_i = 0.35, 0.2, 300.0, 2.0e5, 6.0e5
    K, S = k_i * a * b / scale, p_i * a * b / scale
    tire = Tire(name="p", radius=a, width=b, K=K, S=S, load_scale=scale, inflation_pressure=p_i,
                foundation_pressure_slope=0.5)  # fmt: skip
    pfz1 = tire_to_tir(tire, FNOMIN).sections["VERTICAL"]["PFZ1"]
    ps = np.array([0.8, 1.0, 1.2]) * p_i
    cz = [
        StaticBand(a, (k_i + 0.5 * (p - p_i)) * a * b / scale, p * a * b / scale,
                   load_scale=scale).stiffness(FNOMIN)
        for p in ps
    ]  # fmt: skip
    # Cz(p) = Cz(p_i) (1 + PFZ1 (p - p_i)/p_i): the line through (x, Cz) has slope Cz(p_i) PFZ1
    slope, intercept = np.polyfit((ps - p_i) / p_i, np.array(cz), 1)
    expected = slope / intercept
    assert pfz1 == pytest.approx(expected, rel=1e-6)
    assert pfz1 > 0.0  # the tension and the air stiffen the tire
