"""Opening netCDF files with errors that name the file, group and variable."""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError

__all__ = ["open_netcdf", "require", "netcdf_groups"]


def open_netcdf(path: PathLike, group: str | None = None) -> xr.Dataset:
    """Open ``path`` (optionally one group) with xarray's netCDF4 engine, loaded in memory.

    Raises
    ------
    ReadError
        The file is missing, not netCDF/HDF5, truncated, or lacks the group.
    """
    try:
        with xr.open_dataset(path, group=group, engine="netcdf4") as ds:
            return ds.load()
    except FileNotFoundError as exc:
        raise ReadError(path, "no such file") from exc
    except (OSError, ValueError, RuntimeError, KeyError, IndexError, TypeError) as exc:
        where = f"group {group!r}: " if group else ""
        raise ReadError(
            path, f"{where}cannot be read as netCDF ({type(exc).__name__}: {exc})"
        ) from exc


def netcdf_groups(path: PathLike) -> list[str]:
    """Names of the top-level groups of a netCDF-4 file (empty for a flat file)."""
    import netCDF4

    try:
        with netCDF4.Dataset(path) as nc:
            return list(nc.groups)
    except (OSError, ValueError, RuntimeError) as exc:
        raise ReadError(path, f"cannot be read as netCDF ({exc})") from exc


def require(path: PathLike, ds: xr.Dataset, names: tuple[str, ...], what: str) -> xr.DataArray:
    """The first of ``names`` present in ``ds``; else a ReadError naming what was expected."""
    for n in names:
        if n in ds.variables:
            return ds[n]
    raise ReadError(path, f"no {what} variable: expected one of {', '.join(names)}")


def as_float(da: xr.DataArray) -> np.ndarray:
    """Values of ``da`` as a float ndarray."""
    return np.asarray(da.values, dtype=float)
