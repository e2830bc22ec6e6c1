"""Hostile command lines for ``tireshell``, and how each one ended.

Shared by ``tests/test_fuzz.py`` (a few hundred cases in CI) and ``benchmarks/fuzz_cli.py``
(thousands).  Three parts:

* **The generator** (:func:`generate`): seeded, so a case is reproduced from its seed and index.
  Each command family builds a valid invocation from tables of good values, then 0-3
  *mutations* make it hostile: a bad quantity (expressions, Unicode digits, infinities, decimal
  commas, embedded spaces, extreme magnitudes, wrong or unknown units), a dropped or mixed
  option, a hostile data file (Latin-1, UTF-16, binary, empty, a device, a directory, ragged or
  non-numeric rows, no units), a hostile output target (``/proc``, under a file, a directory, a
  name longer than NAME_MAX, a read-only folder, a wrong extension, an existing file) or
  resource abuse (``--points``, ``--nodes``, deflections near the radius).
* **The classifier** (:func:`classify`): one outcome class per run (:data:`CLASSES`), with the
  reasons.  ``ok`` and ``clean_error`` are good; every other class is a defect.
* **The runners**: :class:`InProcessRunner` calls ``tireshell.cli.main.main(argv)`` in worker
  processes (each case in a fresh working folder, a ``setitimer`` alarm for the time limit, the
  worker killed if the alarm cannot fire, an address-space limit so that reading ``/dev/zero``
  cannot take the machine's memory); :func:`run_subprocess` runs ``python -m tireshell.cli``.

Nothing here imports tireshell at module level: the workers set their environment first.
"""

from __future__ import annotations

import contextlib
import functools
import io
import itertools
import json
import math
import multiprocessing
import os
import random
import re
import shlex
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

__all__ = [
    "BAD_CLASSES",
    "CLASSES",
    "Case",
    "InProcessRunner",
    "Outcome",
    "api_problems",
    "classify",
    "generate",
    "run_cases",
    "run_subprocess",
    "summarize",
]

#: Outcome classes, good ones first.
CLASSES = (
    "ok",
    "clean_error",
    "traceback",
    "timeout",
    "impossible_output",
    "file_left_after_error",
    "wrong_status",
    "bad_message",
)
BAD_CLASSES = CLASSES[2:]

TIMEOUT = 60.0  # [s] the documented limit of one invocation (issue 7)
MEMORY_LIMIT = 3 * 2**30  # [bytes] address space of a worker or a console-script run
SRC = Path(__file__).resolve().parents[1] / "src"

# ---------------------------------------------------------------------------------------------
# Tables of values
# ---------------------------------------------------------------------------------------------

#: Good values of each option (a case starts from these).
GOOD: dict[str, tuple[str, ...]] = {
    "--radius": ("14.43in", "0.3665", "254mm", "13in", "0.5m", "366 mm"),
    "--deflection": ("1in", "25mm", "0.5in", "0.04", "2in", "10mm"),
    "--K": ("336", "8.64", "3.47", "50", "1000", "36"),
    "--width": ("5in", "0.15", "150mm"),
    "--thickness": ("0.1in", "8mm", "0.25in"),
    "--modulus": ("10MPa", "2e8", "3000psi"),
    "--foundation-modulus": ("165kPa", "24psi", "2e5"),
    "--pressure": ("24psi", "165kPa", "2e5"),
    "--patch-length": ("8in", "200mm", "5in"),
    "--drum-radius": ("1m", "33.6in", "0.854"),
    "--cleat-height": ("5mm", "0.5in", "1mm"),
    "--cleat-width": ("10mm", "1in", "25mm"),
    "--cleat-position": ("0", "5mm", "-2in", "50mm"),
    "--exaggeration": ("1", "5", "20"),
    "--nodes": ("256", "512", "1024", "2048", "4096", "384", "128"),
    "--points": ("2", "5", "11", "21", "51"),
    "--max-deflection": ("1in", "25mm", "0.05", "2in"),
    "--deflections": ("5mm,10mm,0.75in", "0.5in,1in", "1in", "2mm 4mm 8mm"),
    "--density": ("1100", "1.1g/cm**3", "1200kg/m**3"),
    "--damping": ("0", "1.5kPa*s", "500", "2e3Pa*s"),
    "--speed": ("0", "20m/s", "80km/h", "30mph"),
    "--max-order": ("0", "4", "8", "20"),
    "--tread-compliance": ("0", "1e-6", "1e-5"),
    "--f-min": ("1Hz", "10", "0.5Hz"),
    "--f-max": ("300Hz", "1kHz", "2000"),
    "--duration": ("0.004", "0.01", "0.002"),
    "--dt": ("2e-4", "5e-4", "1e-3"),
    "--rho-inf": ("0.8", "1", "0", "0.5"),
    "--unsprung-mass": ("5kg", "10kg", "22lb"),
    "--suspension-stiffness": ("20kN/m", "100lbf/in", "0"),
    "--suspension-damping": ("1000N*s/m", "0"),
    "--step-height": ("5mm", "-5mm", "0.25in"),
    "--step-position": ("0", "50mm", "-2in"),
    "--step-ramp": ("0", "20mm"),
    "--cleat-positions": ("0.05,0.3", "2in,10in", "0"),
    "--cleat-angle": ("0", "10deg", "-0.2"),
}

#: What kind of value each option takes.
KIND: dict[str, str] = {
    **dict.fromkeys(
        (
            "--radius",
            "--deflection",
            "--width",
            "--thickness",
            "--patch-length",
            "--drum-radius",
            "--cleat-height",
            "--cleat-width",
            "--cleat-position",
            "--max-deflection",
            "--step-height",
            "--step-position",
            "--step-ramp",
        ),
        "length",
    ),
    **dict.fromkeys(("--duration", "--dt", "--rho-inf"), "number"),
    "--unsprung-mass": "mass",
    "--suspension-stiffness": "stiffness",
    "--suspension-damping": "line_damping",
    "--cleat-angle": "angle",
    "--cleat-positions": "list",
    "--axle": "choice",
    **dict.fromkeys(("--modulus", "--foundation-modulus", "--pressure"), "pressure"),
    **dict.fromkeys(("--K", "--exaggeration", "--tread-compliance"), "number"),
    "--density": "density",
    "--damping": "damping",
    "--speed": "speed",
    "--max-order": "integer",
    **dict.fromkeys(("--f-min", "--f-max"), "frequency"),
    **dict.fromkeys(("--nodes", "--points"), "integer"),
    **dict.fromkeys(("--surface", "--method", "--cleat-shape", "--model", "--input"), "choice"),
    "--deflections": "list",
    **dict.fromkeys(("--data", "--profile"), "data"),
    **dict.fromkeys(("--plot", "--patch-plot", "--shapes-plot", "--speed-plot"), "figure"),
}

