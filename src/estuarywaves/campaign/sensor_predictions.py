r"""The skewness a campaign's elevation sensor records, predicted for each sea state.

A campaign's predictions are for a fixed sensor (the Eulerian elevation at a
point).  Where a sea state has a measured block of an elevation record
(:mod:`estuarywaves.campaign.measured_columns`), the prediction compared with
it is that of the sensor that wrote the record (``sensor_kind`` of the record,
or ``[elevation] sensor``): ``fixed``, ``surface_following``, ``waverider`` or
``spotter``
(:func:`estuarywaves.seas.sensors.sensor_sea`).  For the primary continuation
and for the shear-free prediction (``no_shear``: on an Earth-frame sea state the
uniform current of the continuation's ``U(0)``), on the spectrum the campaign
analysed (mapped to the engine's frame,
:mod:`estuarywaves.campaign.predictions`):

* the sea is discretised into ``n_components`` equal-energy components with
  their kernels (:func:`estuarywaves.seas.random_sea.sea_state`), on the
  spectrum resampled as the campaign's ensembles resample it
  (:func:`estuarywaves.campaign.shear_effect.resample`);
* a surface-following hull of a moored buoy (spectrum measured in the Earth
  frame) makes its excursion at the absolute frequency ``ω_a = ω + k U(0)``
  (``omega_hull`` of :func:`~estuarywaves.seas.sensors.sensor_sea`); a drifter's
  at the intrinsic one;
* a filtered sensor filters what it records, at the frequencies it records:
  the absolute ones of a moored buoy
  (:func:`estuarywaves.seas.sensors.filter_kernels` on ``ω_a``);
* the skewness is exact from the record's kernels,
  :func:`estuarywaves.theory.second_order_skewness` (one-point statistics
  do not depend on the frame otherwise).
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike

from estuarywaves.campaign.shear_effect import resample
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile
from estuarywaves.seas import spectra
from estuarywaves.seas.random_sea import sea_state
from estuarywaves.seas.sensors import SENSOR_MODELS, Response, sensor_sea
from estuarywaves.theory.narrow_band import second_order_skewness

__all__ = ["sensor_skewness", "sensor_task"]


def sensor_skewness(
    omega: ArrayLike,
    density: ArrayLike,
    profile: Profile,
    sensor: str,
    *,
    surface_current: float = 0.0,
    depth: float | None = None,
    g: float = 9.81,
    n_components: int = 128,
    response: Response | None = None,
) -> float:
    """Second-order skewness of the record ``sensor`` writes of one sea state.

    Parameters
    ----------
    omega, density : array_like, shape (n,)
        Intrinsic (engine-frame) spectrum ``S(ω)``, rad/s and m²·s.
    profile : Profile
        Surface-frame current along the waves (``U(0) = 0``).
    sensor : {"fixed", "surface_following", "waverider", "spotter"}
    surface_current : float
        ``U(0)`` along the waves, m/s, of a sensor moored in the Earth frame
        (its hull moves and its filter acts at ``ω_a = ω + k U(0)``); 0 for a
        drifter or without a current.
    depth : float or None
        Water depth, m (None: deep water).
    g : float
        m/s².
    n_components : int
        Equal-energy components of the discrete sea.
    response : InstrumentResponse or DigitalResponse, optional
        The filter of a ``waverider`` (default the Datawell DWR-MkIII) or a
        ``spotter`` (default :data:`~estuarywaves.seas.sensors.SPOTTER`).

    Returns
    -------
    float
        ``λ₃ = E[ζ³]/(Var ζ)^{3/2}`` of the sensor's record (module docstring).
    """
    if sensor not in SENSOR_MODELS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_MODELS)}, got {sensor!r}")
    om, dens = spectra.check_density(omega, density)
    om, dens = resample(om, dens, 16 * int(n_components))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        sea = sea_state(om, dens, profile, n_components=n_components, g=g, depth=depth)
    omega_abs = sea.omega + np.asarray(sea.k) * float(surface_current)
    if not np.all(omega_abs > 0):
        raise ValueError("sensor_skewness: a component's absolute frequency omega + k U(0) is "
                         "not positive")
    rec = sensor_sea(sea, sensor, response=response, omega_hull=omega_abs,
                     omega_record=omega_abs)
    return float(second_order_skewness(rec.energy, rec.a_plus, rec.a_minus))


def sensor_task(payload) -> tuple[float, str]:
    """:func:`sensor_skewness` of one payload ``(omega, density, profile, sensor, u0, depth,
    n_components)``: ``(λ₃, "")``, or ``(NaN, why)`` if it cannot be computed."""
    omega, density, profile, sensor, u0, depth, n = payload
    try:
        return sensor_skewness(omega, density, profile, sensor, surface_current=u0,
                               depth=depth, n_components=n), ""
    except ValueError as exc:
        return np.nan, str(exc)
