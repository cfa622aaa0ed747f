"""Degrees of freedom of band densities from a file's record length and band widths."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.fielddata import input_uncertainty
from estuarywaves.io._common import ReadError
from estuarywaves.io.spectrum_dof import band_dof, record_seconds

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
GROUPED = SAMPLE / "067.20201225_1200.20201225_1600.nc"
TSDAT = SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc"


def test_cdip_grouped_file_states_its_degrees_of_freedom() -> None:
    """CDIP 067: 1600-s records (TimeBounds) and bands of 0.005, 0.0075 and 0.01 Hz
    (Bandwidth) give 2·T·B = 16, 24 and 32."""
    ds = eio.read_spectra(GROUPED)
    bw = np.asarray(xr.open_dataset(GROUPED, group="Wave")["Bandwidth"].values, dtype=float)
    assert ds["dof"].dims == ("time", "freq")
    np.testing.assert_allclose(ds["dof"].values, np.broadcast_to(3200.0 * bw, ds["dof"].shape),
                               rtol=1e-12)
    assert sorted(np.unique(np.round(ds["dof"].values, 4))) == [16.0, 24.0, 32.0]
    f = np.asarray(ds["freq"].values)
    dof, src = input_uncertainty.spectrum_dof(ds, 0, f[:3], 32.0)
    assert src == "file"
    np.testing.assert_allclose(dof, 16.0, rtol=1e-6)


def test_a_file_without_time_bounds_states_nothing() -> None:
    ds = eio.read_spectra(TSDAT)
    assert "dof" not in ds
    _, src = input_uncertainty.spectrum_dof(ds, 0, np.array([0.1]), 32.0)
    assert src == "default"


def test_bad_record_length_or_band_width_is_an_error_naming_the_variable() -> None:
    t = np.array(["2020-01-01T00:00", "2020-01-01T00:30"], dtype="datetime64[ns]")
    bounds = np.stack([t, t + np.array([1600, 0], dtype="timedelta64[s]")], axis=1)
    ds = xr.Dataset({"TimeBounds": (("t", "bounds"), bounds)}, coords={"t": t})
    with pytest.raises(ReadError, match=r"TimeBounds.*spectrum 1"):
        record_seconds("x.nc", ds, "t", ("TimeBounds",))
    with pytest.raises(ReadError, match=r"Bandwidth.*band 1"):
        band_dof("x.nc", np.array([1600.0]), np.array([0.01, np.nan]), "TimeBounds", "Bandwidth")


def test_trdi_binary_states_its_pings_per_ensemble_and_nothing_of_the_noise() -> None:
    """RDI_withBT.000: one ping per ensemble in the fixed leader; no per-ping noise, so the
    ensemble noise is the default, recorded as such."""
    pytest.importorskip("mhkit")
    ds = eio.read_adcp(SAMPLE / "RDI_withBT.000")
    assert ds.attrs["pings"] == 1.0
    std, src = input_uncertainty.velocity_std(ds, 0, 3, 0.02)
    assert src == "default"
    np.testing.assert_array_equal(std, 0.02)
