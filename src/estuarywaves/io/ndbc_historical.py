"""NDBC historical spectral density text files (``swden``), read into a Dataset.

A historical file (``41010w2018.txt[.gz]``, gzip or not) holds the spectral
density ``E(f)`` in m²/Hz at the band centre frequencies of its header, one
record per line, oldest first (the layouts: :mod:`estuarywaves.io.ndbc_records`).
Missing values, as NDBC documents them: ``999.00`` (``999`` in older files);
any other value, such as a storm's 99.00 m²/Hz, is data.  The directional
companions ``d`` (α1), ``i`` (α2), ``j`` (r1), ``k`` (r2) lying next to it are
picked up, with the moments ``a1 = r1 cos α1``, ``b1 = r1 sin α1``,
``a2 = r2 cos 2α2``, ``b2 = r2 sin 2α2`` (:mod:`estuarywaves.io.ndbc_companions`).

Times: NDBC reports in UTC (NDBC measurement descriptions); the times are
returned as they are, with ``attrs["time_zone"] = "UTC"``.
"""

from __future__ import annotations

from collections.abc import Mapping

import xarray as xr

from estuarywaves.io._common import (
    NDBC_DENSITY_SENTINELS,
    PathLike,
    count_missing,
    mark_moored,
    spectra_dataset,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.ndbc_companions import attach_companions, find_companions
from estuarywaves.io.ndbc_records import NDBC_UTC, parse_historical, station_from_name
from estuarywaves.io.timezones import apply_time_zone

__all__ = ["read_ndbc_swden"]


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
        Directional companions (see :mod:`estuarywaves.io.ndbc_companions`): ``True`` looks for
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

    Examples
    --------
    >>> from estuarywaves.io import hm0, read_ndbc_swden
    >>> spec = read_ndbc_swden(sample_data / "41010w2019part.txt.gz")  # with its d, i, j, k files
    >>> dict(spec.sizes), sorted(v for v in ("a1", "b1", "dir") if v in spec)
    ({'time': 99, 'freq': 47}, ['a1', 'b1', 'dir'])
    >>> round(float(hm0(spec).isel(time=0)), 3)
    1.902
    """
    raw_time, freq, vals, skipped = parse_historical(path, "spectral density")
    time, zone = apply_time_zone(path, raw_time, timezone, NDBC_UTC)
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
        attrs={**station_from_name(path), **zone},
    )
    ds.attrs["records_skipped"] = skipped
    return mark_moored(
        attach_companions(ds, path, find_companions(path, companions, historical=True)))


def _is_ndbc_swden(probe: Probe) -> bool:
    return probe.container == "text" and probe.tokens[:4] in (["YY", "MM", "DD", "HH"],
                                                              ["YYYY", "MM", "DD", "HH"])


FORMATS = (
    Format("ndbc_swden", "spectra",
           "NDBC historical spectral density text (swden; 2/4-digit year, "
           "with or without minutes, optionally gzip; with d/i/j/k directional companions)",
           read_ndbc_swden, _is_ndbc_swden, order=40, options=("timezone",)),
)
