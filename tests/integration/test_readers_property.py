"""Property tests: mangled versions of the real files never crash a reader.

Every reader must either return a Dataset or raise :class:`estuarywaves.io.ReadError`
(warnings allowed); any other exception is a bug.
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import estuarywaves.io as eio
from estuarywaves.io import ReadError
from support.cdip_layouts import write_flat_cdip

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
SETTINGS = settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def _head(name: str, n_lines: int) -> bytes:
    lines = (SAMPLE / name).read_bytes().splitlines(keepends=True)
    return b"".join(lines[:n_lines])


TEXT = {
    "swden": _head("ndbc_swden_data.txt", 25),
    "realtime": _head("41010.data_spec", 12),
    "cmar": _head("2019-01-17_Long_Beach.txt", 3 + 3 * 12),
}
CSV = b"time,frequency,density\n" + b"".join(
    f"2020-01-01T0{h}:00,{f / 100:.2f},{(f * h) % 7 / 3:.3f}\n".encode()
    for h in range(3)
    for f in range(3, 15)
)
TEXT["csv"] = CSV

junk = st.sampled_from(
    [
        b"",
        b"abc",
        b"NaN",
        b"nan",
        b"-",
        b"999",
        b"1e400",
        b"\x00",
        b"\xff\xfe",
        b",",
        b" ",
        b"(",
        b")",
        b"#",
        b"\n",
        b"1.5.6",
        b"-999.99",
        b"inf",
        b"99.00",
    ]
)


@st.composite
def mangled(draw, data: bytes) -> bytes:
    lines = data.splitlines(keepends=True)
    for _ in range(draw(st.integers(1, 3))):
        op = draw(st.sampled_from(["truncate", "drop", "dup", "swap", "token", "insert", "bytes"]))
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        if op == "truncate":
            blob = b"".join(lines)
            blob = blob[: draw(st.integers(0, len(blob)))]
            lines = blob.splitlines(keepends=True)
        elif op == "drop":
            del lines[i]
        elif op == "dup":
            lines.insert(i, lines[i])
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "token":
            sep = b"," if b"," in lines[i] else b" "
            toks = lines[i].rstrip(b"\n").split(sep)
            k = draw(st.integers(0, len(toks) - 1))
            toks[k] = draw(junk | st.binary(max_size=6))
            lines[i] = sep.join(toks) + b"\n"
        elif op == "insert":
            lines.insert(i, draw(st.binary(max_size=40)) + b"\n")
        else:
            pos = draw(st.integers(0, max(0, len(lines[i]) - 1)))
            lines[i] = lines[i][:pos] + draw(junk) + lines[i][pos + 1 :]
    return b"".join(lines)


def _check(reader, path: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            out = reader(path)
        except ReadError as exc:
            assert str(path) in str(exc)
            return
    assert isinstance(out, xr.Dataset)


READERS = {
    "swden": [eio.read_spectra, eio.read_ndbc_swden],
    "realtime": [eio.read_spectra, eio.read_ndbc_realtime],
    "csv": [eio.read_spectra, eio.read_csv],
    "cmar": [lambda p: eio.read_adcp(p, instrument_height=0.5, first_bin_range=1.0, bin_size=1.0)],
}


@pytest.mark.parametrize("kind", list(TEXT))
def test_mangled_text_files_never_crash(kind):
    @SETTINGS
    @given(blob=mangled(TEXT[kind]))
    def run(blob: bytes) -> None:
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "41010.data_spec" if kind == "realtime" else Path(d) / "f.txt"
            p.write_bytes(blob)
            for reader in READERS[kind]:
                _check(reader, p)

    run()


def test_mangled_companion_file_never_crashes():
    comp = _head("41010.swdir", 12)

    @settings(max_examples=30, deadline=None)
    @given(blob=mangled(comp))
    def run(blob: bytes) -> None:
        with tempfile.TemporaryDirectory() as d:
            spec = Path(d) / "41010.data_spec"
            spec.write_bytes(TEXT["realtime"])
            (Path(d) / "41010.swdir").write_bytes(blob)
            _check(eio.read_ndbc_realtime, spec)

    run()


@pytest.mark.parametrize(
    "name",
    ["42098w9999.nc", "067.20201225_1200.20201225_1600.nc", "Sig1000_tidal.nc", "RDI_test01.000"],
)
def test_truncated_binary_files_never_crash(name):
    data = (SAMPLE / name).read_bytes()
    reader = eio.read_adcp if name in ("Sig1000_tidal.nc", "RDI_test01.000") else eio.read_spectra
    if name.endswith(".000"):
        pytest.importorskip("mhkit")

    @settings(max_examples=15, deadline=None)
    @given(cut=st.integers(0, len(data) - 1))
    def run(cut: int) -> None:
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / name
            p.write_bytes(data[:cut])
            _check(reader, p)

    run()


def test_gzip_truncated(tmp_path):
    import gzip

    blob = gzip.compress(TEXT["swden"])
    p = tmp_path / "x.txt.gz"
    p.write_bytes(blob[: len(blob) // 2])
    with pytest.raises(ReadError, match="gzip"):
        eio.read_spectra(p)
    shutil.copy(SAMPLE / "ndbc_swden_data.txt", tmp_path / "ok.txt")


@pytest.mark.parametrize(
    "name", ["067.20201225_1200.20201225_1600.nc",
             "clallam.spotter-pos-400ms.a1.20210903.160801_first1h.nc"])
def test_truncated_elevation_records_never_crash(name):
    """A cut netCDF elevation record is read whole or refused with a ReadError naming it."""
    _cut_and_read((SAMPLE / name).read_bytes(), name)


def _other_layouts(folder: Path) -> list[Path]:
    """The 067 displacements in CDIP's flat archive layout, and a CF laser record."""
    import pandas as pd

    flat = folder / "067p1_d01.nc"
    write_flat_cdip(SAMPLE / "067.20201225_1200.20201225_1600.nc", flat)
    laser = folder / "laser.nc"
    t = pd.date_range("2022-01-01", periods=4000, freq="250ms")
    xr.Dataset({"eta": ("time", np.sin(np.arange(4000) / 7.0), {"units": "m"})},
               coords={"time": t}).to_netcdf(laser)
    return [flat, laser]


