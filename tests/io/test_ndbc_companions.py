"""NDBC directional companions (io.ndbc_companions): found, scaled, checked, made moments."""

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
from support.ndbc_moments import MOMENTS, ndbc_quadrature_moments

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
REALTIME = SAMPLE / "41010.data_spec"
HIST = {k: SAMPLE / f"41010{k}2019part.txt.gz" for k in "wdijk"}


def _gz_lines(path: Path) -> list[str]:
    return gzip.decompress(path.read_bytes()).decode().splitlines()


def _write_gz(path: Path, lines: list[str]) -> None:
    path.write_bytes(gzip.compress(("\n".join(lines) + "\n").encode()))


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
    q = ndbc_quadrature_moments(ds["dir"].values[ok], ds["r1"].values[ok],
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


def test_companion_file_is_not_a_spectrum():
    with pytest.raises(ReadError, match="companion"):
        eio.read_spectra(SAMPLE / "41010.swdir")
    da = eio.read_ndbc_directional_companion(SAMPLE / "41010.swr1")
    assert da.name == "r1" and da.sizes["time"] == 149


def test_ndbc_moments_from_the_coming_from_angles():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(SAMPLE / "41010.data_spec")
    a1 = np.deg2rad(ds["dir"].values)
    a2 = np.deg2rad(ds["dir2"].values)
    r1, r2 = ds["r1"].values, ds["r2"].values
    ok = np.isfinite(a1) & np.isfinite(r1) & np.isfinite(a2) & np.isfinite(r2)
    # real angles all round the compass, not only the cardinal points
    assert np.ptp(np.degrees(a1[ok])) > 90
    np.testing.assert_allclose(ds["a1"].values[ok], (r1 * np.cos(a1))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["b1"].values[ok], (r1 * np.sin(a1))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["a2"].values[ok], (r2 * np.cos(2 * a2))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["b2"].values[ok], (r2 * np.sin(2 * a2))[ok], atol=1e-12)
