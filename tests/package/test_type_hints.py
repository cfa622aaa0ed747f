"""Every public function in ``campaign``, ``cli`` and ``physics`` is type-hinted.

A public function is one whose name has no leading underscore, defined at module
level or as a method of a public class at module level.  Each of its parameters
(other than ``self`` and ``cls``) and its return carry an annotation.  Compiled
numba kernels (decorated with ``njit``, ``jit``, ``vectorize``, ``guvectorize``
or ``cfunc``) are skipped.  The source is read with :mod:`ast`.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "estuarywaves"

#: The roles whose public functions are checked.
ROLES = ("campaign", "cli", "physics")

#: Decorators that mark a compiled numba kernel.
KERNEL_DECORATORS = frozenset({"njit", "jit", "vectorize", "guvectorize", "cfunc"})

Function = ast.FunctionDef | ast.AsyncFunctionDef


def _decorator_name(node: ast.expr) -> str:
    """The last dotted part of a decorator, ``numba.njit(cache=True)`` → ``njit``."""
    if isinstance(node, ast.Call):
        node = node.func
    if isinstance(node, ast.Attribute):
        return node.attr
    if isinstance(node, ast.Name):
        return node.id
    return ""


def _is_kernel(func: Function) -> bool:
    return any(_decorator_name(d) in KERNEL_DECORATORS for d in func.decorator_list)


def _missing(func: Function, method: bool) -> list[str]:
    """The names of a function's unannotated parameters, and ``return`` if unannotated."""
    args = func.args
    positional = [*args.posonlyargs, *args.args]
    if method and positional and positional[0].arg in ("self", "cls"):
        positional = positional[1:]
    params = [*positional, *args.kwonlyargs]
    params += [a for a in (args.vararg, args.kwarg) if a is not None]
    out = [a.arg for a in params if a.annotation is None]
    if func.returns is None:
        out.append("return")
    return out


def _public_functions(tree: ast.Module) -> list[tuple[Function, bool]]:
    """Module-level public functions and public methods of public classes."""
    out: list[tuple[Function, bool]] = []
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            if not node.name.startswith("_"):
                out.append((node, False))
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for item in node.body:
                if (isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef))
                        and not item.name.startswith("_")):
                    out.append((item, True))
    return out


def offenders(source: str, label: str) -> list[str]:
    """``label:line name: missing …`` for each public function that lacks an annotation."""
    found = []
    for func, method in _public_functions(ast.parse(source)):
        if _is_kernel(func):
            continue
        missing = _missing(func, method)
        if missing:
            found.append(f"{label}:{func.lineno} {func.name}: missing {', '.join(missing)}")
    return found


def test_public_functions_are_type_hinted() -> None:
    found = []
    for role in ROLES:
        for path in sorted((SRC / role).rglob("*.py")):
            label = path.relative_to(ROOT).as_posix()
            found += offenders(path.read_text(encoding="utf-8"), label)
    assert not found, "public functions without type hints:\n" + "\n".join(found)


PLANTED = '''
import numba


def bare(x, y=1):
    return x


def typed(x: float, *args: int, k: str = "a", **kw: object) -> float:
    return x


def _private(x):
    return x


@numba.njit(cache=True)
def kernel(x):
    return x


class Public:
    def method(self, a) -> None:
        pass

    @classmethod
    def build(cls) -> Public:
        return cls()

    def _hidden(self, a):
        pass


class _Private:
    def method(self, a):
        pass
'''


def test_planted_functions_are_found() -> None:
    assert offenders(PLANTED, "planted.py") == [
        "planted.py:5 bare: missing x, y, return",
        "planted.py:23 method: missing a",
    ]
