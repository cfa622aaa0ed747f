"""NDBC realtime spectral files (``.data_spec``), read into a Dataset in time order.

A realtime file (``41010.data_spec``) lists the newest record first, each with
the date, the separation frequency (Hz) and ``E(f) (f)`` pairs, the spectral
density in m²/Hz at frequency ``f`` in Hz (the layout:
:mod:`estuarywaves.io.ndbc_records`).  Missing values, as NDBC documents them:
spectral density ``999.00``, separation frequency ``9.999``; any other value,
such as a storm's 99.00 m²/Hz, is data.  The directional companions
``.swdir`` (α1), ``.swdir2`` (α2), ``.swr1`` (r1), ``.swr2`` (r2) lying next to
it are picked up, with the moments ``a1 = r1 cos α1``, ``b1 = r1 sin α1``,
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
    mark_moored,
    spectra_dataset,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.ndbc_companions import attach_companions, find_companions
from estuarywaves.io.ndbc_records import NDBC_UTC, parse_realtime, station_from_name
from estuarywaves.io.timezones import apply_time_zone

__all__ = ["read_ndbc_realtime"]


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

    Examples
    --------
    >>> from estuarywaves.io import hm0, read_ndbc_realtime
    >>> spec = read_ndbc_realtime(sample_data / "41010.data_spec")  # with .swdir, .swr1, ...
    >>> dict(spec.sizes), bool(spec["time"].to_index().is_monotonic_increasing)
    ({'time': 149, 'freq': 46}, True)
    >>> round(float(hm0(spec).isel(time=0)), 3)
    0.818
    """
    time, freq, efth, sep, n_missing, skipped = parse_realtime(
        path, with_sep=True, what="spectral density", sentinels=NDBC_DENSITY_SENTINELS
    )
    if n_missing:
        warn(path, f"{n_missing} missing-value sentinel(s) (999.00, 9.999) set to NaN")
    time, zone = apply_time_zone(path, time, timezone, NDBC_UTC)
    attrs = {**station_from_name(path), **zone}
    extra = {
        "sep_freq": xr.DataArray(
            sep, dims=("time",), attrs={"units": "Hz", "long_name": "separation frequency"}
        )
    }
    ds = spectra_dataset(
        path, time, freq, efth, fmt="ndbc_realtime", n_missing=n_missing, attrs=attrs, extra=extra
    )
    ds.attrs["records_skipped"] = skipped
    return mark_moored(
        attach_companions(ds, path, find_companions(path, companions, historical=False)))


def _is_ndbc_realtime(probe: Probe) -> bool:
    up = probe.tokens
    return (probe.container == "text" and probe.first.startswith("#")
            and up[:5] == ["YY", "MM", "DD", "HH", "MM"] and len(up) > 5 and up[5] == "SEP_FREQ")


FORMATS = (
    Format("ndbc_realtime", "spectra",
           "NDBC realtime .data_spec text (with .swdir/.swdir2/.swr1/.swr2 companions)",
           read_ndbc_realtime, _is_ndbc_realtime, order=20, options=("timezone",)),
)
