"""Sentinels of CDIP and NDBC files count as missing values, not values out of range."""

from __future__ import annotations

import warnings

import estuarywaves.io as eio
from support.sentinel_files import write_cdip_archive, write_ndbc_realtime


def test_sentinels_are_missing_values_not_out_of_range_values(tmp_path):
    # a documented sentinel is counted as missing; it is not reported as a value out of range
    p = write_cdip_archive(tmp_path / "cdip.nc", -999.99)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        eio.read_cdip(p)
    assert not [w for w in caught if "outside its range" in str(w.message)]
    write_ndbc_realtime(tmp_path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        da = eio.read_ndbc_directional_companion(tmp_path / "99999.swdir")
    assert not [w for w in caught if "outside 0-360" in str(w.message)]
    assert da.attrs["missing_values_replaced"] == 1
