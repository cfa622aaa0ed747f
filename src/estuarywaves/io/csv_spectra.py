"""Plain CSV spectra in long form: one row per (time, frequency, density).

The first non-comment line is a header naming the three columns (any order,
case-insensitive; extra columns are ignored):

* time: ``time``, ``datetime``, ``date`` — ISO 8601; with a UTC offset
  (``2020-01-01T00:00Z``, ``...+01:00``) on every time, or on none, in which
  case the zone must be given with ``timezone=`` (otherwise
  ``attrs["time_zone"]`` is ``"unknown"``);
* frequency: ``frequency``, ``freq``, ``f`` — Hz;
* density: ``density``, ``efth``, ``energy_density``, ``spectral_density``, ``s`` — m²/Hz.

Optional directional columns ``a1``, ``b1``, ``a2``, ``b2`` (each pair complete:
``a1`` with ``b1``, ``a2`` with ``b2``) hold the moments of the normalised
directional distribution at that frequency, ``a1 = ∫ D(α) cos α dα``,
``b1 = ∫ D sin α``, ``a2 = ∫ D cos 2α``, ``b2 = ∫ D sin 2α``, with ``α`` the
direction the waves come **from**, clockwise from true north (CDIP's
convention); they must lie in −1…1, and empty or ``NaN`` fields are missing
(counted).  They become ``a1 … b2(time, freq)``.

A name may carry its unit in brackets, ``frequency [Hz]``, ``density [m^2/Hz]``,
``time [UTC]``; another unit is an error.

Lines starting with ``#`` are comments.  Every time must list the same
strictly increasing frequencies; empty density fields and ``NaN`` are
missing (counted).  No numeric sentinel is applied: a CSV has no documented
one, and 99.00 or 999 m²/Hz may be real; negative densities become NaN
(counted, with a warning).
"""

from __future__ import annotations

import csv

import numpy as np
import pandas as pd
import xarray as xr

