r"""Wave-weighted integrals of the shear ``U'(z)``: the weak-shear parameter ``δ``.

To first order in the shear, a wave of wavenumber ``k`` feels the current
through the integral of ``U'`` weighted by the square of its still-water
eigenfunction,

.. math::

    I(k) = \int_{−h}^{0} U'(z)\, \frac{\sinh 2k(z + h)}{\sinh 2kh}\, dz
    \quad\Bigl(\int_{−∞}^{0} U'(z)\, e^{2kz}\, dz \text{ in deep water}\Bigr)

(:func:`weighted_shear`; Kirby & Chen 1989).  The phase velocity relative to
the surface is ``c ≈ c₀ (1 − δ)`` with ``δ(k) = I(k)/c₀`` and
``c₀ = sqrt(g tanh(kh)/k)`` (:func:`weak_shear_delta`); at fixed frequency
``k(ω) ≈ k₀ (1 + δ_ω)`` with ``δ_ω = (c/c_g) δ(k₀)``, ``2 δ(ω²/g)`` in deep
water (:func:`weak_shear_delta_omega`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.profiles.analytic import LinearProfile, Profile
from estuarywaves.physics.profiles.structure import breakpoints
from estuarywaves.physics.still_water import no_current_wavenumber, phase_to_group_ratio

__all__ = ["weighted_shear", "weak_shear_delta", "weak_shear_delta_omega"]


_GAUSS_16 = np.polynomial.legendre.leggauss(16)


def weighted_shear(
    k: ArrayLike,
    profile: Profile,
    lower: float = -np.inf,
    upper: float = 0.0,
    depth: float | None = None,
) -> NDArray[np.float64]:
    """``∫_lower^upper U'(z) w(z) dz`` for each ``k`` (the wave-weighted shear).

    The weight is ``w = e^{2kz}`` in deep water and
    ``w = sinh 2k(z + h)/sinh 2kh`` on depth ``h`` (the first-order Doppler
    weight of Kirby & Chen 1989, written for ``U'``; it tends to ``e^{2kz}``).
    In ``s = −2kz`` the deep weight is ``e^{−s}`` (times
    ``(1 − e^{−(4kh − 2s)})/(1 − e^{−4kh})`` on depth ``h``); the integral is taken on
    Gauss-Legendre panels (16 nodes) with edges at ``s = 0.25·2^j``,
    ``j = −20 … 8`` (resolving shear confined to a layer much thinner than the
    wavelength) and at the profile's :func:`breakpoints` (spline knots and
    joins, where ``U''`` may be rough), truncated at ``s = 80`` and at the
    profile's uniform level ``z_min``.  About 1e-14 relative for smooth ``U'``.

    Parameters
    ----------
    k : array_like
        Wavenumbers (> 0).
    profile : Profile
    lower, upper : float
        Integration limits in ``z`` (``lower`` is raised to
        ``max(z_min, −40/k, −h)``).
    depth : float or None
        Water depth ``h`` (``None``: deep water).

    Returns
    -------
    ndarray
        Same shape as ``k`` (units of ``U``).
    """
    k = np.asarray(k, dtype=float)
    if np.any(~(k > 0)):
        raise ValueError("weighted_shear: k must be > 0")
    if isinstance(profile, LinearProfile) and profile.shear == 0.0:
        return np.zeros(k.shape)
    nodes, weights = _GAUSS_16
    base_edges = np.concatenate([[0.0], 0.25 * 2.0 ** np.arange(-20, 9), [80.0]])
    breaks = breakpoints(profile)
    z_lo = max(float(lower), float(profile.z_min)) if np.isfinite(profile.z_min) else lower
    if depth is not None:
        z_lo = max(float(z_lo), -float(depth))
    flat = k.ravel()
    out = np.zeros(flat.size)
    # panels of every k first, then one evaluation of U' at all nodes
    panels, rows = [], []
    for i, kk in enumerate(flat):
        s_top = -2.0 * kk * min(float(upper), 0.0)
        s_bot = 80.0 if not np.isfinite(z_lo) else min(80.0, -2.0 * kk * z_lo)
        if not s_bot > s_top:
            continue
        cuts = np.concatenate([base_edges, -2.0 * kk * breaks, [s_top, s_bot]])
        edges = np.unique(cuts[(cuts >= s_top) & (cuts <= s_bot)])
        panels.append(edges)
        rows.append(i)
    if not rows:
        return out.reshape(k.shape)
    a = np.concatenate([e[:-1] for e in panels])[:, None]
    b = np.concatenate([e[1:] for e in panels])[:, None]
    counts = np.array([e.size - 1 for e in panels])
    kk_rows = np.repeat(flat[rows], counts)[:, None]
    sq = 0.5 * (a + b) + 0.5 * (b - a) * nodes[None, :]
    vals = profile.dU(-sq / (2.0 * kk_rows)) * np.exp(-sq)
    if depth is not None:
        two_kh = 2.0 * kk_rows * float(depth)
        vals = vals * np.expm1(-(2.0 * two_kh - 2.0 * sq)) / np.expm1(-2.0 * two_kh)
    terms = 0.5 * (b - a) * weights[None, :] * vals
    stops = np.cumsum(counts)
    for i, start, stop in zip(rows, stops - counts, stops, strict=True):
        out[i] = float(np.sum(terms[start:stop])) / (2.0 * flat[i])
    return out.reshape(k.shape)


def weak_shear_delta(
    k: ArrayLike, profile: Profile, g: float = 9.81, depth: float | None = None
) -> NDArray[np.float64]:
    """Weak-shear parameter ``δ(k)``.

    Dimensional form (``U`` in m/s, ``k`` in 1/m)::

        δ(k) = sqrt(k / g) ∫_{-∞}^{0} U'(z) exp(2 k z) dz

    which for ``g = 1`` is the paper's ``δ(k) = sqrt(k) ∫ U'(z) e^{2kz} dz``.
    To first order in ``δ``, the phase velocity relative to the surface is
    ``c ≈ c₀ (1 − δ)`` with ``c₀ = sqrt(g/k)``.  On depth ``h``,
    ``c₀ = sqrt(g tanh(kh)/k)`` and the weight is ``sinh 2k(z+h)/sinh 2kh``
    (:func:`weighted_shear`): ``δ = (1/c₀) ∫_{−h}^0 U' sinh 2k(z+h)/sinh 2kh dz``,
    exact to first order for ``U = S z`` (``c = c₀ − S tanh(kh)/(2k) + O(S²)``).

    Parameters
    ----------
    k : array_like
        Wavenumbers (> 0).
    profile : Profile
        Current profile (surface frame).
    g : float
        Gravitational acceleration.
    depth : float or None
        Water depth (``None``: deep water).

    Returns
    -------
    ndarray
        ``δ`` (nondimensional), same shape as ``k``.
    """
    k = np.asarray(k, dtype=float)
    if np.any(~(k > 0)):
        raise ValueError("weak_shear_delta: k must be > 0")
    tanh = 1.0 if depth is None else np.tanh(k * float(depth))
    return np.sqrt(k / (g * tanh)) * weighted_shear(k, profile, depth=depth)


def weak_shear_delta_omega(
    omega: ArrayLike, profile: Profile, g: float = 9.81, depth: float | None = None
) -> NDArray[np.float64]:
    """Frequency form ``δ_ω(ω) = (c/c_g) δ(k₀)`` (``2 δ(ω²/g)`` in deep water).

    To first order, ``k(ω) ≈ k₀ (1 + δ_ω)`` with ``k₀`` the still-water
    wavenumber (``ω²/g`` in deep water, paper appendix D): at fixed ω a phase
    speed change ``−c₀δ`` changes ``k`` by ``k c₀ δ/c_g``.  Opposing shear
    (``U' > 0``) gives ``δ_ω > 0`` and a shorter wave.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(~(omega > 0)):
        raise ValueError("weak_shear_delta_omega: omega must be > 0")
    k0 = no_current_wavenumber(omega, g, depth)
    return phase_to_group_ratio(k0, depth) * weak_shear_delta(k0, profile, g, depth)
