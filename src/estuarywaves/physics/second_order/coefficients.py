"""Narrow-band coefficients of the second-order kernels: Stokes ``A⁺(ω, ω)`` and set-down.

The narrow-band theory (:mod:`estuarywaves.theory.narrow_band`) needs the
kernels at one frequency only: the sum kernel ``A⁺(ω_m, ω_m)`` (second-order
Stokes, ``k/2`` in deep water without current) and the set-down limit of the
difference kernel ``A⁻(ω_m + δ, ω_m − δ)`` as ``δ → 0``.  Both come from
:func:`estuarywaves.physics.second_order.entries.kernel_entries`, without the
full matrices.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion.interpolated import InterpolatedDispersion
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.second_order.entries import kernel_entries
from estuarywaves.physics.second_order.solver import PAIR_STEPS

__all__ = ["stokes_coefficient", "setdown_coefficient", "narrowband_coefficients",
           "narrowband_coefficient", "SETDOWN_STEP"]


def stokes_coefficient(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = PAIR_STEPS,
    interpolant: InterpolatedDispersion | None = None,
) -> NDArray[np.float64]:
    """Second-order Stokes coefficient ``A⁺(ω, ω)`` for each ω (any order).

    ``ζ = a cos ψ + A⁺ a² cos 2ψ``; without current ``A⁺ = k/2`` in deep water
    and ``(k/4) cosh kh (2 + cosh 2kh)/sinh³ kh`` on depth ``h``.  This solves
    the monochromatic problem for every ω independently (the diagonal of
    :func:`kernels`), so ω need not be sorted or distinct.  ``interpolant``, the
    ``k(ω)`` of a frame mapping (:class:`~estuarywaves.physics.dispersion.InterpolatedDispersion`),
    gives ``k`` where it covers ω instead of a dispersion solve.

    Returns
    -------
    ndarray
        Same shape as ``omega`` (1/m); NaN where the component ``(2k, 2ω)``
        meets a critical layer or the free-wave resonance (omitted by
        :func:`kernels`, with its warning).
    """
    om = np.asarray(omega, dtype=float)
    flat = om.ravel()
    out = np.empty_like(flat)
    for i, w in enumerate(flat):
        one = np.array([w])
        ap, _, bad, _ = kernel_entries(one, profile, g, depth, plus=[(0, 0)], n_steps=n_steps,
                                       wavenumbers=_known(interpolant, one))
        out[i] = np.nan if bad[0] else ap[0]
    return out.reshape(om.shape)


def _known(interpolant: InterpolatedDispersion | None, omega: NDArray) -> NDArray | None:
    """``interpolant(omega)`` where ``interpolant`` covers every ``omega``, else None."""
    if interpolant is None or not interpolant.covers(omega):
        return None
    return np.asarray(interpolant(omega), dtype=float)


SETDOWN_STEP = 1e-3


def setdown_coefficient(
    omega: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = PAIR_STEPS,
) -> float:
    """Near-diagonal limit ``A⁻₀(ω) = lim_{ω_j → ω_i = ω} A⁻_ij`` (the group set-down).

    ``A⁻_ij`` is a smooth, even function of ``δ = (ω_i − ω_j)/2`` on finite
    depth (the bed solution ``sinh K(z + h)`` is analytic in ``K``), so the
    limit is extrapolated from the pairs ``ω(1 ± ε)`` and ``ω(1 ± 2ε)``,
    ``ε = SETDOWN_STEP``: ``A⁻₀ ≈ (4 A⁻(ε) − A⁻(2ε))/3``, error ``O(ε⁴)``.
    In deep water ``A⁻_ij`` vanishes linearly in ``|δ|`` (``−|k_i − k_j|/4``
    without current, and likewise on the exponential profiles of the
    paper), so the extrapolation returns ``O(ε)`` there (a few 1e-4 of
    ``k``); the narrow-band theory takes ``A⁻₀ = 0`` in deep water.  Without
    current on depth ``h`` it is the classical set-down coefficient
    ``−g (2c_g/c − ½)/(2(gh − c_g²))`` (Longuet-Higgins & Stewart 1962).

    Returns
    -------
    float
        ``A⁻₀`` (1/m); the set-down under a group of envelope ``|B|`` is
        ``A⁻₀ (|B|² − ⟨|B|²⟩)``.
    """
    return narrowband_coefficients(omega, profile, g, depth, n_steps=n_steps)[1]


def narrowband_coefficients(
    omega: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = PAIR_STEPS,
    interpolant: InterpolatedDispersion | None = None,
) -> tuple[float, float]:
    """``(A⁺(ω, ω), A⁻₀(ω))`` from one kernel computation.

    The kernels of ``ω·(1 − 2ε, 1 − ε, 1, 1 + ε, 1 + 2ε)`` (``ε =
    SETDOWN_STEP``) give the Stokes coefficient on the diagonal and the
    set-down limit of :func:`setdown_coefficient` from the symmetric pairs;
    only these three entries are solved
    (:func:`estuarywaves.physics.second_order.entries.kernel_entries`).
    Either is NaN when a component it needs meets a critical layer or the
    free-wave resonance (omitted by :func:`kernels`, with its warning).
    ``interpolant``: as for :func:`stokes_coefficient`.
    """
    w = float(omega)
    eps = SETDOWN_STEP
    om = w * np.array([1.0 - 2.0 * eps, 1.0 - eps, 1.0, 1.0 + eps, 1.0 + 2.0 * eps])
    ap, am, bad_p, bad_m = kernel_entries(om, profile, g, depth, plus=[(2, 2)],
                                          minus=[(1, 3), (0, 4)], n_steps=n_steps,
                                          wavenumbers=_known(interpolant, om))
    a_plus = np.nan if bad_p[0] else float(ap[0])
    a_minus = np.nan if bad_m.any() else float((4.0 * am[0] - am[1]) / 3.0)
    return a_plus, a_minus


def narrowband_coefficient(
    omega_m: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = PAIR_STEPS,
    interpolant: InterpolatedDispersion | None = None,
) -> float:
    """``A⁺(ω_m, ω_m)``, the superharmonic coefficient of the spectral mean wave.

    Enters the narrow-band skewness ``λ₃ = 6 σ (A⁺(ω_m, ω_m) + A⁻₀(ω_m))``
    (with :func:`setdown_coefficient`) and the shear-modified
    Tayfun/Forristall crest distribution.  ``interpolant``: as for
    :func:`stokes_coefficient`.
    """
    return float(stokes_coefficient(np.array([float(omega_m)]), profile, g, depth,
                                    n_steps=n_steps, interpolant=interpolant)[0])
