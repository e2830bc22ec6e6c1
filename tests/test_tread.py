"""The tread layer in the static solvers (issue 8, point 2): ``zeta + c q >= g``, complementary.

A Winkler layer of stiffness ``k_tr`` between band and road, ``c = E h^3/(12 a^4 k_tr)``.
Checked against things that can fail: an independent dense solution of the same LCP (the
difference matrix written out and inverted, NNLS on ``C + (c/h) I``), the limit ``c -> 0``
against the bare band, the rigid band against the layer against the Winkler pressure
``k_tr`` times the penetration (dimensional, through the scaling of Eq. 12), the load carried
against the foundation's reaction (the ``n = 1`` mode of Eq. 12), convergence in nodes, and the
contact conditions at every node.
"""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls

from tireshell.band.groups import tread_compliance
from tireshell.band.operator import BandOperator
from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.contact.calibration import calibrate_K_exact, exact_patch_length
from tireshell.contact.grid import grid
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.semianalytic import solve_semianalytic
from tireshell.contact.solution import ContactSolverError
from tireshell.contact.solve import contact_problem, solve_contact
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad

A, H, K = 0.35, 0.025, 336.0


def dense_lcp_forces(g, op, c):
    """The LCP solved without the solver's machinery: ``L_h`` as a dense circulant matrix from
    its stencil, inverted, the layer's ``c/h`` on the diagonal, NNLS after Cholesky."""
    n = g.size
    h = 2.0 * np.pi / n
    lh = sum(
        w * np.roll(np.eye(n), j, axis=1) for j, w in zip(range(-2, 3), op.stencil(h), strict=True)
    )
    m = np.linalg.inv(lh) / h + (c / h) * np.eye(n)
    near = np.flatnonzero(np.isfinite(g) & (g > -np.max(g)))
    r = cholesky(m[np.ix_(near, near)])
    f = np.zeros(n)
    f[near] = nnls(r, solve_triangular(r, g[near], trans="T"), maxiter=100 * n)[0]
    return f


@pytest.mark.parametrize("c", [1e-6, 1e-4, 1e-2])
@pytest.mark.parametrize("surface", [FlatRoad(), Drum(1.0)], ids=["flat", "drum"])
def test_solver_agrees_with_a_dense_solution_of_the_lcp(c, surface):
    op = BandOperator(K)
    g = surface.gap_values(A, H, grid(512))
    result = solve_lcp(g, op, tread=c)
    dense = dense_lcp_forces(g, op, c)
    assert np.max(np.abs(result.force - dense)) <= 1e-8 * np.max(dense)


def _conditions(result, g, c):
    """Worst violations of ``zeta + c q - g >= 0``, ``q >= 0`` and complementarity [-]."""
    h = 2.0 * np.pi / g.size
    q = result.force / h
    w = result.deflection + c * q - g
    finite = np.isfinite(g)
    scale = np.max(g)
    return (
        -np.min(w[finite]) / scale,
        -np.min(q) / np.max(q),
        np.max(np.abs(q[finite] * w[finite])) / (np.max(q) * scale),
    )


@pytest.mark.parametrize("nodes", [4096, 65536])
@pytest.mark.parametrize("c", [1e-8, 1e-6, 1e-4, 1.0, 1e6])
def test_contact_conditions_hold_at_every_node(nodes, c):
    g = FlatRoad().gap_values(A, H, grid(nodes))
    result = solve_lcp(g, BandOperator(K), tread=c)
    penetration, tension, product = _conditions(result, g, c)
    assert penetration <= 1e-6 and tension <= 0.0 and product <= 1e-6


def test_contact_conditions_on_a_cleat():
    surface = Cleat(0.01, 0.03)
    problem = contact_problem(A, H, K, surface, tread_compliance=1e-5)
    g = problem.gap(grid(8192))
    penetration, tension, product = _conditions(solve_lcp(g, problem.operator, tread=1e-5), g, 1e-5)
    assert penetration <= 1e-6 and tension <= 0.0 and product <= 1e-6
    sol = solve_contact(A, H, K, surface, tread_compliance=1e-5, nodes=8192)
    assert sol.line_loads == [] and sol.peak_pressure > 0.0


