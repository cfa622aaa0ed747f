"""Each lazy face writes its public names once, in its stub, as the modules' ``__all__`` has them.

A face is a package ``__init__.py`` that calls ``estuarywaves._lazy.attach``:
the package root (the front door) and the role subpackages.  Its stub
``__init__.pyi`` holds one ``from .module import name as name`` line a name;
the face's ``__all__`` and ``dir()`` are those names, each resolves to the
object its module defines and lists in its ``__all__``.
"""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

import estuarywaves
from estuarywaves._lazy import attach

SOURCE = Path(estuarywaves.__file__).parent

#: Every stub of the package, by the dotted name of its package.
FACES = {
    ".".join(stub.parent.relative_to(SOURCE.parent).parts): stub
    for stub in sorted(SOURCE.rglob("__init__.pyi"))
}


def face_mistakes(package: str, stub: Path) -> list[str]:
    """What is wrong with the face of ``package`` whose stub is ``stub``; empty when nothing."""
    mistakes: list[str] = []
    written: dict[str, str | None] = {}
    for node in ast.parse(stub.read_text()).body:
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant):
            continue  # the stub's docstring
        where = f"{stub.name}:{node.lineno}"
        if not (isinstance(node, ast.ImportFrom) and node.level == 1):
            mistakes.append(f"{where}: not a 'from .module import name as name' line")
            continue
        for alias in node.names:
            if alias.asname != alias.name:
                mistakes.append(f"{where}: {alias.name} is not offered under its own name")
            if alias.name in written:
                mistakes.append(f"{where}: {alias.name} is written twice")
            written[alias.name] = node.module
            if node.module is None:
                continue  # a subpackage, offered as itself
            module = f"{package}.{node.module}"
            if alias.name not in getattr(importlib.import_module(module), "__all__", ()):
                mistakes.append(f"{where}: {alias.name} is not in {module}.__all__")
    load, listing, public = attach(package, str(stub))
    if public != sorted(written) or listing() != public:
        mistakes.append(f"{package}: __all__ and dir() are not the stub's names")
    for name, module in written.items():
        target = f"{package}.{module if module is not None else name}"
        try:
            value = load(name)
        except (AttributeError, ImportError) as err:
            mistakes.append(f"{package}.{name} does not resolve: {err}")
            continue
        defined = importlib.import_module(target)
        if value is not (defined if module is None else getattr(defined, name, None)):
            mistakes.append(f"{package}.{name} is not the object {target} defines")
    return mistakes


def test_every_lazy_face_has_a_stub_and_every_stub_a_face() -> None:
    lazy = {init for init in SOURCE.rglob("__init__.py")
            if "attach(__name__, __file__)" in init.read_text()}
    assert {init.with_suffix(".pyi") for init in lazy} == set(FACES.values())
    assert {"estuarywaves", "estuarywaves.campaign", "estuarywaves.theory"} <= set(FACES)


@pytest.mark.parametrize("package", sorted(FACES))
def test_face_names_are_its_modules_names(package: str) -> None:
    assert face_mistakes(package, FACES[package]) == []
    face = importlib.import_module(package)
    assert face.__all__ == sorted(face.__all__) and dir(face) == face.__all__
    for name in face.__all__:
        assert getattr(face, name) is not None


@pytest.mark.parametrize(("line", "planted", "found"), [
    ("from .summary import summarise as summarise",
     "from .summary import summarize as summarize", "summarize is not in"),
    ("from .summary import summarise as summarise",
     "from .summary import summarise as summary_table", "not offered under its own name"),
    ("from .report import write_campaign as write_campaign",
     "from .report import write_campaign as write_campaign\n"
     "from .pipeline import write_campaign as write_campaign", "written twice"),
    ("from .config import load_config as load_config",
     "from .config import load_config as load_config\nimport os", "not a 'from .module"),
])
def test_a_planted_stub_mistake_is_found(tmp_path: Path, line: str, planted: str,
                                          found: str) -> None:
    stub = FACES["estuarywaves.campaign"]
    text = stub.read_text()
    assert line in text
    (tmp_path / "__init__.pyi").write_text(text.replace(line, planted))
    mistakes = face_mistakes("estuarywaves.campaign", tmp_path / "__init__.pyi")
    assert any(found in m for m in mistakes), mistakes


def test_a_name_missing_from_its_modules_all_is_found(monkeypatch: pytest.MonkeyPatch) -> None:
    from estuarywaves.campaign import summary

    monkeypatch.setattr(summary, "__all__", [n for n in summary.__all__ if n != "summarise"])
    mistakes = face_mistakes("estuarywaves.campaign", FACES["estuarywaves.campaign"])
    assert mistakes == ["__init__.pyi:" + str(_line_of(FACES["estuarywaves.campaign"],
                                                       "summarise as summarise"))
                        + ": summarise is not in estuarywaves.campaign.summary.__all__"]


def _line_of(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)


def test_an_unknown_name_is_an_attribute_error() -> None:
    from estuarywaves import campaign

    with pytest.raises(AttributeError, match="module 'estuarywaves.campaign' has no attribute"):
        campaign.nonexistent  # noqa: B018
    assert "attach" not in dir(campaign) and "TYPE_CHECKING" not in dir(estuarywaves)


def test_the_command_line_starts_without_the_heavy_roles() -> None:
    """Building the parser imports the command line, not physics, seas, io or the campaign."""
    code = ("import sys, estuarywaves.cli.app as app; app.build_parser()\n"
            "print(sorted(m for m in sys.modules if m.startswith('estuarywaves.')))\n"
            "print([m for m in ('scipy', 'xarray', 'numba') if m in sys.modules])")
    loaded, heavy = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                   check=True).stdout.splitlines()
    for role in ("physics", "seas", "theory", "io", "fielddata", "plotting"):
        assert f"'estuarywaves.{role}" not in loaded, role
    assert "estuarywaves.campaign.pipeline" not in loaded
    assert heavy == "[]"
