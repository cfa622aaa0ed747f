"""The current of ``validate --adcp``: each block paired with its ADCP profile, as a campaign does.

Each block is paired with the ADCP ensemble nearest its middle
(:func:`estuarywaves.fielddata.pairing.pair_indices`, within ``tolerance``; the
gaps of the ADCP record are respected).  The ensemble's good bins (the
reader's QC, ``good``) are projected on the mean wave direction
(:func:`~estuarywaves.fielddata.pairing.along_wave_profile`) and continued to
the surface by the campaign's own continuation
(:func:`estuarywaves.campaign.inputs.continue_profile`: polynomial by
default).  The predictions are those of the campaign's plan
(:func:`estuarywaves.campaign.predictions.plan_for`), with the spectrum mapped
to the engine's frame as the campaign maps it
(:func:`~estuarywaves.campaign.predictions.map_plan`):

``sheared``
    the continued profile (Earth frame: the spectrum mapped on it, the
    moored sensor's hull and filter at the absolute frequencies);
``uniform_current``
    a depth-uniform current of the same ``U(0)`` (the shear-free
    prediction; the shear effect is ``sheared − uniform_current``);
``no_current``
    the spectrum taken as intrinsic, no current.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike

from estuarywaves.campaign import predictions
from estuarywaves.campaign.inputs import continue_profile
from estuarywaves.campaign.sensor_predictions import SensorRecord, sensor_record
from estuarywaves.fielddata import pairing
from estuarywaves.seas.sensors import Response

__all__ = ["PREDICTIONS", "BlockCurrent", "RecordCurrents", "record_currents",
           "current_records"]

#: The predictions with a current, by column suffix.
PREDICTIONS = ("sheared", "uniform_current", "no_current")
_PLAN_NAMES = {predictions.NO_CURRENT: "no_current", predictions.NO_SHEAR: "uniform_current"}


@dataclass
class BlockCurrent:
    """The ADCP profile paired with one block.

    Attributes
    ----------
    z, u : ndarray
        Good bins (m, < 0, ascending) and the along-wave current (m/s, Earth frame).
    time : numpy.datetime64
        Ensemble time.
    dt_s : float
        Ensemble time − block middle, s.
    depth : float or None
        m.
    frame : str
        ``"earth"`` (moored sensor) or ``"surface"`` (drifter).
    method : str
        Continuation to the surface.
    """

    z: np.ndarray
    u: np.ndarray
    time: np.datetime64
    dt_s: float
    depth: float | None
    frame: str = "earth"
    method: str = "polynomial"
    degree: int = 7
    noise_m_s: float = 0.01
    surface_current: float = np.nan
    surface_shear: float = np.nan

    def columns(self) -> dict:
        """The block-table columns that describe the pairing and the current."""
        return {"adcp_time": self.time, "adcp_dt_s": self.dt_s, "adcp_bins": int(self.z.size),
                "adcp_z_top_m": float(self.z.max()), "current_u0_m_s": self.surface_current,
                "current_surface_shear_1_s": self.surface_shear}


@dataclass
class RecordCurrents:
    """An ADCP record and how its ensembles are paired with the blocks."""

    adcp: xr.Dataset
    wave_dir_from: float
    tolerance: str = "30min"
    depth: float | None = None
    frame: str = "earth"
    method: str = "polynomial"
    degree: int = 7
    noise_m_s: float = 0.01
    source: str = ""

    def block(self, start: np.datetime64, stop: np.datetime64) -> BlockCurrent | None:
        """The profile paired with the block ``[start, stop)`` (None: no ensemble in
        tolerance, or no good bin)."""
        mid = np.asarray([start + (stop - start) // 2]).astype("datetime64[ns]")
        i = int(pairing.pair_indices(mid, self.adcp["time"].values, self.tolerance)[0])
        if i < 0:
            return None
        try:
            z, u = pairing.along_wave_profile(self.adcp, i, self.wave_dir_from)
        except ValueError:
            return None
        if z.size < 4:
            return None
        t = self.adcp["time"].values[i]
        return BlockCurrent(z, u, t, float((t - mid[0]) / np.timedelta64(1, "s")), self.depth,
                            self.frame, self.method, self.degree, self.noise_m_s)


def record_currents(adcp: xr.Dataset, wave_dir_from: float, **kw: object) -> RecordCurrents:
    """:class:`RecordCurrents` of an ADCP Dataset (:func:`estuarywaves.io.read_adcp`).

    Raises
    ------
    ValueError
        The ADCP's clock is not known to be UTC.
    """
    pairing.require_utc(adcp, "adcp")
    if not np.isfinite(wave_dir_from):
        raise ValueError("the mean wave direction is needed to project the current on the "
                         "waves")
    return RecordCurrents(adcp, float(wave_dir_from), **kw)


def current_records(current: BlockCurrent, omega: ArrayLike, density: ArrayLike, sensor: str, *,
                    response: Response | None = None, depth: float | None = None,
                    g: float = 9.81, n_components: int = 64) -> dict[str, SensorRecord | str]:
    """The sensor's record on each current of :data:`PREDICTIONS` (or why it has none).

    ``omega, density``: the block's spectrum as measured (rad/s, m²·s; absolute
    frequencies for a moored sensor).  ``depth``: the block's depth, m.
    """
    tp = 2 * np.pi / float(omega[int(np.argmax(density))])
    ex = continue_profile(current.z, current.u, tp, (current.method,), current.degree,
                          current.noise_m_s)[current.method]
    current.surface_current = float(ex.surface_current)
    current.surface_shear = float(ex.profile.dU(np.array(0.0)))
    plans = predictions.plan_for({current.method: ex.profile},
                                 {current.method: float(ex.surface_current)}, current.method,
                                 current.frame, depth)
    out: dict[str, SensorRecord | str] = {}
    for plan in plans:
        name = _PLAN_NAMES.get(plan.name, "sheared" if plan.name == current.method else None)
        if name is None:
            continue
        mapped = predictions.map_plan(omega, density, plan, current.frame, g)
        if mapped.error:
            out[name] = mapped.error
            continue
        u0 = plan.u_along if plan.earth is not None else 0.0
        try:
            out[name] = sensor_record(mapped.omega, mapped.density, plan.profile, sensor,
                                      surface_current=u0, depth=plan.depth, g=g,
                                      n_components=n_components, response=response)
        except ValueError as exc:
            out[name] = str(exc)
    if current.frame == "surface" and "uniform_current" in out:
        out.setdefault("no_current", out["uniform_current"])
    return out
