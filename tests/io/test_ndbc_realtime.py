"""The NDBC realtime spectra reader (io.ndbc_realtime): sample, companions, sentinels."""

from __future__ import annotations

import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning
from support.sentinel_files import write_ndbc_realtime
from support.text_lines import file_lines

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
REALTIME = SAMPLE / "41010.data_spec"


def test_realtime_density_sentinel_only(tmp_path):
    # in a .data_spec record a 99.000 density is data, 999.000 is missing, and
    # 9.999 is the missing separation frequency
    lines = file_lines(REALTIME)
    parts = lines[1].split()
    parts[5] = "9.999"
    parts[6], parts[8] = "99.000", "999.000"
    lines[1] = " ".join(parts)
    p = tmp_path / "41010.data_spec"
    p.write_text("\n".join(lines) + "\n")
    with pytest.warns(ReadWarning, match="2 missing"):
        ds = eio.read_ndbc_realtime(p, companions=False)
    assert float(ds.efth[-1, 0]) == 99.0
    assert np.isnan(ds.efth[-1, 1]) and np.isnan(ds.sep_freq[-1])
    assert ds.attrs["missing_values_replaced"] == 2


def test_realtime_with_companions():
    ds = eio.read_spectra(REALTIME)
    assert ds.attrs["source_format"] == "ndbc_realtime"
    assert ds.sizes == {"time": 149, "freq": 46}
    assert str(ds.time.values[0])[:16] == "2020-06-01T00:50"
    assert str(ds.time.values[-1])[:16] == "2020-06-08T03:50"  # newest-first file, sorted here
    assert ds.freq.values[0] == pytest.approx(0.033)
    assert ds.freq.values[-1] == pytest.approx(0.485)
    # the newest record is the file's second line
    first = REALTIME.read_text().splitlines()[1].split()
    assert float(ds.sep_freq[-1]) == pytest.approx(float(first[5]))
    assert float(ds.efth[-1, 6]) == pytest.approx(float(first[6 + 2 * 6]))
    for v in ("dir", "dir2", "r1", "r2"):
        assert ds[v].dims == ("time", "freq")
    d = ds["dir"].values
    assert np.nanmin(d) >= 0 and np.nanmax(d) < 360
    assert ds["dir"].attrs["standard_name"] == "sea_surface_wave_from_direction"
    # 999.0 directions at the low bands of the newest record are missing
    assert np.isnan(ds["dir"].values[-1, :6]).all()
    assert float(ds["dir"][-1, 6]) == pytest.approx(36.0)
    r1 = ds["r1"].values
    assert np.nanmin(r1) >= 0 and np.nanmax(r1) <= 1
    assert ds.attrs["station_id"] == "41010"


def test_realtime_without_companions(tmp_path):
    p = tmp_path / "41010.data_spec"
    shutil.copy(REALTIME, p)
    ds = eio.read_spectra(p)
    assert "dir" not in ds
    assert ds.sizes["time"] == 149


def test_realtime_bad_pairs(tmp_path):
    lines = file_lines(REALTIME)
    lines[4] = lines[4].replace("(0.038)", "(0.038", 1)
    p = tmp_path / "x.data_spec"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(ReadError, match=r"line 5"):
        eio.read_ndbc_realtime(p)


def test_ndbc_realtime_sentinels_in_every_variable(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(write_ndbc_realtime(tmp_path))
    ds = ds.sortby("time")  # the file runs backwards in time
    assert np.isnan(ds["efth"].values[1, 1])
    assert np.isnan(ds["sep_freq"].values[0])  # 9.999 at 02:50
    assert ds["sep_freq"].values[1] == pytest.approx(0.225)
    assert np.isnan(ds["dir"].values[1, 2])
    np.testing.assert_allclose(ds["dir"].values[0], [300.0, 210.0, 30.0])
    assert np.isfinite(ds["efth"].values).sum() == 5
    assert ds.attrs["missing_values_replaced"] == 3
