"""The common surface-elevation Dataset built by every elevation reader.

Layout (one record, on a uniform time grid)::

    eta(time)        m, sea_surface_height_above_mean_sea_level (the record's own mean
                     level is kept; the statistics remove each block's mean)
    x(time), y(time) m, horizontal displacements where the sensor gives them
    qc_flag(time)    uint8 bit mask, flag_masks / flag_meanings (QC_REASONS)
    good(time)       bool, no bit set
    time             datetime64[ns], UTC

``attrs``: ``sensor_kind`` (``fixed``, ``surface_following``, ``waverider``, ``spotter``),
``sample_rate_hz``, ``source_file``, ``source_format``, ``time_zone``,
``qc_count_<reason>`` for every reason, ``n_samples``, ``n_good``, and what the
reader did with the times (``time_note``).

The grid: sample ``n`` at ``t₀ + n/fs``; samples keep the file's times;
grid points without a sample are holes flagged ``gap``.  Nothing is
interpolated.  A step between two samples that is not a whole number of
sample intervals (within a quarter sample) is a clock re-set (a Spotter's
GPS clock after a gap): the grid is re-anchored at the sample after it, the
holes before it are counted as gaps, and ``attrs["clock_reanchors"]`` counts
these; the statistics never join samples across a step that is not one
sample interval.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from estuarywaves.io._common import PathLike, ReadError, warn
from estuarywaves.records.qc import QC_REASONS, QCOptions, qc_masks

__all__ = ["SENSOR_KINDS", "elevation_dataset", "add_qc", "finish_flags"]

#: Sensor kinds and what they record (see docs/validation.md).
SENSOR_KINDS: dict[str, str] = {
    "fixed": "Eulerian elevation at a fixed point (laser, radar, acoustic surface tracking, "
    "pressure)",
    "surface_following": "elevation at a surface-following hull (GPS buoy such as a Spotter): "
    "zeta_E + xi . grad zeta_1 at second order",
    "waverider": "surface-following accelerometer buoy whose record is also passed through "
    "the instrument's filter (Datawell Waverider)",
    "spotter": "surface-following GPS buoy whose heave is its vertical velocity integrated "
    "and high-pass filtered on board by a causal filter (Sofar Spotter)",
}


def _grid(path: PathLike, time: NDArray, fs: float) -> tuple[NDArray, NDArray[np.intp], NDArray,
                                                          int]:
    """Output times, the output index of every (sorted) file sample, the sort order, re-anchors."""
    t = pd.to_datetime(np.asarray(time)).values.astype("datetime64[ns]")
    if np.isnat(t).any():
        raise ReadError(path, f"{int(np.isnat(t).sum())} invalid time stamp(s)")
    if t.size == 0:
        raise ReadError(path, "no samples in file")
    order = np.argsort(t, kind="stable")
    t = t[order]
    dt_ns = 1e9 / fs
    steps = np.diff(t).astype("int64") / dt_ns  # in samples
    if np.any(steps == 0):
        raise ReadError(path, f"time: {int(np.sum(steps == 0))} duplicated sample time(s)")
    # a step of n samples (within a quarter sample) leaves n - 1 holes; any other step
    # starts a new segment whose grid is anchored at its first sample (clock re-set)
    n_steps = np.rint(steps).astype(np.int64)
    regular = np.abs(steps - n_steps) <= 0.25
    n_steps = np.where(regular, np.maximum(n_steps, 1), np.maximum(np.floor(steps), 1))
    idx = np.concatenate([[0], np.cumsum(n_steps)]).astype(np.intp)
    out = np.empty(int(idx[-1]) + 1, dtype="datetime64[ns]")
    # holes take times on the grid of the sample before them
    seg_start = np.concatenate([[0], np.flatnonzero(~regular) + 1])
    anchor = np.zeros(out.size, dtype=np.intp)
    anchor[idx[seg_start]] = 1
    seg_of_out = np.cumsum(anchor) - 1
    first_out = idx[seg_start][seg_of_out]
    first_t = t[seg_start][seg_of_out]
    out[:] = first_t + np.rint((np.arange(out.size) - first_out) * dt_ns).astype(
        "int64").astype("timedelta64[ns]")
    out[idx] = t
    return out, idx, order, int(np.count_nonzero(~regular))


def elevation_dataset(
    path: PathLike,
    time: ArrayLike,
    eta: ArrayLike,
    *,
    sample_rate: float,
    sensor_kind: str,
    fmt: str,
    missing: ArrayLike | None = None,
    file_flag: ArrayLike | None = None,
    out_of_range: ArrayLike | None = None,
    x: ArrayLike | None = None,
    y: ArrayLike | None = None,
    attrs: Mapping[str, object] | None = None,
    qc: bool | QCOptions = True,
) -> xr.Dataset:
    """Build the elevation Dataset on a uniform grid (see the module docstring).

    Parameters
    ----------
    path : path
        Source file (for messages and ``attrs["source_file"]``).
    time : array_like of datetime64, shape (n,)
        Sample times (UTC when ``attrs["time_zone"] == "UTC"``).
    eta : array_like, shape (n,)
        Elevation, m, upward; NaN where missing.
    sample_rate : float
        Hz, > 0.
    sensor_kind : str
        A key of :data:`SENSOR_KINDS`.
    fmt : str
        Format name.
    missing, file_flag, out_of_range : array_like of bool, shape (n,), optional
        Samples missing, flagged bad by the file, outside the file's valid range.
    x, y : array_like, shape (n,), optional
        Horizontal displacements, m.
    attrs : mapping, optional
        Further global attributes.
    qc : bool or QCOptions
        Run :func:`estuarywaves.records.qc.qc_masks` (default), with these options.
    """
    fs = float(sample_rate)
    if not np.isfinite(fs) or fs <= 0:
        raise ReadError(path, f"sample rate must be a positive number of Hz, got {sample_rate}")
    if sensor_kind not in SENSOR_KINDS:
        raise ValueError(f"sensor_kind must be one of {sorted(SENSOR_KINDS)}, got {sensor_kind!r}")
    z = np.asarray(eta, dtype=float)
    times, idx, order, n_anchor = _grid(path, np.asarray(time), fs)
    n = times.size
    if n > 50 * idx.size + 1000:
        raise ReadError(path, f"time: {idx.size} samples spread over {n} grid points at "
                        f"{fs:g} Hz; is the sample rate right?")

    def place(values: ArrayLike | None, fill: float | bool) -> NDArray:
        out = np.full(n, fill, dtype=type(fill) if isinstance(fill, bool) else float)
        if values is not None:
            out[idx] = np.asarray(values)[order]
        return out

    e = place(z, np.nan)
    flags = np.zeros(n, dtype=np.uint8)
    have = np.zeros(n, dtype=bool)
    have[idx] = True
    masks = {
        "missing": have & (~np.isfinite(e) | place(missing, False)),
        "file_flag": have & place(file_flag, False),
        "range": have & place(out_of_range, False),
        "gap": ~have,
    }
    e = np.where(masks["missing"] | masks["gap"], np.nan, e)
    for name, m in masks.items():
        flags[m] |= QC_REASONS[name][0]
    ds = xr.Dataset(coords={"time": times})
    ds["time"].attrs = {"standard_name": "time", "long_name": "time of the sample"}
    ds["eta"] = ("time", e, {
        "units": "m", "standard_name": "sea_surface_height_above_mean_sea_level",
        "long_name": "surface elevation (upward) at the sensor", "ancillary_variables": "qc_flag",
    })
    for name, vals, std in (("x", x, "platform_surge"), ("y", y, "platform_sway")):
        if vals is not None:
            ds[name] = ("time", place(np.asarray(vals, dtype=float), np.nan),
                        {"units": "m", "standard_name": std,
                         "long_name": f"horizontal displacement {name}"})
    ds["qc_flag"] = ("time", flags)
    ds.attrs = {
        "source_file": str(path), "source_format": fmt, "sensor_kind": sensor_kind,
        "sensor_description": SENSOR_KINDS[sensor_kind], "sample_rate_hz": fs,
        "time_zone": "unknown", "Conventions": "CF-1.8",
        "clock_reanchors": n_anchor,
    }
    ds.attrs.update({k: v for k, v in (attrs or {}).items() if v is not None})
    if ds.attrs["time_zone"] == "UTC":
        ds["time"].attrs["long_name"] = "time of the sample (UTC)"
    return add_qc(ds, qc) if qc is not False else finish_flags(ds)


def finish_flags(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with its ``qc_flag`` attributes, the mask ``good`` and the counts per QC reason."""
    flags = ds["qc_flag"].values
    ds["qc_flag"].attrs = {
        "standard_name": "quality_flag", "long_name": "QC bit mask of eta (0: good)",
        "flag_masks": np.array([b for b, _ in QC_REASONS.values()], dtype=np.uint8),
        "flag_meanings": " ".join(QC_REASONS),
        "comment": "; ".join(f"{k}: {v[1]}" for k, v in QC_REASONS.items()),
    }
    ds["good"] = ("time", flags == 0, {"long_name": "eta passed every QC test"})
    for name, (bit, _) in QC_REASONS.items():
        ds.attrs[f"qc_count_{name}"] = int(np.count_nonzero(flags & bit))
    ds.attrs["n_samples"] = int(flags.size)
    ds.attrs["n_good"] = int(np.count_nonzero(flags == 0))
    return ds


