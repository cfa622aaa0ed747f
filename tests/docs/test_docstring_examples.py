"""Every front-door name and every public reader carries an ``Examples`` section that runs.

An example counts when the docstring has a numpydoc ``Examples`` section with at
least one ``>>>`` line whose output is checked.  ``make test`` runs them all
(``--doctest-modules`` over the package, with ``sample_data`` from the root
``conftest.py``).
"""

from __future__ import annotations

import doctest
import inspect
import tomllib
import types
from pathlib import Path

import pytest

import estuarywaves
import estuarywaves.io

ROOT = Path(__file__).resolve().parents[2]

FRONT_DOOR = [n for n in estuarywaves.__all__
              if not n.startswith("__") and not isinstance(getattr(estuarywaves, n),
                                                           types.ModuleType)]
READERS = [n for n in estuarywaves.io.__all__ if n.startswith("read_")]


def example_problems(name: str, obj: object) -> list[str]:
    """What keeps the docstring of ``obj`` from carrying an example that runs and checks."""
    doc = inspect.getdoc(obj) or ""
    lines = doc.splitlines()
    starts = [i for i, (line, under) in enumerate(zip(lines, lines[1:], strict=False))
              if line.strip() == "Examples" and set(under.strip()) == {"-"}]
    if not starts:
        return [f"{name}: no Examples section"]
    section = "\n".join(lines[starts[0] + 2:])
    examples = doctest.DocTestParser().get_examples(section)
    if not examples:
        return [f"{name}: its Examples section has no >>> line"]
    if not any(e.want.strip() for e in examples):
        return [f"{name}: no example of its Examples section checks an output"]
    return []


def test_the_lists_are_complete():
    assert len(FRONT_DOOR) >= 28 and "wavenumber" in FRONT_DOOR and "ReadError" in FRONT_DOOR
    assert {"read_spectra", "read_adcp", "read_elevation", "read_cdip", "read_cmar"} <= set(READERS)


@pytest.mark.parametrize("name", FRONT_DOOR)
def test_every_front_door_name_has_an_example(name):
    assert example_problems(name, getattr(estuarywaves, name)) == []


@pytest.mark.parametrize("name", READERS)
def test_every_public_reader_has_an_example(name):
    assert example_problems(name, getattr(estuarywaves.io, name)) == []


def _planted(doc: str) -> types.FunctionType:
    def planted() -> None:
        pass

    planted.__doc__ = doc
    return planted


@pytest.mark.parametrize(("doc", "reported"), [
    ("Planted.\n\nReturns\n-------\nNone\n", "no Examples section"),
    ("Planted.\n\nExamples\n--------\nNothing to run.\n", "has no >>> line"),
    ("Planted.\n\nExamples\n--------\n>>> x = 1\n", "checks an output"),
])
def test_a_planted_missing_example_is_reported(doc, reported):
    problems = example_problems("planted", _planted(doc))
    assert len(problems) == 1 and reported in problems[0]


def test_a_planted_example_passes():
    assert example_problems("planted", _planted("P.\n\nExamples\n--------\n>>> 1 + 1\n2\n")) == []


def test_make_test_runs_the_docstring_examples():
    options = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    assert "--doctest-modules" in options["addopts"]
    assert "src/estuarywaves" in options["testpaths"]
    assert "sample_data" in (ROOT / "conftest.py").read_text()
