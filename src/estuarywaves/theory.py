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
    "leading_order_skewness",
    "second_order_skewness",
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


def leading_order_skewness(
    variance: ArrayLike,
    a_plus: ArrayLike,
    a_minus: ArrayLike,
    random_amplitudes: bool = True,
) -> float:
    """Exact leading-order skewness of a second-order random sea from its kernels.

    For ``ζ₁ = Σ_i a_i cos ψ_i`` with independent uniform phases and
    ``ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i + ψ_j) + A⁻_ij cos(ψ_i − ψ_j)]``
    (symmetric kernels, ``A⁻_ii = 0``), ``E[ζ₂] = 0``, ``E[ζ₁³] = E[ζ₁ζ₂²] = 0``
    and, to leading order in the steepness,
    ``λ₃ = 3 E[ζ₁²ζ₂] / σ³`` with ``σ² = Σ_i v_i`` and

    ``E[ζ₁²ζ₂] = 2 Σ_{i≠j} v_i v_j (A⁺_ij + A⁻_ij) + c Σ_i v_i² A⁺_ii``,

    where ``v_i = E[a_i²]/2`` is the variance of component ``i``.  The
    off-diagonal pairs ``(i, j)`` and ``(j, i)`` each contribute
    ``E[a_i²a_j²]/4``; a diagonal term contributes ``E[a_i⁴] A⁺_ii/4``, with
    ``E[a_i⁴] = 8v_i²`` for Rayleigh amplitudes (``c = 2``, so that
    ``E[ζ₁²ζ₂] = 2 vᵀ(A⁺ + A⁻)v``) and ``4v_i²`` for fixed amplitudes
    ``a_i = sqrt(2v_i)`` (``c = 1``).  The relative error of the leading
    order is ``O((k σ)²)``.  For a single component this is ``6σA⁺`` (Rayleigh,
    the narrow-band :func:`narrowband_skewness`) or ``3σA⁺ = 3kσ/2`` without
    current (a fixed-amplitude Stokes wave).

    Parameters
    ----------
    variance : array_like, shape (N,)
        Component variances ``v_i`` (m²); ``E_i`` of
        :func:`estuarywaves.simulate.equal_energy_components`.
    a_plus, a_minus : array_like, shape (N, N)
        Second-order kernels (1/m); the diagonal of ``a_minus`` is ignored.
    random_amplitudes : bool
        Rayleigh amplitudes (default) or fixed amplitudes ``sqrt(2v_i)``.

    Returns
    -------
    float
        ``λ₃`` (nondimensional).
    """
    v = np.asarray(variance, dtype=float)
    ap = np.asarray(a_plus, dtype=float)
    am = np.array(a_minus, dtype=float)
    if v.ndim != 1 or ap.shape != (v.size, v.size) or am.shape != ap.shape:
        raise ValueError(
            f"leading_order_skewness: variance must be (N,) and kernels (N, N), got "
            f"{v.shape}, {ap.shape}, {am.shape}"
        )
    np.fill_diagonal(am, 0.0)
    diag = np.diag(ap)
    third = 2.0 * float(v @ (ap + am) @ v) - (0.0 if random_amplitudes else 1.0) * float(
        np.sum(v**2 * diag)
    )
    return 3.0 * third / float(np.sum(v)) ** 1.5


def second_order_skewness(variance: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike) -> float:
    """Exact skewness of ``ζ₁ + ζ₂`` for Rayleigh amplitudes and uniform phases (all orders).

    With Rayleigh amplitudes and uniform phases the components
    ``x_i = a_i cos θ_i``, ``y_i = a_i sin θ_i`` are independent Gaussians of
    variance ``v_i``; at a fixed time ``ζ₁ = Σ x_i`` and ``ζ₂ = xᵀMx + yᵀNy``
    with ``M = A⁺ + A⁻``, ``N = A⁻ − A⁺`` (``A⁻_ii = 0``), a Gaussian quadratic
    form.  Its moments are exact:

    * ``E[ζ] = tr(NV) + tr(MV) = 0``,
    * ``Var ζ = Σ v_i + 2 tr[(MV)²] + 2 tr[(NV)²]``,
    * ``E[ζ³] = 6 vᵀMv + 8 tr[(MV)³] + 8 tr[(NV)³]``,

    with ``V = diag(v)``; ``λ₃ = E[ζ³] / (Var ζ)^{3/2}``.  The first term of
    ``E[ζ³]`` over ``σ³`` is :func:`leading_order_skewness`; the others are the
    higher-order corrections of the second-order model (not of the real sea,
    which has third-order terms too).

    Parameters
    ----------
    variance : array_like, shape (N,)
        Component variances ``v_i = E[a_i²]/2`` (m²).
    a_plus, a_minus : array_like, shape (N, N)
        Second-order kernels (1/m); the diagonal of ``a_minus`` is ignored.

    Returns
    -------
    float
        ``λ₃`` (nondimensional).
    """
    v = np.asarray(variance, dtype=float)
    ap = np.asarray(a_plus, dtype=float)
    am = np.array(a_minus, dtype=float)
    if v.ndim != 1 or ap.shape != (v.size, v.size) or am.shape != ap.shape:
        raise ValueError(
            f"second_order_skewness: variance must be (N,) and kernels (N, N), got "
            f"{v.shape}, {ap.shape}, {am.shape}"
        )
    np.fill_diagonal(am, 0.0)
    mv = (ap + am) * v[None, :]
    nv = (am - ap) * v[None, :]
    mv2, nv2 = mv @ mv, nv @ nv
    var = float(np.sum(v)) + 2.0 * float(np.trace(mv2) + np.trace(nv2))
    third = 6.0 * float(v @ (ap + am) @ v) + 8.0 * float(
        np.sum(mv2 * mv.T) + np.sum(nv2 * nv.T)
    )
    return third / var**1.5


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


def crest_exceedance(x: ArrayLike, a_sigma: float) -> NDArray[np.float64]:
    """Second-order narrow-band (Tayfun/Forristall) crest exceedance with shear (paper eq. 3.5).

    ``P(ζ_c > x·Hs) = exp[−(sqrt(1 + 16 Aσ x) − 1)² / (8 (Aσ)²)]``.

    It follows from a Rayleigh linear crest ``η`` (``P(η > h) = exp(−8h²/Hs²)``)
    and the narrow-band crest ``ζ_c = η + A⁺(ω_m, ω_m) η²``; as ``Aσ → 0`` it
    tends to ``exp(−8x²)``.

    Parameters
    ----------
    x : array_like
        ``ζ_c/Hs`` (>= 0).
    a_sigma : float
        ``A⁺(ω_m, ω_m) σ`` (nondimensional; ``k_m σ/2`` without current).
    """
    x = np.asarray(x, dtype=float)
    eta = _crest_eta(np.maximum(x, 0.0), float(a_sigma))
    return np.where(x > 0, np.exp(-8.0 * eta**2), 1.0)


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
