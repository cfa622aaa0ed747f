"""CSV spectra and content-based format detection."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"


def _write_csv(path: Path, ds, n: int = 20) -> None:
    sub = ds.isel(time=slice(0, n))
    rows = ["time,frequency,density"]
    for t in sub.time.values:
        stamp = pd.Timestamp(t).isoformat() + "Z"
        for f, e in zip(sub.freq.values, sub.efth.sel(time=t).values, strict=True):
            rows.append(f"{stamp},{f:.4f},{e:.2f}")
    path.write_text("\n".join(rows) + "\n")


def test_csv_roundtrip(tmp_path):
    ref = eio.read_ndbc_swden(SAMPLE / "ndbc_swden_data.txt")
    p = tmp_path / "spec.csv"
    _write_csv(p, ref)
    ds = eio.read_spectra(p)
    assert ds.attrs["source_format"] == "csv"
    assert ds.sizes == {"time": 20, "freq": 47}
    np.testing.assert_allclose(ds.efth.values, ref.efth.values[:20])
    np.testing.assert_array_equal(ds.time.values, ref.time.values[:20])


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda ls: ["time,freq,energy_x"] + ls[1:], r"line 1: header has no density column"),
        (lambda ls: ls[:7] + [ls[7] + ",3"] + ls[8:], r"line 8: expected 3 fields"),
        (lambda ls: ls[:9] + [ls[9].rsplit(",", 1)[0] + ",big"] + ls[10:], r"line 10: density"),
        (lambda ls: ls[:4] + [ls[4].replace("2018", "20x8", 1)] + ls[5:], r"line 5: time"),
        (lambda ls: ls[:1] + [ls[2], ls[1]] + ls[3:], r"line 3: .*strictly increasing"),
        (lambda ls: ls[:1], r"no data rows"),
    ],
    ids=[
        "wrong-columns",
        "extra-field",
        "text-in-number",
        "bad-time",
        "non-increasing-freq",
        "header-only",
    ],
)
def test_csv_bad_input(tmp_path, edit, match):
    ref = eio.read_ndbc_swden(SAMPLE / "ndbc_swden_data.txt")
    p = tmp_path / "spec.csv"
    _write_csv(p, ref, 3)
    p.write_text("\n".join(edit(p.read_text().splitlines())) + "\n")
    with pytest.raises(ReadError, match=match) as exc:
        eio.read_csv(p)
    assert str(p) in str(exc.value)


def test_csv_missing_counted(tmp_path):
    p = tmp_path / "m.csv"
    p.write_text(
        "time,frequency,density\n2020-01-01T00:00Z,0.05,1.0\n2020-01-01T00:00Z,0.06,\n"
        "2020-01-01T00:00Z,0.07,999\n2020-01-01T00:00Z,0.08,99.00\n"
        "2020-01-01T00:00Z,0.09,NaN\n"
    )
    with pytest.warns(ReadWarning, match="2 empty or NaN"):
        ds = eio.read_csv(p)
    assert ds.attrs["missing_values_replaced"] == 2
    # a CSV documents no numeric sentinel: 999 and 99.00 are data
    np.testing.assert_array_equal(ds.efth.values[0], [1.0, np.nan, 999.0, 99.0, np.nan])


def test_csv_time_zone(tmp_path):
    body = "".join(f"{{t}},{f:.2f},1.0\n" for f in (0.05, 0.06, 0.07))
    p = tmp_path / "naive.csv"
    p.write_text("time,frequency,density\n" + body.format(t="2020-01-01T00:00"))
    naive = eio.read_spectra(p)
    assert naive.attrs["time_zone"] == "unknown"
    assert str(naive.time.values[0])[:16] == "2020-01-01T00:00"
    local = eio.read_spectra(p, timezone="UTC-04:00")
    assert local.attrs["time_zone"] == "UTC" and local.attrs["source_time_zone"] == "UTC-04:00"
    assert str(local.time.values[0])[:16] == "2020-01-01T04:00"
    halifax = eio.read_spectra(p, timezone="America/Halifax")  # AST in January
    np.testing.assert_array_equal(halifax.time.values, local.time.values)
    p.write_text("time,frequency,density\n" + body.format(t="2020-01-01T01:00+01:00"))
    offset = eio.read_spectra(p)
    assert offset.attrs["time_zone"] == "UTC" and "offsets" in offset.attrs["time_zone_method"]
    assert str(offset.time.values[0])[:16] == "2020-01-01T00:00"
    with pytest.raises(ReadError, match="disagrees with the file"):
        eio.read_spectra(p, timezone="UTC-04:00")
    mixed = tmp_path / "mixed.csv"
    mixed.write_text("time,frequency,density\n2020-01-01T00:00Z,0.05,1\n2020-01-01T00:00,0.06,1\n")
    with pytest.raises(ReadError, match="line 3: time '2020-01-01T00:00' has no UTC offset"):
        eio.read_spectra(mixed)
    with pytest.raises(ReadError, match="ambiguous.*'UTC-04:00'"):
        eio.read_spectra(tmp_path / "naive.csv", timezone="AST")
    with pytest.raises(ReadError, match="unknown zone 'Mars/Olympus'"):
        eio.read_spectra(tmp_path / "naive.csv", timezone="Mars/Olympus")


@pytest.mark.parametrize(
    ("name", "fmt"),
    [
        ("ndbc_swden_data.txt", "ndbc_swden"),
        ("41010.data_spec", "ndbc_realtime"),
        ("42098w9999.nc", "ndbc_netcdf"),
        ("067.20201225_1200.20201225_1600.nc", "cdip"),
        ("cdip.036.c1.20200210.180000_first10days.nc", "cdip"),
        ("2019-01-17_Long_Beach.txt", "cmar"),
        ("Sig1000_tidal.nc", "adcp_netcdf"),
        ("RDI_test01.000", "trdi_pd0"),
        ("AWAC_test01_first450kB.wpr", "nortek_awac"),
    ],
)
def test_detection_uses_content_not_name(tmp_path, name, fmt):
    p = tmp_path / "misleading_name.csv"
    shutil.copy(SAMPLE / name, p)
    assert eio.sniff(p) == fmt


def test_unknown_format_lists_known_formats(tmp_path):
    p = tmp_path / "notes.txt"
    p.write_text("Some notes about the buoy\nnothing numeric here\n")
    with pytest.raises(ReadError, match="known formats") as exc:
        eio.read_spectra(p)
    for fmt in eio.SPECTRA_FORMATS:
        assert fmt in str(exc.value)
    b = tmp_path / "blob.bin"
    b.write_bytes(bytes(range(256)) * 8)
    with pytest.raises(ReadError, match="known formats"):
        eio.read_adcp(b)


def test_wrong_family_is_explained():
    with pytest.raises(ReadError, match="read_adcp"):
        eio.read_spectra(SAMPLE / "2019-01-17_Long_Beach.txt")
    with pytest.raises(ReadError, match="read_spectra"):
        eio.read_adcp(SAMPLE / "ndbc_swden_data.txt")
    with pytest.raises(ReadError, match="no such file"):
        eio.read_spectra(SAMPLE / "does_not_exist.txt")


CSV_HEAD = "time,frequency,density,a1,b1,a2,b2"


def test_csv_moment_columns(tmp_path):
    p = tmp_path / "s.csv"
    rows = [CSV_HEAD]
    for t in ("2020-01-01T00:00Z", "2020-01-01T01:00Z"):
        for f, (a1, b1) in zip((0.1, 0.2), ((0.5, -0.2), (0.1, 0.3)), strict=True):
            rows.append(f"{t},{f},1.0,{a1},{b1},0.2,")
    p.write_text("\n".join(rows) + "\n")
    with pytest.warns(ReadWarning, match="4 empty or NaN directional moment"):
        ds = eio.read_spectra(p)
    assert ds["a1"].values.tolist() == [[0.5, 0.1], [0.5, 0.1]]
    assert ds["b1"].values.tolist() == [[-0.2, 0.3], [-0.2, 0.3]]
    assert np.isnan(ds["b2"].values).all()
    assert ds["a1"].attrs["direction_convention"] == "nautical_coming_from"
    p.write_text("time,frequency,density,a1\n2020-01-01T00:00Z,0.1,1.0,0.5\n")
    with pytest.raises(ReadError, match="a1 column but no b1"):
        eio.read_spectra(p)
    p.write_text(CSV_HEAD + "\n2020-01-01T00:00Z,0.1,1.0,0.5,0.1,1.5,0.0\n")
    with pytest.raises(ReadError, match=r"line 2: a2: a directional moment must lie in -1...1"):
        eio.read_spectra(p)
    # without the columns: no moments
    p.write_text("time,frequency,density\n2020-01-01T00:00Z,0.1,1.0\n2020-01-01T00:00Z,0.2,1\n")
    assert "a1" not in eio.read_spectra(p)
