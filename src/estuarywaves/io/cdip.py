"""CDIP netCDF wave files: flat files and the grouped realtime/OPeNDAP product.

Three layouts are recognised:

* grouped (netCDF-4 groups ``Wave``, ``Meta``, ...): ``Wave/EnergyDensity(t, f)``,
  ``Wave/Bandwidth(f)``, ``Wave/MeanDirection``, ``Wave/Hs``; station metadata
  in ``Meta`` (name, deploy latitude/longitude, water depth);
* CDIP archive flat files: ``waveEnergyDensity(waveTime, waveFrequency)``,
  ``waveBandwidth``, ``waveMeanDirection``, ``waveHs``, ``metaStationName``...;
* tsdat-style flat files (PNNL/MHKiT pipelines): ``wave_energy_density(time,
  frequency)``, ``wave_mean_direction``, ``wave_hs``, attribute ``cdip_station_id``.

Energy density is m²/Hz (the tsdat file labels it "m^2 s", the same thing);
directions are degrees true, coming from.  The directional moments
(``A1, B1, A2, B2``; ``waveA1Value`` ... ``waveB2Value``) become ``a1, b1, a2,
b2(time, freq)``: CDIP defines them in the nautical coming-from angle α
(``MeanDirection = atan2(B1, A1)``, checked on the sample file), which is the
readers' convention, so they are kept as they are; ``Spread`` (``wave_spread``)
becomes ``spread`` (degrees).  Moments outside −1…1 and spreads outside 0-180°
become NaN and are counted.  The file's own ``Hs`` is kept as
variable ``hs_file`` so that ``4 sqrt(Σ efth·df)`` can be checked against it;
``df`` (band width, Hz) is a coordinate, from the file when it has one.
Fill values (−999.99, the value CDIP documents, and −999) become NaN and are
counted.  Times are UTC (CDIP documentation; the time units say so in some
files).  The station's water depth (``Meta/WaterDepth``, ``metaWaterDepth``;
nominal, at deployment) becomes the scalar variable ``water_depth`` (m);
files without it (tsdat) have none.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import (
    MOMENT_NAMES,
    PathLike,
    ReadError,
    band_widths,
    count_missing,
    mark_moored,
    moment_variables,
    spectra_dataset,
    warn,
)
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.netcdf_util import as_float, netcdf_groups, open_netcdf, require
from estuarywaves.io.spectrum_dof import band_dof, record_seconds
from estuarywaves.io.timezones import apply_time_zone, zone_from_units

__all__ = ["read_cdip"]

_SENTINELS = (-999.99, -999.0)
_CDIP_UTC = ("UTC", "CDIP format: times are UTC (CDIP documentation)")


def _layout(path: PathLike) -> tuple[str, xr.Dataset, xr.Dataset | None]:
    groups = netcdf_groups(path)
    if "Wave" in groups:
        wave = open_netcdf(path, group="Wave")
        meta = open_netcdf(path, group="Meta") if "Meta" in groups else None
        return "cdip_grouped", wave, meta
    ds = open_netcdf(path)
    if "waveEnergyDensity" in ds.variables:
        return "cdip_archive", ds, None
    if "wave_energy_density" in ds.variables:
        return "cdip_tsdat", ds, None
    raise ReadError(
        path,
        "not a CDIP wave file: expected group 'Wave' or variable "
        "'waveEnergyDensity' or 'wave_energy_density'",
    )


#: Per layout: energy density, frequency, time, band width, mean direction, Hs.
_NAMES: dict[str, tuple[str, ...]] = {
    "cdip_grouped": ("EnergyDensity", "f", "t", "Bandwidth", "MeanDirection", "Hs"),
    "cdip_archive": (
        "waveEnergyDensity",
        "waveFrequency",
        "waveTime",
        "waveBandwidth",
        "waveMeanDirection",
        "waveHs",
    ),
    "cdip_tsdat": (
        "wave_energy_density",
        "frequency",
        "time",
        "wave_bandwidth",
        "wave_mean_direction",
        "wave_hs",
    ),
}

#: Per layout: the variables of a1, b1, a2, b2 and the spread.
_MOMENT_SOURCES: dict[str, tuple[str, ...]] = {
    "cdip_grouped": ("A1", "B1", "A2", "B2", "Spread"),
    "cdip_archive": ("waveA1Value", "waveB1Value", "waveA2Value", "waveB2Value", "waveSpread"),
    "cdip_tsdat": ("wave_a1_value", "wave_b1_value", "wave_a2_value", "wave_b2_value",
                   "wave_spread"),
}


def read_cdip(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read a CDIP netCDF wave file (grouped or flat).

    Parameters
    ----------
    path : path
        The file.
    timezone : str, optional
        Only ``"UTC"`` (or an equivalent) is accepted: CDIP times are UTC.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` m²/Hz; ``dir(time, freq)`` degrees (coming from);
        ``a1, b1, a2, b2`` and ``spread`` (degrees) where the file has them;
        ``hs_file(time)`` m, the file's significant wave height; coordinate
        ``df(freq)`` Hz; scalar ``water_depth`` (m) where the file has it;
        station metadata in ``attrs``.

    Raises
    ------
    ReadError
        Not a CDIP layout, missing variables, or bad frequency axis.

    Examples
    --------
    >>> from estuarywaves.io import hm0, read_cdip
    >>> spec = read_cdip(sample_data / "cdip.036.c1.20200210.180000_first10days.nc")
    >>> dict(spec.sizes), spec.attrs["time_zone"]
    ({'time': 480, 'freq': 64}, 'UTC')
    >>> round(float(hm0(spec).isel(time=0)), 3), round(float(spec["hs_file"].isel(time=0)), 3)
    (2.074, 2.06)
    """
    layout, ds, meta = _layout(path)
    v_e, v_f, v_t, v_bw, v_dir, v_hs = _NAMES[layout]
    dens = require(path, ds, (v_e,), "energy density")
    freq = as_float(require(path, ds, (v_f,), "frequency"))
    tvar = require(path, ds, (v_t,), "time")
    zone_of_file = zone_from_units(tvar.encoding.get("units", tvar.attrs.get("units")), _CDIP_UTC)
    time, zone = apply_time_zone(path, tvar.values, timezone, zone_of_file)
    if dens.ndim != 2 or dens.shape != (time.size, freq.size):
        raise ReadError(
            path,
            f"variable {v_e}: shape {dens.shape}, expected (time, frequency) "
            f"= {(time.size, freq.size)}",
        )
    efth, n_missing = count_missing(as_float(dens), _SENTINELS)
    if n_missing:
        warn(path, f"variable {v_e}: {n_missing} fill value(s) set to NaN")
    direction = None
    if v_dir in ds.variables and ds[v_dir].shape == dens.shape:
        direction, n = count_missing(as_float(ds[v_dir]), _SENTINELS)
        n_missing += n
    extra: dict[str, xr.DataArray] = {}
    moment_names = _MOMENT_SOURCES[layout]
    found, n = _moments(path, ds, moment_names, dens.shape)
    n_missing += n
    extra.update(moment_variables(found, f"file variables {', '.join(moment_names[:4])}"))
    if "spread" in found:
        extra["spread"] = xr.DataArray(
            found["spread"],
            dims=("time", "freq"),
            attrs={
                "units": "degree",
                "standard_name": "sea_surface_wave_directional_spread",
                "long_name": "directional spread per frequency (CDIP: sqrt(2 (1 - r1)), degrees)",
                "source": f"variable {moment_names[4]}",
            },
        )
    if v_hs in ds.variables and ds[v_hs].shape == (time.size,):
        hs, n = count_missing(as_float(ds[v_hs]), _SENTINELS)
        n_missing += n
        extra["hs_file"] = xr.DataArray(
            hs,
            dims=("time",),
            attrs={
                "units": "m",
                "standard_name": "sea_surface_wave_significant_height",
                "long_name": f"significant wave height reported in the file ({v_hs})",
            },
        )
    for flag in ("FlagPrimary", "waveFlagPrimary", "wave_flag_primary"):
        if flag in ds.variables and ds[flag].shape == (time.size,):
            extra["flag_primary"] = xr.DataArray(
                as_float(ds[flag]),
                dims=("time",),
                attrs={
                    "long_name": "CDIP primary wave QC flag",
                    "flag_values": "1 2 3 4 9",
                    "flag_meanings": "good not_evaluated questionable bad missing",
                },
            )
    if v_bw in ds.variables and ds[v_bw].shape == (freq.size,):
        df = as_float(ds[v_bw])
        df_source = v_bw
    else:
        df = band_widths(freq)
        df_source = "midpoint rule on the centre frequencies"
    if df_source == v_bw:
        rec = record_seconds(path, ds, v_t, ("TimeBounds", "waveTimeBounds"))
        if rec is not None:
            extra["dof"] = band_dof(path, rec[0], df, rec[1], v_bw)
    attrs = _station_attrs(path, ds, meta, layout)
    attrs.update(zone)
    depth = _nominal_depth(path, attrs, layout)
    if depth is not None:
        extra["water_depth"] = depth
    attrs["df_source"] = df_source
    out = spectra_dataset(
        path,
        time,
        freq,
        efth,
        fmt=layout,
        direction=direction,
        n_missing=n_missing,
        attrs=attrs,
        extra=extra,
    )
    out = out.assign_coords(
        df=("freq", df, {"units": "Hz", "long_name": f"band width ({df_source})"})
    )
    return mark_moored(out)