#: Bad text for any quantity: expressions, Unicode, non-finite, typos, empty.
BAD_QUANTITIES = (
    "1/0in",
    "2**2**2**2**2in",
    "10**400",
    "'5in'",
    "(",
    "-",
    "+",
    ".",
    "e5",
    "５in",
    "٣in",
    "½in",
    "∞",
    "-∞",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "14,43in",
    "3 36",
    "1 000",
    "",
    " ",
    "1e400",
    "-1e400",
    "0x10",
    "1_0",
    "1e",
    "1.2.3",
    "--1",
    "+-1",
    "__import__('os')",
    "in",
    "5 in in",
    "5in 3",
    "5in)",
    "[5]",
    "5j",
    "True",
    "None",
    "1e5000mm",
    "2*3in",
    "5in+1in",
)
#: Numbers that parse but are out of any sensible range.
EXTREMES = (
    "0",
    "-0",
    "-1",
    "-1in",
    "1e-300",
    "5e-324",
    "1e-30in",
    "1e30in",
    "1e300",
    "1.7976931348623157e308",
    "1e-9in",
    "1e9in",
)
#: Units of the wrong kind, per kind of option.
WRONG_UNITS = {
    "length": ("24psi", "5N", "3s", "5kg", "5in**2", "5rad"),
    "pressure": ("5in", "5N", "5kg/m", "5"),
    "number": ("5in", "24psi", "5N"),
    "density": ("5in", "24psi", "5kg", "5kg/m**2"),
    "damping": ("5Pa", "5in", "5s", "5N*s"),
    "speed": ("5in", "5s", "5km", "5m/s**2"),
    "frequency": ("5in", "5m/s", "5N"),
    "mass": ("5in", "5N", "5kg/m"),
    "stiffness": ("5in", "5N", "5Pa"),
    "line_damping": ("5N", "5Pa*s", "5kg"),
    "angle": ("5in", "5s", "5N"),
}
#: Units that are not units, or powers that are not small integers.
UNKNOWN_UNITS = (
    "5furlongz",
    "5inches2",
    "5 bogus",
    "5in^x",
    "5m**m",
    "5in**0.5",
    "5in**1000",
    "5in**-3000",
    "5parsec",
    "5Å",
    "5µm",
    "5m/s",
    "5smoot",
)
#: One argument that asks pint for an astronomically large integer (a CPU-bound hang).
DENIAL_OF_SERVICE = ("9**9**9in", "2**2**2**2**2**2", "10**10**10")
#: Bad integers (``--nodes``, ``--points``).
BAD_INTEGERS = (
    "0",
    "1",
    "-1",
    "3",
    "63",
    "65",
    "4097",
    "5000",
    "1e3",
    "2.5",
    "abc",
    "",
    "10**6",
    "٤٠٩٦",
    "0x100",
    "4096.0",
    " 4096",
    "+4096",
    "99999999999999999999",
    "３２",
)
BAD_CHOICES = ("", "FLAT", "exact|report", "bogus", "-", "flat ", "drum,cleat")
BAD_LISTS = (
    "",
    ",",
    "5mm,,10mm",
    "5mm;10mm",
    "5mm,x",
    "1/0in,5mm",
    "-5mm,5mm",
    "5mm 10mm",
    "5mm,nan",
    "0,0,0",
    "10mm,5mm",
    "5mm,5mm",
    "14,43in",
)

#: Columns and a few valid rows of each kind of data file.
TABLES: dict[str, tuple[str, tuple[str, ...]]] = {
    "footprints": (
        "deflection [in],patch_length [in]",
        ("0.75,6.5", "1.0,8.0", "1.25,9.2", "1.5,10.3"),
    ),
    "loads": (
        "deflection [in],load [lbf]",
        ("0.25,150", "0.5,330", "0.75,520", "1.0,720", "1.25,930"),
    ),
    "profile": ("x [mm],elevation [mm]", ("-400,0", "-10,0", "0,3", "10,0", "400,0")),
    "stiffnesses": (
        "load [lbf],stiffness [lbf/in]",
        ("700,900", "900,960", "1100,1010", "1300,1060"),
    ),
    "footprints_by_load": (
        "load [lbf],patch_length [in]",
        ("700,6.2", "900,7.4", "1100,8.4", "1300,9.3"),
    ),
}


def _valid_text(table: str) -> str:
    header, rows = TABLES[table]
    return "\n".join((header, *rows)) + "\n"


def _bad_rows(table: str, rows: Sequence[str]) -> bytes:
    return ("\n".join((TABLES[table][0], *rows)) + "\n").encode()


def _header_with(table: str, unit: str) -> bytes:
    header, rows = TABLES[table]
    return ("\n".join((re.sub(r"\[[^\]]*\]", f"[{unit}]", header, count=1), *rows)) + "\n").encode()


def _huge(table: str) -> bytes:
    """A million valid-looking rows (about 20 MB)."""
    rows = "".join(f"{1 + i * 1e-7:.7f},{8 + i * 1e-6:.6f}\n" for i in range(10**6))
    return (TABLES[table][0] + "\n" + rows).encode()


#: Content of a data file, by the name of its flaw, for a table kind.
DATA_FILES: dict[str, Callable[[str], bytes]] = {
    "valid": lambda t: _valid_text(t).encode(),
    "bom_crlf": lambda t: b"\xef\xbb\xbf" + _valid_text(t).replace("\n", "\r\n").encode(),
    "latin1": lambda t: _valid_text(t).replace("\n", ",remarque \xe9\n", 1).encode("latin-1"),
    "utf16": lambda t: _valid_text(t).encode("utf-16"),
    "binary": lambda t: random.Random(t).randbytes(4096),
    "nul": lambda t: _valid_text(t).encode().replace(b"\n", b"\x00\n", 2),
    "empty": lambda t: b"",
    "header_only": lambda t: (TABLES[t][0] + "\n").encode(),
    "ragged": lambda t: _bad_rows(t, ("1,2", "3", "4,5,6")),
    "non_numeric": lambda t: _bad_rows(t, ("1,2", "abc,3")),
    "non_finite": lambda t: _bad_rows(t, ("1,2", "nan,inf")),
    "decimal_comma": lambda t: _bad_rows(t, ('"1,5","8,2"',)),
    "zeros": lambda t: _bad_rows(t, ("0,0", "0,0", "0,0")),
    "negative": lambda t: _bad_rows(t, ("-1,-8", "1,8")),
    "longer_than_chord": lambda t: _bad_rows(t, ("0.5,60", "1.0,90", "1.5,120")),
    "one_row": lambda t: _bad_rows(t, (TABLES[t][1][1],)),
    "no_units": lambda t: (re.sub(r" \[[^\]]*\]", "", _valid_text(t))).encode(),
    "wrong_unit": lambda t: _header_with(t, "psi"),
    "unknown_unit": lambda t: _header_with(t, "furlongz"),
    "expression_unit": lambda t: _header_with(t, "1/0*in"),
    "header_mismatch": lambda t: b"a [in],b [in]\n1,2\n",
    "huge": lambda t: _huge(t),
}
_GOOD_STUDY = (
    'command = "patch"\noutput = "s.zarr"\n[inputs]\nradius = "14.43in"\nK = 336\n'
    '[grid]\ndeflection = { linspace = ["0.2in", "2in", 5] }\nK = { logspace = [2, 4, 3] }\n'
)
#: Content of a study file (``tireshell sweep``), by the name of its flaw.
STUDY_FILES: dict[str, bytes] = {
    "valid": _GOOD_STUDY.encode(),
    "valid_sample": (
        b'command = "contact"\noutput = "s.nc"\n[inputs]\nradius = "14.43in"\nK = 336\n'
        b'nodes = 512\n[grid]\ndeflection = { values = ["0.5in", "1in"] }\n'
        b'surface = { values = ["flat", "drum"] }\n'
        b'[sample]\nn = 2\nseed = 3\ndrum-radius = { uniform = ["0.8m", "1.7m"] }\n'
    ),
    "valid_refused_cases": _GOOD_STUDY.replace('"2in", 5', '"30in", 5').encode(),
    "unknown_command": _GOOD_STUDY.replace('"patch"', '"transmogrify"').encode(),
    "study_command": _GOOD_STUDY.replace('"patch"', '"sweep"').encode(),
    "unknown_option": _GOOD_STUDY.replace("K = 336", "wobble = 3").encode(),
    "empty_grid": _GOOD_STUDY.split("[grid]")[0].encode(),
    "empty_values": _GOOD_STUDY.replace("{ logspace = [2, 4, 3] }", "{ values = [] }").encode(),
    "wrong_unit": _GOOD_STUDY.replace('"2in", 5', '"2psi", 5').encode(),
    "too_large": _GOOD_STUDY.replace('"2in", 5', '"2in", 9999999')
    .replace(", 3]", ", 50]")
    .encode(),
    "bad_spacing": _GOOD_STUDY.replace("linspace", "lattice").encode(),
    "plot_input": _GOOD_STUDY.replace("K = 336", 'plot = "x.png"').encode(),
    "bad_output": _GOOD_STUDY.replace("s.zarr", "s.csv").encode(),
    "output_in_missing_folder": _GOOD_STUDY.replace("s.zarr", "missing/s.zarr").encode(),
    "missing_required": _GOOD_STUDY.replace('radius = "14.43in"\n', "").encode(),
    "bad_sample": (_GOOD_STUDY + "[sample]\nn = 0\nradius = { normal = [1, -1] }\n").encode(),
    "bad_toml": b'command = "patch"\n[grid\n',
    "utf16": _GOOD_STUDY.encode("utf-16"),
    "binary": random.Random("study").randbytes(512),
    "empty": b"",
    "nan": _GOOD_STUDY.replace("K = 336", "K = nan").encode(),
}
#: Paths that are not ordinary data files (no fixture needed).
SPECIAL_INPUTS = (
    "/dev/zero",
    "/dev/null",
    "/dev/urandom",
    "/etc",
    "/etc/passwd",
    "/proc/self/status",
    "missing.csv",
    "",
    "afile/sub.csv",
)

