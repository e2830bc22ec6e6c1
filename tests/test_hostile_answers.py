"""Answers that are right or refused (issue 7, point 6): the report method and calibration.

Each case of the issue is reproduced here and checked against something independent of the
code under test: the printed Eq. (16), the ring's Green's function as its Fourier series, the
exact contact solution, plane geometry, or the clear one-line error it must now give.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.contact.calibration import fit_load_scale
from tireshell.contact.criterion import drum_deflection_limit, solve_report
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.solve import contact_problem, solve_contact
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad
from tireshell.report import calibration as cal
from tireshell.report import criterion as crit
from tireshell.report import quintic, stresses
from tireshell.report.reference import INCH

A = 0.35  # band radius [m]


def series_G0(K: float, terms: int = 100_000) -> float:
    """The ring's deflection under a unit line load, ``(1/2 pi) sum_n 1/((n^2 - 1)^2 + K)``."""
    n = np.arange(1, terms + 1, dtype=float)
    return float((1.0 / (1.0 + K) + 2.0 * np.sum(1.0 / ((n * n - 1.0) ** 2 + K))) / (2 * np.pi))


def printed_pressure(r: float, K: float, theta: np.ndarray) -> np.ndarray:
    """The holding pressure as the report prints Eq. (16): ``(1 + K) - right-hand side``."""
    c, s2 = np.cos(theta), np.sin(theta) ** 2
    rhs = (1 - r) / c * (1 + K + 2 * (1 + s2) / c**2 + (5 + 18 * s2 + s2**2) / c**4)
    return (1 + K) - rhs


def cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    return lines[0]


