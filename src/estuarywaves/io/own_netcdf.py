"""Spectra netCDF files written by estuarywaves itself (``estuarywaves read --netcdf``).

The layout is the common spectra Dataset (:func:`estuarywaves.io.read_spectra`):
``efth(time, freq)`` in m²/Hz, ``freq`` in Hz, optional ``dir(time, freq)``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ._common import PathLike, ReadError, spectra_dataset

__all__ = ["read_spectra_netcdf"]


def read_spectra_netcdf(path: PathLike) -> xr.Dataset:
    """Read a spectra netCDF in the toolkit's own layout.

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
    keep = {k: v for k, v in ds.attrs.items() if k not in ("source_file", "source_format")}
    out = spectra_dataset(
        path, ds["time"].values, ds["freq"].values, np.asarray(ds["efth"].values, float),
        fmt="estuarywaves_netcdf", direction=direction, attrs=keep,
    )
    return out