#: Hostile ``--out`` CSV targets: (path, fixture made at ``path``'s first part, or None).
BAD_CSV_TARGETS: tuple[tuple[str, str | None], ...] = (
    ("/proc/x.csv", None),
    ("/sys/p.csv", None),
    ("afile/sub.csv", "file"),
    ("adir.csv", "dir"),
    ("N" * 300 + ".csv", None),
    ("ro/out.csv", "readonly_dir"),
    ("curve.txt", None),
    ("curve", None),
    ("", None),
    ("missing/curve.csv", None),
    (".csv", None),
    ("curve.csv/", None),
    ("existing.csv", "sentinel"),
)
#: Hostile figure targets (``--plot``, ``--patch-plot``).
BAD_FIGURE_TARGETS: tuple[tuple[str, str | None], ...] = (
    ("/proc/x.png", None),
    ("/sys/p.svg", None),
    ("adir.png", "dir"),
    ("afile/p.png", "file"),
    ("N" * 300 + ".png", None),
    ("ro/p.pdf", "readonly_dir"),
    ("p.jpg", None),
    ("p", None),
    ("", None),
    ("p.svg.", None),
    ("missing/p.pdf", None),
    ("existing.png", "sentinel"),
)
#: Hostile ``--out`` folders (``figures``, ``reproduce``).
BAD_FOLDER_TARGETS: tuple[tuple[str, str | None], ...] = (
    ("afile", "file"),
    ("/proc/x", None),
    ("/sys/x", None),
    ("N" * 300, None),
    ("ro/figs", "readonly_dir"),
    ("afile/sub", "file"),
    ("", None),
)
GOOD_FIGURES = ("p.png", "p.svg", "p.pdf", "fig.PNG")

