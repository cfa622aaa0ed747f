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
  spectrum resampled (:func:`estuarywaves.campaign.shear_effect.resample`) to
  :data:`RESAMPLE_POINTS` frequencies or 64 per component of the quadrature;
* a surface-following hull of a moored buoy (spectrum measured in the Earth
  frame) makes its excursion at the absolute frequency ``ω_a = ω + k U(0)``
  (``omega_hull`` of :func:`~estuarywaves.seas.sensors.sensor_sea`); a drifter's
  at the intrinsic one;
* a filtered sensor filters what it records, at the frequencies it records:
  the absolute ones of a moored buoy
  (:func:`estuarywaves.seas.sensors.filter_kernels` on ``ω_a``);
* the skewness held against a measurement is the converged leading order
  ``λ₃ = 3 E[ζ₁²ζ₂]/σ³`` of the record's kernels, with ``sigma`` the measured
  standard deviation (else that of the components): the double integral over
  the spectrum, by the quadrature of
  :mod:`estuarywaves.seas.kernel_quadrature` (at least
  :data:`~estuarywaves.seas.kernel_quadrature.QUADRATURE_COMPONENTS`
  equal-energy components with their own kernels, the hull and the filter
  applied there, the diagonal at its continuum limit): the continuum integral,
  whatever ``n_components`` the discrete sea has. The exact skewness of the
  finite-``N`` second-order model
  (:func:`estuarywaves.theory.second_order_skewness`, ``method="exact"``) adds
  the bound-wave variance and a cubic trace term: both grow with
  ``∫ S k² dω``, which a measured spectrum's noise floor dominates, and they are of the
  order of the third-order terms the model lacks; it is a sensitivity, not the
  prediction (one-point statistics do not depend on the frame otherwise).

:func:`sensor_record` is the one implementation of the sensor's record,
called by the campaign (:func:`sensor_skewness`) and by
:func:`estuarywaves.campaign.validation.validate_block`.  It silences only the
:class:`~estuarywaves.physics.dispersion.CriticalLayerWarning` of the kernels
and returns its message instead.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.campaign.shear_effect import resample
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile
from estuarywaves.seas import spectra
from estuarywaves.seas.kernel_quadrature import QUADRATURE_COMPONENTS, continuum_diagonal
from estuarywaves.seas.random_sea import SeaState, sea_state
from estuarywaves.seas.sensors import SENSOR_MODELS, Response, sensor_sea
from estuarywaves.theory.band_skewness import filtered_third_moment
from estuarywaves.theory.narrow_band import second_order_skewness

__all__ = ["RESAMPLE_POINTS", "SKEWNESS_METHODS", "SensorRecord", "sensor_record",
           "record_skewness", "sensor_skewness", "SensorTask", "sensor_task"]

#: Fewest frequencies the spectrum is resampled to before its equal-energy discretisation
#: (or 64 per component of the quadrature, if more).
RESAMPLE_POINTS = 16384

#: How a skewness is computed from a record's kernels.
SKEWNESS_METHODS = ("leading_order", "exact")


@dataclass
class SensorRecord:
    """The discrete sea of the record a sensor writes (:func:`sensor_record`).

    Attributes
    ----------
    sea : SeaState
        Component variances and kernels of the sensor's record on the
        quadrature's ``M`` components (module docstring).
    omega_record : ndarray, shape (M,)
        Frequencies of those components in the record, rad/s (absolute for a
        moored sensor on a current).
    diagonal : ndarray, shape (M,)
        Continuum limit of the record's ``A⁻`` on the diagonal, 1/m.
    discrete : SeaState
        The record of the ``n_components`` components themselves (for the exact
        finite-N skewness and the Monte Carlo ensembles).
    eulerian : SeaState
        The engine's (Eulerian, surface-frame) sea of ``n_components`` components.
    warning : str
        The kernels' critical-layer or resonance warning (``""`` if none).
    """

    sea: SeaState
    omega_record: NDArray[np.float64]
    diagonal: NDArray[np.float64]
    discrete: SeaState
    eulerian: SeaState
    warning: str = ""


