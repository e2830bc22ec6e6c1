"""The surfaces for transient cleat tests: a step in the road, a row of cleats, a drum's cleat.

References are independent of the surfaces' code: the level road's closed form written out,
distances to wall points computed by hand, brute-force ray marching (:func:`test_surfaces.march`)
against a point-in-solid test of each surface, and the single :class:`Cleat` and
:class:`Drum` the new surfaces reduce to.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from test_contact_cli import BASE, run_json, status
from test_surfaces import march

from tireshell.cli.options import surface_from
from tireshell.cli.parser import build_parser
from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Cleat, Cleats, Drum, DrumCleat, FlatRoad, Step

A, H = 0.35, 0.03
ROAD = A - H  # depth of the level road below the axle [m]


def level_gap(depth: float, theta: np.ndarray) -> np.ndarray:
    """Gap of a level road ``depth`` below the axle: ``1 - depth / (a cos theta)``."""
    return 1.0 - depth / (A * np.cos(theta))


def ray_to(x: float, y: float) -> tuple[np.ndarray, float]:
    """The ray from the axle through the point ``(x, y)`` and the gap of a surface there."""
    return np.array(math.atan2(x, -y)), 1.0 - math.hypot(x, y) / A


def marched(inside, theta: np.ndarray, nearest: float, farthest: np.ndarray) -> np.ndarray:
    """Gap by ray marching into the solid ``inside(x, y)`` from ``nearest`` to ``farthest``."""
    return 1.0 - march(inside, theta, nearest * (1.0 - 1e-9), farthest * (1.0 + 1e-9)) / A


# --------------------------------------------------------------------------------------------
# Step
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("height", [0.01, -0.01])
def test_step_is_a_level_road_on_each_side_away_from_the_wall(height: float) -> None:
    step = Step(height, position=0.05)
    behind = np.arctan(np.linspace(-0.2, 0.03, 40) / ROAD)  # x < 0.03 on the level road
    beyond = np.arctan(np.linspace(0.07, 0.3, 40) / (ROAD - height))  # x > 0.07 on the new one
    np.testing.assert_allclose(step.gap(A, H, behind), level_gap(ROAD, behind), rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        step.gap(A, H, beyond), level_gap(ROAD - height, beyond), rtol=0, atol=1e-15
    )
    assert np.all(step.pieces(A, H, behind) == 0) and np.all(step.pieces(A, H, beyond) == 2)


def test_step_up_wall_and_ramp_by_hand() -> None:
    # the wall x = 0.05 from y = -0.32 to -0.30, the ramp from (0.04, -0.32) to (0.06, -0.30):
    # both pass through (0.05, -0.31), so the ray there meets each at hypot(0.05, 0.31)
    theta, gap = ray_to(0.05, -0.31)
    for step in (Step(0.02, 0.05), Step(0.02, 0.05, ramp=0.02)):
        assert float(step.gap(A, H, theta)) == pytest.approx(gap, rel=0, abs=1e-15)
        assert int(step.pieces(A, H, theta)) == 1
    # up the ramp a quarter: (0.055, -0.305)
    theta, gap = ray_to(0.055, -0.305)
    assert float(Step(0.02, 0.05, ramp=0.02).gap(A, H, theta)) == pytest.approx(gap, abs=1e-15)


def test_step_down_behind_the_axle_shows_its_wall() -> None:
    # the road drops 20 mm at x = -0.05: the wall faces the axle, whose ray to (-0.05, -0.33)
    # meets it; under the axle the road is 20 mm lower
    step = Step(-0.02, position=-0.05)
    theta, gap = ray_to(-0.05, -0.33)
    assert float(step.gap(A, H, theta)) == pytest.approx(gap, abs=1e-15)
    assert int(step.pieces(A, H, theta)) == 1
    assert float(step.gap(A, H, 0.0)) == pytest.approx((H - 0.02) / A, abs=1e-15)


STEPS = [
    Step(0.01, 0.05),
    Step(-0.01, 0.05),
    Step(0.01, -0.05),
    Step(-0.02, -0.04),
    Step(0.015, 0.02, ramp=0.05),
    Step(-0.015, -0.02, ramp=0.05),
]


@pytest.mark.parametrize("step", STEPS, ids=repr)
def test_step_gap_matches_ray_marching(step: Step) -> None:
    theta = np.linspace(-0.6, 0.6, 241) + 1e-4

    def inside(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        rise = np.clip((x - step.position) / max(step.ramp, 1e-300) + 0.5, 0.0, 1.0)
        return y <= -ROAD + step.height * rise

    deepest = ROAD - min(step.height, 0.0)
    reference = marched(inside, theta, ROAD - max(step.height, 0.0), deepest / np.cos(theta))
    np.testing.assert_allclose(step.gap(A, H, theta), reference, rtol=0, atol=1e-11)
    # the wall is seen where it faces the axle (a step up ahead, down behind), a ramp always
    seen = step.ramp > 0.0 or (step.height > 0.0) == (step.position > 0.0)
    expected = {0, 1, 2} if seen else {0, 2}
    assert set(np.unique(step.pieces(A, H, theta)).tolist()) == expected


def test_step_of_no_height_is_the_flat_road() -> None:
    theta = np.linspace(-1.4, 1.4, 281)
    flat = FlatRoad().gap(A, H, theta)
    for ramp in (0.0, 0.03):
        np.testing.assert_allclose(Step(0.0, 0.02, ramp).gap(A, H, theta), flat, atol=1e-15)
        # and a step of 1 nm differs from the road by no more than 1 nm / (a cos theta)
        tiny = Step(1e-9, 0.02, ramp).gap(A, H, theta) - flat
        assert np.all(np.abs(tiny) <= 1e-9 / (A * np.cos(theta)) * (1 + 1e-6))
    assert np.all(np.isneginf(Step(0.01, 0.02).gap(A, H, np.array([1.6, -2.0]))))


def test_step_travelled_moves_it_back() -> None:
    step = Step(0.01, position=0.2, ramp=0.01)
    moved = step.travelled(0.15)
    assert (moved.height, moved.ramp) == (0.01, 0.01)
    assert moved.position == pytest.approx(0.05, abs=1e-16)
    theta = np.linspace(-0.5, 0.5, 101)
    np.testing.assert_array_equal(
        moved.gap(A, H, theta), Step(0.01, 0.2 - 0.15, 0.01).gap(A, H, theta)
    )
    # beyond the step the tire stands on the upper level: the deflection grows by the height
    climbed = step.travelled(1.0)
    assert float(climbed.gap(A, H, 0.0)) == pytest.approx((H + 0.01) / A, abs=1e-15)


def test_step_elevation() -> None:
    np.testing.assert_allclose(
        Step(0.01, 0.1, ramp=0.02).elevation([0.0, 0.09, 0.1, 0.105, 0.11, 0.2]),
        [0.0, 0.0, 0.005, 0.0075, 0.01, 0.01],
        atol=1e-15,
    )
    np.testing.assert_array_equal(Step(-0.01, 0.1).elevation([0.0, 0.1, 0.2]), [0.0, -0.01, -0.01])


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        (dict(height=float("nan")), "step_height"),
        (dict(height=1e13), "step_height"),
        (dict(height=0.01, position=float("inf")), "step_position"),
        (dict(height=0.01, ramp=-0.01), "step_ramp"),
        (dict(height=0.01, ramp=[0.0, 0.1]), "step_ramp"),
    ],
)
def test_step_rejects_bad_parameters(kwargs: dict, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        Step(**kwargs)
    assert info.value.name == name


def test_step_up_to_the_axle_is_rejected_wherever_it_is() -> None:
    for position in (0.0, 5.0, -5.0):
        with pytest.raises(ParameterError) as info:
            Step(ROAD, position).gap(A, H, 0.0)
        assert info.value.name == "step_height"
    Step(-10.0, 0.1).validate(A, H)  # any step down fits


# --------------------------------------------------------------------------------------------
# A row of cleats
# --------------------------------------------------------------------------------------------

THETA = np.linspace(-0.6, 0.6, 481)


@pytest.mark.parametrize(
    "cleat",
    [Cleat(0.01, 0.02, 0.03), Cleat(0.01, 0.04, -0.02, "round")],
    ids=repr,
)
def test_one_cleat_in_a_row_is_the_cleat(cleat: Cleat) -> None:
    row = Cleats((cleat,))
    np.testing.assert_array_equal(row.gap(A, H, THETA), cleat.gap(A, H, THETA))
    np.testing.assert_array_equal(row.pieces(A, H, THETA), cleat.pieces(A, H, THETA))
    np.testing.assert_array_equal(row.elevation(THETA * 0.1), cleat.elevation(THETA * 0.1))
    assert Cleats.across([cleat.position], cleat.height, cleat.width, cleat.shape) == row


def test_a_row_is_the_nearest_of_its_cleats() -> None:
    first, second = Cleat(0.01, 0.02, -0.06), Cleat(0.005, 0.03, 0.05, "round")
    row = Cleats((second, first))  # in any order: kept in road order
    assert row.cleats == (first, second)
    # the nearest hit is the largest gap
    expected = np.maximum(first.gap(A, H, THETA), second.gap(A, H, THETA))
    np.testing.assert_array_equal(row.gap(A, H, THETA), expected)
    # each cleat is hit somewhere, and the pieces tell them apart: the top of the first, the
    # round second (3 k + piece)
    pieces = row.pieces(A, H, THETA)
    assert {0, 2, 4} <= set(np.unique(pieces)) <= {0, 1, 2, 3, 4}
    theta_top, _ = ray_to(-0.06, -(ROAD - 0.01))
    assert int(row.pieces(A, H, theta_top)) == 2
    assert int(row.pieces(A, H, np.array(math.atan2(0.05, ROAD)))) == 4


def test_a_row_matches_ray_marching() -> None:
    row = Cleats(
        (Cleat(0.01, 0.02, -0.04), Cleat(0.006, 0.03, 0.0, "round"), Cleat(0.01, 0.02, 0.05))
    )
    theta = np.linspace(-0.4, 0.4, 211) + 1e-4

    def inside(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return y <= -ROAD + row.elevation(x)

    reference = marched(inside, theta, ROAD - 0.01, ROAD / np.cos(theta))
    np.testing.assert_allclose(row.gap(A, H, theta), reference, rtol=0, atol=1e-11)


def test_overlapping_cleats_are_refused_touching_ones_taken() -> None:
    with pytest.raises(ParameterError) as info:
        Cleats.across([0.3, 0.0, 0.019], 0.01, 0.02)
    assert info.value.name == "cleat_positions"
    assert info.value.where == "element 2"  # as given, not in road order
    with pytest.raises(ParameterError) as info:
        Cleats((Cleat(0.01, 0.1, 0.0), Cleat(0.01, 0.02, 0.3), Cleat(0.01, 0.02, 0.05)))
    assert info.value.name == "cleat_positions" and info.value.where == "element 2"
    Cleats.across([0.0, 0.02], 0.01, 0.02)  # touching


@pytest.mark.parametrize("bad", [(), [], None, 1.0, "cleat", [Cleat(0.01, 0.02), FlatRoad()]])
def test_a_row_needs_cleats(bad: object) -> None:
    with pytest.raises(ParameterError) as info:
        Cleats(bad)  # type: ignore[arg-type]
    assert info.value.name == "cleats"


@pytest.mark.parametrize("positions", [[], [[0.0, 0.1]], [0.0, float("nan")], "abc"])
def test_a_row_needs_positions(positions: object) -> None:
    with pytest.raises(ParameterError) as info:
        Cleats.across(positions, 0.01, 0.02)  # type: ignore[arg-type]
    assert info.value.name == "cleat_positions"


def test_a_row_travels_and_may_lie_beyond_reach() -> None:
    row = Cleats.across([0.5, 1.0, 1.5], 0.01, 0.02)
    row.validate(A, H)  # beyond the band's reach for now: unlike a single cleat
    with pytest.raises(ParameterError):
        Cleat(0.01, 0.02, 0.5).validate(A, H)
    moved = row.travelled(1.0)
    assert [c.position for c in moved.cleats] == pytest.approx([-0.5, 0.0, 0.5])
    np.testing.assert_array_equal(moved.gap(A, H, THETA), Cleat(0.01, 0.02).gap(A, H, THETA))
    with pytest.raises(ParameterError) as info:
        Cleats((Cleat(0.01, 0.02, 0.0), Cleat(ROAD, 0.02, 0.1))).validate(A, H)
    assert info.value.name == "cleat_height"


def test_contact_on_a_row_of_one_is_that_on_the_cleat() -> None:
    cleat = Cleat(0.005, 0.02, 0.03)
    alone = solve_contact(A, H, 336.0, cleat, nodes=2048)
    row = solve_contact(A, H, 336.0, Cleats((cleat, Cleat(0.005, 0.02, 0.9))), nodes=2048)
    assert row.load_parameter == pytest.approx(alone.load_parameter, rel=1e-12)
    np.testing.assert_allclose(row.zones, alone.zones, rtol=0, atol=1e-15)
    assert len(row.zones) == len(alone.zones) > 0


# --------------------------------------------------------------------------------------------
# A cleat on a drum
# --------------------------------------------------------------------------------------------

R = 0.8  # drum radius [m]
D = ROAD + R  # axle to drum centre [m]


def drum_point(r: float, angle: float) -> tuple[float, float]:
    """The point at distance ``r`` from the drum's centre, ``angle`` from its top, ahead +."""
    return r * math.sin(angle), -D + r * math.cos(angle)