# ---------------------------------------------------------------------------------------------
# Cases
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One invocation: the argv after ``tireshell``, the files to make first, what was done.

    ``fixtures`` are ``(path, maker)`` pairs, paths relative to the working folder; a maker is
    ``"file"``, ``"dir"``, ``"readonly_dir"``, ``"sentinel"`` (an existing file that a failed
    run must leave as it was) or ``"data:<flaw>:<table>"`` (:data:`DATA_FILES`).
    """

    index: int
    command: str
    argv: tuple[str, ...]
    fixtures: tuple[tuple[str, str], ...] = ()
    mutations: tuple[str, ...] = ()
    expensive: bool = False

    def shell(self) -> str:
        """The command line as one would type it (very long names abbreviated)."""
        line = "tireshell " + _abbreviate(shlex.join(self.argv))
        files = ", ".join(f"{p or '(cwd)'}={m}" for p, m in self.fixtures)
        return line + (f"   [files: {files}]" if files else "")


def _abbreviate(text: str) -> str:
    """Runs of over 40 equal characters shown as ``N{x300}``."""
    return re.sub(r"(.)\1{40,}", lambda m: f"{m[1]}{{x{len(m[0])}}}", text)


@dataclass
class _Draft:
    """A case being built: ordered options (a value of None is a flag) and fixtures."""

    command: str
    options: list[list[Any]] = field(default_factory=list)
    fixtures: dict[str, str] = field(default_factory=dict)
    mutations: list[str] = field(default_factory=list)
    expensive: bool = False

    def set(self, option: str, value: str | list[str] | None) -> None:
        for item in self.options:
            if item[0] == option:
                item[1] = value
                return
        self.options.append([option, value])

    def get(self, option: str) -> Any:
        return next((v for o, v in self.options if o == option), None)

    def has(self, option: str) -> bool:
        return any(o == option for o, _ in self.options)

    def drop(self, option: str) -> None:
        self.options = [item for item in self.options if item[0] != option]

    def data_file(self, option: str, flaw: str, table: str) -> None:
        name = f"{table}.csv"
        self.fixtures[name] = f"data:{flaw}:{table}"
        self.set(option, name)

    def target(self, option: str, path: str, fixture: str | None) -> None:
        if fixture is not None:
            self.fixtures[path.split("/")[0]] = fixture
        self.set(option, path)

    def render(self, rng: random.Random, index: int) -> Case:
        argv = [self.command]
        for option, value in self.options:
            if value is None:
                argv.append(option)
            elif isinstance(value, list):
                argv += [option, *value]
            elif value.startswith("-") or rng.random() < 0.3:
                argv.append(f"{option}={value}")
            else:
                argv += [option, value]
        return Case(
            index,
            self.command,
            tuple(argv),
            tuple(sorted(self.fixtures.items())),
            tuple(self.mutations),
            self.expensive,
        )


def _pick(rng: random.Random, option: str) -> str:
    return rng.choice(GOOD[option])


def _put(rng: random.Random, draft: _Draft, *options: str) -> None:
    for option in options:
        draft.set(option, _pick(rng, option))


def _maybe(rng: random.Random, draft: _Draft, p: float, *options: str) -> None:
    for option in options:
        if rng.random() < p:
            draft.set(option, _pick(rng, option))


def _band(rng: random.Random, draft: _Draft) -> None:
    """The band options giving forces (or none of them)."""
    choice = rng.random()
    if choice < 0.3:
        _put(rng, draft, "--width", "--thickness", "--modulus")
    elif choice < 0.45:
        _put(rng, draft, "--width", "--foundation-modulus")


def _surface(rng: random.Random, draft: _Draft) -> None:
    kind = rng.choices(("flat", "drum", "cleat", "profile"), (4, 2, 2, 1))[0]
    if rng.random() < (0.2 if kind == "flat" else 0.5):
        draft.set("--surface", kind)
    if kind == "drum":
        _put(rng, draft, "--drum-radius")
    elif kind == "cleat":
        _put(rng, draft, "--cleat-height", "--cleat-width")
        _maybe(rng, draft, 0.4, "--cleat-position")
        if rng.random() < 0.3:
            draft.set("--cleat-shape", rng.choice(("rect", "round")))
    elif kind == "profile":
        draft.data_file("--profile", "valid", "profile")


def _json(rng: random.Random, draft: _Draft) -> None:
    if rng.random() < 0.6:
        draft.set("--json", None)


# One builder per command family: a valid invocation with random good values.


def _report_family(rng: random.Random) -> _Draft:
    """``patch``, ``stress``, ``calibrate``: closed forms of the report."""
    command = rng.choice(("patch", "stress", "calibrate"))
    draft = _Draft(command)
    _put(rng, draft, "--radius")
    if command == "patch":
        _put(rng, draft, "--deflection", "--K")
    elif command == "stress":
        _put(rng, draft, "--thickness", "--modulus", "--deflection")
        _maybe(rng, draft, 0.6, "--pressure")
    elif rng.random() < 0.5:
        _put(rng, draft, "--deflection", "--patch-length")
    else:
        draft.data_file("--data", "valid", "footprints")
    if command == "calibrate" and rng.random() < 0.5:
        draft.set("--method", rng.choice(("report", "exact")))
    _json(rng, draft)
    return draft


def _calibrate_load_family(rng: random.Random) -> _Draft:
    draft = _Draft("calibrate-load")
    _put(rng, draft, "--radius")
    draft.data_file("--data", "valid", "loads")
    _maybe(rng, draft, 0.4, "--K", "--width")
    _json(rng, draft)
    return draft


def _contact_family(rng: random.Random) -> _Draft:
    draft = _Draft("contact")
    _put(rng, draft, "--radius", "--deflection", "--K")
    _surface(rng, draft)
    if rng.random() < 0.5:
        draft.set("--method", rng.choice(("exact", "report", "discrete")))
    _maybe(rng, draft, 0.4, "--nodes")
    _band(rng, draft)
    if rng.random() < 0.05:
        draft.set("--plot", rng.choice(GOOD_FIGURES))
        _maybe(rng, draft, 0.5, "--exaggeration")
    _json(rng, draft)
    return draft


def _load_deflection_family(rng: random.Random) -> _Draft:
    draft = _Draft("load-deflection")
    _put(rng, draft, "--radius", "--K")
    _surface(rng, draft)
    if rng.random() < 0.5:
        draft.set("--method", rng.choice(("exact", "report", "discrete")))
    if rng.random() < 0.6:
        _put(rng, draft, "--max-deflection")
        _maybe(rng, draft, 0.6, "--points")
    else:
        draft.set("--deflections", _pick(rng, "--deflections").split(" "))
    surface = draft.get("--surface") or ("drum" if draft.has("--drum-radius") else "flat")
    if (surface not in ("flat", "drum") and not draft.has("--nodes")) or rng.random() < 0.3:
        draft.set("--nodes", rng.choice(("256", "512", "1024")))
    draft.set("--out", rng.choice(("curve.csv", "out.CSV", "sub/curve.csv")))
    if draft.get("--out").startswith("sub/"):
        draft.fixtures["sub"] = "dir"
    _band(rng, draft)
    if rng.random() < 0.04:
        draft.set("--plot", rng.choice(GOOD_FIGURES))
    if rng.random() < 0.02:
        draft.set("--patch-plot", rng.choice(GOOD_FIGURES))
    _json(rng, draft)
    return draft


def _folder_family(rng: random.Random) -> _Draft:
    """``figures`` and ``reproduce``: a folder of figures (slow: a small share)."""
    draft = _Draft(rng.choice(("figures", "reproduce")))
    if rng.random() < 0.7:
        draft.set("--out", rng.choice(("figs", "out/figs", "adir")))
        if draft.get("--out") == "adir":
            draft.fixtures["adir"] = "dir"
    _json(rng, draft)
    return draft


#: (builder, weight): the share of cases of each family.
def _dynamics_family(rng: random.Random) -> _Draft:
    """``modes``, ``rolling`` and ``response``: the dimensional band."""
    command = rng.choice(("modes", "rolling", "response"))
    draft = _Draft(command)
    _put(rng, draft, "--radius", "--width", "--thickness", "--modulus", "--density")
    _put(rng, draft, rng.choice(("--K", "--foundation-modulus")))
    _maybe(rng, draft, 0.4, "--pressure", "--damping")
    if command == "rolling":
        _put(rng, draft, "--speed", "--deflection")
        if rng.random() < 0.2:
            draft.set("--surface", "drum")
            _put(rng, draft, "--drum-radius")
        _maybe(rng, draft, 0.2, "--nodes", "--tread-compliance")
    elif command == "response":
        _maybe(rng, draft, 0.5, "--f-min", "--f-max", "--points")
        if rng.random() < 0.4:
            draft.set("--input", rng.choice(("force", "displacement")))
        if rng.random() < 0.4:
            draft.set("--model", rng.choice(("report", "inextensible")))
        if rng.random() < 0.05:
            draft.set("--out", "response.csv")
    else:
        _maybe(rng, draft, 0.4, "--speed", "--max-order")
        if rng.random() < 0.4:
            draft.set("--model", rng.choice(("report", "inextensible", "rotating")))
    if rng.random() < 0.03:
        draft.set("--plot", rng.choice(GOOD_FIGURES))
    _json(rng, draft)
    return draft


def _transient_family(rng: random.Random) -> _Draft:
    """``transient``: a short run over a surface, the axle held, moved or on a quarter car."""
    draft = _Draft("transient")
    _put(rng, draft, "--radius", "--width", "--thickness", "--modulus", "--density")
    _put(rng, draft, rng.choice(("--K", "--foundation-modulus")), "--deflection")
    # these soft bands stand waves at a few m/s: mostly below that
    draft.set("--speed", rng.choice(("0", "1m/s", "3m/s", "10km/h", "80km/h")))
    _put(rng, draft, "--duration", "--dt")
    _maybe(rng, draft, 0.3, "--damping", "--rho-inf", "--tread-compliance")
    kind = rng.choice(("flat", "cleat", "step", "cleats", "drum", "drum-cleat"))
    draft.set("--surface", kind)
    if kind == "cleat" or kind == "cleats" or kind == "drum-cleat":
        _put(rng, draft, "--cleat-height", "--cleat-width")
    if kind == "cleat":
        _maybe(rng, draft, 0.6, "--cleat-position")
    elif kind == "cleats":
        _put(rng, draft, "--cleat-positions")
    elif kind == "step":
        _put(rng, draft, "--step-height")
        _maybe(rng, draft, 0.5, "--step-position", "--step-ramp")
    if kind.startswith("drum"):
        _put(rng, draft, "--drum-radius")
    if kind == "drum-cleat":
        _maybe(rng, draft, 0.5, "--cleat-angle")
    if rng.random() < 0.2:
        draft.set("--model", "inextensible")
    if rng.random() < 0.25:
        draft.set("--axle", "quarter-car")
        _put(rng, draft, "--unsprung-mass")
        _maybe(rng, draft, 0.5, "--suspension-stiffness", "--suspension-damping")
    if rng.random() < 0.1:
        draft.set("--out", "run.csv")
    if rng.random() < 0.03:
        draft.set("--plot", rng.choice(GOOD_FIGURES))
    _json(rng, draft)
    return draft


def _fit_family(rng: random.Random) -> _Draft:
    """``fit``: a band identified from a load curve or footprints."""
    draft = _Draft("fit")
    _put(rng, draft, "--radius")
    kinds = ("loads", "footprints", "stiffnesses", "footprints_by_load")
    first = rng.choice(kinds)
    draft.data_file("--data", "valid", first)
    if rng.random() < 0.3:  # a second kind of data
        second = rng.choice(kinds)
        draft.fixtures[f"{second}_2.csv"] = f"data:valid:{second}"
        draft.options.append(["--data", f"{second}_2.csv"])
        first = second if second in kinds[2:] else first
    # by load, every evaluation of the band is a root search: a model with S on these
    # made-up rows wanders for minutes (issue 9 note), so those draw the report model only
    if rng.random() < 0.4 and first not in kinds[2:]:
        # the tread model on the 4-row footprint table (3 groups and the scale on 4 rows, a
        # ridge) takes 25 s on a loaded 2-core machine, near the 60 s limit: loads only
        models = ("report", "inflated", "tread") if first == "loads" else ("report", "inflated")
        draft.set("--model", rng.choice(models))
    _maybe(rng, draft, 0.3, "--width")
    _json(rng, draft)
    return draft


#: Tire sizes of every family, and text that is not one.
_SIZES = (
    "205/55R16 91V", "LT245/75R16 120/116S", "8.00-14", "31x10.50R15 109Q", "H44.5x16.5-21",
    "49x17", "205/5xR16", "", "R16", "x" * 300, "205/55R16 999Q",
)  # fmt: skip


def _tir_family(rng: random.Random) -> _Draft:
    """``size`` and ``tir``: a size designation, a shipped or a broken property file."""
    command = rng.choice(("size", "tir"))
    draft = _Draft(command)
    if command == "size":
        draft.options.append([rng.choice(_SIZES), None])
    else:
        draft.options.append([rng.choice(("mf61", "fed_60psi", "mf62", "nope", "/dev/null")), None])
    _json(rng, draft)
    return draft


def _sweep_family(rng: random.Random) -> _Draft:
    """``sweep`` of a study file (valid, or with one flaw) and ``plot`` of its store."""
    flaw = rng.choice(sorted(STUDY_FILES))
    draft = _Draft("sweep")
    path = rng.choice(("study.toml", "study.toml", "missing.toml", "/dev/null", "adir"))
    if path == "study.toml":
        draft.fixtures[path] = f"study:{flaw}"
    elif path == "adir":
        draft.fixtures[path] = "dir"
    draft.options.append([path, None])
    draft.set("--workers", rng.choice(("1", "1", "1", "0", "-1", "abc", "1.5")))
    if rng.random() < 0.2:
        draft.set("--resume", None)
    if rng.random() < 0.1:
        draft.drop("--workers")
        draft.set("--scheduler", rng.choice(("nonsense", "tcp://", "host:99999")))
    _json(rng, draft)
    return draft


FAMILIES: tuple[tuple[Callable[[random.Random], _Draft], float], ...] = (
    (_report_family, 0.28),
    (_calibrate_load_family, 0.1),
    (_contact_family, 0.32),
    (_load_deflection_family, 0.28),
    (_folder_family, 0.01),
    (_dynamics_family, 0.15),
    (_fit_family, 0.05),
    (_tir_family, 0.03),
    (_transient_family, 0.08),
    (_sweep_family, 0.04),
)

# Mutations: each makes a valid draft hostile in one way and returns what it did.


def _quantity_options(draft: _Draft) -> list[str]:
    return [o for o, _ in draft.options if KIND.get(o) in ("length", "pressure", "number")]


def _bad_value(rng: random.Random, draft: _Draft) -> str | None:
    options = [o for o, _ in draft.options if o in KIND and KIND[o] != "data"]
    if not options:
        return None
    option = rng.choice(options)
    kind = KIND[option]
    if kind == "integer":
        value = rng.choice(BAD_INTEGERS)
    elif kind == "choice":
        value = rng.choice(BAD_CHOICES)
    elif kind == "list":
        value = rng.choice(BAD_LISTS)
    elif kind == "figure":
        return _bad_target(rng, draft, option)
    else:
        pool = rng.choice((BAD_QUANTITIES, EXTREMES, WRONG_UNITS[kind], UNKNOWN_UNITS))
        value = rng.choice(pool)
    draft.set(option, [value] if kind == "list" else value)
    return f"{option}={value!r}"


def _bad_target(rng: random.Random, draft: _Draft, option: str) -> str:
    table = BAD_CSV_TARGETS if option == "--out" else BAD_FIGURE_TARGETS
    if draft.command in ("figures", "reproduce"):
        table = BAD_FOLDER_TARGETS
    path, fixture = rng.choice(table)
    draft.target(option, path, fixture)
    return f"{option}={path!r}" + (f" ({fixture})" if fixture else "")


def _bad_output(rng: random.Random, draft: _Draft) -> str | None:
    if draft.command == "load-deflection":
        option = rng.choice(("--out", "--out", "--plot", "--patch-plot"))
    elif draft.command in ("contact", "modes", "rolling"):
        option = "--plot"
    elif draft.command == "response":
        option = rng.choice(("--out", "--plot"))
    elif draft.command in ("figures", "reproduce"):
        option = "--out"
    else:
        return None
    return _bad_target(rng, draft, option)


def _bad_data(rng: random.Random, draft: _Draft) -> str | None:
    option = "--data" if draft.has("--data") else "--profile" if draft.has("--profile") else None
    if option is None:
        return None
    table = {"calibrate": "footprints", "calibrate-load": "loads", "fit": "loads"}.get(
        draft.command, "profile"
    )
    if rng.random() < 0.25:
        path = rng.choice(SPECIAL_INPUTS)
        draft.fixtures.pop(draft.get(option), None)
        if path.startswith("afile/"):
            draft.fixtures["afile"] = "file"
        draft.set(option, path)
        return f"{option}={path!r}"
    flaw = rng.choice([f for f in DATA_FILES if f not in ("valid", "huge")] * 8 + ["huge"])
    if flaw == "huge":
        draft.expensive = True
    draft.data_file(option, flaw, table)
    return f"{option}=<{flaw} {table}>"


def _drop_option(rng: random.Random, draft: _Draft) -> str | None:
    if not draft.options:
        return None
    option = rng.choice(draft.options)[0]
    draft.drop(option)
    return f"dropped {option}"


def _mixed_options(rng: random.Random, draft: _Draft) -> str | None:
    """Options of another surface, two data sources, a repeated, unknown or stray argument."""
    choice = rng.random()
    if choice < 0.7:
        if draft.command in ("contact", "load-deflection") and choice < 0.4:
            option = rng.choice(("--drum-radius", "--cleat-height", "--cleat-width", "--profile"))
            if option == "--profile":
                draft.data_file(option, "valid", "profile")
            else:
                _put(rng, draft, option)
            return f"mixed in {option}"
        if draft.command == "load-deflection":
            _put(rng, draft, "--max-deflection", "--points")
            draft.set("--deflections", ["5mm,10mm"])
            return "both --max-deflection and --deflections"
        if draft.command == "calibrate":
            _put(rng, draft, "--deflection", "--patch-length")
            draft.data_file("--data", "valid", "footprints")
            return "both --data and a footprint"
    if choice < 0.85 and draft.has("--radius"):
        draft.options.append(["--radius", _pick(rng, "--radius")])
        return "--radius given twice"
    if choice < 0.93:
        draft.options.insert(rng.randrange(len(draft.options) + 1), ["--bogus", "1"])
        return "unknown option --bogus"
    draft.options.append(["stray", None])
    return "a stray word"


def _resource_abuse(rng: random.Random, draft: _Draft) -> str | None:
    """Valid but heavy, or denial-of-service arguments."""
    choice = rng.random()
    if choice < 0.15:
        options = _quantity_options(draft)
        if options:
            option, value = rng.choice(options), rng.choice(DENIAL_OF_SERVICE)
            draft.set(option, value)
            return f"{option}={value!r} (denial of service)"
    if draft.command not in ("contact", "load-deflection"):
        return None
    draft.expensive = True
    if draft.command == "load-deflection" and choice < 0.35:
        points = rng.choice(("100000", "20000", "1000", "201"))
        draft.drop("--deflections")
        draft.set("--max-deflection", _pick(rng, "--max-deflection"))
        draft.set("--points", points)
        return f"--points={points}"
    if choice < 0.6:
        nodes = rng.choice(("8192", "16384", "32768", "65536", "65536", "131072", "100000000"))
        draft.set("--nodes", nodes)
        return f"--nodes={nodes}"
    radius = "14.43in"
    deflection = rng.choice(("12.9in", "13.5in", "14.3in", "14.43in", "15in"))
    draft.set("--radius", radius)
    draft.drop("--max-deflection")
    draft.drop("--deflections")
    draft.drop("--points")
    if draft.command == "contact":
        draft.set("--deflection", deflection)
    else:
        draft.set("--deflections", [f"1in,5in,{deflection}"])
    if rng.random() < 0.5:
        draft.set("--nodes", rng.choice(("8192", "32768", "65536")))
    if rng.random() < 0.3:
        draft.set("--K", rng.choice(("1e6", "1e12", "1e-300")))
    return f"deflection {deflection} on radius {radius}"


#: (mutation, weight).
MUTATIONS: tuple[tuple[Callable[[random.Random, _Draft], str | None], float], ...] = (
    (_bad_value, 0.5),
    (_bad_output, 0.14),
    (_bad_data, 0.14),
    (_drop_option, 0.08),
    (_mixed_options, 0.08),
    (_resource_abuse, 0.06),
)


def generate(seed: int, count: int) -> list[Case]:
    """``count`` hostile invocations over every command, the same for the same seed.

    Parameters
    ----------
    seed : int
        Seed of the generator.
    count : int
        Number of cases.

    Returns
    -------
    list of Case
        About a quarter valid as built, the rest with one to three mutations.
    """
    rng = random.Random(seed)
    builders, weights = zip(*FAMILIES, strict=True)
    mutations, mutation_weights = zip(*MUTATIONS, strict=True)
    cases = []
    for index in range(count):
        draft = rng.choices(builders, weights)[0](rng)
        for _ in range(rng.choices((0, 1, 2, 3), (0.25, 0.5, 0.18, 0.07))[0]):
            done = rng.choices(mutations, mutation_weights)[0](rng, draft)
            if done is not None:
                draft.mutations.append(done)
        cases.append(draft.render(rng, index))
    return cases


# ---------------------------------------------------------------------------------------------
# The working folder: fixtures and snapshots
# ---------------------------------------------------------------------------------------------


def make_fixtures(case: Case, folder: Path) -> None:
    """Create the case's files in ``folder`` (its working folder)."""
    for path, maker in case.fixtures:
        target = folder / path
        target.parent.mkdir(parents=True, exist_ok=True)
        if maker == "file":
            target.write_text("not a folder\n")
        elif maker == "dir":
            target.mkdir(exist_ok=True)
        elif maker == "readonly_dir":
            target.mkdir(exist_ok=True)
            target.chmod(0o555)
        elif maker == "sentinel":
            target.write_text("sentinel: must survive a failed run\n")
        elif maker.startswith("study:"):
            target.write_bytes(STUDY_FILES[maker.split(":", 1)[1]])
        else:
            _, flaw, table = maker.split(":")
            target.write_bytes(DATA_FILES[flaw](table))


