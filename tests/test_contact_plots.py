"""Plots of the exact contact solution: what is drawn, files, matplotlib kept optional."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.figure import Figure
from matplotlib.text import Annotation

from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.contact.intersection import intersection_length
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad, Profile
from tireshell.plots.base import save_figure
from tireshell.plots.contact import contact_figure
from tireshell.plots.curves import load_deflection_figure, patch_length_figure
from tireshell.report.reference import INCH

A, H, K = 0.3665, 0.0254, 336.0
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def lines(ax) -> dict[str, list]:
    out: dict[str, list] = {}
    for line in ax.get_lines():
        out.setdefault(line.get_gid(), []).append(
            tuple(np.asarray(v, dtype=float) for v in line.get_data())
        )
    return out


def arrows(ax) -> list[Annotation]:
    return [
        c for c in ax.get_children() if isinstance(c, Annotation) and c.get_gid() == "line_load"
    ]


def check_file(path: Path) -> None:
    data = path.read_bytes()
    suffix = path.suffix.lower()
    if suffix == ".png":
        assert data.startswith(PNG_MAGIC)
    elif suffix == ".svg":
        assert b"<svg" in data[:1000] and data.rstrip().endswith(b"</svg>")
    elif suffix == ".pdf":
        assert data.startswith(b"%PDF")
    else:  # pragma: no cover
        raise AssertionError(path)


@pytest.fixture(scope="module")
def flat():
    return solve_contact(A, H, K, FlatRoad())


@pytest.fixture(scope="module")
def flat_fig(flat) -> Figure:
    return contact_figure(flat, FlatRoad())


# ----------------------------------------------------------------------------- contact figure


def test_pressure_panel_draws_line_loads_as_arrows(flat, flat_fig):
    pressure, band, right = flat_fig.axes
    assert pressure.get_title(loc="left").startswith("(a)")
    assert band.get_title(loc="left").startswith("(b)")
    # distributed pressure: the solution's q, closed to zero at the edges, no spike
    ((x, q),) = lines(pressure)["pressure"]
    np.testing.assert_allclose(q[1:-1], flat.pressure, rtol=1e-12)
    assert q[0] == q[-1] == 0.0
    assert q.max() == pytest.approx(flat.pressure.max())
    np.testing.assert_allclose(x[[0, -1]], np.array(flat.zones_road[0]) * 1000, rtol=1e-9)
    # line loads: one arrow each, on their own axis, as high as their magnitude
    heads = arrows(right)
    assert len(heads) == len(flat.line_loads) == 2
    for head, load in zip(heads, flat.line_loads, strict=True):
        assert head.xy[1] == pytest.approx(load.magnitude)
        assert head.xyann[1] == 0.0
    assert "[-]" in right.get_ylabel() and "P" in right.get_ylabel()
    labels = [t.get_text() for t in right.texts]
    assert f"$P$ = {flat.line_loads[0].magnitude:.4g}" in labels
    legend = pressure.get_legend()
    assert f"{flat.load_parameter:.4g}" in legend.get_title().get_text()


def test_band_panel_true_geometry(flat, flat_fig):
    band = flat_fig.axes[1]
    drawn = lines(band)
    assert {"surface", "undeformed", "band", "contact_zone", "line_load_points"} <= set(drawn)
    ((bx, by),) = drawn["band"]
    # radius a (1 - zeta) in the road plane: y = (a - H) - r cos(theta)
    order = np.argsort(flat.theta)
    t, z = flat.theta[order], flat.zeta[order]
    r = A * (1 - z)
    x_exp, y_exp = r * np.sin(t) * 1000, ((A - H) - r * np.cos(t)) * 1000
    keep = (np.abs(t) < np.pi / 2) & (x_exp >= bx.min()) & (x_exp <= bx.max())
    np.testing.assert_allclose(bx, x_exp[keep], rtol=1e-12)
    np.testing.assert_allclose(by, y_exp[keep], rtol=1e-12, atol=1e-9)
    # the flat road is the line y = 0, the band lies on it inside the patch
    ((_, sy),) = drawn["surface"]
    assert np.all(sy == 0.0)
    inside = np.abs(bx) < flat.zones_road[0][1] * 1000
    assert np.max(np.abs(by[inside])) < 1e-9
    assert np.all(by > -1e-9)  # never through the road
    # the undeformed circle dips H below the road
    ((_, cy),) = drawn["undeformed"]
    assert cy.min() == pytest.approx(-H * 1000, rel=1e-6)
    assert "[mm]" in band.get_xlabel() and "[mm]" in band.get_ylabel()


def test_band_panel_exaggeration_keeps_contact(flat):
    fig = contact_figure(flat, FlatRoad(), exaggeration=5.0)
    band = fig.axes[1]
    assert "× 5" in band.get_title(loc="left")
    drawn = lines(band)
    ((bx, by),) = drawn["band"]
    ((sx, sy),) = drawn["surface"]
    # the band radius is a (1 - 5 zeta) ...
    i = int(np.argmin(np.abs(bx)))
    j = int(np.argmin(np.abs(flat.theta)))  # the patch centre, x = 0
    assert bx[i] == 0.0 and flat.theta[j] == 0.0
    assert by[i] / 1000 == pytest.approx((A - H) - A * (1 - 5 * flat.zeta[j]), abs=1e-6)
    # ... and the surface is magnified alike, so the band still lies on it in the patch
    k = int(np.argmin(np.abs(sx)))
    assert by[i] == pytest.approx(sy[k], abs=1e-3)
    with pytest.raises(ParameterError, match="exaggeration"):
        contact_figure(flat, FlatRoad(), exaggeration=0.0)


def test_point_contact_has_one_axis_of_line_loads():
    sol = solve_contact(A, 0.005, K, FlatRoad())
    assert sol.regime == "point"
    fig = contact_figure(sol, FlatRoad())
    assert len(fig.axes) == 2  # no second y axis without distributed pressure
    (head,) = arrows(fig.axes[0])
    assert head.xy == pytest.approx((0.0, sol.load_parameter))
    assert "Line load" in fig.axes[0].get_ylabel()


def test_report_method_has_no_line_loads(flat):
    sol = solve_contact(A, H, K, FlatRoad(), method="report", nodes=1024)
    fig = contact_figure(sol, FlatRoad())
    assert len(fig.axes) == 2 and arrows(fig.axes[0]) == []
    assert "no line loads" in fig.axes[0].get_legend().get_title().get_text()
    assert "Report criterion" in fig.get_suptitle()


def test_no_contact_figure():
    sol = solve_contact(A, 0.0, K, FlatRoad())
    fig = contact_figure(sol, FlatRoad())
    assert any(t.get_text() == "No contact" for t in fig.axes[0].texts)


def test_rect_cleat_is_drawn_with_vertical_walls():
    cleat = Cleat(0.01, 0.02, 0.03)
    sol = solve_contact(A, H, K, cleat, nodes=1024)
    drawn = lines(contact_figure(sol, cleat).axes[1])
    ((sx, sy),) = drawn["surface"]
    for wall in (0.02, 0.04):
        at = np.flatnonzero(np.isclose(sx, wall * 1000, rtol=0, atol=1e-9))
        assert sorted(sy[at].tolist()) == pytest.approx([0.0, 10.0])
    assert sy.max() == pytest.approx(10.0)


def test_drum_is_drawn_from_its_rays():
    drum = Drum(0.85)
    sol = solve_contact(A, H, K, drum)
    ((sx, sy),) = lines(contact_figure(sol, drum).axes[1])["surface"]
    x = sx / 1000
    np.testing.assert_allclose(sy / 1000, -(0.85 - np.sqrt(0.85**2 - x**2)), atol=1e-12)


def test_profile_with_several_zones(tmp_path):
    x = np.linspace(-0.5, 0.5, 201)
    profile = Profile(x, 0.003 * np.sin(40 * x))
    sol = solve_contact(A, H, K, profile, nodes=1024)
    assert sol.regime == "multiple"
    fig = contact_figure(sol, profile)
    assert len(arrows(fig.axes[0])) == len(sol.line_loads)
    ((sx, sy),) = lines(fig.axes[1])["surface"]
    np.testing.assert_allclose(sy, np.interp(sx / 1000, x, 0.003 * np.sin(40 * x)) * 1000)


# ----------------------------------------------------------------------------- curves


@pytest.fixture(scope="module")
def curve():
    return load_deflection(A, np.linspace(0.0, 0.05, 21), K)


def test_load_deflection_figure(curve):
    fig = load_deflection_figure(curve, load_scale=120.0)
    top, bottom = fig.axes[:2]
    ((h, w),) = lines(top)["load"]
    np.testing.assert_allclose(h, curve.deflection * 1000)
    np.testing.assert_allclose(w, curve.load(120.0))
    ((_, k),) = lines(bottom)["stiffness"]
    np.testing.assert_allclose(k, curve.stiffness(120.0) / 1000)
    assert "[N]" in top.get_ylabel() and "[N/mm]" in bottom.get_ylabel()
    assert any(p.get_gid() == "regime_point" for p in top.patches)
    plain = load_deflection_figure(curve)
    ((_, f),) = lines(plain.axes[0])["load"]
    np.testing.assert_allclose(f, curve.load_parameter)


def test_patch_length_figure(curve):
    h = curve.deflection
    fig = patch_length_figure(A, h, K, exact=curve)
    (ax,) = fig.axes
    drawn = lines(ax)
    assert set(drawn) == {"exact", "report", "geometric"}
    ((_, exact),) = drawn["exact"]
    ((_, report),) = drawn["report"]
    ((_, chord),) = drawn["geometric"]
    np.testing.assert_allclose(exact, curve.patch_length * 1000)
    expected = load_deflection(A, h, K, method="report").patch_length
    np.testing.assert_allclose(report, expected * 1000)
    np.testing.assert_allclose(chord, 2000 * np.sqrt(h * (2 * A - h)), rtol=1e-12, atol=1e-12)
    # the ordering the report's Fig. 3 is about, and the exact patch is shorter still
    big = h > 0.03
    assert np.all(chord[big] > report[big]) and np.all(report[big] > exact[big])
    with pytest.raises(ParameterError):
        patch_length_figure(A, h[:3], K, exact=curve)


def test_patch_length_figure_reuses_curves(curve):
    h = curve.deflection
    report = load_deflection(A, h, K, method="report")
    chord = 2 * np.sqrt(h * (2 * A - h))
    fig = patch_length_figure(A, h, K, exact=curve, report=report, chord=chord)
    drawn = lines(fig.axes[0])
    ((_, drawn_report),) = drawn["report"]
    ((_, drawn_chord),) = drawn["geometric"]
    np.testing.assert_array_equal(drawn_report, report.patch_length * 1000)
    np.testing.assert_array_equal(drawn_chord, chord * 1000)
    with pytest.raises(ParameterError, match="report"):
        patch_length_figure(A, h[:3], K, exact=load_deflection(A, h[:3], K), report=report)
    with pytest.raises(ParameterError, match="chord"):
        patch_length_figure(A, h, K, exact=curve, report=report, chord=chord[:3])


def test_intersection_length():
    a, h = 0.35, 0.02
    chord = 2 * np.sqrt(h * (2 * a - h))
    assert intersection_length(FlatRoad(), a, h) == pytest.approx(chord, rel=1e-12)
    level = Profile([-0.5, 0.5], [0.0, 0.0])
    assert intersection_length(level, a, h) == pytest.approx(chord, rel=1e-9)
    # drum: the circles cross where x = a sin(beta)
    drum = Drum(1.0)
    d = a - h + 1.0
    beta = np.arccos((a**2 + d**2 - 1.0) / (2 * a * d))
    assert intersection_length(drum, a, h) == pytest.approx(2 * a * np.sin(beta), rel=1e-9)
    assert intersection_length(FlatRoad(), a, 0.0) == 0.0


# ----------------------------------------------------------------------------- files


@pytest.mark.parametrize("name", ["contact.png", "contact.svg", "contact.PDF"])
def test_save_figure_formats(tmp_path, flat_fig, name):
    path = save_figure(flat_fig, tmp_path / name)
    assert path == tmp_path / name
    check_file(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]  # no temporary file left


def test_save_figure_rejects_unknown_formats(tmp_path, flat_fig):
    for bad in ("figure.jpg", "figure", "missing/figure.png"):
        with pytest.raises(ParameterError, match="plot"):
            save_figure(flat_fig, tmp_path / bad)
    assert list(tmp_path.iterdir()) == []


def test_failed_render_keeps_previous_file(tmp_path, flat_fig, monkeypatch):
    target = tmp_path / "contact.png"
    target.write_bytes(b"previous")

    def broken(self, fname, **kwargs):
        fname.write(b"\x89PNG half")
        raise RuntimeError("renderer crashed")

    monkeypatch.setattr(Figure, "savefig", broken)
    with pytest.raises(RuntimeError, match="renderer crashed"):
        save_figure(flat_fig, target)
    assert target.read_bytes() == b"previous"
    assert list(tmp_path.iterdir()) == [target]


def test_cli_plots(capsys, tmp_path):
    png, svg, patch = tmp_path / "c.png", tmp_path / "ld.svg", tmp_path / "patch.png"
    code = main(
        ["contact", "--radius", "14.43in", "--deflection", "1in", "--K", "336", "--plot", str(png)]
    )
    assert code == 0 and f"wrote {png}" in capsys.readouterr().out
    check_file(png)
    code = main(
        [
            "load-deflection",
            "--radius",
            "14.43in",
            "--K",
            "336",
            "--max-deflection",
            f"{2 * INCH}",
            "--points",
            "11",
            "--out",
            str(tmp_path / "c.csv"),
            "--plot",
            str(svg),
            "--patch-plot",
            str(patch),
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["plots"] == [str(svg), str(patch)]
    check_file(svg)
    check_file(patch)


def _run(code: str, *args: str) -> None:
    subprocess.run([sys.executable, "-c", textwrap.dedent(code), *args], check=True)


def test_matplotlib_is_lazy_and_pyplot_unused(tmp_path):
    _run(
        """
        import sys
        import tireshell, tireshell.cli, tireshell.plots
        import tireshell.plots.base, tireshell.plots.contact, tireshell.plots.curves
        from tireshell.contact.solve import solve_contact
        from tireshell.contact.surfaces import FlatRoad
        assert "matplotlib" not in sys.modules, "matplotlib imported at module import"
        sol = solve_contact(0.3665, 0.0254, 336.0, FlatRoad())
        fig = tireshell.plots.contact.contact_figure(sol, FlatRoad())
        tireshell.plots.base.save_figure(fig, sys.argv[1])
        assert "matplotlib" in sys.modules and "matplotlib.pyplot" not in sys.modules
        """,
        str(tmp_path / "f.png"),
    )


def test_cli_without_matplotlib_says_so(tmp_path):
    _run(
        """
        import sys
        sys.modules["matplotlib"] = None
        from tireshell.cli import main
        code = main(["contact", "--radius", "14in", "--deflection", "1in", "--K", "336",
                     "--plot", sys.argv[1] + "/f.png"])
        assert code == 2, code
        code = main(["contact", "--radius", "14in", "--deflection", "1in", "--K", "336"])
        assert code == 0, code
        """,
        str(tmp_path),
    )
    assert list(tmp_path.iterdir()) == []
