"""Time zones of the readers: every reader returns UTC, or says that it cannot.

A reader takes the zone of the file's clock from the file (a comment, a
units attribute, ISO 8601 offsets) or from the format's documentation (NDBC
and CDIP times are UTC).  Where neither says, the user states it with the
``timezone=`` keyword (an IANA name such as ``"America/Halifax"``, ``"UTC"``,
or a fixed offset such as ``"UTC-04:00"``); without it the times are returned
as the file has them and ``attrs["time_zone"]`` is ``"unknown"``, which
:func:`estuarywaves.fielddata.pairing.pair` refuses.

Attributes written on every Dataset:

* ``time_zone``: ``"UTC"`` (the times were converted) or ``"unknown"``;
* ``source_time_zone``: the zone of the file's clock (e.g. ``"UTC-07:00"``,
  ``"America/Halifax"``), or ``"unknown"``;
* ``time_zone_method``: how that zone was determined.
"""

from __future__ import annotations

import datetime as _dt
import re
import zoneinfo

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from estuarywaves.io._common import PathLike, ReadError

__all__ = [
    "UTC",
    "UNKNOWN",
    "ZONE_ABBREVIATIONS",
    "parse_timezone",
    "apply_time_zone",
    "zone_from_text",
    "zone_from_units",
    "is_utc",
]

UTC = "UTC"
UNKNOWN = "unknown"

#: Zone abbreviations recognised in a file's own text (comments), hours from UTC.
#: They are not accepted for the ``timezone=`` keyword, where they are ambiguous
#: (``AST`` is also Arabia Standard Time): give an offset or an IANA name there.
ZONE_ABBREVIATIONS: dict[str, float] = {
    "UTC": 0.0,
    "GMT": 0.0,
    "NST": -3.5,
    "NDT": -2.5,
    "AST": -4.0,
    "ADT": -3.0,
    "EST": -5.0,
    "EDT": -4.0,
    "CST": -6.0,
    "CDT": -5.0,
    "MST": -7.0,
    "MDT": -6.0,
    "PST": -8.0,
    "PDT": -7.0,
    "AKST": -9.0,
    "AKDT": -8.0,
    "HST": -10.0,
}

_OFFSET = re.compile(r"^(?:UTC|GMT)?\s*([+\-−])\s*(\d{1,2})(?::?(\d{2}))?$", re.IGNORECASE)
_TEXT_ZONE = re.compile(
    r"\b(?:times?|clock|timestamps?)\s+(?:are\s+|is\s+|in\s+)*(" + "|".join(ZONE_ABBREVIATIONS)
    + r")\b"
)


def _offset_label(hours: float) -> str:
    if hours == 0:
        return UTC
    sign = "+" if hours > 0 else "-"
    minutes = int(round(abs(hours) * 60))
    return f"UTC{sign}{minutes // 60:02d}:{minutes % 60:02d}"


def parse_timezone(value: str) -> tuple[_dt.tzinfo, str]:
    """A ``tzinfo`` and a canonical label for a user's ``timezone`` value.

    Parameters
    ----------
    value : str
        ``"UTC"`` (or ``"Z"``, ``"GMT"``), a fixed offset from UTC
        (``"UTC-04:00"``, ``"UTC-4"``, ``"-04:00"``, ``"+0530"``), or an IANA
        zone name (``"America/Halifax"``; daylight saving time is applied).

    Returns
    -------
    tzinfo, str
        The zone and its label (``"UTC"``, ``"UTC-04:00"`` or the IANA name).

    Raises
    ------
    ValueError
        Anything else; the message lists the accepted forms.
    """
    if not isinstance(value, str) or not value.strip():
        raise ValueError(
            f"timezone: expected a string such as 'UTC', 'UTC-04:00' or 'America/Halifax', "
            f"got {value!r}"
        )
    v = value.strip()
    if v.upper() in ("UTC", "Z", "GMT", "UTC+00:00", "UTC-00:00", "+00:00"):
        return _dt.UTC, UTC
    m = _OFFSET.match(v)
    if m:
        sign = -1 if m.group(1) in "-−" else 1
        hours, minutes = int(m.group(2)), int(m.group(3) or 0)
        if hours > 14 or minutes >= 60:
            raise ValueError(f"timezone: offset {value!r} is outside UTC-14:00..UTC+14:00")
        delta = sign * _dt.timedelta(hours=hours, minutes=minutes)
        label = _offset_label(sign * (hours + minutes / 60))
        return (_dt.UTC if delta == _dt.timedelta(0) else _dt.timezone(delta)), label
    if v.upper() in ZONE_ABBREVIATIONS and "/" not in v:
        raise ValueError(
            f"timezone: the abbreviation {value!r} is ambiguous; give the offset "
            f"(e.g. {_offset_label(ZONE_ABBREVIATIONS[v.upper()])!r}) or an IANA name "
            "(e.g. 'America/Halifax')"
        )
    try:
        return zoneinfo.ZoneInfo(v), v
    except (zoneinfo.ZoneInfoNotFoundError, ValueError):
        raise ValueError(
            f"timezone: unknown zone {value!r}; expected 'UTC', a fixed offset such as "
            "'UTC-04:00', or an IANA name such as 'America/Halifax'"
        ) from None


