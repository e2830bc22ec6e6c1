"""Run the doctest examples of every module of the installed package.

Collected from the installed ``tireshell`` (not from ``src/``), so the examples are checked
against what ``pip install`` put in place.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import tireshell

MODULES = sorted(m.name for m in pkgutil.walk_packages(tireshell.__path__, "tireshell."))
NEEDS_MATPLOTLIB = {"tireshell.figures", "tireshell.contact_plots"}


@pytest.mark.parametrize("name", MODULES)
def test_module_examples(name: str) -> None:
    if name in NEEDS_MATPLOTLIB:
        pytest.importorskip("matplotlib")
    module = importlib.import_module(name)
    flags = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS
    result = doctest.testmod(module, optionflags=flags, raise_on_error=False, verbose=False)
    assert result.failed == 0, f"{result.failed} doctest example(s) failed in {name}"


def test_every_public_function_has_an_example() -> None:
    missing = [
        n
        for n in tireshell.__all__
        if callable(getattr(tireshell, n))
        and not isinstance(getattr(tireshell, n), type)
        and ">>>" not in (getattr(tireshell, n).__doc__ or "")
    ]
    assert missing == []
