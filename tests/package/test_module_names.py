"""Inside the repository every module is imported by its own name.

The old dotted names of the flat layout (the keys of :data:`estuarywaves._moved.MOVED`)
import for users through the deprecation layer only.  Within ``src``, ``tests``,
``examples``, ``benchmarks`` and ``docs`` no import re-labels a module with an old
name (``random_sea`` imported under the name ``simulate``), no import goes through
an old path (``estuarywaves.simulate``), and no string of the source other than a
docstring (an attribute, a message written into a file) names an old path.  A
public constant is defined in one module and imported by the others.  Each check
is also run on a planted mistake; the planted statements are assembled from
their parts, so that a search of the repository for an old name finds none here.
"""

from __future__ import annotations

import ast
import re
import tomllib
from pathlib import Path

import pytest

from estuarywaves import _moved

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "estuarywaves"

#: The deprecation layer and its test name the old paths on purpose.
EXEMPT = {SRC / "_moved.py", ROOT / "tests" / "test_moved.py", Path(__file__).resolve()}

#: Names a module had before 0.2: the old module paths, and the former modules
#: ``campaign``, ``theory`` and ``cli`` whose contents now sit in modules of those packages.
OLD_NAMES = {old.rpartition(".")[2] for old in _moved.MOVED} | {"campaign", "theory", "cli"}

#: An old path below ``estuarywaves``: ``estuarywaves.simulate``, ``estuarywaves.io.ndbc_text``.
OLD_PATH = re.compile(
    r"\bestuarywaves\.(" + "|".join(re.escape(old) for old in sorted(_moved.MOVED, key=len,
                                                                      reverse=True)) + r")\b"
)

_FROM = re.compile(r"\bfrom\s+(estuarywaves(?:\.\w+)*)\s+import\s+(\([^)]*\)|[^\n]*)")
_IMPORT = re.compile(r"(?<![\w.])import\s+(estuarywaves(?:\.\w+)*)(?:\s+as\s+(\w+))?")


def _is_module(dotted: str) -> bool:
    """Whether ``estuarywaves.<…>`` is a module or package of the source tree."""
    rel = Path(*dotted.split(".")[1:])
    return (SRC / rel).with_suffix(".py").is_file() or (SRC / rel / "__init__.py").is_file()


def import_violations(text: str) -> list[tuple[int, str]]:
    """Imports of ``text`` that re-label a module with an old name or use an old path.

    Returns ``(line number, statement)`` pairs; ``text`` is Python source or
    Markdown (its code blocks are read the same way).
    """
    out = []
    for m in _FROM.finditer(text):
        package = m.group(1)
        line = text.count("\n", 0, m.start()) + 1
        if OLD_PATH.search(package):
            out.append((line, m.group(0)))
            continue
        names = m.group(2).strip().strip("()").split("#")[0]
        for item in (s.strip() for s in re.split(r"[,\n]", names)):
            name, _, alias = (p.strip() for p in item.partition(" as "))
            if package == "estuarywaves" and name in _moved.MOVED:
                out.append((line, m.group(0)))
            elif (name and _is_module(f"{package}.{name}") and alias and alias != name
                  and alias in OLD_NAMES):
                out.append((line, m.group(0)))
    for m in _IMPORT.finditer(text):
        dotted, alias = m.group(1), m.group(2)
        line = text.count("\n", 0, m.start()) + 1
        own = dotted.rpartition(".")[2]
        if OLD_PATH.search(dotted) or (alias and alias != own and alias in OLD_NAMES):
            out.append((line, m.group(0)))
    return out


def string_violations(source: str) -> list[tuple[int, str]]:
    """String constants of Python ``source``, docstrings apart, that name an old path."""
    tree = ast.parse(source)
    docstrings = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                docstrings.add(id(body[0].value))
    out = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Constant) and isinstance(node.value, str)
                and id(node) not in docstrings):
            m = OLD_PATH.search(node.value)
            if m:
                out.append((node.lineno, m.group(0)))
    return out


def _files() -> list[Path]:
    files = [p for d in ("src", "tests", "examples", "benchmarks")
             for p in sorted((ROOT / d).rglob("*.py"))]
    files += sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]
    return [p for p in files if p.resolve() not in EXEMPT]


def test_no_import_uses_an_old_module_name() -> None:
    found = [f"{p.relative_to(ROOT)}:{line}: {stmt.strip()}"
             for p in _files() for line, stmt in import_violations(p.read_text(encoding="utf-8"))]
    assert not found, "imports by an old module name:\n" + "\n".join(found)


