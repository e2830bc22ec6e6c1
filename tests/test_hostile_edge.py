"""Hostile input at the edge (issue 7): quantity text, data files, output paths, exit statuses.

Every case the fuzzing of issue 7 found at the command line is here, each now a clear one-line
error with status 2 (or the right answer).
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.io.units import si_factor, to_si
from tireshell.report.reference import INCH, PSI

LBF = 4.4482216152605  # [N], exact: 0.45359237 kg times standard gravity 9.80665 m/s^2


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("'5in'", "length"),  # quotes
        ("-", "length"),
        ("(", "length"),
        ("1/0in", "length"),  # arithmetic on numbers
        ("2**2**2**2**2in", "length"),  # a CPU-bound power tower
        ("10**400", "dimensionless"),
        ("５in", "length"),  # a full-width digit
        ("٣in", "length"),  # an Arabic-Indic digit
        ("∞", "length"),
        ("inf", "length"),
        ("nan", "dimensionless"),
        ("1e400", "dimensionless"),  # overflows a float
        ("1e-400in", "length"),  # would silently round to 0
        ("14,43in", "length"),  # a decimal comma
        ("3 36", "dimensionless"),  # an embedded space
        ("3 in in", "length"),
        ("3in 4", "length"),
        ("", "length"),
        ("in", "length"),
        ("3 ft + 2in", "length"),
        ("3*in", "length"),
        ("3in**9", "length"),  # powers are small integers
        ("3in**0.5", "length"),
        ("3degC", "length"),  # an offset unit is not a factor
        ("3foo", "length"),  # no such unit
        ("1km/h", "length"),  # a unit of another kind
        ("3 " + "m" * 80, "length"),  # longer than the grammar allows
        ("3__import__", "length"),  # names are unit names only, never evaluated
        ("3 pi", "dimensionless"),
    ],
)
def test_quantity_grammar_refuses(text, kind):
    with pytest.raises(ParameterError) as info:
        to_si(text, kind, "--radius")
    assert info.value.name == "--radius"
    assert info.value.value == text


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("14.43in", "length", 14.43 * INCH),
        ("366 mm", "length", 0.366),
        ("-1.5e-3m", "length", -1.5e-3),
        (".5in", "length", 0.5 * INCH),
        ("3e4psi", "pressure", 3e4 * PSI),
        ("3e4lbf/in**2", "pressure", 3e4 * PSI),  # the psi spelt out
        ("3e4lbf/in^2", "pressure", 3e4 * PSI),
        ("1500lbf/in", "stiffness", 1500 * LBF / INCH),
        ("260kN/m", "stiffness", 260e3),
        ("6%", "dimensionless", 0.06),
        ("2in/in", "dimensionless", 2.0),
        ("1e-320m", "length", 1e-320),  # subnormal but not rounded to 0
    ],
)
def test_quantity_grammar_accepts(text, kind, expected):
    assert to_si(text, kind, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("value", [None, "x", [1.0], True])
def test_to_si_refuses_other_types(value):
    with pytest.raises(ParameterError, match="radius"):
        to_si(value, "length", "radius")


@pytest.mark.parametrize(
    ("unit", "expected"), [("1/m", 1.0), ("1/in", 1 / INCH), ("N*m**-2", 1.0), ("-", 1.0)]
)
def test_header_units_use_the_same_grammar(unit, expected):
    assert si_factor(unit, None, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("unit", ["1/0", "in+1", "(in)", "in in", "2in", "__class__"])
def test_header_units_refuse_expressions(unit):
    with pytest.raises(ParameterError, match="unit of column"):
        si_factor(unit, None, "unit of column 'x'")


# ------------------------------------------------------------------------ the command line

CONTACT = ["contact", "--radius", "14.43in", "--deflection", "1in", "--K", "336"]
CURVE = ["load-deflection", "--radius", "14.43in", "--K", "336", "--max-deflection", "1in"]


def refused(capsys, argv, *names):
    """Run ``argv``; it must exit 2 with one line naming each of ``names``."""
    try:
        status = main(argv)
    except SystemExit as exc:  # the parser's own errors
        status = exc.code
    out, err = capsys.readouterr()
    assert status == 2, (out, err)
    assert out == ""
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("tireshell"), err
    for name in names:
        assert name in err, err
    return err.strip()


@pytest.mark.parametrize(
    ("option", "text"),
    [
        ("--deflection", "'5in'"),
        ("--deflection", "-"),
        ("--radius", "("),
        ("--radius", "14,43in"),  # read as 1443 in before
        ("--K", "3 36"),  # read as 108 before
        ("--K", "10**400"),
        ("--radius", "∞"),
        ("--radius", "５in"),
        ("--deflection", "1/0in"),
    ],
)
def test_quantity_options_refuse_what_is_not_one_number_and_a_unit(capsys, option, text):
    argv = list(CONTACT)
    if option in argv:
        argv[argv.index(option) + 1] = text
    err = refused(capsys, argv, option)
    assert repr(text) in err or text in err


@pytest.mark.parametrize(
    "text", ["2**2**2**2**2in", "9" * 70 + "in", "1e99999999999in", "1" + "0" * 60]
)
def test_no_quantity_text_makes_the_parser_compute(capsys, text):
    # a power tower was a CPU-bound hang from one argument; the grammar never evaluates
    import time

    start = time.perf_counter()
    refused(capsys, [*CONTACT, "--cleat-height", text, "--cleat-width", "2mm"], "--cleat-height")
    assert time.perf_counter() - start < 5.0  # generous: the refusal is immediate


@pytest.mark.parametrize(("option", "text"), [("--nodes", "４０９６"), ("--nodes", "4_096")])
def test_counts_are_ascii_digits(capsys, option, text):
    refused(capsys, [*CONTACT, option, text], option)


def test_error_shows_the_value_as_typed_with_its_si_value(capsys):
    argv = ["contact", "--radius", "14in", "--deflection", "30in", "--K", "336"]
    err = refused(capsys, argv, "--deflection", "30in", "0.762 m", "[m]")
    assert "'" not in err.split("=")[1].split("is invalid")[0]  # the text, not a repr


# ---------------------------------------------------------------------------- files in


def _profile(tmp_path, payload: bytes):
    path = tmp_path / "road.csv"
    path.write_bytes(payload)
    return str(path)


GOOD_PROFILE = "x [mm],elevation [mm]\n-400,0\n400,2\n"


@pytest.mark.parametrize(
    ("payload", "says"),
    [
        (GOOD_PROFILE.replace("2\n", "2\xe9\n").encode("latin-1"), "UTF-8"),
        (GOOD_PROFILE.encode("utf-16"), "binary"),
        (b"\x00\x01\x02\xff" * 100, "binary"),
        (b"", "row"),
        (b"x [mm],elevation [mm]\n-400,0\n400\n", "line 3"),
        (b"x [mm],elevation [mm]\n-400,0\n400,two\n", "line 3"),
        (b"x,elevation [mm]\n-400,0\n400,2\n", "unit"),
        (b"x [mm],elevation [1/0]\n-400,0\n400,2\n", "unit"),
    ],
)
def test_bad_data_files_are_refused_naming_the_file(capsys, tmp_path, payload, says):
    path = _profile(tmp_path, payload)
    refused(capsys, [*CONTACT, "--profile", path], path, says)


def test_a_bom_is_allowed(capsys, tmp_path):
    path = _profile(tmp_path, b"\xef\xbb\xbf" + GOOD_PROFILE.encode())
    assert main([*CONTACT, "--profile", path, "--nodes", "1024"]) == 0


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null", "/nonexistent/road.csv", "/tmp"])
def test_devices_folders_and_missing_files_are_refused(capsys, path):
    # /dev/zero hung, then ran out of memory, before
    refused(capsys, [*CONTACT, "--profile", path], "--profile", path)


def test_a_file_over_the_size_limit_is_refused_unread(capsys, tmp_path):
    from tireshell.io.tables import MAX_FILE_BYTES

    path = tmp_path / "big.csv"
    with open(path, "wb") as handle:  # sparse: no disk used
        handle.truncate(MAX_FILE_BYTES + 1)
    refused(capsys, [*CONTACT, "--profile", str(path)], str(path), "64 MiB")


def test_the_calibration_data_file_is_named_as_its_option(capsys, tmp_path):
    path = _profile(tmp_path, b"\xff\xfe\x00")
    refused(capsys, ["calibrate", "--radius", "14in", "--data", path], "--data", path)


# --------------------------------------------------------------------------- files out


def _listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


@pytest.mark.parametrize(
    ("option", "target"),
    [
        ("--out", "/proc/x.csv"),
        ("--out", "afile/sub.csv"),  # a file where a folder should be
        ("--out", "nofolder/x.csv"),
        ("--out", "a" * 300 + ".csv"),  # longer than the file system allows
        ("--plot", "adir.png"),  # a folder
        ("--plot", "/sys/p.svg"),
        ("--plot", "x.bmp"),
        ("--patch-plot", "/proc/p.png"),
    ],
)
def test_output_targets_are_checked_before_the_work(capsys, tmp_path, monkeypatch, option, target):
    pytest.importorskip("matplotlib")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    (tmp_path / "adir.png").mkdir()
    before = _listing(tmp_path)
    argv = [*CURVE, "--out", "curve.csv", option, target]
    if option == "--out":
        argv = [*CURVE, option, target]
    refused(capsys, argv, option)
    assert _listing(tmp_path) == before  # nothing written, no temporary file left


def test_a_failing_command_leaves_no_earlier_output(capsys, tmp_path, monkeypatch):
    # the plot fails after the CSV is written: before, curve.csv was left (or overwritten)
    pytest.importorskip("matplotlib")
    import tireshell.plots.curves

    def broken(*args, **kwargs):
        raise ParameterError("plot", "x", "a figure matplotlib can draw")

    monkeypatch.setattr(tireshell.plots.curves, "load_deflection_figure", broken)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "curve.csv").write_text("the previous curve")
    refused(capsys, [*CURVE, "--out", "curve.csv", "--plot", "p.svg"], "plot")
    assert _listing(tmp_path) == ["curve.csv"]
    assert (tmp_path / "curve.csv").read_text() == "the previous curve"


def test_ctrl_c_exits_130_and_leaves_nothing(capsys, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    import tireshell.plots.curves

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(tireshell.plots.curves, "load_deflection_figure", interrupted)
    monkeypatch.chdir(tmp_path)
    assert main([*CURVE, "--out", "curve.csv", "--plot", "p.svg"]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert _listing(tmp_path) == []


def test_figures_into_a_new_folder_leave_nothing_when_interrupted(capsys, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    import tireshell.plots.report_figures as figures

    def interrupted():
        raise KeyboardInterrupt

    monkeypatch.setattr(figures, "figure8", interrupted)
    monkeypatch.chdir(tmp_path)
    assert main(["figures", "--out", "new/figs"]) == 130
    assert _listing(tmp_path) == []  # figs 5 and 7, and the folders made for them, removed


def test_written_files_get_the_usual_permissions(capsys, tmp_path, monkeypatch):
    import os

    monkeypatch.chdir(tmp_path)
    old = os.umask(0o022)
    try:
        assert main([*CURVE, "--points", "3", "--out", "curve.csv"]) == 0
    finally:
        os.umask(old)
    assert (tmp_path / "curve.csv").stat().st_mode & 0o777 == 0o644


# ------------------------------------------------------------------- resources and statuses


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        ([*CURVE, "--points", "100000", "--out", "c.csv"], "--points"),
        ([*CURVE, "--points", "1", "--out", "c.csv"], "--points"),
        ([*CONTACT, "--nodes", "131072"], "--nodes"),
        ([*CONTACT, "--nodes", "1001"], "--nodes"),
    ],
)
def test_resource_limits_are_checked_up_front(capsys, tmp_path, monkeypatch, argv, option):
    monkeypatch.chdir(tmp_path)
    err = refused(capsys, argv, option)
    assert any(ch.isdigit() for ch in err.split("must be")[1])  # the limit is stated


def test_bare_command_prints_the_command_list(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    for command in ("patch", "contact", "load-deflection", "calibrate", "stress", "reproduce"):
        assert command in out


def test_quantity_options_state_their_units_in_the_help(capsys):
    with pytest.raises(SystemExit):
        main(["contact", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    for option in ("--radius", "--deflection", "--thickness", "--modulus"):
        help_text = out.split(option, 2)[2].split("--", 1)[0]  # the option's own entry
        assert "14.4in" in help_text or "24psi" in help_text, (option, help_text)


def test_a_closed_pipe_is_not_an_error(tmp_path):
    import subprocess
    import sys

    script = f"{sys.executable} -m tireshell.cli reproduce --out figs | head -1"
    done = subprocess.run(
        ["bash", "-o", "pipefail", "-c", script],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "Broken pipe" not in done.stderr and "Traceback" not in done.stderr


def test_a_non_finite_result_names_the_options(capsys):
    argv = [
        "stress",
        "--radius",
        "10in",
        "--thickness",
        "0.3in",
        "--modulus",
        "1e308psi",
        "--deflection",
        "1in",
    ]
    refused(capsys, argv, "--modulus")


def test_a_bug_is_one_line_and_status_70(capsys, monkeypatch):
    import tireshell.cli.commands.patch as patch

    def bug(args):
        raise TypeError("a bug")

    monkeypatch.setattr(patch, "run", bug)
    monkeypatch.delenv("TIRESHELL_TRACEBACK", raising=False)
    assert main(["patch", "--radius", "14in", "--deflection", "1in", "--K", "336"]) == 70
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "internal error (TypeError: a bug)" in err
    monkeypatch.setenv("TIRESHELL_TRACEBACK", "1")
    with pytest.raises(TypeError):
        main(["patch", "--radius", "14in", "--deflection", "1in", "--K", "336"])


def test_a_refused_row_is_named_by_its_line_even_after_blank_lines(capsys, tmp_path):
    # a footprint longer than the geometric chord on line 5 (blank lines 2 and 4 above it)
    path = tmp_path / "fp.csv"
    path.write_text("deflection [in],patch_length [in]\n\n0.75,6.5\n\n1.0,80.0\n1.25,9.2\n")
    refused(capsys, ["calibrate", "--radius", "14.43in", "--data", str(path)], "line 5", "chord")


def test_unknown_options_are_named_by_the_command(capsys):
    argv = ["patch", "--bogus", "1", "--radius", "13in", "--deflection", "1in", "--K", "336"]
    err = refused(capsys, argv, "--bogus")
    assert err.startswith("tireshell patch: error:")


@pytest.mark.parametrize("option", ["--data", "--profile"])
def test_an_empty_file_name_is_named_by_its_option(capsys, option):
    argv = ["calibrate-load", "--radius", "13in", "--data="]
    if option == "--profile":
        argv = [*CONTACT, "--profile="]
    refused(capsys, argv, f"{option} = ''")


# ------------------------------------------------------------- found by the 10,000-case fuzz


@pytest.mark.parametrize(
    ("argv", "names"),
    [
        (["contact", "--radius", "1.7976931348623157e308", "--deflection", "10mm", "--K", "8.64"],
         ["--radius", "1e+12"]),
        ([*CONTACT, "--drum-radius=1e-300"], ["--drum-radius", "1e-06"]),
        (["contact", "--radius", "254mm", "--deflection", "0.04", "--K", "336", "--width", "0.15",
          "--thickness=5e-324", "--modulus=10MPa"], ["--thickness", "underflows"]),
        (["calibrate-load", "--radius=13in", "--data=examples/loads.csv", "--width=5e-324"],
         ["--width", "overflows"]),
        (["figures", "--out", "N" * 300], ["--out", "too long"]),
        (["reproduce", "--out", "N" * 300], ["--out", "too long"]),
    ],
)  # fmt: skip
def test_extreme_values_found_by_fuzzing_are_refused(capsys, monkeypatch, tmp_path, argv, names):
    import shutil
    from pathlib import Path

    shutil.copytree(Path(__file__).resolve().parents[1] / "examples", tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    before = _listing(tmp_path)
    refused(capsys, argv, *names)
    assert _listing(tmp_path) == before


@pytest.mark.parametrize(
    ("command", "rows", "limit"),
    [
        ("calibrate", 10_001, "10000"),
        ("calibrate-exact", 501, "500"),
        ("calibrate-load", 501, "500"),
    ],
)
def test_fits_refuse_more_points_than_their_limit_up_front(capsys, tmp_path, command, rows, limit):
    # a 64 MiB data file holds millions of rows: a fit of them would run for hours
    import time

    h = np.linspace(0.5, 1.5, rows)
    path = tmp_path / "data.csv"
    if command == "calibrate-load":
        lines = [f"{x:.9f},{1000 * x:.9f}" for x in h]
        path.write_text("deflection [in],load [lbf]\n" + "\n".join(lines) + "\n")
        argv = ["calibrate-load", "--radius", "14.43in", "--data", str(path)]
    else:
        lines = [f"{x:.9f},{8 * x:.9f}" for x in h]
        path.write_text("deflection [in],patch_length [in]\n" + "\n".join(lines) + "\n")
        argv = ["calibrate", "--radius", "14.43in", "--data", str(path)]
        if command == "calibrate-exact":
            argv += ["--method", "exact"]
    start = time.perf_counter()
    refused(capsys, argv, "--data", limit)
    assert time.perf_counter() - start < 20.0  # refused before the fit (generous)