Snapshot = dict[str, tuple[str, int, int]]


def snapshot(folder: Path) -> Snapshot:
    """Every entry under ``folder`` (hidden ones too): kind, size, modification time [ns]."""
    found: Snapshot = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = Path(root) / name
            info = path.lstat()
            kind = "dir" if stat.S_ISDIR(info.st_mode) else "file"
            size = 0 if kind == "dir" else info.st_size
            found[str(path.relative_to(folder))] = (kind, size, info.st_mtime_ns)
    return found


def remove_folder(folder: Path) -> None:
    """Remove a working folder, read-only parts included."""
    for root, dirs, _ in os.walk(folder):
        for name in dirs:
            with contextlib.suppress(OSError):
                (Path(root) / name).chmod(0o755)
    shutil.rmtree(folder, ignore_errors=True)


# ---------------------------------------------------------------------------------------------
# The classifier
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Outcome:
    """How a case ended: its class, why, the exit status, the time and the end of stderr."""

    case: Case
    outcome: str
    reasons: tuple[str, ...]
    status: int | None
    seconds: float
    stderr: str
    runner: str = "in-process"

    def describe(self) -> str:
        """One example for a summary: the command line, why, and the last line of stderr."""
        last = self.stderr.strip().splitlines()[-1:] if self.stderr.strip() else []
        lines = [f"    {self.case.shell()}", f"      -> {'; '.join(self.reasons)}"]
        if last and last[0] not in " ".join(self.reasons):
            lines.append(f"      stderr: {_abbreviate(last[0])[:300]}")
        return "\n".join(lines)


