"""Narrow-band and linear theory for elevation, maxima and crest statistics.

Formulas of the paper's §3 and §5 (Zheng, Li & Ellingsen 2023), written in
terms of the nondimensional product ``Aσ = A⁺(ω_m, ω_m)·σ`` where
``A⁺(ω_m, ω_m)`` (1/m) is the second-order superharmonic kernel of the
spectral-mean wave on the given current (``k_m/2 = ω_m²/(2g)`` without
current) and ``σ = sqrt(m₀)`` (m).  ``Hs = 4σ``.  On finite depth the
narrow-band skewness also carries the group set-down ``A⁻₀`` (the
near-diagonal limit of the difference kernel).

* Densities of ``x = ζ/σ``: Gaussian ``φ(x) = exp(−x²/2)/sqrt(2π)`` and
  Gram-Charlier ``p(x) = φ(x) [1 + (λ₃/6) x (x² − 3)]`` (paper eq. 3.4).
* Skewness ``λ₃``: narrow band ``6σ(A⁺ + A⁻₀)`` (eq. 3.2b with the set-down),
  directionally spread ``6σ wᵀ(A⁺ + A⁻)w``; from the kernels of a sea of
  ``N`` components, to leading order ``3 E[ζ₁²ζ₂]/σ³`` and exactly for the
  second-order model (a Gaussian quadratic form).
* Crest exceedance of ``x = ζ_c/Hs``: Rayleigh ``exp(−8x²)`` (eq. 3.6) and
  Tayfun's second-order ``exp[−(sqrt(1 + 16Aσx) − 1)²/(8(Aσ)²)]`` (eq. 3.5),
  with their densities.
* Maxima ``ξ = ζ_m/σ`` of a linear sea (Cartwright & Longuet-Higgins, eq. 5.1)
  and the expected largest crest among ``N`` waves,
  ``sqrt(2 ln[(1−ν²)^{1/2} N]) + γ_E/sqrt(2 ln[(1−ν²)^{1/2} N])`` (eq. 5.2).

The shear-free ``A⁺`` and ``A⁻₀`` are in :mod:`estuarywaves.theory.no_current`,
Forristall's (2000) crest distribution in :mod:`estuarywaves.theory.forristall`,
the diagnostics of second-order validity and long-wave resonance in
:mod:`estuarywaves.theory.validity`.  Derivations: ``docs/finite_depth_theory.md``.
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
    "narrowband_skewness_spread",
    "spread_kernel_deep_water",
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


def narrowband_skewness(sigma: float, a_plus_mm: float, a_minus_mm: float = 0.0) -> float:
    """Narrow-band skewness ``λ₃ = 6 σ (A⁺(ω_m, ω_m) + A⁻₀(ω_m))`` (paper eq. 3.2b + set-down).

    With the complex envelope ``B`` of a narrow-band Gaussian sea,
    ``η = Re(B e^{iψ})``, the second-order elevation is
    ``ζ₂ ≈ A⁺ Re(B² e^{2iψ}) + A⁻₀ (|B|² − ⟨|B|²⟩)``: the near-diagonal entries
    of the difference double sum add up to ``A⁻₀ (|B|² − Σ a_i²)``.  To first
    order ``λ₃ σ³ = 3⟨η² ζ₂⟩``; with ``⟨|B|²⟩ = 2σ²``, ``⟨|B|⁴⟩ = 8σ⁴``,
    ``⟨η² Re(B²e^{2iψ})⟩ = ⟨|B|⁴⟩/4 = 2σ⁴`` and
    ``⟨η² (|B|² − 2σ²)⟩ = ½(⟨|B|⁴⟩ − 2σ²⟨|B|²⟩) = 2σ⁴``, so
    ``λ₃ = 6σ (A⁺ + A⁻₀)``.

    In deep water ``A⁻₀ = 0`` (the paper's form).  On finite depth ``A⁻₀ < 0``
    (:func:`setdown_coefficient_no_current`) and it reduces the skewness; in
    the shallow limit ``A⁻₀ → −A⁺`` and the leading-order skewness vanishes.

    Parameters
    ----------
    sigma : float
        ``sqrt(m₀)``, m.
    a_plus_mm : float
        ``A⁺(ω_m, ω_m)``, 1/m (``k_m/2`` without current, so ``λ₃ = 3 k_m σ``).
    a_minus_mm : float
        ``A⁻₀(ω_m) = lim_{ω → ω_m} A⁻(ω_m, ω)``, 1/m, the set-down coefficient
        (not the diagonal ``A⁻(ω_m, ω_m)``, which is 0 by convention).
        Default 0 (deep water).
    """
    return 6.0 * float(sigma) * (float(a_plus_mm) + float(a_minus_mm))


def narrowband_skewness_spread(sigma: float, weights: ArrayLike, kernel_sum: ArrayLike) -> float:
    """Narrow-band skewness of a directionally spread sea, ``λ₃ = 6σ wᵀ (A⁺ + A⁻) w``.

    The short-crested form of :func:`narrowband_skewness`: all energy at the
    mean frequency ``ω_m``, spread over directions ``θ_i`` with weights
    ``w_i = D(θ_i) Δθ`` (``Σ w_i = 1``), so that
    ``λ₃ = 6σ ∫∫ D(θ₁) D(θ₂) [A⁺ + A⁻](ω_m θ₁, ω_m θ₂) dθ₁ dθ₂``; the same
    envelope argument applied to each pair of directions.  On the diagonal
    ``kernel_sum`` holds the collinear ``A⁺(ω_m, ω_m) + A⁻₀(ω_m)`` (Stokes
    coefficient plus set-down), so one direction with weight 1 is
    :func:`narrowband_skewness`.

    Parameters
    ----------
    sigma : float
        ``sqrt(m₀)``, m.
    weights : array_like, shape (n,)
        Direction weights (≥ 0, normalised here to sum 1).
    kernel_sum : array_like, shape (n, n)
        ``A⁺ + A⁻`` between the directions at ``ω_m``, 1/m (e.g.
        :func:`spread_kernel_deep_water` or the directional kernels).
    """
    w = np.asarray(weights, dtype=float)
    a = np.asarray(kernel_sum, dtype=float)
    if w.ndim != 1 or a.shape != (w.size, w.size):
        raise ValueError(f"weights (n,) and kernel_sum (n, n) expected, got {w.shape}, {a.shape}")
    if np.any(w < 0) or not w.sum() > 0:
        raise ValueError("weights must be >= 0 with a positive sum")
    w = w / w.sum()
    return 6.0 * float(sigma) * float(w @ a @ w)


def spread_kernel_deep_water(delta: ArrayLike, k: float) -> NDArray[np.float64]:
    """``A⁺ + A⁻`` of two deep-water waves of equal wavenumber ``k`` without current.

    For directions differing by ``Δ`` the directional kernels (Longuet-Higgins
    1963; Sharma & Dean 1981 as ``h → ∞``) at equal frequencies give

    ``A⁺ + A⁻ = (k/4) [2 + 2(1 − cos Δ) − 4(1 − cos Δ)/(2 − cos(Δ/2))]``,

    which is ``k/2`` (Stokes) at ``Δ = 0``, ``0.320 k`` at ``Δ = 1`` and
    ``0.238 k`` at ``Δ = 2``: spreading lowers the bound-wave coupling.
    1/m, shape of ``delta``.
    """
    d = np.asarray(delta, dtype=float)
    one_minus = 1.0 - np.cos(d)
    return 0.25 * float(k) * (2.0 + 2.0 * one_minus - 4.0 * one_minus / (2.0 - np.cos(0.5 * d)))


def _kernel_inputs(variance, a_plus, a_minus, name: str):
    """Variances (N,) and kernels (N, N) as float arrays; ``a_minus`` a copy with zero diagonal."""
    v = np.asarray(variance, dtype=float)
    ap = np.asarray(a_plus, dtype=float)
    am = np.array(a_minus, dtype=float)
    if v.ndim != 1 or ap.shape != (v.size, v.size) or am.shape != ap.shape:
        raise ValueError(
            f"{name}: variance must be (N,) and kernels (N, N), got "
            f"{v.shape}, {ap.shape}, {am.shape}"
        )
    np.fill_diagonal(am, 0.0)
    return v, ap, am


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
        :func:`estuarywaves.seas.random_sea.equal_energy_components`.
    a_plus, a_minus : array_like, shape (N, N)
        Second-order kernels (1/m); the diagonal of ``a_minus`` is ignored.
    random_amplitudes : bool
        Rayleigh amplitudes (default) or fixed amplitudes ``sqrt(2v_i)``.

    Returns
    -------
    float
        ``λ₃`` (nondimensional).
    """
    v, ap, am = _kernel_inputs(variance, a_plus, a_minus, "leading_order_skewness")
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
    v, ap, am = _kernel_inputs(variance, a_plus, a_minus, "second_order_skewness")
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
    :func:`estuarywaves.physics.second_order.setdown_coefficient`), so that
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