from estuarywaves.io._common import (
    MOMENT_NAMES,
    PathLike,
    ReadError,
    check_frequency_axis,
    moment_variables,
    open_text,
    spectra_dataset,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.timezones import apply_time_zone

__all__ = ["read_csv", "TIME_NAMES", "FREQ_NAMES", "DENSITY_NAMES"]

TIME_NAMES = ("time", "datetime", "date")
FREQ_NAMES = ("frequency", "freq", "f", "frequency_hz")
DENSITY_NAMES = ("density", "efth", "energy_density", "spectral_density", "s", "efth_m2_hz")


#: Units a header may name (``frequency [Hz]``, as ``estuarywaves read --csv`` writes).
UNITS = {"time": ("UTC",), "frequency": ("Hz",), "density": ("m^2/Hz", "m2/Hz", "m²/Hz")}


def _column(path: PathLike, header: list[str], names: tuple[str, ...], what: str, line: int) -> int:
    low = []
    for h in header:
        name, _, unit = h.strip().lower().partition(" [")
        low.append(name.strip())
        given = unit.rstrip("]").strip()
        if name.strip() in names and unit and given not in {u.lower() for u in UNITS[what]}:
            raise ReadError(path, f"column {h.strip()!r}: expected {what} in "
                            f"{' or '.join(UNITS[what])}", line)
    for n in names:
        if n in low:
            return low.index(n)
    raise ReadError(
        path, f"header has no {what} column: expected one of {', '.join(names)}, got {header}", line
    )


def _header_columns(
    path: PathLike, rows: list[tuple[int, str]]
) -> tuple[int, int, tuple[int, int, int], dict[str, int]]:
    """The header of a long-form spectra CSV: its line, width and the columns' indices.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of every non-blank, non-comment line; the first is the header.

    Returns
    -------
    hline : int
        Line number of the header.
    ncol : int
        Number of fields in the header.
    columns : (int, int, int)
        Indices of the time, frequency and density columns.
    imom : dict
        Index of each directional-moment column present (``a1``, ``b1``, ``a2``, ``b2``).

    Raises
    ------
    ReadError
        A required column is missing, or one moment of a pair is given without the other.
    """
    hline, htext = rows[0]
    header = next(csv.reader([htext]))
    it = _column(path, header, TIME_NAMES, "time", hline)
    ifr = _column(path, header, FREQ_NAMES, "frequency", hline)
    ide = _column(path, header, DENSITY_NAMES, "density", hline)
    low = [h.strip().lower() for h in header]
    imom = {name: low.index(name) for name in MOMENT_NAMES if name in low}
    for pair in (("a1", "b1"), ("a2", "b2")):
        if (pair[0] in imom) != (pair[1] in imom):
            have, lack = (pair[0], pair[1]) if pair[0] in imom else (pair[1], pair[0])
            raise ReadError(path, f"header has a {have} column but no {lack}: give both", hline)
    ncol = len(header)
    return hline, ncol, (it, ifr, ide), imom


def _data_rows(
    path: PathLike, rows: list[tuple[int, str]], ncol: int, columns: tuple[int, int, int],
    imom: dict[str, int],
) -> tuple[list[str], list[float], list[float], dict[str, list[float]], tuple[int, int]]:
    """The fields of every data row of a long-form spectra CSV, checked, in file order.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of every non-blank, non-comment line; the first is the header.
    ncol : int
        Fields per row.
    columns : (int, int, int)
        Indices of the time, frequency and density columns.
    imom : dict
        Index of each directional-moment column.

    Returns
    -------
    t_raw : list of str
        Time fields.
    f_val, e_val : list of float
        Frequency (Hz) and density (m²/Hz; NaN where empty).
    m_val : dict
        Values of each directional moment (NaN where empty).
    empty : (int, int)
        Counts of empty or NaN density fields and moment fields.

    Raises
    ------
    ReadError
        Wrong number of fields, text in a numeric field, or a moment outside -1…1.
    """
    m_val: dict[str, list[float]] = {name: [] for name in imom}
    n_moment_empty = 0
    t_raw: list[str] = []
    f_val: list[float] = []
    e_val: list[float] = []
    n_empty = 0
    it, ifr, ide = columns
    for ln, text in rows[1:]:
        fields = next(csv.reader([text]))
        if len(fields) != ncol:
            raise ReadError(path, f"expected {ncol} fields as in the header, got {len(fields)}", ln)
        try:
            f = float(fields[ifr])
        except ValueError:
            raise ReadError(
                path, f"frequency: expected a number, got {fields[ifr]!r}", ln
            ) from None
        dens = fields[ide].strip()
        if dens == "" or dens.lower() == "nan":
            e = np.nan
            n_empty += 1
        else:
            try:
                e = float(dens)
            except ValueError:
                raise ReadError(path, f"density: expected a number, got {dens!r}", ln) from None
        for name, k in imom.items():
            txt = fields[k].strip()
            if txt == "" or txt.lower() == "nan":
                m_val[name].append(np.nan)
                n_moment_empty += 1
                continue
            try:
                v = float(txt)
            except ValueError:
                raise ReadError(path, f"{name}: expected a number, got {txt!r}", ln) from None
            if not -1.0 <= v <= 1.0:
                raise ReadError(
                    path, f"{name}: a directional moment must lie in -1...1, got {txt!r}", ln
                )
            m_val[name].append(v)
        t_raw.append(fields[it].strip())
        f_val.append(f)
        e_val.append(e)
    return t_raw, f_val, e_val, m_val, (n_empty, n_moment_empty)


def _utc_times(
    path: PathLike, rows: list[tuple[int, str]], t_raw: list[str], timezone: str | None
) -> tuple[np.ndarray, dict]:
    """The rows' times as UTC ``datetime64[ns]``, with the time-zone attributes.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of the header and data rows.
    t_raw : list of str
        ISO 8601 time fields, one per data row.
    timezone : str or None
        Zone of times written without a UTC offset.

    Returns
    -------
    t : ndarray of datetime64[ns]
        UTC times, one per data row.
    zone : dict
        Attributes naming the zone used and where it came from.

    Raises
    ------
    ReadError
        An unparsable time, or a mix of times with and without UTC offsets.
    """
    times = pd.to_datetime(pd.Series(t_raw), errors="coerce", utc=True, format="ISO8601")
    if times.isna().any():
        k = int(np.flatnonzero(times.isna().to_numpy())[0])
        raise ReadError(path, f"time: cannot parse {t_raw[k]!r} as ISO 8601", rows[1 + k][0])
    zoned = {s: pd.Timestamp(s).tzinfo is not None for s in set(t_raw)}
    has_offset = np.array([zoned[s] for s in t_raw])
    if has_offset.any() and not has_offset.all():
        k = int(np.flatnonzero(~has_offset)[0])
        raise ReadError(
            path,
            f"time {t_raw[k]!r} has no UTC offset but others have one; give every "
            "time an offset (e.g. 'Z') or none",
            rows[1 + k][0],
        )
    t = times.dt.tz_convert(None).to_numpy(dtype="datetime64[ns]")
    file_zone = ("UTC", "file: ISO 8601 times with UTC offsets") if has_offset.all() else None
    t, zone = apply_time_zone(path, t, timezone, file_zone)
    return t, zone


def _time_frequency_grid(
    path: PathLike, rows: list[tuple[int, str]], t: np.ndarray, f_val: list[float],
    e_val: list[float], m_val: dict[str, list[float]],
) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, np.ndarray]]:
    """The rows on a (time, frequency) grid; every time must list the same frequencies.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of the header and data rows.
    t : ndarray of datetime64[ns]
        Time of each data row.
    f_val, e_val : list of float
        Frequency (Hz) and density (m²/Hz) of each data row.
    m_val : dict
        Values of each directional moment, one per data row.

    Returns
    -------
    times : ndarray of datetime64[ns], shape (n_time,)
        The distinct times, increasing.
    freq : ndarray, shape (n_freq,)
        Frequencies, Hz.
    efth : ndarray, shape (n_time, n_freq)
        Density, m²/Hz.
    moments : dict
        Each directional moment, shape (n_time, n_freq).

    Raises
    ------
    ReadError
        Frequencies that do not increase at a time, or differ from those of the first time.
    """
    f_arr = np.asarray(f_val)
    uniq_t, inv = np.unique(t, return_inverse=True)
    freq: np.ndarray | None = None
    efth = np.full((uniq_t.size, 0), np.nan)
    mom = {name: np.asarray(v, dtype=float) for name, v in m_val.items()}
    mom_grid: dict[str, np.ndarray] = {}
    for j in range(uniq_t.size):
        sel = np.flatnonzero(inv == j)
        fj = f_arr[sel]
        try:
            check_frequency_axis(path, fj, f"frequencies at time {uniq_t[j]}")
        except ReadError as exc:
            bad = np.flatnonzero(np.diff(fj) <= 0)
            line = rows[1 + sel[bad[0] + 1]][0] if bad.size else rows[1 + sel[0]][0]
            raise ReadError(path, str(exc).split(": ", 1)[1], line) from None
        if freq is None:
            freq = fj
            efth = np.full((uniq_t.size, fj.size), np.nan)
            mom_grid = {name: np.full((uniq_t.size, fj.size), np.nan) for name in mom}
        elif fj.shape != freq.shape or not np.allclose(fj, freq):
            raise ReadError(
                path,
                f"frequencies at time {uniq_t[j]} differ from those at the first "
                "time; every time must list the same frequencies",
                rows[1 + sel[0]][0],
            )
        efth[j] = np.asarray(e_val)[sel]
        for name, v in mom.items():
            mom_grid[name][j] = v[sel]
    assert freq is not None
    assert freq is not None
    return uniq_t, freq, efth, mom_grid


