"""Fuzzing: hostile command lines and hostile Python calls end right or in a clear error.

The command line: a few hundred seeded cases (``tests/fuzzing.py``) through ``main(argv)`` in
worker processes, and some through the console script; every one must end ``ok`` (exit 0, a sane
output) or ``clean_error`` (exit 2, one line naming the option or file), never in a traceback, a
timeout, an impossible output, a file left behind, a wrong exit status or a message that names
nothing.  The Python API: hypothesis calls each public function with None, wrong types, NaN,
infinities, negative and empty values and arrays of mismatched shapes; the only exceptions
allowed are :class:`~tireshell.ParameterError` and the solver's
:class:`~tireshell.ContactSolverError`, and a result must be finite with non-negative loads.

A failure prints a summary per outcome class with a few example command lines (or calls).
``benchmarks/fuzz_cli.py`` runs thousands of command-line cases.  Select these with ``-m fuzz``.
"""

from __future__ import annotations

import os
import signal
from collections import Counter, defaultdict
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import pytest
from fuzzing import BAD_CLASSES, Outcome, api_problems, generate, run_cases, summarize, with_index
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tireshell
from tireshell import ContactSolverError, ParameterError

pytestmark = pytest.mark.fuzz

IN_PROCESS = int(os.environ.get("TIRESHELL_FUZZ_CASES", "300"))
THROUGH_SCRIPT = 30
SEED = 7  # of the in-process cases; the console-script cases use SEED + 1


@pytest.fixture(scope="module")
def outcomes() -> list[Outcome]:
    """All command-line cases, run two at a time."""
    cases = with_index(generate(SEED, IN_PROCESS) + generate(SEED + 1, THROUGH_SCRIPT))
    return run_cases(cases, jobs=2, subprocess_cases=range(IN_PROCESS, len(cases)))


def _assert_all_good(found: list[Outcome]) -> None:
    if any(o.outcome in BAD_CLASSES for o in found):
        pytest.fail("\n" + summarize(found, examples=4), pytrace=False)


def test_cli_in_process(outcomes: list[Outcome]) -> None:
    _assert_all_good([o for o in outcomes if o.runner == "in-process"])


def test_cli_console_script(outcomes: list[Outcome]) -> None:
    _assert_all_good([o for o in outcomes if o.runner == "console script"])


# ---------------------------------------------------------------------------------------------
# The Python API
# ---------------------------------------------------------------------------------------------

A = 0.3665  # [m] the report's tire
#: A good value of each parameter of the public API, by name.
GOOD: dict[str, Any] = {
    "radius": A,
    "width": 0.15,
    "thickness": 0.008,
    "modulus": 2e8,
    "foundation_modulus": 2e5,
    "density": 1100.0,
    "damping": 0.0,
    "K_given": None,
    "K": 336.0,
    "theta0": 0.3,
    "theta": 0.1,
    "derivative": 1,
    "deflection": 0.0254,
    "patch_length": 0.2,
    "deflection_ratio": 0.07,
    "deflection_ratio_diameter": 0.035,
    "pressure": 1.65e5,
    "deflections": [0.019, 0.0254, 0.032, 0.038],
    "patch_lengths": [0.165, 0.203, 0.234, 0.262],
    "loads": [2400.0, 3300.0, 4300.0, 5300.0],
    "surface": None,
    "method": "exact",
    "nodes": 1024,
    "height": 0.005,
    "position": 0.0,
    "shape": "rect",
    "x": [-0.4, 0.0, 0.4],
    "elevation": [0.0, 0.003, 0.0],
}
#: Records and errors: built by the library, not called by users with raw input.
NOT_CALLED = {
    "ContactProblem",
    "ContactSolution",
    "ContactSolverError",
    "ExactKFit",
    "KFit",
    "LineLoad",
    "LoadDeflectionCurve",
    "LoadScaleFit",
    "ParameterError",
    "PatchEnd",
    "Surface",
    "read_profile",  # files: the command-line fuzz covers them
}
API = sorted(
    n for n in tireshell.__all__ if callable(getattr(tireshell, n)) and n not in NOT_CALLED
)

