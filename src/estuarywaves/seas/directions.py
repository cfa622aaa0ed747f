"""Direction conventions: buoy files (nautical) and the wave engine (mathematical).

Two conventions meet in the toolkit:

* **File (nautical) convention.**  Buoy files give the direction the waves come
  **from**, in degrees clockwise from true north (CF standard name
  ``sea_surface_wave_from_direction``): ``α = 0°`` waves from the north
  (travelling south), ``α = 90°`` waves from the east.  The directional moments
  the readers return, ``a1 = ∫ D cos α dα``, ``b1 = ∫ D sin α dα``,
  ``a2 = ∫ D cos 2α dα``, ``b2 = ∫ D sin 2α dα``, are taken with respect to this
  angle (CDIP's own definition; NDBC's α1, α2, r1, r2 are converted to it).
  ADCP currents are given the other way round: the direction the water goes
  **to**, clockwise from north (a "bearing").
* **Engine (mathematical) convention.**  A component travels **towards** ``θ``,
  radians counter-clockwise from the ``+x`` axis, with ``+x`` east and ``+y``
  north.  ``θ = 0`` travels east; ``θ = π/2`` north.

The two are related by ``θ = π/2 − (α + π) = −α − π/2`` (``α`` in radians), a
reflection followed by a rotation, so the map is its own inverse:
``α = −θ − π/2``.  The moments transform as (``n = 1, 2``, ``c = −π/2``)::

    cos nθ = cos nc cos nα + sin nc sin nα,   sin nθ = sin nc cos nα − cos nc sin nα,

that is ``(a1, b1, a2, b2)_engine = (−b1, −a1, −a2, b2)_file``, and the same
formula maps engine moments back to the file convention.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "nautical_from_to_engine",
    "engine_to_nautical_from",
    "bearing_to_engine",
    "engine_to_bearing",
    "moments_nautical_to_engine",
    "moments_engine_to_nautical",
    "wrap_radians",
    "wrap_degrees",
]

_TWO_PI = 2.0 * np.pi


def wrap_radians(theta: ArrayLike) -> NDArray[np.float64]:
    """Angles in radians wrapped to ``[0, 2π)``."""
    out = np.mod(np.asarray(theta, dtype=float), _TWO_PI)
    return np.where(out >= _TWO_PI, 0.0, out)


def wrap_degrees(angle: ArrayLike) -> NDArray[np.float64]:
    """Angles in degrees wrapped to ``[0, 360)``."""
    out = np.mod(np.asarray(angle, dtype=float), 360.0)
    return np.where(out >= 360.0, 0.0, out)


def nautical_from_to_engine(direction_from: ArrayLike) -> NDArray[np.float64]:
    """Engine direction ``θ`` (rad, towards, counter-clockwise from east) of a "from" bearing.

    Parameters
    ----------
    direction_from : array_like
        Direction the waves come from, degrees clockwise from true north.

    Returns
    -------
    ndarray
        ``θ = −α − π/2`` wrapped to ``[0, 2π)``, radians; NaN stays NaN.
    """
    alpha = np.deg2rad(np.asarray(direction_from, dtype=float))
    return wrap_radians(-alpha - 0.5 * np.pi)


def engine_to_nautical_from(theta: ArrayLike) -> NDArray[np.float64]:
    """Inverse of :func:`nautical_from_to_engine`: degrees clockwise from north, coming from.

    ``α = −θ − π/2`` in degrees, wrapped to ``[0, 360)``.
    """
    theta = np.asarray(theta, dtype=float)
    return wrap_degrees(np.rad2deg(-theta - 0.5 * np.pi))


def bearing_to_engine(direction_to: ArrayLike) -> NDArray[np.float64]:
    """Engine angle (rad, counter-clockwise from east) of a "going to" bearing (degrees from north).

    For ADCP current directions: ``θ = π/2 − β`` wrapped to ``[0, 2π)``.
    """
    beta = np.deg2rad(np.asarray(direction_to, dtype=float))
    return wrap_radians(0.5 * np.pi - beta)


def engine_to_bearing(theta: ArrayLike) -> NDArray[np.float64]:
    """Inverse of :func:`bearing_to_engine`: ``β = π/2 − θ`` in degrees, wrapped to ``[0, 360)``."""
    theta = np.asarray(theta, dtype=float)
    return wrap_degrees(np.rad2deg(0.5 * np.pi - theta))


def _reflect_moments(
    a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike, c: float
) -> tuple[NDArray[np.float64], ...]:
    """Moments of ``θ = c − α`` from those of ``α`` (a reflection and a rotation by ``c``)."""
    a1, b1, a2, b2 = (np.asarray(x, dtype=float) for x in (a1, b1, a2, b2))
    c1, s1, c2, s2 = np.cos(c), np.sin(c), np.cos(2 * c), np.sin(2 * c)
    # exact zeros for the quarter-turn used here (cos(−π/2) is 6e-17 in floating point)
    c1, s1, c2, s2 = (float(np.round(v)) if abs(v - np.round(v)) < 1e-12 else v
                      for v in (c1, s1, c2, s2))
    return (
        c1 * a1 + s1 * b1,
        s1 * a1 - c1 * b1,
        c2 * a2 + s2 * b2,
        s2 * a2 - c2 * b2,
    )


def moments_nautical_to_engine(
    a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Directional moments in the engine convention from those in the file convention.

    Parameters
    ----------
    a1, b1, a2, b2 : array_like
        ``∫ D(α) {cos α, sin α, cos 2α, sin 2α} dα`` with ``α`` the direction the
        waves come from, clockwise from north (what the readers return).

    Returns
    -------
    a1, b1, a2, b2 : ndarray
        ``∫ D(θ) {cos θ, sin θ, cos 2θ, sin 2θ} dθ`` with ``θ`` the engine
        direction (towards, counter-clockwise from east): ``(−b1, −a1, −a2, b2)``.
    """
    return _reflect_moments(a1, b1, a2, b2, -0.5 * np.pi)  # type: ignore[return-value]


def moments_engine_to_nautical(
    a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Inverse of :func:`moments_nautical_to_engine` (the same map: it is an involution)."""
    return _reflect_moments(a1, b1, a2, b2, -0.5 * np.pi)  # type: ignore[return-value]