def _moments(
    path: PathLike, ds: xr.Dataset, sources: tuple[str, ...], shape: tuple[int, ...]
) -> tuple[dict[str, np.ndarray], int]:
    """The directional moments and the spread (degrees) the file has, and the values missing.

    Parameters
    ----------
    path : path
        The file, for messages.
    ds : xarray.Dataset
        Its wave group.
    sources : tuple of str
        The variables of a1, b1, a2, b2 and the spread (:data:`_MOMENT_SOURCES`).
    shape : tuple of int
        ``(time, frequency)``, the shape of the energy density.

    Returns
    -------
    found : dict
        ``a1, b1, a2, b2`` (in [−1, 1]) and ``spread`` (in [0, 180]), shape ``shape``,
        with fill values and values outside the range set to NaN (a warning counts them).
    n_missing : int
        Fill values and values outside the range.
    """
    n_missing = 0
    found: dict[str, np.ndarray] = {}
    for name, src in zip((*MOMENT_NAMES, "spread"), sources, strict=True):
        if src not in ds.variables:
            continue
        if ds[src].shape != shape:
            raise ReadError(
                path,
                f"variable {src}: shape {ds[src].shape}, expected (time, frequency) {shape}",
            )
        vals, n = count_missing(as_float(ds[src]), _SENTINELS)
        limit = 180.0 if name == "spread" else 1.0
        bad = np.isfinite(vals) & ((vals < (0.0 if name == "spread" else -limit)) | (vals > limit))
        if bad.any():
            warn(path, f"variable {src}: {int(bad.sum())} value(s) outside its range set to NaN")
            vals = np.where(bad, np.nan, vals)
        n_missing += n + int(bad.sum())
        found[name] = vals
    return found, n_missing


