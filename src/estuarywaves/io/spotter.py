"""Sofar Spotter displacement records: tsdat netCDF and the Spotter's ``FLT`` CSV.

**netCDF** (the tsdat layout of PNNL's Spotter pipelines, e.g. the shared
Clallam Bay file): ``time`` (CF units), ``x``, ``y``, ``z`` (m; ``z`` heave,
upward, ``standard_name`` platform_heave), each with a ``qc_<name>`` bit
mask whose ``flag_masks``/``flag_meanings`` the file states (there: 1 spike,
2 fill/NaN, 4 below ``valid_min``, 8 above ``valid_max``), ``_FillValue``,
``valid_min``/``valid_max``, and the sample rate as the global attribute
``fs`` (Hz; else from the median time step).  Every bit set in ``qc_z`` rejects the
sample as ``file_flag`` (a fill value counts as ``missing``, a range bit as
``range``).

**CSV** (the Spotter's SD-card displacement file ``*_FLT.CSV``, documented by
Sofar; the tsdat pipelines read it as ``ms, time, x, y, z``): a header line
``millis,GPS_Epoch_Time(s),outx(mm),outy(mm),outz(mm)`` and one line per
sample.  The unit of each displacement is read from its header (``mm`` or
``m``); times are GPS epoch seconds, taken as UTC (the Spotter's
``GPS_Epoch_Time`` is Unix time from the GPS clock).  No sample file of this
layout is shipped.
"""

from __future__ import annotations

import re

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, open_text
from estuarywaves.io.elevation_common import decode_cf_time, elevation_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.records.qc import QCOptions

__all__ = ["read_spotter_netcdf", "read_spotter_csv", "is_spotter_csv_header"]

_LENGTH = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}


def _rate(path: PathLike, fs_attr: object, sec: np.ndarray) -> tuple[float, str]:
    if fs_attr is not None:
        try:
            fs = float(np.asarray(fs_attr).ravel()[0])
        except (TypeError, ValueError, IndexError):
            raise ReadError(path, f"global attribute fs: not a number: {fs_attr!r}") from None
        if not np.isfinite(fs) or fs <= 0:
            raise ReadError(path, f"global attribute fs: must be > 0 Hz, got {fs_attr!r}")
        return fs, "file attribute fs"
    d = np.diff(np.sort(sec))
    d = d[d > 0]
    if d.size == 0:
        raise ReadError(path, "time: cannot infer the sample rate (fewer than 2 distinct times)")
    return float(f"{1.0 / np.median(d):.6g}"), "1 / median time step"


def read_spotter_netcdf(path: PathLike, *, qc: bool | QCOptions = True) -> xr.Dataset:
    """Read a Spotter displacement netCDF file (tsdat layout; see the module docstring).

    Returns
    -------
    xarray.Dataset
        See :mod:`estuarywaves.io.elevation_common`; ``sensor_kind`` is
        ``"spotter"`` (surface-following, with the Spotter's on-board filter:
        :data:`estuarywaves.seas.sensors.SPOTTER`).
    """
    import netCDF4

    try:
        nc = netCDF4.Dataset(path)
    except (OSError, RuntimeError, ValueError) as exc:
        raise ReadError(path, f"cannot be opened as netCDF ({exc})") from exc
    with nc:
        for name in ("time", "z"):
            if name not in nc.variables:
                raise ReadError(path, f"variable {name!r} is missing (Spotter displacement file)")
        nc.set_auto_mask(False)
        tv = nc.variables["time"]
        t = decode_cf_time(path, tv[:], getattr(tv, "units", ""), "variable time")
        sec = (t - t[0]).astype("int64") / 1e9 if t.size else np.empty(0)
        fs, fs_source = _rate(path, getattr(nc, "fs", None), sec)
        out: dict[str, np.ndarray] = {}
        masks = {"missing": None, "file_flag": None, "range": None}
        for name in ("z", "x", "y"):
            if name not in nc.variables:
                continue
            v = nc.variables[name]
            try:
                vals = np.asarray(v[:], dtype=float)
            except (TypeError, ValueError):
                raise ReadError(path, f"variable {name}: values of type {v.dtype}, expected "
                                "numbers (displacement, m)") from None
            if vals.shape != t.shape:
                raise ReadError(path, f"variable {name}: shape {vals.shape}, expected {t.shape}")
            units = str(getattr(v, "units", "m")).strip()
            if units not in _LENGTH:
                raise ReadError(path, f"variable {name}: units {units!r}, expected m, cm or mm")
            fill = getattr(v, "_FillValue", None)
            miss = ~np.isfinite(vals)
            if fill is not None:
                miss |= np.isclose(vals, float(fill))
            vals = np.where(miss, np.nan, vals) * _LENGTH[units]
            out[name] = vals
            if name != "z":
                continue
            masks["missing"] = miss
            lo, hi = getattr(v, "valid_min", None), getattr(v, "valid_max", None)
            rng = np.zeros(t.shape, dtype=bool)
            with np.errstate(invalid="ignore"):
                if lo is not None:
                    rng |= vals < float(lo) * _LENGTH[units]
                if hi is not None:
                    rng |= vals > float(hi) * _LENGTH[units]
            qname = str(getattr(v, "ancillary_variables", "qc_z")).split()[0]
            bad = np.zeros(t.shape, dtype=bool)
            if qname in nc.variables:
                q = np.asarray(nc.variables[qname][:])
                if q.shape != t.shape:
                    raise ReadError(path, f"variable {qname}: shape {q.shape}, expected {t.shape}")
                q = q.astype(np.int64)
                meanings = getattr(nc.variables[qname], "flag_meanings", "")
                fmasks = np.atleast_1d(getattr(nc.variables[qname], "flag_masks", []))
                if isinstance(meanings, str):
                    meanings = meanings.split()
                padded = list(meanings)[: len(fmasks)] + [""] * (len(fmasks) - len(meanings))
                for bit, meaning in zip(fmasks, padded, strict=True):
                    m = (q & int(bit)) != 0
                    text = str(meaning).lower()
                    if "valid_min" in text or "valid_max" in text:
                        rng |= m
                    elif "fill" in text or "nan" in text:
                        masks["missing"] = masks["missing"] | m
                    else:
                        bad |= m
                known = int(np.bitwise_or.reduce(fmasks.astype(np.int64))) if fmasks.size else 0
                bad |= (q & ~known) != 0
            masks["range"] = rng & ~masks["missing"]
            masks["file_flag"] = bad & ~masks["missing"] & ~masks["range"]
    return elevation_dataset(
        path, t, out["z"], sample_rate=fs, sensor_kind="spotter",
        fmt="spotter_netcdf", missing=masks["missing"], file_flag=masks["file_flag"],
        out_of_range=masks["range"], x=out.get("x"), y=out.get("y"),
        attrs={"time_zone": "UTC", "sample_rate_source": fs_source,
               "time_note": "times as in the file (UTC)"}, qc=qc)


