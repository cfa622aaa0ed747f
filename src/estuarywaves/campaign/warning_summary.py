"""Warnings of a run grouped by kind: the count, the worst case and its sea state.

A campaign can warn once per sea state and continuation ("the fit misses a
sample by 0.0361 at z = -8.78"), tens of times over.  :func:`group_warnings`
reads each warning as a list of clauses, ``"<subject>: clause; clause"``; a
clause's kind is its text up to ``" by "`` (or, without one, its text with every
number replaced by ``#``), qualified by the method named in the subject's
parentheses; its size is the number after ``" by "``.  Every warning stays in the
full list (:func:`warnings_table`, written as ``warnings.csv``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["SEA_STATE_PREFIX", "WarningGroup", "group_warnings", "split_sea_state",
           "warnings_table", "warning_groups_markdown"]

#: How a warning raised for one sea state starts: ``"sea state <ISO time>: "``.
SEA_STATE_PREFIX = "sea state "

_SEA_STATE = re.compile(r"^sea state (\S+): ")
_NUMBER = re.compile(r"(?:(?<=^)|(?<=[\s(\[=]))[-+]?\d[\d.:eE+-]*(?=$|[\s,;)\]])")
_SIZE = re.compile(r" by ([-+]?\d[\d.]*(?:[eE][-+]?\d+)?)")
_SUBJECT = re.compile(r"^(?:(?P<component>u_east|u_north): )?(?P<subject>[^:()]*"
                      r"\((?P<method>[\w-]+)[^)]*\)): (?P<rest>.*)$")


@dataclass(frozen=True)
class WarningGroup:
    """Warnings of one kind.

    Attributes
    ----------
    kind : str
        What they say, without the numbers.
    count : int
        How many warnings have a clause of this kind.
    worst : str
        The clause with the largest size (the first, where none has a size).
    size : float
        Its size (NaN where the kind has none).
    sea_state : str
        The sea state of the worst case ("" where the warning names none).
    """

    kind: str
    count: int
    worst: str
    size: float
    sea_state: str


def split_sea_state(message: str) -> tuple[str, str]:
    """``(sea state, rest)`` of a warning text; ``""`` where it names no sea state."""
    match = _SEA_STATE.match(message)
    if match is None:
        return "", message
    return match.group(1), message[match.end():]


def _clauses(text: str) -> list[tuple[str, str, float]]:
    """``(kind, clause, size)`` of every clause of one warning text (sea state removed)."""
    match = _SUBJECT.match(text)
    if match is None:
        return [(_NUMBER.sub("#", text), text, _size(text))]
    prefix = f"{match['method']} profile fit"
    out = []
    for clause in match["rest"].split("; "):
        head = clause.split(" by ", 1)[0] if " by " in clause else _NUMBER.sub("#", clause)
        component = f"{match['component']}: " if match["component"] else ""
        out.append((f"{prefix}: {head}", f"{component}{match['subject']}: {clause}",
                    _size(clause)))
    return out


def _size(clause: str) -> float:
    match = _SIZE.search(clause)
    return float(match.group(1)) if match else float("nan")


def group_warnings(messages: list[str]) -> list[WarningGroup]:
    """Group warning texts by kind, in the order each kind first appears.

    Parameters
    ----------
    messages : list of str
        Warning texts, each optionally starting with :data:`SEA_STATE_PREFIX`.

    Returns
    -------
    list of WarningGroup
    """
    groups: dict[str, list] = {}
    for message in messages:
        sea_state, text = split_sea_state(message)
        for kind, clause, size in _clauses(text):
            entry = groups.setdefault(kind, [0, clause, size, sea_state])
            entry[0] += 1
            if size > entry[2] or (entry[2] != entry[2] and size == size):
                entry[1:] = [clause, size, sea_state]
    return [WarningGroup(kind, n, worst, size, sea) for kind, (n, worst, size, sea)
            in groups.items()]


def warnings_table(messages: list[str]) -> pd.DataFrame:
    """Every warning, one row each: ``sea_state`` (UTC, "" where none) and ``warning``."""
    import pandas as pd

    rows = [split_sea_state(m) for m in messages]
    return pd.DataFrame(rows, columns=["sea_state", "warning"])


def warning_groups_markdown(groups: list[WarningGroup], n_warnings: int, where: str) -> list[str]:
    """Markdown lines: one table row per kind, with the count, the worst case and its sea state.

    ``n_warnings`` is the number of warnings; a warning of several clauses
    counts once in each of its kinds.
    """
    if not groups:
        return []
    lines = [f"Warnings: {n_warnings}, saying {sum(g.count for g in groups)} things of "
             f"{len(groups)} kind(s); every one is listed in {where}.", "",
             "| kind | count | worst case | sea state |", "|---|---|---|---|"]
    for g in groups:
        worst = g.worst.replace("|", "\\|")
        lines.append(f"| {g.kind} | {g.count} | {worst} | {g.sea_state or '-'} |")
    return lines + [""]
