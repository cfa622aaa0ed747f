"""The package's own netCDF spectra (io.own_netcdf): moments kept, 2-D spectra integrated."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.seas import spreading as sp
from support.ndbc_moments import MOMENTS

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
REALTIME = SAMPLE / "41010.data_spec"
CDIP_067 = SAMPLE / "067.20201225_1200.20201225_1600.nc"


def test_own_netcdf_keeps_moments_and_reads_2d(tmp_path):
    ds = eio.read_spectra(REALTIME)
    p = tmp_path / "out.nc"
    ds.to_netcdf(p)
    back = eio.read_spectra(p)
    for v in ("dir2", "r1", "r2", *MOMENTS):
        assert np.array_equal(back[v].values, ds[v].values, equal_nan=True)
    # a wavespectra-style efth(time, freq, dir) file: integrated into efth and moments
    cdip = eio.read_spectra(CDIP_067)
    two = sp.to_2d(cdip[["efth", *MOMENTS]], np.arange(0.0, 360.0, 1.0))
    p2 = tmp_path / "two.nc"
    two.to_netcdf(p2)
    one = eio.read_spectra(p2)
    assert one["efth"].values == pytest.approx(cdip["efth"].values, rel=1e-10)
    assert np.max(np.abs(one["a1"].values - cdip["a1"].values)) < 1e-4