HOSTILE_SCALARS = st.sampled_from(
    [
        None,
        "abc",
        "1in",
        float("nan"),
        float("inf"),
        -float("inf"),
        -1.0,
        0.0,
        -0.0,
        1e-300,
        1e300,
        True,
        1 + 1j,
        [],
        {},
        object(),
        np.array([]),
        np.array([[1.0, 2.0], [3.0, 4.0]]),
        np.array([1.0, 2.0, 3.0]),
        np.array([0.1, np.nan]),
        np.array(["a", "b"]),
    ]
)
HOSTILE_SPECIAL = {
    "surface": st.sampled_from(
        [None, "flat", 1.0, object(), tireshell.Drum(1.0), tireshell.FlatRoad()]
    ),
    "method": st.sampled_from(["exact", "report", "discrete", "bogus", "", None, 1]),
    "nodes": st.sampled_from([None, 256, 0, -1, 63, 4097, 2.5, "256", True, 10**9, np.int64(512)]),
    "shape": st.sampled_from(["rect", "round", "", "square", None, 1]),
    "derivative": st.sampled_from([0, 1, 2, 3, 4, -1, 1.5, None, "1"]),
}


def _hostile(name: str) -> st.SearchStrategy[Any]:
    floats = st.floats(allow_nan=True, allow_infinity=True, width=64)
    arrays = st.lists(floats, min_size=0, max_size=5)
    good = st.just(GOOD.get(name, 1.0))
    special = HOSTILE_SPECIAL.get(name, HOSTILE_SCALARS)
    return st.one_of(good, good, special, HOSTILE_SCALARS, floats, arrays)


def _parameters(function: Any) -> list[str]:
    import inspect

    return [
        p.name
        for p in inspect.signature(function).parameters.values()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]


def _short(value: Any) -> str:
    text = repr(value) if not isinstance(value, np.ndarray) else f"array({value.tolist()!r})"
    return text if len(text) <= 60 else text[:57] + "..."


class _CallTimeout(BaseException):
    pass


@contextmanager
def _time_limit(seconds: float) -> Iterator[None]:
    def on_alarm(signum: int, frame: Any) -> None:
        raise _CallTimeout()

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _call(function: Any, kwargs: dict[str, Any]) -> str | None:
    """What went wrong with one call (None when it ended right or in an allowed error)."""
    try:
        with _time_limit(20.0), np.errstate(all="ignore"):
            result = function(**kwargs)
    except (ParameterError, ContactSolverError):
        return None
    except _CallTimeout:
        return "timeout (> 20 s)"
    except Exception as exc:
        return f"{type(exc).__name__}: {str(exc).splitlines()[0][:120] if str(exc) else ''}"
    problems = api_problems(result)
    return problems[0] if problems else None


def _explicit_calls(names: list[str]) -> Iterator[dict[str, Any]]:
    """Calls always made: each parameter None, NaN, text or empty in turn (the others good), a
    list one element short of the others, and two scalars given arrays of different shapes."""
    good = {n: GOOD.get(n, 1.0) for n in names}
    for name in names:
        for bad in (None, float("nan"), "abc", np.array([])):
            yield {**good, name: bad}
        if isinstance(good[name], list):
            yield {**good, name: good[name][:-1]}
    scalars = [n for n in names if isinstance(good[n], float)]
    if len(scalars) >= 2:
        first, second = scalars[:2]
        yield {**good, first: np.full(2, good[first]), second: np.full(3, good[second])}


@pytest.mark.parametrize("name", API)
def test_api_hostile_arguments(name: str) -> None:
    function = getattr(tireshell, name)
    names = _parameters(function)
    failures: dict[str, list[str]] = defaultdict(list)
    calls = Counter[str]()

    @settings(
        max_examples=150,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=list(HealthCheck),
    )
    @given(st.fixed_dictionaries({n: _hostile(n) for n in names}))
    def call(kwargs: dict[str, Any]) -> None:
        calls["all"] += 1
        problem = _call(function, kwargs)
        if problem is not None:
            key = problem.split(":")[0] if ":" in problem else problem.split(" =")[0]
            args = ", ".join(f"{k}={_short(v)}" for k, v in kwargs.items())
            failures[key].append(f"{name}({args}) -> {problem}")

    call()
    for kwargs in _explicit_calls(names):
        call.hypothesis.inner_test(kwargs)
    lines = [f"{sum(map(len, failures.values()))} of {calls['all']} calls of {name} failed:"]
    for key, examples in sorted(failures.items(), key=lambda kv: -len(kv[1])):
        lines.append(f"  {key} ({len(examples)}), e.g.:")
        lines += [f"    {e}" for e in examples[:3]]
    if failures:
        pytest.fail("\n".join(lines), pytrace=False)