@pytest.mark.parametrize("shape", ["rect", "round"])
def test_a_drum_cleat_far_round_the_drum_is_the_drum(shape: str) -> None:
    theta = np.linspace(-0.3, 0.3, 121)
    for angle in (math.pi / 2, -math.pi / 2, math.pi):
        cleat = DrumCleat(R, 0.01, 0.03, angle, shape)
        np.testing.assert_array_equal(cleat.gap(A, H, theta), Drum(R).gap(A, H, theta))
        assert np.all(cleat.pieces(A, H, theta) == 0)


@pytest.mark.parametrize("shape", ["rect", "round"])
def test_a_drum_cleat_on_top_adds_its_height_under_the_axle(shape: str) -> None:
    cleat = DrumCleat(R, 0.01, 0.03, 0.0, shape)
    drum = float(Drum(R).gap(A, H, 0.0))
    assert drum == pytest.approx(H / A, abs=1e-15)
    assert float(cleat.gap(A, H, 0.0)) == pytest.approx(drum + 0.01 / A, abs=1e-15)
    assert int(cleat.pieces(A, H, np.array(0.0))) == (2 if shape == "rect" else 1)


def test_a_rect_drum_cleat_by_hand() -> None:
    # at 0.1 rad ahead, 30 mm of arc: radial walls at 0.1 -+ 0.01875 rad; the rear wall faces
    # the axle, whose ray to its middle (R + 5 mm from the centre) meets it there
    half = 0.03 / (2 * R)
    cleat = DrumCleat(R, 0.01, 0.03, 0.1)
    theta, gap = ray_to(*drum_point(R + 0.005, 0.1 - half))
    assert float(cleat.gap(A, H, theta)) == pytest.approx(gap, abs=1e-14)
    assert int(cleat.pieces(A, H, theta)) == 1
    # the ray to the middle of its top meets the top, R + 10 mm from the centre
    theta, gap = ray_to(*drum_point(R + 0.01, 0.1))
    assert float(cleat.gap(A, H, theta)) == pytest.approx(gap, abs=1e-14)
    assert int(cleat.pieces(A, H, theta)) == 2


