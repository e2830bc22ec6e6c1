"""The README's Python examples run as written (examples that are also tests)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_readme_has_examples() -> None:
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_example_runs(index: int) -> None:
    exec(compile(BLOCKS[index], f"README.md python block {index + 1}", "exec"), {})


# ---------------------------------------------------------------------- the console examples

ROOT = README.parent
CONSOLE = re.findall(r"```console\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def _console_examples() -> list[tuple[str, list[str]]]:
    """Each ``$ `` line of the console blocks with the output shown under it (may be none)."""
    examples: list[tuple[str, list[str]]] = []
    for block in CONSOLE:
        for line in block.splitlines():
            if line.startswith("$ "):
                examples.append((line[2:], []))
            elif examples and line.strip():
                examples[-1][1].append(line)
    return examples


EXAMPLES = _console_examples()


def test_readme_has_console_examples() -> None:
    assert len(EXAMPLES) >= 10
    assert all(command.startswith("tireshell ") for command, _ in EXAMPLES)


@pytest.mark.parametrize(("command", "shown"), EXAMPLES, ids=[c for c, _ in EXAMPLES])
def test_readme_console_example_runs_as_pasted(tmp_path, command: str, shown: list[str]) -> None:
    # pasted into a shell in a copy of the repository's examples, with the installed script
    shutil.copytree(ROOT / "examples", tmp_path / "examples")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    done = subprocess.run(
        ["bash", "-c", command], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    if shown:  # the output printed in the README is the output
        assert done.stdout.rstrip("\n").splitlines() == shown