def _station_attrs(
    path: PathLike, ds: xr.Dataset, meta: xr.Dataset | None, layout: str
) -> dict[str, object]:
    """The station's metadata: name, latitude and longitude (degrees), nominal water depth
    (m), CDIP and WMO identifiers, title, institution and the layout of the file."""
    attrs: dict[str, object] = {}
    if layout == "cdip_grouped" and meta is not None:
        for src, key in (
            ("name", "station_name"),
            ("DeployLatitude", "latitude"),
            ("DeployLongitude", "longitude"),
            ("WaterDepth", "water_depth"),
        ):
            if src in meta.variables:
                val = meta[src].values
                attrs[key] = str(val) if key == "station_name" else float(val)
    elif layout == "cdip_archive":
        for src, key in (
            ("metaStationName", "station_name"),
            ("metaDeployLatitude", "latitude"),
            ("metaDeployLongitude", "longitude"),
            ("metaWaterDepth", "water_depth"),
        ):
            if src in ds.variables:
                val = ds[src].values
                attrs[key] = (
                    val.tobytes().decode(errors="ignore").strip("\x00 ")
                    if key == "station_name" and val.dtype.kind == "S"
                    else str(val)
                    if key == "station_name"
                    else float(val)
                )
    else:
        for src, key in (("geospatial_lat_min", "latitude"), ("geospatial_lon_min", "longitude")):
            if src in ds.attrs:
                attrs[key] = float(ds.attrs[src])
    sid = ds.attrs.get("cdip_station_id") or (meta.attrs.get("cdip_station_id") if meta else None)
    if sid is None:
        try:
            import netCDF4

            with netCDF4.Dataset(path) as nc:
                sid = getattr(nc, "cdip_station_id", None)
                attrs["wmo_id"] = getattr(nc, "wmo_id", None)
                attrs["title"] = getattr(nc, "title", None)
        except (OSError, RuntimeError):
            pass
    else:
        attrs["title"] = ds.attrs.get("title")
    attrs["station_id"] = f"CDIP {sid}" if sid else None
    attrs["institution"] = "Coastal Data Information Program (CDIP), SIO/UCSD"
    attrs["cdip_layout"] = layout
    return attrs


def _nominal_depth(path: PathLike, attrs: dict[str, object], layout: str) -> xr.DataArray | None:
    """The nominal water depth at the buoy (m) as a variable, or ``None``.

    A depth in ``attrs["water_depth"]`` that is not finite and positive is removed from
    ``attrs`` (in place) with a warning naming the file's variable.
    """
    depth_var = {"cdip_grouped": "Meta/WaterDepth", "cdip_archive": "metaWaterDepth"}.get(layout)
    depth = attrs.get("water_depth")
    if depth is not None and not (np.isfinite(depth) and depth > 0):
        warn(path, f"variable {depth_var}: water depth {depth!r} is not > 0; not used")
        attrs.pop("water_depth")
        depth = None
    if depth is None:
        return None
    return xr.DataArray(
        float(depth),
        attrs={
            "units": "m",
            "standard_name": "sea_floor_depth_below_mean_sea_level",
            "long_name": "water depth at the buoy, nominal (at deployment; "
            "does not follow the tide)",
            "source": f"{depth_var}",
        },
    )


def _is_cdip(probe: Probe) -> bool:
    return probe.container == "netcdf" and (
        "Wave" in probe.groups or bool({"waveEnergyDensity", "wave_energy_density"} & probe.names))


FORMATS = (
    Format("cdip", "spectra", "CDIP netCDF (grouped realtime product, archive or tsdat flat files)",
           read_cdip, _is_cdip, order=10, options=("timezone",)),
)
