"""The CMAR text export reader (io.cmar): sample record, geometry, QC, zones and bad input."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning
from support.adcp_samples import CMAR, GEOM, below_surface, read_cmar_sample


@pytest.fixture(scope="module")
def cmar():
    return read_cmar_sample()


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
        ds["z"].values, below_surface(-depth[:, None] + 1.0 + np.arange(59)[None, :])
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


_CMAR_HEAD = [
    "Num,Year,Month,Day,Hour,Min,Sec,SensorDepth",
    "Num,Year,Month,Day,Hour,Min,Sec,WaterSpeed",
    "Num,Year,Month,Day,Hour,Min,Sec,WaterDirection",
]


_BEARINGS = [30.0, 120.0, 210.0, 300.0]


def _cmar_file(tmp_path: Path, depth: float = 10.0) -> Path:
    lines = list(_CMAR_HEAD)
    for e, (hh, mm) in enumerate([(20, 45), (21, 0), (21, 15)]):
        stamp = f"{e + 1},2020,06,01,{hh:02d},{mm:02d},00.00"
        lines.append(f"{stamp},{depth}")
        lines.append(stamp + "," + ",".join(["1.0", "0.5", "2.0", "0.25"]))
        lines.append(stamp + "," + ",".join(f"{b:g}" for b in _BEARINGS))
    p = tmp_path / "cmar.txt"
    p.write_text("\n".join(lines) + "\n")
    return p


def _read_cmar(path: Path, **kw) -> xr.Dataset:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return eio.read_cmar(
            path, instrument_height=0.5, first_bin_range=1.5, bin_size=1.0, **kw
        )


def test_cmar_components_from_a_going_to_compass_bearing(tmp_path):
    ds = _read_cmar(_cmar_file(tmp_path), timezone="UTC")
    speed = np.array([1.0, 0.5, 2.0, 0.25])
    th = np.deg2rad(_BEARINGS)
    np.testing.assert_allclose(ds["u_east"].values[0], speed * np.sin(th), atol=1e-12)
    np.testing.assert_allclose(ds["u_north"].values[0], speed * np.cos(th), atol=1e-12)
    # 30° going to: north-north-east, both components positive, north the larger
    assert ds["u_north"].values[0, 0] == pytest.approx(np.sqrt(3) / 2)
    assert ds["u_east"].values[0, 0] == pytest.approx(0.5)
    # 120°: east-south-east
    assert ds["u_east"].values[0, 1] > 0 > ds["u_north"].values[0, 1]


def test_cmar_local_clock_half_hour_west_of_utc(tmp_path):
    # 20:45 at UTC−03:30 is 00:15 UTC on the next day
    ds = _read_cmar(_cmar_file(tmp_path), timezone="UTC−03:30")
    np.testing.assert_array_equal(
        ds["time"].values,
        np.array(["2020-06-02T00:15", "2020-06-02T00:30", "2020-06-02T00:45"],
                 dtype="datetime64[ns]"),
    )
    assert ds.attrs["time_zone"] == "UTC"
    assert ds.attrs["source_time_zone"] == "UTC-03:30"
    east = _read_cmar(_cmar_file(tmp_path), timezone="+05:30")
    assert east["time"].values[0] == np.datetime64("2020-06-01T15:15", "ns")


def test_cmar_up_looking_geometry(tmp_path):
    ds = _read_cmar(_cmar_file(tmp_path, depth=10.0), timezone="UTC")
    r = 1.5 + np.arange(4.0)
    np.testing.assert_allclose(ds["range"].values, r)
    # below the surface: z = −(D − r); above the bed: h + r
    np.testing.assert_allclose(ds["z"].values[0], -(10.0 - r))
    np.testing.assert_allclose(ds["height_above_bed"].values, 0.5 + r)
    np.testing.assert_allclose(ds["water_depth"].values, 10.5)
    np.testing.assert_allclose(ds["transducer_depth"].values, 10.0)
