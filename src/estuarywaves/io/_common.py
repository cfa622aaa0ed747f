"""Shared pieces of the readers: the error class, file access, dataset builders.

Readers never import the wave engine; they only build xarray objects.
"""

from __future__ import annotations

import gzip
import os
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from estuarywaves.runtime.errors import DataError, EstuaryWavesWarning

__all__ = [
    "ReadError",
    "MissingUnitError",
    "ReadWarning",
    "open_text",
    "read_head",
    "is_gzip",
    "spectra_dataset",
    "count_missing",
    "band_widths",
    "hm0",
    "MOMENT_NAMES",
    "moments_from_polar",
    "moment_variables",
    "check_unit_interval",
]

#: "No data" sentinels of NDBC spectral density files (``999.00``; ``999`` in
#: older files).  Each reader applies only the sentinels its format documents,
#: per variable: a value such as 99.00 m²/Hz is a real (storm) density here.
NDBC_DENSITY_SENTINELS: tuple[float, ...] = (999.0,)

PathLike = str | os.PathLike[str]


class ReadError(DataError):
    """A file could not be read: it names the file, the line or variable, and what was expected.

    Attributes
    ----------
    path : str
        The file.
    line : int or None
        1-based line number in the (decompressed) text, when the problem is on a line.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> try:
    ...     ew.read_spectra(sample_data / "README.md")
    ... except ew.ReadError as err:
    ...     print(err.path.endswith("README.md"), err.line, isinstance(err, ValueError))
    True None True
    """

    def __init__(self, path: PathLike, message: str, line: int | None = None) -> None:
        self.path = str(path)
        self.line = line
        where = f"{self.path}, line {line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")


class MissingUnitError(ReadError):
    """An elevation record that does not state its length unit.

    ``what`` says where the unit was looked for; the message asks for the
    reader's ``units=`` keyword (a command line names its own option instead).
    """

    def __init__(self, path: PathLike, what: str, line: int | None = None) -> None:
        self.what = what
        super().__init__(path, f"{what}: give units='m' (or cm, mm, ft)", line)


class WrongKindError(ReadError):
    """The file is readable, but by the other reader (an ADCP file given as spectra).

    Attributes
    ----------
    kind : {"adcp", "spectra"}
        What the file is.
    what : str
        The file's kind and format in words, e.g. "an ADCP file (CMAR text export)".
    """

    def __init__(self, path: PathLike, kind: str, description: str) -> None:
        self.kind = kind
        self.what = (f"{'an ADCP file' if kind == 'adcp' else 'a wave spectra file'} "
                     f"({description})")
        super().__init__(path, f"this is {self.what}; use estuarywaves.io.read_{kind}")


class ReadWarning(EstuaryWavesWarning):
    """Data were skipped or replaced while reading; the message says how many and why."""


def warn(path: PathLike, message: str) -> None:
    """Issue a :class:`ReadWarning` naming ``path``."""
    warnings.warn(f"{path}: {message}", ReadWarning, stacklevel=3)


def is_gzip(head: bytes) -> bool:
    """True if ``head`` starts with the gzip magic bytes ``1f 8b``."""
    return head[:2] == b"\x1f\x8b"


def read_head(path: PathLike, n: int = 4096) -> bytes:
    """First ``n`` bytes of ``path`` (decompressed when gzip), for format detection."""
    p = Path(path)
    if not p.is_file():
        raise ReadError(path, "no such file")
    with open(p, "rb") as fh:
        raw = fh.read(n)
    if is_gzip(raw):
        try:
            with gzip.open(p, "rb") as fh:
                return fh.read(n)
        except (OSError, EOFError) as exc:
            raise ReadError(path, f"corrupt gzip stream ({exc})") from exc
    return raw