_OPTION = re.compile(r"--[A-Za-z][A-Za-z0-9-]*")
_FILE_OPTIONS = ("--data", "--profile", "--out", "--plot", "--patch-plot")
#: Payload keys (any nesting) that can never be negative.
_NON_NEGATIVE = {
    "load_parameter",
    "load_N",
    "load_scale_N",
    "load_scale_stderr_N",
    "edge_line_load_parameter",
    "point_load_parameter",
    "peak_pressure_parameter",
    "magnitude",
    "patch_length_m",
    "patch_length",
    "geometric_length_m",
    "half_angle_rad",
    "K",
    "K_stderr",
    "rms_residual_m",
    "rms_residual_N",
}
#: Text rows (label at the start of the line) whose value can never be negative.
_NON_NEGATIVE_ROWS = (
    "patch length",
    "load parameter F",
    "edge line load",
    "point load",
    "line load ",
    "load W",
    "K ",
    "standard error",
)
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _options_named(argv: Sequence[str]) -> set[str]:
    return {a.split("=", 1)[0] for a in argv if a.startswith("--")}


def _file_values(argv: Sequence[str]) -> set[str]:
    """The files given, and the positional arguments (a message quoting one names it)."""
    values = {a for a in argv[1:] if a.strip() and not a.startswith("-")} - {
        v for i, v in enumerate(argv[1:], 1) if argv[i - 1].startswith("--")
    }
    for i, arg in enumerate(argv):
        option, _, value = arg.partition("=")
        if option in _FILE_OPTIONS:
            value = value if "=" in arg else (argv[i + 1] if i + 1 < len(argv) else "")
            if value.strip():
                values.add(value)
    return values


@functools.cache
def _command_options(command: str) -> set[str]:
    from tireshell.cli.parser import COMMANDS, build_parser
    from tireshell.cli.study import STUDY_COMMANDS

    _, subparsers = build_parser(commands={**COMMANDS, **STUDY_COMMANDS})
    positional = {a.dest for a in subparsers[command]._actions if not a.option_strings}
    return set(subparsers[command].options.values()) | {"--help"} | positional


def _error_problems(case: Case, stderr: str) -> list[str]:
    """Why an exit-2 message is not one line naming an option or a file of the argv."""
    lines = stderr.rstrip("\n").split("\n")
    prefix = f"tireshell {case.command}: error: "
    if len(lines) != 1:
        return [f"{len(lines)} lines on stderr"]
    if not lines[0].startswith(prefix):
        return [f"message does not start with {prefix!r}"]
    message = lines[0][len(prefix) :]
    named = set(_OPTION.findall(message))
    known = _options_named(case.argv) | _command_options(case.command)
    subject = message.split(": error: ", 1)[-1].split(" ", 1)[0]  # a positional, by name
    if named & known or subject in known or any(v in message for v in _file_values(case.argv)):
        return []
    missing = message.partition("the following arguments are required: ")[2]
    if missing and set(missing.replace(",", " ").split()) <= _command_options(case.command):
        return []  # names the required arguments (a positional by its name) that are missing
    stray = message.partition("unrecognized arguments: ")[2].split()
    if stray and all(token in case.argv for token in stray):
        return []  # names the arguments the command does not take, as typed
    if named:
        return [f"names {', '.join(sorted(named))}, not an option of the command"]
    return ["names no option or file of the argv"]


def _numbers(value: Any, key: str = "") -> Iterator[tuple[str, float]]:
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _numbers(v, str(k))
    elif isinstance(value, list | tuple):
        for v in value:
            yield from _numbers(v, key)
    elif isinstance(value, int | float) and not isinstance(value, bool):
        yield key, float(value)


def _value_problems(payload: Any) -> list[str]:
    """Non-finite numbers and negative loads, patch lengths and the like in a payload."""
    problems = []
    for key, value in _numbers(payload):
        if not math.isfinite(value):
            problems.append(f"non-finite {key} = {value}")
        elif value < 0 and key in _NON_NEGATIVE:
            problems.append(f"negative {key} = {value:.6g}")
    return problems[:3]


def _surface_of(payload: dict[str, Any]) -> str:
    surface = payload.get("surface")
    return str(surface.get("type")) if isinstance(surface, dict) else "?"


def _contact_problems(payload: dict[str, Any]) -> list[str]:
    """A symmetric problem's answer must be symmetric; a pressed band must touch."""
    problems = []
    surface = _surface_of(payload)
    deflection = payload.get("deflection_m") or 0.0
    radius = payload.get("radius_m") or 1.0
    if surface in ("flat", "drum", "cleat") and deflection > 1e-9 * radius:
        if payload.get("regime") == "none":
            problems.append(f"regime 'none' at deflection {deflection:g} m on a {surface}")
    if surface in ("flat", "drum"):
        load = abs(payload.get("load_parameter") or 0.0)
        horizontal = abs(payload.get("horizontal_load_parameter") or 0.0)
        if horizontal > 1e-4 * load + 1e-12:
            problems.append(f"horizontal load {horizontal:.3g} on a symmetric {surface}")
        nodes = payload.get("nodes") or 4096
        tolerance = 3 * 2 * math.pi * radius / nodes
        zones = [tuple(z) for z in payload.get("zones_road_m") or []]
        for x0, x1 in zones:
            if not any(abs(y0 + x1) < tolerance and abs(y1 + x0) < tolerance for y0, y1 in zones):
                problems.append(f"zone [{x0:.5g}, {x1:.5g}] m has no mirror image")
                break
    return problems


def _curve_problems(h: Sequence[float], load: Sequence[float], method: str) -> list[str]:
    """The load of a rigid surface pressed in by ``h`` never decreases (exact contact)."""
    if method not in ("exact", "discrete"):
        return []
    if len(h) != len(load):
        return [f"{len(h)} deflections but {len(load)} loads"]
    pairs = sorted(zip(h, load, strict=True))
    peak = max((abs(f) for _, f in pairs), default=0.0)
    for (h0, f0), (h1, f1) in itertools.pairwise(pairs):
        if h1 > h0 and f1 < f0 - 1e-6 * peak:
            return [f"load decreases from {f0:.6g} to {f1:.6g} as H goes {h0:.6g} -> {h1:.6g} m"]
    return []


def _json_problems(case: Case, stdout: str) -> list[str]:
    try:
        payload = json.loads(stdout)
    except ValueError as exc:
        return [f"--json output is not JSON ({exc})"]
    if not isinstance(payload, dict):
        return ["--json output is not one object"]
    problems = _value_problems(payload)
    if case.command == "contact":
        problems += _contact_problems(payload)
    if case.command == "load-deflection" and isinstance(payload.get("load_parameter"), list):
        h, load = payload.get("deflection_m") or [], payload["load_parameter"]
        if len(h) == len(load):
            problems += _curve_problems(h, load, str(payload.get("method")))
    return problems


