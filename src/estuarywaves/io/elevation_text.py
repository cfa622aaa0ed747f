"""Plain text or CSV records of time and elevation (two columns).

Layout: optional comment lines starting with ``#``; an optional header line
naming the columns (``time, eta`` — a unit may follow a name in brackets or
parentheses, ``elevation [cm]``, ``t (s)``); then one sample per line, the
columns separated by a comma, semicolon, tab or spaces.  The first column is
either seconds from a start (numbers; the start is ``start=``, else the times
are seconds from 1970-01-01 and ``time_zone`` is ``"unknown"``) or ISO 8601
times (with a ``Z`` or an offset they are converted to UTC; without, the zone
is ``timezone=`` or unknown).  The elevation unit: ``units=``, else the
header's, else an error (a bare number could be m, cm or mm).  The sample
rate: ``sample_rate=``, else 1 / the median time step.  A line that is not
two numbers (after the header) is an error naming the line.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, open_text
from estuarywaves.io.elevation_common import elevation_dataset
from estuarywaves.io.timezones import parse_timezone
from estuarywaves.seas.record_qc import QCOptions

__all__ = ["read_elevation_text", "LENGTH_UNITS"]

#: Length units accepted for the elevation, in metres.
LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048}
_SPLIT = re.compile(r"[,;\t ]+")
_UNIT = re.compile(r"[\[(]\s*([^\])]+?)\s*[\])]")


def _fields(line: str) -> list[str]:
    return [f for f in _SPLIT.split(line.strip()) if f]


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
    header_unit = None
    first_i, first = rows[0]
    f0 = _fields(first)
    try:
        float(f0[-1])
        has_header = False
    except (ValueError, IndexError):
        has_header = True
    if has_header:
        m = [_UNIT.search(c) for c in re.split(r"[,;\t]", first)]
        if len(m) >= 2 and m[1]:
            header_unit = m[1].group(1).strip()
        rows = rows[1:]
    unit = units or header_unit
    if unit is None:
        raise ReadError(path, "the elevation unit is not stated: give units='m' (or cm, mm, ft) "
                        "or a header such as 'time, eta [m]'")
    if unit not in LENGTH_UNITS:
        raise ReadError(path, f"elevation unit {unit!r}, expected one of {sorted(LENGTH_UNITS)}",
                        first_i if header_unit and not units else None)
    tcol, zcol = [], []
    for i, ln in rows:
        f = _fields(ln)
        if len(f) != 2:
            raise ReadError(path, f"expected two columns (time, elevation), got {len(f)}", i)
        tcol.append(f[0])
        try:
            zcol.append(float(f[1]))
        except ValueError:
            raise ReadError(path, f"elevation {f[1]!r} is not a number", i) from None
    if not tcol:
        raise ReadError(path, "no samples in file")
    zone = "unknown"
    try:
        secs = np.array([float(v) for v in tcol])
        numeric = True
    except ValueError:
        numeric = False
    if numeric:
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
        note = "seconds from start" if start else "seconds (no start given: from 1970-01-01)"
    else:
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
