"""The NDBC historical spectra reader (io.ndbc_historical): sample, variants, bad input."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning
from support.text_lines import file_lines

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
SWDEN = SAMPLE / "ndbc_swden_data.txt"


def test_swden_real_file():
    ds = eio.read_spectra(SWDEN)
    assert ds.attrs["source_format"] == "ndbc_swden"
    assert ds["efth"].dims == ("time", "freq")
    assert ds.sizes == {"time": 743, "freq": 47}
    assert str(ds.time.values[0])[:16] == "2018-01-01T00:40"
    assert str(ds.time.values[-1])[:16] == "2018-01-31T23:40"
    assert ds.freq.values[0] == pytest.approx(0.02)
    assert ds.freq.values[-1] == pytest.approx(0.485)
    assert np.all(np.diff(ds.time.values) > np.timedelta64(0))
    assert ds["efth"].attrs["units"] == "m2 Hz-1"
    assert ds["freq"].attrs["units"] == "Hz"
    assert ds["efth"].attrs["standard_name"] == "sea_surface_wave_variance_spectral_density"
    # first record, third band, straight from the text
    assert float(ds.efth[0, 5]) == pytest.approx(0.03)
    hm0 = eio.hm0(ds)
    assert float(hm0.median()) == pytest.approx(3.23, abs=0.01)  # field-data README check
    assert float(hm0.max()) == pytest.approx(10.44, abs=0.01)


def test_swden_gzip_and_header_variants(tmp_path):
    ref = eio.read_ndbc_swden(SWDEN)
    gz = tmp_path / "station.txt.gz"
    with open(SWDEN, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    ds = eio.read_spectra(gz)
    np.testing.assert_array_equal(ds.efth.values, ref.efth.values)

    lines = file_lines(SWDEN)
    freqs = lines[0].split()[5:]
    # 2-digit year, no minute column (pre-1999 layout)
    old = ["YY MM DD hh " + " ".join(freqs)]
    old += [" ".join([ln.split()[0][2:], *ln.split()[1:4], *ln.split()[5:]]) for ln in lines[1:]]
    p2 = tmp_path / "old.txt"
    p2.write_text("\n".join(old) + "\n")
    ds2 = eio.read_spectra(p2)
    np.testing.assert_array_equal(ds2.efth.values, ref.efth.values)
    np.testing.assert_array_equal(ds2.time.values, ref.time.values - np.timedelta64(40, "m"))
    # 4-digit year with minutes but no '#'
    p3 = tmp_path / "mid.txt"
    p3.write_text("\n".join(["YYYY MM DD hh mm " + " ".join(freqs), *lines[1:]]) + "\n")
    ds3 = eio.read_spectra(p3)
    np.testing.assert_array_equal(ds3.time.values, ref.time.values)


def test_swden_missing_values_counted(tmp_path):
    lines = file_lines(SWDEN)
    parts = lines[3].split()
    # 999.00 (and 999 in older files) is NDBC's missing density; 99.00 m²/Hz is a
    # real (storm) value and is kept
    parts[10], parts[11], parts[12] = "999.00", "99.00", "999"
    lines[3] = " ".join(parts)
    p = tmp_path / "m.txt"
    p.write_text("\n".join(lines) + "\n")
    with pytest.warns(ReadWarning, match="2 missing"):
        ds = eio.read_spectra(p)
    assert ds.attrs["missing_values_replaced"] == 2
    assert int(ds.efth.isnull().sum()) == 2
    assert np.isnan(ds.efth.values[2, [5, 7]]).all()
    assert float(ds.efth.values[2, 6]) == 99.0


def test_swden_truncated_last_line_warns(tmp_path):
    text = SWDEN.read_text()
    p = tmp_path / "t.txt"
    p.write_text(text[: len(text) - 200])
    with pytest.warns(ReadWarning, match="1 record dropped"):
        ds = eio.read_spectra(p)
    assert ds.sizes["time"] == 742
    assert ds.attrs["records_skipped"] == 1


@pytest.mark.parametrize(
    ("mangle", "match"),
    [
        (
            lambda ls: ls[:5] + [" ".join(ls[5].split()[:-3])] + ls[6:],
            r"line 6: expected 52 columns",
        ),
        (lambda ls: ls[:8] + [ls[8].replace("0.00", "abc", 1)] + ls[9:], r"line 9: .*'abc'"),
        (lambda ls: [ls[0].replace(".0325", ".0100")] + ls[1:], r"line 1: .*strictly increasing"),
        (lambda ls: ["hello world"] + ls[1:], r"line 1"),
        (lambda ls: ls[:1], r"no data records"),
        (
            lambda ls: ls[:3] + [ls[3].replace("2018 01", "2018 13", 1)] + ls[4:],
            r"line 4: invalid date",
        ),
    ],
    ids=[
        "wrong-columns",
        "text-in-number",
        "non-increasing-freq",
        "bad-header",
        "header-only",
        "bad-month",
    ],
)
def test_swden_bad_input_names_file_and_line(tmp_path, mangle, match):
    p = tmp_path / "bad.txt"
    p.write_text("\n".join(mangle(file_lines(SWDEN))) + "\n")
    with pytest.raises(ReadError, match=match) as exc:
        eio.read_ndbc_swden(p)
    assert str(p) in str(exc.value)
