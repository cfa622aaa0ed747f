"""The package's layering: no import circle, and no import from a lower role to a higher one.

The roles, lowest first (docs/architecture.md)::

    runtime < physics < seas, theory < records < io, fielddata, plotting < campaign < cli

A module may import its own role and the roles below it, never one above it nor
a sibling at its own level.  The graph is read from the source (every
``import`` and ``from … import`` statement, at module level or inside a
function), so that a function-local import cannot hide an arrow.  Only the
statements inside an ``if TYPE_CHECKING:`` block are left out, one by one.  A
name imported from a package (``from estuarywaves.cli import main``) is an
arrow to the module that defines it, as the package's ``__init__.py`` or its
stub ``__init__.pyi`` names it, so that a circle between two modules of one
subpackage cannot hide behind the subpackage's front door.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "estuarywaves"

#: Role → level; roles at one level are siblings and do not import each other.
ROLES = {"runtime": 0, "physics": 1, "seas": 2, "theory": 2, "records": 3, "io": 4,
         "fielddata": 4, "plotting": 4, "campaign": 5, "cli": 6}

#: Roles that a role never imports although they lie below it: io reads and writes, and
#: reaches the measured records' QC and conversions through ``records``, never ``seas``.
FORBIDDEN = {"io": ("seas",)}


def _module_name(path: Path, src: Path = SRC) -> str:
    parts = [src.name, *path.relative_to(src).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules_of(src: Path) -> dict[str, Path]:
    """Dotted name → file of every module of the package whose source folder is ``src``."""
    return {_module_name(p, src): p for p in src.rglob("*.py")}


MODULES = modules_of(SRC)


def _is_type_checking(test: ast.expr) -> bool:
    """``if TYPE_CHECKING:`` or ``if typing.TYPE_CHECKING:``."""
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _run_time_imports(node: ast.AST) -> Iterator[ast.Import | ast.ImportFrom]:
    """Every import statement under ``node`` that runs: at module level or in a function,
    but not in the body of an ``if TYPE_CHECKING:`` block (its ``else:`` branch runs).

    Only the guarded statements themselves are left out: a module that names a type of
    another under ``TYPE_CHECKING`` and imports a function of it in a function body still
    has the arrow.
    """
    for child in ast.iter_child_nodes(node):
        if isinstance(child, ast.If) and _is_type_checking(child.test):
            body: list[ast.stmt] = child.orelse
        else:
            body = [child]
        for statement in body:
            if isinstance(statement, ast.Import | ast.ImportFrom):
                yield statement
            yield from _run_time_imports(statement)


def _imported_names(module: str, path: Path, node: ast.Import | ast.ImportFrom) -> list[str]:
    """The dotted names an import statement of ``module`` (at ``path``) binds, made absolute."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:
        base = module.split(".")
        base = base if path.name in ("__init__.py", "__init__.pyi") else base[:-1]
        base = base[: len(base) - node.level + 1]
        stem = ".".join(base + ([node.module] if node.module else []))
    else:
        stem = node.module or ""
    return [f"{stem}.{a.name}" for a in node.names]


def _exports(modules: dict[str, Path]) -> dict[str, dict[str, str]]:
    """Package → {public name → the dotted name it is imported from}, read from the package's
    ``__init__.py`` and its stub ``__init__.pyi`` (the names :func:`estuarywaves._lazy.attach`
    imports on first use), so that ``from estuarywaves.cli import main`` is an arrow to
    ``estuarywaves.cli.app``, where ``main`` is defined, and not to the package."""
    out: dict[str, dict[str, str]] = {}
    for module, path in modules.items():
        if path.name != "__init__.py":
            continue
        names = out.setdefault(module, {})
        for source in (path, path.with_suffix(".pyi")):
            if not source.is_file():
                continue
            tree = ast.parse(source.read_text(encoding="utf-8"))
            for node in _run_time_imports(tree):
                if isinstance(node, ast.ImportFrom):
                    for alias, name in zip(node.names, _imported_names(module, source, node),
                                           strict=True):
                        names[alias.asname or alias.name] = name
    return out