def test_a_round_drum_cleat_rises_from_the_drum_at_the_ends_of_its_arc() -> None:
    half = 0.04 / (2 * R)
    cleat = DrumCleat(R, 0.01, 0.04, 0.05, "round")
    for side in (-1.0, 1.0):  # just outside its arc the drum; just inside, above the drum
        outside, gap = ray_to(*drum_point(R, 0.05 + side * 1.001 * half))
        assert float(cleat.gap(A, H, outside)) == pytest.approx(gap, abs=1e-14)
        inside, gap = ray_to(*drum_point(R, 0.05 + side * 0.999 * half))
        assert float(cleat.gap(A, H, inside)) > gap + 1e-7
    theta, gap = ray_to(*drum_point(R + 0.01, 0.05))  # its top, the circle's nearest point
    assert float(cleat.gap(A, H, theta)) == pytest.approx(gap, abs=1e-9)


DRUM_CLEATS = [
    DrumCleat(0.8, 0.01, 0.03, 0.0),
    DrumCleat(0.8, 0.01, 0.03, 0.1),
    DrumCleat(0.3, 0.02, 0.06, -0.2),
    DrumCleat(0.8, 0.01, 0.04, 0.05, "round"),
    DrumCleat(0.3, 0.02, 0.1, -0.15, "round"),
]


