"""The netCDF ADCP reader (io.adcp_netcdf): dolfyn-layout files and the own layout read back."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io import ReadError
from support.adcp_samples import below_surface, read_cmar_sample

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"


@pytest.fixture(scope="module")
def cmar():
    return read_cmar_sample()


def test_dolfyn_netcdf():
    ds = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc")
    assert ds.attrs["source_format"] == "adcp_netcdf"
    assert ds.sizes == {"time": 100, "bin": 28}
    assert ds.attrs["orientation"] == "up"
    r = ds["range"].values
    assert r[0] == pytest.approx(0.6) and r[-1] == pytest.approx(14.1)
    d = ds["transducer_depth"].values
    assert np.median(d) == pytest.approx(9.72 * 1e4 / (1025 * 9.81), abs=0.02)
    np.testing.assert_allclose(ds["z"].values, below_surface(-(d[:, None] - r[None, :])))
    good = ds["good"].values
    limit = d[:, None] * np.cos(np.deg2rad(25)) - 0.5
    assert np.array_equal(good, r[None, :] <= limit)
    assert good.sum(axis=1).min() == 16
    speed = np.hypot(ds.u_east, ds.u_north)
    assert 0.2 < float(speed.median()) < 0.5


def test_dolfyn_netcdf_time_zone_and_water_depth(tmp_path):
    ds = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc")
    # dolfyn stores the instrument clock and this file does not say its zone
    assert ds.attrs["time_zone"] == "unknown"
    utc = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc", timezone="UTC")
    assert utc.attrs["time_zone"] == "UTC"
    np.testing.assert_array_equal(utc.time.values, ds.time.values)
    pdt = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc", timezone="America/Los_Angeles")
    assert np.all(pdt.time.values - ds.time.values == np.timedelta64(7, "h"))  # PDT in August
    # bottom lander without a height in the file: the documented 0.5 m default
    d = ds["transducer_depth"].values
    np.testing.assert_allclose(ds["water_depth"].values, d + 0.5)
    assert "default" in ds.attrs["water_depth_method"]
    assert 10.1 < float(ds["water_depth"].median()) < 10.25
    given = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc", instrument_height=0.3)
    np.testing.assert_allclose(given["water_depth"].values, d + 0.3)
    assert "keyword" in given.attrs["water_depth_method"]
    # dolfyn's deployment height, when the file has it
    raw = xr.open_dataset(SAMPLE / "Sig1000_tidal.nc").load()
    raw.attrs["h_deploy"] = 0.8
    raw.to_netcdf(tmp_path / "lander.nc")
    lander = eio.read_adcp(tmp_path / "lander.nc")
    np.testing.assert_allclose(lander["water_depth"].values, d + 0.8)
    assert "h_deploy" in lander.attrs["water_depth_method"]
    # looking down without bottom track: the bed is not seen
    down = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc", orientation="down")
    assert np.isnan(down["water_depth"].values).all()
    assert down.attrs["water_depth_method"].startswith("not derived")
    assert down.attrs["n_water_depth"] == 0


def test_dolfyn_netcdf_orientation_override():
    ds = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc", orientation="down")
    d = ds["transducer_depth"].values
    np.testing.assert_allclose(
        ds["z"].values, below_surface(-(d[:, None] + ds["range"].values[None, :]))
    )


def test_own_layout_roundtrip(tmp_path, cmar):
    p = tmp_path / "cmar.nc"
    cmar.isel(time=slice(0, 50)).to_netcdf(p)
    back = eio.read_adcp(p)
    assert back.attrs["source_format"] == "adcp_netcdf"
    np.testing.assert_allclose(back["z"].values, cmar["z"].values[:50])
    np.testing.assert_array_equal(back["good"].values, cmar["good"].values[:50])
    np.testing.assert_allclose(back["u_east"].values, cmar["u_east"].values[:50])
    # the zone and the water depth travel with the file
    assert back.attrs["time_zone"] == "UTC" and back.attrs["source_time_zone"] == "UTC-04:00"
    np.testing.assert_array_equal(back.time.values, cmar.time.values[:50])
    np.testing.assert_allclose(back["water_depth"].values, cmar["water_depth"].values[:50])
    with pytest.raises(ReadError, match="disagrees"):
        eio.read_adcp(p, timezone="UTC-04:00")
    with pytest.raises(ReadError, match="bin_size"):
        eio.read_adcp(p, bin_size=1.0)


def _dolfyn_file(path: Path, orientation: str, *, bottom=None, comments="") -> Path:
    nt, nr = 3, 4
    r = 1.0 + np.arange(nr, dtype=float)
    to = np.deg2rad(30.0)  # the water goes to 030°
    e = np.full((nt, nr), 0.6 * np.sin(to))
    n = np.full((nt, nr), 0.6 * np.cos(to))
    # stored (time, range, dir): the reader goes by the dims' names, not their order
    vel = np.stack([e, n, np.full((nt, nr), 0.01)], axis=-1)
    ds = xr.Dataset(
        {
            "vel": (("time", "range", "dir"), vel),
            "pressure": ("time", np.full(nt, 10.0)),
        },
        coords={
            "time": np.datetime64("2020-01-15T22:00", "ns") + np.arange(nt) * np.timedelta64(
                10, "m"),
            "range": r,
            "dir": ["E", "N", "U"],
        },
        attrs={"coord_sys": "earth", "orientation": orientation, "beam_angle": 20.0,
               "cell_size": 1.0, "h_deploy": 0.7, "comments": comments},
    )
    if bottom is not None:
        ds["dist_bt"] = (("beam", "time"), np.asarray(bottom, dtype=float))
    ds.to_netcdf(path)
    return path


def test_dolfyn_netcdf_components_depth_and_zone(tmp_path):
    p = _dolfyn_file(tmp_path / "up.nc", "up", comments="mooring; times NST")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(p)
    np.testing.assert_allclose(ds["u_east"].values, 0.3, atol=1e-12)
    np.testing.assert_allclose(ds["u_north"].values, 0.6 * np.cos(np.deg2rad(30.0)), atol=1e-12)
    d = 10.0 * 1.0e4 / (1025.0 * 9.81)  # 10 dbar of sea water
    np.testing.assert_allclose(ds["transducer_depth"].values, d, rtol=1e-12)
    np.testing.assert_allclose(ds["z"].values[0], -(d - (1.0 + np.arange(4))), rtol=1e-12)
    np.testing.assert_allclose(ds["water_depth"].values, d + 0.7, rtol=1e-12)  # h_deploy
    assert ds["time"].values[0] == np.datetime64("2020-01-16T01:30", "ns")
    assert ds.attrs["source_time_zone"] == "UTC-03:30"


def test_dolfyn_netcdf_down_looking_bottom_track_is_the_beam_median(tmp_path):
    bottom = [[20.0, 20.0, 20.0], [21.0, 21.0, 21.0], [22.0, 22.0, 22.0], [90.0, 0.0, -1.0]]
    p = _dolfyn_file(tmp_path / "down.nc", "down", bottom=bottom)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(p, timezone="UTC")
    d = 10.0 * 1.0e4 / (1025.0 * 9.81)
    # beams 1-4 of ensemble 0: 20, 21, 22, 90 -> median 21.5; ensembles 1 and 2: one beam
    # has no bottom track (0, -1) -> median of the other three, 21
    np.testing.assert_allclose(ds["water_depth"].values, d + np.array([21.5, 21.0, 21.0]))
    np.testing.assert_allclose(ds["z"].values[0], -(d + 1.0 + np.arange(4)), rtol=1e-12)
