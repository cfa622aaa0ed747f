"""``read_elevation``: any supported surface-elevation record, format detected from content."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, read_head
from estuarywaves.io.adcp_pressure import pressure_from_dolfyn, read_pressure_elevation
from estuarywaves.io.cdip_xyz import cdip_layout, read_cdip_xyz
from estuarywaves.io.cf_elevation import find_elevation_variable, read_cf_elevation
from estuarywaves.io.elevation_text import (
    has_time_column,
    read_elevation_text,
    text_columns,
    text_fields,
)
from estuarywaves.io.signature_ast import read_signature_ast
from estuarywaves.io.spotter import is_spotter_csv_header, read_spotter_csv, read_spotter_netcdf
from estuarywaves.records.qc import QCOptions

__all__ = ["read_elevation", "ELEVATION_FORMATS", "ELEVATION_SOURCES", "sniff_elevation"]

#: Elevation-record formats known to :func:`read_elevation`.
ELEVATION_FORMATS: dict[str, str] = {
    "cdip_xyz": "CDIP netCDF with an XYZ group or the flat xyzZDisplacement ... variables "
    "(Waverider displacements z, x, y)",
    "spotter_netcdf": "Spotter displacement netCDF (tsdat layout: time, x, y, z, qc_z, fs)",
    "spotter_csv": "Spotter FLT CSV (millis,GPS_Epoch_Time(s),outx(mm),outy(mm),outz(mm))",
    "cf_elevation": "CF netCDF of one surface elevation (by standard_name or name: eta, "
    "elevation, water_level, heave, ...) along a CF time coordinate",
    "elevation_text": "text/CSV of time (seconds or ISO) and elevation, optional header; more "
    "columns under a header naming the time and elevation columns",
    "signature_ast": "Nortek Signature .ad2cp or dolfyn netCDF with dist_ast "
    "(needs estuarywaves[adcp])",
    "adcp_pressure": "an ADCP's pressure record (Nortek .ad2cp/.wpr, TRDI PD0, dolfyn netCDF) "
    "converted by the linear transfer function: read_elevation(..., source='pressure', "
    "sensor_height=...) (needs estuarywaves[adcp])",
}

#: Where an elevation comes from: the surface itself, or a pressure record.
ELEVATION_SOURCES = ("surface", "pressure")

#: ADCP formats (of :func:`estuarywaves.io.detect.sniff`) whose pressure dolfyn reads.
_PRESSURE_KINDS = ("nortek_ad2cp", "nortek_awac", "trdi_pd0", "adcp_netcdf")

_HDF5 = b"\x89HDF\r\n\x1a\n"


_PRESSURE_STANDARD_NAMES = ("sea_water_pressure", "sea_water_pressure_due_to_sea_water")


def _cf_pressure_variable(path: PathLike) -> str | None:
    """The pressure variable of a CF netCDF pressure logger (None: not such a file)."""
    try:
        with xr.open_dataset(path) as ds:
            found = [str(n) for n, v in ds.data_vars.items() if v.ndim == 1
                     and np.issubdtype(ds[v.dims[0]].dtype, np.datetime64)
                     and (v.attrs.get("standard_name") in _PRESSURE_STANDARD_NAMES
                          or str(n).lower() == "pressure")]
    except (OSError, ValueError, KeyError):
        return None
    return found[0] if len(found) == 1 else None


def _has_cf_elevation(path: PathLike) -> bool:
    """Whether a netCDF file has one surface-elevation variable (:mod:`~.cf_elevation`)."""
    try:
        with xr.open_dataset(path, decode_times=False) as ds:
            find_elevation_variable(ds, path)
    except (ReadError, OSError, ValueError):
        return False
    return True


def sniff_elevation(path: PathLike) -> str:
    """The format of an elevation record, from its content (a key of :data:`ELEVATION_FORMATS`,
    or ``"empty"``, ``"netcdf_unknown"``, ``"unknown"``)."""
    p = Path(path)
    if p.is_dir():
        raise ReadError(path, "is a directory, expected a data file")
    head = read_head(path, 4096)
    if not head:
        return "empty"
    if head.startswith(_HDF5) or head[:4] in (b"CDF\x01", b"CDF\x02", b"CDF\x05"):
        import netCDF4

        try:
            with netCDF4.Dataset(path) as nc:
                groups, names = set(nc.groups), set(nc.variables)
        except (OSError, RuntimeError, ValueError) as exc:
            raise ReadError(path, f"looks like netCDF/HDF5 but cannot be opened ({exc})") from exc
        if cdip_layout(groups, names):
            return "cdip_xyz"
        if "dist_ast" in names:
            return "signature_ast"
        if {"time", "z"} <= names and ({"x", "y"} <= names or "qc_z" in names):
            return "spotter_netcdf"
        if _has_cf_elevation(path):
            return "cf_elevation"
        return "netcdf_unknown"
    if head[:2] == b"\xa5\x0a" or head[:2] == b"\xa5\x0c":
        return "signature_ast"
    try:
        text = head.decode("utf-8-sig", errors="strict")
    except UnicodeDecodeError:
        return "unknown"
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        return "empty"
    if is_spotter_csv_header(lines[0]):
        return "spotter_csv"
    fields = text_fields(lines[1 if len(lines) > 1 else 0])
    if len(fields) == 2:
        return "elevation_text"
    header = text_fields(lines[0])
    try:
        float(header[-1])
    except (ValueError, IndexError):
        if len(header) == len(fields) and (text_columns(header) is not None
                                           or has_time_column(header)):
            return "elevation_text"
    return "unknown"


def read_elevation(
    path: PathLike, *, units: str | None = None, start: str | None = None,
    sample_rate: float | None = None, timezone: str | None = None,
    sensor_kind: str | None = None, qc: bool | QCOptions = True,
    apply_filter_delay: bool = True, source: str = "surface",
    sensor_height: float | None = None, depth: float | None = None, current: float = 0.0,
    max_gain: float = 10.0,
) -> xr.Dataset:
    """Read any supported surface-elevation record; the format is detected from the content.

    Parameters
    ----------
    path : path
        One of :data:`ELEVATION_FORMATS`.
    units, start, sample_rate, timezone : optional
        For records that do not state them (plain text; see
        :func:`~estuarywaves.io.elevation_text.read_elevation_text`).  ``timezone``
        also sets the clock zone of Signature AST.
    sensor_kind : {"fixed", "surface_following", "waverider", "spotter"}, optional
        Override the kind implied by the format (CDIP: waverider, Spotter:
        spotter, text, AST and pressure: fixed).
    qc : bool or QCOptions
        Run the record QC (:mod:`estuarywaves.records.qc`; default on).
    apply_filter_delay : bool
        CDIP: shift the times by ``FilterDelay`` (see :mod:`estuarywaves.io.cdip_xyz`).
    source : {"surface", "pressure"}
        ``"surface"`` (default): the elevation the file records (displacements,
        surface tracking).  ``"pressure"``: an ADCP file's pressure record
        converted by the linear transfer function with a stated cut-off
        (:func:`~estuarywaves.io.adcp_pressure.read_pressure_elevation`; the ADCP
        format is detected from the content).
    sensor_height, depth, current, max_gain : optional
        For ``source="pressure"``: the pressure sensor's height above the bed (m;
        required unless the file has dolfyn's ``h_deploy``), the mean depth (m;
        default from each block's mean pressure), a uniform current along the
        waves (m/s; default 0) and the largest gain ``1/K_p`` (default 10).

    Returns
    -------
    xarray.Dataset
        ``eta(time)`` in m against UTC ``time`` (``attrs["time_zone"]``),
        ``qc_flag`` and ``good``; ``attrs`` ``sensor_kind``, ``sample_rate_hz``,
        ``qc_count_<reason>`` (see :mod:`estuarywaves.io.elevation_common`).

    Raises
    ------
    ReadError
        Unrecognised format (lists the known ones) or the reader rejects the file.
    """
    if source not in ELEVATION_SOURCES:
        raise ValueError(f"source must be one of {', '.join(ELEVATION_SOURCES)}, got {source!r}")
    if source == "pressure":
        from estuarywaves.io.detect import ADCP_FORMATS, sniff

        adcp = sniff(path)
        logger = _cf_pressure_variable(path) if adcp not in _PRESSURE_KINDS else None
        if adcp not in _PRESSURE_KINDS and logger is None:
            raise ReadError(path, f"source='pressure' needs an ADCP file with a pressure record "
                            f"({', '.join(ADCP_FORMATS[k] for k in _PRESSURE_KINDS)}) or a "
                            "CF netCDF with a pressure(time) variable (name pressure or "
                            f"standard_name {' or '.join(_PRESSURE_STANDARD_NAMES)}); this "
                            f"file is {adcp}")
        if logger is None:
            ds = read_pressure_elevation(path, sensor_height=sensor_height, depth=depth,
                                         current=current, max_gain=max_gain,
                                         timezone=timezone, qc=qc)
        else:
            with xr.open_dataset(path) as raw:
                raw.load()
            ds = pressure_from_dolfyn(path, raw, sensor_height=sensor_height, depth=depth,
                                      current=current, max_gain=max_gain,
                                      timezone=timezone or "UTC", variable=logger, qc=qc)
            ds.attrs["time_note"] = ("CF time coordinate (UTC)" if timezone is None
                                     else f"times in {timezone}, converted to UTC")
        return _override_kind(ds, sensor_kind)
    kind = sniff_elevation(path)
    if kind == "netcdf_unknown":
        import netCDF4

        with netCDF4.Dataset(path) as nc:
            has_p = "pressure" in nc.variables
        if has_p:
            raise ReadError(path, "no surface-elevation variable, but a pressure record: read "
                            "it with source='pressure' and the sensor_height (m above the bed)")
    if kind == "cdip_xyz":
        ds = read_cdip_xyz(path, apply_filter_delay=apply_filter_delay, qc=qc)
    elif kind == "spotter_netcdf":
        ds = read_spotter_netcdf(path, qc=qc)
    elif kind == "spotter_csv":
        ds = read_spotter_csv(path, qc=qc, sample_rate=sample_rate)
    elif kind == "elevation_text":
        ds = read_elevation_text(path, units=units, start=start, sample_rate=sample_rate,
                                 timezone=timezone, qc=qc)
    elif kind == "cf_elevation":
        ds = read_cf_elevation(path, units=units, sample_rate=sample_rate, qc=qc)
    elif kind == "signature_ast":
        ds = read_signature_ast(path, timezone=timezone, qc=qc)
    elif kind == "empty":
        raise ReadError(path, "empty file")
    else:
        known = "; ".join(f"{k}: {v}" for k, v in ELEVATION_FORMATS.items())
        raise ReadError(path, f"unrecognised elevation-record format ({kind}); known formats: "
                        f"{known}")
    return _override_kind(ds, sensor_kind)


def _override_kind(ds: xr.Dataset, sensor_kind: str | None) -> xr.Dataset:
    if sensor_kind is not None and sensor_kind != ds.attrs["sensor_kind"]:
        from estuarywaves.io.elevation_common import SENSOR_KINDS

        if sensor_kind not in SENSOR_KINDS:
            raise ValueError(f"sensor_kind must be one of {sorted(SENSOR_KINDS)}, "
                             f"got {sensor_kind!r}")
        ds.attrs["sensor_kind"] = sensor_kind
        ds.attrs["sensor_description"] = SENSOR_KINDS[sensor_kind]
    return ds
