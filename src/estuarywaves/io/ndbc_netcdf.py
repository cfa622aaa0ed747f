"""NDBC spectral wave netCDF files (the DODS/THREDDS ``swden`` product, COARDS).

Variables used: ``spectral_wave_density(time, frequency, latitude, longitude)``
in (m·m)/Hz, and when present ``mean_wave_dir`` (α1, degrees true, coming
from), ``principal_wave_dir`` (α2), ``wave_spectrum_r1``, ``wave_spectrum_r2``.
Fill values and the NDBC sentinels ``999``/``999.0`` become NaN and are counted.
"""

from __future__ import annotations

import re

import numpy as np
import xarray as xr

from ._common import PathLike, ReadError, count_missing, spectra_dataset, warn
from .netcdf_util import as_float, open_netcdf, require

__all__ = ["read_ndbc_netcdf"]


def _squeeze(path: PathLike, da: xr.DataArray, name: str) -> xr.DataArray:
    extra = [d for d in da.dims if d not in ("time", "frequency")]
    for d in extra:
        if da.sizes[d] != 1:
            raise ReadError(
                path,
                f"variable {name}: dimension {d!r} has size {da.sizes[d]}, "
                "expected a single station (size 1)",
            )
    da = da.squeeze(extra, drop=True)
    if set(da.dims) != {"time", "frequency"}:
        raise ReadError(path, f"variable {name}: dims {da.dims}, expected (time, frequency)")
    return da.transpose("time", "frequency")


def read_ndbc_netcdf(path: PathLike) -> xr.Dataset:
    """Read an NDBC spectral-wave netCDF file.

    Parameters
    ----------
    path : path
        The file (e.g. ``42098w9999.nc``).

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` m²/Hz, ``dir`` (degrees, coming from) when the
        file has ``mean_wave_dir``; ``dir2``, ``r1``, ``r2`` likewise; station
        metadata (``station_id``, ``latitude``, ``longitude``, ``station_name``).

    Raises
    ------
    ReadError
        Not netCDF, no ``spectral_wave_density``/``frequency``, more than one
        station, or invalid frequencies.
    """
    ds = open_netcdf(path)
    dens = _squeeze(
        path,
        require(path, ds, ("spectral_wave_density",), "spectral density"),
        "spectral_wave_density",
    )
    freq = as_float(require(path, ds, ("frequency",), "frequency"))
    efth, n_missing = count_missing(as_float(dens), (999.0, 9999.0, -999.0, -9999.0))
    extra: dict[str, xr.DataArray] = {}
    direction = None
    n_dir_missing = 0
    for src, name, units in (
        ("mean_wave_dir", "dir", "degree"),
        ("principal_wave_dir", "dir2", "degree"),
        ("wave_spectrum_r1", "r1", "1"),
        ("wave_spectrum_r2", "r2", "1"),
    ):
        if src not in ds.variables:
            continue
        vals, n = count_missing(as_float(_squeeze(path, ds[src], src)), (999.0, 9999.0, -999.0))
        n_dir_missing += n
        if name == "dir":
            direction = vals
        else:
            if name in ("r1", "r2"):
                vals = np.where((vals < 0) | (vals > 1), np.nan, vals)
            extra[name] = xr.DataArray(
                vals,
                dims=("time", "freq"),
                attrs={"units": units, "long_name": ds[src].attrs.get("long_name", src)},
            )
    if n_missing:
        warn(path, f"{n_missing} missing spectral density value(s) set to NaN")
    attrs: dict[str, object] = {
        "station_id": str(ds.attrs.get("station", "")) or None,
        "station_name": ds.attrs.get("comment"),
        "institution": ds.attrs.get("institution"),
    }
    for c, key in (("latitude", "latitude"), ("longitude", "longitude")):
        if c in ds.variables and ds[c].size == 1:
            attrs[key] = float(ds[c].values.ravel()[0])
    if "latitude" not in attrs and isinstance(ds.attrs.get("location"), str):
        m = re.match(r"\s*([\d.]+)\s*([NS])\s+([\d.]+)\s*([EW])", ds.attrs["location"])
        if m:
            attrs["latitude"] = float(m.group(1)) * (1 if m.group(2) == "N" else -1)
            attrs["longitude"] = float(m.group(3)) * (1 if m.group(4) == "E" else -1)
    if "time" not in ds.coords:
        raise ReadError(path, "no time coordinate")
    out = spectra_dataset(
        path,
        ds["time"].values,
        freq,
        efth,
        fmt="ndbc_netcdf",
        direction=direction,
        n_missing=n_missing + n_dir_missing,
        attrs=attrs,
        extra=extra,
    )
    return out
