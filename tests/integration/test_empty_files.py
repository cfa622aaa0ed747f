"""An empty file is a read error from the spectra dispatcher and each text reader."""

from __future__ import annotations

import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError


def test_empty_file(tmp_path):
    p = tmp_path / "empty.txt"
    p.write_text("")
    for reader in (eio.read_spectra, eio.read_ndbc_swden, eio.read_ndbc_realtime, eio.read_csv):
        with pytest.raises(ReadError, match="empty"):
            reader(p)
