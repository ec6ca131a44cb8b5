"""Every ``Examples`` section of a docstring in the library runs and prints what it shows.

The docstrings are the API reference's examples (mkdocstrings renders them); a renamed
parameter or a changed result would otherwise leave them wrong without a failing test.
"""

from __future__ import annotations

import doctest
import importlib
import warnings
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "motionstack"
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules() -> list[str]:
    names = []
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in {"__init__", "__main__"}:
            parts.pop()
        if ">>>" in path.read_text(encoding="utf-8"):
            names.append(".".join(parts))
    return names


MODULES = _modules()


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    failures = []
    for test in finder.find(module, name):
        if test.lineno is None or not test.examples:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # e.g. a model's assumed limits: the examples show values
            result = runner.run(test, out=failures.append)
        assert result.failed == 0, "".join(failures)


def test_the_examples_are_found():
    assert len(MODULES) > 40
