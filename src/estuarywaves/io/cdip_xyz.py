"""CDIP buoy displacements: the displacement record of CDIP's netCDF products.

Two layouts hold the same variables:

* the ``XYZ`` group (CDIP's grouped netCDF-4, e.g. the realtime product
  fetched over OPeNDAP with groups): ``z``, ``x``, ``y``, ``FlagPrimary``,
  ``SampleRate``, ``FilterDelay``, ``t`` or ``StartTime``;
* the flat layout of CDIP's archive and realtime ``p1`` files (e.g.
  ``067p1_d26.nc``, ``067p1_xy.nc``): the same names prefixed ``xyz`` at the
  root, ``xyzZDisplacement``, ``xyzXDisplacement``, ``xyzYDisplacement``,
  ``xyzFlagPrimary``, ``xyzSampleRate``, ``xyzFilterDelay``, ``xyzTime`` or
  ``xyzStartTime``, on the dimension ``xyzCount``.

Variables read (CDIP's documented names): ``z`` (heave, m, upward), ``x``,
``y`` (the horizontal displacements, m, kept as CDIP gives them), ``FlagPrimary``
(1 good, 2 not evaluated, 3 questionable, 4 bad, 9 missing: samples flagged
3, 4 or 9 are rejected as ``file_flag``; 2, normal in realtime data, is
kept), ``SampleRate`` (Hz), ``FilterDelay`` (s) and the sample times ``t``
(or ``StartTime`` + n/SampleRate where ``t`` is absent).  ``−999.99`` marks a
missing sample.  Errors name the variable as the file does (``XYZ/z`` or
``xyzZDisplacement``).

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
from estuarywaves.io.formats import Format, Probe
from estuarywaves.records.qc import QCOptions

__all__ = ["read_cdip_xyz", "cdip_layout", "CDIP_MISSING", "CDIP_BAD_FLAGS", "FLAT_NAMES"]

#: CDIP's missing-value sentinel of the displacement variables.
CDIP_MISSING = -999.99
#: ``FlagPrimary`` values rejected (3 questionable, 4 bad, 9 missing).
CDIP_BAD_FLAGS = (3, 4, 9)


#: Names of the flat layout, by the ``XYZ`` group's names.
FLAT_NAMES = {"z": "xyzZDisplacement", "x": "xyzXDisplacement", "y": "xyzYDisplacement",
              "FlagPrimary": "xyzFlagPrimary", "SampleRate": "xyzSampleRate",
              "FilterDelay": "xyzFilterDelay", "t": "xyzTime", "StartTime": "xyzStartTime"}


def cdip_layout(groups, names) -> str | None:
    """``"group"``, ``"flat"`` or None: which CDIP displacement layout a netCDF file has,
    from its group and root variable names."""
    if "XYZ" in groups:
        return "group"
    if FLAT_NAMES["z"] in names:
        return "flat"
    return None


class _Layout:
    """The variables of one layout, by the ``XYZ`` group's names."""

    def __init__(self, nc, layout: str):
        self.grp = nc.groups["XYZ"] if layout == "group" else nc
        self.flat = layout == "flat"

    def label(self, name: str) -> str:
        return FLAT_NAMES[name] if self.flat else f"XYZ/{name}"

    def has(self, name: str) -> bool:
        return self._name(name) in self.grp.variables

    def var(self, name: str):
        return self.grp.variables[self._name(name)]

    def _name(self, name: str) -> str:
        return FLAT_NAMES[name] if self.flat else name


def _scalar(path: PathLike, lay: _Layout, name: str) -> float:
    if not lay.has(name):
        raise ReadError(path, f"{lay.label(name)}: variable is missing")
    try:
        value = float(np.asarray(lay.var(name)[...]).ravel()[0])
    except (IndexError, TypeError, ValueError) as exc:
        raise ReadError(path, f"{lay.label(name)}: expected a number ({exc})") from exc
    if not np.isfinite(value):
        raise ReadError(path, f"{lay.label(name)}: not a finite number")
    return value