def _resolve(name: str, modules: dict[str, Path], exports: dict[str, dict[str, str]],
             seen: frozenset[str] = frozenset()) -> str | None:
    """The package module an imported dotted name lives in: the longest module prefix, or,
    for a name a package re-exports, the module it comes from."""
    parts = name.split(".")
    for n in range(len(parts), 0, -1):
        candidate = ".".join(parts[:n])
        if candidate in modules:
            via = exports.get(candidate, {}).get(parts[n]) if n < len(parts) else None
            if via is not None and via not in seen:
                return _resolve(via, modules, exports, seen | {name}) or candidate
            return candidate
    return None


def import_graph(src: Path) -> dict[str, set[str]]:
    """Module → the modules of the same package it imports at run time, from the source."""
    modules = modules_of(src)
    exports = _exports(modules)
    graph = {}
    for module, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        targets = set()
        for node in _run_time_imports(tree):
            for name in _imported_names(module, path, node):
                target = _resolve(name, modules, exports)
                if target is not None and target != module:
                    targets.add(target)
        graph[module] = targets
    return graph


GRAPH = import_graph(SRC)


def _role(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ROLES else None


#: The package's own modules outside every role: the front door, its aliases and helpers.
ROOT_MODULES = ("estuarywaves", "estuarywaves._moved", "estuarywaves._version",
                "estuarywaves._lazy", "estuarywaves.__main__")


def test_every_module_has_a_role() -> None:
    """Every module sits in a role's subpackage, but the package's front door and its aliases."""
    homeless = [m for m in MODULES if _role(m) is None
                and m not in ROOT_MODULES]
    assert homeless == []


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_import_runs_up_or_sideways(module: str) -> None:
    role = _role(module)
    if role is None:
        return
    bad = []
    for target in sorted(GRAPH[module]):
        other = _role(target)
        if other is None or other == role:
            continue
        if ROLES[other] >= ROLES[role]:
            bad.append(f"{module} ({role}) imports {target} ({other})")
    assert bad == []


@pytest.mark.parametrize("role", sorted(FORBIDDEN))
def test_no_import_skips_to_a_forbidden_role(role: str) -> None:
    """``io`` imports no module of ``seas`` (it goes through ``records``)."""
    bad = [f"{module} ({role}) imports {target}"
           for module in sorted(GRAPH) if _role(module) == role
           for target in sorted(GRAPH[module]) if _role(target) in FORBIDDEN[role]]
    assert bad == [], f"{role} must not import {', '.join(FORBIDDEN[role])}: {bad}"


def find_circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The circles of a module graph: depth-first search, a back edge closes a circle."""
    state: dict[str, int] = {}
    circles = []

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for t in sorted(graph[m]):
            # a package's own __init__ re-exporting its modules is not an arrow back up
            if m.startswith(t + "."):
                continue
            if state.get(t) == 1:
                circles.append(path[path.index(t):] + [t] if t in path else [m, t])
            elif t not in state:
                visit(t, [*path, t])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    return circles


def test_no_import_circle() -> None:
    """Depth-first search of the module graph; a back edge is a circle."""
    assert find_circles(GRAPH) == []


def test_the_test_references_never_import_the_package() -> None:
    """The independent references in ``tests/references`` import nothing of the package (the
    tests of those references, ``test_*.py`` beside them, may)."""
    refs = Path(__file__).resolve().parents[1] / "references"
    for path in (p for p in refs.glob("*.py") if not p.name.startswith("test_")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                assert not (node.module or "").startswith("estuarywaves"), path.name
            elif isinstance(node, ast.Import):
                assert not any(a.name.startswith("estuarywaves") for a in node.names), path.name


def test_the_checker_sees_a_circle_and_an_upward_import(monkeypatch) -> None:
    """The checks above find what they are for: a planted circle and a planted upward import."""
    planted = dict(GRAPH)
    planted["estuarywaves.physics.dispersion"] = (
        GRAPH["estuarywaves.physics.dispersion"] | {"estuarywaves.physics.second_order.solver"})
    monkeypatch.setitem(globals(), "GRAPH", planted)
    with pytest.raises(AssertionError):
        test_no_import_circle()
    planted["estuarywaves.physics.profiles"] = {"estuarywaves.io.tables"}
    with pytest.raises(AssertionError):
        test_no_import_runs_up_or_sideways("estuarywaves.physics.profiles")


def test_the_checker_sees_io_import_seas(monkeypatch) -> None:
    """A planted import of ``seas`` by an io module fails the check, though ``seas`` is lower."""
    test_no_import_skips_to_a_forbidden_role("io")
    planted = dict(GRAPH)
    planted["estuarywaves.io.elevation_common"] = (
        GRAPH["estuarywaves.io.elevation_common"] | {"estuarywaves.seas.record_statistics"})
    monkeypatch.setitem(globals(), "GRAPH", planted)
    test_no_import_runs_up_or_sideways("estuarywaves.io.elevation_common")
    with pytest.raises(AssertionError, match="io must not import seas"):
        test_no_import_skips_to_a_forbidden_role("io")


def test_no_public_name_hides_a_module() -> None:
    """A subpackage's ``__init__`` exports no name that is also one of its modules (else
    ``from estuarywaves.physics import veering`` would give a function, not the module)."""
    import importlib

    clashes = []
    for module, path in MODULES.items():
        if path.name != "__init__.py" or module == "estuarywaves":
            continue
        package = importlib.import_module(module)
        children = {p.stem for p in path.parent.glob("*.py")} | {
            p.name for p in path.parent.iterdir() if (p / "__init__.py").is_file()}
        clashes += [f"{module}.{n}" for n in getattr(package, "__all__", []) if n in children]
    assert clashes == []


#: Two modules of one subpackage ``pkg.sub`` whose ``app`` imports ``commands`` at module level;
#: each form is a way for ``commands`` to import ``app`` back.
CIRCLES = {
    "module_level": "from pkg.sub.app import main\n",
    "relative": "from . import app\n",
    "in_a_function_and_typed": (
        "from typing import TYPE_CHECKING\n\nif TYPE_CHECKING:\n"
        "    from pkg.sub.app import Parser\n\n\n"
        "def build(parser: Parser) -> None:\n    from pkg.sub.app import main\n"),
    "through_the_lazy_front_door": "def build() -> None:\n    from pkg.sub import main\n",
}


def _plant(root: Path, commands: str) -> Path:
    """A tiny package ``pkg`` with a lazy subpackage ``sub`` (names in ``__init__.pyi``)."""
    src = root / "pkg"
    (src / "sub").mkdir(parents=True)
    (src / "__init__.py").write_text('"""A planted package."""\n')
    (src / "sub" / "__init__.py").write_text("__getattr__ = None\n")
    (src / "sub" / "__init__.pyi").write_text("from .app import main as main\n")
    (src / "sub" / "app.py").write_text(
        "from pkg.sub.commands import build\n\n\nclass Parser:\n    pass\n\n\n"
        "def main() -> None:\n    build()\n")
    (src / "sub" / "commands.py").write_text(commands)
    return src


@pytest.mark.parametrize("form", sorted(CIRCLES))
def test_the_checker_sees_a_circle_inside_a_subpackage(tmp_path: Path, form: str) -> None:
    """A circle between two modules of one subpackage is reported, whichever way the second
    imports the first back; an import under ``TYPE_CHECKING`` alone is no arrow."""
    graph = import_graph(_plant(tmp_path / "planted", CIRCLES[form]))
    assert "pkg.sub.app" in graph["pkg.sub.commands"]
    assert find_circles(graph) == [["pkg.sub.app", "pkg.sub.commands", "pkg.sub.app"]]
    typed_only = ("from typing import TYPE_CHECKING\n\nif TYPE_CHECKING:\n"
                  "    from pkg.sub.app import Parser\n")
    graph = import_graph(_plant(tmp_path / "typed_only", typed_only))
    assert graph["pkg.sub.commands"] == set()
    assert find_circles(graph) == []
