"""CDIP buoy displacements: the ``XYZ`` group of CDIP's netCDF products.

Variables read (CDIP's documented names): ``z`` (heave, m, upward), ``x``,
``y`` (north and east displacements, m, by CDIP's convention), ``FlagPrimary``
(1 good, 2 not evaluated, 3 questionable, 4 bad, 9 missing: samples flagged
3, 4 or 9 are rejected as ``file_flag``; 2, normal in realtime data, is
kept), ``SampleRate`` (Hz), ``FilterDelay`` (s) and the sample times ``t``
(or ``StartTime`` + n/SampleRate where ``t`` is absent).  ``−999.99`` marks a
missing sample.

``FilterDelay``: a Datawell Waverider's displacements leave its phase-linear
filter delayed by the filter's group delay (133.3 s for the DWR-MkIII), and
CDIP's time stamps are those of the output.  The surface at time ``t`` is the
sample stamped ``t + FilterDelay``; with ``apply_filter_delay=True``
(default) the reader returns ``time = stamp − FilterDelay``.  On the shared
CDIP 067 file (2020-12-25) this is the shift that brings 4σ(z) of the 26.7-min
blocks of CDIP's ``Wave/TimeBounds`` closest to CDIP's ``Hs``: mean absolute
difference 0.014 m with the shift, 0.021 m without, 0.035 m with the
opposite sign (8 blocks; see docs/validation.md).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError
from estuarywaves.io.elevation_common import decode_cf_time, elevation_dataset
from estuarywaves.seas.record_qc import QCOptions

__all__ = ["read_cdip_xyz", "CDIP_MISSING", "CDIP_BAD_FLAGS"]

#: CDIP's missing-value sentinel of the displacement variables.
CDIP_MISSING = -999.99
#: ``FlagPrimary`` values rejected (3 questionable, 4 bad, 9 missing).
CDIP_BAD_FLAGS = (3, 4, 9)


def _scalar(path: PathLike, grp, name: str) -> float:
    if name not in grp.variables:
        raise ReadError(path, f"XYZ group: variable {name!r} is missing")
    try:
        value = float(np.asarray(grp.variables[name][...]).ravel()[0])
    except (IndexError, TypeError, ValueError) as exc:
        raise ReadError(path, f"XYZ/{name}: expected a number ({exc})") from exc
    if not np.isfinite(value):
        raise ReadError(path, f"XYZ/{name}: not a finite number")
    return value


def read_cdip_xyz(
    path: PathLike, *, apply_filter_delay: bool = True, qc: bool | QCOptions = True,
    sensor_kind: str = "waverider",
) -> xr.Dataset:
    """Read the displacement record of a CDIP netCDF file's ``XYZ`` group.

    Parameters
    ----------
    path : path
        CDIP netCDF-4 file with an ``XYZ`` group (realtime or archive product).
    apply_filter_delay : bool
        Shift the times back by ``FilterDelay`` (see the module docstring).
    qc : bool or QCOptions
        Run the record QC (:mod:`estuarywaves.seas.record_qc`).
    sensor_kind : str
        ``"waverider"`` (CDIP's buoys are Datawell Waveriders).

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.elevation_common`; ``attrs`` add
        ``filter_delay_s``, ``filter_delay_applied``, ``cdip_station_id``.
    """
    import netCDF4

    try:
        nc = netCDF4.Dataset(path)
    except (OSError, RuntimeError, ValueError) as exc:
        raise ReadError(path, f"cannot be opened as netCDF ({exc})") from exc
    with nc:
        if "XYZ" not in nc.groups:
            raise ReadError(path, "no XYZ group (CDIP displacement record)")
        grp = nc.groups["XYZ"]
        if "z" not in grp.variables:
            raise ReadError(path, "XYZ group: variable 'z' is missing")
        fs = float(f"{_scalar(path, grp, 'SampleRate'):.7g}")  # float32 in the file
        if fs <= 0:
            raise ReadError(path, f"XYZ/SampleRate: must be > 0 Hz, got {fs:g}")
        delay = _scalar(path, grp, "FilterDelay") if "FilterDelay" in grp.variables else 0.0
        grp.set_auto_mask(False)
        z = _numbers(path, grp, "z")
        n = z.size
        comps = {}
        for name in ("x", "y"):
            if name in grp.variables:
                v = _numbers(path, grp, name)
                if v.shape != z.shape:
                    raise ReadError(path, f"XYZ/{name}: shape {v.shape}, expected {z.shape}")
                comps[name] = np.where(np.isclose(v, CDIP_MISSING, atol=1e-3), np.nan, v)
        flag = np.zeros(n, dtype=bool)
        if "FlagPrimary" in grp.variables:
            fp = np.asarray(grp.variables["FlagPrimary"][:])
            if fp.shape != z.shape:
                raise ReadError(path, f"XYZ/FlagPrimary: shape {fp.shape}, expected {z.shape}")
            flag = np.isin(fp, CDIP_BAD_FLAGS)
        if "t" in grp.variables:
            tv = grp.variables["t"]
            units = getattr(tv, "units", None)
            if units is None:
                raise ReadError(path, "XYZ/t: no units attribute")
            t = decode_cf_time(path, tv[:], units, "XYZ/t")
            if t.size != n:
                raise ReadError(path, f"XYZ/t: {t.size} times for {n} samples")
        else:
            sv = grp.variables.get("StartTime")
            if sv is None:
                raise ReadError(path, "XYZ group: neither 't' nor 'StartTime'")
            t0 = decode_cf_time(path, [float(sv[...])], getattr(sv, "units", ""),
                                "XYZ/StartTime")[0]
            t = t0 + (np.arange(n) * 1e9 / fs).astype("timedelta64[ns]")
        station = getattr(nc, "cdip_station_id", None)
    missing = np.isclose(z, CDIP_MISSING, atol=1e-3) | ~np.isfinite(z)
    z = np.where(missing, np.nan, z)
    if apply_filter_delay and delay:
        t = t - np.timedelta64(int(round(delay * 1e9)), "ns")
    note = (f"times are CDIP's sample stamps minus FilterDelay = {delay:g} s"
            if apply_filter_delay and delay else "times are CDIP's sample stamps")
    return elevation_dataset(
        path, t, z, sample_rate=fs, sensor_kind=sensor_kind, fmt="cdip_xyz",
        missing=missing, file_flag=flag & ~missing, x=comps.get("x"), y=comps.get("y"),
        attrs={"time_zone": "UTC", "filter_delay_s": float(delay),
               "filter_delay_applied": int(bool(apply_filter_delay and delay)),
               "time_note": note, "cdip_station_id": station,
               "displacement_convention": "x north, y east, z up (CDIP)"},
        qc=qc,
    )


def _numbers(path, grp, name: str) -> np.ndarray:
    """Variable ``XYZ/<name>`` as floats, or a ReadError naming it."""
    v = grp.variables[name]
    try:
        return np.asarray(v[:], dtype=float)
    except (TypeError, ValueError):
        raise ReadError(path, f"XYZ/{name}: values of type {v.dtype}, expected numbers "
                        "(displacement, m)") from None
