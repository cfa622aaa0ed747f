"""Elevation records in CF netCDF files of any layout (io.cf_elevation), detected by content."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io import ReadError, read_elevation
from estuarywaves.io.cf_elevation import read_cf_elevation
from estuarywaves.io.elevation_records import sniff_elevation
from support.qc_flags import qc_flags_of

N = 4 * 1800
pytestmark = pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")


def _laser(tmp_path, name="laser.nc", **attrs):
    """30 min of a 4 Hz laser record in cm, its QARTOD flags, and a range variable."""
    t = pd.date_range("2022-01-01T00:00", periods=N, freq="250ms")
    rng = np.random.default_rng(1)
    eta = 100 * (0.5 * np.sin(2 * np.pi * 0.1 * np.arange(N) / 4) + 0.05 * rng.normal(size=N))
    flags = np.ones(N, dtype="i1")
    flags[[10, 20]] = 4
    flags[30] = 3
    flags[40] = 2
    eta_attrs = {"units": "cm", "standard_name": "sea_surface_height_above_mean_sea_level",
                 "ancillary_variables": "eta_qc", **attrs}
    ds = xr.Dataset(
        {"eta_laser": ("time", eta.astype("f8"), eta_attrs),
         "eta_qc": ("time", flags, {"flag_values": np.array([1, 2, 3, 4, 9], dtype="i1"),
                                    "flag_meanings": "pass not_evaluated suspect fail missing"}),
         "range_m": ("time", np.full(N, 12.0), {"units": "m"})},
        coords={"time": t})
    path = tmp_path / name
    ds.to_netcdf(path)
    return path, t, eta


def test_laser_record_in_cm_with_quality_flags(tmp_path):
    path, t, eta = _laser(tmp_path)
    assert sniff_elevation(path) == "cf_elevation"
    ds = read_elevation(path)
    assert ds.attrs["source_format"] == "cf_elevation" and ds.attrs["sensor_kind"] == "fixed"
    assert ds.attrs["sample_rate_hz"] == 4.0 and ds.attrs["time_zone"] == "UTC"
    assert ds.attrs["elevation_variable"] == "eta_laser"
    np.testing.assert_array_equal(ds["time"].values, t.values)
    good = ds["good"].values
    np.testing.assert_allclose(ds["eta"].values[good], eta[good] / 100, rtol=1e-12)
    # suspect and fail rejected as flagged by the file; not evaluated kept
    assert ds.attrs["qc_count_file_flag"] == 3
    assert not good[[10, 20, 30]].any() and good[40]


def test_valid_range_and_a_start_with_a_rate_instead_of_a_time_coordinate(tmp_path):
    z = np.sin(np.arange(1200) / 5.0)
    z[7] = 50.0
    ds = xr.Dataset({"elevation": ("sample", z, {"units": "m", "valid_max": 10.0})},
                    attrs={"time_coverage_start": "2022-03-01T12:00:00Z", "sample_rate": 2.0})
    path = tmp_path / "staff.nc"
    ds.to_netcdf(path)
    rec = read_elevation(path)
    assert rec.attrs["sample_rate_hz"] == 2.0 and rec.attrs["time_zone"] == "UTC"
    assert rec["time"].values[0] == np.datetime64("2022-03-01T12:00:00", "ns")
    assert rec["time"].values[-1] == np.datetime64("2022-03-01T12:09:59.500", "ns")
    assert rec.attrs["qc_count_range"] == 1 and not rec["good"].values[7]


def test_heave_of_a_buoy_is_surface_following(tmp_path):
    t = pd.date_range("2022-01-01", periods=600, freq="500ms")
    ds = xr.Dataset({"heave": ("time", np.cos(np.arange(600) / 3.0),
                               {"units": "meters", "standard_name": "platform_heave"})},
                    coords={"time": t})
    path = tmp_path / "buoy.nc"
    ds.to_netcdf(path)
    assert read_elevation(path).attrs["sensor_kind"] == "surface_following"


def test_a_fixed_sensor_named_z_is_not_taken_for_a_spotter(tmp_path):
    """A wave staff whose variable is ``z`` (no ``x, y``, no ``qc_z``) is a CF record."""
    t = pd.date_range("2022-01-01", periods=600, freq="500ms")
    ds = xr.Dataset({"z": ("time", np.cos(np.arange(600) / 3.0), {"units": "m"})},
                    coords={"time": t})
    ds.to_netcdf(tmp_path / "staff.nc")
    rec = read_elevation(tmp_path / "staff.nc")
    assert rec.attrs["source_format"] == "cf_elevation" and rec.attrs["sensor_kind"] == "fixed"


def test_ambiguous_unitless_and_timeless_files_are_one_line_errors(tmp_path):
    t = pd.date_range("2022-01-01", periods=100, freq="1s")
    two = xr.Dataset({"eta": ("time", np.zeros(100), {"units": "m"}),
                      "elevation": ("time", np.zeros(100), {"units": "m"})}, coords={"time": t})
    two.to_netcdf(tmp_path / "two.nc")
    with pytest.raises(ReadError, match=r"two\.nc.*several elevation variables"):
        read_cf_elevation(tmp_path / "two.nc")
    assert read_cf_elevation(tmp_path / "two.nc", variable="eta").attrs[
        "elevation_variable"] == "eta"
    bare = xr.Dataset({"eta": ("time", np.zeros(100))}, coords={"time": t})
    bare.to_netcdf(tmp_path / "bare.nc")
    with pytest.raises(ReadError, match=r"bare\.nc.*eta: no units attribute"):
        read_elevation(tmp_path / "bare.nc")
    assert read_elevation(tmp_path / "bare.nc", units="mm").attrs["elevation_unit_in_file"] == "mm"
    wrong = xr.Dataset({"eta": ("time", np.zeros(100), {"units": "dbar"})}, coords={"time": t})
    wrong.to_netcdf(tmp_path / "wrong.nc")
    with pytest.raises(ReadError, match=r"eta: units 'dbar', expected a length"):
        read_elevation(tmp_path / "wrong.nc")
    timeless = xr.Dataset({"eta": ("n", np.zeros(100), {"units": "m"})})
    timeless.to_netcdf(tmp_path / "timeless.nc")
    with pytest.raises(ReadError, match=r"eta: its dimension 'n' has no CF time coordinate"):
        read_elevation(tmp_path / "timeless.nc")
    other = xr.Dataset({"temperature": ("time", np.zeros(100), {"units": "K"})},
                       coords={"time": t})
    other.to_netcdf(tmp_path / "other.nc")
    with pytest.raises(ReadError, match=r"unrecognised elevation-record format"):
        read_elevation(tmp_path / "other.nc")


def test_cf_elevation_fill_values_and_valid_range_in_file_units(tmp_path):
    n = 128
    eta = 30.0 * np.sin(2 * np.pi * np.arange(n) / 32.0)  # cm
    eta[10] = -9999.0  # _FillValue
    eta[20] = -8888.0  # missing_value
    eta[30], eta[31] = 50.5, 50.0  # valid_max 50 (cm): out, and on the limit
    eta[40], eta[41] = -50.5, -50.0  # valid_min −50 (cm): out, and on the limit
    t = np.datetime64("2020-06-01T00:00", "ns") + np.arange(n) * np.timedelta64(500, "ms")
    import netCDF4

    p = tmp_path / "eta.nc"
    with netCDF4.Dataset(p, "w") as nc:
        nc.createDimension("time", n)
        tv = nc.createVariable("time", "f8", ("time",))
        tv.units = "seconds since 2020-06-01 00:00:00"
        tv[:] = (t - t[0]) / np.timedelta64(1, "s")
        v = nc.createVariable("eta", "f8", ("time",), fill_value=-9999.0)
        v.units = "cm"
        v.standard_name = "sea_surface_height"
        v.missing_value = -8888.0
        v.valid_min = -50.0
        v.valid_max = 50.0
        v.set_auto_mask(False)
        v[:] = eta
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = eio.read_elevation(p, qc=False)
    missing, bad_range = qc_flags_of(out, "missing"), qc_flags_of(out, "range")
    assert missing[10] and missing[20]
    assert bad_range[30] and bad_range[40]
    assert not (bad_range[31] or bad_range[41] or missing[31] or missing[41])
    assert missing.sum() == 2 and bad_range.sum() == 2
    assert out["eta"].values[31] == pytest.approx(0.5)
    assert out["eta"].values[41] == pytest.approx(-0.5)
    good = out["good"].values
    np.testing.assert_array_equal(np.flatnonzero(~good), [10, 20, 30, 40])