def _text_problems(stdout: str) -> list[str]:
    problems = []
    if re.search(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", stdout, re.IGNORECASE):
        problems.append("'nan' or 'inf' in the text output")
    for line in stdout.splitlines():
        text = line.strip()
        for label in _NON_NEGATIVE_ROWS:
            if text.startswith(label):
                value = _NUMBER.search(text[len(label) :])
                if value and float(value.group()) < 0:
                    problems.append(f"negative value in the text: {text[:100]!r}")
    return problems[:3]


def _argument(argv: Sequence[str], option: str) -> str | None:
    for i, arg in enumerate(argv):
        if arg == option and i + 1 < len(argv):
            return argv[i + 1]
        if arg.startswith(option + "="):
            return arg[len(option) + 1 :]
    return None


def _written_csv_problems(case: Case, folder: Path) -> list[str]:
    """The ``--out`` table of ``load-deflection``: present, finite, loads non-negative, monotone."""
    out = _argument(case.argv, "--out")
    if out is None:
        return []
    path = folder / out
    if not path.is_file() or path.stat().st_size == 0:
        return [f"--out {out} not written"]
    import csv

    rows = list(csv.reader(path.read_text().splitlines()))
    names = [cell.split(" [")[0] for cell in rows[0]]
    try:
        columns = {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(names)}
    except (ValueError, IndexError):
        return [f"--out {out} has a cell that is not a number"]
    problems = _value_problems(
        {n: v for n, v in columns.items() if n in ("load_parameter", "patch_length")}
        | {"load_N": columns.get("load", [])}
    )
    if not problems and "deflection" in columns:
        method = _argument(case.argv, "--method") or "exact"
        loads = columns.get("load_parameter", [])
        problems += _curve_problems(columns["deflection"], loads, method)
    return [f"--out {out}: {p}" for p in problems]


def _written_file_problems(case: Case, folder: Path) -> list[str]:
    problems = []
    for option in ("--plot", "--patch-plot"):
        path = _argument(case.argv, option)
        if path is not None and not (folder / path).is_file():
            problems.append(f"{option} {path} not written")
    if case.command in ("figures", "reproduce"):
        out = folder / (_argument(case.argv, "--out") or "tireshell-output")
        if not out.is_dir() or not any(out.iterdir()):
            problems.append(f"no figures in {out.name}")
    if case.command == "load-deflection":
        problems += _written_csv_problems(case, folder)
    return problems


def _left_behind(before: Snapshot, after: Snapshot) -> list[str]:
    new = sorted(set(after) - set(before))
    changed = sorted(
        p for p in before if before[p][0] == "file" and after.get(p, before[p]) != before[p]
    )
    gone = sorted(set(before) - set(after))
    return (
        [f"new {p}" for p in new[:3]]
        + [f"changed {p}" for p in changed[:3]]
        + [f"removed {p}" for p in gone[:3]]
    )


_FRAME = re.compile(r'File "([^"]+)", line (\d+), in (\S+)')


def _where(error: str) -> str:
    """The exception of a traceback and where tireshell called into the failing code."""
    last = error.strip().splitlines()[-1][:200]
    frames = [m for m in _FRAME.finditer(error) if "/tireshell/" in m[1]]
    if not frames:
        return last
    path, line, function = frames[-1].groups()
    return f"{last} in {path.split('/tireshell/', 1)[1]}:{line} {function}"


def classify(
    case: Case,
    *,
    status: int | None,
    stdout: str,
    stderr: str,
    error: str | None,
    timed_out: bool,
    before: Snapshot,
    after: Snapshot,
    folder: Path,
) -> tuple[str, list[str]]:
    """The outcome class of a run and the reasons for it.

    Parameters
    ----------
    case : Case
        What was run.
    status : int or None
        Exit status (None when the run did not end).
    stdout, stderr : str
        What it printed.
    error : str or None
        The traceback of an uncaught exception (in-process), or None.
    timed_out : bool
        Whether it ran past the time limit.
    before, after : Snapshot
        The working folder before and after the run.
    folder : pathlib.Path
        The working folder (outputs are checked in it).

    Returns
    -------
    (str, list of str)
        One of :data:`CLASSES` and why.
    """
    if timed_out:
        return "timeout", ["ran past the time limit"]
    if error is None and "Traceback (most recent call last)" in stderr:
        error = stderr
    if error is not None:
        return "traceback", [_where(error)]
    left = _left_behind(before, after)
    if status != 0 and left:
        return "file_left_after_error", left
    if status not in (0, 2):
        return "wrong_status", [f"exit status {status}"]
    if status == 2:
        problems = _error_problems(case, stderr)
        return ("bad_message", problems) if problems else ("clean_error", [])
    if re.search(r"Traceback|Error|error:|Warning", stderr):
        return "wrong_status", ["exit status 0 with an error or warning on stderr"]
    problems = _json_problems(case, stdout) if "--json" in case.argv else _text_problems(stdout)
    problems += _written_file_problems(case, folder)
    temporary = [p for p in after if Path(p).name.startswith(".") and p.endswith(".tmp")]
    problems += [f"stray temporary file {p}" for p in temporary[:2]]
    return ("impossible_output", problems) if problems else ("ok", [])


# ---------------------------------------------------------------------------------------------
# Runners
# ---------------------------------------------------------------------------------------------


class CaseTimeout(BaseException):
    """Raised by the alarm inside a worker (a BaseException, so ``except Exception`` misses
    it)."""


def _on_alarm(signum: int, frame: Any) -> None:
    raise CaseTimeout()


def _limit_resources() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def _worker_environment() -> None:
    os.environ.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MPLBACKEND="Agg")


def run_in_process(case: Case, base: Path, timeout: float = TIMEOUT) -> Outcome:
    """Run a case through ``main(argv)`` in this process, in a fresh folder under ``base``.

    Parameters
    ----------
    case : Case
        The case.
    base : pathlib.Path
        Folder in which the working folder is made (and removed after).
    timeout : float
        Time limit [s], by ``setitimer``.

    Returns
    -------
    Outcome
    """
    import warnings

    from tireshell.cli.main import main

    folder = Path(tempfile.mkdtemp(prefix=f"case{case.index}-", dir=base))
    home = os.getcwd()
    try:
        make_fixtures(case, folder)
        before = snapshot(folder)
        out, err = io.StringIO(), io.StringIO()
        status: int | None = None
        error = None
        timed_out = False
        os.chdir(folder)
        previous = signal.signal(signal.SIGALRM, _on_alarm)
        start = time.perf_counter()
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                with warnings.catch_warnings():
                    warnings.simplefilter("always")
                    signal.setitimer(signal.ITIMER_REAL, timeout)
                    try:
                        status = main(list(case.argv[:]))
                    except SystemExit as exc:
                        status = exc.code if isinstance(exc.code, int) else 1
                    finally:
                        signal.setitimer(signal.ITIMER_REAL, 0)
        except CaseTimeout:
            timed_out = True
        except BaseException:
            error = traceback.format_exc()
        seconds = time.perf_counter() - start
        signal.signal(signal.SIGALRM, previous)
        os.chdir(home)
        with contextlib.suppress(Exception):
            import matplotlib.pyplot as plt

            plt.close("all")
        after = snapshot(folder)
        outcome, reasons = classify(
            case,
            status=status,
            stdout=out.getvalue(),
            stderr=err.getvalue(),
            error=error,
            timed_out=timed_out,
            before=before,
            after=after,
            folder=folder,
        )
        return Outcome(case, outcome, tuple(reasons), status, seconds, err.getvalue()[-2000:])
    finally:
        os.chdir(home)
        remove_folder(folder)


def _serve(connection: Any, base: str, timeout: float) -> None:
    """A worker: run the cases it is sent, send back their outcomes."""
    _worker_environment()
    _limit_resources()
    import tireshell.cli.main  # noqa: F401  (imported once, before the first alarm)

    while True:
        case = connection.recv()
        if case is None:
            return
        try:
            connection.send(run_in_process(case, Path(base), timeout))
        except MemoryError:
            connection.send(None)
        except Exception:
            connection.send(traceback.format_exc())  # a bug of this harness, not of tireshell