def read_cdip_xyz(
    path: PathLike, *, apply_filter_delay: bool = True, qc: bool | QCOptions = True,
    sensor_kind: str = "waverider",
) -> xr.Dataset:
    """Read the displacement record of a CDIP netCDF file (either layout, module docstring).

    Parameters
    ----------
    path : path
        CDIP netCDF file with an ``XYZ`` group or the flat ``xyz*`` variables.
    apply_filter_delay : bool
        Shift the times back by ``FilterDelay`` (see the module docstring).
    qc : bool or QCOptions
        Run the record QC (:mod:`estuarywaves.records.qc`).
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
        layout = cdip_layout(nc.groups, nc.variables)
        if layout is None:
            raise ReadError(path, "no XYZ group and no xyzZDisplacement variable (CDIP "
                            "displacement record)")
        lay = _Layout(nc, layout)
        if not lay.has("z"):
            raise ReadError(path, f"{lay.label('z')}: variable is missing")
        fs = float(f"{_scalar(path, lay, 'SampleRate'):.7g}")  # float32 in the file
        if fs <= 0:
            raise ReadError(path, f"{lay.label('SampleRate')}: must be > 0 Hz, got {fs:g}")
        delay = _scalar(path, lay, "FilterDelay") if lay.has("FilterDelay") else 0.0
        lay.grp.set_auto_mask(False)
        z = _numbers(path, lay, "z")
        n = z.size
        comps = {}
        for name in ("x", "y"):
            if lay.has(name):
                v = _numbers(path, lay, name)
                if v.shape != z.shape:
                    raise ReadError(path, f"{lay.label(name)}: shape {v.shape}, expected "
                                    f"{z.shape}")
                comps[name] = np.where(np.isclose(v, CDIP_MISSING, atol=1e-3), np.nan, v)
        flag = np.zeros(n, dtype=bool)
        if lay.has("FlagPrimary"):
            fp = np.asarray(lay.var("FlagPrimary")[:])
            if fp.shape != z.shape:
                raise ReadError(path, f"{lay.label('FlagPrimary')}: shape {fp.shape}, "
                                f"expected {z.shape}")
            flag = np.isin(fp, CDIP_BAD_FLAGS)
        if lay.has("t"):
            tv = lay.var("t")
            units = getattr(tv, "units", None)
            if units is None:
                raise ReadError(path, f"{lay.label('t')}: no units attribute")
            t = decode_cf_time(path, tv[:], units, lay.label("t"))
            if t.size != n:
                raise ReadError(path, f"{lay.label('t')}: {t.size} times for {n} samples")
        else:
            if not lay.has("StartTime"):
                raise ReadError(path, f"neither {lay.label('t')} nor {lay.label('StartTime')}")
            sv = lay.var("StartTime")
            t0 = decode_cf_time(path, [float(np.asarray(sv[...]).ravel()[0])],
                                getattr(sv, "units", ""), lay.label("StartTime"))[0]
            t = t0 + (np.arange(n) * 1e9 / fs).astype("timedelta64[ns]")
        station = getattr(nc, "cdip_station_id", None)
        convention = "x north, y east, z up (CDIP)"
        if lay.flat:
            convention = "; ".join(
                f"{c}: {getattr(lay.var(c), 'long_name', FLAT_NAMES[c])}" for c in ("x", "y", "z")
                if lay.has(c))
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
               "displacement_convention": convention,
               "cdip_layout": layout},
        qc=qc,
    )


def _numbers(path, lay: _Layout, name: str) -> np.ndarray:
    """Variable ``name`` of the layout as floats, or a ReadError naming it."""
    v = lay.var(name)
    try:
        return np.asarray(v[:], dtype=float).ravel()
    except (TypeError, ValueError):
        raise ReadError(path, f"{lay.label(name)}: values of type {v.dtype}, expected numbers "
                        "(displacement, m)") from None


def _is_cdip_xyz(probe: Probe) -> bool:
    return probe.container == "netcdf" and bool(cdip_layout(probe.groups, probe.names))


FORMATS = (
    Format("cdip_xyz", "elevation",
           "CDIP netCDF with an XYZ group or the flat xyzZDisplacement ... variables "
           "(Waverider displacements z, x, y)",
           read_cdip_xyz, _is_cdip_xyz, order=10, options=("apply_filter_delay", "qc")),
)