def open_text(path: PathLike) -> list[str]:
    """All lines of a text file (gzip detected from its content), without line ends.

    Raises
    ------
    ReadError
        Missing file, corrupt gzip stream, or bytes that are not ASCII/UTF-8 text.
    """
    p = Path(path)
    if p.is_dir():
        raise ReadError(path, "is a directory, expected a data file")
    if not p.is_file():
        raise ReadError(path, "no such file")
    raw = p.read_bytes()
    if is_gzip(raw):
        try:
            raw = gzip.decompress(raw)
        except (OSError, EOFError) as exc:
            raise ReadError(path, f"corrupt or truncated gzip stream ({exc})") from exc
    try:
        text = raw.decode("utf-8-sig")  # a byte-order mark (from spreadsheets) is dropped
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ReadError(path, "not a text file (bytes that are not UTF-8)", line) from exc
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n") + 1
        raise ReadError(path, "not a text file (NUL byte)", line)
    return text.splitlines()


def count_missing(
    values: NDArray[np.float64], sentinels: tuple[float, ...]
) -> tuple[NDArray[np.float64], int]:
    """Replace the given sentinel values by NaN.

    Returns
    -------
    values : ndarray
        A float copy with the sentinels (and values beyond 1e30) set to NaN.
    n : int
        How many values were replaced (NaN already present are not counted).
    """
    out = np.array(values, dtype=float, copy=True)
    bad = np.zeros(out.shape, dtype=bool)
    for s in sentinels:
        bad |= np.isclose(out, s, rtol=0.0, atol=1e-6)
    bad |= np.abs(out) > 1e30
    bad &= ~np.isnan(out)
    out[bad] = np.nan
    return out, int(bad.sum())


def band_widths(freq: ArrayLike) -> NDArray[np.float64]:
    """Band widths (Hz) of centre frequencies ``freq`` by the midpoint rule.

    ``df_i = (f_{i+1} − f_{i−1}) / 2`` inside, ``f_1 − f_0`` and
    ``f_{n−1} − f_{n−2}`` at the ends, so that ``Σ df = f_{n−1} − f_0 + (Δf_first + Δf_last)/2``.
    """
    f = np.asarray(freq, dtype=float)
    if f.size < 2:
        return np.ones_like(f)
    edges = np.concatenate(
        [[f[0] - (f[1] - f[0]) / 2], (f[1:] + f[:-1]) / 2, [f[-1] + (f[-1] - f[-2]) / 2]]
    )
    return np.diff(edges)


def check_frequency_axis(path: PathLike, freq: NDArray[np.float64], where: str) -> None:
    """Check the frequency axis of a file, Hz: non-empty, finite, > 0, strictly increasing.

    Raises :class:`ReadError` naming ``path``, ``where`` and the first offending value.
    """
    if freq.size == 0:
        raise ReadError(path, f"{where}: no frequencies")
    if not np.all(np.isfinite(freq)) or np.any(freq <= 0):
        raise ReadError(path, f"{where}: frequencies must be finite and > 0 Hz")
    d = np.diff(freq)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        raise ReadError(
            path,
            f"{where}: frequencies must be strictly increasing; "
            f"{freq[i + 1]:g} Hz follows {freq[i]:g} Hz (position {i + 2})",
        )


