"""Small reStructuredText builders shared by the generated pages."""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["list_table", "heading", "literal"]


def literal(text: str) -> str:
    """``text`` as inline literal markup (empty text stays empty)."""
    return f"``{text}``" if text else ""


def heading(title: str, underline: str) -> str:
    """A section title underlined with ``underline`` (one character)."""
    return f"{title}\n{underline * len(title)}\n"


def list_table(header: Sequence[str], rows: Sequence[Sequence[str]],
               widths: Sequence[int] | None = None) -> str:
    """A ``list-table`` directive of ``rows`` under ``header``.

    Cells are reStructuredText; a line break inside a cell is kept as a
    continuation line of the cell.
    """
    out = [".. list-table::", "   :header-rows: 1"]
    if widths:
        out.append("   :widths: " + " ".join(str(w) for w in widths))
    out.append("")
    for row in (header, *rows):
        for i, cell in enumerate(row):
            lines = str(cell).splitlines() or [""]
            marker = "   * - " if i == 0 else "     - "
            out.append((marker + lines[0]).rstrip())
            out.extend(("       " + line).rstrip() for line in lines[1:])
    return "\n".join(out) + "\n"
