r"""Spectra in the frame they were measured in: the Doppler shift and wave blocking.

The engine computes in the frame that moves with the surface current
(``U(0) = 0``).  A moored buoy measures in the Earth frame: a component of
wavenumber ``k`` travelling towards ``θ`` on a current whose surface value is
the vector ``U₀`` has the absolute frequency

.. math::

    ω_a = ω(k, θ) + k\,\hat k·U_0,

where ``ω(k, θ)`` is the intrinsic frequency of the shear dispersion relation
on the surface-frame current along ``θ``, ``(U(z) − U₀)·\hat k`` (the Rayleigh
equation of :mod:`estuarywaves.physics.dispersion`).  A drifter (SWIFT, a
drifting Spotter) measures ``ω`` itself.

**Earth → surface frame** (:func:`intrinsic_spectrum`).  For every measured
``ω_a`` the intrinsic ``ω`` solves ``G(ω) = ω + u₀ k(ω) − ω_a = 0`` with
``u₀ = \hat k·U₀``.  ``dω_a/dω = 1 + u₀/c_g`` (``c_g = dω/dk``, the intrinsic
group velocity).  On a following current (``u₀ ≥ 0``) ``G`` increases and the
root is unique, in ``(0, ω_a]``.  On an opposing current ``ω_a(ω)`` rises to a
maximum ``ω_a,max`` where ``c_g = |u₀|`` and falls beyond it: no wave exists
above ``ω_a,max`` (*blocking*; deep water, uniform current:
``ω_a,max = g/(4|u₀|)`` at ``k = g/(4u₀²)``), and below it there are two roots.
The mapping takes the first, ``c_g > |u₀|``: waves whose energy travels against
the current towards the sensor.  The second root (``c_g < |u₀|``, short waves
whose energy the current carries back downstream, away from where they came
from) is the same measured frequency and cannot be told apart by a sensor at a
point; it is documented, not added.  Components without a root (blocked), or
whose intrinsic wave has a critical layer (no neutral mode) are *blocked*:
their energy is omitted from the engine and its share reported
(``blocked_fraction``).  The density maps with the Jacobian, so that the
elevation variance is conserved:

.. math::

    S(ω)\,dω = S_a(ω_a)\,dω_a,\qquad S(ω) = S_a(ω_a)\,(1 + u₀/c_g),

and for a spread sea ``S(ω, θ) = S_a(ω_a) D(θ; ω_a) ∂ω_a/∂ω|_θ``, component by
component.

**Surface → Earth frame** (:func:`absolute_spectrum`).  ``ω_a = ω + u₀ k(ω)``
and ``S_a = S/(1 + u₀/c_g)``; components with ``1 + u₀/c_g ≤ 0`` (the second
branch) or without a wave are blocked.

``dk/dω`` is a central difference of the dispersion solve (relative step
1e-6, error about 1e-12 relative); the roots are solved to 1e-13 of ``ω_a``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from estuarywaves.physics import dispersion
from estuarywaves.physics.profiles import Profile, VectorProfile, as_vector, to_surface_frame

__all__ = [
    "BLOCKED_LIMIT",
    "FrameSpectrum",
    "intrinsic_spectrum",
    "absolute_spectrum",
    "blocking_frequency",
]

#: Blocked share of the variance above which a sea state is flagged (not analysed silently).
BLOCKED_LIMIT = 0.05

_DERIVATIVE_STEP = 1e-6
#: Points of the scan for the blocking frequency's bracket (geometric over 4.3 decades).
_BLOCKING_SCAN = 161
_ROOT_RTOL = 1e-13
_MAX_ITER = 200


@dataclass(frozen=True)
class FrameSpectrum:
    """A spectrum in both frames, component by component.

    Attributes
    ----------
    omega : ndarray, shape (N,)
        Intrinsic (surface-frame) angular frequencies, rad/s; NaN where blocked.
    density : ndarray, shape (N,)
        Surface-frame density ``S(ω)``, m²·s (per rad/s); 0 where blocked.
    omega_abs : ndarray, shape (N,)
        Absolute (Earth-frame) angular frequencies, rad/s; NaN where blocked.
    density_abs : ndarray, shape (N,)
        Earth-frame density ``S_a(ω_a)``, m²·s; 0 where blocked.
    k : ndarray, shape (N,)
        Wavenumbers, 1/m; NaN where blocked.
    doppler : ndarray, shape (N,)
        Doppler shift ``ω_a − ω = k k̂·U₀``, rad/s; NaN where blocked.
    theta : ndarray, shape (N,)
        Directions of travel, radians counter-clockwise from +x (0 for a
        long-crested spectrum).
    surface_current : ndarray, shape (N,)
        ``k̂·U₀``, the surface current along each component, m/s.
    blocked : ndarray of bool, shape (N,)
        Components without a wave in the engine's frame.
    reason : ndarray of str, shape (N,)
        ``""``, ``"blocked"`` (no root: beyond the blocking frequency, or on the
        second branch), ``"critical layer"`` or ``"no wave"``.
    blocked_fraction : float
        Share of the measured variance carried by blocked components.
    """

    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    omega_abs: NDArray[np.float64]
    density_abs: NDArray[np.float64]
    k: NDArray[np.float64]
    doppler: NDArray[np.float64]
    theta: NDArray[np.float64]
    surface_current: NDArray[np.float64]
    blocked: NDArray[np.bool_]
    reason: NDArray[np.str_]
    blocked_fraction: float

    @property
    def flagged(self) -> bool:
        """Whether the blocked share exceeds :data:`BLOCKED_LIMIT`."""
        return self.blocked_fraction > BLOCKED_LIMIT


def _quadrature_weights(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """Trapezoid weights of a sorted grid (a single point weighs 1)."""
    if x.size < 2:
        return np.ones_like(x)
    d = np.diff(x)
    w = np.zeros_like(x)
    w[:-1] += 0.5 * d
    w[1:] += 0.5 * d
    return w


def _wavenumbers(omega: NDArray, profile: Profile, g: float, depth: float | None):
    """``k(ω)`` and a status per entry: 0 a wave, 2 a critical layer, 3 no wave."""
    out = np.full(omega.shape, np.nan)
    status = np.full(omega.shape, 3, dtype=np.int8)
    ok = np.isfinite(omega) & (omega > 0)
    if ok.any():
        res = dispersion.solve(omega[ok], profile, g, depth=depth)
        good = res.converged & ~res.critical
        k = np.where(good, res.k, np.nan)
        out[ok] = k
        status[ok] = np.where(good, 0, np.where(res.critical, 2, 3))
    return out, status


def _dk_domega(omega: NDArray, profile: Profile, g: float, depth: float | None) -> NDArray:
    """``dk/dω = 1/c_g`` by a central difference of the dispersion solve."""
    h = _DERIVATIVE_STEP * omega
    kp, _ = _wavenumbers(omega + h, profile, g, depth)
    km, _ = _wavenumbers(omega - h, profile, g, depth)
    return (kp - km) / (2.0 * h)


def blocking_frequency(
    current_along: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
) -> tuple[float, float, float]:
    """Highest absolute frequency on an opposing current: ``(ω_a,max, ω*, k*)``.

    ``ω_a(ω) = ω + u₀ k(ω)`` with ``u₀ = current_along < 0`` is largest where
    ``c_g = |u₀|``; ``ω*`` is that intrinsic frequency and ``k*`` its
    wavenumber.  Deep water, uniform current: ``g/(4|u₀|)``, ``g/(2|u₀|)``,
    ``g/(4u₀²)``.  ``(inf, inf, inf)`` for ``u₀ ≥ 0``.

    Parameters
    ----------
    current_along : float
        Surface current along the waves, m/s (negative: opposing).
    profile : Profile
        The current along the waves in the surface frame (``U(0) = 0``).
    g, depth : float, float or None
        Gravity and water depth (``None``: deep water).
    """
    u0 = float(current_along)
    if u0 >= 0:
        return np.inf, np.inf, np.inf
    w_deep = g / (2.0 * abs(u0))
    grid = np.geomspace(1e-3 * w_deep, 20.0 * w_deep, _BLOCKING_SCAN)
    k, _ = _wavenumbers(grid, profile, g, depth)
    wa = np.where(np.isfinite(k), grid + u0 * k, -np.inf)
    i = int(np.argmax(wa))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]

    def f(x):
        kk, _ = _wavenumbers(np.array([x]), profile, g, depth)
        return -float(x + u0 * kk[0]) if np.isfinite(kk[0]) else np.inf

    # Brent's method between the scan's neighbours of its largest value: a smooth
    # maximum, found to ~1e-13 relative in ω* in a dozen or two single solves
    res = optimize.minimize_scalar(f, bounds=(lo, hi), method="bounded",
                                   options={"xatol": 1e-13 * hi, "maxiter": 200})
    w_star = float(res.x)
    k_star, _ = _wavenumbers(np.array([w_star]), profile, g, depth)
    return w_star + u0 * float(k_star[0]), w_star, float(k_star[0])


def _solve_intrinsic(omega_abs: NDArray, u0: float, profile: Profile, g: float,
                     depth: float | None):
    """Intrinsic ``ω`` of every ``ω_a`` on one direction: ``(ω, k, status)``.

    Status 0 a wave, 1 blocked, 2 a critical layer, 3 no wave.  The first
    branch on an opposing current (module docstring); Illinois false position
    on the bracket, vectorised.
    """
    n = omega_abs.size
    omega = np.full(n, np.nan)
    status = np.zeros(n, dtype=np.int8)
    if u0 == 0.0:
        k, st = _wavenumbers(omega_abs, profile, g, depth)
        return omega_abs.copy(), k, st
    if u0 > 0:
        hi = omega_abs.copy()
    else:
        wa_max, w_star, _ = blocking_frequency(u0, profile, g, depth)
        hi = np.full(n, w_star)
        beyond = omega_abs >= wa_max
        status[beyond] = 1
    lo = np.zeros(n)
    active = status == 0

    def G(w):
        k, st = _wavenumbers(w, profile, g, depth)
        return w + u0 * k - omega_abs[idx], k, st

    idx = np.flatnonzero(active)
    a, b = lo[idx], hi[idx]
    fa = -omega_abs[idx]                     # G(0+) = −ω_a
    fb, _, st_b = G(b)
    # a critical layer or no wave at the upper end: use the largest wave below it
    bad_top = ~np.isfinite(fb)
    if bad_top.any():
        status[idx[bad_top]] = np.where(st_b[bad_top] == 2, 2, 3)
    keep = np.isfinite(fb)
    idx, a, b, fa, fb = idx[keep], a[keep], b[keep], fa[keep], fb[keep]
    side = np.zeros(idx.size, dtype=np.int8)
    for _ in range(_MAX_ITER):
        if idx.size == 0:
            break
        x = np.where(fb != fa, b - fb * (b - a) / (fb - fa), 0.5 * (a + b))
        x = np.clip(x, a, b)
        fx, _, stx = G(x)
        nan = ~np.isfinite(fx)
        if nan.any():  # a critical layer inside the bracket: try its midpoint
            x = np.where(nan, 0.5 * (a + b), x)
            fx, _, stx = G(x)
        failed = ~np.isfinite(fx)
        status[idx[failed]] = np.where(stx[failed] == 2, 2, 3)
        done = ~failed & ((np.abs(fx) <= _ROOT_RTOL * omega_abs[idx])
                          | (b - a <= _ROOT_RTOL * b))
        omega[idx[done]] = x[done]
        left = fx < 0
        a, b = np.where(left, x, a), np.where(left, b, x)
        fa, fb = (np.where(left, fx, np.where(side == 1, 0.5 * fa, fa)),
                  np.where(left, np.where(side == -1, 0.5 * fb, fb), fx))
        side = np.where(left, -1, 1).astype(np.int8)
        keep = ~(done | failed)
        idx, a, b, fa, fb, side = idx[keep], a[keep], b[keep], fa[keep], fb[keep], side[keep]
    status[idx] = 3  # not converged (never seen; reported, not kept)
    k, st = _wavenumbers(omega, profile, g, depth)
    status = np.where((status == 0) & (st != 0), st, status)
    omega = np.where(status == 0, omega, np.nan)
    return omega, np.where(status == 0, k, np.nan), status


_REASONS = np.array(["", "blocked", "critical layer", "no wave"])


def _directions(current, theta: ArrayLike | None, n: int):
    """``(θ per component, [(indices, Earth-frame profile along θ)])``."""
    if theta is None:
        if isinstance(current, VectorProfile):
            raise TypeError("intrinsic_spectrum: a vector current needs theta (the direction "
                            "of travel of each component, radians from +x)")
        return np.zeros(n), [(np.arange(n), current)]
    th = np.broadcast_to(np.asarray(theta, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(th)):
        raise ValueError("intrinsic_spectrum: theta must be finite")
    vec = as_vector(current)
    groups = []
    for t in np.unique(th):
        groups.append((np.flatnonzero(th == t), vec.along(float(t))))
    return th, groups


def _check(name: str, omega: ArrayLike, density: ArrayLike):
    om = np.asarray(omega, dtype=float)
    dens = np.asarray(density, dtype=float)
    if om.ndim != 1 or dens.shape != om.shape:
        raise ValueError(f"{name}: omega and density must be 1-D of equal length, got shapes "
                         f"{om.shape} and {dens.shape}")
    if not (np.all(np.isfinite(om)) and np.all(om > 0)):
        raise ValueError(f"{name}: omega must be finite and > 0 (rad/s)")
    if not np.all(np.isfinite(dens)) or np.any(dens < 0):
        raise ValueError(f"{name}: density must be finite and >= 0")
    return om, dens


def _blocked_share(x: NDArray, dens: NDArray, blocked: NDArray, th: NDArray) -> float:
    """Share of ``∫ S dx`` on the blocked components (trapezoid weights per direction)."""
    w = np.zeros_like(x)
    for t in np.unique(th):
        sel = np.flatnonzero(th == t)
        order = sel[np.argsort(x[sel])]
        w[order] = _quadrature_weights(x[order])
    total = float(np.sum(w * dens))
    return float(np.sum((w * dens)[blocked]) / total) if total > 0 else 0.0


def _per_direction(freq: NDArray, current, theta, g: float, depth: float | None, *,
                   absolute: bool):
    """Both frames of every component, direction by direction.

    ``freq`` are absolute frequencies (``absolute``: the intrinsic ones are
    solved for) or intrinsic ones.  Returns ``(θ, ω, k, k̂·U₀, status, dω_a/dω)``;
    a component whose Jacobian is not positive is blocked (status 1).
    """
    th, groups = _directions(current, theta, freq.size)
    omega = np.full(freq.size, np.nan)
    k = np.full(freq.size, np.nan)
    u_along = np.zeros(freq.size)
    status = np.zeros(freq.size, dtype=np.int8)
    jac = np.full(freq.size, np.nan)
    for sel, along in groups:
        u0 = float(along.U(np.array(0.0)))
        engine = to_surface_frame(along)
        if absolute:
            w, kk, st = _solve_intrinsic(freq[sel], u0, engine, g, depth)
        else:
            w = freq[sel]
            kk, st = _wavenumbers(w, engine, g, depth)
        ok = st == 0
        jj = np.full(sel.size, np.nan)
        if ok.any():
            jj[ok] = 1.0 + u0 * _dk_domega(w[ok], engine, g, depth)
        st = np.where(ok & ~(jj > 0), 1, st)
        omega[sel], k[sel], status[sel], jac[sel], u_along[sel] = w, kk, st, jj, u0
    return th, omega, k, u_along, status, jac


def intrinsic_spectrum(
    omega_abs: ArrayLike,
    density: ArrayLike,
    current: Profile | VectorProfile,
    *,
    theta: ArrayLike | None = None,
    g: float = 9.81,
    depth: float | None = None,
) -> FrameSpectrum:
    """An Earth-frame spectrum mapped to the engine's surface-current frame.

    Parameters
    ----------
    omega_abs : array_like, shape (N,)
        Absolute angular frequencies, rad/s (a moored buoy's frequencies × 2π).
    density : array_like, shape (N,)
        Earth-frame density ``S_a(ω_a)`` per rad/s, m²·s; for a spread sea the
        density of each component ``S_a(ω_a) D(θ; ω_a)`` (per rad/s and rad).
    current : Profile or VectorProfile
        The Earth-frame current (its value at ``z = 0`` is the surface current
        ``U₀``): a scalar profile along the waves (long-crested, ``theta``
        None), or a vector profile (east, north) with ``theta``.
    theta : array_like, shape (N,), optional
        Direction of travel of each component, radians counter-clockwise from +x.
    g : float
        Gravitational acceleration, m/s².
    depth : float or None
        Water depth, m; None for deep water.

    Returns
    -------
    FrameSpectrum
        ``omega``, ``density``, ``k``, ``doppler``, ``blocked``,
        ``blocked_fraction`` in the surface frame (module docstring for the
        equations), beside the Earth-frame input.
    """
    om_a, dens_a = _check("intrinsic_spectrum", omega_abs, density)
    th, omega, k, u_along, status, jac = _per_direction(om_a, current, theta, g, depth,
                                                        absolute=True)
    blocked = status != 0
    omega = np.where(blocked, np.nan, omega)
    k = np.where(blocked, np.nan, k)
    dens = np.where(blocked, 0.0, dens_a * np.where(blocked, 0.0, jac))
    return FrameSpectrum(
        omega=omega, density=dens, omega_abs=np.where(blocked, np.nan, om_a),
        density_abs=np.where(blocked, 0.0, dens_a), k=k, doppler=k * u_along, theta=th,
        surface_current=u_along, blocked=blocked, reason=_REASONS[status],
        blocked_fraction=_blocked_share(om_a, dens_a, blocked, th),
    )


def absolute_spectrum(
    omega: ArrayLike,
    density: ArrayLike,
    current: Profile | VectorProfile,
    *,
    theta: ArrayLike | None = None,
    g: float = 9.81,
    depth: float | None = None,
) -> FrameSpectrum:
    """A surface-frame spectrum as a sensor fixed in the Earth frame records it.

    Parameters are those of :func:`intrinsic_spectrum`, with ``omega`` and
    ``density`` in the surface frame.  ``ω_a = ω + u₀ k(ω)``,
    ``S_a = S/(1 + u₀/c_g)``; components on the second branch
    (``1 + u₀/c_g ≤ 0``) or without a wave are blocked.
    """
    om, dens = _check("absolute_spectrum", omega, density)
    th, _, k, u_along, status, jac = _per_direction(om, current, theta, g, depth,
                                                    absolute=False)
    om_a = om + u_along * k
    blocked = status != 0
    dens_a = np.where(blocked, 0.0, dens / np.where(blocked, 1.0, jac))
    return FrameSpectrum(
        omega=np.where(blocked, np.nan, om), density=np.where(blocked, 0.0, dens),
        omega_abs=np.where(blocked, np.nan, om_a), density_abs=dens_a,
        k=np.where(blocked, np.nan, k), doppler=np.where(blocked, np.nan, k * u_along),
        theta=th, surface_current=u_along, blocked=blocked, reason=_REASONS[status],
        blocked_fraction=_blocked_share(om, dens, blocked, th),
    )
