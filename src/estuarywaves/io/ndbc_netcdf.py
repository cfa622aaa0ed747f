"""NDBC spectral wave netCDF files (the DODS/THREDDS ``swden`` product, COARDS).

Variables used: ``spectral_wave_density(time, frequency, latitude, longitude)``
in (m·m)/Hz, and when present ``mean_wave_dir`` (α1, degrees true, coming
from), ``principal_wave_dir`` (α2), ``wave_spectrum_r1``, ``wave_spectrum_r2``.
Fill values and the NDBC sentinels ``999``/``999.0`` become NaN and are counted,
as are directions outside 0-360° and r outside 0-1.  The moments ``a1 … b2``
(nautical coming-from angle) are derived as for the text files,
``a1 = r1 cos α1``, ``b1 = r1 sin α1``, ``a2 = r2 cos 2α2``, ``b2 = r2 sin 2α2``
(see :mod:`estuarywaves.io.ndbc_companions`).
Times are UTC (the time units say so; NDBC documents UTC).  A water depth, when
the file has one (a ``water_depth`` or ``depth`` variable of one value, or a
``water_depth`` global attribute, in m), becomes the scalar ``water_depth``.
"""

from __future__ import annotations

import re

import numpy as np
import xarray as xr

from estuarywaves.io._common import (
    PathLike,
    ReadError,
    check_unit_interval,
    count_missing,
    mark_moored,
    moment_variables,
    moments_from_polar,
    spectra_dataset,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.netcdf_util import as_float, open_netcdf, require
from estuarywaves.io.timezones import apply_time_zone, zone_from_units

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


def read_ndbc_netcdf(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read an NDBC spectral-wave netCDF file.

    Parameters
    ----------
    path : path
        The file (e.g. ``42098w9999.nc``).
    timezone : str, optional
        Only ``"UTC"`` (or an equivalent) is accepted: NDBC times are UTC.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` m²/Hz, ``dir`` (degrees, coming from) when the
        file has ``mean_wave_dir``; ``dir2``, ``r1``, ``r2`` likewise, and the
        moments ``a1 … b2`` where a direction and its r are both there; station
        metadata (``station_id``, ``latitude``, ``longitude``, ``station_name``).

    Raises
    ------
    ReadError
        Not netCDF, no ``spectral_wave_density``/``frequency``, more than one
        station, or invalid frequencies.

    Examples
    --------
    >>> from estuarywaves.io import hm0, read_ndbc_netcdf
    >>> spec = read_ndbc_netcdf(sample_data / "42098w9999.nc")
    >>> dict(spec.sizes), spec.attrs["time_zone"]
    ({'time': 100, 'freq': 64}, 'UTC')
    >>> round(float(hm0(spec).isel(time=0)), 3)
    0.179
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
    polar: dict[str, np.ndarray] = {}
    for src, name, units in (
        ("mean_wave_dir", "dir", "degree"),
        ("principal_wave_dir", "dir2", "degree"),
        ("wave_spectrum_r1", "r1", "1"),
        ("wave_spectrum_r2", "r2", "1"),
    ):
        if src not in ds.variables:
            continue
        vals, n = count_missing(as_float(_squeeze(path, ds[src], src)), (999.0, 9999.0, -999.0))
        if vals.shape != efth.shape:
            raise ReadError(
                path, f"variable {src}: shape {vals.shape}, expected (time, frequency) {efth.shape}"
            )
        n_dir_missing += n
        if name in ("r1", "r2"):
            vals, n_bad = check_unit_interval(path, vals, f"variable {src}")
        else:
            bad = np.isfinite(vals) & ((vals < 0) | (vals > 360))
            n_bad = int(bad.sum())
            if n_bad:
                warn(path, f"variable {src}: {n_bad} direction(s) outside 0-360 set to NaN")
            vals = np.where(bad, np.nan, vals)
        n_dir_missing += n_bad
        polar[name] = vals
        if name == "dir":
            direction = vals
        else:
            extra[name] = xr.DataArray(
                vals,
                dims=("time", "freq"),
                attrs={"units": units, "long_name": ds[src].attrs.get("long_name", src),
                       "source": f"variable {src}"},
            )
    extra.update(
        moment_variables(
            moments_from_polar(polar.get("dir"), polar.get("r1"), polar.get("dir2"),
                               polar.get("r2")),
            "derived: a1 = r1 cos(alpha1), b1 = r1 sin(alpha1), a2 = r2 cos(2 alpha2), "
            "b2 = r2 sin(2 alpha2), alpha1 = mean_wave_dir, alpha2 = principal_wave_dir",
        )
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
    zone_of_file = zone_from_units(
        ds["time"].encoding.get("units", ds["time"].attrs.get("units")),
        ("UTC", "NDBC format: times are UTC (NDBC documentation)"),
    )
    times, zone = apply_time_zone(path, ds["time"].values, timezone, zone_of_file)
    attrs.update(zone)
    depth = _water_depth(path, ds)
    if depth is not None:
        extra["water_depth"] = depth
    out = spectra_dataset(
        path,
        times,
        freq,
        efth,
        fmt="ndbc_netcdf",
        direction=direction,
        n_missing=n_missing + n_dir_missing,
        attrs=attrs,
        extra=extra,
    )
    return mark_moored(out)


def _water_depth(path: PathLike, ds: xr.Dataset) -> xr.DataArray | None:
    """The file's water depth (m) as a scalar DataArray, or None when it has none."""
    for name in ("water_depth", "depth"):
        if name in ds.variables and ds[name].size == 1:
            value, where = float(np.asarray(ds[name].values).ravel()[0]), f"variable {name}"
            break
    else:
        if "water_depth" not in ds.attrs:
            return None
        try:
            value = float(ds.attrs["water_depth"])
        except (TypeError, ValueError):
            warn(path, f"attribute water_depth = {ds.attrs['water_depth']!r} is not a number; "
                 "not used")
            return None
        where = "attribute water_depth"
    if not (np.isfinite(value) and value > 0):
        warn(path, f"{where}: water depth {value!r} is not > 0; not used")
        return None
    return xr.DataArray(
        value,
        attrs={
            "units": "m",
            "standard_name": "sea_floor_depth_below_mean_sea_level",
            "long_name": "water depth at the buoy, nominal (does not follow the tide)",
            "source": where,
        },
    )


def _is_ndbc_netcdf(probe: Probe) -> bool:
    return probe.container == "netcdf" and "spectral_wave_density" in probe.names


FORMATS = (
    Format("ndbc_netcdf", "spectra", "NDBC spectral wave netCDF (DODS, spectral_wave_density)",
           read_ndbc_netcdf, _is_ndbc_netcdf, order=20, options=("timezone",)),
)