def spectra_dataset(
    path: PathLike,
    time: ArrayLike,
    freq: ArrayLike,
    efth: ArrayLike,
    *,
    fmt: str,
    direction: ArrayLike | None = None,
    n_missing: int = 0,
    attrs: Mapping[str, object] | None = None,
    extra: Mapping[str, xr.DataArray] | None = None,
) -> xr.Dataset:
    """Build the common spectra Dataset.

    Parameters
    ----------
    path : path
        Source file (recorded in ``attrs["source_file"]``).
    time : array_like of datetime64, shape (nt,)
        Times, UTC when ``attrs["time_zone"] == "UTC"`` (see
        :mod:`estuarywaves.io.timezones`); sorted ascending here (and
        duplicates reported).
    freq : array_like, shape (nf,)
        Frequencies, Hz, strictly increasing.
    efth : array_like, shape (nt, nf)
        Variance density, m²/Hz; NaN where missing.
    fmt : str
        Format name, stored in ``attrs["source_format"]``.
    direction : array_like, shape (nt, nf), optional
        Mean wave direction per frequency, degrees clockwise from true north,
        the direction the waves come **from**.
    n_missing : int
        Number of missing-value sentinels replaced by NaN while reading.
    attrs : mapping, optional
        Station metadata and other global attributes.
    extra : mapping of DataArray, optional
        Further variables (e.g. the file's own ``hs``).

    Returns
    -------
    xarray.Dataset
        dims ``(time, freq)``; ``efth`` in m²/Hz, optional ``dir`` in degrees.
    """
    t = pd.to_datetime(np.asarray(time)).values.astype("datetime64[ns]")
    f = np.asarray(freq, dtype=float)
    e = np.asarray(efth, dtype=float)
    if e.shape != (t.size, f.size):
        raise ReadError(
            path, f"efth has shape {e.shape}, expected (time, freq) = {(t.size, f.size)}"
        )
    check_frequency_axis(path, f, "frequency axis")
    if t.size == 0:
        raise ReadError(path, "no spectra in file")
    if np.isnat(t).any():
        raise ReadError(path, f"{int(np.isnat(t).sum())} invalid time stamp(s)")
    order = np.argsort(t, kind="stable")
    dup = int(np.sum(np.diff(t[order]) == np.timedelta64(0, "ns")))
    if dup:
        warn(path, f"{dup} duplicated time stamp(s) kept as separate records")
    neg = np.nan_to_num(e, nan=0.0) < 0
    if neg.any():
        warn(path, f"{int(neg.sum())} negative spectral density value(s) set to NaN")
        e = np.where(neg, np.nan, e)
        n_missing += int(neg.sum())
    ds = xr.Dataset(coords={"time": t[order], "freq": f})
    ds = ds.assign_coords(
        df=(
            "freq",
            band_widths(f),
            {"units": "Hz", "long_name": "band width (midpoint rule on the centre frequencies)"},
        )
    )
    ds["freq"].attrs = {
        "units": "Hz",
        "standard_name": "sea_surface_wave_frequency",
        "long_name": "frequency",
    }
    ds["time"].attrs = {"standard_name": "time", "long_name": "time"}
    ds["efth"] = (("time", "freq"), e[order])
    ds["efth"].attrs = {
        "units": "m2 Hz-1",
        "standard_name": "sea_surface_wave_variance_spectral_density",
        "long_name": "variance density per Hz",
    }
    if direction is not None:
        d = np.asarray(direction, dtype=float)
        if d.shape != e.shape:
            raise ReadError(path, f"direction has shape {d.shape}, expected {e.shape}")
        d = np.where((d < -360) | (d > 720), np.nan, d)
        ds["dir"] = (("time", "freq"), np.mod(d[order], 360.0))
        ds["dir"].attrs = {
            "units": "degree",
            "standard_name": "sea_surface_wave_from_direction",
            "long_name": "mean wave direction per frequency (coming from, clockwise from true N)",
        }
    for name, da in (extra or {}).items():
        arr = np.asarray(da)
        if arr.shape[:1] == (t.size,):
            arr = arr[order]
        ds[name] = (da.dims, arr, dict(da.attrs))
    n_nan = int(np.isnan(ds["efth"].values).sum())
    ds.attrs = {
        "source_file": str(path),
        "source_format": fmt,
        "missing_values_replaced": int(n_missing),
        "efth_nan_count": n_nan,
        "Conventions": "CF-1.8",
        "time_zone": "unknown",
    }
    ds.attrs.update({k: v for k, v in (attrs or {}).items() if v is not None})
    if ds.attrs["time_zone"] == "UTC":
        ds["time"].attrs["long_name"] = "time (UTC)"
    return ds


def hm0(ds: xr.Dataset) -> xr.DataArray:
    """Spectral significant wave height ``Hm0 = 4 sqrt(Σ_f efth · df)`` (m), per time.

    NaN bins are skipped; a spectrum with no valid bin gives NaN.
    """
    e = ds["efth"]
    m0 = (e * ds["df"]).sum("freq", skipna=True).where(e.notnull().any("freq"))
    out = 4.0 * np.sqrt(m0)
    out.attrs = {
        "units": "m",
        "standard_name": "sea_surface_wave_significant_height",
        "long_name": "Hm0 = 4 sqrt(m0) from the spectrum",
    }
    return out.rename("hm0")


#: Names of the directional moments the spectra readers return.
MOMENT_NAMES: tuple[str, ...] = ("a1", "b1", "a2", "b2")

