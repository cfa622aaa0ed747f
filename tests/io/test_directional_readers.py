"""Readers keep the directional information: CDIP moments, NDBC companions, CSV columns.

Expected numbers are read off the sample files' text (quoted) or computed from
the formats' documented definitions by an independent route (quadrature of
NDBC's D(α), CDIP's own MeanDirection and Spread).
"""

from __future__ import annotations

import gzip
import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning
from estuarywaves.seas import spreading as sp

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
REALTIME = SAMPLE / "41010.data_spec"
HIST = {k: SAMPLE / f"41010{k}2019part.txt.gz" for k in "wdijk"}
CDIP_067 = SAMPLE / "067.20201225_1200.20201225_1600.nc"
NDBC_NC = SAMPLE / "42098w9999.nc"
MOMENTS = ("a1", "b1", "a2", "b2")


def _gz_lines(path: Path) -> list[str]:
    return gzip.decompress(path.read_bytes()).decode().splitlines()


def _write_gz(path: Path, lines: list[str]) -> None:
    path.write_bytes(gzip.compress(("\n".join(lines) + "\n").encode()))


def _ndbc_quadrature_moments(alpha1, r1, alpha2, r2):
    """Moments of NDBC's D(α) = (1/π)[1/2 + r1 cos(α−α1) + r2 cos 2(α−α2)], by quadrature."""
    a = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    d = (0.5 + r1[..., None] * np.cos(a - np.deg2rad(alpha1)[..., None])
         + r2[..., None] * np.cos(2 * (a - np.deg2rad(alpha2)[..., None]))) / np.pi
    return np.array(sp.moments(a, d))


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


def test_realtime_moments_from_companions():
    ds = eio.read_spectra(REALTIME)
    for v in MOMENTS:
        assert ds[v].dims == ("time", "freq")
    # newest record (line 2 of each file), band 7 (0.063 Hz): swdir 36.0, swdir2 32.0,
    # swr1 0.37, swr2 0.50
    a = np.deg2rad(36.0)
    assert float(ds["a1"][-1, 6]) == pytest.approx(0.37 * np.cos(a))
    assert float(ds["b1"][-1, 6]) == pytest.approx(0.37 * np.sin(a))
    assert float(ds["a2"][-1, 6]) == pytest.approx(0.50 * np.cos(2 * np.deg2rad(32.0)))
    assert float(ds["b2"][-1, 6]) == pytest.approx(0.50 * np.sin(2 * np.deg2rad(32.0)))
    # the derivation equals the moments of NDBC's documented D(α), by quadrature
    ok = np.isfinite(ds["r2"].values) & np.isfinite(ds["r1"].values)
    q = _ndbc_quadrature_moments(ds["dir"].values[ok], ds["r1"].values[ok],
                                 ds["dir2"].values[ok], ds["r2"].values[ok])
    got = np.array([ds[v].values[ok] for v in MOMENTS])
    assert np.max(np.abs(got - q)) < 1e-12
    # missing directions (999.0) give missing moments
    assert np.isnan(ds["a1"].values[-1, :6]).all()


def test_historical_companions_found_by_name_and_scaled():
    ds = eio.read_spectra(HIST["w"])
    assert ds.attrs["source_format"] == "ndbc_swden"
    assert ds.sizes == {"time": 99, "freq": 47}
    for v in ("dir", "dir2", "r1", "r2", *MOMENTS):
        assert ds[v].dims == ("time", "freq")
    # first record, first band (0.0200 Hz): d 136, i 146, j 59, k 94 (hundredths)
    assert float(ds["dir"][0, 0]) == 136.0 and float(ds["dir2"][0, 0]) == 146.0
    assert float(ds["r1"][0, 0]) == pytest.approx(0.59)
    assert float(ds["r2"][0, 0]) == pytest.approx(0.94)
    assert float(ds["a2"][0, 0]) == pytest.approx(0.94 * np.cos(np.deg2rad(292.0)))
    assert np.nanmax(ds["r1"]) <= 1 and np.nanmin(ds["r1"]) >= 0
    assert ds.attrs["r1_source_file"] == str(HIST["j"])
    assert "hundredths" in ds["r1"].attrs["comment"]


