"""Narrow-band and linear theory for elevation, maxima and crest statistics.

Formulas of the paper's §3 and §5 (Zheng, Li & Ellingsen 2023), written in
terms of the nondimensional product ``Aσ = A⁺(ω_m, ω_m)·σ`` where
``A⁺(ω_m, ω_m)`` (1/m) is the second-order superharmonic kernel of the
spectral-mean wave on the given current (``k_m/2 = ω_m²/(2g)`` without
current) and ``σ = sqrt(m₀)`` (m).  ``Hs = 4σ``.

On finite depth the narrow-band skewness also carries the group set-down
``A⁻₀`` (the near-diagonal limit of the difference kernel); the shear-free
coefficients, Forristall's (2000) crest distribution, and the diagnostics of
second-order validity and long-wave resonance are here too.  Derivations:
``docs/finite_depth_theory.md``.
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from estuarywaves.physics.second_order.solver import RESONANCE_TOL
from estuarywaves.physics.still_water import no_current_wavenumber, steepness
from estuarywaves.physics.water_column import check_depth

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
    "second_order_skewness",
    "stokes_coefficient_no_current",
    "setdown_coefficient_no_current",
    "forristall_parameters",
    "forristall_weibull",
    "forristall_crest_exceedance",
    "forristall_rogue_probability",
    "ursell_number",
    "stokes_ratio",
    "SecondOrderValidity",
    "second_order_validity",
    "ForristallParameters",
    "LongWaveResonance",
    "long_wave_resonance",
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


# ---------------------------------------------------------------- finite depth, no current


def _wavenumber_no_current(
    omega: ArrayLike, depth: float | None, g: float
) -> NDArray[np.float64]:
    """``k`` of ``ω² = g k tanh(k d)``.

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
    k = _wavenumber_no_current(omega, depth, g)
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
    k = _wavenumber_no_current(om, d, g)
    c = om / k
    e = np.exp(-4.0 * k * d)
    two_kd_over_sinh = np.where(k * d < 300.0, 4.0 * k * d * np.exp(-2.0 * k * d) / (1.0 - e), 0.0)
    cg = 0.5 * c * (1.0 + two_kd_over_sinh)
    return -g * (4.0 * cg / c - 1.0) / (4.0 * (g * d - cg**2))


# ---------------------------------------------------------------- Forristall (2000)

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
    k1 = float(_wavenumber_no_current(2.0 * np.pi / t1, depth, g))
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


# ---------------------------------------------------------------- validity diagnostics

STOKES_RATIO_WEAK = 0.1
"""Stokes ratio up to which the sea state is treated as weakly nonlinear (a choice)."""
STOKES_RATIO_SECONDARY_CREST = 0.25
"""Stokes ratio at which a regular second-order wave develops a secondary trough crest."""
URSELL_HL2_LIMIT = 8.0 * np.pi**2 / 3.0
"""``H L²/d³`` at which the shallow-water Stokes ratio reaches 1/4 (≈ 26.3)."""
LONG_WAVE_RESONANCE_THRESHOLD = float(np.sqrt((1.0 - RESONANCE_TOL) / (1.0 + RESONANCE_TOL)))
"""Phase speed of a difference component over the free-wave speed, flagged as near resonance.

``sqrt((1 − tol)/(1 + tol)) ≈ 0.951`` with the kernels' ``RESONANCE_TOL = 0.05``: without
current the two criteria flag the same pairs."""


def ursell_number(hs: ArrayLike, k: ArrayLike, depth: float | None) -> NDArray[np.float64]:
    """Ursell number ``Ur = Hs/(k² d³)`` (Forristall 2000's definition), nondimensional.

    ``hs`` in m, ``k`` in rad/m (e.g. ``k₁`` at the mean period, or ``k_p``),
    ``depth`` in m; ``depth=None`` (deep water) gives 0.  The other common
    definition ``U_R = H L²/d³`` with ``L = 2π/k`` is ``4π² Ur`` (for ``H = Hs``).
    """
    hs = np.asarray(hs, dtype=float)
    k = np.asarray(k, dtype=float)
    if depth is None:
        return np.zeros(np.broadcast(hs, k).shape)
    return hs / (k**2 * float(depth) ** 3)


