"""The package's layering: no import circle, and no import from a lower role to a higher one.

The roles, lowest first (docs/architecture.md)::

    runtime < physics < seas, theory < records < io, fielddata, plotting < campaign < cli

A module may import its own role and the roles below it, never one above it nor
a sibling at its own level.  The graph is read from the source (every
``import`` and ``from … import`` statement, at module level or inside a
function), so that a function-local import cannot hide an arrow.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "estuarywaves"

#: Role → level; roles at one level are siblings and do not import each other.
ROLES = {"runtime": 0, "physics": 1, "seas": 2, "theory": 2, "records": 3, "io": 4,
         "fielddata": 4, "plotting": 4, "campaign": 5, "cli": 6}

#: Roles that a role never imports although they lie below it: io reads and writes, and
#: reaches the measured records' QC and conversions through ``records``, never ``seas``.
FORBIDDEN = {"io": ("seas",)}


def _module_name(path: Path) -> str:
    parts = ["estuarywaves", *path.relative_to(SRC).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in SRC.rglob("*.py")}


def _target(name: str) -> str | None:
    """The package module an imported dotted name lives in (the longest module prefix)."""
    parts = name.split(".")
    for n in range(len(parts), 0, -1):
        candidate = ".".join(parts[:n])
        if candidate in MODULES:
            return candidate
    return None


def _imports(module: str) -> set[str]:
    path = MODULES[module]
    is_package = path.name == "__init__.py"
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.split(".")
                base = base if is_package else base[:-1]
                base = base[: len(base) - node.level + 1]
                stem = ".".join(base + ([node.module] if node.module else []))
            else:
                stem = node.module or ""
            names = [f"{stem}.{a.name}" for a in node.names]
        else:
            continue
        for name in names:
            target = _target(name)
            if target is not None and target != module:
                out.add(target)
    return out


def _in_type_checking_only(module: str) -> set[str]:
    """Targets imported only under ``if TYPE_CHECKING:`` (no arrow at run time)."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8"))
    guarded = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            for sub in ast.walk(node):
                if isinstance(sub, ast.ImportFrom) and sub.module:
                    for a in sub.names:
                        t = _target(f"{sub.module}.{a.name}")
                        if t:
                            guarded.add(t)
    return guarded


GRAPH = {m: _imports(m) - _in_type_checking_only(m) for m in MODULES}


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


def test_no_import_circle() -> None:
    """Depth-first search of the module graph; a back edge is a circle."""
    state: dict[str, int] = {}
    circles = []

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for t in sorted(GRAPH[m]):
            # a package's own __init__ re-exporting its modules is not an arrow back up
            if m.startswith(t + "."):
                continue
            if state.get(t) == 1:
                circles.append(path[path.index(t):] + [t] if t in path else [m, t])
            elif t not in state:
                visit(t, [*path, t])
        state[m] = 2

    for m in sorted(GRAPH):
        if m not in state:
            visit(m, [m])
    assert circles == []


def test_the_test_references_never_import_the_package() -> None:
    refs = Path(__file__).resolve().parent / "references"
    for path in refs.glob("*.py"):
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
