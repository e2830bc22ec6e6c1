"""The stepping LCP (one operator, many gaps) against the general contact solver."""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.operator import BandOperator
from tireshell.contact.grid import grid
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.stepping import MODIFIED_MAX, SteppingLcp
from tireshell.contact.surfaces import Cleat, FlatRoad

NODES = 2048
THETA = grid(NODES)
# a step operator: K + mu m_f, with the odd terms of rolling and the gyroscopic term
STEP_OPS = [BandOperator(336.0 + 2e6), BandOperator(336.0 + 2e6, 5.0, 3.0, 1.2e4)]


def gaps(surface, deflections):
    return [surface.gap_values(0.35, h, THETA) for h in deflections]


@pytest.mark.parametrize("operator", STEP_OPS)
@pytest.mark.parametrize("tread", [0.0, 0.05])
def test_a_sequence_of_steps_matches_the_general_solver(operator, tread):
    # the deflection and a cleat moving through the patch: sets that grow, shrink, split
    # and move by more than MODIFIED_MAX nodes (the base is refactorised)
    lcp = SteppingLcp.of_operator(operator, NODES, tread=tread)
    problems = gaps(FlatRoad(), np.linspace(0.01, 0.03, 5)) + [
        Cleat(0.008, 0.02, position=x).gap_values(0.35, 0.02, THETA)
        for x in np.linspace(0.12, -0.12, 9)
    ] + gaps(FlatRoad(), [0.02, 0.004, -0.01, 0.015])  # fmt: skip
    start = None
    for g in problems:
        step = lcp.solve(g, start)
        reference = solve_lcp(g, operator, tread=tread)
        scale = max(float(reference.force.max()), 1e-300)
        assert np.allclose(step.force, reference.force, atol=1e-7 * scale), g.max()
        assert np.allclose(step.deflection, reference.deflection, atol=1e-9)
        start = np.flatnonzero(step.force > 0.0)
    assert lcp.factorisations > 1  # the sets moved further than MODIFIED_MAX from a base
    assert MODIFIED_MAX < 200


def test_the_answer_is_complementary():
    operator = STEP_OPS[1]
    lcp = SteppingLcp.of_operator(operator, NODES)
    g = Cleat(0.01, 0.02, position=0.03).gap_values(0.35, 0.02, THETA)
    step = lcp.solve(g)
    w = step.deflection - g
    finite = np.isfinite(g)
    assert step.force.min() >= 0.0
    assert w[finite].min() > -1e-12
    assert abs(step.force @ np.where(finite, w, 0.0)) < 1e-10 * step.force.sum()


def test_no_contact_gives_no_force():
    lcp = SteppingLcp.of_operator(STEP_OPS[0], NODES)
    step = lcp.solve(FlatRoad().gap_values(0.35, -0.01, THETA), np.arange(5))
    assert not step.force.any() and not step.deflection.any()


@pytest.mark.parametrize("steps", [1, 2])
def test_the_fallbacks_give_the_same_answer(monkeypatch, steps):
    # pivoting cut short: the penetrated nodes' LCP by Lemke (few of them: a band pressed on
    # the cleat's edge) or the general solver (a whole patch) take over, with the same result
    import tireshell.contact.stepping as stepping

    monkeypatch.setattr(stepping, "PIVOT_STEPS", steps)
    operator = STEP_OPS[1]
    lcp = SteppingLcp.of_operator(operator, NODES)
    for g in [
        Cleat(0.01, 0.02, position=0.06).gap_values(0.35, -0.005, THETA),  # the cleat alone
        FlatRoad().gap_values(0.35, 0.02, THETA),
    ]:
        step = lcp.solve(g)
        reference = solve_lcp(g, operator)
        assert np.allclose(step.force, reference.force, atol=1e-7 * reference.force.max())
    assert lcp.candidate_solves + lcp.general_solves >= 1
