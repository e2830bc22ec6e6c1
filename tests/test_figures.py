"""Tests of the report figures (Figs. 5, 7, 8): plotted data, file output, atomic writes."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap
from pathlib import Path

import mpmath
import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")

from matplotlib.figure import Figure  # noqa: E402

from tireshell.common.errors import ParameterError  # noqa: E402
from tireshell.plots import report_figures as figures  # noqa: E402
from tireshell.report import calibration, reference  # noqa: E402

INCH = reference.INCH
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
STEMS = ("fig5_patch_length", "fig7_footprint_length", "fig8_critical_pressure")


def _half_angle_mp(ratio: float, K: float) -> float:
    """Root of the printed Eq. (16) in (0, theta0) by bisection in 40 digits; 0 if none.

    (cos theta0/cos theta)[1 + K + 2(1 + sin^2)/cos^2 + (5 + 18 sin^2 + sin^4)/cos^4] = 1 + K
    """
    with mpmath.workdps(40):
        c0, k = 1 - mpmath.mpf(ratio), mpmath.mpf(K)

        def excess(t: mpmath.mpf) -> mpmath.mpf:
            s2, c2 = mpmath.sin(t) ** 2, mpmath.cos(t) ** 2
            bracket = 1 + k + 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / c2**2
            return c0 / mpmath.cos(t) * bracket - (1 + k)

        lo, hi = mpmath.mpf(0), mpmath.acos(c0)
        if excess(lo) >= 0:
            return 0.0
        for _ in range(70):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
        return float((lo + hi) / 2)


def _lines(fig: Figure) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Data of every line of the (single) Axes, keyed by gid."""
    (ax,) = fig.axes
    out = {}
    for line in ax.get_lines():
        x, y = (np.asarray(v, dtype=float) for v in line.get_data())
        out[line.get_gid()] = (x, y)
    return out


def _line(fig: Figure, gid: str):
    (ax,) = fig.axes
    (line,) = [ln for ln in ax.get_lines() if ln.get_gid() == gid]
    return line


def _at(x: np.ndarray, y: np.ndarray, x0: float) -> float:
    """Plotted value at a grid point that the figure must contain exactly."""
    (i,) = np.flatnonzero(x == x0)
    return float(y[i])


def _check_axes_style(fig: Figure) -> None:
    (ax,) = fig.axes
    assert ax.get_xlabel() and ax.get_ylabel() and ax.get_title(loc="left")
    assert "[" in ax.get_xlabel() and "[" in ax.get_ylabel()  # units
    assert ax.get_legend() is not None
    assert all(g.get_visible() for g in ax.xaxis.get_gridlines())
    assert all(g.get_visible() for g in ax.yaxis.get_gridlines())


# --------------------------------------------------------------------------- Fig. 5


@pytest.fixture(scope="module")
def fig5() -> Figure:
    return figures.figure5()


def test_fig5_lines_and_style(fig5: Figure) -> None:
    assert isinstance(fig5, Figure)
    assert set(_lines(fig5)) == {"calculation", "geometric", "calibration", "threshold"}
    _check_axes_style(fig5)
    (ax,) = fig5.axes
    assert "[in]" in ax.get_xlabel() and "[in]" in ax.get_ylabel()
    assert ax.get_xlim() == pytest.approx((0.0, 2.0))
    assert f"{reference.auto_radius() / INCH:.2f} in" in ax.get_title(loc="left")
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(labels) == 4
    assert any("336" in t for t in labels)
    assert _line(fig5, "threshold").get_linestyle() == ":"


def test_fig5_calculation_passes_through_calibration_point(fig5: Figure) -> None:
    x, y = _lines(fig5)["calculation"]
    assert _at(x, y, 1.0) == pytest.approx(8.0, abs=1e-6)
    cx, cy = _lines(fig5)["calibration"]
    assert cx.tolist() == [1.0] and cy.tolist() == [8.0]


def test_fig5_calculation_is_eq16(fig5: Figure) -> None:
    """Every 10th plotted point against the printed Eq. (16) solved in 40 digits."""
    x, y = _lines(fig5)["calculation"]
    a = reference.auto_radius()
    assert x[0] == 0.0 and x[-1] == pytest.approx(2.0)
    assert np.all(np.diff(x) > 0) and np.all(np.diff(y) >= 0)
    for h_in, length_in in zip(x[::10], y[::10], strict=True):
        ratio = h_in * INCH / a
        expected = 2 * a * (1 - ratio) * math.tan(_half_angle_mp(ratio, 336.0)) / INCH
        assert length_in == pytest.approx(expected, rel=1e-11, abs=1e-12)


