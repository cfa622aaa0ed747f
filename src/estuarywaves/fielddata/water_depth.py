"""The water depth of each sea state, from the data or the configuration.

Precedence (the first that gives a positive, finite depth wins):

1. ``"adcp"``: the paired ADCP ensemble's ``water_depth`` (bed depth below the
   instantaneous surface, per ensemble, so the tide changes it; see
   :mod:`estuarywaves.io.adcp_common`);
2. ``"buoy"``: the spectra file's ``water_depth`` (CDIP carries the station's
   nominal depth; scalar or per time);
3. ``"config"``: the configured ``depth`` (m).

Overrides: ``depth = "deep"`` forces deep water for every sea state (source
``"deep"``, depth ``None``: the limit h → ∞, the behaviour before depths were
read from the data); ``depth_source = "config"`` with a number forces that
number over the data.  When none of the three gives a depth the sea state
has none, which is an error (:class:`ValueError`) naming its time and the
settings that would supply one.

Checks: a depth must be positive and finite, and no shallower than the
deepest good ADCP bin of the paired ensemble (an error naming the time).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike

__all__ = [
    "DEPTH_SOURCES",
    "SeaStateDepth",
    "check_depth_setting",
    "adcp_water_depth",
    "buoy_water_depth",
    "select_depth",
    "sea_state_depth",
]

#: Where a sea state's depth came from.
DEPTH_SOURCES: tuple[str, ...] = ("adcp", "buoy", "config", "deep")


@dataclass(frozen=True)
class SeaStateDepth:
    """The depth used for one sea state.

    Attributes
    ----------
    depth : float or None
        Water depth, m (> 0); None for deep water.
    source : str
        One of :data:`DEPTH_SOURCES`.
    """

    depth: float | None
    source: str

    @property
    def depth_m(self) -> float:
        """The depth in m, NaN for deep water (for tables)."""
        return float("nan") if self.depth is None else float(self.depth)


def check_depth_setting(
    depth: float | str | None, depth_source: str = "data"
) -> tuple[float | str | None, str]:
    """Validate a configured ``depth`` and ``depth_source``.

    Parameters
    ----------
    depth : None, "deep" or float
        None: from the data only; ``"deep"``: deep water for every sea state;
        a number (m): the fallback after the ADCP and the buoy file.
    depth_source : {"data", "config"}
        ``"config"`` makes a numeric ``depth`` override the data.

    Returns
    -------
    (depth, depth_source)
        ``depth`` as None, ``"deep"`` or a float.

    Raises
    ------
    ValueError
        A depth that is not ``"deep"`` or a positive finite number, an unknown
        ``depth_source``, or ``depth_source = "config"`` without a number.
    """
    if depth_source not in ("data", "config"):
        raise ValueError(f"depth_source: expected 'data' or 'config', got {depth_source!r}")
    if depth is None or depth == "deep":
        if depth_source == "config" and depth is None:
            raise ValueError("depth_source = 'config' needs depth = <metres> or 'deep'")
        return depth, depth_source
    if isinstance(depth, bool) or not isinstance(depth, int | float | np.floating | np.integer):
        raise ValueError(f"depth: expected 'deep' or a number of metres, got {depth!r}")
    value = float(depth)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"depth: must be positive and finite (m), got {depth!r}")
    return value, depth_source


def _positive(value: object) -> float | None:
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return v if np.isfinite(v) and v > 0 else None


def adcp_water_depth(adcp: xr.Dataset, index: int) -> float | None:
    """``water_depth`` of ensemble ``index`` (m), or None when the ADCP gives none there."""
    if "water_depth" not in adcp.variables:
        return None
    wd = adcp["water_depth"]
    if "time" not in wd.dims:
        return _positive(wd.values)
    return _positive(wd.isel(time=int(index)).values)


def buoy_water_depth(spectra: xr.Dataset, index: int) -> float | None:
    """The spectra file's ``water_depth`` (m) for spectrum ``index``, or None."""
    if "water_depth" not in spectra.variables:
        return None
    wd = spectra["water_depth"]
    if "time" in wd.dims:
        return _positive(wd.isel(time=int(index)).values)
    return _positive(np.asarray(wd.values).ravel()[0] if wd.size == 1 else None)


