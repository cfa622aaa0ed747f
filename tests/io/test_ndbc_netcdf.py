"""The NDBC spectral wave netCDF reader (io.ndbc_netcdf): the sample file and its moments."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from support.ndbc_moments import MOMENTS, ndbc_quadrature_moments

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
NDBC_NC = SAMPLE / "42098w9999.nc"


def test_ndbc_netcdf():
    ds = eio.read_spectra(NDBC_NC)
    assert ds.attrs["source_format"] == "ndbc_netcdf"
    assert ds.sizes == {"time": 100, "freq": 64}
    assert str(ds.time.values[0])[:16] == "2015-06-09T11:00"
    assert str(ds.time.values[-1])[:16] == "2015-06-13T14:00"
    assert ds.freq.values[0] == pytest.approx(0.025)
    assert ds.freq.values[-1] == pytest.approx(0.58)
    assert ds.attrs["station_id"] == "42098"
    assert ds.attrs["latitude"] == pytest.approx(27.59, abs=0.01)
    assert "dir" in ds and "r1" in ds
    # the field-data README's check of this file: Hm0 median 0.71 m
    assert float(eio.hm0(ds).median()) == pytest.approx(0.71, abs=0.01)


def test_ndbc_netcdf_moments():
    ds = eio.read_spectra(NDBC_NC)
    ok = np.isfinite(ds["r2"].values) & np.isfinite(ds["dir2"].values)
    q = ndbc_quadrature_moments(ds["dir"].values[ok], ds["r1"].values[ok],
                                 ds["dir2"].values[ok], ds["r2"].values[ok])
    assert np.max(np.abs(np.array([ds[v].values[ok] for v in MOMENTS]) - q)) < 1e-12
    raw = xr.open_dataset(NDBC_NC)
    assert ds["r1"].values == pytest.approx(
        raw["wave_spectrum_r1"].values[..., 0, 0], nan_ok=True
    )
