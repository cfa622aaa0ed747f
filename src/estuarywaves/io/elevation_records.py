"""``read_elevation``: any supported surface-elevation record, format detected from content.

The formats are those of the family ``"elevation"`` in :mod:`estuarywaves.io.registry`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, read_head
from estuarywaves.io.adcp_pressure import pressure_from_dolfyn, read_pressure_elevation
from estuarywaves.io.detect import netcdf_probe
from estuarywaves.io.formats import Probe
from estuarywaves.io.registry import descriptions, formats, recognise
from estuarywaves.records.qc import QCOptions

__all__ = ["read_elevation", "ELEVATION_FORMATS", "ELEVATION_SOURCES", "sniff_elevation"]

#: Elevation-record formats known to :func:`read_elevation`.
ELEVATION_FORMATS: dict[str, str] = descriptions("elevation")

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
        return recognise(netcdf_probe(path, head), "elevation") or "netcdf_unknown"
    kind = recognise(Probe(path, "binary", head), "elevation")
    if kind is not None:
        return kind
    try:
        text = head.decode("utf-8-sig", errors="strict")
    except UnicodeDecodeError:
        return "unknown"
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        return "empty"
    return recognise(Probe(path, "text", head, lines=lines), "elevation") or "unknown"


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

    Examples
    --------
    >>> from estuarywaves.io import read_elevation
    >>> record = read_elevation(sample_data / "067.20201225_1200.20201225_1600.nc")  # CDIP xyz
    >>> dict(record.sizes), record.attrs["sensor_kind"], record.attrs["sample_rate_hz"]
    ({'time': 20480}, 'waverider', 1.28)
    >>> round(4 * float(record["eta"].where(record["good"]).std()), 3)  # 4σ of η, m
    1.17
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
    if kind == "empty":
        raise ReadError(path, "empty file")
    fmt = formats("elevation").get(kind)
    if fmt is None or fmt.reader is None or fmt.guess_can_open is None:
        known = "; ".join(f"{k}: {v}" for k, v in ELEVATION_FORMATS.items())
        raise ReadError(path, f"unrecognised elevation-record format ({kind}); known formats: "
                        f"{known}")
    given = {"units": units, "start": start, "sample_rate": sample_rate, "timezone": timezone,
             "qc": qc, "apply_filter_delay": apply_filter_delay}
    ds = fmt.read(path, given)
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