class InProcessRunner:
    """A worker process calling ``main(argv)``; killed and restarted when a case hangs.

    Parameters
    ----------
    base : pathlib.Path
        Folder for the working folders.
    timeout : float
        Time limit of a case [s]; the worker is killed ``grace`` seconds after it.
    grace : float
        Extra seconds before a hung worker is killed.
    """

    def __init__(self, base: Path, timeout: float = TIMEOUT, grace: float = 10.0) -> None:
        self.base, self.timeout, self.grace = base, timeout, grace
        self._process: Any = None
        self._connection: Any = None
        self._starting = 0.0  # extra wait for the first case: the worker's imports [s]

    def _start(self) -> None:
        context = multiprocessing.get_context("spawn")
        self._connection, child = context.Pipe()
        self._process = context.Process(
            target=_serve, args=(child, str(self.base), self.timeout), daemon=True
        )
        self._process.start()
        child.close()
        self._starting = 30.0

    def run(self, case: Case) -> Outcome:
        """Run one case; a hang past the alarm counts as a timeout.

        Parameters
        ----------
        case : Case
            The case.

        Returns
        -------
        Outcome
        """
        if self._process is None or not self._process.is_alive():
            self._start()
        start = time.perf_counter()
        self._connection.send(case)
        wait, self._starting = self.timeout + self.grace + self._starting, 0.0
        if self._connection.poll(wait):
            with contextlib.suppress(EOFError):
                outcome = self._connection.recv()
                if isinstance(outcome, str):
                    raise RuntimeError(f"the fuzz harness failed on {case.shell()}:\n{outcome}")
                if outcome is not None:
                    return outcome
            self.close()
            reasons = ("the worker died (out of memory?)",)
            return Outcome(case, "traceback", reasons, None, time.perf_counter() - start, "")
        self.close()
        reasons = (f"killed after {time.perf_counter() - start:.0f} s (alarm could not fire)",)
        return Outcome(case, "timeout", reasons, None, time.perf_counter() - start, "")

    def close(self) -> None:
        """Stop the worker (killed if it does not stop at once)."""
        if self._process is not None:
            with contextlib.suppress(OSError, BrokenPipeError):
                self._connection.send(None)
            self._process.join(1.0)
            if self._process.is_alive():
                self._process.kill()
                self._process.join()
            self._process = None


def run_subprocess(case: Case, base: Path, timeout: float = TIMEOUT) -> Outcome:
    """Run a case through the console script, ``python -m tireshell.cli``, in a fresh folder.

    Parameters
    ----------
    case : Case
        The case.
    base : pathlib.Path
        Folder in which the working folder is made (and removed after).
    timeout : float
        Time limit [s]; the process is killed after it.

    Returns
    -------
    Outcome
    """
    folder = Path(tempfile.mkdtemp(prefix=f"case{case.index}-", dir=base))
    env = dict(os.environ, PYTHONPATH=str(SRC), MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1")
    limit = f'ulimit -v {MEMORY_LIMIT // 1024}; exec "$@"'
    command = ["sh", "-c", limit, "sh", sys.executable, "-m", "tireshell.cli", *case.argv[:]]
    try:
        make_fixtures(case, folder)
        before = snapshot(folder)
        start = time.perf_counter()
        try:
            done = subprocess.run(
                command,
                cwd=folder,
                env=env,
                stdin=subprocess.DEVNULL,
                capture_output=True,
                timeout=timeout,
                check=False,
            )
            status, stdout, stderr, timed_out = done.returncode, done.stdout, done.stderr, False
        except subprocess.TimeoutExpired:
            status, stdout, stderr, timed_out = None, b"", b"", True
        seconds = time.perf_counter() - start
        text_out = stdout.decode(errors="replace")
        text_err = stderr.decode(errors="replace")
        outcome, reasons = classify(
            case,
            status=status,
            stdout=text_out,
            stderr=text_err,
            error=None,
            timed_out=timed_out,
            before=before,
            after=snapshot(folder),
            folder=folder,
        )
        return Outcome(
            case, outcome, tuple(reasons), status, seconds, text_err[-2000:], "console script"
        )
    finally:
        remove_folder(folder)


def run_cases(
    cases: Sequence[Case],
    *,
    jobs: int = 2,
    timeout: float = TIMEOUT,
    subprocess_cases: Iterable[int] = (),
    progress: Callable[[Outcome], None] | None = None,
) -> list[Outcome]:
    """Run the cases, ``jobs`` at a time; those listed by index go through the console script.

    Parameters
    ----------
    cases : sequence of Case
        The cases.
    jobs : int
        Worker processes.
    timeout : float
        Time limit of a case [s].
    subprocess_cases : iterable of int
        Indices (into ``cases``) run through ``python -m tireshell.cli``.
    progress : callable, optional
        Called with each outcome as it arrives.

    Returns
    -------
    list of Outcome
        In the order of ``cases``.
    """
    base = Path(tempfile.mkdtemp(prefix="tireshell-fuzz-"))
    through_script = set(subprocess_cases)
    local = threading.local()
    runners: list[InProcessRunner] = []
    lock = threading.Lock()

    def one(i: int) -> Outcome:
        if i in through_script:
            outcome = run_subprocess(cases[i], base, timeout)
        else:
            if not hasattr(local, "runner"):
                local.runner = InProcessRunner(base, timeout)
                with lock:
                    runners.append(local.runner)
            outcome = local.runner.run(cases[i])
        if progress is not None:
            with lock:
                progress(outcome)
        return outcome

    try:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            return list(pool.map(one, range(len(cases))))
    finally:
        for runner in runners:
            runner.close()
        remove_folder(base)


def summarize(outcomes: Sequence[Outcome], examples: int = 3, slowest: int = 0) -> str:
    """Counts per class, the slowest cases and the kinds of each bad class with an example each.

    Parameters
    ----------
    outcomes : sequence of Outcome
        The runs.
    examples : int
        Kinds of failure shown per bad class (the commonest first), one example each.
    slowest : int
        Slowest cases listed.

    Returns
    -------
    str
        The summary, one item a line.
    """
    counts = Counter(o.outcome for o in outcomes)
    lines = [f"{len(outcomes)} cases:"]
    lines += [f"  {name:<22} {counts.get(name, 0):6d}" for name in CLASSES]
    if slowest:
        lines.append(f"slowest {slowest}:")
        for o in sorted(outcomes, key=lambda o: -o.seconds)[:slowest]:
            lines.append(f"  {o.seconds:7.2f} s  {o.outcome:<14} {o.case.shell()[:200]}")
    for name in BAD_CLASSES:
        kinds: dict[str, list[Outcome]] = {}
        for o in outcomes:
            if o.outcome == name:
                kinds.setdefault(_kind(o), []).append(o)
        if kinds:
            lines.append(f"{name} ({counts[name]}), by kind:")
            ranked = sorted(kinds.items(), key=lambda kv: -len(kv[1]))
            for kind, found in ranked[:examples]:
                lines.append(f"  {len(found)} x {kind}")
                lines.append(found[0].describe())
            if len(ranked) > examples:
                lines.append(f"  ... and {len(ranked) - examples} more kinds")
    return "\n".join(lines)


def _kind(outcome: Outcome) -> str:
    """A failure's kind: its first reason and the error message, values blanked."""
    reason = (outcome.reasons or ("",))[0]
    message = outcome.stderr.strip().splitlines()[-1:] if outcome.stderr.strip() else [""]
    detail = message[0].split("error: ", 1)[-1] if outcome.outcome == "wrong_status" else ""
    text = f"{reason} ({detail})" if detail else reason
    text = re.sub(r"'[^']*'|\"[^\"]*\"", "'...'", text)
    text = re.sub(r"\b(new|changed|removed) \S+", r"\1 <file>", text)
    return re.sub(r"(?<![A-Za-z])[-+]?\d[\d.e+-]*", "#", text)[:120]


# ---------------------------------------------------------------------------------------------
# The Python API
# ---------------------------------------------------------------------------------------------


def api_problems(result: Any) -> list[str]:
    """What is wrong with a result of the public API: non-finite numbers, negative loads.

    Parameters
    ----------
    result : object
        A float, an array, a result object with ``to_dict()`` or a dataclass, or a tuple.

    Returns
    -------
    list of str
        The problems (empty if none).
    """
    import dataclasses

    import numpy as np

    if hasattr(result, "to_dict"):
        with contextlib.suppress(TypeError):
            return _value_problems(result.to_dict())
    if dataclasses.is_dataclass(result) and not isinstance(result, type):
        fields = {f.name: getattr(result, f.name) for f in dataclasses.fields(result)}
        return _value_problems(
            {k: np.asarray(v).tolist() for k, v in fields.items() if _is_numeric(v)}
        )
    if isinstance(result, tuple):
        return [p for item in result for p in api_problems(item)]
    if _is_numeric(result):
        return _value_problems({"value": np.asarray(result, dtype=float).tolist()})
    return []


def _is_numeric(value: Any) -> bool:
    import numpy as np

    try:
        return np.asarray(value).dtype.kind in "biuf"
    except (TypeError, ValueError):
        return False


def with_index(cases: Sequence[Case]) -> list[Case]:
    """The cases renumbered 0, 1, ... (after a selection)."""
    return [replace(c, index=i) for i, c in enumerate(cases)]
