"""Functions a reader can hold in mind.

Outside compiled kernels (functions decorated with numba's ``njit``/``jit``),
no function of the package is longer than :data:`MAX_LINES` lines (its docstring's
``Examples`` section, which runs as a test, apart) or takes more
than :data:`MAX_POSITIONAL` positional parameters, and no private helper (a name
with one leading underscore) takes more than :data:`MAX_PARAMETERS` parameters
in all. Keyword-only options on a public function are allowed. The source is
read with :mod:`ast`; methods count without ``self`` or ``cls``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "estuarywaves"

MAX_LINES = 120
MAX_POSITIONAL = 8
MAX_PARAMETERS = 8

#: Decorator names that mark a compiled kernel.
COMPILED = ("njit", "jit", "vectorize", "guvectorize", "cfunc")

def _is_compiled(node: ast.FunctionDef | ast.AsyncFunctionDef) -> bool:
    for decorator in node.decorator_list:
        target = decorator.func if isinstance(decorator, ast.Call) else decorator
        name = target.attr if isinstance(target, ast.Attribute) else getattr(target, "id", "")
        if name in COMPILED:
            return True
    return False


def example_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """Lines of the ``Examples`` section of the function's docstring (0 without one)."""
    body = node.body
    if not (body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant)
            and isinstance(body[0].value.value, str)):
        return 0
    lines = body[0].value.value.splitlines()
    for i, (line, under) in enumerate(zip(lines, lines[1:], strict=False)):
        if line.strip() == "Examples" and set(under.strip()) == {"-"}:
            return len(lines) - i
    return 0


def offenders(source: str, module: str) -> list[str]:
    """The functions of ``source`` over the limits, one line each naming the function and why.

    Parameters
    ----------
    source : str
        Python source text.
    module : str
        Name printed before each function (a path or a dotted name).

    Returns
    -------
    list of str
        ``"<module>:<qualified name>: <reason>"`` for every function longer than
        :data:`MAX_LINES` lines, with more than :data:`MAX_POSITIONAL` positional
        parameters, or private with more than :data:`MAX_PARAMETERS` parameters.
    """
    found: list[str] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.ClassDef):
                visit(child, f"{prefix}{child.name}.")
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                name = f"{prefix}{child.name}"
                if not _is_compiled(child):
                    args = child.args
                    positional = [a.arg for a in (*args.posonlyargs, *args.args)]
                    if prefix and positional[:1] in (["self"], ["cls"]):
                        positional = positional[1:]
                    total = len(positional) + len(args.kwonlyargs)
                    lines = child.end_lineno - child.lineno + 1 - example_lines(child)
                    private = child.name.startswith("_") and not child.name.startswith("__")
                    reasons = []
                    if lines > MAX_LINES:
                        reasons.append(f"{lines} lines")
                    if len(positional) > MAX_POSITIONAL:
                        reasons.append(f"{len(positional)} positional parameters")
                    if private and total > MAX_PARAMETERS:
                        reasons.append(f"private with {total} parameters")
                    if reasons:
                        found.append(f"{module}:{name}: {', '.join(reasons)}")
                visit(child, f"{name}.")

    visit(ast.parse(source), "")
    return found


def _package_offenders() -> list[str]:
    out = []
    for path in sorted(SRC.rglob("*.py")):
        module = path.relative_to(SRC).as_posix()
        out.extend(offenders(path.read_text(encoding="utf-8"), module))
    return out


def test_no_long_or_wide_function():
    found = _package_offenders()
    assert not found, "functions over the limits:\n" + "\n".join(found)


def _long_function(n_lines: int) -> str:
    body = "".join(f"    x{i} = {i}\n" for i in range(n_lines - 2))
    return f"def planted():\n{body}    return 0\n"


def test_planted_long_function_is_found():
    assert offenders(_long_function(MAX_LINES), "m") == []
    assert offenders(_long_function(MAX_LINES + 1), "m") == [f"m:planted: {MAX_LINES + 1} lines"]


def _documented(n_lines: int, examples: int) -> str:
    """A function of ``n_lines`` lines whose docstring ends with ``examples`` lines of Examples."""
    doc = ["    \"\"\"Planted.", "", "    Examples", "    --------",
           *[f"    >>> {i}" for i in range(examples - 3)], "    \"\"\""]
    body = "".join(f"    x{i} = {i}\n" for i in range(n_lines - len(doc) - 2))
    return "def planted():\n" + "\n".join(doc) + "\n" + body + "    return 0\n"


def test_examples_section_does_not_count_but_the_rest_of_the_docstring_does():
    assert offenders(_documented(MAX_LINES + 30, 30), "m") == []
    assert offenders(_documented(MAX_LINES + 31, 30), "m") == [f"m:planted: {MAX_LINES + 1} lines"]
    assert example_lines(ast.parse(_documented(40, 10)).body[0]) == 10


@pytest.mark.parametrize(("source", "expected"), [
    ("def f(a, b, c, d, e, f, g, h):\n    pass\n", []),
    ("def f(a, b, c, d, e, f, g, h, i):\n    pass\n", ["m:f: 9 positional parameters"]),
    ("def f(a, *, b, c, d, e, f, g, h, i, j):\n    pass\n", []),
    ("def _f(a, *, b, c, d, e, f, g, h, i):\n    pass\n", ["m:_f: private with 9 parameters"]),
    ("class C:\n    def m(self, a, b, c, d, e, f, g, h):\n        pass\n", []),
    ("class C:\n    def m(self, a, b, c, d, e, f, g, h, i):\n        pass\n",
     ["m:C.m: 9 positional parameters"]),
    ("@njit(cache=True)\ndef _k(a, b, c, d, e, f, g, h, i):\n    pass\n", []),
])
def test_planted_wide_signatures(source, expected):
    assert offenders(source, "m") == expected
