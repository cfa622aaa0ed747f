"""Every NDBC spectra format reads as UTC; a different stated zone contradicts it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
SWDEN = SAMPLE / "ndbc_swden_data.txt"
REALTIME = SAMPLE / "41010.data_spec"
NDBC_NC = SAMPLE / "42098w9999.nc"


def test_ndbc_times_are_utc(tmp_path):
    for path in (SWDEN, REALTIME, NDBC_NC):
        ds = eio.read_spectra(path)
        assert ds.attrs["time_zone"] == "UTC" and ds.attrs["source_time_zone"] == "UTC"
    assert "units" in eio.read_spectra(NDBC_NC).attrs["time_zone_method"]
    # the same zone written differently is fine; a different one contradicts the format
    same = eio.read_spectra(SWDEN, timezone="UTC+00:00")
    np.testing.assert_array_equal(same.time.values, eio.read_spectra(SWDEN).time.values)
    with pytest.raises(ReadError, match="disagrees with the file.*NDBC"):
        eio.read_spectra(SWDEN, timezone="UTC-05:00")
