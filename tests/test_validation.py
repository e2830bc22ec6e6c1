"""Validation on public data (issue 9, point 6): the cases, a held-out prediction, the command."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.io.tir import shipped_files
from tireshell.io.validation import validate_case, validation_cases


def test_the_cases_of_the_shipped_files():
    names = [c.name for c in validation_cases()]
    assert "FED 335/65R22.5: 40 and 95 psi predict 70 psi" in names
    assert any(n.startswith("mf61: 0.8 and 1.2 NOMPRES") for n in names)
    assert any(n.startswith("fed_60psi: every other sample") for n in names)
    for case in validation_cases():  # nothing held out is also trained on
        if "every other" in case.name:
            assert not set(case.train.loads[0]) & set(case.test.loads[0])


def test_the_measured_fed_curve_is_predicted_between_its_points():
    # the report's band fitted to every other point of the measured 60 psi table predicts the
    # points between within 5 % rms (3.2 % on this machine): the README's figure
    case = next(c for c in validation_cases() if c.name.startswith("fed_60psi"))
    result = validate_case(case, "report")
    assert 0.0 < result["loads_relative_error"] < 0.05
    assert np.isfinite(result["loads_rms_error"])


def test_the_command(tmp_path, capsys):
    folder = tmp_path / "tir"
    folder.mkdir()
    shutil.copy(shipped_files()["mf61"], folder / "mf61.tir")
    code = main(["validate", "--data", str(folder), "--models", "report", "--json",
                 "--plot", str(tmp_path / "plots")])  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert {r["model"] for r in out["results"]} == {"report"}
    assert all("loads_relative_error" in r or "error" in r for r in out["results"])
    assert (tmp_path / "plots" / "loads.png").is_file()


@pytest.mark.parametrize("models", ["", "bogus", "report,nope"])
def test_bad_models_are_named(capsys, models):
    assert main(["validate", "--models", models]) == 2
    assert "--models" in capsys.readouterr().err
