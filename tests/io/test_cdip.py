"""CDIP readers: grouped realtime file and the tsdat flat file; Hm0 against the file's Hs."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from support.ndbc_moments import MOMENTS
from support.sentinel_files import write_cdip_archive

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
GROUPED = SAMPLE / "067.20201225_1200.20201225_1600.nc"
FLAT = SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc"
CDIP_067 = GROUPED


def test_grouped_file():
    ds = eio.read_spectra(GROUPED)
    assert ds.attrs["cdip_layout"] == "cdip_grouped"
    assert ds.sizes == {"time": 9, "freq": 64}
    assert str(ds.time.values[0])[:16] == "2020-12-25T12:00"
    assert str(ds.time.values[-1])[:16] == "2020-12-25T16:00"
    assert ds.freq.values[0] == pytest.approx(0.025)
    assert ds.freq.values[-1] == pytest.approx(0.58)
    assert ds.attrs["water_depth"] == pytest.approx(262.0)  # station 067 (field-data README)
    assert ds["water_depth"].dims == () and float(ds["water_depth"]) == pytest.approx(262.0)
    assert ds["water_depth"].attrs["units"] == "m"
    assert ds.attrs["time_zone"] == "UTC"
    assert ds.attrs["latitude"] == pytest.approx(33.219, abs=1e-3)
    assert ds.attrs["station_id"] == "CDIP 067"
    assert "SAN NICOLAS" in ds.attrs["station_name"]
    assert ds.attrs["df_source"] == "Bandwidth"
    assert "dir" in ds
    rel = (eio.hm0(ds) / ds["hs_file"] - 1).values
    assert np.all(np.abs(rel) < 0.02)  # measured max 0.86 %
    assert np.all(ds["hs_file"].values > 1.0) and np.all(ds["hs_file"].values < 1.35)


def test_flat_tsdat_file():
    ds = eio.read_spectra(FLAT)
    assert ds.attrs["cdip_layout"] == "cdip_tsdat"
    assert ds.sizes == {"time": 480, "freq": 64}
    assert str(ds.time.values[0])[:16] == "2020-02-10T18:00"
    assert np.all(np.diff(ds.time.values) == np.timedelta64(30, "m"))
    assert ds.attrs["station_id"] == "CDIP 036"
    assert ds.attrs["latitude"] == pytest.approx(46.85, abs=0.01)  # 46.857 N (field-data README)
    # band widths from the midpoint rule equal CDIP's 0.005/0.0075/0.01 Hz bands
    g = eio.read_spectra(GROUPED)
    np.testing.assert_allclose(ds["df"].values, g["df"].values, atol=7e-4)
    rel = (eio.hm0(ds) / ds["hs_file"] - 1).values
    # Hm0 runs ~1 % above the file's Hs in this re-processed file (median 1.1 %, 95th pct 2.3 %)
    assert np.median(np.abs(rel)) < 0.02
    assert np.mean(np.abs(rel) < 0.02) > 0.85
    assert np.max(np.abs(rel)) < 0.05
    assert "water_depth" not in ds.variables  # the tsdat layout carries no depth
    assert ds.attrs["time_zone"] == "UTC"


def _archive_file(path: Path, depth: float) -> None:
    g = eio.read_spectra(GROUPED)
    xr.Dataset(
        {
            "waveEnergyDensity": (("waveTime", "waveFrequency"), g.efth.values),
            "waveBandwidth": ("waveFrequency", g.df.values),
            "metaWaterDepth": ((), depth),
        },
        coords={"waveTime": g.time.values, "waveFrequency": g.freq.values},
    ).to_netcdf(path)


def test_archive_layout_water_depth(tmp_path):
    p = tmp_path / "archive.nc"
    _archive_file(p, 48.5)
    ds = eio.read_spectra(p)
    assert ds.attrs["cdip_layout"] == "cdip_archive"
    assert float(ds["water_depth"]) == pytest.approx(48.5)
    assert ds["water_depth"].attrs["source"] == "metaWaterDepth"
    _archive_file(p, -999.99)
    with pytest.warns(eio.ReadWarning, match="metaWaterDepth: water depth .* not > 0"):
        bad = eio.read_spectra(p)
    assert "water_depth" not in bad.variables
    with pytest.raises(eio.ReadError, match="disagrees with the file.*CDIP"):
        eio.read_spectra(p, timezone="UTC-08:00")


def test_not_cdip(tmp_path):
    import xarray as xr

    p = tmp_path / "other.nc"
    xr.Dataset({"a": ("x", np.arange(3.0))}).to_netcdf(p)
    with pytest.raises(eio.ReadError, match="known formats"):
        eio.read_spectra(p)
    with pytest.raises(eio.ReadError, match="not a CDIP wave file"):
        eio.read_cdip(p)


def test_truncated_netcdf(tmp_path):
    p = tmp_path / "cut.nc"
    p.write_bytes(GROUPED.read_bytes()[:100_000])
    with pytest.raises(eio.ReadError, match=str(p)):
        eio.read_spectra(p)


def test_cdip_grouped_moments_and_conventions():
    ds = eio.read_spectra(CDIP_067)
    for v in MOMENTS:
        assert ds[v].dims == ("time", "freq")
        assert ds[v].attrs["direction_convention"] == "nautical_coming_from"
        assert "come from" in ds[v].attrs["comment"]
    raw = xr.open_dataset(CDIP_067, group="Wave")
    assert ds["a1"].values == pytest.approx(raw["A1"].values.astype(float))
    assert ds["b2"].values == pytest.approx(raw["B2"].values.astype(float))
    # CDIP's MeanDirection (degrees true, coming from) is atan2(b1, a1): the moments are
    # in the nautical coming-from angle
    dm = np.rad2deg(np.arctan2(ds["b1"], ds["a1"])) % 360
    assert np.max(np.abs((dm - ds["dir"] + 180) % 360 - 180)) < 1e-3
    # and Spread is Kuik's sqrt(2 (1 − r1)) in degrees
    r1 = np.hypot(ds["a1"], ds["b1"])
    assert ds["spread"].values == pytest.approx(np.rad2deg(np.sqrt(2 * (1 - r1))).values,
                                                abs=1e-3)
    assert ds["spread"].attrs["units"] == "degree"


def test_cdip_tsdat_has_spread_no_moments():
    ds = eio.read_spectra(SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc")
    assert "spread" in ds and not any(v in ds for v in MOMENTS)


@pytest.mark.parametrize("bad", [-999.99, -999.0])
def test_cdip_fill_values_in_every_variable(tmp_path, bad):
    p = write_cdip_archive(tmp_path / "cdip.nc", bad)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_cdip(p)
    assert np.isnan(ds["efth"].values[0, 1])
    assert np.isnan(ds["dir"].values[1, 2])
    for i, k in enumerate(("a1", "b1", "a2", "b2")):
        assert np.isnan(ds[k].values[i % 3, (i + 1) % 4]), k
    assert np.isnan(ds["spread"].values[2, 3])
    assert np.isnan(ds["hs_file"].values[1])
    assert ds.attrs["missing_values_replaced"] == 8
    # everything else is kept as it is: directions coming from, not turned
    assert ds["dir"].values[0, 0] == pytest.approx(30.0)
    assert np.isfinite(ds["a1"].values).sum() == 11