def test_companion_files_are_not_spectra():
    with pytest.raises(ReadError, match="companion"):
        eio.read_spectra(HIST["j"])
    da = eio.read_ndbc_directional_companion(HIST["k"])
    assert da.name == "r2" and float(da[0, 0]) == pytest.approx(0.94)


def test_missing_companions_give_a_non_directional_dataset(tmp_path):
    p = tmp_path / HIST["w"].name
    shutil.copy(HIST["w"], p)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ds = eio.read_spectra(p)
    assert not any(v in ds for v in ("dir", "r1", *MOMENTS))
    # only α1 and r1: the first pair of moments, not the second
    shutil.copy(HIST["d"], tmp_path / HIST["d"].name)
    shutil.copy(HIST["j"], tmp_path / HIST["j"].name)
    ds = eio.read_spectra(p)
    assert "a1" in ds and "b1" in ds and "a2" not in ds and "dir2" not in ds
    assert eio.read_ndbc_swden(HIST["w"], companions=False).data_vars.keys() == {"efth"}


def test_explicit_companions(tmp_path):
    names = {"alpha1": "a.txt.gz", "alpha2": "b.txt.gz", "r1": "c.txt.gz", "r2": "d.txt.gz"}
    for kind, letter in zip(names, "dijk", strict=True):
        shutil.copy(HIST[letter], tmp_path / names[kind])
    spec = tmp_path / "spectrum.txt.gz"
    shutil.copy(HIST["w"], spec)
    ds = eio.read_ndbc_swden(spec, companions={k: tmp_path / v for k, v in names.items()})
    ref = eio.read_spectra(HIST["w"])
    for v in MOMENTS:
        assert np.array_equal(ds[v].values, ref[v].values, equal_nan=True)
    with pytest.raises(ReadError, match="unknown kind 'alpha3'"):
        eio.read_ndbc_swden(spec, companions={"alpha3": spec})
    with pytest.raises(ReadError, match="does not exist"):
        eio.read_ndbc_swden(spec, companions={"r1": tmp_path / "none.txt"})


def _hist_copy(tmp_path: Path) -> dict[str, Path]:
    out = {}
    for k, p in HIST.items():
        out[k] = tmp_path / p.name
        shutil.copy(p, out[k])
    return out


def test_companion_with_other_times_is_an_error(tmp_path):
    files = _hist_copy(tmp_path)
    lines = _gz_lines(files["j"])
    del lines[5]  # the record of 2019-02-06 04:40
    _write_gz(files["j"], lines)
    with pytest.raises(ReadError, match="times differ") as exc:
        eio.read_spectra(files["w"])
    msg = str(exc.value)
    assert str(files["j"]) in msg and str(files["w"]) in msg
    assert "1 time(s) only in the spectrum (first 2019-02-06T04:40)" in msg
    assert "companions=False" in msg


def test_companion_with_other_frequencies_is_an_error(tmp_path):
    files = _hist_copy(tmp_path)
    lines = _gz_lines(files["d"])
    lines[0] = lines[0].replace(".4850", ".4900")
    _write_gz(files["d"], lines)
    with pytest.raises(ReadError, match="frequencies") as exc:
        eio.read_spectra(files["w"])
    assert str(files["d"]) in str(exc.value)


