"""The doctest examples of every module, and the numpydoc sections of every public function.

Collected from the installed ``tireshell`` (not from ``src/``), so the examples are checked
against what ``pip install`` put in place.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import tireshell

MODULES = sorted(m.name for m in pkgutil.walk_packages(tireshell.__path__, "tireshell."))
NEEDS_MATPLOTLIB = {m for m in MODULES if m.startswith("tireshell.plots.")}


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


def _public_functions() -> list[tuple[str, object]]:
    found = []
    for name in MODULES:
        module = importlib.import_module(name)
        assert hasattr(module, "__all__"), f"{name} has no __all__"
        for attr in module.__all__:
            obj = getattr(module, attr)
            if inspect.isfunction(obj) and obj.__module__ == name:
                found.append((f"{name}.{attr}", obj))
    return found


def test_every_public_function_documents_parameters_and_returns() -> None:
    """numpydoc Parameters (when it takes any) and Returns (when it returns) sections."""
    missing = []
    for qualified, func in _public_functions():
        doc = inspect.getdoc(func) or ""
        signature = inspect.signature(func)  # type: ignore[arg-type]
        if signature.parameters and "Parameters\n---" not in doc:
            missing.append(f"{qualified}: Parameters")
        returns = "Returns\n---" in doc or "Yields\n---" in doc
        if signature.return_annotation not in ("None", None) and not returns:
            missing.append(f"{qualified}: Returns")
    assert missing == []


#: Methods that override ``argparse.ArgumentParser`` methods keep argparse's documentation.
ARGPARSE_OVERRIDES = {
    f"tireshell.cli.options.Parser.{m}"
    for m in ("add_argument", "add_mutually_exclusive_group", "error")
}


def _public_methods() -> list[tuple[str, object]]:
    """Public functions, classmethods and staticmethods (not properties) of every class in a
    module's ``__all__`` and defined there, inherited ones included; methods inherited from
    outside tireshell (argparse, builtins) are theirs to document."""
    found = []
    for name in MODULES:
        module = importlib.import_module(name)
        for attr in module.__all__:
            cls = getattr(module, attr)
            qualified_class = f"{name}.{attr}"
            if not inspect.isclass(cls) or cls.__module__ != name:
                continue
            for member in dir(cls):
                if member.startswith("_"):
                    continue
                raw = inspect.getattr_static(cls, member)
                if isinstance(raw, classmethod | staticmethod):
                    function = raw.__func__
                elif inspect.isfunction(raw):
                    function = raw
                else:
                    continue  # properties, data, descriptors of builtin bases
                if not function.__module__.startswith("tireshell."):
                    continue
                qualified = f"{qualified_class}.{member}"
                if qualified not in ARGPARSE_OVERRIDES:
                    found.append((qualified, getattr(cls, member)))
    return found


def test_every_public_method_documents_parameters_and_returns() -> None:
    """As for the functions; ``inspect.getdoc``, so an override may inherit its docstring."""
    methods = _public_methods()
    assert len(methods) > 50  # the walk finds the methods
    missing = []
    for qualified, method in methods:
        doc = inspect.getdoc(method) or ""
        signature = inspect.signature(method)  # type: ignore[arg-type]
        arguments = [p for p in signature.parameters if p not in ("self", "cls")]
        if arguments and "Parameters\n---" not in doc:
            missing.append(f"{qualified}: Parameters")
        returns = "Returns\n---" in doc or "Yields\n---" in doc
        if signature.return_annotation not in ("None", None) and not returns:
            missing.append(f"{qualified}: Returns")
    assert missing == []


def test_everything_listed_in_all_exists() -> None:
    for name in MODULES:
        module = importlib.import_module(name)
        absent = [a for a in getattr(module, "__all__", []) if not hasattr(module, a)]
        assert absent == [], f"{name}.__all__ lists {absent}"
