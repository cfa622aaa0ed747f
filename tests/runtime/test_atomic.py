"""Atomic writing (``runtime.atomic``) replaces a whole file and leaves no temporary beside it."""

from __future__ import annotations

from pathlib import Path


def test_atomic_write_replaces_whole_file(tmp_path: Path) -> None:
    from estuarywaves.runtime.atomic import atomic_write_bytes

    target = tmp_path / "sub" / "table.csv"
    atomic_write_bytes(target, b"old")
    atomic_write_bytes(target, b"new content")
    assert target.read_bytes() == b"new content"
    assert [p.name for p in target.parent.iterdir()] == ["table.csv"]
