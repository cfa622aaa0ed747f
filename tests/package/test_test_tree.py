"""Tests are named after what they test.

A test of a module of the package lives at ``tests/<module path>/test_<module>.py``
for ``src/estuarywaves/<module path>/<module>.py`` (one file per module; a private
top-level module ``_x.py`` is tested by ``tests/test_x.py``).  The other folders are
named for what they hold:

* ``integration``: checks whose subject spans several modules;
* ``package``: checks of the package as a whole (layering, names, docstrings, sizes);
* ``docs``: the documentation's build and examples;
* ``examples``: the scripts of the top-level ``examples/`` folder, ``test_<script>.py``;
* ``references``: the independent references of ``tests/references/``, ``test_<reference>.py``;
* ``support``: helpers shared by tests (no tests).
"""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: Folders of ``tests`` that are not a role of the package, and what they mirror
#: (None: nothing, their files are named for what they check).
NAMED = {"integration": None, "package": None, "docs": None,
         "examples": ROOT / "examples", "references": ROOT / "tests" / "references"}


def misnamed(tests: Path, src: Path, named: dict[str, Path | None]) -> list[str]:
    """The test files under ``tests`` that mirror no module of ``src`` (and no file of a
    named folder's source), each with what it should mirror."""
    out = []
    for path in sorted(tests.rglob("test_*.py")):
        rel = path.relative_to(tests)
        stem = rel.name[len("test_"):]
        if rel.parts[0] == "support":
            out.append(f"{rel}: tests/support holds helpers, not tests")
            continue
        if rel.parts[0] in named:
            mirror = named[rel.parts[0]]
            if mirror is not None and not (mirror / Path(*rel.parts[1:-1]) / stem).exists():
                out.append(f"{rel}: no {mirror.relative_to(ROOT)}/{stem}")
            continue
        module = src / rel.parent / stem
        private = src / rel.parent / f"_{stem}"
        package = module.with_suffix("") / "__init__.py"
        if not (module.exists() or private.exists() or package.exists()):
            out.append(f"{rel}: no module {module.relative_to(src.parent)}")
    return out


def test_every_test_file_mirrors_what_it_tests() -> None:
    found = misnamed(ROOT / "tests", ROOT / "src" / "estuarywaves", NAMED)
    assert found == [], "\n".join(found)


@pytest.mark.parametrize(("planted", "expected"), [
    ("io/test_ndbc.py", "no module estuarywaves/io/ndbc.py"),
    ("campaign/test_validation_bands.py", "no module estuarywaves/campaign/validation_bands.py"),
    ("examples/test_no_such_script.py", "no examples/no_such_script.py"),
    ("support/test_helpers.py", "tests/support holds helpers"),
])
def test_the_check_fails_on_a_planted_misnamed_file(tmp_path: Path, planted: str,
                                                    expected: str) -> None:
    src = tmp_path / "src" / "estuarywaves"
    for module in ("io/cdip.py", "campaign/validation.py", "_moved.py"):
        (src / module).parent.mkdir(parents=True, exist_ok=True)
        (src / module).write_text("")
    tests = tmp_path / "tests"
    for name in ("io/test_cdip.py", "campaign/test_validation.py", "test_moved.py", planted):
        (tests / name).parent.mkdir(parents=True, exist_ok=True)
        (tests / name).write_text("")
    found = misnamed(tests, src, NAMED)
    assert len(found) == 1 and expected in found[0], found
