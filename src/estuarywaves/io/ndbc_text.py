"""NDBC spectral density text files: historical ``swden`` and realtime ``.data_spec``.

Historical files (``41010w2018.txt[.gz]``) have one header line of date
columns followed by the band centre frequencies, then one record per line::

    #YY  MM DD hh mm  .0200  .0325 ...      (since 2007; 4-digit year, minutes)
    YYYY MM DD hh mm  .0200  .0325 ...      (2000-2006)
    YYYY MM DD hh .0200 ...  /  YY MM DD hh .0200 ...   (before 2000)

Realtime files (``41010.data_spec``) list the newest record first and carry
``value (freq)`` pairs after the date and the separation frequency; the
directional companions ``.swdir``, ``.swdir2``, ``.swr1``, ``.swr2`` have the same
layout without the separation frequency.  Missing values, per column as NDBC
documents them: spectral density ``999.00`` (``999`` in older files),
directions and r1/r2 ``999.0``, separation frequency ``9.999``.  Any other
value, such as a storm's 99.00 m²/Hz, is data.

Times: NDBC reports in UTC (NDBC measurement descriptions); the times are
returned as they are, with ``attrs["time_zone"] = "UTC"``.

Units: spectral density m²/Hz, frequency Hz, directions degrees clockwise
from true north, the direction the waves come **from** (NDBC's α1 and α2).

Directional companions.  NDBC publishes the directional information of a
spectrum in four companion files: α1 (mean direction), α2 (principal
direction), r1 and r2, the polar form of the first four Fourier moments of
``D(α) = (1/π)[1/2 + r1 cos(α − α1) + r2 cos(2(α − α2))]``.  They are found by
NDBC's own names next to the density file, with the same stem:

=========  ==============================  ====================================
quantity   realtime (``41010.data_spec``)  historical (``41010w2019.txt.gz``)
=========  ==============================  ====================================
α1         ``41010.swdir``                 ``41010d2019.txt.gz``
α2         ``41010.swdir2``                ``41010i2019.txt.gz``
r1         ``41010.swr1``                  ``41010j2019.txt.gz``
r2         ``41010.swr2``                  ``41010k2019.txt.gz``
=========  ==============================  ====================================

or given explicitly (``companions={"alpha1": ..., "r1": ...}``).  Realtime r1
and r2 are 0-1 (two decimals); the historical ``j`` and ``k`` files give them in
hundredths (integers 0-100) and are scaled by 0.01.  Missing companions give a
non-directional Dataset; a companion whose times or frequencies differ from the
spectrum's is an error naming it.  The Dataset then holds ``dir`` (α1), ``dir2``
(α2), ``r1``, ``r2`` and the moments in the nautical coming-from angle α::

    a1 = r1 cos α1,  b1 = r1 sin α1,  a2 = r2 cos 2α2,  b2 = r2 sin 2α2,

which are ``∫ D(α) {cos α, sin α, cos 2α, sin 2α} dα`` of NDBC's ``D`` (the
convention of CDIP's a1 … b2; NDBC's technical documents write their own
Fourier coefficients in a mathematical angle instead, ``α1 = 270° − atan2(b1, a1)``).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.io._common import (
    NDBC_DENSITY_SENTINELS,
    PathLike,
    ReadError,
    check_frequencies,
    check_unit_interval,
    count_missing,
    moment_variables,
    moments_from_polar,
    open_text,
    read_head,
    spectra_dataset,
    warn,
)
from estuarywaves.io.timezones import apply_time_zone

__all__ = [
    "read_ndbc_swden",
    "read_ndbc_realtime",
    "read_ndbc_directional_companion",
    "historical_kind",
]

_NDBC_UTC = ("UTC", "NDBC format: times are UTC (NDBC measurement descriptions)")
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


def _parse_swden(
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
        check_frequencies(path, freq, "header")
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


def read_ndbc_swden(
    path: PathLike,
    *,
    companions: bool | Mapping[str, PathLike] = True,
    timezone: str | None = None,
) -> xr.Dataset:
    """Read an NDBC historical spectral density (``swden``) text file.

    Handles 2- or 4-digit years, files with or without the minute column,
    and gzip-compressed files (detected from the content).

    Parameters
    ----------
    path : path
        The file.
    companions : bool or mapping
        Directional companions (see the module docstring): ``True`` looks for
        NDBC's names next to the file (``41010w2019.txt.gz`` → ``41010d2019.txt.gz``
        α1, ``41010i…`` α2, ``41010j…`` r1, ``41010k…`` r2); a mapping
        ``{"alpha1": path, "alpha2": path, "r1": path, "r2": path}`` (any subset)
        names them; ``False`` reads the density alone.
    timezone : str, optional
        Only ``"UTC"`` (or an equivalent) is accepted: NDBC times are UTC.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` in m²/Hz, ``freq`` in Hz, ``time`` in UTC;
        with companions ``dir``, ``dir2``, ``r1``, ``r2`` and ``a1 … b2``
        (see :func:`read_ndbc_realtime`).
        ``attrs["missing_values_replaced"]`` counts the ``999.00`` values
        set to NaN; ``attrs["records_skipped"]`` counts dropped records.

    Raises
    ------
    ReadError
        Empty file, a header that is not an swden header, non-increasing
        frequencies, a line with the wrong number of columns (other than a
        truncated last line, which is dropped with a warning), or text in a
        numeric field; the message names the file and line.  A companion that
        cannot be read, or whose times or frequencies differ from the
        spectrum's (the message names it).
    """
    raw_time, freq, vals, skipped = _parse_swden(path, "spectral density")
    time, zone = apply_time_zone(path, raw_time, timezone, _NDBC_UTC)
    efth, n_missing = count_missing(vals, NDBC_DENSITY_SENTINELS)
    if n_missing:
        warn(path, f"{n_missing} missing-value sentinel(s) (999.00) set to NaN")
    ds = spectra_dataset(
        path,
        time,
        freq,
        efth,
        fmt="ndbc_swden",
        n_missing=n_missing,
        attrs={**_station_from_name(path), **zone},
    )
    ds.attrs["records_skipped"] = skipped
    return _attach_companions(ds, path, _find_companions(path, companions, historical=True))


def _station_from_name(path: PathLike) -> dict[str, object]:
    m = re.match(r"^([0-9a-zA-Z]{5})(?:[wcdijk]\d{4}|\.)", Path(path).name)
    return {"station_id": m.group(1)} if m else {}


def _read_pairs(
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
                check_frequencies(path, f, "frequencies")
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


#: Directional companions: kind -> (variable, units, standard_name, long_name,
#: realtime suffix, historical letter).
_COMPANIONS = {
    "alpha1": (
        "dir",
        "degree",
        "sea_surface_wave_from_direction",
        "mean wave direction alpha1 per frequency (coming from, clockwise from true N)",
        "swdir",
        "d",
    ),
    "alpha2": (
        "dir2",
        "degree",
        None,
        "principal wave direction alpha2 per frequency (coming from, clockwise from true N)",
        "swdir2",
        "i",
    ),
    "r1": (
        "r1",
        "1",
        None,
        "first normalised polar coordinate of the Fourier coefficients",
        "swr1",
        "j",
    ),
    "r2": (
        "r2",
        "1",
        None,
        "second normalised polar coordinate of the Fourier coefficients",
        "swr2",
        "k",
    ),
}
_BY_SUFFIX = {v[4]: k for k, v in _COMPANIONS.items()}
_BY_LETTER = {v[5]: k for k, v in _COMPANIONS.items()}
_HISTORICAL = re.compile(r"^(?P<station>[0-9a-zA-Z]{5})(?P<letter>[wdijk])(?P<rest>\d{4}.*)$")


def historical_kind(path: PathLike) -> str | None:
    """The companion kind of an NDBC historical file name (``41010j2019.txt.gz`` → ``"r1"``).

    ``None`` for a spectral density (``w``) file or a name NDBC does not use.
    """
    m = _HISTORICAL.match(Path(path).name)
    if not m or m.group("letter").lower() == "w":
        return None
    return _BY_LETTER[m.group("letter").lower()]


def _companion_kind(path: PathLike) -> str:
    suffix = Path(path).suffix.lstrip(".").lower()
    if suffix in _BY_SUFFIX:
        return _BY_SUFFIX[suffix]
    kind = historical_kind(path)
    if kind is not None:
        return kind
    raise ReadError(
        path,
        "not an NDBC directional companion name: expected a realtime suffix "
        f"({', '.join('.' + v[4] for v in _COMPANIONS.values())}) or a historical "
        "name such as 41010d2019.txt.gz (d alpha1, i alpha2, j r1, k r2); give kind=",
    )


def read_ndbc_directional_companion(path: PathLike, kind: str | None = None) -> xr.DataArray:
    """Read one directional companion file, realtime or historical.

    Parameters
    ----------
    path : path
        Realtime ``.swdir``, ``.swdir2``, ``.swr1``, ``.swr2`` (``value (freq)``
        pairs, newest first) or historical ``d``, ``i``, ``j``, ``k`` file
        (the swden layout: a header of frequencies, one record per line).
    kind : {"alpha1", "alpha2", "r1", "r2"}, optional
        What the file holds; by default from its name.

    Returns
    -------
    xarray.DataArray
        dims ``(time, freq)``, time ascending, named ``dir`` (α1), ``dir2`` (α2),
        ``r1`` or ``r2``.  Directions in degrees (coming from, clockwise from
        true north), r1/r2 in 0-1.  Missing values as NDBC documents them,
        ``999``/``999.0`` (``999.00`` for r in realtime files), become NaN, as do
        directions outside 0-360° and r outside 0-1 (with a warning); all are
        counted in ``attrs["missing_values_replaced"]``.  The historical ``j``
        and ``k`` files give r in hundredths (integers 0-100), scaled by 0.01 here.
    """
    if kind is None:
        kind = _companion_kind(path)
    if kind not in _COMPANIONS:
        raise ReadError(path, f"kind must be one of {', '.join(_COMPANIONS)}, got {kind!r}")
    name, units, std, long, _, _ = _COMPANIONS[kind]
    head = read_head(path, 512).lstrip()
    realtime = b"(" in head.split(b"\n", 1)[0]
    if realtime:
        time, freq, vals, _, n_missing, skipped = _read_pairs(
            path, with_sep=False, what=name, sentinels=(999.0,)
        )
        scale = 1.0
    else:
        time, freq, raw, skipped = _parse_swden(path, name)
        vals, n_missing = count_missing(raw, (999.0,))
        scale = 0.01 if kind in ("r1", "r2") else 1.0
        vals = vals * scale
    if kind in ("r1", "r2"):
        vals, n_bad = check_unit_interval(path, vals, name)
    else:
        bad = np.isfinite(vals) & ((vals < 0) | (vals > 360))
        n_bad = int(bad.sum())
        if n_bad:
            warn(path, f"{name}: {n_bad} direction(s) outside 0-360 degrees set to NaN")
        vals = np.where(bad, np.nan, np.mod(vals, 360.0))
    order = np.argsort(time, kind="stable")
    attrs: dict[str, object] = {
        "units": units,
        "long_name": long,
        "missing_values_replaced": n_missing + n_bad,
        "records_skipped": skipped,
        "source_file": str(path),
    }
    if std:
        attrs["standard_name"] = std
    if scale != 1.0:
        attrs["comment"] = "file gives hundredths; scaled by 0.01"
    return xr.DataArray(
        vals[order],
        dims=("time", "freq"),
        coords={"time": time[order], "freq": freq},
        name=name,
        attrs=attrs,
    )


def _find_companions(
    path: PathLike, companions: bool | Mapping[str, PathLike], *, historical: bool
) -> dict[str, Path]:
    """The companion files to use: found by NDBC's names next to ``path``, or given."""
    if companions is False or companions is None:
        return {}
    if companions is True:
        p = Path(path)
        found: dict[str, Path] = {}
        if historical:
            m = _HISTORICAL.match(p.name)
            if not m or m.group("letter").lower() != "w":
                return {}
            for kind, v in _COMPANIONS.items():
                letter = v[5] if m.group("letter") == "w" else v[5].upper()
                cp = p.with_name(m.group("station") + letter + m.group("rest"))
                if cp.is_file():
                    found[kind] = cp
        else:
            for kind, v in _COMPANIONS.items():
                cp = p.with_suffix("." + v[4])
                if cp.is_file():
                    found[kind] = cp
        return found
    if not isinstance(companions, Mapping):
        raise ReadError(path, f"companions must be True, False or a mapping, got {companions!r}")
    out: dict[str, Path] = {}
    for kind, cp in companions.items():
        if kind not in _COMPANIONS:
            raise ReadError(
                path, f"companions: unknown kind {kind!r}; expected {', '.join(_COMPANIONS)}"
            )
        if not Path(cp).is_file():
            raise ReadError(path, f"companions: {kind} file {cp} does not exist")
        out[kind] = Path(cp)
    return out


def _first_difference(a: NDArray, b: NDArray) -> str:
    only_a = np.setdiff1d(a, b)
    only_b = np.setdiff1d(b, a)
    parts = []
    if only_a.size:
        parts.append(f"{only_a.size} time(s) only in the companion (first {str(only_a[0])[:16]})")
    if only_b.size:
        parts.append(f"{only_b.size} time(s) only in the spectrum (first {str(only_b[0])[:16]})")
    if not parts:
        parts.append(f"{a.size} companion records against {b.size} spectra (duplicated times)")
    return "; ".join(parts)


def _attach_companions(ds: xr.Dataset, path: PathLike, files: Mapping[str, Path]) -> xr.Dataset:
    """Add ``dir``, ``dir2``, ``r1``, ``r2`` and the moments ``a1 … b2`` from the companions."""
    if not files:
        return ds
    got: dict[str, NDArray[np.float64]] = {}
    for kind, cp in files.items():
        try:
            da = read_ndbc_directional_companion(cp, kind)
        except ReadError as exc:
            raise ReadError(path, f"directional companion cannot be read: {exc}") from exc
        if da.sizes["freq"] != ds.sizes["freq"] or not np.allclose(
            da.freq.values, ds.freq.values, rtol=0.0, atol=1e-4
        ):
            raise ReadError(
                path,
                f"directional companion {cp}: its {da.sizes['freq']} frequencies "
                f"({float(da.freq[0]):g}-{float(da.freq[-1]):g} Hz) differ from the spectrum's "
                f"{ds.sizes['freq']} ({float(ds.freq[0]):g}-{float(ds.freq[-1]):g} Hz); "
                "pass companions=False to read the spectrum alone",
            )
        if da.sizes["time"] != ds.sizes["time"] or not np.array_equal(
            da.time.values, ds.time.values
        ):
            raise ReadError(
                path,
                f"directional companion {cp}: times differ from the spectrum's: "
                f"{_first_difference(da.time.values, ds.time.values)}; "
                "pass companions=False to read the spectrum alone",
            )
        name = str(da.name)
        ds[name] = (("time", "freq"), da.values, dict(da.attrs))
        ds[name].attrs.pop("records_skipped", None)
        ds.attrs[f"{name}_source_file"] = str(cp)
        ds.attrs["missing_values_replaced"] = int(ds.attrs["missing_values_replaced"]) + int(
            da.attrs["missing_values_replaced"]
        )
        got[kind] = da.values
    values = moments_from_polar(got.get("alpha1"), got.get("r1"), got.get("alpha2"), got.get("r2"))
    src = "derived: a1 = r1 cos(alpha1), b1 = r1 sin(alpha1), a2 = r2 cos(2 alpha2), " \
          "b2 = r2 sin(2 alpha2)"
    for name, da in moment_variables(values, src).items():
        ds[name] = da
    return ds


def read_ndbc_realtime(
    path: PathLike,
    *,
    companions: bool | Mapping[str, PathLike] = True,
    timezone: str | None = None,
) -> xr.Dataset:
    """Read an NDBC realtime spectral file (``.data_spec``), newest-first, into time order.

    Parameters
    ----------
    path : path
        The ``.data_spec`` file.
    companions : bool or mapping
        ``True``: also read ``<stem>.swdir``, ``.swdir2``, ``.swr1``, ``.swr2`` next
        to it, those that exist: ``dir`` (α1, mean direction, coming from),
        ``dir2`` (α2), ``r1``, ``r2``.  A mapping ``{"alpha1": path, "alpha2":
        path, "r1": path, "r2": path}`` (any subset) names them; ``False`` reads
        the density alone.  No companion found: a non-directional Dataset.
    timezone : str, optional
        Only ``"UTC"`` (or an equivalent) is accepted: NDBC times are UTC.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` in m²/Hz, ``sep_freq(time)`` in Hz, and the
        directional variables when found: ``dir``, ``dir2`` (degrees), ``r1``,
        ``r2``, and the moments ``a1 = r1 cos α1``, ``b1 = r1 sin α1``,
        ``a2 = r2 cos 2α2``, ``b2 = r2 sin 2α2`` (each pair where both files are
        there) in the nautical coming-from angle.

    Raises
    ------
    ReadError
        Header not an NDBC realtime header, malformed pairs, text in numeric
        fields, non-increasing or changing frequencies; names file and line.
        A companion that cannot be read, or whose times or frequencies differ
        from the spectrum's (the message names it).
    """
    time, freq, efth, sep, n_missing, skipped = _read_pairs(
        path, with_sep=True, what="spectral density", sentinels=NDBC_DENSITY_SENTINELS
    )
    if n_missing:
        warn(path, f"{n_missing} missing-value sentinel(s) (999.00, 9.999) set to NaN")
    time, zone = apply_time_zone(path, time, timezone, _NDBC_UTC)
    attrs = {**_station_from_name(path), **zone}
    extra = {
        "sep_freq": xr.DataArray(
            sep, dims=("time",), attrs={"units": "Hz", "long_name": "separation frequency"}
        )
    }
    ds = spectra_dataset(
        path, time, freq, efth, fmt="ndbc_realtime", n_missing=n_missing, attrs=attrs, extra=extra
    )
    ds.attrs["records_skipped"] = skipped
    return _attach_companions(ds, path, _find_companions(path, companions, historical=False))