def read_csv(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read a long-form CSV of spectra (time, frequency, density).

    Parameters
    ----------
    path : path
        The file (gzip detected from its content).
    timezone : str, optional
        Zone of times written without a UTC offset (``"UTC"``,
        ``"UTC-04:00"``, an IANA name); times with offsets need none.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` m²/Hz; ``a1 … b2(time, freq)`` when the header has them.

    Raises
    ------
    ReadError
        Empty file, missing columns, wrong number of fields, text in numeric
        fields, unparsable times, or frequencies that differ between times or
        do not increase; the message names the file and line.

    Examples
    --------
    A long-form CSV, one row per time and frequency:

    >>> import pathlib
    >>> import tempfile
    >>> from estuarywaves.io import hm0, read_csv
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "spectra.csv"
    >>> _ = path.write_text("time,frequency [Hz],density [m^2/Hz]\\n"
    ...                     "2020-01-01T00:00Z,0.1,2.0\\n2020-01-01T00:00Z,0.2,1.0\\n"
    ...                     "2020-01-01T00:00Z,0.3,0.5\\n")
    >>> spec = read_csv(path)
    >>> dict(spec.sizes), spec["freq"].values.tolist(), spec.attrs["time_zone"]
    ({'time': 1, 'freq': 3}, [0.1, 0.2, 0.3], 'UTC')
    >>> round(float(hm0(spec).isel(time=0)), 6)  # 4 sqrt(Σ efth df) = 4 sqrt(0.35)
    2.366432
    """
    lines = open_text(path)
    rows = [
        (i, ln)
        for i, ln in enumerate(lines, start=1)
        if ln.strip() and not ln.lstrip().startswith("#")
    ]
    if not rows:
        raise ReadError(path, "empty file: no header")
    hline, ncol, columns, imom = _header_columns(path, rows)
    t_raw, f_val, e_val, m_val, (n_empty, n_moment_empty) = _data_rows(
        path, rows, ncol, columns, imom)
    if not t_raw:
        raise ReadError(path, "no data rows after the header", hline)
    t, zone = _utc_times(path, rows, t_raw, timezone)
    uniq_t, freq, efth, mom_grid = _time_frequency_grid(path, rows, t, f_val, e_val, m_val)
    if n_empty:
        warn(path, f"{n_empty} empty or NaN density field(s) kept as NaN")
    if n_moment_empty:
        warn(path, f"{n_moment_empty} empty or NaN directional moment field(s) kept as NaN")
    return spectra_dataset(
        path,
        uniq_t,
        freq,
        efth,
        fmt="csv",
        n_missing=n_empty + n_moment_empty,
        attrs=zone,
        extra=moment_variables(mom_grid, f"file columns {', '.join(mom_grid)}"),
    )


def _is_csv(probe: Probe) -> bool:
    first = probe.first
    if probe.container != "text" or "," not in first:
        return False
    # a name may carry its unit, "frequency [Hz]"
    cols = {c.strip().lower().partition(" [")[0].strip() for c in first.split(",")}
    return bool(cols & {"time", "datetime", "date"}
                and cols & {"frequency", "freq", "f", "frequency_hz"})


FORMATS = (
    Format("csv", "spectra", "CSV with columns time, frequency, density",
           read_csv, _is_csv, order=50, options=("timezone",)),
)
