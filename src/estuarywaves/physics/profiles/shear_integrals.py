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
from estuarywaves.physics.profiles.measured import SampledProfile
from estuarywaves.physics.profiles.structure import breakpoints, derived, profile_tree
from estuarywaves.physics.still_water import no_current_wavenumber, phase_to_group_ratio

__all__ = ["ACCURATE_ORDER", "GUESS_ORDER", "weighted_shear", "weak_shear_delta",
           "weak_shear_delta_omega"]


#: Gauss-Legendre nodes per panel of :func:`weighted_shear` (the default, about 1e-14
#: relative), and of the starting guesses of the dispersion solves (about 1e-6).
ACCURATE_ORDER = 16
GUESS_ORDER = 4
_GAUSS = {n: np.polynomial.legendre.leggauss(n) for n in (GUESS_ORDER, ACCURATE_ORDER)}


#: Wavenumbers per block of :func:`weighted_shear` (bounds the weight matrix's memory).
_BLOCK = 256
#: Edges in a sampled profile's exponential tail, in taper lengths below its deepest sample:
#: no panel there spans more than 8 of the tail's e-folding lengths.
_TAIL_EDGES = np.array([1.0, 2.0, 4.0, 8.0, 16.0, 24.0, 32.0, 40.0])


def _tail_edges(profile: Profile) -> NDArray:
    """Panel edges in the exponential tails below the samples of the sampled parts, and the
    profile's breakpoints: kept with the profile."""

    def compute():
        tails = [p.z_bottom - p.taper * _TAIL_EDGES for p in profile_tree(profile)
                 if isinstance(p, SampledProfile)]
        return np.concatenate([breakpoints(profile), *tails])

    return derived(profile, ("shear panel edges",), compute)


def _panel_edges(k_min: float, k_max: float, z_bot: float, z_top: float,
                 breaks: NDArray) -> NDArray:
    """Edges of the Gauss panels shared by every ``k`` of one call, ascending in ``z``.

    ``z = −0.25·2^j/(2 k_max)`` for ``j = −20, −19, …`` down past ``−40/k_min``
    (in ``s = −2kz`` these are the edges ``0.25·2^j`` of the largest ``k``, and
    finer for every other), the profile's breakpoints and edges in the
    exponential tails of its sampled parts (:func:`_tail_edges`), and the limits.
    """
    j_max = int(np.ceil(np.log2(320.0 * k_max / k_min))) + 1
    geometric = -0.125 * 2.0 ** np.arange(-20, j_max + 1) / k_max
    cuts = np.concatenate([geometric, breaks, [z_bot, z_top]])
    return np.unique(cuts[(cuts >= z_bot) & (cuts <= z_top)])