@pytest.mark.parametrize("cleat", DRUM_CLEATS, ids=repr)
def test_a_drum_cleat_matches_ray_marching(cleat: DrumCleat) -> None:
    r, c, half, at = (
        cleat.drum_radius,
        cleat.height,
        cleat.width / (2 * cleat.drum_radius),
        cleat.angle,
    )
    d = ROAD + r
    top = r + c
    if cleat.shape == "round":  # the circle through the arc's ends and the top
        low = r * math.cos(half)
        k = (top**2 - r**2) / (2 * (top - low))  # its centre on the cleat's radius
        rho = top - k

    def inside(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        u, v = x, y + d  # from the drum centre
        dist, angle = np.hypot(u, v), np.arctan2(u, v)
        if cleat.shape == "rect":
            off = np.angle(np.exp(1j * (angle - at)))
            bar = (np.abs(off) <= half) & (dist <= top)
        else:
            bar = np.hypot(u - k * math.sin(at), v - k * math.cos(at)) <= rho
        return (dist <= r) | bar

    theta = np.linspace(-0.5, 0.5, 241) + 1e-4
    theta = theta[np.abs(d * np.sin(theta)) < 0.999 * r]
    far = d * np.cos(theta) - np.sqrt(r**2 - (d * np.sin(theta)) ** 2)  # the drum itself
    reference = marched(inside, theta, ROAD - c, far)
    np.testing.assert_allclose(cleat.gap(A, H, theta), reference, rtol=0, atol=1e-11)
    assert np.sum(reference > Drum(r).gap(A, H, theta) + 1e-6) > 10  # the cleat is hit


@pytest.mark.parametrize("shape", ["rect", "round"])
def test_a_drum_cleat_mirrors(shape: str) -> None:
    theta = np.linspace(-0.4, 0.4, 161)
    ahead = DrumCleat(R, 0.01, 0.03, 0.07, shape).gap(A, H, theta)
    behind = DrumCleat(R, 0.01, 0.03, -0.07, shape).gap(A, H, -theta)
    np.testing.assert_allclose(ahead, behind, rtol=0, atol=1e-14)
    on_top = DrumCleat(R, 0.01, 0.03, 0.0, shape).gap(A, H, theta)
    np.testing.assert_allclose(on_top, on_top[::-1], rtol=0, atol=1e-14)


def test_the_drum_turns_its_cleat_under_the_tire() -> None:
    theta = np.linspace(-0.4, 0.4, 161)
    cleat = DrumCleat(R, 0.01, 0.03, 0.3)
    arrived = cleat.travelled(R * 0.3)
    assert arrived.angle == pytest.approx(0.0, abs=1e-15)
    assert float(arrived.gap(A, H, 0.0)) == pytest.approx((H + 0.01) / A, abs=1e-15)
    # it passes on behind, and comes round again after a turn
    assert cleat.travelled(R * 0.6).angle == pytest.approx(-0.3)
    np.testing.assert_allclose(
        cleat.travelled(2 * math.pi * R).gap(A, H, theta), cleat.gap(A, H, theta), atol=1e-13
    )
    assert cleat.drum == Drum(R)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        (dict(drum_radius=0.0), "drum_radius"),
        (dict(height=-0.01), "cleat_height"),
        (dict(width=0.0), "cleat_width"),
        (dict(width=math.pi * R), "cleat_width"),  # half the drum round
        (dict(angle=float("nan")), "cleat_angle"),
        (dict(angle=[0.0, 1.0]), "cleat_angle"),
        (dict(shape="square"), "cleat_shape"),
    ],
)
def test_a_drum_cleat_rejects_bad_parameters(kwargs: dict, name: str) -> None:
    good = dict(drum_radius=R, height=0.01, width=0.03, angle=0.0, shape="rect")
    with pytest.raises(ParameterError) as info:
        DrumCleat(**{**good, **kwargs})
    assert info.value.name == name