def zone_from_text(text: str) -> tuple[str, str] | None:
    """A zone stated in free text such as ``"... times PDT"``.

    Returns
    -------
    (label, abbreviation) or None
        The fixed-offset label (``"UTC-07:00"``) and the abbreviation found,
        from :data:`ZONE_ABBREVIATIONS`; None when the text states no zone.
    """
    m = _TEXT_ZONE.search(text or "")
    if not m:
        return None
    abbr = m.group(1)
    return _offset_label(ZONE_ABBREVIATIONS[abbr]), abbr


def zone_from_units(units: object, fmt_default: tuple[str, str]) -> tuple[str, str]:
    """Zone of a CF time variable: from its ``units`` when they state UTC, else the format's.

    ``units`` such as ``"seconds since 1970-01-01T00:00:00+00:00"`` or ``"... UTC"``
    state the zone; otherwise ``fmt_default`` (the format's documented zone,
    with how it is known) is returned.
    """
    u = str(units or "")
    if re.search(r"(UTC|GMT|Z|[+-]00:?00)\s*$", u):
        return UTC, f"file: time units {u!r}"
    return fmt_default


def is_utc(attrs: dict) -> bool:
    """True when a Dataset's ``attrs`` say its times are UTC."""
    return str(attrs.get("time_zone", UNKNOWN)) == UTC


def _to_utc(times: NDArray[np.datetime64], tz: _dt.tzinfo) -> NDArray[np.datetime64]:
    idx = pd.DatetimeIndex(times)
    local = idx.tz_localize(tz, ambiguous="raise", nonexistent="raise")
    return local.tz_convert("UTC").tz_localize(None).values.astype("datetime64[ns]")


def _convert(path: PathLike, times: NDArray[np.datetime64], tz: _dt.tzinfo, label: str):
    try:
        return _to_utc(times, tz)
    except Exception as exc:  # pandas raises version-dependent types for DST problems
        raise ReadError(
            path,
            f"times cannot be converted from {label} to UTC ({exc}); a local clock with "
            "daylight saving time repeats or skips an hour: give a fixed offset such as "
            "'UTC-04:00' if the clock did not change",
        ) from None


def apply_time_zone(
    path: PathLike,
    times: ArrayLike,
    timezone: str | None,
    file_zone: tuple[str, str] | None = None,
) -> tuple[NDArray[np.datetime64], dict[str, str]]:
    """Convert a file's naive times to UTC and describe how.

    Parameters
    ----------
    path : path
        The file, for messages.
    times : array_like of datetime64
        Times as the file has them (no zone).
    timezone : str or None
        The user's ``timezone=`` keyword (see :func:`parse_timezone`).
    file_zone : (str, str), optional
        The zone the file (or its format's documentation) states, and how it
        was found, e.g. ``("UTC-07:00", "file comment: 'times PDT'")``.

    Returns
    -------
    times : ndarray of datetime64[ns]
        UTC when the zone is known, else unchanged.
    attrs : dict
        ``time_zone``, ``source_time_zone``, ``time_zone_method``.

    Raises
    ------
    ReadError
        An invalid ``timezone``, a ``timezone`` that disagrees with the zone
        the file states, or a local time that does not exist or repeats.
    """
    t = pd.to_datetime(np.asarray(times)).values.astype("datetime64[ns]")
    user = None
    if timezone is not None:
        try:
            user = parse_timezone(timezone)
        except ValueError as exc:
            raise ReadError(path, str(exc)) from None
    if file_zone is not None:
        label, how = file_zone
        tz, _ = parse_timezone(label)
        out = _convert(path, t, tz, label)
        if user is not None and not np.array_equal(_convert(path, t, user[0], user[1]), out):
            raise ReadError(
                path,
                f"timezone={timezone!r} disagrees with the file, whose times are {label} "
                f"({how}); leave timezone unset, or correct a wrong instrument clock with a "
                "time offset",
            )
        return out, {"time_zone": UTC, "source_time_zone": label, "time_zone_method": how}
    if user is not None:
        return _convert(path, t, user[0], user[1]), {
            "time_zone": UTC,
            "source_time_zone": user[1],
            "time_zone_method": "stated by the user (timezone keyword)",
        }
    return t, {
        "time_zone": UNKNOWN,
        "source_time_zone": UNKNOWN,
        "time_zone_method": "the file does not say; times are as in the file "
        "(pass timezone=, e.g. 'UTC-04:00')",
    }
