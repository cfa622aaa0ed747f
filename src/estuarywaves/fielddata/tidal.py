"""Ebb / flood / slack classification of ADCP ensembles.

For each ensemble the depth-averaged current ``(ū_E, ū_N)`` (mean over the
bins that pass QC) is projected on the principal axis of its variance
ellipse: the eigenvector of largest eigenvalue of the 2×2 covariance of
``(ū_E, ū_N)`` over the record.  The axis is oriented so that its positive
sense is the flood:

* by the user's ``flood_direction`` (degrees clockwise from true north, the
  direction the flood current goes **to**): the sense with a positive
  component along it; or, by default,
* from the record itself: the sense whose along-axis current is positively
  correlated with the rate of rise of the water level (the transducer depth
  of a moored up-looking ADCP grows while the tide floods in).

The along-axis current ``u_major`` then gives ``flood`` (``u_major ≥ slack_speed``),
``ebb`` (``u_major ≤ −slack_speed``) or ``slack``; ensembles without
``min_good_bins`` good bins are ``unknown``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from numpy.typing import NDArray

__all__ = ["PHASES", "tidal_phase", "phase_segments", "tidal_period", "depth_mean_current"]

#: Phase labels and their integer codes in ``phase_code``.
PHASES: dict[str, int] = {"ebb": -1, "slack": 0, "flood": 1, "unknown": 9}


def depth_mean_current(
    adcp: xr.Dataset, min_good_bins: int = 3
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.int64]]:
    """Depth-averaged east and north current (m/s) over the good bins of each ensemble.

    Returns ``(u_east, u_north, n_good)``; ensembles with fewer than
    ``min_good_bins`` good bins get NaN.
    """
    for v in ("u_east", "u_north", "good"):
        if v not in adcp:
            raise ValueError(
                f"tidal: the ADCP Dataset has no variable {v!r} "
                "(read it with estuarywaves.io.read_adcp)"
            )
    good = adcp["good"].transpose("time", "bin").values.astype(bool)
    ue = np.where(good, adcp["u_east"].transpose("time", "bin").values, np.nan)
    un = np.where(good, adcp["u_north"].transpose("time", "bin").values, np.nan)
    n = good.sum(axis=1)
    cnt = np.maximum(n, 1)
    me = np.where(n > 0, np.nansum(ue, axis=1) / cnt, np.nan)
    mn = np.where(n > 0, np.nansum(un, axis=1) / cnt, np.nan)
    few = n < min_good_bins
    me[few] = np.nan
    mn[few] = np.nan
    return me, mn, n


def tidal_phase(
    adcp: xr.Dataset,
    *,
    flood_direction: float | None = None,
    slack_speed: float = 0.05,
    min_good_bins: int = 3,
) -> xr.Dataset:
    """Classify every ADCP ensemble as ebb, flood or slack.

    Parameters
    ----------
    adcp : xarray.Dataset
        From :func:`estuarywaves.io.read_adcp` (``u_east``, ``u_north``,
        ``good``, and ``transducer_depth`` when ``flood_direction`` is not given).
    flood_direction : float, optional
        Direction the flood current goes to, degrees clockwise from true north.
    slack_speed : float
        Along-axis speed (m/s) below which the tide is slack.
    min_good_bins : int
        Minimum good bins for an ensemble to be classified.

    Returns
    -------
    xarray.Dataset
        dims ``(time,)``: ``u_mean_east``, ``u_mean_north``, ``u_major`` (m/s,
        positive = flood), ``u_minor`` (m/s, 90° clockwise of the flood axis),
        ``phase`` (str), ``phase_code`` (see :data:`PHASES`).  ``attrs``: the
        flood axis direction (degrees, going to), how it was oriented, the
        fraction of variance along it and the counts per phase.

    Raises
    ------
    ValueError
        Missing variables, fewer than 3 classifiable ensembles, or no
        ``flood_direction`` and no varying water level to orient the axis.
    """
    me, mn, n_good = depth_mean_current(adcp, min_good_bins)
    ok = np.isfinite(me) & np.isfinite(mn)
    if ok.sum() < 3:
        raise ValueError(
            f"tidal: only {int(ok.sum())} ensembles have {min_good_bins} or more good "
            "bins; cannot find the principal axis"
        )
    cov = np.cov(np.vstack([me[ok], mn[ok]]))
    w, v = np.linalg.eigh(cov)
    axis = v[:, np.argmax(w)]  # (east, north) unit vector
    explained = float(w.max() / w.sum()) if w.sum() > 0 else np.nan
    if flood_direction is not None:
        th = np.deg2rad(float(flood_direction))
        if axis @ np.array([np.sin(th), np.cos(th)]) < 0:
            axis = -axis
        source = f"flood_direction={float(flood_direction):g} deg given"
    else:
        if "transducer_depth" not in adcp.coords and "transducer_depth" not in adcp:
            raise ValueError(
                "tidal: no transducer_depth to tell flood from ebb; pass "
                "flood_direction=<degrees the flood goes to>"
            )
        depth = np.asarray(adcp["transducer_depth"].values, dtype=float)
        t = (adcp["time"].values - adcp["time"].values[0]) / np.timedelta64(1, "s")
        rise = np.gradient(depth, t) if depth.size > 2 else np.zeros_like(depth)
        m = ok & np.isfinite(rise)
        major = me * axis[0] + mn * axis[1]
        if m.sum() < 3 or np.nanstd(depth[m]) < 0.05:
            raise ValueError(
                "tidal: the water level does not vary enough to tell flood from ebb; "
                "pass flood_direction=<degrees the flood goes to>"
            )
        if np.corrcoef(major[m], rise[m])[0, 1] < 0:
            axis = -axis
        source = "orientation from the water level: flood is the sense correlated with rising tide"
    u_major = me * axis[0] + mn * axis[1]
    u_minor = me * axis[1] - mn * axis[0]
    phase = np.full(me.size, "unknown", dtype=object)
    phase[ok & (u_major >= slack_speed)] = "flood"
    phase[ok & (u_major <= -slack_speed)] = "ebb"
    phase[ok & (np.abs(u_major) < slack_speed)] = "slack"
    code = np.array([PHASES[p] for p in phase], dtype=np.int8)
    direction = float(np.rad2deg(np.arctan2(axis[0], axis[1])) % 360.0)
    ds = xr.Dataset(coords={"time": adcp["time"].values})
    ms = {"units": "m s-1"}
    ds["u_mean_east"] = ("time", me, {**ms, "long_name": "depth-mean eastward current (good bins)"})
    ds["u_mean_north"] = ("time", mn, {**ms, "long_name": "depth-mean northward current"})
    ds["u_major"] = (
        "time",
        u_major,
        {**ms, "long_name": "depth-mean current along the flood axis (positive = flood)"},
    )
    ds["u_minor"] = ("time", u_minor, {**ms, "long_name": "depth-mean current across the axis"})
    ds["n_good_bins"] = ("time", n_good)
    ds["phase"] = ("time", phase.astype(str))
    ds["phase_code"] = (
        "time",
        code,
        {
            "flag_values": np.array(list(PHASES.values()), np.int8),
            "flag_meanings": " ".join(PHASES),
        },
    )
    ds.attrs = {
        "flood_axis_direction_deg": direction,
        "flood_axis_convention": "degrees clockwise from true north, direction the flood goes to",
        "axis_orientation": source,
        "axis_variance_fraction": explained,
        "slack_speed_m_s": float(slack_speed),
        **{f"n_{p}": int(np.count_nonzero(phase == p)) for p in PHASES},
    }
    return ds


def phase_segments(
    phase: xr.Dataset | xr.DataArray,
) -> list[tuple[str, np.datetime64, np.datetime64]]:
    """Runs of consecutive ebb or flood, ignoring slack and unknown ensembles between them.

    Returns
    -------
    list of (phase, start, end)
        ``phase`` is ``"ebb"`` or ``"flood"``; ``start``/``end`` are the times of
        the first and last ensemble of the run.  Consecutive entries alternate.
    """
    da = phase["phase"] if isinstance(phase, xr.Dataset) else phase
    labels = np.asarray(da.values).astype(str)
    times = da["time"].values
    segs: list[tuple[str, np.datetime64, np.datetime64]] = []
    for lab, t in zip(labels, times, strict=True):
        if lab not in ("ebb", "flood"):
            continue
        if segs and segs[-1][0] == lab:
            segs[-1] = (lab, segs[-1][1], t)
        else:
            segs.append((lab, t, t))
    return segs


def tidal_period(phase: xr.Dataset, min_duration: float = 1.0) -> float:
    """Mean tidal period (hours) from the starts of successive flood runs.

    Runs shorter than ``min_duration`` hours are merged into their neighbours
    first (brief flickers about slack).

    Returns
    -------
    float
        Median interval between flood onsets, hours (NaN with fewer than 2 floods).
    """
    segs = phase_segments(phase)
    hour = np.timedelta64(3600, "s")
    merged: list[tuple[str, np.datetime64, np.datetime64]] = []
    for s in segs:
        if (s[2] - s[1]) / hour < min_duration and merged:
            continue
        if merged and merged[-1][0] == s[0]:
            merged[-1] = (s[0], merged[-1][1], s[2])
        else:
            merged.append(s)
    starts = np.array([s[1] for s in merged if s[0] == "flood"])
    if starts.size < 2:
        return float("nan")
    return float(np.median(np.diff(starts) / hour))