def test_a_drum_cleat_up_to_the_axle_is_rejected_wherever_it_is() -> None:
    for angle in (0.0, 2.0):
        with pytest.raises(ParameterError) as info:
            DrumCleat(R, ROAD, 0.03, angle).gap(A, H, 0.0)
        assert info.value.name == "cleat_height"


# --------------------------------------------------------------------------------------------
# The command line
# --------------------------------------------------------------------------------------------

STEP = ["--surface", "step", "--step-height", "10mm", "--step-position", "30mm"]
ROW = ["--cleat-positions", "-40mm,0,2in", "--cleat-height", "5mm", "--cleat-width", "20mm"]
ON_DRUM = ["--drum-radius", "33.6in", "--cleat-height", "5mm", "--cleat-width", "20mm"]


@pytest.mark.parametrize(
    ("extra", "surface"),
    [
        (STEP, {"type": "step", "step_height_m": 0.01, "step_position_m": 0.03, "step_ramp_m": 0}),
        (
            ["--step-height", "-0.5in", "--step-ramp", "1in"],
            {"type": "step", "step_height_m": -0.0127, "step_position_m": 0, "step_ramp_m": 0.0254},
        ),
        (
            ROW,
            {
                "type": "cleats",
                "cleat_positions_m": [-0.04, 0.0, 0.0508],
                "cleat_height_m": 0.005,
                "cleat_width_m": 0.02,
                "cleat_shape": "rect",
            },
        ),
        (
            [*ON_DRUM, "--cleat-angle", "2deg", "--cleat-shape", "round"],
            {
                "type": "drum-cleat",
                "drum_radius_m": 0.85344,
                "cleat_height_m": 0.005,
                "cleat_width_m": 0.02,
                "cleat_angle_rad": math.radians(2.0),
                "cleat_shape": "round",
            },
        ),
    ],
    ids=["step", "ramp down", "cleats", "drum-cleat"],
)
def test_contact_on_the_new_surfaces(capsys, extra: list[str], surface: dict) -> None:
    out = run_json(capsys, "contact", *BASE, *extra)
    assert out["surface"].keys() == surface.keys()
    for key, value in surface.items():
        assert out["surface"][key] == (value if isinstance(value, str) else pytest.approx(value))
    assert out["regime"] in ("point", "patch", "multiple") and out["load_parameter"] > 0