def csv(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


# ------------------------------------------------------------ 1. point contact below Eq. 16


@pytest.mark.parametrize("surface", [FlatRoad(), Drum(1.0)])
def test_report_below_threshold_is_a_point_contact_with_the_green_function_load(surface):
    K = 336.0
    h = 0.7 * 7 * A / (K + 8)  # below the threshold 7a/(K + 8)
    sol = solve_contact(A, h, K, surface, method="report", nodes=512)
    assert sol.regime == "point"
    expected = (h / A) / series_G0(K)  # g(0)/G(0), the series summed independently
    assert sol.point_load == pytest.approx(expected, rel=1e-9)
    assert sol.load_parameter == pytest.approx(expected, rel=1e-9)
    exact = solve_contact(A, h, K, surface, method="exact")
    assert exact.regime == "point"
    assert sol.load_parameter == pytest.approx(exact.load_parameter, rel=1e-9)
    # the band touches the road at theta = 0: zeta(0) = g(0)
    assert sol.zeta[np.argmin(np.abs(sol.theta))] == pytest.approx(h / A, rel=1e-9)


def test_report_cli_below_threshold_says_point_not_no_contact(capsys):
    code, out, err = cli(
        capsys, "contact", "--radius", "0.35", "--deflection", "0.005", "--K", "336",
        "--method", "report",
    )  # fmt: skip
    assert code == 0, err
    assert re.search(r"regime\s+point", out)
    assert "no contact" not in out.lower()


# ------------------------------------------------------------ 2. no negative load or pressure


@pytest.mark.parametrize("K", [6.5, 14.0, 336.0, 1e8])
@pytest.mark.parametrize("excess", [1e-15, 1e-12, 1e-9, 1e-6])
def test_report_patch_near_threshold_never_negative(K, excess):
    # thick bands (small K) have their threshold at large H (K = 6.5: H/a = 0.483, near the
    # contact limit 0.5; smaller K are refused); just above it the terms of Eq. (12) cancel to
    # the last bits, which printed negative pressures and loads
    h = 7 * A / (K + 8) * (1 + excess)
    sol = solve_contact(A, h, K, method="report", nodes=256)
    assert sol.regime == "patch"
    assert np.all(sol.pressure >= 0.0)
    assert sol.load_parameter >= 0.0
    # the load is at most the patch width times the centre pressure, ((8 + K) r - 7) exactly
    centre = (8 + K) * (h / A) - 7
    assert sol.load_parameter <= 2 * sol.half_angle * max(centre, 0.0) * (1 + 1e-6) + 1e-300


@pytest.mark.parametrize("K", [0.01, 1.0, 336.0])
def test_report_pressure_matches_the_printed_eq16(K):
    r = 7 / (K + 8) * 1.05
    end = crit.report_patch_end(r, K)
    theta = np.linspace(-end.half_angle, end.half_angle, 41)
    q = np.asarray(end.pressure(theta))
    reference = printed_pressure(r, K, theta)
    np.testing.assert_allclose(q, reference, rtol=1e-9, atol=1e-9 * (1 + K))
    # the printed Eq. (16) holds at the patch end
    assert printed_pressure(r, K, np.array(end.half_angle))[()] == pytest.approx(
        0.0, abs=1e-9 * (1 + K)
    )
    assert np.all(q >= 0.0)


def test_report_cli_thick_bands_print_no_negative_load(capsys):
    for K in ("0.001", "0.5", "3"):
        for ratio in (0.1, 0.3, 0.45, 0.5):  # up to the contact limit H/a = 0.5
            code, out, err = cli(
                capsys, "contact", "--radius", "0.35", "--deflection", f"{ratio * A}",
                "--K", K, "--method", "report", "--width", "0.2", "--thickness", "0.1",
                "--modulus", "1e8", "--nodes", "256",
            )  # fmt: skip
            assert code == 0, err
            for line in out.splitlines():
                if "load" in line or "pressure" in line:
                    assert not re.search(r"\s-\d", line), line


# ------------------------------------------------------------ 3. drum at H close to a


def test_drum_deflection_limit_is_where_the_tangent_from_the_axle_reaches_the_circle():
    for R in (0.05, 0.36, 0.9, 5.0):
        h = drum_deflection_limit(A, R)
        d = A - h + R  # axle to drum centre
        assert math.sqrt(d * d - R * R) == pytest.approx(A, rel=1e-12)


def test_report_on_a_drum_near_h_equal_a_is_a_clear_error(capsys):
    # a small drum hides its crossing well inside the contact limit H/a <= 0.5
    R = 0.05
    h = 0.99 * 0.5 * A
    with pytest.raises(ParameterError, match="deflection") as info:
        solve_contact(A, h, 10.0, Drum(R), method="report", nodes=256)
    assert f"{drum_deflection_limit(A, R):g}" in str(info.value)
    code, _, err = cli(
        capsys, "contact", "--radius", "0.35", "--deflection", f"{h}", "--K", "10",
        "--drum-radius", "0.05", "--method", "report",
    )  # fmt: skip
    assert code == 2
    assert "--deflection" in one_line_error(err)


def test_report_on_a_drum_just_inside_the_limit_has_its_patch_inside_the_crossing():
    R = 0.2
    h = drum_deflection_limit(A, R) * (1 - 1e-9)  # H/a = 0.42, within the contact limit
    for K in (336.0, 1e4, 1e6):  # stiff enough for a patch on this drum
        try:
            sol = solve_contact(A, h, K, Drum(R), method="report", nodes=256)
        except ParameterError as exc:
            # the patch reaches rays meeting the drum at over 60 degrees to its normal
            assert exc.name == "deflection" and "60 degrees" in exc.valid
            continue
        assert sol.regime == "patch"
        assert np.all(np.isfinite(sol.zeta)) and np.all(sol.pressure >= 0.0)
        gap = contact_problem(A, h, K, Drum(R)).gap(np.array([sol.half_angle]))
        assert gap[0] > 0.0  # the patch end lies where the undeformed band penetrates


def test_report_contact_refuses_a_vanishing_K(capsys):
    # K = 1e-300 reached a Green's function of confluent roots (RecursionError)
    with pytest.raises(ParameterError, match=r"K = 1e-300 .*\[0\.001, 1e\+12\]"):
        solve_contact(A, 0.02, 1e-300, method="report")
    code, _, err = cli(
        capsys, "contact", "--radius", "0.35", "--deflection", "0.02", "--K", "1e-300",
        "--method", "report",
    )  # fmt: skip
    assert code == 2
    assert "--K" in one_line_error(err)
    with pytest.raises(ParameterError, match="ContactProblem"):
        solve_report(None, 256)  # type: ignore[arg-type]


# ------------------------------------------------------------ 4. calibration


AUTO = 14.43 * INCH


def test_calibrate_data_rejects_a_footprint_longer_than_the_chord(tmp_path, capsys):
    path = csv(tmp_path, "long.csv", "deflection [in],patch_length [in]\n1.0,8.0\n1.5,14.0\n")
    chord = 2 * math.sqrt(1.5 * INCH * (2 * AUTO - 1.5 * INCH))
    assert 14.0 * INCH > chord  # no K can explain the second row
    code, _, err = cli(capsys, "calibrate", "--radius", "14.43in", "--data", path)
    assert code == 2
    line = one_line_error(err)
    assert "long.csv" in line and "line 3" in line and "chord" in line
    # the single-pair form rejects the same pair
    code, _, err = cli(
        capsys, "calibrate", "--radius", "14.43in", "--deflection", "1.5in",
        "--patch-length", "14in",
    )  # fmt: skip
    assert code == 2 and "chord" in one_line_error(err)


def test_calibrate_data_all_zero_rows_are_a_clear_error(tmp_path, capsys):
    path = csv(tmp_path, "zero.csv", "deflection [in],patch_length [in]\n0,0\n0,0\n")
    code, _, err = cli(capsys, "calibrate", "--radius", "14.43in", "--data", path)
    assert code == 2
    assert "zero.csv" in one_line_error(err) and "line 2" in err
    with pytest.raises(ParameterError, match="patch_lengths"):
        cal.fit_K(AUTO, [0.02, 0.03], [0.0, 0.0])  # zero patches only bound K


def test_fit_K_refuses_data_insensitive_to_K(tmp_path, capsys):
    # two very different patches at one deflection: K's standard error exceeds K
    path = csv(tmp_path, "scatter.csv", "deflection [in],patch_length [in]\n1.0,3\n1.0,10.4\n")
    code, _, err = cli(capsys, "calibrate", "--radius", "14.43in", "--data", path)
    assert code == 2
    assert "identify K" in one_line_error(err)
    fit = cal.KFit(K=1e11, K_stderr=1.2e21, rms_residual=0.0, n_points=3)
    with pytest.raises(ParameterError, match="identify K"):
        cal.check_identified(fit)


def test_fit_K_recovers_K_from_consistent_data_with_its_error():
    rng = np.random.default_rng(7)
    H = np.linspace(0.015, 0.04, 8)
    L = crit.report_patch_length(A, H, 300.0) + rng.normal(0.0, 2e-4, H.size)
    fit = cal.fit_K(A, H, L)
    assert abs(fit.K - 300.0) < 4 * fit.K_stderr
    assert 0.0 < fit.K_stderr < 0.2 * fit.K


def test_calibrate_load_hostile_data(tmp_path, capsys):
    head = "deflection [in],load [lbf]\n"
    cases = {
        "zero.csv": (head + "0.5,0\n1.0,0\n1.5,0\n", "line 2"),
        "negative.csv": (head + "0.5,300\n1.0,-700\n1.5,1200\n", "line 3"),
        "falling.csv": (head + "0.5,1200\n1.0,700\n1.5,300\n", "line 3"),
        "one.csv": (head + "0.5,300\n", "from 2 to 500 points"),
        "repeats.csv": (head + "0.5,300\n0.5,300\n0.5,300\n", "3 distinct"),
        "load_at_rest.csv": (head + "0,10\n0.5,300\n1.0,700\n", "line 2"),
    }
    for name, (text, expected) in cases.items():
        code, _, err = cli(
            capsys, "calibrate-load", "--radius", "14.43in", "--data", csv(tmp_path, name, text)
        )
        assert code == 2, name
        assert expected in one_line_error(err), (name, err)


def test_fit_load_scale_with_repeated_rows_and_given_K_is_the_exact_ratio():
    H = np.array([0.0127, 0.0127, 0.0127])
    F = load_deflection(AUTO, H[:1], 336.0).load_parameter[0]
    fit = fit_load_scale(AUTO, H, 250.0 * F * np.ones(3), K=336.0)
    assert fit.load_scale == pytest.approx(250.0, rel=1e-12)


# ------------------------------------------------------------ 5. the public functions, hunted


try:  # the property tests need hypothesis (a test dependency)
    import hypothesis
    from hypothesis import strategies as st
except ImportError:  # pragma: no cover
    hypothesis = None

SPECIAL = [0.0, -0.0, 5e-324, 1e-300, 1e-12, 1e-3, 0.5, 1.0, 336.0, 1e12, 1.1e12, 1e300, -1.0]
FUNCTIONS = [
    (crit.check_K, 1),
    (crit.interior_pressure, 3),
    (crit.min_deflection_ratio, 1),
    (crit.min_deflection, 2),
    (crit.report_patch_end, 2),
    (crit.report_patch_length, 3),
    (cal.calibrate_K, 3),
    (cal.fit_K, 3),
    (cal.footprint_length_parameter, 2),
    (cal.radius_for_K, 3),
    (stresses.inflation_stress, 3),
    (stresses.bending_moment, 5),
    (stresses.outer_fibre_bending_stress, 5),
    (stresses.critical_pressure_parameter, 2),
    (stresses.max_critical_pressure_parameter, 1),
    (stresses.deflection_ratio_for_parameter, 1),
    (stresses.critical_pressure, 4),
    (stresses.tension_margin, 5),
]


def _numbers(result: object) -> list[np.ndarray]:
    if isinstance(result, bool):
        return []
    if isinstance(result, float | int | np.ndarray | np.floating):
        return [np.asarray(result, dtype=float)]
    if isinstance(result, tuple | list):
        return [x for r in result for x in _numbers(r)]
    if hasattr(result, "__dataclass_fields__"):
        return [x for k in result.__dataclass_fields__ for x in _numbers(getattr(result, k))]
    return []


def right_or_refused(function, *args) -> None:
    """Either a ParameterError or finite numbers, and no NumPy warning on the way."""
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            result = function(*args)
    except ParameterError:
        return
    for value in _numbers(result):
        assert np.all(np.isfinite(value)), (function.__name__, args, result)


if hypothesis is not None:
    NUMBER = st.one_of(
        st.sampled_from([*SPECIAL, math.nan, math.inf, -math.inf]),
        st.floats(allow_nan=True, allow_infinity=True),
        st.floats(0.0, 1.0),
    )
    ARG = st.one_of(
        NUMBER,
        st.lists(NUMBER, min_size=0, max_size=3).map(np.array),
        st.lists(st.lists(NUMBER, min_size=2, max_size=2), min_size=1, max_size=2).map(np.array),
    )

    @pytest.mark.parametrize(
        ("function", "arity"), FUNCTIONS, ids=lambda f: getattr(f, "__name__", "")
    )
    def test_public_report_functions_are_right_or_refused(function, arity):
        @hypothesis.settings(max_examples=60, deadline=None, database=None)
        @hypothesis.given(st.tuples(*[ARG] * arity))
        def check(args):
            right_or_refused(function, *args)

        check()

    @hypothesis.settings(max_examples=40, deadline=None, database=None)
    @hypothesis.given(
        ratio=st.floats(0.0, 1.0, exclude_max=True),
        K=st.one_of(st.sampled_from([1e-3, 1e12, 336.0]), st.floats(1e-3, 1e12)),
        drum=st.one_of(st.none(), st.floats(1e-3, 1e3)),
        theta=ARG,
    )
    def test_report_contact_is_right_or_refused(ratio, K, drum, theta):
        surface = FlatRoad() if drum is None else Drum(drum)
        try:
            problem = contact_problem(A, ratio * A, K, surface)
            sol = solve_report(problem, 128)
        except ParameterError:
            return
        assert np.all(np.isfinite(sol.zeta)) and np.all(sol.pressure >= 0.0)
        assert sol.load_parameter >= 0.0
        assert all(p.magnitude >= 0.0 for p in sol.line_loads)
        from tireshell.contact import criterion as contact_criterion

        right_or_refused(contact_criterion.holding_pressure, problem, theta)
        right_or_refused(contact_criterion.patch_pressure, problem, theta)

    @hypothesis.settings(max_examples=60, deadline=None, database=None)
    @hypothesis.given(rhs=ARG, q=st.lists(NUMBER, min_size=0, max_size=6))
    def test_solve_quintic_is_right_or_refused(rhs, q):
        right_or_refused(quintic.solve_quintic, np.atleast_1d(np.asarray(rhs, dtype=float)), q)


@pytest.mark.parametrize(
    "cleat",
    [Cleat(0.005, 0.0254, 0.0, "rect"), Cleat(0.0127, 0.025, 0.0, "round")],
    ids=["rect", "round"],
)
def test_report_method_touches_a_cleat_below_its_threshold(cleat):
    # fuzzed: regime 'none' at a positive deflection on a cleat (the band penetrates it); below
    # the criterion's threshold the band touches at points, the exact solution there
    a, h, K = 0.36652, 0.0508, 3.47
    report = solve_contact(a, h, K, cleat, method="report", nodes=512)
    exact = solve_contact(a, h, K, cleat, method="discrete", nodes=512)
    assert report.regime != "none" and report.load_parameter > 0.0
    assert report.load_parameter == pytest.approx(exact.load_parameter, rel=1e-12)
    assert report.regime == exact.regime
