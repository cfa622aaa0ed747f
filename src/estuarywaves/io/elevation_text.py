"""Plain text or CSV records of time and elevation.

Layout: optional comment lines starting with ``#``; an optional header line
naming the columns (``time, eta`` — a unit may follow a name in brackets or
parentheses, ``elevation [cm]``, ``t (s)``); then one sample per line.  The
columns are separated by commas, semicolons or tabs when the header (or the
first line) has one of them, else by spaces, so that ``2021-01-01 00:00:00.25``
stays one field in a comma-separated file.  Two columns are time and
elevation.  More columns need a header that names one time column
(:data:`TIME_COLUMNS`, or ``date`` and ``time`` side by side) and one elevation
column (:data:`ELEVATION_COLUMNS`); the other columns are ignored.  The time is
either seconds from a start (numbers; the start is ``start=``, else the times
are seconds from 1970-01-01 and ``time_zone`` is ``"unknown"``) or ISO 8601
times (with a ``Z`` or an offset they are converted to UTC; without, the zone
is ``timezone=`` or unknown).  The elevation unit: ``units=``, else the
header's, else an error (a bare number could be m, cm or mm).  The sample
rate: ``sample_rate=``, else 1 / the median time step.  A line without the
header's number of columns, or whose elevation is not a number, is an error
naming the line.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import xarray as xr

from estuarywaves.io._common import MissingUnitError, PathLike, ReadError, open_text
from estuarywaves.io.elevation_common import elevation_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.timezones import parse_timezone
from estuarywaves.records.qc import QCOptions

__all__ = ["read_elevation_text", "LENGTH_UNITS", "TIME_COLUMNS", "ELEVATION_COLUMNS",
           "text_columns", "text_fields", "has_time_column"]

#: Length units accepted for the elevation, in metres.
LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048}
_SPLIT = re.compile(r"[,;\t ]+")
_UNIT = re.compile(r"[\[(]\s*([^\])]+?)\s*[\])]")


#: Header names of a time column (lower case, units removed, spaces as ``_``).
TIME_COLUMNS = ("time", "t", "datetime", "date_time", "timestamp", "time_utc", "utc",
                "seconds", "sec", "s", "elapsed", "elapsed_time", "time_s")
#: Header names of an elevation column.
ELEVATION_COLUMNS = ("eta", "elevation", "surface_elevation", "sea_surface_elevation",
                     "water_level", "level", "surface", "height", "wave_height_elevation",
                     "wave_elevation", "ssh", "heave", "z", "displacement", "eta_m", "zeta")


def text_fields(line: str) -> list[str]:
    """The fields of one line, split as :func:`read_elevation_text` splits it."""
    return _fields(line, _separator(line))


def _fields(line: str, sep: str | None = None) -> list[str]:
    if sep is None:
        return [f for f in _SPLIT.split(line.strip()) if f]
    fields = [f.strip() for f in line.strip().split(sep)]
    return fields[:-1] if len(fields) > 1 and fields[-1] == "" else fields


def _separator(line: str) -> str | None:
    """The column separator of a line: comma, semicolon or tab if it has one, else spaces."""
    for sep in (",", ";", "\t"):
        if sep in line:
            return sep
    return None


def _name(field: str) -> str:
    return re.sub(r"\s+", "_", _UNIT.sub("", field).strip().lower())


def has_time_column(header: list[str]) -> bool:
    """Whether a header names a time column (:data:`TIME_COLUMNS`, or ``date``)."""
    return any(_name(f) in (*TIME_COLUMNS, "date") for f in header)


def text_columns(header: list[str]) -> tuple[list[int], int] | None:
    """``(time columns, elevation column)`` of a header (module docstring), or None."""
    names = [_name(f) for f in header]
    if len(names) == 2:
        return [0], 1
    elevation = [i for i, n in enumerate(names) if n in ELEVATION_COLUMNS]
    if len(elevation) != 1:
        return None
    if "date" in names and "time" in names:
        return [names.index("date"), names.index("time")], elevation[0]
    times = [i for i, n in enumerate(names) if n in TIME_COLUMNS]
    return ([times[0]], elevation[0]) if times else None


def _layout(
    path: PathLike, rows: list[tuple[int, str]], units: str | None
) -> tuple[str | None, list[int], int, int, list[tuple[int, str]], str]:
    """The separator, columns and elevation unit of a time/elevation text file.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of every non-blank, non-comment line.
    units : str or None
        The caller's elevation unit, which wins over the header's.

    Returns
    -------
    sep : str or None
        Field separator (None: white space).
    tcols : list of int
        Columns whose fields, joined by a space, give the time.
    zcol : int
        Elevation column.
    ncols : int
        Fields per row.
    rows : list of (int, str)
        The data rows (without the header).
    unit : str
        Elevation unit, a key of ``LENGTH_UNITS``.

    Raises
    ------
    ReadError
        A header that names no time or elevation column, or an unknown unit.
    MissingUnitError
        No unit given or stated.
    """
    header_unit = None
    first_i, first = rows[0]
    sep = _separator(first)
    f0 = _fields(first, sep)
    try:
        float(f0[-1])
        has_header = False
    except (ValueError, IndexError):
        has_header = True
    tcols, zcol, ncols = [0], 1, 2
    if has_header:
        found = text_columns(f0)
        if found is None:
            raise ReadError(path, f"columns {', '.join(f0)}: expected two columns (time, "
                            "elevation) or a header naming one time column "
                            f"({', '.join(TIME_COLUMNS[:4])}, ...) and one elevation column "
                            f"({', '.join(ELEVATION_COLUMNS[:5])}, ...)", first_i)
        tcols, zcol = found
        ncols = len(f0)
        m = _UNIT.search(f0[zcol])
        if m:
            header_unit = m.group(1).strip()
        rows = rows[1:]
    unit = units or header_unit
    if unit is None:
        raise MissingUnitError(path, "the elevation unit is not stated (no header such as "
                               "'time, eta [m]')")
    if unit not in LENGTH_UNITS:
        raise ReadError(path, f"elevation unit {unit!r}, expected one of {sorted(LENGTH_UNITS)}",
                        first_i if header_unit and not units else None)
    return sep, tcols, zcol, ncols, rows, unit


def _samples(
    path: PathLike, rows: list[tuple[int, str]], sep: str | None,
    columns: tuple[list[int], int, int],
) -> tuple[list[str], list[float]]:
    """The time fields and elevation values of the data rows, in file order.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of the data rows.
    sep : str or None
        Field separator.
    columns : (list of int, int, int)
        Time columns, elevation column, fields per row.

    Returns
    -------
    times : list of str
        Time text per row.
    elevation : list of float
        Elevation per row, in the file's unit.

    Raises
    ------
    ReadError
        A row with the wrong number of fields or a non-numeric elevation.
    """
    tcols, zcol, ncols = columns
    tcol, zcol_values = [], []
    for i, ln in rows:
        f = _fields(ln, sep)
        if len(f) != ncols:
            what = "time, elevation" if ncols == 2 else "as the header"
            raise ReadError(path, f"expected {ncols} columns ({what}), got {len(f)}", i)
        tcol.append(" ".join(f[c] for c in tcols))
        try:
            zcol_values.append(float(f[zcol]))
        except ValueError:
            raise ReadError(path, f"elevation {f[zcol]!r} is not a number", i) from None
    return tcol, zcol_values


def _times_from_seconds(
    path: PathLike, secs: np.ndarray, start: str | None, timezone: str | None
) -> tuple[np.ndarray, str]:
    """Sample times from seconds after ``start`` (default 1970-01-01), in UTC when known.

    Parameters
    ----------
    path : path
        The file, named in errors.
    secs : ndarray
        Seconds of each sample.
    start : str or None
        ISO time of ``t = 0``; an offset or ``Z`` makes it UTC.
    timezone : str or None
        Zone of a ``start`` without an offset.

    Returns
    -------
    t : ndarray of datetime64[ns]
        Sample times, rounded to the nanosecond.
    zone : str
        ``"UTC"``, or ``"unknown"`` when neither ``start`` nor ``timezone`` fixes it.

    Raises
    ------
    ReadError
        ``start`` is not an ISO time.
    """
    zone = "unknown"
    if start is not None:
        try:
            t0 = pd.Timestamp(start)
        except ValueError:
            raise ReadError(path, f"start {start!r} is not an ISO time") from None
        if t0.tzinfo is not None:
            t0, zone = t0.tz_convert("UTC").tz_localize(None), "UTC"
        elif timezone is not None:
            t0 = t0.tz_localize(parse_timezone(timezone)[0]).tz_convert("UTC").tz_localize(None)
            zone = "UTC"
    else:
        t0 = pd.Timestamp("1970-01-01")
    t = np.datetime64(t0.to_datetime64(), "ns") + np.rint(secs * 1e9).astype(
        "int64").astype("timedelta64[ns]")
    return t, zone


def _times_from_iso(
    path: PathLike, rows: list[tuple[int, str]], tcol: list[str], timezone: str | None
) -> tuple[np.ndarray, str]:
    """Sample times from ISO time texts, in UTC when they carry offsets or a zone is given.

    Parameters
    ----------
    path : path
        The file, named in errors.
    rows : list of (int, str)
        Line number and text of the data rows (for error messages).
    tcol : list of str
        Time text per row.
    timezone : str or None
        Zone of times without an offset.

    Returns
    -------
    t : ndarray of datetime64[ns]
        Sample times.
    zone : str
        ``"UTC"`` or ``"unknown"``.

    Raises
    ------
    ReadError
        A text that is no ISO time, or a mix of times with and without an offset.
    """
    zone = "unknown"
    parsed = []
    for (i, _), v in zip(rows, tcol, strict=True):
        try:
            parsed.append(pd.Timestamp(v))
        except ValueError:
            raise ReadError(path, f"time {v!r} is neither seconds nor an ISO time", i) from None
    aware = {p.tzinfo is not None for p in parsed}
    if len(aware) > 1:
        raise ReadError(path, "times mix ISO times with and without a UTC offset")
    if aware == {True}:
        idx = pd.DatetimeIndex([p.tz_convert("UTC").tz_localize(None) for p in parsed])
        zone = "UTC"
    else:
        idx = pd.DatetimeIndex(parsed)
        if timezone is not None:
            tz = parse_timezone(timezone)[0]
            idx = idx.tz_localize(tz).tz_convert("UTC").tz_localize(None)
            zone = "UTC"
    t = idx.values.astype("datetime64[ns]")
    return t, zone


def read_elevation_text(
    path: PathLike, *, units: str | None = None, start: str | None = None,
    sample_rate: float | None = None, timezone: str | None = None,
    sensor_kind: str = "fixed", qc: bool | QCOptions = True,
) -> xr.Dataset:
    """Read a two-column time/elevation text file (see the module docstring).

    Parameters
    ----------
    units : {"m", "cm", "mm", "ft"}, optional
        Elevation unit, when the header does not state it.
    start : str, optional
        ISO time of ``t = 0`` when the first column is seconds; an offset or
        ``Z`` makes it UTC.
    sample_rate : float, optional
        Hz.
    timezone : str, optional
        Zone of times without an offset (``"UTC"``, ``"UTC-04:00"``, IANA name).
    sensor_kind : str
        What recorded it (default ``"fixed"``).
    """
    lines = open_text(path)
    rows = [(i, ln) for i, ln in enumerate(lines, start=1)
            if ln.strip() and not ln.lstrip().startswith("#")]
    if not rows:
        raise ReadError(path, "no samples in file")
    sep, tcols, zcol, ncols, rows, unit = _layout(path, rows, units)
    tcol, zcol = _samples(path, rows, sep, (tcols, zcol, ncols))
    if not tcol:
        raise ReadError(path, "no samples in file")
    try:
        secs = np.array([float(v) for v in tcol])
        numeric = True
    except ValueError:
        numeric = False
    if numeric:
        t, zone = _times_from_seconds(path, secs, start, timezone)
        note = "seconds from start" if start else "seconds (no start given: from 1970-01-01)"
    else:
        t, zone = _times_from_iso(path, rows, tcol, timezone)
        note = "ISO times"
    sec = (t - t.min()).astype("int64") / 1e9
    d = np.diff(np.sort(sec))
    d = d[d > 0]
    if sample_rate is None and d.size == 0:
        raise ReadError(path, "cannot infer the sample rate from fewer than 2 distinct times")
    fs = float(sample_rate) if sample_rate else float(f"{1.0 / np.median(d):.6g}")
    z = np.asarray(zcol) * LENGTH_UNITS[unit]
    return elevation_dataset(
        path, t, z, sample_rate=fs, sensor_kind=sensor_kind, fmt="elevation_text",
        attrs={"time_zone": zone, "time_note": note, "elevation_unit_in_file": unit,
               "sample_rate_source": "given" if sample_rate else "1 / median time step"}, qc=qc)


def _is_elevation_text(probe: Probe) -> bool:
    if probe.container != "text":
        return False
    lines = probe.lines
    fields = text_fields(lines[1 if len(lines) > 1 else 0])
    if len(fields) == 2:
        return True
    header = text_fields(lines[0])
    try:
        float(header[-1])
    except (ValueError, IndexError):
        if len(header) == len(fields) and (text_columns(header) is not None
                                           or has_time_column(header)):
            return True
    return False


FORMATS = (
    Format("elevation_text", "elevation",
           "text/CSV of time (seconds or ISO) and elevation, optional header; more "
           "columns under a header naming the time and elevation columns",
           read_elevation_text, _is_elevation_text, order=60,
           options=("units", "start", "sample_rate", "timezone", "qc")),
)
