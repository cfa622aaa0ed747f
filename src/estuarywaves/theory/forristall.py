"""Forristall's (2000) crest distribution: a Weibull law fitted to second-order seas.

The crest height ``C`` above the still water level of a sea of significant
height ``Hs``, mean period ``T₁`` and depth ``d`` has::

    P(C > x·Hs) = exp[−(x/α)^β],
    α = 1/sqrt(8) + a_s S₁ + a_u Ur,   β = 2 + b_s S₁ + b_u Ur + b_uu Ur²,

with the steepness ``S₁ = 2π Hs/(g T₁²)`` and the Ursell number
``Ur = Hs/(k₁² d³)`` (:func:`estuarywaves.theory.validity.ursell_number`,
``k₁`` the shear-free wavenumber of ``T₁``); the coefficients of the
long-crested (``"2d"``) and short-crested (``"3d"``) fits are given in
:func:`forristall_weibull`.  ``S₁ = Ur = 0`` is the Rayleigh law ``exp(−8x²)``.
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.theory.no_current import wavenumber_no_current
from estuarywaves.theory.validity import ursell_number

__all__ = [
    "forristall_parameters",
    "forristall_weibull",
    "forristall_crest_exceedance",
    "forristall_rogue_probability",
    "ForristallParameters",
]

_FORRISTALL = {
    # α = α₀ + a_s S₁ + a_u Ur,  β = 2 + b_s S₁ + b_u Ur + b_uu Ur²
    "2d": (0.2892, 0.1060, -2.1597, 0.0, 0.0968),
    "3d": (0.2568, 0.0800, -1.7912, -0.5302, 0.2840),
}


class ForristallParameters(NamedTuple):
    """Sea-state parameters of Forristall's fits."""

    steepness: float
    """``S₁ = 2π Hs/(g T₁²)``."""
    ursell: float
    """``Ur = Hs/(k₁² d³)`` (0 in deep water)."""
    k1: float
    """Wavenumber at the mean period on depth d (no current), rad/m."""


def forristall_parameters(
    hs: float, t1: float, depth: float | None = None, g: float = 9.81
) -> ForristallParameters:
    """Steepness ``S₁`` and Ursell number ``Ur`` of Forristall (2000).

    ``S₁ = 2π Hs/(g T₁²)``, ``Ur = Hs/(k₁² d³)``, with the mean period
    ``T₁ = 2π m₀/m₁`` (moments in angular frequency; ``m₀/m₁`` in Hz moments)
    and ``k₁`` the linear shear-free wavenumber of ``T₁`` on depth ``d``.
    ``depth=None`` (deep water) gives ``Ur = 0``.

    Parameters
    ----------
    hs : float
        Significant wave height ``4 sqrt(m₀)``, m.
    t1 : float
        Mean period ``T₁``, s.
    depth : float or None
        Depth d, m.
    g : float
        Gravity, m/s².
    """
    s1 = 2.0 * np.pi * hs / (g * t1**2)
    k1 = float(wavenumber_no_current(2.0 * np.pi / t1, depth, g))
    return ForristallParameters(float(s1), float(ursell_number(hs, k1, depth)), k1)


def forristall_weibull(
    steepness: ArrayLike, ursell: ArrayLike = 0.0, kind: Literal["2d", "3d"] = "2d"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Weibull scale ``α`` and shape ``β`` of Forristall's (2000) crest distribution.

    Long-crested (``kind="2d"``)::

        α = 0.3536 + 0.2892 S₁ + 0.1060 Ur,   β = 2 − 2.1597 S₁ + 0.0968 Ur²

    short-crested (``kind="3d"``)::

        α = 0.3536 + 0.2568 S₁ + 0.0800 Ur,   β = 2 − 1.7912 S₁ − 0.5302 Ur + 0.284 Ur²

    The published constant 0.3536 is ``1/sqrt(8)`` to four digits; the exact
    ``1/sqrt(8)`` is used, so that ``S₁ = Ur = 0`` gives the Rayleigh crest
    distribution ``exp(−8 c²/Hs²)`` exactly (the difference is 1.3e-5 of α).
    The fits were made by Forristall to crest maxima of second-order
    (Sharma & Dean) simulations of random seas; outside the steepness and
    Ursell ranges of those simulations they are extrapolations.
    """
    try:
        a_s, a_u, b_s, b_u, b_uu = _FORRISTALL[kind]
    except KeyError:
        raise ValueError(f"forristall_weibull: kind must be '2d' or '3d', got {kind!r}") from None
    s1 = np.asarray(steepness, dtype=float)
    ur = np.asarray(ursell, dtype=float)
    alpha = 1.0 / np.sqrt(8.0) + a_s * s1 + a_u * ur
    beta = 2.0 + b_s * s1 + b_u * ur + b_uu * ur**2
    return alpha, beta


def forristall_crest_exceedance(
    x: ArrayLike,
    steepness: float,
    ursell: float = 0.0,
    kind: Literal["2d", "3d"] = "2d",
) -> NDArray[np.float64]:
    """Forristall (2000) crest exceedance ``P(C > x·Hs) = exp[−(x/α)^β]``, ``x >= 0``.

    ``α, β`` from :func:`forristall_weibull`; ``C`` the crest height above the
    still water level, ``Hs = 4 sqrt(m₀)``.
    """
    x = np.asarray(x, dtype=float)
    alpha, beta = forristall_weibull(steepness, ursell, kind)
    return np.where(x > 0, np.exp(-((np.maximum(x, 0.0) / alpha) ** beta)), 1.0)


def forristall_rogue_probability(
    steepness: float,
    ursell: float = 0.0,
    kind: Literal["2d", "3d"] = "2d",
    threshold: float = 1.25,
) -> float:
    """``P(C > 1.25 Hs)`` (or another ``threshold``·Hs) from Forristall's distribution."""
    return float(forristall_crest_exceedance(threshold, steepness, ursell, kind))