def test_contact_on_a_drum_cleat_on_top_is_symmetric(capsys) -> None:
    out = run_json(capsys, "contact", *BASE, "--surface", "drum-cleat", *ON_DRUM)
    assert out["surface"]["cleat_angle_rad"] == 0.0
    assert abs(out["horizontal_load_parameter"]) < 1e-9 * out["load_parameter"]
    drum = run_json(capsys, "contact", *BASE, "--drum-radius", "33.6in", "--method", "discrete")
    assert out["load_parameter"] > drum["load_parameter"]  # the cleat presses it further in


def test_load_deflection_on_a_step(capsys, tmp_path) -> None:
    argv = ["load-deflection", "--radius", "14.43in", "--K", "336", *STEP,
            "--deflections", "5mm,10mm,15mm", "--out", str(tmp_path / "step.csv")]  # fmt: skip
    out = run_json(capsys, *argv)
    assert out["surface"]["type"] == "step"


TRANSIENT = [
    "transient", "--radius", "14.43in", "--thickness", "0.3in", "--width", "7in",
    "--modulus", "3e4psi", "--density", "1100kg/m^3", "--K", "336", "--deflection", "1in",
    "--speed", "40km/h", "--duration", "0.01", "--dt", "5e-4", "--nodes", "2048",
]  # fmt: skip