def test_no_source_string_names_an_old_path() -> None:
    found = [f"{p.relative_to(ROOT)}:{line}: {name}"
             for p in sorted(SRC.rglob("*.py")) if p.resolve() not in EXEMPT
             for line, name in string_violations(p.read_text(encoding="utf-8"))]
    assert not found, "strings naming an old path:\n" + "\n".join(found)


def _as(name: str, alias: str) -> str:
    return f"{name} as {alias}"


@pytest.mark.parametrize("planted", [
    f"from estuarywaves.seas import {_as('random_sea', 'simulate')}\n",
    f"from estuarywaves.campaign import {_as('shear_effect', 'shear_comparison')}\n",
    f"from estuarywaves.campaign import (\n    inputs,\n    {_as('pipeline', 'campaign')},\n)\n",
    f"from estuarywaves.seas import {_as('random_sea', 'simulate')}, spectra\n",
    f"import {_as('estuarywaves.theory.narrow_band', 'theory')}\n",
    "from estuarywaves import simulate\n",
    "from estuarywaves.synthesis import Synthesizer\n",
    "import estuarywaves.io.ndbc_text\n",
])
def test_a_planted_old_name_is_found(planted: str) -> None:
    assert len(import_violations("x = 1\n" + planted)) == 1


@pytest.mark.parametrize("fine", [
    "from estuarywaves.seas import random_sea\n",
    "import estuarywaves.theory as theory\n",
    "import estuarywaves as ew\n",
    "from estuarywaves.plotting import campaign as campaign_plots\n",
    f"from estuarywaves.seas.random_sea import {_as('elevation', 'simulate')}\n",
    "from hypothesis import strategies as st\n",
])
def test_an_import_by_the_own_name_passes(fine: str) -> None:
    assert import_violations(fine) == []


def test_a_planted_old_path_in_a_string_is_found() -> None:
    source = ('"""Docstrings may tell the history: estuarywaves.frames."""\n'
              'COMMENT = "map it with estuarywaves.frames.intrinsic_spectrum"\n'
              'NOW = "map it with estuarywaves.fielddata.frames.intrinsic_spectrum"\n')
    assert string_violations(source) == [(2, "estuarywaves.frames")]


def test_old_names_are_removed_in_the_next_minor_release() -> None:
    """:data:`_moved.REMOVED_IN` is the minor release after the project's version."""
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    major, minor = (int(x) for x in version.split(".")[:2])
    assert _moved.REMOVED_IN == f"{major}.{minor + 1}.0"
    assert f"removed in estuarywaves {_moved.REMOVED_IN}" in _moved.deprecation_message("simulate")


def constant_definitions(source: str) -> dict[str, object]:
    """The module-level public constants of Python ``source`` with a literal value."""
    out = {}
    for node in ast.parse(source).body:
        targets = (node.targets if isinstance(node, ast.Assign)
                   else [node.target] if isinstance(node, ast.AnnAssign) and node.value else [])
        for target in targets:
            if isinstance(target, ast.Name) and re.fullmatch(r"[A-Z][A-Z0-9_]*", target.id):
                try:
                    out[target.id] = ast.literal_eval(node.value)
                except ValueError:
                    continue
    return out


def duplicated_constants(sources: dict[str, str]) -> dict[str, list[str]]:
    """Public constants defined with the same name and value in more than one module."""
    seen: dict[tuple[str, str], list[str]] = {}
    for where, source in sources.items():
        for name, value in constant_definitions(source).items():
            seen.setdefault((name, repr(value)), []).append(where)
    return {name: places for (name, _), places in seen.items() if len(places) > 1}


def test_each_constant_is_defined_once() -> None:
    sources = {str(p.relative_to(ROOT)): p.read_text(encoding="utf-8")
               for p in sorted(SRC.rglob("*.py"))}
    assert duplicated_constants(sources) == {}


def test_a_planted_duplicate_constant_is_found() -> None:
    sources = {"a.py": "ROGUE_THRESHOLD = 1.25\n", "b.py": "x = 1\nROGUE_THRESHOLD = 1.25\n",
               "c.py": "LANES = 16\n", "d.py": "LANES = 4\n"}
    assert duplicated_constants(sources) == {"ROGUE_THRESHOLD": ["a.py", "b.py"]}
