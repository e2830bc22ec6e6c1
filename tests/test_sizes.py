"""Tire size designations: dimensions computed by hand, the load and speed tables, bad input.

The expected dimensions are worked out here from the numbers of each designation (millimetres,
inches and percent as printed), not taken from the parser; the load-index table is checked
against the structure of the standard's series (each 80 indexes a factor of ten), which a
mistyped entry breaks.
"""

from __future__ import annotations

import itertools
import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.io.sizes import (
    BIAS_ASPECT_RANGE,
    BIAS_ASPECT_RATIO,
    LOAD_INDEX_KG,
    SERIES_LESS_ASPECT_RATIO,
    SPEED_SYMBOL_KM_H,
    TYPE_VII_ASPECT_RATIO,
    parse_size,
)

IN = 0.0254  # [m]

# designation, family, W [m], H/W, rim [m], D [m], construction
DIMENSIONS = [
    # metric: D = rim + 2 W AR
    ("205/55R16 91V", "metric", 0.205, 0.55, 16 * IN, 16 * IN + 2 * 0.205 * 0.55, "radial"),
    ("P215/65R15", "metric", 0.215, 0.65, 15 * IN, 0.381 + 0.2795, "radial"),
    ("LT245/75R16 120/116S", "metric", 0.245, 0.75, 0.4064, 0.4064 + 0.3675, "radial"),
    ("235/45ZR18", "metric", 0.235, 0.45, 18 * IN, 0.4572 + 0.2115, "radial"),
    ("195/65R15 91H XL", "metric", 0.195, 0.65, 0.381, 0.381 + 0.2535, "radial"),
    ("205/55 r 16 91 v", "metric", 0.205, 0.55, 0.4064, 0.6319, "radial"),
    ("T145/80D18 103M", "metric", 0.145, 0.80, 18 * IN, 18 * IN + 0.232, "bias"),
    ("195R15C 106/104R", "metric", 0.195, 0.82, 0.381, 0.381 + 2 * 0.195 * 0.82, "radial"),
    # numeric bias: W and rim in inches, D = rim + 2 W 0.91 (the convention)
    ("8.00-14", "bias", 8 * IN, 0.91, 14 * IN, 28.56 * IN, "bias"),
    ("7.50-16", "bias", 7.5 * IN, 0.91, 16 * IN, 29.65 * IN, "bias"),
    # flotation: D x W R rim, inches; H/W = (D - rim) / (2 W)
    ("31x10.50R15 109Q", "flotation", 10.5 * IN, 16 / 21, 15 * IN, 31 * IN, "radial"),
    ("33X12.50R20LT 114Q", "flotation", 12.5 * IN, 13 / 25, 20 * IN, 33 * IN, "radial"),
    # aircraft three-part (bias "-", radial "R", metric in millimetres) and two-part
    ("H44.5x16.5-21", "aircraft", 16.5 * IN, 23.5 / 33, 21 * IN, 44.5 * IN, "bias"),
    ("30x11.5-14.5", "aircraft", 11.5 * IN, 15.5 / 23, 14.5 * IN, 30 * IN, "bias"),
    ("H49x19.0R22", "aircraft", 19 * IN, 27 / 38, 22 * IN, 49 * IN, "radial"),
    ("1400x530R23", "aircraft", 0.53, (1.4 - 23 * IN) / 1.06, 23 * IN, 1.4, "radial"),
    ("49x17", "aircraft", 17 * IN, 29 / 34, 20 * IN, 49 * IN, "bias"),
    ("40x15", "aircraft", 15 * IN, 0.85, (40 - 25.5) * IN, 40 * IN, "bias"),
]


@pytest.mark.parametrize(("text", "family", "w", "ar", "rim", "d", "construction"), DIMENSIONS)
def test_dimensions_by_hand(text, family, w, ar, rim, d, construction) -> None:
    size = parse_size(text)
    assert size.family == family
    assert size.construction == construction
    assert size.section_width == pytest.approx(w, rel=1e-12)
    assert size.aspect_ratio == pytest.approx(ar, rel=1e-12)
    assert size.rim_diameter == pytest.approx(rim, rel=1e-12)
    assert size.overall_diameter == pytest.approx(d, rel=1e-12)