_MOMENT_LONG = {
    "a1": "directional moment a1 = integral of D(alpha) cos(alpha) dalpha",
    "b1": "directional moment b1 = integral of D(alpha) sin(alpha) dalpha",
    "a2": "directional moment a2 = integral of D(alpha) cos(2 alpha) dalpha",
    "b2": "directional moment b2 = integral of D(alpha) sin(2 alpha) dalpha",
}
MOMENT_CONVENTION = (
    "alpha is the direction the waves come from, clockwise from true north "
    "(nautical convention); D(alpha) is the directional distribution at this "
    "frequency, normalised to unit integral"
)


def moments_from_polar(
    alpha1: NDArray[np.float64] | None,
    r1: NDArray[np.float64] | None,
    alpha2: NDArray[np.float64] | None,
    r2: NDArray[np.float64] | None,
) -> dict[str, NDArray[np.float64]]:
    """Fourier moments of NDBC's polar form, in the nautical coming-from angle.

    NDBC gives ``D(α) = (1/π)[1/2 + r1 cos(α − α1) + r2 cos(2(α − α2))]`` with
    ``α``, ``α1``, ``α2`` the directions the waves come from, clockwise from
    north; its moments are ``a1 = r1 cos α1``, ``b1 = r1 sin α1``,
    ``a2 = r2 cos 2α2``, ``b2 = r2 sin 2α2``.  A pair whose direction or ``r``
    is missing gives no moments (the returned dict lacks them).

    Parameters
    ----------
    alpha1, alpha2 : ndarray or None
        Degrees.
    r1, r2 : ndarray or None
        Dimensionless, 0-1.
    """
    out: dict[str, NDArray[np.float64]] = {}
    if alpha1 is not None and r1 is not None:
        a = np.deg2rad(alpha1)
        out["a1"], out["b1"] = r1 * np.cos(a), r1 * np.sin(a)
    if alpha2 is not None and r2 is not None:
        a = np.deg2rad(alpha2)
        out["a2"], out["b2"] = r2 * np.cos(2 * a), r2 * np.sin(2 * a)
    return out


def moment_variables(
    values: Mapping[str, NDArray[np.float64]], source: str
) -> dict[str, xr.DataArray]:
    """``a1 … b2`` DataArrays ``(time, freq)`` with CF-style attributes; ``source`` says whence."""
    out: dict[str, xr.DataArray] = {}
    for name in MOMENT_NAMES:
        if name in values:
            out[name] = xr.DataArray(
                np.asarray(values[name], dtype=float),
                dims=("time", "freq"),
                attrs={
                    "units": "1",
                    "long_name": _MOMENT_LONG[name],
                    "comment": MOMENT_CONVENTION,
                    "direction_convention": "nautical_coming_from",
                    "source": source,
                },
            )
    return out


def check_unit_interval(
    path: PathLike, values: NDArray[np.float64], what: str
) -> tuple[NDArray[np.float64], int]:
    """Set values outside ``[0, 1]`` (r1, r2) to NaN, warn with their number, return the count."""
    bad = np.isfinite(values) & ((values < 0) | (values > 1))
    n = int(bad.sum())
    if n:
        warn(path, f"{what}: {n} value(s) outside 0-1 set to NaN")
    return np.where(bad, np.nan, values), n


#: ``attrs["frame_comment"]`` of a moored buoy's spectra (CF-style comment on ``attrs["frame"]``).
MOORED_FRAME_COMMENT = (
    "moored buoy: frequencies are absolute (Earth frame), omega_a = omega + k.U(0); "
    "map them to the surface-current frame with estuarywaves.fielddata.frames.intrinsic_spectrum"
)


def mark_moored(ds: xr.Dataset) -> xr.Dataset:
    """Record that a spectra Dataset comes from a moored buoy: ``attrs["frame"] = "earth"``.

    A moored buoy (CDIP, NDBC) measures absolute frequencies in the Earth
    frame; ``attrs["frame_comment"]`` says so in words.  The campaign
    configuration's ``[spectra] frame`` overrides it.
    """
    ds.attrs["frame"] = "earth"
    ds.attrs["frame_comment"] = MOORED_FRAME_COMMENT
    return ds
