"""ADCP readers: CMAR text export, dolfyn netCDF, and instrument binaries through mhkit."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
CMAR = SAMPLE / "2019-01-17_Long_Beach.txt"
GEOM = {"instrument_height": 0.5, "first_bin_range": 1.0, "bin_size": 1.0}
HAVE_MHKIT = importlib.util.find_spec("mhkit") is not None
needs_mhkit = pytest.mark.skipif(not HAVE_MHKIT, reason="mhkit not installed (estuarywaves[adcp])")


def _below_surface(z):
    """Expected heights: NaN for bins above the instantaneous surface."""
    z = np.asarray(z, dtype=float)
    return np.where(z <= 0, z, np.nan)


@pytest.fixture(scope="module")
def cmar():
    with pytest.warns(ReadWarning, match="3 of 2096 ensembles out of the water"):
        return eio.read_adcp(CMAR, timezone="UTC-04:00", **GEOM)


def test_cmar_shape_time_and_geometry(cmar):
    ds = cmar
    assert ds.attrs["source_format"] == "cmar"
    assert ds.sizes == {"time": 2096, "bin": 59}
    assert ds["z"].dims == ("time", "bin")
    # local AST + 4 h = UTC
    assert str(ds.time.values[0])[:16] == "2019-01-17T14:40"
    assert ds.attrs["time_zone"] == "UTC" and ds.attrs["source_time_zone"] == "UTC-04:00"
    assert str(ds.time.values[-1])[:16] == "2019-02-01T03:50"
    assert np.all(np.diff(ds.time.values) == np.timedelta64(10, "m"))
    # geometry of the field-data README: bin k centred 1.5 + (k - 1) m above the bed
    np.testing.assert_allclose(ds["height_above_bed"].values, 1.5 + np.arange(59))
    depth = ds["transducer_depth"].values
    np.testing.assert_allclose(
        ds["z"].values, _below_surface(-depth[:, None] + 1.0 + np.arange(59)[None, :])
    )
    wet = depth > 1
    # the provenance checks of the field-data README for this record: sensor depth
    # 26.2-32.8 m, speed median 0.26 m/s, max 0.94 m/s
    np.testing.assert_allclose(ds["water_depth"].values[wet], depth[wet] + 0.5)
    assert np.isnan(ds["water_depth"].values[~wet]).all()  # out of the water
    assert depth[wet].min() == pytest.approx(26.2, abs=0.05)
    assert depth[wet].max() == pytest.approx(32.8, abs=0.05)
    assert ds["u_east"].attrs["units"] == "m s-1"


def test_cmar_qc(cmar):
    ds = cmar
    good = ds["good"].values
    wet = ds["transducer_depth"].values > 1
    assert ds.attrs["n_out_of_water_ensembles"] == 3
    assert not good[~wet].any()
    assert good[wet, :20].all()  # bins 1-20 valid in every in-water ensemble
    assert not good[:, 26:].any()  # nothing valid above bin 26
    z = np.where(good, ds["z"].values, np.nan)
    top = np.nanmax(z[wet], axis=1)
    assert top.min() >= -7.5 and top.max() <= -5.8  # README: 5.9-7.4 m below the surface
    # side-lobe rule r > D cos(20°) - Δ flags everything it should
    r = ds["range"].values
    d = ds["transducer_depth"].values[:, None]
    side = r[None, :] > d * np.cos(np.deg2rad(20)) - 1.0
    assert np.all((ds["qc_flag"].values & 1 > 0) == side)
    speed = np.hypot(ds.u_east, ds.u_north).where(ds.good)
    assert float(speed.median()) == pytest.approx(0.26, abs=0.03)
    assert float(speed.max()) == pytest.approx(0.94, abs=0.02)


def test_cmar_water_depth(cmar):
    wd = cmar["water_depth"]
    assert wd.dims == ("time",) and wd.attrs["units"] == "m"
    assert wd.attrs["standard_name"] == "sea_floor_depth_below_sea_surface"
    assert "instrument height" in cmar.attrs["water_depth_method"]
    assert cmar.attrs["n_water_depth"] == 2093
    # 26.2-32.8 m of sensor depth + 0.5 m: the bed at 26.7-33.3 m, about 31 m mid-tide
    assert float(wd.min()) == pytest.approx(26.7, abs=0.06)
    assert float(wd.max()) == pytest.approx(33.3, abs=0.06)
    assert 29.5 < float(wd.median()) < 31.5
    # the tide moves it: about two highs a day
    hourly = wd.dropna("time").resample(time="1h").mean()
    assert float(hourly.max() - hourly.min()) > 5.0
    # every good bin lies above the bed
    z = cmar["z"].where(cmar["good"])
    assert bool(((-z.min("bin")) < wd).where(wd.notnull(), True).all())


def test_cmar_time_zone_must_be_stated():
    with pytest.warns(ReadWarning):
        ds = eio.read_adcp(CMAR, **GEOM)
    # the export does not say: times as in the file, zone unknown
    assert ds.attrs["time_zone"] == "unknown"
    assert str(ds.time.values[0])[:16] == "2019-01-17T10:40"
    assert "timezone=" in ds.attrs["time_zone_method"]
    with pytest.warns(ReadWarning):
        halifax = eio.read_adcp(CMAR, timezone="America/Halifax", **GEOM)
    assert str(halifax.time.values[0])[:16] == "2019-01-17T14:40"  # AST in January


def test_cmar_missing_geometry_names_keyword():
    with pytest.raises(ReadError, match="first_bin_range=<metres>, bin_size=<metres>"):
        eio.read_adcp(CMAR, instrument_height=0.5)
    with pytest.raises(ReadError, match="instrument_height"):
        eio.read_cmar(CMAR)


def _cmar_head(n_ens: int) -> list[str]:
    return CMAR.read_text().splitlines()[: 3 + 3 * n_ens]


@pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")
@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda ls: ls[:40] + [ls[40].replace("NaN", "fish", 1)] + ls[41:], r"line 41: .*'fish'"),
        (lambda ls: ls[:44] + [ls[44] + ",0.1"] + ls[45:], r"line 45: .*bins, expected 59"),
        (lambda ls: ls[:30] + ls[31:], r"line \d+: .*triplets"),
        (lambda ls: ["Num,Year,Month,Day,Hour,Min,Sec,Depth"] + ls[1:], r"line 1: expected header"),
        (lambda ls: ls[:3], r"no complete ensemble"),
    ],
    ids=["text-in-number", "wrong-columns", "broken-triplet", "bad-header", "header-only"],
)
def test_cmar_bad_input(tmp_path, edit, match):
    p = tmp_path / "bad.txt"
    p.write_text("\n".join(edit(_cmar_head(30))) + "\n")
    with pytest.raises(ReadError, match=match) as exc:
        eio.read_cmar(p, **GEOM)
    assert str(p) in str(exc.value)


@pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")
def test_cmar_truncated_warns(tmp_path):
    p = tmp_path / "cut.txt"
    p.write_text("\n".join(_cmar_head(30)[:-2]) + "\n")
    with pytest.warns(ReadWarning, match="1 ensemble dropped"):
        ds = eio.read_adcp(p, **GEOM)
    assert ds.sizes["time"] == 29


@pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")
def test_cmar_all_nan_profiles_flagged(tmp_path):
    lines = _cmar_head(30)
    for i in range(3, len(lines)):
        if (i - 3) % 3:
            head = lines[i].split(",")[:7]
            lines[i] = ",".join(head + ["NaN"] * 59)
    p = tmp_path / "nan.txt"
    p.write_text("\n".join(lines) + "\n")
    with pytest.warns(ReadWarning, match="no bin passes QC"):
        ds = eio.read_adcp(p, **GEOM)
    assert ds.attrs["n_good_bins"] == 0
    assert ds.attrs["qc_count_bad_velocity"] == 30 * 59


def test_dolfyn_netcdf():
    ds = eio.read_adcp(SAMPLE / "Sig1000_tidal.nc")
    assert ds.attrs["source_format"] == "adcp_netcdf"
    assert ds.sizes == {"time": 100, "bin": 28}
    assert ds.attrs["orientation"] == "up"
    r = ds["range"].values
    assert r[0] == pytest.approx(0.6) and r[-1] == pytest.approx(14.1)
    d = ds["transducer_depth"].values
    assert np.median(d) == pytest.approx(9.72 * 1e4 / (1025 * 9.81), abs=0.02)
    np.testing.assert_allclose(ds["z"].values, _below_surface(-(d[:, None] - r[None, :])))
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
        ds["z"].values, _below_surface(-(d[:, None] + ds["range"].values[None, :]))
    )


def test_binaries_need_mhkit(monkeypatch):
    monkeypatch.setitem(sys.modules, "mhkit", None)
    with pytest.raises(ImportError, match=r"estuarywaves\[adcp\]"):
        eio.read_adcp(SAMPLE / "RDI_test01.000")


@needs_mhkit
def test_trdi_up_looking_beam_coordinates():
    ds = eio.read_adcp(SAMPLE / "RDI_test01.000")
    assert ds.sizes == {"time": 22, "bin": 36}
    assert ds.attrs["orientation"] == "up"
    r = ds["range"].values
    assert r[0] == pytest.approx(2.0) and r[-1] == pytest.approx(19.5)
    d = ds["transducer_depth"].values
    assert np.median(d) == pytest.approx(215.5 * 1e4 / (1025 * 9.81), abs=0.1)
    np.testing.assert_allclose(ds["z"].values, _below_surface(-(d[:, None] - r[None, :])))
    assert str(ds.time.values[0])[:19] == "2011-02-10T18:00:00"


@pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")
@needs_mhkit
def test_trdi_down_looking_bottom_track():
    with pytest.warns(ReadWarning, match="31 invalid pressure"):
        eio.read_adcp(SAMPLE / "RDI_withBT.000")
    ds = eio.read_adcp(SAMPLE / "RDI_withBT.000", transducer_depth=0.3)
    assert ds.sizes == {"time": 1721, "bin": 17}
    assert ds.attrs["orientation"] == "down"
    r = ds["range"].values
    np.testing.assert_allclose(ds["z"].values, _below_surface(-(0.3 + r)[None, :].repeat(1721, 0)))
    bed = (ds["qc_flag"].values & 16) > 0
    bt = ds["bottom_range"].values
    has_bt = np.isfinite(bt)
    assert 0.5 < has_bt.mean() < 0.8  # about a third of the ensembles lack bottom track
    assert 7.0 < np.median(bt[has_bt]) < 10.5
    # the bed is mostly 7.6-10.2 m away, so the far cells are flagged and the near ones not
    # (about 17 % of the bottom-track ensembles report the bed ~1 m away: flagged throughout)
    assert bed[has_bt, -1].all()
    assert bed[has_bt, 9:].mean() > 0.99
    assert bed[has_bt, :4].mean() < 0.2
    assert not bed[~has_bt].any()
    lim = bt[:, None] * np.cos(np.deg2rad(20)) - 1.0
    assert np.array_equal(bed, has_bt[:, None] & (r[None, :] > lim))
    # water depth from the bottom track, only where there is one
    wd = ds["water_depth"].values
    np.testing.assert_allclose(wd[has_bt], 0.3 + bt[has_bt])
    assert np.isnan(wd[~has_bt]).all()
    assert "bottom-track" in ds.attrs["water_depth_method"]


@needs_mhkit
def test_nortek_awac_up_looking_mooring():
    ds = eio.read_adcp(SAMPLE / "AWAC_test01_first450kB.wpr")
    assert ds.attrs["source_format"] == "nortek_binary"
    assert ds.sizes == {"time": 1497, "bin": 20}
    assert ds.attrs["orientation"] == "up"  # status bit 0 of every ensemble
    r = ds["range"].values
    assert r[0] == pytest.approx(1.4) and r[-1] == pytest.approx(20.4)
    d = ds["transducer_depth"].values
    np.testing.assert_allclose(ds["z"].values, _below_surface(-(d[:, None] - r[None, :])))
    wet = d > 50
    # the file's comment says "times PDT": 12:07:27 PDT is 19:07:27 UTC
    assert ds.attrs["time_zone"] == "UTC" and ds.attrs["source_time_zone"] == "UTC-07:00"
    assert "times PDT" in ds.attrs["time_zone_method"]
    assert str(ds.time.values[wet][0])[:19] == "2012-06-12T19:07:27"
    with pytest.raises(ReadError, match="disagrees with the file, whose times are UTC-07:00"):
        eio.read_adcp(SAMPLE / "AWAC_test01_first450kB.wpr", timezone="UTC")
    # water depth: no height above the bed in the file, the documented default
    np.testing.assert_allclose(ds["water_depth"].values[wet], d[wet] + 0.5)
    assert "default" in ds.attrs["water_depth_method"]
    assert np.median(d[wet]) == pytest.approx(57.3 * 1e4 / (1025 * 9.81), abs=0.3)
    assert ds["good"].values[wet].mean() > 0.99  # 20 m of profile, far below the surface
    speed = np.hypot(ds.u_east, ds.u_north).where(ds.good).mean("bin").values[wet]
    assert 0.6 < np.median(speed) < 1.0  # README: depth-mean median 0.76 m/s (whole dive)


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