def test_the_example_of_the_issue() -> None:
    # 16 in + 2 x 0.205 x 0.55 m = 0.4064 + 0.2255 = 0.6319 m
    assert parse_size("205/55R16 91V").overall_diameter == pytest.approx(0.6319, abs=1e-12)


def test_every_convention_is_stated() -> None:
    assert any(str(BIAS_ASPECT_RATIO) in a for a in parse_size("8.00-14").assumptions)
    assert any("0.82" in a for a in parse_size("195R15C").assumptions)
    assert SERIES_LESS_ASPECT_RATIO == 0.82
    assert any("rim 20 in" in a for a in parse_size("49x17").assumptions)
    assert any(str(TYPE_VII_ASPECT_RATIO) in a for a in parse_size("40x15").assumptions)
    assert any("lower bound" in a for a in parse_size("235/45ZR18").assumptions)
    assert parse_size("205/55R16 91V").assumptions == ()  # nothing assumed


def test_bias_convention_is_the_middle_of_the_documented_range() -> None:
    assert BIAS_ASPECT_RATIO == pytest.approx(sum(BIAS_ASPECT_RANGE) / 2)
    assert BIAS_ASPECT_RANGE == (0.82, 1.00)  # the range the source gives
    size = parse_size("8.00-14")
    low = 14 + 2 * 8 * 0.82
    high = 14 + 2 * 8 * 1.00
    assert size.overall_diameter == pytest.approx(0.5 * (low + high) * IN, rel=1e-12)
    assert "+-1.4 in" in size.assumptions[0]  # (high - low) / 2 = 1.44 in


@pytest.mark.parametrize(
    ("text", "index", "kg"),
    [
        ("205/55R16 91V", 91, 615),
        ("31x10.50R15 109Q", 109, 1030),
        ("LT245/75R16 120/116S", 120, 1400),
    ],
)
def test_load_index_examples(text, index, kg) -> None:
    size = parse_size(text)
    assert (size.load_index, size.max_load_kg) == (index, kg)


def test_dual_load_index_keeps_both() -> None:
    size = parse_size("LT245/75R16 120/116S")
    assert (size.load_index, size.max_load_kg) == (120, 1400.0)
    assert (size.load_index_dual, size.max_load_dual_kg) == (116, 1250.0)


def test_load_index_table_follows_its_decade_rule() -> None:
    # the ISO 4223 loads are a Renard-like series: index + 80 carries ten times the load; the
    # printed values below 1000 kg are rounded down (46.2 for 46.25), hence the 0.5 %
    assert len(LOAD_INDEX_KG) == 280  # 0 to 279
    for i in range(80, 280):
        assert LOAD_INDEX_KG[i] == pytest.approx(10 * LOAD_INDEX_KG[i - 80], rel=5e-3), i
    steps = [b / a for a, b in itertools.pairwise(LOAD_INDEX_KG)]
    assert min(steps) > 1.01 and max(steps) < 1.05  # 10 ** (1/80) = 1.029 per index


@pytest.mark.parametrize(
    ("text", "symbol", "km_h"),
    [("205/55R16 91V", "V", 240), ("195/65R15 91H", "H", 210), ("LT245/75R16 120/116S", "S", 180),
     ("31x10.50R15 109Q", "Q", 160), ("235/45ZR18 94W", "W", 270), ("235/45ZR18 (94Y)", "(Y)", 300),
     ("235/45ZR18", "Z", 240), ("205/60VR15", "VR", 210), ("165SR13", "S", 180)],
)  # fmt: skip
def test_speed_symbols(text, symbol, km_h) -> None:
    size = parse_size(text)
    assert (size.speed_symbol, size.max_speed_km_h) == (symbol, km_h)


