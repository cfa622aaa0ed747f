"""NDBC spectral text records: the historical and realtime layouts parsed into arrays.

Historical files (``swden``, ``41010w2018.txt[.gz]``, and their directional
companions ``d``, ``i``, ``j``, ``k``) have one header line of date columns
followed by the band centre frequencies, then one record per line::

    #YY  MM DD hh mm  .0200  .0325 ...      (since 2007; 4-digit year, minutes)
    YYYY MM DD hh mm  .0200  .0325 ...      (2000-2006)
    YYYY MM DD hh .0200 ...  /  YY MM DD hh .0200 ...   (before 2000)

Realtime files (``41010.data_spec``) list the newest record first and carry
``value (freq)`` pairs after the date and the separation frequency; the
directional companions ``.swdir``, ``.swdir2``, ``.swr1``, ``.swr2`` have the same
layout without the separation frequency.

Two-digit years ``YY`` are ``19YY`` for ``YY >= 50`` and ``20YY`` otherwise; the
times are as NDBC gives them, in UTC (:data:`NDBC_UTC`).  The parsers return
times, frequencies (Hz) and a ``(time, freq)`` table of values, and count what
they drop (a truncated last record, with a warning); the Datasets are built by
:mod:`estuarywaves.io.ndbc_historical`, :mod:`estuarywaves.io.ndbc_realtime` and
:mod:`estuarywaves.io.ndbc_companions`.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from estuarywaves.io._common import (
    PathLike,
    ReadError,
    check_frequency_axis,
    count_missing,
    open_text,
    warn,
)

__all__ = ["NDBC_UTC", "parse_historical", "parse_realtime", "station_from_name"]

#: The zone of NDBC times and the reason, for :func:`estuarywaves.io.timezones.apply_time_zone`.
NDBC_UTC = ("UTC", "NDBC format: times are UTC (NDBC measurement descriptions)")
_DATE_NAMES = {"YY", "YYYY", "MM", "DD", "HH", "MN", "MM2"}
_PAIR = re.compile(r"(\S+)\s*\(\s*([^)\s]*)\s*\)")


def _year(token: int) -> int:
    if token < 100:
        return token + (1900 if token >= 50 else 2000)
    return token


def _times(path: PathLike, rows: list[list[int]], lines: list[int]) -> NDArray[np.datetime64]:
    out = np.empty(len(rows), dtype="datetime64[ns]")
    for i, (r, ln) in enumerate(zip(rows, lines, strict=True)):
        y, mo, d, h = _year(r[0]), r[1], r[2], r[3]
        mi = r[4] if len(r) > 4 else 0
        try:
            out[i] = np.datetime64(pd.Timestamp(year=y, month=mo, day=d, hour=h, minute=mi), "ns")
        except (ValueError, OverflowError) as exc:
            raise ReadError(path, f"invalid date {r} ({exc})", ln) from exc
    return out


def _to_float(path: PathLike, token: str, line: int, what: str) -> float:
    try:
        return float(token)
    except ValueError:
        raise ReadError(path, f"{what}: expected a number, got {token!r}", line) from None


def _to_int(path: PathLike, token: str, line: int, what: str) -> int:
    try:
        v = float(token)
    except ValueError:
        raise ReadError(path, f"{what}: expected an integer, got {token!r}", line) from None
    if not np.isfinite(v) or v != int(v):
        raise ReadError(path, f"{what}: expected an integer, got {token!r}", line)
    return int(v)


def _header(path: PathLike, lines: list[str]) -> tuple[int, list[str], int]:
    """Index of the header line, its tokens, and the number of date columns."""
    for i, line in enumerate(lines):
        if line.strip():
            tokens = line.replace("#", " ").split()
            n_date = 0
            for tok in tokens:
                if tok.upper() in _DATE_NAMES:
                    n_date += 1
                else:
                    break
            if n_date not in (4, 5):
                raise ReadError(
                    path,
                    "not an NDBC swden header: expected 'YY MM DD hh [mm]' date columns "
                    f"then frequencies, got {line[:60]!r}",
                    i + 1,
                )
            return i, tokens, n_date
    raise ReadError(path, "empty file: no header line")


def parse_historical(
    path: PathLike, what: str
) -> tuple[NDArray[np.datetime64], NDArray[np.float64], NDArray[np.float64], int]:
    """Parse a historical table (swden or a companion): times, freqs, values, records skipped."""
    lines = open_text(path)
    ih, tokens, n_date = _header(path, lines)
    freq = np.array(
        [_to_float(path, t, ih + 1, "header frequency") for t in tokens[n_date:]], dtype=float
    )
    if freq.size == 0:
        raise ReadError(path, "header has no frequency columns", ih + 1)
    try:
        check_frequency_axis(path, freq, "header")
    except ReadError as exc:
        raise ReadError(path, str(exc).split(": ", 1)[1], ih + 1) from None
    n_col = n_date + freq.size
    dates: list[list[int]] = []
    vals: list[list[float]] = []
    line_no: list[int] = []
    skipped = 0
    body = [(i, ln) for i, ln in enumerate(lines[ih + 1 :], start=ih + 2) if ln.strip()]
    for j, (ln, line) in enumerate(body):
        if line.lstrip().startswith("#"):
            continue
        parts = line.split()
        if len(parts) != n_col:
            if j == len(body) - 1 and len(parts) < n_col:
                skipped += 1
                warn(
                    path,
                    f"line {ln}: truncated last record ({len(parts)} of {n_col} fields) "
                    "skipped; 1 record dropped",
                )
                continue
            raise ReadError(
                path,
                f"expected {n_col} columns ({n_date} date + {freq.size} "
                f"frequencies), got {len(parts)}",
                ln,
            )
        dates.append([_to_int(path, p, ln, "date field") for p in parts[:n_date]])
        vals.append([_to_float(path, p, ln, what) for p in parts[n_date:]])
        line_no.append(ln)
    if not vals:
        raise ReadError(path, "no data records after the header")
    return _times(path, dates, line_no), freq, np.array(vals, dtype=float), skipped


def station_from_name(path: PathLike) -> dict[str, object]:
    """``{"station_id": ...}`` from an NDBC file name (``41010w2019.txt.gz``, ``41010.data_spec``).

    Empty when the name does not start with a five-character station and an NDBC suffix.
    """
    m = re.match(r"^([0-9a-zA-Z]{5})(?:[wcdijk]\d{4}|\.)", Path(path).name)
    return {"station_id": m.group(1)} if m else {}


def parse_realtime(
    path: PathLike, *, with_sep: bool, what: str, sentinels: tuple[float, ...]
) -> tuple[
    NDArray[np.datetime64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64] | None,
    int,
    int,
]:
    """Parse a realtime file of ``value (freq)`` pairs.

    Returns time, freq, values (time, freq), separation frequency, sentinels
    replaced, records skipped.
    """
    lines = open_text(path)
    body = [(i, ln) for i, ln in enumerate(lines, start=1) if ln.strip()]
    if not body:
        raise ReadError(path, "empty file")
    first = body[0][1]
    if not first.lstrip().startswith("#"):
        raise ReadError(
            path, f"expected an NDBC realtime header starting '#YY', got {first[:50]!r}", body[0][0]
        )
    head = first.replace("#", " ").split()
    if [t.upper() for t in head[:5]] != ["YY", "MM", "DD", "HH", "MM"]:
        raise ReadError(
            path, f"expected date columns '#YY MM DD hh mm', got {first[:50]!r}", body[0][0]
        )
    if with_sep and (len(head) < 6 or head[5].lower() != "sep_freq"):
        raise ReadError(
            path, "expected a 'Sep_Freq' column after the date (a .data_spec file)", body[0][0]
        )
    n_lead = 6 if with_sep else 5
    freq_ref: NDArray[np.float64] | None = None
    times: list[list[int]] = []
    line_no: list[int] = []
    vals: list[list[float]] = []
    seps: list[float] = []
    skipped = 0
    records = [(ln, line) for ln, line in body[1:] if not line.lstrip().startswith("#")]
    for j, (ln, line) in enumerate(records):
        parts = line.split(None, n_lead)
        last = j == len(records) - 1
        if len(parts) < n_lead + 1:
            if last:
                skipped += 1
                warn(path, f"line {ln}: truncated last record skipped; 1 record dropped")
                continue
            raise ReadError(
                path,
                f"expected {n_lead} leading fields and '{what} (freq)' pairs, "
                f"got {len(parts)} field(s)",
                ln,
            )
        pairs = _PAIR.findall(parts[n_lead])
        leftover = _PAIR.sub("", parts[n_lead]).strip()
        if leftover or not pairs:
            if last:
                skipped += 1
                warn(path, f"line {ln}: truncated last record skipped; 1 record dropped")
                continue
            raise ReadError(path, f"malformed '{what} (freq)' pairs near {leftover[:30]!r}", ln)
        f = np.array([_to_float(path, p[1], ln, "frequency") for p in pairs])
        v = [_to_float(path, p[0], ln, what) for p in pairs]
        if freq_ref is None:
            try:
                check_frequency_axis(path, f, "frequencies")
            except ReadError as exc:
                raise ReadError(path, str(exc).split(": ", 1)[1], ln) from None
            freq_ref = f
        elif f.shape != freq_ref.shape or not np.allclose(f, freq_ref):
            if last and f.size < freq_ref.size and np.allclose(f, freq_ref[: f.size]):
                skipped += 1
                warn(path, f"line {ln}: truncated last record skipped; 1 record dropped")
                continue
            raise ReadError(
                path,
                f"frequencies differ from the first record's ({f.size} vs "
                f"{freq_ref.size} bands); mixed band layouts are not supported",
                ln,
            )
        times.append([_to_int(path, p, ln, "date field") for p in parts[:5]])
        line_no.append(ln)
        vals.append(v)
        if with_sep:
            seps.append(_to_float(path, parts[5], ln, "separation frequency"))
    if freq_ref is None or not vals:
        raise ReadError(path, "no data records after the header")
    time = _times(path, times, line_no)
    values, n_missing = count_missing(np.array(vals, dtype=float), sentinels)
    sep = None
    if with_sep:
        sep, n_sep = count_missing(np.array(seps, dtype=float), (9.999,))
        n_missing += n_sep
    return time, freq_ref, values, sep, n_missing, skipped
