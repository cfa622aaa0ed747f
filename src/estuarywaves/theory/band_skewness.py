r"""Leading-order third moments of band-filtered records of a second-order sea.

A record is split by zero-phase filters of real gain (a band indicator, or any
``G(ω) ≥ 0``): a filter ``G`` turns ``ζ₁ = Σ_i a_i cos ψ_i`` into
``Σ_i G(ω_i) a_i cos ψ_i`` and each bound pair of
``ζ₂ = Σ_i Σ_j a_i a_j [A⁺_ij cos(ψ_i + ψ_j) + A⁻_ij cos(ψ_i − ψ_j)]`` into
itself times ``G(ω_i + ω_j)`` (sum) or ``G(|ω_i − ω_j|)`` (difference), as
:func:`estuarywaves.seas.sensors.filter_kernels` does for an instrument.  For
Rayleigh amplitudes and uniform phases (component variances ``v_i``), to
leading order in the steepness,

.. math::

   E[ζ₁^a ζ₁^b ζ₂^c] = Σ_{i,j} v_i v_j (a_i b_j + a_j b_i)
       (A^+_{ij} c^+_{ij} + A^-_{ij} c^-_{ij}),

with ``a_i = G_a(ω_i)``, ``b_i = G_b(ω_i)``, ``c±_ij = G_c(ω_i ± ω_j)`` and
``A⁻_ii = 0``; with every gain 1 it is ``2vᵀ(A⁺ + A⁻)v``, the third moment of
:func:`estuarywaves.theory.narrow_band.leading_order_skewness`.

For the split ``η = η_W + η_L`` of a record into a wave band ``W`` and the
low-frequency band ``L`` below it, the leading-order moments are

* ``E[η_W³] = 3 E[ζ₁^W ζ₁^W ζ₂^W]`` (the skewness of the wave band:
  ``E[η_W³]/σ_W³``);
* ``E[η_W² η_L] = E[ζ₁^W ζ₁^W ζ₂^L] + 2 E[ζ₁^W ζ₁^L ζ₂^W]``: the set-down
  under the groups of the wave band (difference pairs of the band that fall
  below it) and the bound sum waves of linear low-frequency energy;
  ``3 E[η_W² η_L]/σ³`` is the low-frequency contribution to the skewness
  of the whole record (``σ²`` its variance).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["band_gain", "filtered_third_moment", "BandSkewness", "band_skewness"]


def band_gain(omega: ArrayLike, lo_hz: float, hi_hz: float) -> NDArray[np.float64]:
    """Indicator ``1`` for ``lo_hz ≤ |ω|/2π < hi_hz``, else 0 (``omega`` in rad/s)."""
    f = np.abs(np.asarray(omega, dtype=float)) / (2.0 * np.pi)
    return ((f >= lo_hz) & (f < hi_hz)).astype(float)


def filtered_third_moment(
    variance: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike, gain_a: ArrayLike,
    gain_b: ArrayLike, gain_plus: ArrayLike, gain_minus: ArrayLike,
    diagonal_minus: ArrayLike | None = None,
) -> float:
    """Leading-order ``E[ζ₁^a ζ₁^b ζ₂^c]`` (module docstring), m³.

    Parameters
    ----------
    variance : array_like, shape (N,)
        Component variances ``v_i``, m².
    a_plus, a_minus : array_like, shape (N, N)
        Kernels, 1/m (the diagonal of ``a_minus`` is ignored).
    gain_a, gain_b : array_like, shape (N,)
        Gains of the two linear factors at ``ω_i``.
    gain_plus, gain_minus : array_like, shape (N, N)
        Gain of the second-order factor at ``ω_i + ω_j`` and ``|ω_i − ω_j|``.
    diagonal_minus : array_like, shape (N,), optional
        ``A⁻_ii`` to use (the continuum limit of a quadrature,
        :func:`estuarywaves.seas.kernel_quadrature.continuum_diagonal`); default 0,
        the discrete sea's constant level.
    """
    v = np.asarray(variance, dtype=float)
    ap = np.asarray(a_plus, dtype=float)
    am = np.array(a_minus, dtype=float)
    n = v.size
    if ap.shape != (n, n) or am.shape != (n, n):
        raise ValueError(f"filtered_third_moment: variance (N,) and kernels (N, N) expected, "
                         f"got {v.shape}, {ap.shape}, {am.shape}")
    np.fill_diagonal(am, 0.0 if diagonal_minus is None else np.asarray(diagonal_minus,
                                                                        dtype=float))
    a = np.asarray(gain_a, dtype=float)
    b = np.asarray(gain_b, dtype=float)
    lin = np.outer(a, b)
    kern = ap * np.asarray(gain_plus, dtype=float) + am * np.asarray(gain_minus, dtype=float)
    return float(v @ ((lin + lin.T) * kern) @ v)


@dataclass(frozen=True)
class BandSkewness:
    """Leading-order skewness of a record and of its bands (module docstring).

    Attributes
    ----------
    lo_hz, hi_hz : float
        Edges of the wave band, Hz; the low band is ``[0, lo_hz)``.
    sigma : float
        Standard deviation used for the whole record, m.
    sigma_wave : float
        Standard deviation of the wave band's linear components, m.
    skewness : float
        ``3 E[ζ₁²ζ₂]/σ³`` of the whole record.
    wave_band_skewness : float
        ``E[η_W³]/σ_W³``.
    wave_band_contribution : float
        ``E[η_W³]/σ³``.
    low_frequency_contribution : float
        ``3 E[η_W² η_L]/σ³``.
    """

    lo_hz: float
    hi_hz: float
    sigma: float
    sigma_wave: float
    skewness: float
    wave_band_skewness: float
    wave_band_contribution: float
    low_frequency_contribution: float


def band_skewness(
    omega: ArrayLike, variance: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike,
    lo_hz: float, hi_hz: float, *, sigma: float | None = None,
    sigma_wave: float | None = None, diagonal_minus: ArrayLike | None = None,
) -> BandSkewness:
    """The leading-order skewness of a sea's record, whole and split at ``lo_hz``, ``hi_hz``.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Frequencies of the components in the record, rad/s.
    variance, a_plus, a_minus
        Component variances (m²) and kernels (1/m) of the record.
    lo_hz, hi_hz : float
        Wave band ``[lo_hz, hi_hz)``, Hz.
    sigma, sigma_wave : float, optional
        Standard deviations (m) to normalise by (e.g. the measured ones);
        default those of the components (all of them; those in the band).
    diagonal_minus : array_like, shape (N,), optional
        See :func:`filtered_third_moment`.
    """
    w = np.asarray(omega, dtype=float)
    v = np.asarray(variance, dtype=float)
    if not 0.0 <= lo_hz < hi_hz:
        raise ValueError(f"band_skewness: need 0 <= lo_hz < hi_hz, got {lo_hz}, {hi_hz}")
    one = np.ones(w.size)
    ones = np.ones((w.size, w.size))
    wave = band_gain(w, lo_hz, hi_hz)
    low = band_gain(w, 0.0, lo_hz)
    wp = np.abs(w[:, None] + w[None, :])
    wm = np.abs(w[:, None] - w[None, :])
    wave_p, wave_m = band_gain(wp, lo_hz, hi_hz), band_gain(wm, lo_hz, hi_hz)
    low_p, low_m = band_gain(wp, 0.0, lo_hz), band_gain(wm, 0.0, lo_hz)
    s = float(np.sqrt(v.sum())) if sigma is None else float(sigma)
    sw = float(np.sqrt(np.sum(v * wave))) if sigma_wave is None else float(sigma_wave)
    d = diagonal_minus
    full = 3.0 * filtered_third_moment(v, a_plus, a_minus, one, one, ones, ones, d)
    www = 3.0 * filtered_third_moment(v, a_plus, a_minus, wave, wave, wave_p, wave_m, d)
    wwl = (filtered_third_moment(v, a_plus, a_minus, wave, wave, low_p, low_m, d)
           + 2.0 * filtered_third_moment(v, a_plus, a_minus, wave, low, wave_p, wave_m, d))
    return BandSkewness(float(lo_hz), float(hi_hz), s, sw, full / s**3,
                        www / sw**3 if sw > 0 else float("nan"), www / s**3,
                        3.0 * wwl / s**3)