def sensor_record(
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
) -> SensorRecord:
    """The record ``sensor`` writes of one sea state (module docstring).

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

    Raises
    ------
    ValueError
        An unknown sensor, or a component whose absolute frequency is not positive.
    """
    if sensor not in SENSOR_MODELS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_MODELS)}, got {sensor!r}")
    om, dens = spectra.check_density(omega, density)
    n_fine = max(int(n_components), QUADRATURE_COMPONENTS)
    om, dens = resample(om, dens, max(RESAMPLE_POINTS, 64 * n_fine))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CriticalLayerWarning)
        sea = sea_state(om, dens, profile, n_components=n_components, g=g, depth=depth)
        fine = sea if n_fine == sea.n_components else sea_state(
            om, dens, profile, n_components=n_fine, g=g, depth=depth)
    note = ""
    for w in caught:
        if issubclass(w.category, CriticalLayerWarning):
            note = str(w.message)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    records = []
    for s in (sea, fine):
        omega_abs = s.omega + np.asarray(s.k) * float(surface_current)
        if not np.all(omega_abs > 0):
            raise ValueError("sensor_skewness: a component's absolute frequency omega + k U(0) "
                             "is not positive")
        records.append((sensor_sea(s, sensor, response=response, omega_hull=omega_abs,
                                   omega_record=omega_abs), omega_abs))
    (discrete, _), (rec, omega_abs) = records
    return SensorRecord(rec, omega_abs, continuum_diagonal(rec.a_minus), discrete, sea, note)


def record_skewness(record: SensorRecord, method: str = "leading_order",
                    sigma: float | None = None) -> float:
    """``λ₃`` of a :class:`SensorRecord` (module docstring).

    ``"leading_order"``: ``3 E[ζ₁²ζ₂]/σ³`` of the quadrature (``σ = sigma`` if
    given); ``"exact"``: the exact skewness of the ``n_components`` components'
    second-order model.
    """
    if method == "leading_order":
        sea = record.sea
        v = np.asarray(sea.energy, dtype=float)
        one, ones = np.ones(v.size), np.ones((v.size, v.size))
        third = filtered_third_moment(v, sea.a_plus, sea.a_minus, one, one, ones, ones,
                                      diagonal_minus=record.diagonal)
        s = float(np.sqrt(v.sum())) if sigma is None else float(sigma)
        return float(3.0 * third / s**3)
    if method == "exact":
        d = record.discrete
        return float(second_order_skewness(d.energy, d.a_plus, d.a_minus))
    raise ValueError(f"method must be one of {', '.join(SKEWNESS_METHODS)}, got {method!r}")


def sensor_skewness(
    omega: ArrayLike, density: ArrayLike, profile: Profile, sensor: str, *,
    method: str = "leading_order", sigma: float | None = None, **options: object,
) -> float:
    """Skewness of the record ``sensor`` writes of one sea state.

    Parameters
    ----------
    omega, density, profile, sensor
        See :func:`sensor_record`.
    method : {"leading_order", "exact"}
        ``3 E[ζ₁²ζ₂]/σ³`` (default) or the exact finite-N skewness of the
        second-order model (module docstring).
    sigma : float, optional
        Standard deviation of the leading order's ``σ³``, m (e.g. the measured
        one); default that of the record's components.
    **options
        ``surface_current``, ``depth``, ``g``, ``n_components``, ``response`` of
        :func:`sensor_record`.

    Returns
    -------
    float
        ``λ₃`` of the sensor's record (module docstring).
    """
    return record_skewness(sensor_record(omega, density, profile, sensor, **options), method,
                           sigma)


@dataclass(frozen=True, eq=False)
class SensorTask:
    """One prediction for a sensor: the spectrum ``omega`` (rad/s), ``density`` (m²·s) in
    the engine's frame, the surface-frame ``profile``, the ``sensor`` kind, ``u0`` the
    surface current along the waves (m/s), ``depth`` (m or None) and ``n_components``."""

    omega: NDArray
    density: NDArray
    profile: Profile
    sensor: str
    u0: float
    depth: float | None
    n_components: int


def sensor_task(task: SensorTask) -> tuple[float, str]:
    """:func:`sensor_skewness` of one :class:`SensorTask`: ``(λ₃, "")``, or ``(NaN, why)``
    if it cannot be computed."""
    try:
        return sensor_skewness(task.omega, task.density, task.profile, task.sensor,
                               surface_current=task.u0, depth=task.depth,
                               n_components=task.n_components), ""
    except ValueError as exc:
        return np.nan, str(exc)
