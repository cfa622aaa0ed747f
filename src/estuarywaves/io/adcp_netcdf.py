"""netCDF ADCP profile files: the dolfyn layout (``dolfyn.save``) or this package's own.

A file written from a Dataset returned by :func:`estuarywaves.io.read_adcp`
(``ds.to_netcdf(path)``) is read back as it is (``good`` recomputed from ``qc_flag``).

Variables used: ``vel(dir, range, time)`` in m/s with ``dir`` labels
``E, N, U...`` (earth coordinates), ``range`` (m from the transducer, vertical),
``pressure(time)`` (dbar), optionally ``corr(beam, range, time)``,
``dist_bt(beam, time)`` and ``orientmat``; attributes ``beam_angle``,
``cell_size``, ``orientation`` (``up``/``down``/``AHRS``), ``coord_sys``.
The beam direction is taken from ``orientation`` when it says ``up``/``down``;
for classic Nortek profilers (AWAC, Aquadopp) from bit 0 of the per-ensemble
``status`` byte (the header flag can disagree with it); for AHRS instruments
from the sign of the instrument z axis in ``orientmat``.  Pass
``orientation=`` to override.
The same conversion serves the instrument binaries read through
``mhkit.dolfyn`` (:mod:`estuarywaves.io.dolfyn_binary`).

Times: dolfyn stores the instrument clock.  A zone stated in the file's
``comments`` (e.g. the AWAC sample's "times PDT") is used; otherwise pass
``timezone=`` (see :mod:`estuarywaves.io.timezones`).

Water depth (up-looking): transducer depth plus the transducer's height above
the bed: the ``instrument_height`` keyword, else the file's ``h_deploy``
attribute (dolfyn's deployment height), else
:data:`DEFAULT_INSTRUMENT_HEIGHT` (0.5 m, a typical bottom lander; an
instrument moored above the bed must pass its height).  Down-looking: the
transducer depth plus the bottom-track range where there is bottom track.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, warn
from estuarywaves.io.adcp_common import adcp_dataset, depth_from_pressure
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.netcdf_util import open_netcdf
from estuarywaves.io.timezones import UTC, apply_time_zone, zone_from_text

__all__ = ["read_adcp_netcdf", "from_dolfyn_dataset", "DEFAULT_INSTRUMENT_HEIGHT"]

#: Height of an up-looking transducer above the bed (m) assumed when neither the
#: ``instrument_height`` keyword nor the file gives it: a typical bottom lander.
DEFAULT_INSTRUMENT_HEIGHT = 0.5


def _orientation(path: PathLike, ds: xr.Dataset, given: str | None) -> str:
    if given is not None:
        if given not in ("up", "down"):
            raise ReadError(path, f"orientation must be 'up' or 'down', got {given!r}")
        return given
    o = ds.attrs.get("orientation")
    if isinstance(o, str) and o.lower() in ("up", "down"):
        return o.lower()
    model = str(ds.attrs.get("inst_model", "")).upper()
    if "status" in ds.variables and model.startswith(("AWAC", "AQUADOPP")):
        # classic Nortek instruments: bit 0 of each ensemble's status byte, 1 = down
        bit = np.asarray(ds["status"].values).astype(np.int64) & 1
        return "down" if bit.mean() > 0.5 else "up"
    if "orientation_down" in ds.attrs:
        return "down" if bool(ds.attrs["orientation_down"]) else "up"
    if "orientmat" in ds.variables and ds["orientmat"].ndim == 3:
        # AHRS instruments: the instrument z axis in earth coordinates.
        zz = float(np.nanmedian(ds["orientmat"].values[2, 2, :]))
        if np.isfinite(zz) and abs(zz) > 0.5:
            return "up" if zz > 0 else "down"
    raise ReadError(
        path,
        "cannot tell whether the ADCP looks up or down; pass "
        "orientation='up' or orientation='down'",
    )


def _velocity(path: PathLike, ds: xr.Dataset) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    if "vel" not in ds.variables:
        raise ReadError(path, "no velocity variable 'vel' (dir, range, time)")
    vel = ds["vel"]
    if set(vel.dims) != {"dir", "range", "time"}:
        raise ReadError(path, f"variable vel: dims {vel.dims}, expected (dir, range, time)")
    cs = str(ds.attrs.get("coord_sys", "earth")).lower()
    if cs not in ("earth", "enu"):
        raise ReadError(
            path,
            f"velocities are in {cs!r} coordinates; earth (ENU) coordinates are "
            "needed (rotate with mhkit.dolfyn.rotate2(ds, 'earth') first)",
        )
    labels = [str(x).upper() for x in ds["dir"].values] if "dir" in ds.coords else []
    if len(labels) < 2 or labels[0] != "E" or labels[1] != "N":
        raise ReadError(path, f"variable vel: dir labels {labels}, expected E, N, U...")
    v = vel.transpose("dir", "time", "range").values.astype(float)
    up = v[2] if len(labels) > 2 else None
    return v[0], v[1], up


def _beam_angle(path: PathLike, ds: xr.Dataset, beam_angle: float | None) -> float:
    """The beam angle, degrees from vertical: given, else the file's (25 for an AWAC).

    Parameters
    ----------
    path : path
        Source file, named in errors.
    ds : xarray.Dataset
        Dataset in the dolfyn layout.
    beam_angle : float or None
        The caller's value, which wins.

    Returns
    -------
    float

    Raises
    ------
    ReadError
        Neither given nor in the file.
    """
    if beam_angle is None:
        ba = ds.attrs.get("beam_angle")
        if ba is None and str(ds.attrs.get("inst_model", "")).upper().startswith("AWAC"):
            ba = 25.0
        if ba is None:
            raise ReadError(path, "the file gives no beam angle; pass beam_angle=<degrees>")
        beam_angle = float(ba)
    return beam_angle


def _transducer_depth(
    path: PathLike, ds: xr.Dataset, transducer_depth: float | None, atmospheric_pressure: float
) -> tuple[np.ndarray, int]:
    """Depth of the transducer below the surface per ensemble, m.

    Given, or from the pressure record (dbar) as ``(p − p_atm)·10⁴/(ρ g)``, at
    least 0; pressures outside -1…12000 dbar are unknown depths (NaN).

    Parameters
    ----------
    path : path
        Source file, named in errors.
    ds : xarray.Dataset
        Dataset in the dolfyn layout.
    transducer_depth : float or None
        The caller's constant depth, m.
    atmospheric_pressure : float
        Offset subtracted from the pressure record, dbar.

    Returns
    -------
    depth : ndarray, shape (n_time,)
        m.
    n_bad : int
        Pressure values treated as unknown.

    Raises
    ------
    ReadError
        No depth given and no pressure record.
    """
    if transducer_depth is not None:
        return np.full(ds.sizes["time"], float(transducer_depth)), 0
    if "pressure" not in ds.variables:
        raise ReadError(path, "no pressure record; pass transducer_depth=<metres>")
    p = np.asarray(ds["pressure"].values, dtype=float)
    bad = ~np.isfinite(p) | (p < -1.0) | (p > 12000.0)
    p = np.where(bad, np.nan, p)
    depth = np.maximum(depth_from_pressure(p, atmospheric_dbar=atmospheric_pressure), 0.0)
    depth = np.where(np.isnan(p), np.nan, depth)
    return depth, int(bad.sum())


def _bottom_range(ds: xr.Dataset) -> np.ndarray:
    """Range to the bed of a down-looking ADCP per ensemble, from its bottom track, m.

    Parameters
    ----------
    ds : xarray.Dataset
        Dataset in the dolfyn layout with ``dist_bt`` (per beam, or one series).

    Returns
    -------
    ndarray, shape (n_time,)
        Median over the beams of the positive ranges (a single beam's bad bottom
        track does not flag the column); NaN where no beam has one.
    """
    bt = np.asarray(ds["dist_bt"].transpose(..., "time").values, dtype=float)
    bt = np.where(bt > 0, bt, np.nan)
    if bt.ndim == 2:
        allnan = ~np.isfinite(bt).any(axis=0)
        # median over the beams: a single beam's bad bottom track does not flag the column
        bottom = np.nanmedian(np.where(allnan[None, :], 0.0, bt), axis=0)
        bottom[allnan] = np.nan
    else:
        bottom = bt
    return bottom


def _instrument_attrs(path: PathLike, ds: xr.Dataset) -> dict:
    """The instrument attributes the common ADCP Dataset keeps from the file.

    Parameters
    ----------
    path : path
        Source file, named in errors.
    ds : xarray.Dataset
        Dataset in the dolfyn layout.

    Returns
    -------
    dict
        Make, model, type, serial number, ping rate ``fs_hz`` (Hz or None) and, when
        the file states it, ``pings`` per ensemble.

    Raises
    ------
    ReadError
        ``pings_per_ensemble`` below 1 or not finite.
    """
    attrs = {k: ds.attrs.get(k) for k in ("inst_make", "inst_model", "inst_type", "SerialNum")}
    attrs["fs_hz"] = float(ds.attrs["fs"]) if "fs" in ds.attrs else None
    if "pings_per_ensemble" in ds.attrs:
        # what the file states of its averaging (TRDI fixed leader); the per-ping noise it
        # does not state, so the ensemble noise stays the campaign's default
        pings = float(ds.attrs["pings_per_ensemble"])
        if not (np.isfinite(pings) and pings >= 1):
            raise ReadError(path, f"attribute pings_per_ensemble: {pings!r} is not >= 1")
        attrs["pings"] = pings
    return attrs


def _file_zone(ds: xr.Dataset) -> tuple[str, str] | None:
    """The instrument clock's zone stated in the file's comments, with where it was found.

    Parameters
    ----------
    ds : xarray.Dataset
        Dataset whose ``comments`` or ``comment`` attribute may name a zone.

    Returns
    -------
    (zone, source) or None
    """
    text = " ".join(str(ds.attrs.get(k, "")) for k in ("comments", "comment"))
    found = zone_from_text(text)
    file_zone = None
    if found is not None:
        file_zone = (found[0], f"file comment: {text.strip()!r} ({found[1]} = {found[0]})")
    return file_zone


def _instrument_height(
    ds: xr.Dataset, orient: str, instrument_height: float | None
) -> tuple[float | None, str]:
    """Height of an up-looking transducer above the bed, m, and where it comes from.

    Parameters
    ----------
    ds : xarray.Dataset
        Dataset whose ``h_deploy`` attribute may give the height.
    orient : {"up", "down"}
        Orientation.
    instrument_height : float or None
        The caller's value, which wins.

    Returns
    -------
    height : float or None
        Given, else the file's positive ``h_deploy``, else
        :data:`DEFAULT_INSTRUMENT_HEIGHT` for an up-looking instrument.
    note : str
        Its source.
    """
    height_note = "instrument_height keyword"
    if orient == "up" and instrument_height is None:
        try:
            h_deploy = float(ds.attrs.get("h_deploy", np.nan))
        except (TypeError, ValueError):
            h_deploy = np.nan
        if np.isfinite(h_deploy) and h_deploy > 0:
            instrument_height, height_note = h_deploy, "file attribute h_deploy"
        else:
            instrument_height = DEFAULT_INSTRUMENT_HEIGHT
            height_note = "default for a bottom lander; pass instrument_height= otherwise"
    return instrument_height, height_note


def from_dolfyn_dataset(
    path: PathLike,
    ds: xr.Dataset,
    *,
    fmt: str,
    orientation: str | None = None,
    transducer_depth: float | None = None,
    beam_angle: float | None = None,
    cell_size: float | None = None,
    instrument_height: float | None = None,
    timezone: str | None = None,
    atmospheric_pressure: float = 0.0,
    min_corr: float | None = None,
    min_depth: float = 1.0,
    max_speed: float = 4.0,
) -> xr.Dataset:
    """Convert a dolfyn-layout Dataset to the common ADCP Dataset.

    Parameters
    ----------
    path : path
        Source file.
    ds : xarray.Dataset
        Dataset in the dolfyn layout (see the module docstring).
    fmt : str
        Format name for ``attrs``.
    orientation : {"up", "down"}, optional
        Overrides the file's orientation.
    transducer_depth : float, optional
        Depth of the transducer below the surface, m; by default from
        ``pressure`` (dbar) as ``(p − atmospheric_pressure)·10⁴/(ρ g)``.
    beam_angle : float, optional
        Degrees from vertical; default ``attrs["beam_angle"]`` (25 for Nortek
        Signature, 20 for RDI, 25 assumed for AWAC when absent).
    cell_size : float, optional
        m; default ``attrs["cell_size"]``.
    instrument_height : float, optional
        Transducer height above the bed (up-looking), m; default the file's
        ``h_deploy`` attribute, else :data:`DEFAULT_INSTRUMENT_HEIGHT`.
    timezone : str, optional
        Zone of the instrument clock (``"UTC"``, ``"UTC-07:00"``, an IANA
        name) when the file's comments do not state it; times are returned in
        UTC.  Without either, ``attrs["time_zone"]`` is ``"unknown"``.
    atmospheric_pressure : float
        Offset subtracted from the pressure record, dbar.
    min_corr : float, optional
        Bins whose beam-minimum correlation is below this are flagged bad
        (same units as the file's ``corr``: % for Nortek, counts for RDI).
    min_depth, max_speed : float
        QC thresholds, see :func:`estuarywaves.io.adcp_common.adcp_dataset`.
    """
    if "time" not in ds.coords or "range" not in ds.coords:
        raise ReadError(path, "expected coordinates 'time' and 'range'")
    orient = _orientation(path, ds, orientation)
    ue, un, uu = _velocity(path, ds)
    r = np.asarray(ds["range"].values, dtype=float)
    beam_angle = _beam_angle(path, ds, beam_angle)
    if cell_size is None:
        cs = ds.attrs.get("cell_size")
        cell_size = float(cs) if cs is not None else float(np.median(np.diff(r)))
    depth, n_bad_pressure = _transducer_depth(path, ds, transducer_depth, atmospheric_pressure)
    if n_bad_pressure:
        warn(
            path,
            f"{n_bad_pressure} invalid pressure value(s) (outside -1..12000 dbar) "
            "treated as unknown depth",
        )
    bad_bins = None
    if min_corr is not None and "corr" in ds.variables and "beam" in ds["corr"].dims:
        corr = ds["corr"].transpose("beam", "time", "range").values.astype(float)
        bad_bins = np.nanmin(corr, axis=0) < min_corr
    bottom = _bottom_range(ds) if orient == "down" and "dist_bt" in ds.variables else None
    attrs = _instrument_attrs(path, ds)
    times, zone_attrs = apply_time_zone(path, ds["time"].values, timezone, _file_zone(ds))
    attrs.update(zone_attrs)
    instrument_height, height_note = _instrument_height(ds, orient, instrument_height)
    attrs["depth_source"] = (
        "transducer_depth keyword" if transducer_depth is not None else "pressure record"
    )
    return adcp_dataset(
        path,
        times,
        r,
        ue,
        un,
        transducer_depth=depth,
        orientation=orient,
        beam_angle=beam_angle,
        cell_size=cell_size,
        fmt=fmt,
        bad=bad_bins,
        bottom_range=bottom,
        instrument_height=instrument_height,
        instrument_height_note=height_note,
        min_depth=min_depth,
        max_speed=max_speed,
        u_up=uu,
        attrs=attrs,
    )


def read_adcp_netcdf(path: PathLike, *, timezone: str | None = None,
                     **geometry: object) -> xr.Dataset:
    """Read a netCDF ADCP profile file in the dolfyn layout.

    Parameters
    ----------
    path : path
        The file (e.g. written by ``dolfyn.save``).
    timezone : str, optional
        Zone of the times where the file does not state it: see
        :func:`from_dolfyn_dataset`.
    **geometry
        ``orientation``, ``transducer_depth``, ``beam_angle``, ``cell_size``,
        ``instrument_height``, ``atmospheric_pressure``, ``min_corr``,
        ``min_depth``, ``max_speed``: see :func:`from_dolfyn_dataset`.
        A file in this package's own layout takes none of them.

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.adcp_common`.

    Examples
    --------
    >>> from estuarywaves.io import read_adcp_netcdf
    >>> adcp = read_adcp_netcdf(sample_data / "Sig1000_tidal.nc")
    >>> dict(adcp.sizes), adcp["u_east"].attrs["units"]
    ({'time': 100, 'bin': 28}, 'm s-1')
    >>> round(float(adcp["water_depth"].median()), 2)
    10.16
    """
    ds = open_netcdf(path)
    if "vel" not in ds.variables and {"u_east", "u_north"} <= set(ds.variables):
        return _from_common_layout(path, ds, timezone, geometry)
    return from_dolfyn_dataset(path, ds, fmt="adcp_netcdf", timezone=timezone,
                               **geometry)  # type: ignore[arg-type]


def _from_common_layout(path: PathLike, ds: xr.Dataset, timezone: str | None,
                        geometry: dict[str, object]) -> xr.Dataset:
    """A file written from this package's own ADCP Dataset (``ds.to_netcdf``): validate it."""
    if geometry:
        raise ReadError(
            path,
            f"the file already holds the bin geometry; keywords "
            f"{', '.join(sorted(geometry))} are not used for this layout",
        )
    for name in ("u_east", "u_north", "z", "qc_flag"):
        if name not in ds.variables:
            raise ReadError(path, f"variable {name!r} missing from the (time, bin) ADCP layout")
        if ds[name].dims != ("time", "bin"):
            raise ReadError(path, f"variable {name}: dims {ds[name].dims}, expected (time, bin)")
    out = ds.copy()
    if str(ds.attrs.get("time_zone")) == UTC:
        file_zone: tuple[str, str] | None = (UTC, "file attribute time_zone = 'UTC'")
        prior = {k: ds.attrs[k] for k in ("source_time_zone", "time_zone_method") if k in ds.attrs}
    else:
        file_zone, prior = None, {}
    times, zone_attrs = apply_time_zone(path, ds["time"].values, timezone, file_zone)  # type: ignore[arg-type]
    out = out.assign_coords(time=times)
    out.attrs.update(zone_attrs)
    out.attrs.update(prior)
    out["good"] = (
        ("time", "bin"),
        np.asarray(ds["qc_flag"].values) == 0,
        {"long_name": "bin passes all QC checks"},
    )
    out.attrs["source_file"] = str(path)
    out.attrs["source_format"] = "adcp_netcdf"
    return out


def _is_adcp_netcdf(probe: Probe) -> bool:
    return probe.container == "netcdf" and (
        "vel" in probe.names or {"u_east", "u_north"} <= probe.names)


FORMATS = (
    Format("adcp_netcdf", "adcp", "netCDF ADCP profiles (dolfyn layout: vel(dir, range, time))",
           read_adcp_netcdf, _is_adcp_netcdf, order=40, options=("timezone",)),
)