def test_realtime_companion_mismatch_and_garbage(tmp_path):
    for name in ("data_spec", "swdir", "swdir2", "swr1", "swr2"):
        shutil.copy(SAMPLE / f"41010.{name}", tmp_path / f"41010.{name}")
    spec = tmp_path / "41010.data_spec"
    lines = (tmp_path / "41010.swr2").read_text().splitlines()
    (tmp_path / "41010.swr2").write_text("\n".join(lines[:-1]) + "\n")
    with pytest.raises(ReadError, match="times differ") as exc:
        eio.read_spectra(spec)
    assert "41010.swr2" in str(exc.value)
    (tmp_path / "41010.swr2").write_text("\n".join(lines) + "\n")
    lines = (tmp_path / "41010.swdir").read_text().splitlines()
    lines[3] = lines[3].replace("(0.038)", "(0.038", 1)
    (tmp_path / "41010.swdir").write_text("\n".join(lines) + "\n")
    with pytest.raises(ReadError, match="companion cannot be read") as exc:
        eio.read_spectra(spec)
    assert "41010.swdir, line 4" in str(exc.value)


def test_out_of_range_r_is_counted(tmp_path):
    files = _hist_copy(tmp_path)
    lines = _gz_lines(files["j"])
    parts = lines[1].split()
    parts[5] = "150"  # r1 = 1.5 after scaling: impossible
    lines[1] = " ".join(parts)
    _write_gz(files["j"], lines)
    with pytest.warns(ReadWarning, match="1 value"):
        ds = eio.read_spectra(files["w"])
    assert np.isnan(ds["r1"][0, 0]) and np.isnan(ds["a1"][0, 0])
    assert ds.attrs["missing_values_replaced"] == 1


def test_ndbc_netcdf_moments():
    ds = eio.read_spectra(NDBC_NC)
    ok = np.isfinite(ds["r2"].values) & np.isfinite(ds["dir2"].values)
    q = _ndbc_quadrature_moments(ds["dir"].values[ok], ds["r1"].values[ok],
                                 ds["dir2"].values[ok], ds["r2"].values[ok])
    assert np.max(np.abs(np.array([ds[v].values[ok] for v in MOMENTS]) - q)) < 1e-12
    raw = xr.open_dataset(NDBC_NC)
    assert ds["r1"].values == pytest.approx(
        raw["wave_spectrum_r1"].values[..., 0, 0], nan_ok=True
    )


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


def test_own_netcdf_keeps_moments_and_reads_2d(tmp_path):
    ds = eio.read_spectra(REALTIME)
    p = tmp_path / "out.nc"
    ds.to_netcdf(p)
    back = eio.read_spectra(p)
    for v in ("dir2", "r1", "r2", *MOMENTS):
        assert np.array_equal(back[v].values, ds[v].values, equal_nan=True)
    # a wavespectra-style efth(time, freq, dir) file: integrated into efth and moments
    cdip = eio.read_spectra(CDIP_067)
    two = sp.to_2d(cdip[["efth", *MOMENTS]], np.arange(0.0, 360.0, 1.0))
    p2 = tmp_path / "two.nc"
    two.to_netcdf(p2)
    one = eio.read_spectra(p2)
    assert one["efth"].values == pytest.approx(cdip["efth"].values, rel=1e-10)
    assert np.max(np.abs(one["a1"].values - cdip["a1"].values)) < 1e-4


@settings(max_examples=25, deadline=None)
@given(
    line=st.integers(0, 12),
    token=st.integers(0, 30),
    junk=st.sampled_from(["", "abc", "NaN", "999", "-5", "1e400", "(", "#", "150", "3.5.1"]),
    drop=st.booleans(),
)
def test_mangled_historical_companion_never_crashes(line, token, junk, drop):
    lines = _gz_lines(HIST["j"])[:13]
    if drop:
        del lines[line]
    else:
        parts = lines[line].split()
        parts[min(token, len(parts) - 1)] = junk
        lines[line] = " ".join(parts)
    with tempfile.TemporaryDirectory() as d:
        spec = Path(d) / HIST["w"].name
        _write_gz(spec, _gz_lines(HIST["w"])[:13])
        _write_gz(Path(d) / HIST["j"].name, lines)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                out = eio.read_spectra(spec)
            except ReadError as exc:
                assert str(spec) in str(exc)
                return
        assert isinstance(out, xr.Dataset) and "r1" in out