def stokes_ratio(a_plus_mm: ArrayLike, hs: ArrayLike) -> NDArray[np.float64]:
    """Second- to first-harmonic amplitude ratio ``A⁺(ω, ω)·a`` with ``a = Hs/2``.

    A regular second-order wave of first-harmonic amplitude ``a`` is
    ``ζ = a cos ψ + A⁺ a² cos 2ψ``, so the ratio is ``A⁺ a``; the amplitude used
    is that of the regular wave of height ``Hs``, ``a = Hs/2 = 2σ``.  With
    ``A⁺ = k/2`` (deep water, no current) it is ``k Hs/4 = ε/2``, with the
    paper's ``ε = k Hs/2``.  ``a_plus_mm`` in 1/m, ``hs`` in m.
    """
    return np.asarray(a_plus_mm, dtype=float) * 0.5 * np.asarray(hs, dtype=float)


class SecondOrderValidity(NamedTuple):
    """Second-order validity numbers and flags of one sea state (:func:`second_order_validity`)."""

    steepness: float
    """``ε = k Hs/2``."""
    stokes_ratio: float
    """``A⁺ Hs/2``."""
    ursell: float
    """``Hs/(k² d³)``; 0 in deep water."""
    ursell_hl2: float
    """``Hs L²/d³ = 4π² Ur``."""
    kd: float
    """Relative depth ``k d`` (inf in deep water)."""
    weakly_nonlinear: bool
    """``stokes_ratio <= stokes_ratio_max``."""
    no_secondary_crest: bool
    """``stokes_ratio < 1/4``."""
    stokes_regime: bool
    """``ursell_hl2 < 8π²/3``."""
    valid: bool
    """All three flags."""
    reasons: tuple[str, ...]
    """One message per failed criterion."""


def second_order_validity(
    hs: float,
    k: float,
    a_plus_mm: float,
    depth: float | None = None,
    stokes_ratio_max: float = STOKES_RATIO_WEAK,
) -> SecondOrderValidity:
    """Diagnostics of second-order validity for a sea state.

    Criteria:

    * **Stokes ratio** ``r = A⁺(ω, ω) Hs/2`` (:func:`stokes_ratio`; ``A⁺`` on the
      actual depth and current).  ``r ≤ 0.1`` (default ``stokes_ratio_max``)
      is treated as weakly nonlinear: a choice, not a derived bound; it
      keeps the third-order corrections, relatively ``O(r²)``, at the
      percent level, and corresponds in deep water without current to
      ``ε = k Hs/2 ≤ 0.2`` (the paper's model sea has ``ε = 0.14``, ``r = 0.07``).
    * **Secondary crest**: ``a cos ψ + r a cos 2ψ`` has a second maximum in
      the trough when ``r ≥ 1/4`` (``dζ/dψ = −sin ψ (a + 4 r a cos ψ)``); there
      the second-order wave profile is qualitatively wrong.  Derived.
    * **Ursell**: with the shallow-water Stokes coefficient ``3/(4k²d³)`` the
      condition ``r < 1/4`` reads ``Hs L²/d³ < 8π²/3 ≈ 26.3``, the frequently
      quoted bound ``U_R ≈ 26`` for second-order Stokes theory.  It is the
      shallow-water form of the previous criterion and is always met in deep
      water.  (Le Méhauté's (1976) diagram draws the same regions in
      ``H/(gT²)`` and ``d/(gT²)``.)

    Parameters
    ----------
    hs : float
        Significant wave height, m.
    k : float
        Wavenumber of the characteristic wave (peak or spectral mean), rad/m.
    a_plus_mm : float
        Its second-order Stokes coefficient ``A⁺(ω, ω)``, 1/m.
    depth : float or None
        Depth d, m (None: deep water).
    stokes_ratio_max : float
        Weak-nonlinearity bound on the Stokes ratio.
    """
    eps = steepness(k, hs)
    r = float(stokes_ratio(a_plus_mm, hs))
    ur = float(ursell_number(hs, k, depth))
    ur_hl2 = 4.0 * np.pi**2 * ur
    kd = np.inf if depth is None else float(k) * float(depth)
    weak = r <= stokes_ratio_max
    no_sec = r < STOKES_RATIO_SECONDARY_CREST
    stokes = ur_hl2 < URSELL_HL2_LIMIT
    reasons = []
    if not weak:
        reasons.append(f"Stokes ratio {r:.3f} exceeds {stokes_ratio_max:g} (weak nonlinearity)")
    if not no_sec:
        reasons.append(f"Stokes ratio {r:.3f} >= 1/4: a regular wave would have a secondary crest")
    if not stokes:
        reasons.append(
            f"Ursell number Hs L²/d³ = {ur_hl2:.1f} >= {URSELL_HL2_LIMIT:.1f}: shallow-water "
            "(cnoidal) regime"
        )
    return SecondOrderValidity(
        eps, r, ur, ur_hl2, kd, weak, no_sec, stokes, weak and no_sec and stokes, tuple(reasons)
    )