def add_qc(ds: xr.Dataset, qc: bool | QCOptions = True) -> xr.Dataset:
    """A copy of ``ds`` with the spike, flat-run and acceleration tests added to ``qc_flag``.

    The samples rejected are counted in ``attrs["qc_count_<reason>"]`` and a
    :class:`~estuarywaves.io.ReadWarning` says how many; ``eta`` keeps its
    values (``good`` is False there).
    """
    out = ds.copy()
    opts = qc if isinstance(qc, QCOptions) else QCOptions()
    flags = out["qc_flag"].values.copy()
    ok = flags == 0
    masks = qc_masks(out["eta"].values, float(out.attrs["sample_rate_hz"]), ok, opts)
    for name, m in masks.items():
        flags[m] |= QC_REASONS[name][0]
    out["qc_flag"] = ("time", flags)
    out = finish_flags(out)
    out.attrs["qc_options"] = str(opts)
    counts = {k: out.attrs[f"qc_count_{k}"] for k in QC_REASONS if out.attrs[f"qc_count_{k}"]}
    if any(k in counts for k in ("spike", "flat", "acceleration", "range", "file_flag")):
        warn(out.attrs["source_file"], "elevation samples rejected by QC: " + ", ".join(
            f"{v} {k}" for k, v in counts.items()) + f" of {out.attrs['n_samples']}")
    return out