def test_truncated_records_of_other_layouts_never_crash(tmp_path):
    """Cut CDIP flat-layout and CF netCDF records: read whole or one ReadError naming them."""
    for path in _other_layouts(tmp_path):
        _cut_and_read(path.read_bytes(), path.name)


def _cut_and_read(data: bytes, name: str) -> None:
    """Twelve cuts of ``data``, each written as ``name`` and read (:func:`_check`)."""

    @settings(max_examples=12, deadline=None)
    @given(cut=st.integers(0, len(data) - 1))
    def run(cut: int) -> None:
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / name
            p.write_bytes(data[:cut])
            _check(eio.read_elevation, p)

    run()


def test_elevation_record_without_its_variables_is_one_error(tmp_path):
    """A Spotter file whose ``z`` is gone, or whose ``z`` is text, names the file and variable."""
    src = SAMPLE / "clallam.spotter-pos-400ms.a1.20210903.160801_first1h.nc"
    ds = xr.load_dataset(src)
    ds.drop_vars(["z", "qc_z"]).to_netcdf(tmp_path / "no_z.nc")
    with pytest.raises(ReadError, match="no_z.nc"):
        eio.read_elevation(tmp_path / "no_z.nc")
    bad = ds.copy()
    bad["z"] = ("time", np.array(["x"] * ds.sizes["time"], dtype=object))
    bad.to_netcdf(tmp_path / "text_z.nc")
    with pytest.raises(ReadError, match="text_z.nc"):
        eio.read_elevation(tmp_path / "text_z.nc")
