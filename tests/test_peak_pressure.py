"""The contact pressure in pascals: ``p = q E h^3/(12 a^3)`` (Eqs. 11, 12) or ``q k/K`` (Eq. 17).

Checked by hand at the patch centre (the band follows the road there, so ``q(0) = L[g](0) =
(K + 8) H/a - 7`` in closed form), against the Winkler foundation alone (``k`` times the
deflection ``zeta``, with ``E h^3`` eliminated), and by the load integral: the pressure on the
band of width ``b`` over ``a dtheta``, with the line loads, carries the load in newtons.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.band.groups import load_scale, pressure_scale
from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact

A, H, K = 0.35, 0.03, 400.0
R = H / A
Q0 = (K + 8.0) * R - 7.0  # the pressure parameter at the patch centre, by hand


def _json(capsys, *extra: str) -> dict:
    argv = ["contact", "--radius", str(A), "--deflection", str(H), "--K", str(K), *extra]
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_peak_pressure_in_pascals_from_the_band_by_hand(capsys):
    out = _json(capsys, "--thickness", "10mm", "--modulus", "100MPa", "--width", "0.15")
    # E h^3/(12 a^3) = 1e8 * 1e-6 / (12 * 0.042875) Pa
    per_q = 1e2 / (12.0 * 0.042875)
    assert out["peak_pressure_parameter"] == pytest.approx(Q0, rel=1e-9)
    assert out["peak_pressure_Pa"] == pytest.approx(Q0 * per_q, rel=1e-9)


def test_peak_pressure_from_the_foundation_is_the_winkler_pressure_plus_bending(capsys):
    # q = K zeta is the foundation pressure k zeta: with k given, p = q k/K; at the centre
    # p = k H/a (1 + 1/K) - k (7 (1 - H/a))/K, the Winkler pressure and the band's bending
    k = 1.0e5
    out = _json(capsys, "--foundation-modulus", str(k), "--width", "0.15")
    winkler = k * R
    assert out["peak_pressure_Pa"] == pytest.approx(
        winkler * (1.0 + 1.0 / K) - 7.0 * (1.0 - R) * k / K, rel=1e-9
    )
    assert abs(out["peak_pressure_Pa"] / winkler - 1.0) < 0.2  # mostly the foundation's


def test_no_dimensions_no_pascals(capsys):
    out = _json(capsys)
    assert out["peak_pressure_Pa"] is None and out["peak_pressure_parameter"] > 0.0


def test_the_pressure_and_line_loads_carry_the_load_in_newtons():
    a, b, h, e = A, 0.15, 0.01, 1.0e8
    sol = solve_contact(a, H, K)
    per_q = pressure_scale(a, thickness=h, modulus=e)
    p = sol.pressure * per_q  # [Pa]
    force = np.trapezoid(p * np.cos(sol.pressure_theta), sol.pressure_theta) * a * b
    edges = sum(x.magnitude * np.cos(x.theta) for x in sol.line_loads)
    edges *= load_scale(a, b, thickness=h, modulus=e)
    assert force + edges == pytest.approx(
        sol.load(load_scale(a, b, thickness=h, modulus=e)), rel=1e-5
    )


def test_pressure_scale_refuses_an_incomplete_band():
    with pytest.raises(ParameterError) as info:
        pressure_scale(A, thickness=0.01)
    assert info.value.name == "modulus"
    with pytest.raises(ParameterError) as info:
        pressure_scale(A, foundation_modulus=1e5)
    assert info.value.name == "K"