_UNIT_NS = {"nanosecond": 1, "microsecond": 1_000, "millisecond": 1_000_000,
            "second": 1_000_000_000, "minute": 60_000_000_000, "hour": 3_600_000_000_000,
            "day": 86_400_000_000_000}


def decode_cf_time(path: PathLike, values: ArrayLike, units: str, where: str) -> NDArray:
    """``<unit> since <reference>`` times (CF; nanoseconds too) → datetime64[ns], UTC.

    The reference is parsed by pandas; an offset in it (``+00:00``) is applied.
    """
    unit, sep, ref = str(units).partition(" since ")
    key = unit.strip().lower().rstrip("s")
    if not sep or key not in _UNIT_NS:
        raise ReadError(path, f"{where}: time units {units!r}, expected '<unit> since <time>'")
    try:
        t0 = pd.Timestamp(ref.strip())
    except (ValueError, TypeError) as exc:
        raise ReadError(path, f"{where}: reference time {ref!r} not understood") from exc
    if t0.tzinfo is not None:
        t0 = t0.tz_convert("UTC").tz_localize(None)
    v = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(v)):
        raise ReadError(path, f"{where}: {int((~np.isfinite(v)).sum())} missing time value(s)")
    ns = np.rint(v * _UNIT_NS[key]).astype("int64")
    return np.datetime64(t0.to_datetime64(), "ns") + ns.astype("timedelta64[ns]")