def test_speed_table_rises_in_the_standard_order() -> None:
    order = "A1 A2 A3 A4 A5 A6 A7 A8 B C D E F G J K L M N P Q R S T U H V W Y".split()
    speeds = [SPEED_SYMBOL_KM_H[s] for s in order]
    assert speeds == sorted(speeds) and len(set(speeds)) == len(speeds)


@pytest.mark.parametrize(
    ("text", "part"),
    [
        ("205/5xR16", "the aspect ratio '5x'"),
        ("205/55Q16", "the construction and rim '55Q16'"),
        ("2o5/55R16", "the section width '2o5'"),
        ("205/55R99", "the rim diameter '99'"),
        ("X205/55R16", "the service type 'X'"),
        ("205/55R16 300V", "the load index '300'"),
        ("205/55R16 91I", "the service description '91I'"),
        ("205/55R16 (91V", "the service description '(91V'"),
        ("205/55R16 91V extra", "the marking 'extra'"),
        ("15x10.50R15", "the overall diameter '15'"),
        ("49x", "the section width ''"),
        ("abc", "the size 'abc'"),
    ],
)
def test_bad_designations_name_the_part(text, part) -> None:
    with pytest.raises(ParameterError) as info:
        parse_size(text)
    assert info.value.name == "size" and info.value.value == text
    assert f"({part})" in str(info.value)


@pytest.mark.parametrize("text", ["", "   ", "é" * 3, "205/55R16\n91V", "x" * 65, None, 205])
def test_empty_unprintable_long_or_not_text_is_refused(text) -> None:
    with pytest.raises(ParameterError, match="size"):
        parse_size(text)


@given(st.text(max_size=40))
def test_random_text_raises_nothing_but_parameter_error(text: str) -> None:
    try:
        size = parse_size(text)
    except ParameterError:
        return
    assert size.overall_diameter > size.rim_diameter > 0 and size.section_width > 0


@given(
    st.text(alphabet="0123456789./xXR- ()PLTHZCDB", max_size=24),
)
def test_random_size_like_text_raises_nothing_but_parameter_error(text: str) -> None:
    try:
        size = parse_size(text)
    except ParameterError:
        return
    relation = size.rim_diameter + 2 * size.section_width * size.aspect_ratio
    assert size.overall_diameter == pytest.approx(relation, rel=1e-12)


@given(
    w=st.integers(125, 355).map(lambda n: 5 * (n // 5)),
    ar=st.integers(5, 17).map(lambda n: 5 * n),
    rim=st.integers(12, 24),
    index=st.integers(0, 279),
    speed=st.sampled_from(sorted(SPEED_SYMBOL_KM_H.keys() - {"(Y)"})),
)
def test_metric_sizes_built_from_their_parts(w, ar, rim, index, speed) -> None:
    size = parse_size(f"{w}/{ar}R{rim} {index}{speed}")
    assert size.section_width == pytest.approx(w / 1000)
    assert size.overall_diameter == pytest.approx(rim * IN + 2 * (w / 1000) * (ar / 100))
    assert size.max_load_kg == LOAD_INDEX_KG[index]
    assert size.max_speed_km_h == SPEED_SYMBOL_KM_H[speed]


# ---------------------------------------------------------------------- the command line

KEYS = (
    "family section_width_m aspect_ratio rim_diameter_m overall_diameter_m construction "
    "load_index max_load_kg speed_symbol max_speed_km_h assumptions"
).split()


def test_cli_json_keys(capsys) -> None:
    assert main(["size", "205/55R16 91V", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(KEYS) <= out.keys()
    assert out["overall_diameter_m"] == pytest.approx(0.6319)
    assert (out["max_load_kg"], out["max_speed_km_h"], out["assumptions"]) == (615.0, 240.0, [])


def test_cli_text_states_the_assumptions(capsys) -> None:
    assert main(["size", "8.00-14"]) == 0
    out = capsys.readouterr().out
    assert "28.5600 in" in out and "assumed: no aspect ratio" in out


def test_cli_bad_size_is_one_line_naming_the_part(capsys) -> None:
    assert main(["size", "205/5xR16"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the aspect ratio '5x'" in err
