"""Tire size designations read into dimensions, load and speed ratings (SI).

A designation is text, so reading it sits at the edge with the other input.  Five forms are
read (:func:`parse_size`):

========== ======================== ==================================================
family     example                  what the numbers are
========== ======================== ==================================================
metric     ``205/55R16 91V``        section width [mm] / aspect ratio [%], construction,
                                    rim diameter [in]; ``P``, ``LT``, ``T``, ``ST``
                                    prefixes, ``ZR``, dual load indexes ``120/116S``
metric     ``195R15C 106/104R``     as above with no aspect ratio (the 82 series)
bias       ``8.00-14``, ``7.50-16`` section width [in] - rim diameter [in] (the old
                                    numeric series; also aircraft Type III)
flotation  ``31x10.50R15 109Q``     overall diameter x section width R rim [in]
aircraft   ``H44.5x16.5-21``        three-part: overall diameter x section width - rim
                                    [in] (``R`` for a radial; millimetres for the
                                    diameter and width of a metric size, ``1400x530R23``)
aircraft   ``49x17``                two-part (Type VII): overall diameter x section
                                    width [in], the rim from a table or a convention
========== ======================== ==================================================

The nominal dimensions follow from the designation by one relation, the overall diameter
being the rim diameter plus twice the section height, the section height being the section
width times the aspect ratio (ISO 4000-1 and the ETRTO Standards Manual define the nominal
dimensions so):

    D = d_r + 2 W (H/W)

which gives D from a metric or bias size, and H/W from a flotation or aircraft size.  Where a
designation leaves a quantity out (the aspect ratio of a bias or series-less metric size, the
rim of a two-part aircraft size) a stated convention fills it, and the result says so in its
``assumptions``.

Examples
--------
>>> size = parse_size("205/55R16 91V")
>>> round(size.overall_diameter, 4), size.max_load_kg, size.max_speed_km_h
(0.6319, 615.0, 240.0)

References
----------
.. [1] ISO 4000-1, Passenger car tyres and rims, Part 1: Tyres (metric series); ETRTO
   Standards Manual: nominal section width, aspect ratio and overall diameter.
.. [2] Load index table (ISO 4223-1 / ETRTO): transcribed from published tables, e.g.
   https://trailermedic.co.uk/load-index (60-119) and the ETRTO/ISO 4223 table of 50-170 kg
   values in public code; the whole table follows the decade rule load(LI + 80) = 10 load(LI)
   (checked in the tests).
.. [3] Speed symbols (ISO/ETRTO): https://www.jaxtyres.com.au/knowledge/tyres/tyre-speed-rating
   (A1 5 km/h to Y 300 km/h; Z and ZR above 240 km/h; ``(Y)`` above 300 km/h).
.. [4] Bias sizes: "In the bias tires, the aspect ratio is in the range of 82 to 100",
   https://www.yric.com (How to measure tire size).  Series-less metric sizes: the aspect
   ratio "will always be 82% unless it is specifically noted to have an 85% aspect ratio",
   http://maderr.com/nunavut/how-to-tell-tire-size.php.
.. [5] Aircraft sizes: https://www.vseaviation.com/distribution-main/tires-tubes-brakes-
   batteries/tire-sizing-technical-data (Type III, three-part, metric, radial ``R`` and the
   ``H`` prefix); Type VII rim diameters: Goodyear Aircraft Tire Data Book (2002), Type VII
   section.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from ..common.errors import ParameterError

__all__ = [
    "BIAS_ASPECT_RANGE",
    "BIAS_ASPECT_RATIO",
    "LOAD_INDEX_KG",
    "SERIES_LESS_ASPECT_RATIO",
    "SPEED_SYMBOL_KM_H",
    "TYPE_VII_ASPECT_RATIO",
    "TYPE_VII_RIMS_IN",
    "TireSize",
    "parse_size",
]

INCH = 0.0254  # [m], exact

#: Load index -> largest load of the tire [kg] (ISO 4223-1 / ETRTO [2]), index 0 to 279.
LOAD_INDEX_KG: tuple[float, ...] = (
    45, 46.2, 47.5, 48.7, 50, 51.5, 53, 54.5, 56, 58,  # 0-9
    60, 61.5, 63, 65, 67, 69, 71, 73, 75, 77.5,  # 10-19
    80, 82.5, 85, 87.5, 90, 92.5, 95, 97.5, 100, 103,  # 20-29
    106, 109, 112, 115, 118, 121, 125, 128, 132, 136,  # 30-39
    140, 145, 150, 155, 160, 165, 170, 175, 180, 185,  # 40-49
    190, 195, 200, 206, 212, 218, 224, 230, 236, 243,  # 50-59
    250, 257, 265, 272, 280, 290, 300, 307, 315, 325,  # 60-69
    335, 345, 355, 365, 375, 387, 400, 412, 425, 437,  # 70-79
    450, 462, 475, 487, 500, 515, 530, 545, 560, 580,  # 80-89
    600, 615, 630, 650, 670, 690, 710, 730, 750, 775,  # 90-99
    800, 825, 850, 875, 900, 925, 950, 975, 1000, 1030,  # 100-109
    1060, 1090, 1120, 1150, 1180, 1215, 1250, 1285, 1320, 1360,  # 110-119
    1400, 1450, 1500, 1550, 1600, 1650, 1700, 1750, 1800, 1850,  # 120-129
    1900, 1950, 2000, 2060, 2120, 2180, 2240, 2300, 2360, 2430,  # 130-139
    2500, 2575, 2650, 2725, 2800, 2900, 3000, 3075, 3150, 3250,  # 140-149
    3350, 3450, 3550, 3650, 3750, 3875, 4000, 4125, 4250, 4375,  # 150-159
    4500, 4625, 4750, 4875, 5000, 5150, 5300, 5450, 5600, 5800,  # 160-169
    6000, 6150, 6300, 6500, 6700, 6900, 7100, 7300, 7500, 7750,  # 170-179
    8000, 8250, 8500, 8750, 9000, 9250, 9500, 9750, 10000, 10300,  # 180-189
    10600, 10900, 11200, 11500, 11800, 12150, 12500, 12850, 13200, 13600,  # 190-199
    14000, 14500, 15000, 15500, 16000, 16500, 17000, 17500, 18000, 18500,  # 200-209
    19000, 19500, 20000, 20600, 21200, 21800, 22400, 23000, 23600, 24300,  # 210-219
    25000, 25750, 26500, 27250, 28000, 29000, 30000, 30750, 31500, 32500,  # 220-229
    33500, 34500, 35500, 36500, 37500, 38750, 40000, 41250, 42500, 43750,  # 230-239
    45000, 46250, 47500, 48750, 50000, 51500, 53000, 54500, 56000, 58000,  # 240-249
    60000, 61500, 63000, 65000, 67000, 69000, 71000, 73000, 75000, 77500,  # 250-259
    80000, 82500, 85000, 87500, 90000, 92500, 95000, 97500, 100000, 103000,  # 260-269
    106000, 109000, 112000, 115000, 118000, 121500, 125000, 128500, 132000, 136000,  # 270-279
)  # fmt: skip

#: Speed symbol -> the largest speed of the tire [km/h] (ISO/ETRTO [3]); ``Z`` and ``(Y)`` are
#: lower bounds (above 240 and above 300 km/h).
SPEED_SYMBOL_KM_H: dict[str, float] = {
    "A1": 5, "A2": 10, "A3": 15, "A4": 20, "A5": 25, "A6": 30, "A7": 35, "A8": 40,
    "B": 50, "C": 60, "D": 65, "E": 70, "F": 80, "G": 90, "J": 100, "K": 110, "L": 120,
    "M": 130, "N": 140, "P": 150, "Q": 160, "R": 170, "S": 180, "T": 190, "U": 200,
    "H": 210, "V": 240, "W": 270, "Y": 300, "(Y)": 300, "Z": 240,
}  # fmt: skip

#: The aspect ratios that bias sizes span [4].
BIAS_ASPECT_RANGE = (0.82, 1.00)
#: Aspect ratio taken for a numeric (inch) size, which states none: the middle of
#: :data:`BIAS_ASPECT_RANGE`.
BIAS_ASPECT_RATIO = 0.91
#: Aspect ratio of a metric size that states none (``195R15C``): the 82 series [4].
SERIES_LESS_ASPECT_RATIO = 0.82
#: Type VII (two-part) aircraft sizes -> rim diameter [in] [5].
TYPE_VII_RIMS_IN: dict[str, float] = {
    "18x5.5": 8.0,
    "26x6.6": 14.0,
    "40x14": 16.0,
    "46x16": 20.0,
    "49x17": 20.0,
}
#: Section height over width taken for a two-part size not in :data:`TYPE_VII_RIMS_IN`: that
#: of 49x17 on its 20 in rim, (49 - 20)/(2 x 17) = 0.853, rounded.
TYPE_VII_ASPECT_RATIO = 0.85

#: Construction codes -> construction; ``SR``, ``HR``, ``VR`` are the old radials that carried
#: their speed category (S, H, and VR: above 210 km/h) in the size.
_CONSTRUCTIONS = {
    "ZR": "radial", "VR": "radial", "HR": "radial", "SR": "radial", "R": "radial",
    "D": "bias", "B": "belted bias", "-": "bias",
}  # fmt: skip
_SIZE_SPEEDS = {"ZR": "Z", "VR": "VR", "HR": "H", "SR": "S"}
#: Speed categories with no upper limit in the standard -> their lower bound [km/h] [3].
_OPEN_SPEEDS = {"Z": 240.0, "(Y)": 300.0, "VR": 210.0}
_MARKINGS = {"XL", "RF", "SL", "LT", "C", "TL", "TT", "M+S", "MS", "REINFORCED", "RFT"}
_MAX_TEXT = 64
_NUMBER = re.compile(r"[0-9]{1,4}(?:\.[0-9]{1,3})?")
_SERVICE = re.compile(
    r"(?P<open>\()?(?P<li>[0-9]{1,3})(?:/(?P<dual>[0-9]{1,3}))?"
    r"(?P<speed>A[1-8]|[A-HJ-NP-WYZ])?(?P<close>\))?"
)
_FORMS = (
    "a tire size such as 205/55R16 91V, LT245/75R16 120/116S, 8.00-14, 31x10.50R15 109Q, "
    "H44.5x16.5-21 or 49x17"
)


@dataclass(frozen=True)
class TireSize:
    """A tire size designation read into nominal dimensions and ratings (SI).

    Attributes
    ----------
    text : str
        The designation as given.
    family : str
        ``"metric"``, ``"bias"`` (numeric, inch widths), ``"flotation"`` or ``"aircraft"``.
    section_width : float
        Nominal section width W [m].
    aspect_ratio : float
        Section height over section width H/W [-] (given, derived, or by convention: see
        ``assumptions``).
    rim_diameter : float
        Nominal rim diameter d_r [m].
    overall_diameter : float
        Nominal overall diameter D = d_r + 2 W H/W [m].
    construction : str
        ``"radial"``, ``"bias"`` or ``"belted bias"``.
    service_type : str or None
        The prefix: ``P``, ``LT``, ``T``, ``ST`` (road) or ``H`` (aircraft); a suffix ``LT``
        or ``C`` is in ``markings``.
    load_index : int or None
        Load index (single mounting).
    load_index_dual : int or None
        Load index in dual mounting (``116`` of ``120/116S``).
    max_load_kg : float or None
        Load of ``load_index`` [kg].
    max_load_dual_kg : float or None
        Load of ``load_index_dual`` [kg].
    speed_symbol : str or None
        Speed symbol (``V``; ``Z`` for a ``ZR`` size without one; ``(Y)``).
    max_speed_km_h : float or None
        Speed of the symbol [km/h]; a lower bound for ``Z`` and ``(Y)``.
    markings : tuple of str
        Other markings read (``XL``, ``C``, ``LT``, ``10PR``).
    assumptions : tuple of str
        Each convention used, in words.
    """

    text: str
    family: str
    section_width: float
    aspect_ratio: float
    rim_diameter: float
    overall_diameter: float
    construction: str
    service_type: str | None = None
    load_index: int | None = None
    load_index_dual: int | None = None
    max_load_kg: float | None = None
    max_load_dual_kg: float | None = None
    speed_symbol: str | None = None
    max_speed_km_h: float | None = None
    markings: tuple[str, ...] = ()
    assumptions: tuple[str, ...] = ()

    @property
    def section_height(self) -> float:
        """Nominal section height W H/W [m]."""
        return self.section_width * self.aspect_ratio

    def to_dict(self) -> dict[str, Any]:
        """The size as plain data, SI with unit-suffixed keys.

        Returns
        -------
        dict
            ``family``, ``section_width_m``, ``aspect_ratio``, ``rim_diameter_m``,
            ``overall_diameter_m``, ``overall_radius_m``, ``section_height_m``,
            ``construction``, ``service_type``, ``load_index``, ``load_index_dual``,
            ``max_load_kg``, ``max_load_dual_kg``, ``speed_symbol``, ``max_speed_km_h``,
            ``markings`` and ``assumptions`` (lists of str), ``size`` (the text).

        Examples
        --------
        >>> parse_size("LT245/75R16 120/116S").to_dict()["max_load_dual_kg"]
        1250.0
        """
        return {
            "size": self.text,
            "family": self.family,
            "section_width_m": self.section_width,
            "aspect_ratio": self.aspect_ratio,
            "rim_diameter_m": self.rim_diameter,
            "overall_diameter_m": self.overall_diameter,
            "overall_radius_m": 0.5 * self.overall_diameter,
            "section_height_m": self.section_height,
            "construction": self.construction,
            "service_type": self.service_type,
            "load_index": self.load_index,
            "load_index_dual": self.load_index_dual,
            "max_load_kg": self.max_load_kg,
            "max_load_dual_kg": self.max_load_dual_kg,
            "speed_symbol": self.speed_symbol,
            "max_speed_km_h": self.max_speed_km_h,
            "markings": list(self.markings),
            "assumptions": list(self.assumptions),
        }


def parse_size(text: str) -> TireSize:
    """Read a tire size designation: dimensions [m], construction, load and speed ratings.

    Parameters
    ----------
    text : str
        The designation, as on the sidewall (``"205/55R16 91V"``, ``"P215/65R15"``,
        ``"LT245/75R16 120/116S"``, ``"235/45ZR18"``, ``"195/65R15 91H XL"``, ``"8.00-14"``,
        ``"31x10.50R15 109Q"``, ``"H44.5x16.5-21"``, ``"30x11.5-14.5"``, ``"49x17"``).
        Case and the spaces between the parts do not matter.

    Returns
    -------
    TireSize
        The nominal dimensions, the ratings of its service description and the conventions
        used (``assumptions``).

    Raises
    ------
    ParameterError
        Naming ``size``, the part that does not read (``the aspect ratio '5x'``) and what it
        must be.

    Examples
    --------
    >>> s = parse_size("LT245/75R16 120/116S")
    >>> s.family, s.service_type, s.load_index, s.load_index_dual, s.max_speed_km_h
    ('metric', 'LT', 120, 116, 180.0)
    >>> round(parse_size("31x10.50R15 109Q").aspect_ratio, 4)
    0.7619
    >>> parse_size("205/5xR16")
    Traceback (most recent call last):
    ...
    tireshell.common.errors.ParameterError: size (the aspect ratio '5x') = '205/5xR16' is \
