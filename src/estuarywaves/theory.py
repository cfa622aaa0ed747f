"""Narrow-band and linear theory for elevation, maxima and crest statistics.

Formulas of the paper's §3 and §5 (Zheng, Li & Ellingsen 2023), written in
terms of the nondimensional product ``Aσ = A⁺(ω_m, ω_m)·σ`` where
``A⁺(ω_m, ω_m)`` (1/m) is the second-order superharmonic kernel of the
spectral-mean wave on the given current (``k_m/2 = ω_m²/(2g)`` without
current) and ``σ = sqrt(m₀)`` (m).  ``Hs = 4σ``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

__all__ = [
    "EULER_GAMMA",
    "gaussian_pdf",
    "gram_charlier_pdf",
    "narrowband_skewness",
    "rayleigh_crest_exceedance",
    "rayleigh_crest_pdf",
    "crest_exceedance",
    "crest_pdf",
    "cartwright_longuet_higgins_pdf",
    "expected_largest_crest",
]

EULER_GAMMA = float(np.euler_gamma)


def gaussian_pdf(x: ArrayLike) -> NDArray[np.float64]:
    """Standard normal density of ``x = ζ/σ``: ``φ(x) = exp(−x²/2)/sqrt(2π)``."""
    x = np.asarray(x, dtype=float)
    return np.exp(-0.5 * x**2) / np.sqrt(2.0 * np.pi)


def gram_charlier_pdf(x: ArrayLike, skewness: float) -> NDArray[np.float64]:
    """Gram-Charlier density of ``x = ζ/σ`` with skewness ``λ₃`` (paper eq. 3.4).

    ``p(x) = φ(x) [1 + (λ₃/6) x (x² − 3)]``; it integrates to 1, has zero mean,
    unit variance and third moment ``λ₃`` (it can be slightly negative far in
    the trough tail for ``λ₃ > 0``).
    """
    x = np.asarray(x, dtype=float)
    return gaussian_pdf(x) * (1.0 + skewness / 6.0 * x * (x**2 - 3.0))


def narrowband_skewness(sigma: float, a_plus_mm: float) -> float:
    """Narrow-band skewness ``λ₃ = 6 σ A⁺(ω_m, ω_m)`` (paper eq. 3.2b).

    Parameters
    ----------
    sigma : float
        ``sqrt(m₀)``, m.
    a_plus_mm : float
        ``A⁺(ω_m, ω_m)``, 1/m (``k_m/2`` without current, so ``λ₃ = 3 k_m σ``).
    """
    return 6.0 * float(sigma) * float(a_plus_mm)


def rayleigh_crest_exceedance(x: ArrayLike) -> NDArray[np.float64]:
    """Rayleigh crest exceedance ``P(ζ_c > x·Hs) = exp(−8 x²)`` (paper eq. 3.6), ``x >= 0``."""
    x = np.asarray(x, dtype=float)
    return np.where(x > 0, np.exp(-8.0 * np.maximum(x, 0.0) ** 2), 1.0)


def rayleigh_crest_pdf(x: ArrayLike) -> NDArray[np.float64]:
    """Density of ``x = ζ_c/Hs`` for Rayleigh crests: ``16 x exp(−8x²)``, ``x >= 0``."""
    x = np.asarray(x, dtype=float)
    return np.where(x >= 0, 16.0 * x * np.exp(-8.0 * x**2), 0.0)


def _crest_eta(x: NDArray[np.float64], a_sigma: float) -> NDArray[np.float64]:
    # linear crest η/Hs from ζ_c/Hs for ζ_c = η + A η²: η/Hs = (sqrt(1 + 16 Aσ x) − 1)/(8 Aσ)
    if a_sigma == 0.0:
        return x
    arg = np.maximum(1.0 + 16.0 * a_sigma * x, 0.0)
    return (np.sqrt(arg) - 1.0) / (8.0 * a_sigma)


def crest_exceedance(
    x: ArrayLike, a_sigma: float, setdown_sigma: float = 0.0
) -> NDArray[np.float64]:
    """Second-order narrow-band (Tayfun/Forristall) crest exceedance with shear (paper eq. 3.5).

    ``P(ζ_c > x·Hs) = exp[−(sqrt(1 + 16 Aσ x) − 1)² / (8 (Aσ)²)]``.

    It follows from a Rayleigh linear crest ``η`` (``P(η > h) = exp(−8h²/Hs²)``)
    and the narrow-band crest ``ζ_c = η + A⁺(ω_m, ω_m) η²``; as ``Aσ → 0`` it
    tends to ``exp(−8x²)``.

    On finite depth the group set-down adds ``A⁻₀ (η² − 2σ²)`` under a crest
    of envelope ``η`` (``A⁻₀ < 0`` the near-diagonal limit of ``A⁻``,
    :func:`estuarywaves.second_order.setdown_coefficient`), so that
    ``ζ_c = η + (A⁺ + A⁻₀) η² − 2σ² A⁻₀`` and, with ``B = (A⁺ + A⁻₀)σ``,
    ``P = exp[−(sqrt(1 + 16 B (x + A⁻₀σ/2)) − 1)² / (8 B²)]`` (1 where
    ``x + A⁻₀σ/2 ≤ 0``).  ``setdown_sigma = 0`` gives the form above.

    Parameters
    ----------
    x : array_like
        ``ζ_c/Hs`` (>= 0).
    a_sigma : float
        ``A⁺(ω_m, ω_m) σ`` (nondimensional; ``k_m σ/2`` without current).
    setdown_sigma : float
        ``A⁻₀(ω_m) σ`` (nondimensional; 0 in deep water without current).
    """
    x = np.asarray(x, dtype=float)
    b = float(a_sigma) + float(setdown_sigma)
    shifted = x + 0.5 * float(setdown_sigma)
    eta = _crest_eta(np.maximum(shifted, 0.0), b)
    return np.where((x > 0) & (shifted > 0), np.exp(-8.0 * eta**2), 1.0)


def crest_pdf(x: ArrayLike, a_sigma: float) -> NDArray[np.float64]:
    """Density of ``x = ζ_c/Hs`` for :func:`crest_exceedance`.

    ``p(x) = 16 η η' exp(−8η²)`` with ``η = (sqrt(1 + 16Aσx) − 1)/(8Aσ)`` and
    ``η' = 1/sqrt(1 + 16Aσx)``.
    """
    x = np.asarray(x, dtype=float)
    xp = np.maximum(x, 0.0)
    eta = _crest_eta(xp, float(a_sigma))
    deta = 1.0 / np.sqrt(1.0 + 16.0 * float(a_sigma) * xp)
    return np.where(x >= 0, 16.0 * eta * deta * np.exp(-8.0 * eta**2), 0.0)


def cartwright_longuet_higgins_pdf(xi: ArrayLike, nu: float) -> NDArray[np.float64]:
    """Density of maxima ``ξ = ζ_m/σ`` of a linear Gaussian sea (paper eq. 5.1).

    ``p(ξ) = ν/sqrt(2π) exp(−ξ²/(2ν²))
    + (sqrt(1−ν²)/2) ξ exp(−ξ²/2) [1 + erf(ξ sqrt(1−ν²)/(sqrt(2) ν))]``,
    with ``ν = sqrt(1 − m₂²/(m₀m₄))``; Rayleigh as ``ν → 0``, Gaussian as ``ν → 1``.
    """
    xi = np.asarray(xi, dtype=float)
    nu = float(nu)
    if not 0.0 < nu <= 1.0:
        raise ValueError(f"cartwright_longuet_higgins_pdf: nu must be in (0, 1], got {nu}")
    q = np.sqrt(1.0 - nu**2)
    return nu / np.sqrt(2.0 * np.pi) * np.exp(-(xi**2) / (2.0 * nu**2)) + 0.5 * q * xi * np.exp(
        -0.5 * xi**2
    ) * (1.0 + special.erf(xi * q / (np.sqrt(2.0) * nu)))


def expected_largest_crest(n: ArrayLike, nu: float) -> NDArray[np.float64]:
    """Expected largest crest among ``N`` waves, in units of σ (paper eq. 5.2).

    ``ζ_max/σ = sqrt(2 ln[(1−ν²)^{1/2} N]) + γ_E / sqrt(2 ln[(1−ν²)^{1/2} N])``,
    ``γ_E`` Euler's constant.  ``N`` counts waves as maxima, so
    ``(1−ν²)^{1/2} N`` is the number of zero up-crossing waves.  Asymptotic
    for large ``N``; NaN where ``(1−ν²)^{1/2} N <= 1``.
    """
    n = np.asarray(n, dtype=float)
    arg = np.sqrt(1.0 - float(nu) ** 2) * n
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.sqrt(2.0 * np.log(arg))
        return np.where(arg > 1.0, r + EULER_GAMMA / r, np.nan)