def weighted_shear(
    k: ArrayLike,
    profile: Profile,
    lower: float = -np.inf,
    upper: float = 0.0,
    depth: float | None = None,
    *,
    order: int = ACCURATE_ORDER,
) -> NDArray[np.float64]:
    """``∫_lower^upper U'(z) w(z) dz`` for each ``k`` (the wave-weighted shear).

    The weight is ``w = e^{2kz}`` in deep water and
    ``w = sinh 2k(z + h)/sinh 2kh`` on depth ``h`` (the first-order Doppler
    weight of Kirby & Chen 1989, written for ``U'``; it tends to ``e^{2kz}``),
    taken as ``e^{2kz}`` where ``2kh > 700``.  The integral is
    taken on Gauss-Legendre panels (``order`` nodes, 16 by default) shared by all ``k``
    of the call:
    edges at ``z = −0.25·2^j/(2k_max)``, ``j = −20, −19, …`` (in ``s = −2kz``
    the edges ``0.25·2^j`` of the largest ``k``, finer for the others:
    resolving shear confined to a layer much thinner than the wavelength) and
    at the profile's :func:`breakpoints` (spline knots and joins, where ``U''``
    may be rough) and at 1, 2, 4, 8, 16, 24, 32 and 40 taper lengths below the
    deepest sample of a sampled profile (its exponential tail), truncated at
    ``z = −40/k_min`` (``s = 80`` of the longest wave) and at the profile's
    uniform level ``z_min``.  ``U'`` is evaluated
    once, on the shared nodes.  About 1e-14 relative for smooth ``U'`` with 16
    nodes; :data:`GUESS_ORDER` nodes give a starting guess.

    Parameters
    ----------
    k : array_like
        Wavenumbers (> 0).
    profile : Profile
    lower, upper : float
        Integration limits in ``z`` (``lower`` is raised to
        ``max(z_min, −40/k_min, −h)``).
    depth : float or None
        Water depth ``h`` (``None``: deep water).
    order : int
        Gauss-Legendre nodes per panel: :data:`ACCURATE_ORDER` or :data:`GUESS_ORDER`.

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
    flat = k.ravel()
    out = np.zeros(flat.size)
    if flat.size == 0:
        return out.reshape(k.shape)
    z_lo = max(float(lower), float(profile.z_min)) if np.isfinite(profile.z_min) else lower
    if depth is not None:
        z_lo = max(float(z_lo), -float(depth))
    k_min, k_max = float(flat.min()), float(flat.max())
    z_top = min(float(upper), 0.0)
    z_bot = max(float(z_lo), -40.0 / k_min)
    if not z_bot < z_top:
        return out.reshape(k.shape)
    edges = _panel_edges(k_min, k_max, z_bot, z_top, _tail_edges(profile))
    if order not in _GAUSS:
        raise ValueError(f"weighted_shear: order must be one of {sorted(_GAUSS)}, got {order!r}")
    nodes, weights = _GAUSS[order]
    a, b = edges[:-1, None], edges[1:, None]
    zq = (0.5 * (a + b) + 0.5 * (b - a) * nodes[None, :]).ravel()
    wq = (0.5 * (b - a) * weights[None, :]).ravel() * np.asarray(profile.dU(zq), dtype=float)
    buffer = np.empty((min(flat.size, _BLOCK), zq.size))
    for start in range(0, flat.size, _BLOCK):
        kk = flat[start:start + _BLOCK, None]
        w = buffer[:kk.shape[0]]
        if depth is None:
            np.multiply(2.0 * kk, zq[None, :], out=w)
            np.exp(w, out=w)
        else:
            # sinh 2k(z + h)/sinh 2kh in place; beyond 2kh = 700 (sinh overflows) e^{2kz},
            # equal to it there to e^{-1400}
            h = float(depth)
            np.multiply(2.0 * kk, zq[None, :] + h, out=w)
            deep = (2.0 * kk[:, 0] * h) > 700.0
            if deep.any():
                w[deep] = np.exp(2.0 * kk[deep] * zq[None, :])
            rows = ~deep[:, None]
            np.sinh(w, out=w, where=rows)
            np.multiply(w, 1.0 / np.sinh(np.where(deep, 1.0, 2.0 * kk[:, 0] * h))[:, None],
                        out=w, where=rows)
        out[start:start + _BLOCK] = w @ wq
    return out.reshape(k.shape)


def weak_shear_delta(
    k: ArrayLike, profile: Profile, g: float = 9.81, depth: float | None = None, *,
    order: int = ACCURATE_ORDER,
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
    return np.sqrt(k / (g * tanh)) * weighted_shear(k, profile, depth=depth, order=order)


def weak_shear_delta_omega(
    omega: ArrayLike, profile: Profile, g: float = 9.81, depth: float | None = None, *,
    order: int = ACCURATE_ORDER,
) -> NDArray[np.float64]:
    """Frequency form ``δ_ω(ω) = (c/c_g) δ(k₀)`` (``2 δ(ω²/g)`` in deep water).

    To first order, ``k(ω) ≈ k₀ (1 + δ_ω)`` with ``k₀`` the still-water
    wavenumber (``ω²/g`` in deep water, paper appendix D): at fixed ω a phase
    speed change ``−c₀δ`` changes ``k`` by ``k c₀ δ/c_g``.  Opposing shear
    (``U' > 0``) gives ``δ_ω > 0`` and a shorter wave.  ``order``: that of
    :func:`weighted_shear`.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(~(omega > 0)):
        raise ValueError("weak_shear_delta_omega: omega must be > 0")
    k0 = no_current_wavenumber(omega, g, depth)
    return phase_to_group_ratio(k0, depth) * weak_shear_delta(k0, profile, g, depth,
                                                              order=order)
