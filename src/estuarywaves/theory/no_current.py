"""Shear-free second-order coefficients on finite depth: Stokes and group set-down.

Without current the two narrow-band coefficients of
:mod:`estuarywaves.theory.narrow_band` have closed forms in the wavenumber
``k`` of ``ω² = g k T``, ``T = tanh kd``
(:func:`estuarywaves.physics.still_water.no_current_wavenumber`):

* the second-order Stokes coefficient
  ``A⁺(ω, ω) = (k/4) cosh kd (2 + cosh 2kd)/sinh³ kd = (k/4)(3 − T²)/T³``,
  ``k/2`` in deep water, ``3/(4k²d³)`` as ``kd → 0``;
* the group set-down ``A⁻₀(ω) = −g (4 c_g/c − 1) / [4 (g d − c_g²)]`` with
  ``c = ω/k`` and ``c_g = (c/2)(1 + 2kd/sinh 2kd)``, 0 in deep water
  (Longuet-Higgins & Stewart 1962).

On a current the same coefficients come from the kernels
(:mod:`estuarywaves.physics.second_order.coefficients`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import check_depth

__all__ = ["stokes_coefficient_no_current", "setdown_coefficient_no_current"]


def wavenumber_no_current(
    omega: ArrayLike, depth: float | None, g: float
) -> NDArray[np.float64]:
    """``k`` (1/m) of ``ω² = g k tanh(k d)``; an infinite ``depth`` is deep water.

    :func:`estuarywaves.physics.still_water.no_current_wavenumber`.
    """
    if depth is not None and np.isinf(depth):
        depth = None
    return no_current_wavenumber(omega, g, check_depth(depth))


def stokes_coefficient_no_current(
    omega: ArrayLike, depth: float | None = None, g: float = 9.81
) -> NDArray[np.float64]:
    """Shear-free second-order Stokes coefficient ``A⁺(ω, ω)`` on depth ``d`` (1/m).

    ``A⁺ = (k/4) cosh kd (2 + cosh 2kd)/sinh³ kd = (k/4)(3 − T²)/T³``,
    ``T = tanh kd``, ``ω² = g k T``; ``k/2`` in deep water (``depth=None``),
    ``3/(4 k² d³)`` as ``kd → 0``.

    Parameters
    ----------
    omega : array_like
        rad/s.
    depth : float or None
        Water depth d, m; None for deep water.
    g : float
        Gravity, m/s².
    """
    k = wavenumber_no_current(omega, depth, g)
    if depth is None:
        return k / 2.0
    t = np.tanh(k * float(depth))
    return 0.25 * k * (3.0 - t**2) / t**3


def setdown_coefficient_no_current(
    omega: ArrayLike, depth: float | None = None, g: float = 9.81
) -> NDArray[np.float64]:
    """Shear-free group set-down coefficient ``A⁻₀(ω) = lim_{ω' → ω} A⁻(ω, ω')`` (1/m).

    ``A⁻₀ = −g (4 c_g/c − 1) / [4 (g d − c_g²)]`` with ``c = ω/k`` and
    ``c_g = (c/2)(1 + 2kd/sinh 2kd)``: the near-diagonal limit of the
    Sharma & Dean (1981) difference kernel in this package's convention, equal
    to the Longuet-Higgins & Stewart (1962) set-down
    ``ζ̄ = −S_xx/(ρ(gd − c_g²))``, ``S_xx = ½ρga²(2c_g/c − ½)``, per unit
    squared local amplitude.  0 in deep water (``depth=None``); ``≈ −1/(4d)``
    for ``kd ≫ 1`` at finite d; ``→ −3/(4k²d³)`` as ``kd → 0``.
    """
    om = np.asarray(omega, dtype=float)
    if depth is None:
        return np.zeros_like(om)
    d = float(depth)
    k = wavenumber_no_current(om, d, g)
    c = om / k
    e = np.exp(-4.0 * k * d)
    two_kd_over_sinh = np.where(k * d < 300.0, 4.0 * k * d * np.exp(-2.0 * k * d) / (1.0 - e), 0.0)
    cg = 0.5 * c * (1.0 + two_kd_over_sinh)
    return -g * (4.0 * cg / c - 1.0) / (4.0 * (g * d - cg**2))