def select_depth(
    adcp_depth: float | None,
    buoy_depth: float | None,
    depth: float | str | None = None,
    *,
    depth_source: str = "data",
    deepest_bin: float | None = None,
    time: object = None,
) -> SeaStateDepth:
    """The depth of one sea state, in the documented precedence (module docstring).

    Parameters
    ----------
    adcp_depth : float or None
        The paired ensemble's water depth, m (None or NaN: none).
    buoy_depth : float or None
        The spectra file's water depth, m (None or NaN: none).
    depth : None, "deep" or float
        The configured depth (see :func:`check_depth_setting`).
    depth_source : {"data", "config"}
        ``"config"``: a numeric ``depth`` overrides the data.
    deepest_bin : float, optional
        Depth below the surface of the deepest good ADCP bin, m (> 0); the
        chosen depth may not be shallower.
    time : optional
        The sea state's time, for messages.

    Returns
    -------
    SeaStateDepth

    Raises
    ------
    ValueError
        Invalid settings, no depth from any source, or a depth shallower
        than the deepest good bin; the message names the time.
    """
    depth, depth_source = check_depth_setting(depth, depth_source)
    when = f" at {pd.Timestamp(time)}" if time is not None else ""
    if depth == "deep":
        return SeaStateDepth(None, "deep")
    if depth_source == "config":
        chosen = SeaStateDepth(float(depth), "config")  # type: ignore[arg-type]
    elif (a := _positive(adcp_depth)) is not None:
        chosen = SeaStateDepth(a, "adcp")
    elif (b := _positive(buoy_depth)) is not None:
        chosen = SeaStateDepth(b, "buoy")
    elif depth is not None:
        chosen = SeaStateDepth(float(depth), "config")
    else:
        raise ValueError(
            f"no water depth for the sea state{when}: the paired ADCP ensemble gives none "
            "(give instrument_height for an up-looking ADCP) and the spectra file carries "
            "none; set [site] depth = <metres> (or \"deep\")"
        )
    if deepest_bin is not None and np.isfinite(deepest_bin):
        assert chosen.depth is not None
        if chosen.depth < float(deepest_bin):
            raise ValueError(
                f"water depth {chosen.depth:.2f} m ({chosen.source}){when} is shallower than "
                f"the deepest good ADCP bin, {float(deepest_bin):.2f} m below the surface"
            )
    return chosen


def sea_state_depth(
    adcp: xr.Dataset,
    ensemble: int,
    spectra: xr.Dataset,
    spectrum: int,
    depth: float | str | None = None,
    *,
    depth_source: str = "data",
    z_good: ArrayLike | None = None,
) -> SeaStateDepth:
    """:func:`select_depth` for a paired ADCP ensemble and spectrum.

    Parameters
    ----------
    adcp : xarray.Dataset
        From :func:`estuarywaves.io.read_adcp`.
    ensemble : int
        The paired ensemble.
    spectra : xarray.Dataset
        From :func:`estuarywaves.io.read_spectra`.
    spectrum : int
        The spectrum's index (its time names the sea state in messages).
    depth, depth_source
        As for :func:`select_depth`.
    z_good : array_like, optional
        Heights of the good bins used (m, < 0); default the ensemble's ``good`` bins.

    Returns
    -------
    SeaStateDepth
    """
    if z_good is None:
        e = adcp.isel(time=int(ensemble))
        z_good = np.asarray(e["z"].values, dtype=float)[np.asarray(e["good"].values, bool)]
    z = np.asarray(z_good, dtype=float)
    z = z[np.isfinite(z)]
    deepest = float(-z.min()) if z.size else None
    return select_depth(
        adcp_water_depth(adcp, ensemble),
        buoy_water_depth(spectra, spectrum),
        depth,
        depth_source=depth_source,
        deepest_bin=deepest,
        time=spectra["time"].values[int(spectrum)],
    )