def test_vanishing_layer_gives_the_bare_band():
    """On one grid the solution is continuous in ``c``: ``c -> 0`` tends to the bare band's.

    The contact reaches past the bare band's edge by about the layer's width ``c^(1/4)``
    (the line load spread into the layer); for small ``c`` that spread oscillates and the band
    lifts off just inside the edge (three zones, on every grid fine enough to show it)."""
    bare = solve_contact(A, H, K, method="discrete")
    exact = solve_contact(A, H, K)
    loads, shapes, reach = [], [], []
    for c in (1e-6, 1e-8, 1e-10, 1e-12):
        sol = solve_contact(A, H, K, tread_compliance=c)
        loads.append(abs(sol.load_parameter - bare.load_parameter))
        shapes.append(np.max(np.abs(sol.zeta - bare.zeta)))
        reach.append(max(abs(t) for zone in sol.zones for t in zone) - exact.half_angle)
    assert loads[-1] <= 1e-6 * bare.load_parameter
    assert shapes[-1] <= 1e-4 * np.max(bare.zeta)
    assert 0.0 < reach[-1] <= 2e-3
    for errors in (loads, shapes, reach):
        assert all(later < earlier for earlier, later in itertools.pairwise(errors))
    # and the bare band's discretised load is the exact one's
    assert bare.load_parameter == pytest.approx(exact.load_parameter, rel=1e-4)


def test_rigid_band_against_the_layer_is_winkler():
    """Band stiff against the layer (``c K = (k/a)/k_tr >> 1``): ``q = g/c``, i.e. the
    dimensional pressure is ``k_tr`` times the penetration; the error falls like
    ``1/(c K)``."""
    a, h, E, k_tr = 0.35, 0.01, 1.0e8, 2.0e3  # a very soft layer
    c = float(tread_compliance(a, h, E, k_tr))
    to_pa = E * h**3 / (12.0 * a**3)  # p = q E h^3/(12 a^3), Eqs. (11), (12)
    errors = []
    for K_band in (1e3, 1e4):
        assert c * K_band > 50.0
        sol = solve_contact(a, H, K_band, tread_compliance=c)
        gap = FlatRoad().gap_values(a, H, sol.pressure_theta)
        penetration = a * np.maximum(gap, 0.0)  # [m]
        p = sol.pressure * to_pa
        errors.append(np.max(np.abs(p - k_tr * penetration)) / (k_tr * H))
        assert sol.peak_pressure * to_pa == pytest.approx(k_tr * H, rel=2.0 / (c * K_band))
    assert errors[1] <= 2e-3 and errors[1] <= errors[0] / 5.0


def test_load_balance():
    """The load ``int q cos(theta)`` is the foundation's reaction to the band's translation:
    Eq. (12) on the mode ``n = 1`` (symbol ``K``) gives ``F = K int zeta cos(theta)``."""
    nodes = 8192
    sol = solve_contact(A, H, K, tread_compliance=1e-4, nodes=nodes)
    theta = sol.theta
    reaction = K * np.sum(sol.zeta * np.cos(theta)) * 2.0 * np.pi / nodes
    assert sol.load_parameter == pytest.approx(reaction, rel=1e-5)
    # and the pressure integrated over the patch, zero at its edges
    (start, end) = sol.zones[0]
    t = np.concatenate(([start], sol.pressure_theta, [end]))
    q = np.concatenate(([0.0], sol.pressure, [0.0]))
    assert sol.load_parameter == pytest.approx(np.trapezoid(q * np.cos(t), t), rel=1e-4)


