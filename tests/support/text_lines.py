"""The lines of a text sample file, to edit into variants."""

from __future__ import annotations

from pathlib import Path


def file_lines(path: Path) -> list[str]:
    return path.read_text().splitlines()
