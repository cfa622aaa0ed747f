"""The module paths that moved, rendered from :mod:`estuarywaves._moved`."""

from __future__ import annotations

from collections.abc import Mapping

from ew_docs.problems import DocumentationGap
from ew_docs.rst import list_table, literal

__all__ = ["render_moved"]


def render_moved(moved: Mapping[str, str], removed_in: str) -> str:
    """reStructuredText: a sentence naming the release, and a table old path → new path.

    Raises
    ------
    DocumentationGap
        An old name without a new place, or no release named.
    """
    problems = [f"estuarywaves.{old} has no new place" for old, new in moved.items()
                if not new.strip()]
    if not removed_in.strip():
        problems.append("estuarywaves._moved.REMOVED_IN names no release")
    if problems:
        raise DocumentationGap("changes", problems)
    rows = [(literal(f"estuarywaves.{old}"), literal(new), removed_in)
            for old, new in sorted(moved.items())]
    intro = (f"These {len(rows)} module paths still import, as the very module at their new "
             f"place, with a ``DeprecationWarning`` that names it; estuarywaves {removed_in} "
             "removes them.\n")
    return intro + "\n" + list_table(("old path", "new path", "removed in"), rows, (35, 50, 15))