_HEADER = re.compile(r"^\s*(?P<name>[A-Za-z_]+)\s*(?:\((?P<unit>[^)]*)\))?\s*$")


def _columns(header: str) -> list[tuple[str, str | None]]:
    out = []
    for col in header.split(","):
        m = _HEADER.match(col)
        out.append((m.group("name").lower(), m.group("unit")) if m else (col.strip().lower(), None))
    return out


def is_spotter_csv_header(line: str) -> bool:
    """True for the header of a Spotter ``FLT`` file (``GPS_Epoch_Time`` and ``outz``)."""
    names = [n for n, _ in _columns(line)]
    return "gps_epoch_time" in names and "outz" in names


def read_spotter_csv(path: PathLike, *, qc: bool | QCOptions = True,
                     sample_rate: float | None = None) -> xr.Dataset:
    """Read a Spotter ``FLT`` displacement CSV (see the module docstring).

    Parameters
    ----------
    sample_rate : float, optional
        Hz; default 1 / the median time step, rounded to 6 digits (2.5 Hz on a Spotter).
    """
    lines = open_text(path)
    if not lines or not is_spotter_csv_header(lines[0]):
        raise ReadError(path, "expected the header millis,GPS_Epoch_Time(s),outx(mm),outy(mm),"
                        "outz(mm)", 1)
    cols = _columns(lines[0])
    names = [n for n, _ in cols]
    scale = {}
    for n, u in cols:
        if n in ("outx", "outy", "outz"):
            unit = (u or "mm").strip()
            if unit not in _LENGTH:
                raise ReadError(path, f"column {n}: unit {unit!r}, expected mm, cm or m", 1)
            scale[n] = _LENGTH[unit]
    it, iz = names.index("gps_epoch_time"), names.index("outz")
    ix = names.index("outx") if "outx" in names else None
    iy = names.index("outy") if "outy" in names else None
    rows, skipped = [], 0
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        parts = line.split(",")
        try:
            t = float(parts[it])
            vals = [float(parts[j]) if j is not None and parts[j].strip() else np.nan
                    for j in (iz, ix, iy)]
        except (ValueError, IndexError):
            raise ReadError(path, f"expected numbers in the columns {', '.join(names)}, "
                            f"got {line[:60]!r}", i) from None
        rows.append([t, *vals])
    if not rows:
        raise ReadError(path, "no samples in file")
    a = np.asarray(rows)
    t = np.datetime64("1970-01-01T00:00:00", "ns") + np.rint(a[:, 0] * 1e9).astype(
        "int64").astype("timedelta64[ns]")
    sec = a[:, 0] - a[0, 0]
    fs, src = (float(sample_rate), "given") if sample_rate else _rate(path, None, sec)
    del skipped
    return elevation_dataset(
        path, t, a[:, 1] * scale["outz"], sample_rate=fs, sensor_kind="spotter",
        fmt="spotter_csv", x=None if ix is None else a[:, 2] * scale["outx"],
        y=None if iy is None else a[:, 3] * scale["outy"],
        attrs={"time_zone": "UTC", "sample_rate_source": src,
               "time_note": "GPS_Epoch_Time seconds (Unix time, UTC)"}, qc=qc)


def _is_spotter_netcdf(probe: Probe) -> bool:
    names = probe.names
    return probe.container == "netcdf" and {"time", "z"} <= names and (
        {"x", "y"} <= names or "qc_z" in names)


def _is_spotter_csv(probe: Probe) -> bool:
    return probe.container == "text" and is_spotter_csv_header(probe.lines[0])


FORMATS = (
    Format("spotter_netcdf", "elevation",
           "Spotter displacement netCDF (tsdat layout: time, x, y, z, qc_z, fs)",
           read_spotter_netcdf, _is_spotter_netcdf, order=30, options=("qc",)),
    Format("spotter_csv", "elevation",
           "Spotter FLT CSV (millis,GPS_Epoch_Time(s),outx(mm),outy(mm),outz(mm))",
           read_spotter_csv, _is_spotter_csv, order=50, options=("qc", "sample_rate")),
)