def test_convergence_in_nodes_and_a_bounded_continuous_pressure():
    """Load, peak pressure and patch converge at about second order (observed: the fit of the
    error envelope against 32,768 nodes over 1,024 to 8,192); the pressure is bounded
    and continuous: no line loads, its end nodes' pressures vanish with the spacing."""
    grids = (1024, 2048, 4096, 8192, 32768)
    sols = [solve_contact(A, H, K, tread_compliance=1e-4, nodes=n) for n in grids]
    ref = sols[-1]
    for name in ("load_parameter", "peak_pressure", "half_angle"):
        err = np.array([abs(getattr(s, name) - getattr(ref, name)) for s in sols[:-1]])
        # the edge moves across the nodes as N grows, so the error is not monotone: its
        # envelope (the largest on this grid or any finer) is
        envelope = np.maximum.accumulate(err[::-1])[::-1]
        order = -np.polyfit(np.log(grids[:-1]), np.log(envelope), 1)[0]
        assert order >= 1.5, (name, err, order)
    peaks = np.array([s.peak_pressure for s in sols])
    assert np.all(np.isfinite(peaks)) and np.ptp(peaks[2:]) <= 1e-4 * peaks[-1]
    slopes = []  # the largest jump between neighbouring nodes, per spacing
    for sol, n in zip(sols, grids, strict=True):
        assert sol.line_loads == [] and sol.regime == "patch"
        jumps = np.abs(np.diff(sol.pressure))
        slopes.append(np.max(jumps) * n / (2.0 * np.pi))
        assert max(sol.pressure[0], sol.pressure[-1]) <= 2.0 * np.max(jumps)  # a node from 0
    assert np.ptp(slopes[1:]) <= 0.1 * slopes[-1]  # jumps fall like h: continuous
    # the bare band's largest nodal pressure, its edge line load over a node, grows like N
    g = [FlatRoad().gap_values(A, H, grid(n)) for n in (4096, 32768)]
    bare = [np.max(solve_lcp(x, BandOperator(K)).force) * x.size / (2 * np.pi) for x in g]
    assert bare[1] >= 6.0 * bare[0]
    layer = [
        np.max(solve_lcp(x, BandOperator(K), tread=1e-4).force) * x.size / (2 * np.pi) for x in g
    ]
    assert layer[1] == pytest.approx(layer[0], rel=1e-4)


def test_layer_lengthens_the_patch():
    bare = solve_contact(A, H, K)
    lengths = [solve_contact(A, H, K, tread_compliance=c).patch_length for c in (1e-7, 1e-6, 1e-5)]
    assert bare.patch_length < lengths[0] < lengths[1] < lengths[2]
    assert lengths[1] >= 1.5 * bare.patch_length  # c K = 3e-4: markedly longer already
    # below the bare band's patch threshold there is a patch, not a point contact
    assert solve_contact(A, 0.002, K).regime == "point"
    assert solve_contact(A, 0.002, K, tread_compliance=1e-6).regime == "patch"


def test_exact_method_uses_the_discretised_solution():
    sol = solve_contact(A, H, K, tread_compliance=1e-5)
    assert sol.method == "discrete" and "tread layer" in sol.note
    with pytest.raises(ContactSolverError, match="tread layer"):
        solve_semianalytic(contact_problem(A, H, K, tread_compliance=1e-5))
    assert sol.to_dict()["tread_compliance_c"] == 1e-5


def test_load_deflection_and_calibration_take_the_layer():
    curve = load_deflection(A, [0.01, 0.02], K, tread_compliance=1e-5)
    direct = solve_contact(A, 0.02, K, tread_compliance=1e-5)
    assert curve.load_parameter[1] == pytest.approx(direct.load_parameter, rel=1e-12)
    assert curve.to_dict()["tread_compliance_c"] == 1e-5
    length = exact_patch_length(A, 0.02, K, tread_compliance=1e-5)
    assert length == pytest.approx(direct.patch_length, rel=1e-12)
    assert calibrate_K_exact(A, 0.02, length, tread_compliance=1e-5) == pytest.approx(K, rel=1e-4)
    # a footprint longer than the bare band's is explained by a softer band without the layer
    assert calibrate_K_exact(A, 0.02, length) > K


@pytest.mark.parametrize("bad", [-1e-3, np.nan, np.inf, 2e6, [1e-3, 2e-3], True, "x"])
def test_bad_tread_compliance_is_refused(bad):
    with pytest.raises(ParameterError, match="tread_compliance"):
        solve_contact(A, H, K, tread_compliance=bad)


