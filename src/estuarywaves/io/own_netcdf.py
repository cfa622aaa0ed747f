"""Spectra netCDF files written by estuarywaves itself (``estuarywaves read --netcdf``).

The layout is the common spectra Dataset (:func:`estuarywaves.io.read_spectra`):
``efth(time, freq)`` in m²/Hz, ``freq`` in Hz, optional ``dir(time, freq)``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ._common import PathLike, ReadError, spectra_dataset
from .timezones import apply_time_zone

__all__ = ["read_spectra_netcdf"]


def read_spectra_netcdf(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read a spectra netCDF in the toolkit's own layout.

    Its times are UTC when the file says so (``time_zone`` attribute, as the
    toolkit writes them); otherwise ``timezone`` states the zone, as for the
    other readers.

    Raises
    ------
    ReadError
        The file cannot be opened, or ``efth`` is not ``(time, freq)``.
    """
    try:
        with xr.open_dataset(path) as nc:
            ds = nc.load()
    except (OSError, ValueError, RuntimeError) as exc:
        raise ReadError(path, f"cannot be opened as netCDF ({exc})") from exc
    if "efth" not in ds or ds["efth"].dims != ("time", "freq"):
        dims = ds["efth"].dims if "efth" in ds else None
        raise ReadError(path, f"variable efth: expected dims (time, freq), got {dims}")
    units = ds["freq"].attrs.get("units", "Hz")
    if units != "Hz":
        raise ReadError(path, f"variable freq: expected units Hz, got {units!r}")
    direction = ds["dir"].values if "dir" in ds and ds["dir"].dims == ("time", "freq") else None
    zone_keys = ("time_zone", "source_time_zone", "time_zone_method")
    keep = {k: v for k, v in ds.attrs.items()
            if k not in ("source_file", "source_format", *zone_keys)}
    file_zone = None
    if ds.attrs.get("time_zone") == "UTC":
        file_zone = ("UTC", "the file's time_zone attribute")
    time, zone = apply_time_zone(path, ds["time"].values, timezone, file_zone)
    keep.update(zone)
    out = spectra_dataset(
        path, time, ds["freq"].values, np.asarray(ds["efth"].values, float),
        fmt="estuarywaves_netcdf", direction=direction, attrs=keep,
    )
    return out
