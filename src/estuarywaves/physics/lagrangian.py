r"""Second-order elevation recorded by a surface-following hull (Lagrangian kernels).

A hull that follows the surface and is held at a mean horizontal position
``x = 0`` (moored, or drifting with the surface current in the engine's
frame) moves horizontally by ``ξ(t)`` and records the elevation where it is:

.. math::  ζ_L(t) = ζ(ξ(t), t) = ζ_E(0, t) + ξ ∂_x ζ₁ + O(ε³).

The excursion is first order: ``dξ/dt`` is the horizontal velocity of the
surface particle, ``u₁(0, t) + U'(0) ζ₁(t)`` (the perturbation velocity at the
still surface plus the mean current at the displaced surface; ``U(0) = 0`` in
the surface frame).  For components ``ζ₁ = Σ a_i cos ψ_i``,
``ψ_i = k_i x − ω_i t + θ_i``, with the linear modes of
:func:`estuarywaves.physics.dispersion.linear_modes` (``û_i(0) = ω_i φ_i'(0)/k_i``
for a unit elevation),

.. math::  ξ = Re Σ_i a_i \frac{û_i(0) + U'(0)}{−i ω_{h,i}} e^{iψ_i}
             = −Σ_i a_i c_i \sin ψ_i,\qquad c_i = \frac{û_i(0) + U'(0)}{ω_{h,i}},

where ``ω_h`` is the frequency at which the hull oscillates: the intrinsic
``ω`` for a hull drifting with the surface, the absolute ``ω + k·U(0)`` for a
hull moored in a current (``omega_hull``; with no current the two
coincide).  With ``∂_x ζ₁ = −Σ_j a_j k_j \sin ψ_j`` and
``\sin ψ_i \sin ψ_j = [\cos(ψ_i − ψ_j) − \cos(ψ_i + ψ_j)]/2``, the
symmetrised change of the kernels is

.. math::  A⁺_{L,ij} = A⁺_{ij} − B_{ij},\quad A⁻_{L,ij} = A⁻_{ij} + B_{ij},
           \quad B_{ij} = (c_i k_j + c_j k_i)/4

(the diagonal of ``A⁻_L``, a constant level, set to 0 as in the engine's
convention).  Deep water without current: ``c_i = 1``, so
``A⁺_L = (k_i + k_j)/4 − (k_i + k_j)/4 = 0`` — a surface particle's vertical
motion has no second-order sum-frequency part (Longuet-Higgins 1986) — and
``A⁻_L = −|k_i − k_j|/4 + (k_i + k_j)/4 = min(k_i, k_j)/2``.  On finite depth
``c_i = coth(k_i h)`` (``φ = sinh k(z+h)/sinh kh``).

Because ``B`` enters ``A⁺`` and ``A⁻`` with opposite signs, ``A⁺_L + A⁻_L =
A⁺ + A⁻`` off the diagonal, and the leading-order skewness
``λ₃ = 6 vᵀ(A⁺ + A⁻)v / σ³`` is unchanged (see docs/validation.md; it is
``E[ζ₁² ξ∂_xζ₁] − E[ζ₁²]E[ξ∂_xζ₁] = 2E[ζ₁ξ]E[ζ₁∂_xζ₁] = 0`` for a Gaussian
``ζ₁``, since ``ξ`` and ``∂_xζ₁`` are in quadrature with ``ζ₁``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion import linear_modes, wavenumber

__all__ = ["excursion_coefficients", "lagrangian_correction", "lagrangian_kernels"]


def excursion_coefficients(
    omega: ArrayLike, profile: object, g: float = 9.81, depth: float | None = None,
    *, k: ArrayLike | None = None, omega_hull: ArrayLike | None = None, n_z: int = 801,
) -> NDArray[np.float64]:
    """``c_i = (û_i(0) + U'(0)) / ω_{h,i}``: hull excursion amplitude per unit elevation, times k⁰.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Intrinsic angular frequencies (surface frame), rad/s.
    profile : Profile
        Current along the waves, surface frame (``U(0) = 0``).
    g, depth : float, float or None
        Gravity; depth (None: deep water).
    k : array_like, shape (N,), optional
        Wavenumbers (default :func:`~estuarywaves.physics.dispersion.wavenumber`).
    omega_hull : array_like, shape (N,), optional
        Frequencies of the hull's oscillation (default ``omega``; the absolute
        frequencies for a hull moored in a current).
    n_z : int
        Levels of the grid the linear modes are integrated on (down to
        ``min(h, 12/k_i)``).

    Returns
    -------
    ndarray, shape (N,)
        ``c_i`` (nondimensional): ``ξ = −Σ a_i c_i sin ψ_i``; 1 in deep water
        without current, ``coth(k_i h)`` on depth ``h``.
    """
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    kk = (np.asarray(wavenumber(om, profile, g=g, depth=depth), dtype=float) if k is None
          else np.atleast_1d(np.asarray(k, dtype=float)))
    bottom = 12.0 / kk if depth is None else np.minimum(float(depth), 12.0 / kk)
    s = np.linspace(-1.0, 0.0, int(n_z))[:, None]
    z = s * bottom[None, :]
    z[-1] = 0.0
    modes = linear_modes(om, kk, profile, z, depth=depth)
    u0 = modes.u_hat[-1]
    du0 = float(np.asarray(profile.dU(np.array([0.0]))).ravel()[0])  # type: ignore[attr-defined]
    wh = om if omega_hull is None else np.atleast_1d(np.asarray(omega_hull, dtype=float))
    if wh.shape != om.shape or np.any(wh <= 0):
        raise ValueError("excursion_coefficients: omega_hull must be > 0 and match omega")
    return (u0 + du0) / wh


def lagrangian_correction(c: ArrayLike, k: ArrayLike) -> NDArray[np.float64]:
    """``B_ij = (c_i k_j + c_j k_i)/4`` (1/m), (N, N): ``A⁺_L = A⁺ − B``, ``A⁻_L = A⁻ + B``."""
    cc = np.asarray(c, dtype=float)
    kk = np.asarray(k, dtype=float)
    return 0.25 * (np.outer(cc, kk) + np.outer(kk, cc))


def lagrangian_kernels(
    omega: ArrayLike, a_plus: ArrayLike, a_minus: ArrayLike, profile: object,
    g: float = 9.81, depth: float | None = None, *, k: ArrayLike | None = None,
    omega_hull: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Kernels of the elevation recorded by a surface-following hull (module docstring).

    Parameters
    ----------
    omega : array_like, shape (N,)
        Component frequencies, rad/s.
    a_plus, a_minus : array_like, shape (N, N)
        Eulerian kernels of :func:`estuarywaves.physics.second_order.kernels`, 1/m.
    profile, g, depth, k, omega_hull
        As :func:`excursion_coefficients`.

    Returns
    -------
    (A_plus_L, A_minus_L) : ndarray, each (N, N)
        1/m; diagonal of ``A_minus_L`` zero.
    """
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    kk = (np.asarray(wavenumber(om, profile, g=g, depth=depth), dtype=float) if k is None
          else np.asarray(k, dtype=float))
    c = excursion_coefficients(om, profile, g, depth, k=kk, omega_hull=omega_hull)
    b = lagrangian_correction(c, kk)
    ap = np.asarray(a_plus, dtype=float) - b
    am = np.asarray(a_minus, dtype=float) + b
    np.fill_diagonal(am, 0.0)
    return ap, am