def test_report_criterion_refuses_the_layer():
    with pytest.raises(ParameterError, match=r"tread_compliance.*bare band"):
        solve_contact(A, H, K, method="report", tread_compliance=1e-5)


def test_tread_compliance_group():
    """``c = E h^3/(12 a^4 k_tr)``: ``c K = (k/a)/k_tr`` with ``K = 12 (k/E)(a/h)^3``."""
    a, h, E, k, k_tr = 0.3, 0.008, 2e8, 1.5e5, 4e8
    c = float(tread_compliance(a, h, E, k_tr))
    assert c * 12.0 * (k / E) * (a / h) ** 3 == pytest.approx((k / a) / k_tr, rel=1e-14)
    with pytest.raises(ParameterError, match="tread_stiffness"):
        tread_compliance(a, h, E, 0.0)


CLI_BASE = ["--radius", "0.35", "--deflection", "0.025", "--K", "336"]


def _json(capsys, *argv):
    code = main([*argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def _status(argv):
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def test_cli_tread_options(capsys, tmp_path):
    out = _json(capsys, "contact", *CLI_BASE, "--tread-compliance", "1e-5")
    assert out["tread_compliance_c"] == 1e-5 and out["line_loads"] == []
    direct = solve_contact(A, H, K, tread_compliance=1e-5)
    assert out["load_parameter"] == pytest.approx(direct.load_parameter, rel=1e-12)
    dims = ["--thickness", "10mm", "--modulus", "100MPa"]
    out = _json(capsys, "contact", *CLI_BASE, "--tread-stiffness", "500MPa/m", *dims)
    c = float(tread_compliance(A, 0.01, 1e8, 5e8))
    assert out["tread_compliance_c"] == pytest.approx(c, rel=1e-12)
    assert _json(capsys, "contact", *CLI_BASE)["tread_compliance_c"] == 0.0
    target = tmp_path / "curve.csv"
    curve = _json(
        capsys,
        "load-deflection",
        "--radius", "0.35", "--K", "336", "--deflections", "10mm,20mm",
        "--tread-compliance", "1e-5", "--out", str(target),
    )  # fmt: skip
    assert curve["tread_compliance_c"] == 1e-5
    fit = _json(
        capsys,
        "calibrate",
        "--radius", "0.35", "--deflection", "20mm", "--patch-length", f"{direct.patch_length}",
        "--method", "exact", "--tread-compliance", "1e-5",
    )  # fmt: skip
    assert fit["tread_compliance_c"] == 1e-5


@pytest.mark.parametrize(
    ("command", "extra", "named"),
    [
        ("contact", ["--tread-compliance", "-1"], "--tread-compliance"),
        ("contact", ["--tread-compliance", "inf"], "--tread-compliance"),
        ("contact", ["--tread-stiffness", "500MPa/m"], "--thickness"),
        ("contact", ["--tread-stiffness", "500MPa/m", "--thickness", "1cm"], "--modulus"),
        (
            "contact",
            ["--tread-stiffness", "0", "--thickness", "1cm", "--modulus", "1GPa"],
            "--tread-stiffness",
        ),
        (
            "contact",
            ["--tread-stiffness", "1e-6", "--thickness", "1cm", "--modulus", "1GPa"],
            "--tread-stiffness",  # c = 1.9e8, beyond the limit
        ),
        (
            "contact",
            ["--tread-stiffness", "5e8", "--tread-compliance", "1e-5"],
            "--tread-stiffness",
        ),
        ("contact", ["--tread-compliance", "1e-5", "--method", "report"], "--tread-compliance"),
    ],
)
def test_cli_tread_errors_name_the_option(capsys, command, extra, named):
    code = _status([command, *CLI_BASE, *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"error: {named} = " in err


def test_cli_calibrate_report_refuses_the_layer(capsys):
    argv = ["calibrate", "--radius", "0.35", "--deflection", "20mm", "--patch-length", "60mm"]
    assert _status([*argv, "--tread-compliance", "1e-5"]) == 2
    assert "error: --tread-compliance = " in capsys.readouterr().err