@pytest.mark.parametrize(
    "extra",
    [
        ["--surface", "step", "--step-height", "10mm", "--step-position", "100mm"],
        ["--cleat-positions", "100mm,150mm", "--cleat-height", "10mm", "--cleat-width", "20mm"],
        [*ON_DRUM, "--cleat-angle", "6deg"],
    ],
    ids=["step", "cleats", "drum-cleat"],
)
def test_transient_on_the_new_surfaces(capsys, extra: list[str]) -> None:
    out = run_json(capsys, *TRANSIENT, *extra)
    assert out["steps"] == 20 and out["static_load_N"] > 0
    assert json.dumps(out)  # plain JSON


@pytest.mark.parametrize(
    ("extra", "name"),
    [
        (["--surface", "step"], "--step-height"),
        (["--step-height", "40cm"], "--step-height"),  # to the axle
        (["--step-height", "1cm", "--step-ramp", "-1cm"], "--step-ramp"),
        (["--step-height", "1cm", "--drum-radius", "1m"], "--step-height"),
        (["--surface", "step", "--step-height", "1cm", "--cleat-height", "1cm"], "--cleat-height"),
        (
            ["--cleat-positions", "0,10mm", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--cleat-positions",
        ),
        (
            ["--cleat-positions", ",", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--cleat-positions",
        ),
        (
            ["--cleat-positions", "0,1psi", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--cleat-positions",
        ),
        (
            ["--surface", "cleats", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--cleat-positions",
        ),
        (["--cleat-positions", "0", "--cleat-width", "2cm"], "--cleat-height"),
        (
            [
                "--cleat-positions",
                "0",
                "--cleat-height",
                "5mm",
                "--cleat-width",
                "2cm",
                "--cleat-position",
                "1cm",
            ],
            "--cleat-position",
        ),
        (
            ["--cleat-angle", "1deg", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--drum-radius",
        ),
        ([*ON_DRUM, "--cleat-angle", "1psi"], "--cleat-angle"),
        (
            [
                "--surface",
                "drum-cleat",
                "--drum-radius",
                "1cm",
                "--cleat-height",
                "5mm",
                "--cleat-width",
                "4cm",
            ],
            "--cleat-width",
        ),
        (
            [
                "--surface",
                "drum-cleat",
                *ON_DRUM[:2],
                "--cleat-height",
                "40cm",
                "--cleat-width",
                "2cm",
            ],
            "--cleat-height",
        ),
        (["--surface", "cleat", "--cleat-angle", "1deg"], "--cleat-angle"),
        (["--cleat-positions", "0", "--cleat-angle", "1deg"], "--cleat-angle"),
    ],
)
def test_bad_new_surface_options_are_named(capsys, extra: list[str], name: str) -> None:
    assert status(["contact", *BASE, *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert err.split(": error: ", 1)[1].startswith(f"{name} "), err


@pytest.mark.parametrize(
    ("extra", "name"),
    [
        (["--surface", "step"], "--step-height"),
        (
            ["--surface", "cleats", "--cleat-height", "5mm", "--cleat-width", "2cm"],
            "--cleat-positions",
        ),
        (
            ["--surface", "drum-cleat", "--drum-radius", "1m", "--cleat-width", "2cm"],
            "--cleat-height",
        ),
        (["--surface", "flat", "--step-ramp", "1cm"], "--step-ramp"),
    ],
)
def test_surface_from_names_the_option(extra: list[str], name: str) -> None:
    parser, _ = build_parser()
    args = parser.parse_args(["contact", *BASE, *extra])
    with pytest.raises(ParameterError) as info:
        surface_from(args)
    assert info.value.name == name