class LongWaveResonance(NamedTuple):
    """Closeness of difference components to free long-wave resonance."""

    ratio: NDArray[np.float64]
    """``(W/K)/sqrt(g d)``."""
    ratio_free: NDArray[np.float64]
    """``W/sqrt(g K tanh Kd)``: phase speed over the free-wave speed at the same ``K``."""
    near_resonance: NDArray[np.bool_]
    """``ratio_free >= threshold``."""
    threshold: float


def long_wave_resonance(
    big_k: ArrayLike,
    big_w: ArrayLike,
    depth: float | None,
    g: float = 9.81,
    threshold: float = LONG_WAVE_RESONANCE_THRESHOLD,
) -> LongWaveResonance:
    """How close a difference component ``(K, W)`` is to a free long wave on depth ``d``.

    The shear-free bound difference wave has the denominator
    ``g K tanh(Kd) − W² = K² (c_K² − (W/K)²)``, ``c_K² = g tanh(Kd)/K``; it
    vanishes when the component's phase speed ``W/K`` equals the free-wave
    speed ``c_K`` (which tends to ``sqrt(g d)`` as ``Kd → 0``), and the
    response is amplified by ``1/(1 − ratio_free²)`` over the quasi-static
    value.  For a narrow-band group ``W/K → c_g`` and the set-down carries
    ``1/(g d − c_g²)``.  The default threshold ≈ 0.951 (amplification ≥ 10.5)
    is a choice, the one the kernels use to omit such pairs
    (:data:`estuarywaves.physics.second_order.RESONANCE_TOL`: the relative free-wave
    residual ``(1 − r²)/(1 + r²)`` below 0.05): beyond it the second-order
    bound wave grows fast and is sensitive to depth, dissipation and the
    neglected free long waves.  On a sheared
    current the long-wave speed changes (on ``U = S z``:
    ``c² + S d c = g d``); this diagnostic is shear-free.

    Parameters
    ----------
    big_k : array_like
        ``K = |k_a − k_b|``, rad/m (> 0).
    big_w : array_like
        ``W = |ω_a − ω_b|``, rad/s.
    depth : float or None
        Depth, m; None: deep water (``ratio = 0``, ``c_K = sqrt(g/K)``).
    g : float
        Gravity, m/s².
    threshold : float
        Flag level for ``ratio_free``.
    """
    kk = np.abs(np.asarray(big_k, dtype=float))
    ww = np.abs(np.asarray(big_w, dtype=float))
    if depth is None:
        ratio = np.zeros(np.broadcast(kk, ww).shape)
        ratio_free = ww / np.sqrt(g * kk)
    else:
        d = float(depth)
        ratio = ww / (kk * np.sqrt(g * d))
        ratio_free = ww / np.sqrt(g * kk * np.tanh(kk * d))
    return LongWaveResonance(ratio, ratio_free, ratio_free >= threshold, float(threshold))
