"""Pairing wave spectra with current profiles, and projecting currents on the waves.

Direction conventions (all degrees clockwise from true north):

* waves: ``dir`` from the buoy is where the waves come **from**; they travel
  towards ``dir + 180°``;
* currents: ADCP ``u_east``/``u_north`` and current directions are where the
  water goes **to**.

So the current component along the wave propagation direction is::

    U = u_E sin(θ) + u_N cos(θ),   θ = dir_from + 180°

positive when the current goes with the waves.

Pairing in time needs both records in UTC: :func:`pair` refuses a Dataset
whose ``attrs["time_zone"]`` is not ``"UTC"`` (the readers set it; see
:mod:`estuarywaves.io.timezones`).  Each spectrum gets the nearest profile within ``tolerance``,
but never across a gap in the profile record: when the spectrum's time lies
between two profiles more than ``max_gap`` apart it is paired only if it is
within half the nominal profile spacing of one of them.  Unpaired spectra are
counted and reported, never silently dropped.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "propagation_direction",
    "along_wave_component",
    "east_north_profile",
    "mean_wave_direction",
    "pair_indices",
    "require_utc",
    "pair",
    "along_wave_profile",
]


def propagation_direction(dir_from: ArrayLike) -> NDArray[np.float64]:
    """Direction the waves travel to (degrees) from the direction they come from."""
    return np.mod(np.asarray(dir_from, dtype=float) + 180.0, 360.0)


def along_wave_component(
    u_east: ArrayLike, u_north: ArrayLike, wave_dir_from: ArrayLike
) -> NDArray[np.float64]:
    """Current component along the wave propagation direction, m/s.

    Parameters
    ----------
    u_east, u_north : array_like
        Current components (m/s), going-to convention.
    wave_dir_from : array_like
        Wave direction, degrees clockwise from true north, coming **from**;
        broadcast against the velocities.

    Returns
    -------
    ndarray
        ``U = u_E sin θ + u_N cos θ`` with ``θ = wave_dir_from + 180°``.
    """
    th = np.deg2rad(propagation_direction(wave_dir_from))
    return np.asarray(u_east, dtype=float) * np.sin(th) + np.asarray(u_north, dtype=float) * np.cos(
        th
    )


def mean_wave_direction(
    spectra: xr.Dataset, band: tuple[float, float] | None = None
) -> xr.DataArray:
    """Energy-weighted circular mean of ``dir(time, freq)`` (degrees, coming from).

    ``θ̄ = atan2(Σ E df sin θ, Σ E df cos θ)`` over the finite bins of ``band`` (Hz).

    Raises
    ------
    ValueError
        The Dataset has no ``dir`` variable.
    """
    if "dir" not in spectra:
        raise ValueError(
            "mean_wave_direction: the spectra have no 'dir' variable (this file "
            "format has no directions); give the wave direction explicitly"
        )
    e = spectra["efth"]
    d = np.deg2rad(spectra["dir"])
    df = spectra["df"] if "df" in spectra.coords else 1.0
    w = (e * df).where(np.isfinite(d) & np.isfinite(e), 0.0)
    if band is not None:
        w = w.where((spectra["freq"] >= band[0]) & (spectra["freq"] <= band[1]), 0.0)
    s = (w * np.sin(d.fillna(0.0))).sum("freq")
    c = (w * np.cos(d.fillna(0.0))).sum("freq")
    out = np.mod(np.rad2deg(np.arctan2(s, c)), 360.0).where(w.sum("freq") > 0)
    out.attrs = {
        "units": "degree",
        "standard_name": "sea_surface_wave_from_direction",
        "long_name": "energy-weighted mean wave direction (coming from)",
    }
    return out.rename("mean_dir")


def _td(x: str | np.timedelta64 | pd.Timedelta | float) -> np.timedelta64:
    if isinstance(x, int | float):
        return np.timedelta64(int(round(x * 1e9)), "ns")
    return pd.Timedelta(x).to_timedelta64()


def pair_indices(
    target_times: ArrayLike,
    source_times: ArrayLike,
    tolerance: str | np.timedelta64 | pd.Timedelta | float = "30min",
    max_gap: str | np.timedelta64 | pd.Timedelta | float | None = None,
) -> NDArray[np.int64]:
    """Index of the nearest source time for each target time, or −1.

    Parameters
    ----------
    target_times : array_like of datetime64, shape (n,)
        E.g. spectrum times.
    source_times : array_like of datetime64, shape (m,)
        E.g. ADCP ensemble times; sorted ascending.
    tolerance : str, timedelta or float
        Largest allowed ``|t_target − t_source|`` (strings as pandas, floats in s).
    max_gap : str, timedelta or float, optional
        Source intervals longer than this are gaps (default 3 × the median
        source spacing).  A target inside a gap, or before the first or after
        the last source time, is paired only if it lies within half the
        median spacing of the nearest source time.

    Returns
    -------
    ndarray of int, shape (n,)
    """
    tt = pd.to_datetime(np.asarray(target_times)).values.astype("datetime64[ns]")
    ts = pd.to_datetime(np.asarray(source_times)).values.astype("datetime64[ns]")
    if ts.size == 0:
        return np.full(tt.size, -1, dtype=np.int64)
    if np.any(np.diff(ts) < np.timedelta64(0, "ns")):
        raise ValueError("pair_indices: source times must be sorted ascending")
    tol = _td(tolerance)
    spacing = np.diff(ts)
    nominal = np.median(spacing) if spacing.size else np.timedelta64(0, "ns")
    gap = _td(max_gap) if max_gap is not None else 3 * nominal
    j = np.searchsorted(ts, tt)
    lo = np.clip(j - 1, 0, ts.size - 1)
    hi = np.clip(j, 0, ts.size - 1)
    d_lo = np.abs(tt - ts[lo])
    d_hi = np.abs(ts[hi] - tt)
    idx = np.where(d_hi < d_lo, hi, lo)
    dist = np.minimum(d_lo, d_hi)
    ok = dist <= tol
    inside = (j > 0) & (j < ts.size)
    span = np.where(inside, ts[hi] - ts[lo], np.timedelta64(0, "ns"))
    half = nominal // 2 if ts.size > 1 else tol
    edge_or_gap = ~inside | (span > gap)
    ok &= ~edge_or_gap | (dist <= half)
    return np.where(ok, idx, -1).astype(np.int64)


def require_utc(ds: xr.Dataset, what: str) -> None:
    """Raise ``ValueError`` unless ``ds.attrs["time_zone"] == "UTC"``.

    Parameters
    ----------
    ds : xarray.Dataset
        Spectra or ADCP Dataset from :mod:`estuarywaves.io`.
    what : {"spectra", "adcp"}
        Which input, for the message (it names the keyword and config key to set).
    """
    zone = str(ds.attrs.get("time_zone", "unknown"))
    if zone == "UTC":
        return
    reader = "read_spectra" if what == "spectra" else "read_adcp"
    src = ds.attrs.get("source_file", f"the {what} Dataset")
    raise ValueError(
        f"pair: the {what} times ({src}) are in an unknown time zone "
        f"(attrs['time_zone'] = {zone!r}); state the zone of the file's clock with "
        f"estuarywaves.io.{reader}(..., timezone='UTC-04:00' or an IANA name such as "
        f"'America/Halifax'), or [{what}] timezone = \"...\" in the campaign config"
    )


def pair(
    spectra: xr.Dataset,
    adcp: xr.Dataset,
    tolerance: str | np.timedelta64 | pd.Timedelta | float = "30min",
    max_gap: str | np.timedelta64 | pd.Timedelta | float | None = None,
) -> xr.Dataset:
    """Pair every spectrum with the nearest ADCP ensemble in time.

    Parameters
    ----------
    spectra : xarray.Dataset
        With a ``time`` coordinate in UTC (``attrs["time_zone"] == "UTC"``).
    adcp : xarray.Dataset
        With a sorted ``time`` coordinate in UTC (likewise).
    tolerance, max_gap
        See :func:`pair_indices`.

    Returns
    -------
    xarray.Dataset
        On the spectra's ``time``: ``profile_index`` (−1 if unpaired),
        ``profile_time`` (NaT if unpaired), ``dt`` (profile − spectrum time,
        s) and ``paired`` (bool).  ``attrs`` counts the unpaired spectra
        (also warned about).

    Raises
    ------
    ValueError
        Either Dataset's time zone is not known to be UTC (see :func:`require_utc`).
    """
    require_utc(spectra, "spectra")
    require_utc(adcp, "adcp")
    idx = pair_indices(spectra["time"].values, adcp["time"].values, tolerance, max_gap)
    ok = idx >= 0
    pt = np.where(ok, adcp["time"].values[np.clip(idx, 0, None)], np.datetime64("NaT", "ns"))
    dt = (pt - spectra["time"].values) / np.timedelta64(1, "s")
    out = xr.Dataset(coords={"time": spectra["time"].values})
    out["profile_index"] = ("time", idx)
    out["profile_time"] = ("time", pt)
    out["dt"] = (
        "time",
        np.where(ok, dt, np.nan),
        {"units": "s", "long_name": "profile time - spectrum time"},
    )
    out["paired"] = ("time", ok)
    out.attrs = {
        "tolerance": str(pd.Timedelta(_td(tolerance))),
        "n_paired": int(ok.sum()),
        "n_unpaired": int((~ok).sum()),
    }
    if (~ok).any():
        warnings.warn(
            f"pair: {int((~ok).sum())} of {ok.size} spectra have no ADCP ensemble within "
            f"{out.attrs['tolerance']} (or fall in a gap of the ADCP record)",
            RuntimeWarning,
            stacklevel=2,
        )
    return out


def along_wave_profile(
    adcp: xr.Dataset, time_index: int, wave_dir_from: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Good bins of one ensemble projected on the wave propagation direction.

    Parameters
    ----------
    adcp : xarray.Dataset
        From :func:`estuarywaves.io.read_adcp`.
    time_index : int
        Ensemble index.
    wave_dir_from : float
        Wave direction, degrees, coming from.

    Returns
    -------
    z : ndarray, shape (n,)
        Bin heights, m (< 0), ascending (deepest first).
    u : ndarray, shape (n,)
        Along-wave current, m/s (positive with the waves, Earth frame).

    Raises
    ------
    ValueError
        The ensemble has no good bin.
    """
    z, ue, un = east_north_profile(adcp, time_index)
    return z, along_wave_component(ue, un, wave_dir_from)


def east_north_profile(
    adcp: xr.Dataset, time_index: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Good bins of one ensemble: ``(z, u_east, u_north)``, ascending in ``z``.

    The same bins, in the same order, as :func:`along_wave_profile`; both
    components in m/s (the direction the water goes to), Earth frame.

    Raises
    ------
    ValueError
        The ensemble has no good bin.
    """
    e = adcp.isel(time=int(time_index))
    good = np.asarray(e["good"].values, dtype=bool)
    z = np.asarray(e["z"].values, dtype=float)[good]
    if z.size == 0:
        raise ValueError(
            f"ensemble {time_index} ({e['time'].values}) has no "
            "bin that passes QC (all-NaN or flagged profile)"
        )
    order = np.argsort(z)
    ue = np.asarray(e["u_east"].values, dtype=float)[good][order]
    un = np.asarray(e["u_north"].values, dtype=float)[good][order]
    return z[order], ue, un
