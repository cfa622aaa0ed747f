"""Elevation records in a CF netCDF file of any layout (laser, radar, wave staff, buoy).

The elevation is the one 1-D numeric variable that says it is a surface
elevation: by its ``standard_name`` (:data:`ELEVATION_STANDARD_NAMES`), else by
its name (:data:`ELEVATION_NAMES`, case-insensitive); several candidates are an
error that lists them (give ``variable=``).  Its unit is its ``units``
attribute (m, cm, mm, ft and their spelled-out forms), else ``units=``, else an
error.  The times are its dimension's coordinate (CF-decoded; a CF time unit
without a zone is UTC), else a start (``time_coverage_start``) and a sample
rate attribute (:data:`RATE_ATTRIBUTES`).  Missing values are the masked ones
(``_FillValue``, ``missing_value``, out of ``valid_min``/``valid_max`` are
``range``); an ancillary flag variable with ``flag_values`` and
``flag_meanings`` rejects the samples whose meaning says ``fail``, ``bad``,
``suspect`` or ``missing`` (as ``file_flag``; e.g. the QARTOD flags 3, 4, 9).
The sensor: ``platform_heave`` (or a ``heave`` name) is a surface-following
buoy; anything else a fixed sensor, unless ``sensor_kind=``.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import xarray as xr

from estuarywaves.io._common import MissingUnitError, PathLike, ReadError
from estuarywaves.io.elevation_common import elevation_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.records.qc import QCOptions

__all__ = ["read_cf_elevation", "find_elevation_variable", "ELEVATION_STANDARD_NAMES",
           "ELEVATION_NAMES", "RATE_ATTRIBUTES"]

#: CF standard names of a surface elevation.
ELEVATION_STANDARD_NAMES = (
    "sea_surface_height_above_mean_sea_level", "sea_surface_height_above_geoid",
    "sea_surface_height", "sea_surface_elevation", "sea_surface_height_above_sea_level",
    "water_surface_height_above_reference_datum", "platform_heave",
)
#: Variable names of a surface elevation (lower case).
ELEVATION_NAMES = ("eta", "elevation", "surface_elevation", "sea_surface_elevation",
                   "water_level", "wave_elevation", "ssh", "zeta", "heave", "z")
#: Global or variable attributes that give the sample rate (Hz).
RATE_ATTRIBUTES = ("sample_rate_hz", "sample_rate", "sampling_rate", "sampling_frequency",
                   "fs", "SampleRate")

_UNITS = {"m": 1.0, "meter": 1.0, "meters": 1.0, "metre": 1.0, "metres": 1.0,
          "cm": 0.01, "centimeter": 0.01, "centimeters": 0.01, "mm": 0.001,
          "millimeter": 0.001, "millimeters": 0.001, "ft": 0.3048, "feet": 0.3048}
_BAD_MEANING = re.compile(r"fail|bad|suspect|missing", re.IGNORECASE)


def find_elevation_variable(ds: xr.Dataset, path: PathLike, variable: str | None = None) -> str:
    """The name of the elevation variable of ``ds`` (module docstring), or a ReadError."""
    if variable is not None:
        if variable not in ds.variables:
            raise ReadError(path, f"variable {variable!r} is missing; variables: "
                            f"{', '.join(map(str, ds.variables))}")
        return variable
    one_d = [str(n) for n, v in ds.data_vars.items()
             if v.ndim == 1 and v.dtype.kind in "iuf"]
    by_standard = [n for n in one_d
                   if ds[n].attrs.get("standard_name") in ELEVATION_STANDARD_NAMES]
    by_name = [n for n in one_d if n.lower() in ELEVATION_NAMES]
    for found in (by_standard, by_name):
        if len(found) == 1:
            return found[0]
        if len(found) > 1:
            raise ReadError(path, f"several elevation variables ({', '.join(found)}): give "
                            "variable=")
    raise ReadError(path, "no surface-elevation variable: expected a 1-D variable with "
                    f"standard_name in {ELEVATION_STANDARD_NAMES} or named one of "
                    f"{ELEVATION_NAMES}")


def _times(ds: xr.Dataset, var: xr.DataArray, path: PathLike, fs_given: float | None):
    """``(times datetime64[ns], sample rate or None, zone, note)`` of the variable."""
    dim = var.dims[0]
    if dim in ds.coords and np.issubdtype(ds[dim].dtype, np.datetime64):
        return ds[dim].values.astype("datetime64[ns]"), fs_given, "UTC", "CF time coordinate"
    rate = fs_given
    for source in (var.attrs, ds.attrs):
        for key in RATE_ATTRIBUTES:
            if rate is None and key in source:
                rate = float(np.asarray(source[key]).ravel()[0])
    start = ds.attrs.get("time_coverage_start")
    if rate is None or start is None:
        raise ReadError(path, f"{var.name}: its dimension {dim!r} has no CF time coordinate, "
                        "and the file gives no time_coverage_start with a sample rate "
                        f"({', '.join(RATE_ATTRIBUTES)})")
    try:
        t0 = pd.Timestamp(str(start))
    except ValueError:
        raise ReadError(path, f"time_coverage_start {start!r} is not an ISO time") from None
    zone = "UTC" if t0.tzinfo is not None else "unknown"
    if t0.tzinfo is not None:
        t0 = t0.tz_convert("UTC").tz_localize(None)
    t = np.datetime64(t0.to_datetime64(), "ns") + (np.arange(var.size) * 1e9 / rate).astype(
        "timedelta64[ns]")
    return t, rate, zone, "time_coverage_start + n / sample rate"


def _flagged(ds: xr.Dataset, var: xr.DataArray) -> np.ndarray:
    """Samples an ancillary flag variable rejects (module docstring)."""
    bad = np.zeros(var.size, dtype=bool)
    for name in str(var.attrs.get("ancillary_variables", "")).split():
        if name not in ds.variables or ds[name].shape != var.shape:
            continue
        flag = ds[name]
        values = np.atleast_1d(flag.attrs.get("flag_values", []))
        meanings = str(flag.attrs.get("flag_meanings", "")).split()
        if values.size and values.size == len(meanings):
            rejected = [v for v, m in zip(values, meanings, strict=True) if _BAD_MEANING.search(m)]
            bad |= np.isin(np.asarray(flag.values), rejected)
    return bad


def read_cf_elevation(
    path: PathLike, *, variable: str | None = None, units: str | None = None,
    sample_rate: float | None = None, sensor_kind: str | None = None,
    qc: bool | QCOptions = True,
) -> xr.Dataset:
    """Read the surface elevation of a CF netCDF file (see the module docstring).

    Parameters
    ----------
    path : path
    variable : str, optional
        The elevation variable, when the file has several.
    units : {"m", "cm", "mm", "ft"}, optional
        When the variable states none.
    sample_rate : float, optional
        Hz (default: from the file, else 1 / the median time step).
    sensor_kind : str, optional
        ``"fixed"``, ``"surface_following"`` or ``"waverider"``.
    qc : bool or QCOptions

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.elevation_common`.
    """
    try:
        ds = xr.open_dataset(path, decode_timedelta=False)
    except (OSError, ValueError, RuntimeError) as exc:
        raise ReadError(path, f"cannot be opened as netCDF ({exc})") from exc
    with ds:
        name = find_elevation_variable(ds, path, variable)
        var = ds[name]
        if var.ndim != 1:
            raise ReadError(path, f"{name}: {var.ndim}-D, expected 1-D along time")
        unit = str(var.attrs.get("units", "")).strip() or units
        if unit is None:
            raise MissingUnitError(path, f"{name}: no units attribute")
        if unit.lower() not in _UNITS:
            raise ReadError(path, f"{name}: units {unit!r}, expected a length "
                            f"({', '.join(sorted(_UNITS))})")
        try:
            z = np.asarray(var.values, dtype=float) * _UNITS[unit.lower()]
        except (TypeError, ValueError):
            raise ReadError(path, f"{name}: values are not numbers") from None
        t, fs, zone, note = _times(ds, var, path, sample_rate)
        lo, hi = var.attrs.get("valid_min"), var.attrs.get("valid_max")
        raw = np.asarray(var.values, dtype=float)
        out = np.zeros(raw.size, dtype=bool)
        if lo is not None:
            out |= raw < float(lo)
        if hi is not None:
            out |= raw > float(hi)
        flagged = _flagged(ds, var)
        standard = var.attrs.get("standard_name", "")
    if fs is None:
        sec = (t - t.min()).astype("int64") / 1e9
        d = np.diff(np.sort(sec))
        d = d[d > 0]
        if d.size == 0:
            raise ReadError(path, "cannot infer the sample rate from fewer than 2 distinct times")
        fs = float(f"{1.0 / np.median(d):.6g}")
    kind = sensor_kind or ("surface_following"
                           if standard == "platform_heave" or name.lower() == "heave"
                           else "fixed")
    return elevation_dataset(
        path, t, z, sample_rate=fs, sensor_kind=kind,
        fmt="cf_elevation", file_flag=flagged & ~out, out_of_range=out,
        attrs={"time_zone": zone, "time_note": note, "elevation_variable": name,
               "elevation_unit_in_file": unit}, qc=qc)


def _has_cf_elevation(path: PathLike) -> bool:
    """Whether a netCDF file has one surface-elevation variable."""
    try:
        with xr.open_dataset(path, decode_times=False) as ds:
            find_elevation_variable(ds, path)
    except (ReadError, OSError, ValueError):
        return False
    return True


def _is_cf_elevation(probe: Probe) -> bool:
    return probe.container == "netcdf" and _has_cf_elevation(probe.path)


FORMATS = (
    Format("cf_elevation", "elevation",
           "CF netCDF of one surface elevation (by standard_name or name: eta, "
           "elevation, water_level, heave, ...) along a CF time coordinate",
           read_cf_elevation, _is_cf_elevation, order=40,
           options=("units", "sample_rate", "qc")),
)
