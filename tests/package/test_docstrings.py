"""Docstrings describe: no docstring of the package holds a measured time or a test result.

A docstring states what a function does, its units and shapes and the equation
it implements.  Timings, speed-ups and the outcome of tests belong in ``docs/``
(with the command that reproduces them), in the benchmarks' printout or in the
tests themselves.  Every module, class and function docstring under ``src`` is
read and each line matched against :data:`PATTERNS`; a match fails with the
file and line.  The check is also run on planted examples.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "estuarywaves"

_NUMBER = r"\d+(?:[.,]\d+)?"

#: What a docstring must not say: (what it is, pattern), case-insensitive.
PATTERNS = [
    ("a time of sub-second work", rf"{_NUMBER}\s*(?:ms|µs|us|ns)\b"),
    ("a time a computation took",
     rf"\b(?:took|takes|take|costs?|ran|runs?\s+in|finishes\s+in)\s+(?:about\s+|only\s+)?"
     rf"{_NUMBER}\s*(?:s|sec|seconds|min|minutes|h|hours)\b"),
    ("a time per unit of work",
     rf"{_NUMBER}\s*(?:s|sec|seconds|min|minutes)\s+(?:of\s+CPU|of\s+wall|per\s+(?:record|"
     r"realisation|realization|call|sea\s+state|run|pair))"),
    ("a speed-up", rf"speed-?ups?\b|{_NUMBER}\s*(?:x|×)\s+(?:faster|slower)|times\s+(?:faster|"
     r"slower)"),
    ("a machine or a run", r"reference\s+machine|development\s+machine|load\s+average|"
     r"\bin\s+(?:one|a|an|the\s+last|an\s+earlier)\s+run\b|best\s+of\s+\d"),
    ("a test result", r"\btested\s+(?:to|on|with|against|through)\b|where\s+tested|"
     r"\bmeasured\s*:|the\s+measured\s+error|error\s+measured|worst\s+case\s+measured|"
     r"\b(?:passes|passed)\s+(?:the|all|every)\s+tests?\b|\btests?\s+(?:pass|passed|show)\b"),
    ("a change-log phrase", r"\bas\s+before\b|\bnow\s+(?:has|have|is|are|lives?|uses?|takes?)\b|"
     r"\bpreviously\b|\bformerly\b|\bused\s+to\s+be\b|\bno\s+longer\s+(?:uses?|needs?|takes?)\b"),
]

_COMPILED = [(what, re.compile(p, re.IGNORECASE)) for what, p in PATTERNS]


def docstring_findings(source: str) -> list[tuple[int, str, str]]:
    """``(line, what, text)`` for every docstring line of ``source`` that matches a pattern."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        body = node.body
        if not (body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant)
                and isinstance(body[0].value.value, str)):
            continue
        first = body[0].value.lineno
        for offset, line in enumerate(body[0].value.value.splitlines()):
            for what, pattern in _COMPILED:
                if pattern.search(line):
                    out.append((first + offset, what, line.strip()))
    return out


def test_no_docstring_holds_a_measurement_or_a_test_result() -> None:
    found = [f"{path.relative_to(SRC.parents[1])}:{line}: {what}: {text}"
             for path in sorted(SRC.rglob("*.py"))
             for line, what, text in docstring_findings(path.read_text(encoding="utf-8"))]
    assert not found, "docstrings with measurements or history:\n" + "\n".join(found)


@pytest.mark.parametrize("planted", [
    "Measured: 1.56, 1.85 and about 5.0 ms of CPU per record.",
    "The kernels take 0.6 s on a curved profile.",
    "One realisation costs 2.1 s of CPU per realisation.",
    "A 12x faster synthesis than the direct sum.",
    "On the reference machine the pool spends half as much again.",
    "The error is 6e-12 Hs (tested to 1e-10 Hs against the direct sum).",
    "A record of one block is one transform, as before.",
    "Each subcommand now has its own module.",
    "The fit previously used a grid search.",
])
def test_a_planted_measurement_is_found(planted: str) -> None:
    source = f'"""Module."""\n\n\ndef f():\n    """What f does.\n\n    {planted}\n    """\n'
    found = docstring_findings(source)
    assert {line for line, _, _ in found} == {7}, found


@pytest.mark.parametrize("fine", [
    "Block length, default 30 min; the filter's group delay is 133.3 s.",
    "Peak period, s (default 10 s).",
    "``format_seconds``: ``45 s``, ``12 min``, ``3.5 h``.",
    "Crest heights measured by a buoy, m; the measured spectrum S(ω), m²·s.",
    "The two solvers agree to round-off.",
])
def test_a_description_passes(fine: str) -> None:
    assert docstring_findings(f'"""{fine}"""\n') == []