def test_fig5_geometric_curve_is_chord_and_above_calculation(fig5: Figure) -> None:
    lines = _lines(fig5)
    gx, gy = lines["geometric"]
    cx, cy = lines["calculation"]
    a_in = reference.auto_radius() / INCH
    # the chord 2 a sin(theta0) of the circle cut by the road, cos(theta0) = 1 - H/a (Eq. 14)
    chord = 2.0 * a_in * np.sin(np.arccos(1.0 - gx / a_in))
    np.testing.assert_allclose(gy, chord, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(gx, cx)
    assert np.all(gy[gx > 0] > cy[gx > 0])
    assert gy[0] == cy[0] == 0.0


def test_fig5_threshold(fig5: Figure) -> None:
    a_in = reference.auto_radius() / INCH
    h_min = 7.0 * a_in / (336.0 + 8.0)
    tx, _ = _lines(fig5)["threshold"]
    assert tx.tolist() == pytest.approx([h_min, h_min], rel=1e-12)
    assert h_min == pytest.approx(7.0 * 14.43 / 344.0, abs=1e-4)  # a = 14.43 in (to 0.005 in)
    label = _line(fig5, "threshold").get_label()
    assert "7a/(K+8)" in label and f"{h_min:.3f}" in label
    x, y = _lines(fig5)["calculation"]
    # h_min here is computed in inches, the library's in metres: they agree to rounding, and
    # the square-root onset turns a 1e-14 relative excess into a patch of ~1e-7 in
    assert np.all(y[x <= h_min * (1 - 1e-12)] == 0.0)
    assert np.all(y[x <= h_min * (1 + 1e-12)] < 1e-6)
    assert np.all(y[x > h_min * (1 + 1e-9)] > 0.0)
    # the square-root onset is resolved: points crowd just above the threshold
    assert np.count_nonzero((x > h_min) & (x < h_min + 0.01)) >= 50


def test_fig5_other_radius_and_matching_K() -> None:
    a = 14.0 * INCH
    K = calibration.calibrate_K(a, reference.AUTO_DEFLECTION, reference.AUTO_PATCH_LENGTH)
    fig = figures.figure5(radius=a, K=K)
    assert "14.00 in" in fig.axes[0].get_title(loc="left")
    x, y = _lines(fig)["calculation"]
    assert _at(x, y, 1.0) == pytest.approx(8.0, abs=1e-6)
    # with the default K but this radius the curve misses the point (K is radius-dependent)
    x, y = _lines(figures.figure5(radius=a))["calculation"]
    assert abs(_at(x, y, 1.0) - 8.0) > 1e-3


@pytest.mark.parametrize("kwargs", [{"K": 0.0}, {"K": -1.0}, {"radius": -1.0}])
def test_fig5_rejects_bad_parameters(kwargs: dict[str, float]) -> None:
    with pytest.raises(ParameterError):
        figures.figure5(**kwargs)


# --------------------------------------------------------------------------- Fig. 7


@pytest.fixture(scope="module")
def fig7() -> Figure:
    return figures.figure7()


def test_fig7_lines_and_style(fig7: Figure) -> None:
    assert set(_lines(fig7)) == {"calculation", "geometric", "calibration", "threshold"}
    _check_axes_style(fig7)
    (ax,) = fig7.axes
    assert "H/D" in ax.get_xlabel() and "L/D" in ax.get_ylabel()
    assert ax.get_xlim() == pytest.approx((0.0, 0.3))
    assert "284" in ax.get_title(loc="left")


def test_fig7_geometric_intersection_is_the_chord(fig7: Figure) -> None:
    d, y = _lines(fig7)["geometric"]
    # chord of the circle cut by the road, 2 a sin(theta0) with cos(theta0) = 1 - H/a (Eq. 14),
    # over the diameter D = 2a, with H/a = 2 H/D
    np.testing.assert_allclose(y, np.sin(np.arccos(1.0 - 2.0 * d)), rtol=1e-12, atol=1e-14)


def _footprint_mp(d: float, K: float) -> float:
    """L/D by the printed Eq. (16): H/a = 2d, L/D = cos(theta0) tan(theta_e)."""
    return (1 - 2 * d) * math.tan(_half_angle_mp(2 * d, K))


def test_fig7_calculation_and_calibration_point(fig7: Figure) -> None:
    lines = _lines(fig7)
    d, y = lines["calculation"]
    for di, yi in zip(d[::10], y[::10], strict=True):
        assert yi == pytest.approx(_footprint_mp(float(di), 284.0), rel=1e-11, abs=1e-14)
    gd, gy = lines["geometric"]
    np.testing.assert_array_equal(gd, d)
    assert np.all(gy[d > 0] > y[d > 0])
    cx, cy = lines["calibration"]
    assert cx.tolist() == [0.06]
    assert cy[0] == pytest.approx(_at(d, y, 0.06), abs=1e-12)
    assert cy[0] == pytest.approx(_footprint_mp(0.06, 284.0), rel=1e-11)
    tx, _ = lines["threshold"]
    # H/a = 7/(K + 8) (Eq. 16 at the centre), so H/D = 3.5/(K + 8)
    assert tx[0] == pytest.approx(3.5 / (284.0 + 8.0), rel=1e-12)
    assert np.all(y[d <= tx[0]] == 0.0)
    assert np.all(y[d > tx[0] * (1 + 1e-9)] > 0.0)


def test_fig7_custom_K() -> None:
    fig = figures.figure7(K=100.0)
    d, y = _lines(fig)["calculation"]
    for di, yi in zip(d[::20], y[::20], strict=True):
        assert yi == pytest.approx(_footprint_mp(float(di), 100.0), rel=1e-11, abs=1e-14)
    tx, _ = _lines(fig)["threshold"]
    assert tx[0] == pytest.approx(3.5 / 108.0, rel=1e-12)


# --------------------------------------------------------------------------- Fig. 8


@pytest.fixture(scope="module")
def fig8() -> Figure:
    return figures.figure8()


def test_fig8_lines_and_style(fig8: Figure) -> None:
    assert set(_lines(fig8)) == {"critical_pressure", "band_limit", "band_limit_line", "example"}
    _check_axes_style(fig8)
    (ax,) = fig8.axes
    assert "H/a" in ax.get_xlabel() and "p_i a^2/(E h^2)" in ax.get_ylabel()
    assert ax.get_xlim() == pytest.approx((0.0, 0.4))


def test_fig8_curve_is_eq25(fig8: Figure) -> None:
    r, y = _lines(fig8)["critical_pressure"]
    assert r[0] == 0.0 and y[0] == pytest.approx(0.5, abs=1e-15)
    assert r[-1] == pytest.approx(0.4)
    # Eq. (25) with cos(theta0) = 1 - H/a (Eq. 14)
    np.testing.assert_allclose(y, 0.5 * (2.0 / (1.0 - r) ** 2 - 1.0), rtol=1e-12)
    assert np.all(np.diff(y) > 0)


def test_fig8_band_and_limit(fig8: Figure) -> None:
    (ax,) = fig8.axes
    (band,) = [p for p in ax.patches if p.get_gid() == "band"]
    verts = band.get_patch_transform().transform(band.get_path().vertices)
    assert (verts[:, 1].min(), verts[:, 1].max()) == pytest.approx((0.5, 1.2))
    r_hi = 1.0 - np.sqrt(2.0 / 3.4)
    bx, by = _lines(fig8)["band_limit"]
    assert bx[0] == pytest.approx(r_hi, rel=1e-12) and by[0] == pytest.approx(1.2)
    assert bx[0] == pytest.approx(0.233, abs=5e-4)
    r, y = _lines(fig8)["critical_pressure"]
    assert _at(r, y, bx[0]) == pytest.approx(1.2, rel=1e-12)
    assert "0.233" in _line(fig8, "band_limit").get_label()
    lx, ly = _lines(fig8)["band_limit_line"]
    assert lx.tolist() == [bx[0], bx[0]] and ly.tolist() == [0.0, 1.2]
    ex, ey = _lines(fig8)["example"]
    assert ey[0] == 1.0 and ex[0] == pytest.approx(1.0 - np.sqrt(2.0 / 3.0), rel=1e-12)


# --------------------------------------------------------------------------- files


def _check_file(path: Path) -> None:
    data = path.read_bytes()
    assert data
    if path.suffix == ".png":
        assert data.startswith(PNG_MAGIC)
    elif path.suffix == ".svg":
        assert data.startswith(b"<?xml") or b"<svg" in data
        assert b"</svg>" in data[-200:]
    else:  # pragma: no cover
        raise AssertionError(path)


def _leftovers(directory: Path) -> list[Path]:
    return [p for p in directory.iterdir() if p.name.startswith(".") or p.suffix == ".tmp"]


def test_write_report_figures(tmp_path: Path) -> None:
    out = tmp_path / "nested" / "figures"
    paths = figures.write_report_figures(out)
    expected = [out / f"{stem}.{fmt}" for stem in STEMS for fmt in ("png", "svg")]
    assert paths == expected
    assert sorted(out.iterdir()) == sorted(expected)
    for path in paths:
        _check_file(path)


def test_write_report_figures_is_repeatable(tmp_path: Path) -> None:
    first = [p.read_bytes() for p in figures.write_report_figures(tmp_path / "a")]
    second = [p.read_bytes() for p in figures.write_report_figures(tmp_path / "b")]
    assert first == second


def test_write_report_figures_formats(tmp_path: Path) -> None:
    paths = figures.write_report_figures(tmp_path, formats=[".SVG", "svg"])
    assert [p.name for p in paths] == [f"{stem}.svg" for stem in STEMS]


@pytest.mark.parametrize("formats", [(), ("png", "nosuchformat")])
def test_write_report_figures_rejects_bad_formats(tmp_path: Path, formats: tuple[str]) -> None:
    out = tmp_path / "out"
    with pytest.raises(ParameterError):
        figures.write_report_figures(out, formats=formats)
    assert not out.exists()


def test_unwritable_target_leaves_no_partial_file(tmp_path: Path) -> None:
    # A directory where fig7's PNG should go makes the final rename fail.
    blocker = tmp_path / "fig7_footprint_length.png"
    blocker.mkdir()
    with pytest.raises(ParameterError, match=r"fig7_footprint_length\.png"):
        figures.write_report_figures(tmp_path)
    assert _leftovers(tmp_path) == []
    assert blocker.is_dir() and not any(blocker.iterdir())
    done = sorted(p for p in tmp_path.iterdir() if p.is_file())
    assert [p.name for p in done] == ["fig5_patch_length.png", "fig5_patch_length.svg"]
    for path in done:  # the files written before the failure are complete
        _check_file(path)


def test_all_or_nothing_leaves_no_figure_and_no_new_folder(tmp_path: Path) -> None:
    # as the command line runs them: a failure on the third figure leaves none of the others,
    # and the folder made for them is removed again
    from tireshell.io.files import all_or_nothing

    out = tmp_path / "new" / "figs"
    out.mkdir(parents=True)
    (out / "fig7_footprint_length.png").mkdir()
    with pytest.raises(ParameterError), all_or_nothing():
        figures.write_report_figures(out)
    assert sorted(p.name for p in out.iterdir()) == ["fig7_footprint_length.png"]
    (out / "fig7_footprint_length.png").rmdir()
    out.rmdir()
    target = tmp_path / "new" / "figs"
    with pytest.raises(KeyboardInterrupt), all_or_nothing():
        figures.write_report_figures(target)
        raise KeyboardInterrupt
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new"]  # "figs" made, then removed


def test_failed_render_keeps_previous_file(tmp_path: Path, monkeypatch) -> None:
    target = tmp_path / "fig5_patch_length.png"
    target.write_bytes(b"previous version")

    def broken_savefig(self, fname, **kwargs):
        fname.write(b"\x89PNG half a file")
        raise RuntimeError("renderer crashed")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    with pytest.raises(RuntimeError, match="renderer crashed"):
        figures.write_report_figures(tmp_path)
    assert target.read_bytes() == b"previous version"
    assert sorted(tmp_path.iterdir()) == [target]


def test_out_dir_that_is_a_file(tmp_path: Path) -> None:
    not_a_dir = tmp_path / "file"
    not_a_dir.write_text("x")
    with pytest.raises(ParameterError, match="a folder"):
        figures.write_report_figures(not_a_dir)
    assert sorted(tmp_path.iterdir()) == [not_a_dir]


# --------------------------------------------------------------------------- matplotlib optional


def test_missing_matplotlib_message(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    message = 'plots need matplotlib: pip install "tireshell[plot]"'
    with pytest.raises(ImportError) as info:
        figures.write_report_figures(tmp_path / "out")
    assert str(info.value) == message
    assert not (tmp_path / "out").exists()
    for make in (figures.figure5, figures.figure7, figures.figure8):
        with pytest.raises(ImportError, match="tireshell\\[plot\\]"):
            make()


def _run(code: str, *args: str) -> None:
    subprocess.run([sys.executable, "-c", textwrap.dedent(code), *args], check=True)


def test_package_imports_without_matplotlib() -> None:
    _run(
        """
        import sys
        sys.modules["matplotlib"] = None  # any import of matplotlib now fails
        import tireshell, tireshell.plots.report_figures, tireshell.plots.base
        import tireshell.report.criterion, tireshell.report.stresses
        try:
            tireshell.plots.report_figures.figure8()
        except ImportError as exc:
            assert "tireshell[plot]" in str(exc)
        else:
            raise AssertionError("figure8 drew without matplotlib")
        """
    )


def test_figures_leave_global_state_alone(tmp_path: Path) -> None:
    _run(
        """
        import sys
        import tireshell.plots.report_figures as f
        assert "matplotlib" not in sys.modules, "matplotlib imported at module import"
        import matplotlib
        def snapshot():  # reading "backend" would resolve it (and import pyplot): skip it
            return {k: matplotlib.rcParams[k] for k in matplotlib.rcParams if k != "backend"}

        rc = snapshot()
        f.figure5(); f.figure7(); f.figure8()
        f.write_report_figures(sys.argv[1])
        assert "matplotlib.pyplot" not in sys.modules
        assert snapshot() == rc
        """,
        str(tmp_path),
    )
