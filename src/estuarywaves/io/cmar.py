"""CMAR (Centre for Marine Applied Research, Nova Scotia) ADCP text export.

Three header lines ``Num,Year,Month,Day,Hour,Min,Sec,<name>`` with names
``SensorDepth``, ``WaterSpeed``, ``WaterDirection``, then a triplet of rows
per ensemble, each starting with the ensemble number and time:

1. sensor depth (m, depth of the transducer below the surface);
2. water speed per bin (m/s);
3. water direction per bin (degrees clockwise from true north, **going to**).

``NaN`` marks missing bins.  The export does not say in which zone its
timestamps are (the CMAR Coastal Monitoring Program documents local time,
AST = UTC−04:00, for its deployments): pass ``timezone=`` to have them
converted to UTC; without it they are returned as in the file with
``attrs["time_zone"] = "unknown"``, which pairing refuses.  The export
carries no bin geometry and no height above the bed, so the instrument height
above the bed, the range of the first bin and the bin size must be passed (for
the CMAR deployments of Teledyne RDI Workhorse Sentinels these are documented
with each data set); the water depth is ``SensorDepth + instrument_height``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, open_text, warn
from estuarywaves.io.adcp_common import adcp_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.timezones import apply_time_zone

__all__ = ["read_cmar"]

_HEAD = ("Num", "Year", "Month", "Day", "Hour", "Min", "Sec")
_KINDS = ("SensorDepth", "WaterSpeed", "WaterDirection")


def _float(path: PathLike, tok: str, line: int, what: str) -> float:
    try:
        return float(tok)
    except ValueError:
        raise ReadError(path, f"{what}: expected a number or NaN, got {tok!r}", line) from None


def read_cmar(
    path: PathLike,
    *,
    instrument_height: float | None = None,
    first_bin_range: float | None = None,
    bin_size: float | None = None,
    beam_angle: float = 20.0,
    timezone: str | None = None,
    min_depth: float = 1.0,
    max_speed: float = 4.0,
) -> xr.Dataset:
    """Read a CMAR ADCP text export (moored, up-looking).

    Parameters
    ----------
    path : path
        The export.
    instrument_height : float
        Height of the transducer above the bed, m.
    first_bin_range : float
        Vertical distance from the transducer to the centre of bin 1, m.
    bin_size : float
        Bin size, m.  Bin ``k`` (1-based) is centred ``first_bin_range +
        (k − 1)·bin_size`` above the transducer, so
        ``z_k(t) = −SensorDepth(t) + first_bin_range + (k − 1)·bin_size``.
    beam_angle : float
        Beam angle from the vertical, degrees (20 for RDI Workhorse), for the
        side-lobe criterion ``r > D cos θ − bin_size``.
    timezone : str, optional
        Zone of the file's clock: ``"UTC-04:00"`` for AST, an IANA name such as
        ``"America/Halifax"`` (with daylight saving time), or ``"UTC"``.  Times
        are returned in UTC; without it they are left as in the file and
        ``attrs["time_zone"]`` is ``"unknown"``
        (see :mod:`estuarywaves.io.timezones`).
    min_depth, max_speed : float
        QC thresholds, see :func:`estuarywaves.io.adcp_common.adcp_dataset`.

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.adcp_common`; ``u_east = s·sin(d)``,
        ``u_north = s·cos(d)`` from speed ``s`` and going-to direction ``d``;
        ``water_depth(time) = SensorDepth + instrument_height`` (m).

    Raises
    ------
    ReadError
        Missing geometry (names the keyword), bad header, broken triplets,
        inconsistent bin counts, or text in numeric fields (names the line).

    Examples
    --------
    >>> from estuarywaves.io import read_cmar
    >>> adcp = read_cmar(sample_data / "2019-01-17_Long_Beach.txt", instrument_height=0.5,
    ...                  first_bin_range=1.0, bin_size=1.0, timezone="UTC-04:00")
    >>> dict(adcp.sizes), str(adcp["time"].values[0])[:16]
    ({'time': 2096, 'bin': 59}, '2019-01-17T14:40')
    >>> round(float(adcp["water_depth"].median()), 2), int(adcp["good"].sum())
    (30.01, 47904)
    """
    _check_geometry(path, instrument_height, first_bin_range, bin_size)
    assert instrument_height is not None and first_bin_range is not None and bin_size is not None
    lines = open_text(path)
    if not lines or not any(ln.strip() for ln in lines):
        raise ReadError(path, "empty file")
    _check_header(path, lines)
    body = [(i, ln) for i, ln in enumerate(lines[3:], start=4) if ln.strip()]
    n_full = len(body) // 3
    skipped = 0
    if len(body) % 3:
        skipped = 1
        warn(
            path,
            f"line {body[-1][0]}: incomplete last ensemble ({len(body) % 3} of 3 rows) "
            "skipped; 1 ensemble dropped",
        )
    times, depth, speed, direc, nb = _triplets(path, body, n_full)
    if n_full == 0 or nb is None:
        raise ReadError(path, "no complete ensemble after the header")
    ue, un = _velocities(path, speed, direc)
    t, zone_attrs = apply_time_zone(path, pd.DatetimeIndex(times).values, timezone)
    r = first_bin_range + bin_size * np.arange(nb)
    ds = adcp_dataset(
        path,
        t,
        r,
        ue,
        un,
        transducer_depth=depth,
        orientation="up",
        beam_angle=beam_angle,
        cell_size=bin_size,
        fmt="cmar",
        instrument_height=instrument_height,
        instrument_height_note="instrument_height keyword",
        min_depth=min_depth,
        max_speed=max_speed,
        attrs={
            **zone_attrs,
            "instrument_height_m": float(instrument_height),
            "first_bin_range_m": float(first_bin_range),
            "records_skipped": skipped,
            "institution": "Centre for Marine Applied Research (CMAR), Nova Scotia",
        },
    )
    ds["ensemble"] = (
        "time",
        np.array([_ensemble_number(body[3 * e][1]) for e in range(n_full)]),
        {"long_name": "ensemble number in the file (-1 if not a number)"},
    )
    return ds


def _ensemble_number(line: str) -> int:
    try:
        return int(float(line.split(",", 1)[0]))
    except (ValueError, OverflowError):
        return -1


def _check_geometry(
    path: PathLike,
    instrument_height: float | None,
    first_bin_range: float | None,
    bin_size: float | None,
) -> None:
    """Raise :class:`ReadError` naming each bin-geometry keyword (m) that was not given."""
    missing = [
        k
        for k, v in (
            ("instrument_height", instrument_height),
            ("first_bin_range", first_bin_range),
            ("bin_size", bin_size),
        )
        if v is None
    ]
    if missing:
        raise ReadError(
            path,
            "the CMAR export carries no bin geometry; pass "
            + ", ".join(f"{k}=<metres>" for k in missing)
            + " (e.g. read_adcp(path, instrument_height=0.5, first_bin_range=1.0, "
            "bin_size=1.0))",
        )


def _check_header(path: PathLike, lines: list[str]) -> None:
    """Raise :class:`ReadError` (naming the line) unless the three header lines are
    ``Num,Year,Month,Day,Hour,Min,Sec,<kind>`` for SensorDepth, WaterSpeed, WaterDirection."""
    for i, kind in enumerate(_KINDS):
        if i >= len(lines):
            raise ReadError(path, f"truncated header: expected 3 lines, got {len(lines)}", i + 1)
        cols = [c.strip() for c in lines[i].split(",")]
        if tuple(cols[:7]) != _HEAD or len(cols) < 8 or cols[7] != kind:
            raise ReadError(
                path,
                f"expected header 'Num,Year,Month,Day,Hour,Min,Sec,{kind}', got {lines[i][:60]!r}",
                i + 1,
            )


def _triplets(
    path: PathLike, body: list[tuple[int, str]], n_full: int
) -> tuple[list[pd.Timestamp], np.ndarray, list[list[float]], list[list[float]], int | None]:
    """Times, sensor depths (m), speeds (m/s) and going-to directions (degrees) per ensemble.

    ``body`` holds the numbered non-blank lines after the header; its first ``3·n_full``
    rows are the SensorDepth/WaterSpeed/WaterDirection triplets.  Also returns the bins
    per ensemble (``None`` when there is no ensemble).  Raises :class:`ReadError` naming
    the line on a broken triplet, an invalid time, a changing bin count or text in a
    numeric field.
    """
    nb: int | None = None
    times: list[pd.Timestamp] = []
    depth = np.empty(n_full)
    speed: list[list[float]] = []
    direc: list[list[float]] = []
    for e in range(n_full):
        time, depth[e], speed_e, direc_e, nb = _triplet(path, body[3 * e : 3 * e + 3], nb)
        times.append(time)
        speed.append(speed_e)
        direc.append(direc_e)
    return times, depth, speed, direc, nb


def _triplet(
    path: PathLike, rows: list[tuple[int, str]], nb: int | None
) -> tuple[pd.Timestamp, float, list[float], list[float], int]:
    """One ensemble from its three numbered ``rows``: time, sensor depth (m), speeds (m/s),
    going-to directions (degrees) and its bins (``nb``, that of the first ensemble)."""
    parts = [ln.split(",") for _, ln in rows]
    stamp = None
    for (ln, _), p, kind in zip(rows, parts, _KINDS, strict=True):
        if len(p) < 8:
            raise ReadError(
                path,
                f"{kind} row: expected 7 time fields and values, got {len(p)} field(s)",
                ln,
            )
        s = tuple(x.strip() for x in p[:7])
        if stamp is None:
            stamp = s
        elif s != stamp:
            raise ReadError(
                path,
                f"{kind} row: ensemble/time {','.join(s)} differs from the "
                f"SensorDepth row's {','.join(stamp)} (rows must come in "
                "SensorDepth/WaterSpeed/WaterDirection triplets)",
                ln,
            )
    assert stamp is not None
    ln0 = rows[0][0]
    try:
        y, mo, d, h, mi = (int(x) for x in stamp[1:6])
        sec = float(stamp[6])
        time = (
            pd.Timestamp(year=y, month=mo, day=d, hour=h, minute=mi) + pd.Timedelta(seconds=sec)
        )
    except ValueError as exc:
        raise ReadError(path, f"invalid time {','.join(stamp[1:])} ({exc})", ln0) from None
    if len(parts[0]) != 8:
        raise ReadError(path, f"SensorDepth row: expected 8 fields, got {len(parts[0])}", ln0)
    depth = _float(path, parts[0][7], ln0, "SensorDepth")
    for (ln, _), p, kind in zip(rows[1:], parts[1:], _KINDS[1:], strict=True):
        if nb is None:
            nb = len(p) - 7
        if len(p) - 7 != nb:
            raise ReadError(
                path,
                f"{kind} row: {len(p) - 7} bins, expected {nb} as in the first ensemble",
                ln,
            )
    speed = [_float(path, x, rows[1][0], "WaterSpeed") for x in parts[1][7:]]
    direc = [_float(path, x, rows[2][0], "WaterDirection") for x in parts[2][7:]]
    return time, depth, speed, direc, nb


def _velocities(
    path: PathLike, speed: list[list[float]], direc: list[list[float]]
) -> tuple[np.ndarray, np.ndarray]:
    """``u_east = s·sin(d)``, ``u_north = s·cos(d)`` (m/s) from speeds ``s`` (m/s) and
    going-to directions ``d`` (degrees from north); directions outside [−360, 720] and
    negative speeds are set to NaN, with a warning counting them."""
    s = np.asarray(speed)
    dd = np.asarray(direc)
    bad_dir = np.isfinite(dd) & ((dd < -360) | (dd > 720))
    bad_speed = np.isfinite(s) & (s < 0)
    if bad_dir.any() or bad_speed.any():
        warn(
            path,
            f"{int(bad_dir.sum())} direction(s) outside [-360, 720] and "
            f"{int(bad_speed.sum())} negative speed(s) set to NaN",
        )
        dd[bad_dir] = np.nan
        s[bad_speed] = np.nan
    rad = np.deg2rad(dd)
    ue, un = s * np.sin(rad), s * np.cos(rad)
    return ue, un


def _is_cmar(probe: Probe) -> bool:
    return probe.container == "text" and probe.first.startswith("Num,Year,Month,Day,Hour,Min,Sec")


FORMATS = (
    Format("cmar", "adcp",
           "CMAR ADCP text export (SensorDepth/WaterSpeed/WaterDirection row triplets)",
           read_cmar, _is_cmar, order=10, options=("timezone",)),
)