invalid: must be a number of percent from 10 to 150
    """
    if not isinstance(text, str):
        raise ParameterError("size", text, _FORMS)
    if len(text) > _MAX_TEXT or not text.isascii() or not text.isprintable():
        raise ParameterError(
            "size", text, f"{_FORMS}: printable ASCII, at most {_MAX_TEXT} characters"
        )
    core, rest = _split(text)
    fields = _read_core(text, core)
    service = _read_service(text, rest, fields.pop("size_speed", None))
    notes = (*fields.pop("notes"), *service.pop("notes"))
    markings = (*fields.pop("markings"), *service.pop("markings"))
    return TireSize(text=text, **fields, **service, markings=markings, assumptions=notes)


def _split(text: str) -> tuple[str, str]:
    """The size itself and the service description after it, with the spaces inside the size
    (``205/55 R16``, ``31 x 10.50 R 15``, ``LT 245/75R16``) closed up."""
    s = " ".join(text.split())
    s = re.sub(r"(?<=[0-9.])\s*[xX]\s*(?=[0-9.])", "x", s)
    s = re.sub(r"(?<=[0-9])\s*/\s*(?=[0-9])", "/", s, count=1)
    s = re.sub(r"(?i)(?<=[0-9.])\s+(?=(?:ZR|[SHV]R|R|D|B|-)\s*[0-9])", "", s, count=1)
    s = re.sub(r"(?i)(ZR|[SHV]R|R|D|B|-)\s+(?=[0-9])", r"\1", s, count=1)
    s = re.sub(r"(?i)^(P|LT|ST|T|H)\s+(?=[0-9])", r"\1", s)
    core, _, rest = s.partition(" ")
    if not core:
        raise ParameterError("size", text, _FORMS)
    return core, rest


def _read_core(text: str, core: str) -> dict[str, Any]:
    """The dimensions and construction of the size part (``205/55R16``), by its form."""
    if "/" in core:
        return _metric(text, core)
    if "x" in core.lower():
        return _diameter_first(text, core)
    return _width_rim(text, core)


def _bad(text: str, part: str, token: str, valid: str) -> ParameterError:
    return ParameterError("size", text, valid, f"the {part} {token!r}")


def _number(text: str, part: str, token: str, low: float, high: float, unit: str) -> float:
    """``token`` as a number in ``[low, high]`` (in ``unit``, for the message)."""
    if _NUMBER.fullmatch(token) is None or not low <= float(token) <= high:
        raise _bad(text, part, token, f"a number of {unit} from {low:g} to {high:g}")
    return float(token)


def _prefix(text: str, token: str, allowed: tuple[str, ...]) -> str | None:
    if not token:
        return None
    if token.upper() not in allowed:
        raise _bad(text, "service type", token, f"one of {', '.join(allowed)} (or none)")
    return token.upper()


def _rim(text: str, token: str, markings: list[str]) -> float:
    """The rim diameter [in]; a ``C`` or ``LT`` glued to it (``15C``) goes to ``markings``."""
    m = re.fullmatch(r"(?i)(.*?)(C|LT)?", token)
    assert m is not None  # the pattern matches any text
    if m.group(2):
        markings.append(m.group(2).upper())
    return _number(text, "rim diameter", m.group(1) or token, 4, 63, "inches")


_METRIC = re.compile(
    r"(?i)(?P<prefix>[A-Z]*)(?P<w>[^/]*)/(?P<ar>.*?)(?P<c>ZR|[SHV]R|R|D|B|-)"
    r"(?P<rim>.*)"
)


def _metric(text: str, core: str) -> dict[str, Any]:
    """``[P|LT|T|ST]W/AR{R|ZR|D|B|-}rim``: W in mm (inches below 30), AR in percent."""
    m = _METRIC.fullmatch(core)
    if m is None:
        after = core.partition("/")[2]
        raise _bad(text, "construction and rim", after, "R, ZR, D, B or - then the rim (55R16)")
    prefix = _prefix(text, m["prefix"], ("P", "LT", "T", "ST"))
    width, notes = _metric_width(text, m["w"])
    ratio = _number(text, "aspect ratio", m["ar"], 10, 150, "percent") / 100.0
    return _from_ratio(text, m["c"], m["rim"], width, ratio, "metric", prefix, notes)


def _metric_width(text: str, token: str) -> tuple[float, list[str]]:
    """The section width [m]: millimetres, or inches for a number below 30 (``10.0/75``)."""
    value = _number(text, "section width", token, 2, 1500, "millimetres (inches below 30)")
    if value < 30:
        return value * INCH, [f"section width {token} read in inches (a number below 30)"]
    return value * 1e-3, []


def _width_rim(text: str, core: str) -> dict[str, Any]:
    """``W-rim`` or ``WRrim`` without an aspect ratio: numeric (inch) or series-less metric."""
    m = re.fullmatch(
        r"(?i)(?P<prefix>[A-Z]*?)(?P<w>[0-9.]*)(?P<c>ZR|[SHV]R|R|D|B|-)(?P<rim>.*)", core
    )
    if m is None or not m["w"]:
        raise ParameterError("size", text, _FORMS, f"the size {core!r}")
    prefix = _prefix(text, m["prefix"], ("P", "LT", "T", "ST"))
    value = _number(text, "section width", m["w"], 2, 1500, "inches (millimetres from 100)")
    if value >= 100:  # a metric width in millimetres, no series: the 82 series
        note = (
            f"no aspect ratio in a metric size: {SERIES_LESS_ASPECT_RATIO:g}, the 82 series "
            "of sizes that state none"
        )
        return _from_ratio(
            text, m["c"], m["rim"], value * 1e-3, SERIES_LESS_ASPECT_RATIO, "metric", prefix, [note]
        )
    if value > 30:
        raise _bad(text, "section width", m["w"], "inches up to 30, or millimetres from 100")
    low, high = BIAS_ASPECT_RANGE
    note = (
        f"no aspect ratio in a numeric (inch) size: {BIAS_ASPECT_RATIO:g}, the middle of the "
        f"{low:.2f} to {high:.2f} of bias sizes (the overall diameter is uncertain by "
        f"+-{(high - low) * value:.2g} in)"
    )
    return _from_ratio(
        text, m["c"], m["rim"], value * INCH, BIAS_ASPECT_RATIO, "bias", prefix, [note]
    )


def _from_ratio(
    text: str,
    code: str,
    rim_token: str,
    width: float,
    ratio: float,
    family: str,
    prefix: str | None,
    notes: list[str],
) -> dict[str, Any]:
    """The fields of a size given by width and aspect ratio: D = d_r + 2 W H/W [1]."""
    markings: list[str] = []
    rim = _rim(text, rim_token, markings) * INCH
    code = code.upper()
    return {
        "family": family,
        "section_width": width,
        "aspect_ratio": ratio,
        "rim_diameter": rim,
        "overall_diameter": rim + 2.0 * width * ratio,
        "construction": _CONSTRUCTIONS[code],
        "service_type": prefix,
        "markings": tuple(markings),
        "size_speed": _SIZE_SPEEDS.get(code),
        "notes": notes,
    }


_DIAMETER_FIRST = re.compile(
    r"(?i)(?P<prefix>[A-Z]*)(?P<d>[^x]*)x(?P<w>.*?)"
    r"(?:(?P<c>R|-)(?P<rim>.*))?"
)


def _diameter_first(text: str, core: str) -> dict[str, Any]:
    """``DxW{R|-}rim`` (flotation, aircraft three-part) or ``DxW`` (aircraft Type VII)."""
    m = _DIAMETER_FIRST.fullmatch(core)
    assert m is not None  # "x" is in core, and every other part may be empty
    prefix = _prefix(text, m["prefix"], ("H", "LT"))
    metric = m["d"] and _NUMBER.fullmatch(m["d"]) is not None and float(m["d"]) >= 100
    unit, scale = ("millimetres", 1e-3) if metric else ("inches", INCH)
    diameter = _number(text, "overall diameter", m["d"], 5, 4000 if metric else 150, unit)
    width = _number(text, "section width", m["w"], 1, 1500 if metric else 60, unit)
    markings: list[str] = []
    notes = ["metric aircraft size: diameter and width in millimetres"] if metric else []
    if m["c"] is None:
        rim, note = _type_vii_rim(text, m["w"], diameter, width)
        notes.append(note)
    else:
        rim = _rim(text, m["rim"], markings) * INCH
    diameter, width = diameter * scale, width * scale
    if m["c"] is not None and diameter <= rim:
        raise _bad(text, "overall diameter", m["d"], f"larger than the rim, {rim / INCH:g} in")
    family = _diameter_first_family(text, core, prefix, m["c"], bool(metric), markings, notes)
    return {
        "family": family,
        "section_width": width,
        "aspect_ratio": (diameter - rim) / (2.0 * width),
        "rim_diameter": rim,
        "overall_diameter": diameter,
        "construction": "radial" if m["c"] and m["c"].upper() == "R" else "bias",
        "service_type": prefix,
        "markings": tuple(markings),
        "notes": notes,
    }


def _diameter_first_family(
    text: str,
    core: str,
    prefix: str | None,
    code: str | None,
    metric: bool,
    markings: list[str],
    notes: list[str],
) -> str:
    """Aircraft for ``H``, a ``-``, two parts or millimetres; flotation for ``LT`` or a service
    description; a bare ``DxWRrim`` is read as flotation (an aircraft radial of the same form
    has the same dimensions)."""
    if prefix == "H" or code is None or code == "-" or metric:
        return "aircraft"
    if prefix != "LT" and "LT" not in markings and core == " ".join(text.split()):
        notes.append(
            "DxWRrim with no service description read as a flotation size (an "
            "aircraft radial of this form has the same dimensions)"
        )
    return "flotation"


def _type_vii_rim(text: str, shown: str, diameter: float, width: float) -> tuple[float, str]:
    """The rim [m] of a two-part (Type VII) size: tabulated [5], else by the convention."""
    key = f"{diameter:g}x{width:g}"
    if key in TYPE_VII_RIMS_IN:
        rim = TYPE_VII_RIMS_IN[key]
        return rim * INCH, (
            f"two-part aircraft size: rim {rim:g} in, from the Type VII table "
            "(Goodyear Aircraft Tire Data Book)"
        )
    rim = diameter - 2.0 * TYPE_VII_ASPECT_RATIO * width
    if rim < 4.0:
        valid = f"below {(diameter - 4.0) / (2.0 * TYPE_VII_ASPECT_RATIO):.3g} in, to leave a rim"
        raise _bad(text, "section width", shown, f"{valid} of 4 in or more")
    return rim * INCH, (
        f"two-part aircraft size: rim taken as D - 2 x {TYPE_VII_ASPECT_RATIO:g} "
        f"W = {rim:.3g} in (the section-height ratio of 49x17 on its 20 in rim)"
    )


def _read_service(text: str, rest: str, size_speed: str | None) -> dict[str, Any]:
    """The service description (``91V``, ``120/116S``, ``(94Y)``, ``91 V``) and the markings
    after it (``XL``, ``LT``, ``10PR``)."""
    shown = rest.split()  # as typed, for the messages
    tokens = [t.upper() for t in shown]
    if len(tokens) > 1 and re.fullmatch(r"\(?[0-9/]+", tokens[0]) and _is_speed(tokens[1]):
        tokens[:2] = [tokens[0] + tokens[1]]  # "91 V"
        shown[:2] = [f"{shown[0]} {shown[1]}"]
    out: dict[str, Any] = {"notes": []}
    if tokens and not _is_marking(tokens[0]) and tokens[0][:1] in "0123456789(":
        out.update(_service(text, shown.pop(0), tokens.pop(0)))
        size_speed = out.pop("speed") or size_speed
    out["markings"] = tuple(_marking(text, s, t) for s, t in zip(shown, tokens, strict=True))
    out.update(_speed(size_speed, out["notes"]))
    return out


def _is_speed(token: str) -> bool:
    return token.strip("()") in SPEED_SYMBOL_KM_H


def _service(text: str, shown: str, token: str) -> dict[str, Any]:
    """Load index (single, dual) and speed symbol of one token (``120/116S``, ``(94Y)``)."""
    m = _SERVICE.fullmatch(token)
    if m is None or bool(m["open"]) != bool(m["close"]):
        raise _bad(
            text,
            "service description",
            shown or token,
            "a load index 0-279 and a speed symbol A1-A8, B-Y or Z (91V, 120/116S, (94Y))",
        )
    speed = m["speed"]
    if speed and m["open"]:
        speed = f"({speed})" if speed == "Y" else speed
    return {**_load(text, m["li"], m["dual"]), "speed": speed}


def _load(text: str, single: str, dual: str | None) -> dict[str, Any]:
    """Load indexes and their loads [kg] from :data:`LOAD_INDEX_KG` [2]."""
    out: dict[str, Any] = {}
    for key, token in (("", single), ("_dual", dual)):
        if token is None:
            continue
        index = int(token)
        if index >= len(LOAD_INDEX_KG):
            raise _bad(
                text, "load index", token, f"a whole number from 0 to {len(LOAD_INDEX_KG) - 1}"
            )
        out[f"load_index{key}"] = index
        out[f"max_load{key}_kg"] = float(LOAD_INDEX_KG[index])
    return out


def _speed(symbol: str | None, notes: list[str]) -> dict[str, Any]:
    """Speed symbol and its speed [km/h] [3]; ``Z``, ``VR`` and ``(Y)`` are lower bounds."""
    if symbol is None:
        return {}
    km_h = SPEED_SYMBOL_KM_H.get(symbol, _OPEN_SPEEDS.get(symbol))
    assert km_h is not None  # the symbols read are those of the tables
    if symbol in _OPEN_SPEEDS:
        notes.append(
            f"speed category {symbol}: above {km_h:g} km/h, the limit is the maker's; "
            f"{km_h:g} km/h is a lower bound"
        )
    return {"speed_symbol": symbol, "max_speed_km_h": float(km_h)}


def _is_marking(token: str) -> bool:
    return token in _MARKINGS or re.fullmatch(r"[0-9]{1,2}PR", token) is not None


def _marking(text: str, shown: str, token: str) -> str:
    if _is_marking(token):
        return token
    raise _bad(
        text,
        "marking",
        shown,
        "a known marking after the service description: XL, RF, SL, LT, C, TL, TT, M+S "
        "or a ply rating (10PR)",
    )
