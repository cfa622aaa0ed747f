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

``dk/dω`` is in closed form on a depth-uniform current, the derivative of the
interpolant below where that gives the roots, and otherwise a central
difference of the dispersion solve (relative step 1e-6, truncation error
about 1e-12 relative, round-off about 1e-10: it differs by 2e-10 from the
closed form on a uniform current); the roots are solved to 1e-13 of ``ω_a``.

**How the roots are found.**  The mapping depends on the current only through
``k(ω)`` along the waves.  On a depth-uniform current (the engine's profile
``U ≡ 0``) ``k(ω)`` is the still-water root of ``ω² = gk tanh kh``
(:func:`~estuarywaves.physics.still_water.no_current_wavenumber`, to round-off)
and ``dk/dω = 1/c_g = (c/c_g)\,k/ω`` in closed form: no Rayleigh solve (the
roots by Newton's method on it where all lie on the first branch, else
bracketed).  On a
sheared current one dispersion solve on ``_GRID_NODES`` Chebyshev nodes in
``ln k₀`` spanning the roots (``k₀(ω)`` the still-water wavenumber) gives an
interpolant of ``r = k(ω)/k₀(ω)`` as a function of ``ln k₀``: ``r`` is close
to 1 and, as a function of the still-water wavenumber rather than of ``ω``,
free of the still-water relation's own curvature on finite depth (at 25 m its
coefficients fall below 1e-14 on 47 nodes, against 5e-13 in ``ln ω``);
``ω_a = ω + u₀ k₀ r`` is inverted on it by Newton's method.  Where the
interpolant is converged, the sum of its last two Chebyshev coefficients at
most ``_INTERPOLANT_RTOL`` (``r ≈ 1``: a relative error of ``k``; on the 47
nodes it is about 1e-14 on measured profiles, at 25 m depth and in deep
water), the roots, ``k = k₀ r̃`` and ``dk/dω = k₀' (r̃ + dr̃/d ln k₀)`` are those of
the interpolant: ``ω + u₀k − ω_a`` vanishes to round-off, and ``k`` differs
from a dispersion solve at the root by the solves' own round-off (about
1e-13, well below their Richardson error).  Otherwise every root is
polished by Newton steps on the dispersion solve itself (the exact
``G(ω) = ω + u₀ k(ω) − ω_a`` of all components in one solve, ``dG/dω`` from
the central difference above, which the Jacobian needs anyway) until
``|G| ≤ 10⁻¹³ ω_a``; a last step below 1e-11 of ``ω`` is taken on the
tangent, and ``ω``, ``k`` and the Jacobian are those of the dispersion solve
at the root.
The interpolant is used only where it can be trusted: every node has a wave,
the nodes' ``ω_a`` increase and cover the measured ones (on an opposing
current: the roots lie below the blocking frequency, which is then not
needed), and Newton's method on it, or the polish, converges (the polish
within ``_POLISH_STEPS`` steps).  Otherwise
(a critical layer among the nodes, blocking within the spectrum, a
non-monotone ``ω_a(ω)``) the roots are bracketed on ``(0, ω*]`` and found by
Illinois false position, each iteration one dispersion solve.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import fft, optimize

from estuarywaves.physics import dispersion
from estuarywaves.physics.dispersion.interpolated import InterpolatedDispersion, clenshaw
from estuarywaves.physics.profiles import (
    Profile,
    ShiftedProfile,
    VectorProfile,
    as_vector,
    to_surface_frame,
    uniform,
    vector,
)
from estuarywaves.physics.still_water import no_current_wavenumber, phase_to_group_ratio
from estuarywaves.seas.random_sea import SeaState

__all__ = [
    "BLOCKED_LIMIT",
    "FrameSpectrum",
    "intrinsic_spectrum",
    "absolute_spectrum",
    "blocking_frequency",
    "DOPPLER_NOTE",
    "SPREAD_MAP_DIRECTIONS",
    "MAX_SPREAD_GRID",
    "MIN_MAPPED_COMPONENTS",
    "earth_current",
    "earth_vector",
    "uniform_vector",
    "peak",
    "frame_notes",
    "earth_fixed",
    "intrinsic_spread",
]

#: Blocked share of the variance above which a sea state is flagged (not analysed silently).
BLOCKED_LIMIT = 0.05

_DERIVATIVE_STEP = 1e-6
#: Points of the scan for the blocking frequency's bracket (geometric over 4.3 decades).
_BLOCKING_SCAN = 161
_BLOCKING_NEWTON_STEPS = 12
_ROOT_RTOL = 1e-13
_MAX_ITER = 200
#: Chebyshev nodes (in ``ln k₀``) of the interpolant of the roots on a sheared current.
_GRID_NODES = 47
#: The interpolant gives the roots where its last two Chebyshev coefficients sum to at most
#: this (a relative error of ``k``); else they are polished on the dispersion solve.
_INTERPOLANT_RTOL = 1e-12
#: Newton steps on the dispersion solve that polish the interpolant's roots (at most).
_POLISH_STEPS = 6
#: The polish ends on the tangent when every step is below this share of ``ω``.
_LINEAR_STEP = 1e-11
#: The interpolant's nodes span the roots' estimate widened by this factor on either side.
_GRID_MARGIN = 1.15
#: ``True``: every current by the bracketed iteration of full dispersion solves (the
#: reference path, kept for tests and benchmarks); the roots agree to ``_ROOT_RTOL``.
_BRACKETED_ONLY = False
#: More distinct directions than this are solved together (:func:`_towards_roots`).
_SHARED_DIRECTIONS = 8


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
    dispersion : InterpolatedDispersion or None
        ``k(ω)`` of the interpolant the roots were found on (one direction on a
        sheared current, the interpolant converged); None otherwise.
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
    dispersion: InterpolatedDispersion | None = None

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


def _is_uniform(profile: Profile) -> bool:
    """Whether ``profile`` (surface frame) is ``U ≡ 0``: no curvature and no shear."""
    return bool(getattr(profile, "is_linear", False)
                and float(profile.dU(np.array(0.0))) == 0.0
                and float(profile.U(np.array(0.0))) == 0.0)


def _wavenumbers(omega: NDArray, profile: Profile, g: float, depth: float | None):
    """``k(ω)`` and a status per entry: 0 a wave, 2 a critical layer, 3 no wave.

    ``U ≡ 0``: the still-water root of ``ω² = gk tanh kh`` (no Rayleigh solve).
    """
    out = np.full(omega.shape, np.nan)
    status = np.full(omega.shape, 3, dtype=np.int8)
    ok = np.isfinite(omega) & (omega > 0)
    if ok.any() and not _BRACKETED_ONLY and _is_uniform(profile):
        out[ok] = no_current_wavenumber(omega[ok], g, depth)
        status[ok] = 0
    elif ok.any():
        # k of the finer grid; the mapping does not use the Richardson estimate
        res = dispersion.solve(omega[ok], profile, g, depth=depth, estimate_error=False)
        good = res.converged & ~res.critical
        k = np.where(good, res.k, np.nan)
        out[ok] = k
        status[ok] = np.where(good, 0, np.where(res.critical, 2, 3))
    return out, status


def _dk_domega(omega: NDArray, profile: Profile, g: float, depth: float | None) -> NDArray:
    """``dk/dω = 1/c_g`` by a central difference of the dispersion solve.

    ``U ≡ 0``: ``1/c_g = (c/c_g) k/ω`` with ``c/c_g = 2/(1 + 2kh/sinh 2kh)``.
    """
    if not _BRACKETED_ONLY and _is_uniform(profile):
        k = no_current_wavenumber(omega, g, depth)
        return phase_to_group_ratio(k, depth) * k / omega
    h = _DERIVATIVE_STEP * omega
    kp, _ = _wavenumbers(omega + h, profile, g, depth)
    km, _ = _wavenumbers(omega - h, profile, g, depth)
    return (kp - km) / (2.0 * h)


def _slopes(omega: NDArray, profile: Profile, g: float, depth: float | None):
    """``(k, status, dk/dω)`` of :func:`_wavenumbers` and :func:`_dk_domega` in one solve.

    ``ω`` and ``ω(1 ± _DERIVATIVE_STEP)`` go to the dispersion solve together:
    a solve's cost hardly grows with its number of frequencies, and the three
    share one integration grid.
    """
    h = _DERIVATIVE_STEP * omega
    k3, st3 = _wavenumbers(np.concatenate([omega, omega + h, omega - h]), profile, g, depth)
    k, kp, km = np.split(k3, 3)
    st = np.split(st3, 3)[0]
    return k, st, (kp - km) / (2.0 * h)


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

    found = _blocking_newton(float(grid[i]), (float(lo), float(hi)), u0, profile, g, depth)
    if found is not None:
        return found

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


def _blocking_newton(start: float, bracket: tuple[float, float], u0: float, profile: Profile,
                     g: float, depth: float | None) -> tuple[float, float, float] | None:
    """``(ω_a,max, ω*, k*)`` of :func:`blocking_frequency` by Newton's method on
    ``dω_a/dω = 1 + u₀ dk/dω = 0`` from the scan's best ``start`` inside ``bracket``.

    Each step is one dispersion solve of ``ω`` and ``ω(1 ± 10⁻⁴)``, whose central
    differences give ``dω_a/dω`` and ``d²ω_a/dω²``; it ends when the step is below
    ``10⁻¹¹ ω`` (the differences' round-off puts ``ω*`` within about 1e-10 of
    itself; ``ω_a,max`` is stationary there, so its error is of the order of that
    squared).  None when a step leaves the bracket, the curvature is not negative
    or a solve fails: the caller falls back on Brent's method.
    """
    lo, hi = bracket
    w = start
    for _ in range(_BLOCKING_NEWTON_STEPS):
        h = 1e-4 * w
        k3, st = _wavenumbers(np.array([w - h, w, w + h]), profile, g, depth)
        if np.any(st != 0):
            return None
        slope = 1.0 + u0 * (k3[2] - k3[0]) / (2.0 * h)
        curvature = u0 * (k3[2] - 2.0 * k3[1] + k3[0]) / (h * h)
        if not curvature < 0:
            return None
        step = -slope / curvature
        if abs(step) <= 1e-11 * w:
            return w + u0 * float(k3[1]), w, float(k3[1])
        w += step
        if not lo <= w <= hi:
            return None
    return None


def _solve_intrinsic(omega_abs: NDArray, u0: float, profile: Profile, g: float,
                     depth: float | None):
    """Intrinsic ``ω`` of every ``ω_a`` on one direction: ``(ω, k, status, dk/dω, interp)``.

    Status 0 a wave, 1 blocked, 2 a critical layer, 3 no wave; ``dk/dω`` (of
    :func:`_dk_domega`, at the roots) or None where it is still to be
    computed; ``interp`` the :class:`InterpolatedDispersion` the roots were
    found on, or None.  The first branch on an opposing current (module
    docstring): on a sheared current from an interpolant of ``k(ω)``, polished
    on the dispersion solve where the interpolant is not converged
    (:func:`_solve_interpolated`), where it applies, else bracketed
    (:func:`_solve_bracketed`); on a depth-uniform current Newton's method on
    the still-water relation (:func:`_uniform_roots`) where every root is found
    on the first branch to ``_ROOT_RTOL``, else bracketed.
    """
    if u0 != 0.0 and not _BRACKETED_ONLY:
        if _is_uniform(profile):
            found = _uniform_intrinsic(omega_abs, u0, g, depth)
            if found is not None:
                return (*found, None)
        else:
            found = _solve_interpolated(omega_abs, u0, profile, g, depth)
            if found is not None:
                return found
    return (*_solve_bracketed(omega_abs, u0, profile, g, depth), None, None)


def _uniform_intrinsic(omega_abs: NDArray, u0: float, g: float, depth: float | None):
    """``(ω, k, status, dk/dω)`` on a depth-uniform current by :func:`_uniform_roots`, or
    None unless every root is on the first branch (``1 + u₀ dk/dω > 0``) with
    ``|ω + u₀k − ω_a| ≤ _ROOT_RTOL ω_a`` (near blocking: the bracketed iteration decides)."""
    w = _uniform_roots(omega_abs, u0, g, depth)
    if not np.all(np.isfinite(w) & (w > 0)):
        return None
    k = no_current_wavenumber(w, g, depth)
    dk = phase_to_group_ratio(k, depth) * k / w
    if not (np.all(1.0 + u0 * dk > 0)
            and np.all(np.abs(w + u0 * k - omega_abs) <= _ROOT_RTOL * omega_abs)):
        return None
    return w, k, np.zeros(w.size, dtype=np.int8), dk


def _chebyshev_nodes(lo: float, hi: float, n: int) -> NDArray:
    """``n`` Chebyshev points of the second kind on ``[lo, hi]``, ends included, ascending."""
    return 0.5 * (lo + hi) - 0.5 * (hi - lo) * np.cos(np.pi * np.arange(n) / (n - 1))


def _chebyshev_coefficients(values: NDArray) -> NDArray:
    """Chebyshev coefficients of the polynomial through ``values`` at :func:`_chebyshev_nodes`
    (ascending), by the type-I discrete cosine transform."""
    n = values.size
    c = fft.dct(values[::-1], type=1) / (n - 1)
    c[0] *= 0.5
    c[-1] *= 0.5
    return c


def _uniform_roots(omega_abs: NDArray, u0: float, g: float, depth: float | None) -> NDArray:
    """First-branch roots of ``ω + u₀ k₀(ω) = ω_a`` on a uniform current (NaN: blocked).

    Newton's method in ``k`` on ``√(gk tanh kh) + u₀ k = ω_a`` from the
    still-water ``k``, clipped below the blocking wavenumber: an estimate of
    where a sheared current's roots lie, nothing more.
    """
    k = no_current_wavenumber(omega_abs, g, depth)
    for _ in range(60):
        w = np.sqrt(g * k * (1.0 if depth is None else np.tanh(k * depth)))
        dwdk = w / (phase_to_group_ratio(k, depth) * k)            # c_g
        f = w + u0 * k - omega_abs
        d = dwdk + u0
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(d > 0, f / d, np.nan)
        k = np.where(np.isfinite(step), np.maximum(k - step, 0.5 * k), np.nan)
        if not np.any(np.abs(step) > 1e-12 * k):
            break
    return np.sqrt(g * k * (1.0 if depth is None else np.tanh(k * depth)))


def _interpolant_nodes(lo: float, hi: float, u0: float, profile: Profile, g: float,
                       depth: float | None):
    """The nodes of :func:`_solve_interpolated` on ``[lo, hi]`` (rad/s): ``(x, ω, k, ω_a)``
    at ``_GRID_NODES`` Chebyshev nodes ``x`` in ``ln k₀``, ends at ``lo`` and ``hi``, with
    ``ω_a = ω + u₀k``; None where a node has a critical layer or no wave."""
    x = _chebyshev_nodes(*np.log(no_current_wavenumber(np.array([lo, hi]), g, depth)),
                         _GRID_NODES)
    k0_nodes = np.exp(x)
    nodes = np.sqrt(g * k0_nodes * (1.0 if depth is None else np.tanh(k0_nodes * depth)))
    nodes[0], nodes[-1] = lo, hi
    k_nodes, st = _wavenumbers(nodes, profile, g, depth)
    if np.any(st != 0):
        return None
    return x, nodes, k_nodes, nodes + u0 * k_nodes


def _solve_interpolated(omega_abs: NDArray, u0: float, profile: Profile, g: float,
                        depth: float | None):
    r"""The roots of :func:`_solve_intrinsic` from an interpolant of ``k(ω)``.

    One dispersion solve on ``_GRID_NODES`` Chebyshev nodes in ``ln k₀`` (over
    the uniform-current roots widened by ``_GRID_MARGIN``; ``k₀(ω)`` the
    still-water wavenumber; on a following current whose nodes do not reach the
    lowest ``ω_a``, once more from a lower start, :func:`_interpolant_nodes`)
    gives the polynomial interpolant ``r̃(ln k₀)`` of
    ``r = k/k₀``.  Newton's method on ``ω + u₀ k₀(ω) r̃ = ω_a`` gives the
    roots.  Where ``r̃`` is converged (its last two coefficients sum to at
    most ``_INTERPOLANT_RTOL``), ``k = k₀ r̃`` and ``dk/dω = k₀'(r̃ + dr̃/d ln
    k₀)`` (``k₀' = 1/c_g``) there are returned.  Otherwise
    Newton steps ``ω ← ω − G(ω)/G'(ω)`` with the exact ``G = ω + u₀ k(ω) −
    ω_a`` (one dispersion solve of all components) and ``G' = 1 + u₀ dk/dω``
    (:func:`_slopes`: the central difference the Jacobian needs at the root
    anyway, in the same solve) polish them until
    ``|G| ≤ _ROOT_RTOL ω_a`` for every component of that solve, or until every
    step is below ``_LINEAR_STEP ω``: that last step is taken on the tangent
    (``k`` moved by ``k'Δω``; the residual left is ``½G''Δω²``, about 1e-22
    of ``ω_a``).  Returns ``(ω, k, status, dk/dω, interpolant or None)``.  ``None`` where
    this does not apply
    (a node without a wave, the nodes' ``ω_a`` not increasing or not covering
    the measured ones, the polish not converged): the caller brackets the
    roots instead.
    """
    est = _uniform_roots(omega_abs, u0, g, depth)
    if not np.all(np.isfinite(est)):
        return None                       # near blocking: bracket on (0, ω*]
    lo = float(est.min()) / _GRID_MARGIN
    hi = float(est.max()) * _GRID_MARGIN
    if u0 < 0:
        lo = max(lo, float(omega_abs.min()))    # ω = ω_a − u₀k > ω_a
    else:
        hi = float(omega_abs.max())             # ω < ω_a: the top is covered
    if not hi > lo:
        return None
    found = _interpolant_nodes(lo, hi, u0, profile, g, depth)
    if found is None:
        return None                       # a critical layer or no wave among the nodes
    if u0 > 0 and np.all(np.diff(found[3]) > 0) and found[3][0] > omega_abs.min():
        # a following current that weakens with depth: the long waves' roots lie above
        # the uniform current's, so the nodes start below them; widened once
        lo *= float(omega_abs.min() / found[3][0]) / _GRID_MARGIN
        found = _interpolant_nodes(lo, hi, u0, profile, g, depth)
        if found is None:
            return None
    x, nodes, k_nodes, wa_nodes = found
    if not (np.all(np.diff(wa_nodes) > 0) and wa_nodes[0] <= omega_abs.min()
            and wa_nodes[-1] >= omega_abs.max()):
        return None
    coef = _chebyshev_coefficients(k_nodes / no_current_wavenumber(nodes, g, depth))
    dcoef = np.polynomial.chebyshev.chebder(coef) * (2.0 / (x[-1] - x[0]))
    mid, half = 0.5 * (x[0] + x[-1]), 0.5 * (x[-1] - x[0])

    def on_interpolant(lk):
        """``(ω, k̃, dω/d ln k₀, dk̃/d ln k₀)`` at ``ln k₀`` on the interpolant ``k̃ = k₀ r̃``."""
        k0 = np.exp(lk)
        w = np.sqrt(g * k0 * (1.0 if depth is None else np.tanh(k0 * depth)))
        t = (lk - mid) / half
        r = clenshaw(coef, t)
        return w, k0 * r, w / phase_to_group_ratio(k0, depth), k0 * (r + clenshaw(dcoef, t))

    # start: the tabulated inverse, then Newton in ln k₀ on ω + u₀k̃ = ω_a
    lk = np.interp(omega_abs, wa_nodes, x)
    converged = False
    for _ in range(30):
        w, kt, dw, dkt = on_interpolant(lk)
        dwa = dw + u0 * dkt                       # dω_a/d ln k₀
        if not np.all(dwa > 0):
            return None
        step = (w + u0 * kt - omega_abs) / dwa
        lk = np.clip(lk - step, x[0], x[-1])
        if np.all(np.abs(step) <= 2e-15):
            converged = True
            break
    if converged and abs(coef[-1]) + abs(coef[-2]) <= _INTERPOLANT_RTOL:
        w, kt, dw, dkt = on_interpolant(lk)
        found = InterpolatedDispersion(coef, float(x[0]), float(x[-1]), float(lo), float(hi),
                                       float(g), depth)
        return w, kt, np.zeros(w.size, dtype=np.int8), dkt / dw, found
    w = np.clip(np.sqrt(g * np.exp(lk) * (1.0 if depth is None else np.tanh(np.exp(lk) * depth))),
                lo, hi)
    # polish on the dispersion solve: k of every component in one solve, dk/dω by the
    # central difference that the Jacobian takes anyway, Newton steps with it
    for _ in range(_POLISH_STEPS):
        k, st, dk = _slopes(w, profile, g, depth)
        if np.any(st != 0):
            return None
        dwa = 1.0 + u0 * dk
        if not np.all(np.isfinite(dk) & (dwa > 0)):
            return None
        resid = w + u0 * k - omega_abs
        step = resid / dwa
        if np.all(np.abs(resid) <= _ROOT_RTOL * omega_abs):
            return w, k, np.zeros(w.size, dtype=np.int8), dk, None
        if np.all(np.abs(step) <= _LINEAR_STEP * w):
            # the last step to the root, on the tangent: k and dk/dω move by
            # k'Δω and k''Δω, of relative size |Δω/ω| ≤ _LINEAR_STEP (below the
            # central difference's round-off); the residual left is ½ G''Δω²
            return w - step, k - dk * step, np.zeros(w.size, dtype=np.int8), dk, None
        w = w - step
        if not np.all((w > 0) & np.isfinite(w)):
            return None
    return None


def _solve_bracketed(omega_abs: NDArray, u0: float, profile: Profile, g: float,
                     depth: float | None):
    """:func:`_solve_intrinsic` by Illinois false position on the bracket, vectorised.

    ``(0, ω_a]`` on a following current, ``(0, ω*]`` below the blocking
    frequency (:func:`blocking_frequency`) on an opposing one; each iteration
    one dispersion solve of the components not yet converged.
    """
    n = omega_abs.size
    omega = np.full(n, np.nan)
    k_root = np.full(n, np.nan)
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
        fx, kx, stx = G(x)
        nan = ~np.isfinite(fx)
        if nan.any():  # a critical layer inside the bracket: try its midpoint
            x = np.where(nan, 0.5 * (a + b), x)
            fx, kx, stx = G(x)
        failed = ~np.isfinite(fx)
        status[idx[failed]] = np.where(stx[failed] == 2, 2, 3)
        done = ~failed & ((np.abs(fx) <= _ROOT_RTOL * omega_abs[idx])
                          | (b - a <= _ROOT_RTOL * b))
        omega[idx[done]], k_root[idx[done]] = x[done], kx[done]
        left = fx < 0
        a, b = np.where(left, x, a), np.where(left, b, x)
        fa, fb = (np.where(left, fx, np.where(side == 1, 0.5 * fa, fa)),
                  np.where(left, np.where(side == -1, 0.5 * fb, fb), fx))
        side = np.where(left, -1, 1).astype(np.int8)
        keep = ~(done | failed)
        idx, a, b, fa, fb, side = idx[keep], a[keep], b[keep], fa[keep], fb[keep], side[keep]
    status[idx] = 3  # not converged (never seen; reported, not kept)
    # k of each root is that of its last iterate's solve
    status = np.where((status == 0) & ~np.isfinite(k_root), 3, status)
    omega = np.where(status == 0, omega, np.nan)
    return omega, np.where(status == 0, k_root, np.nan), status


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


def _towards_roots(omega_abs: NDArray, theta: NDArray, current: VectorProfile, g: float,
                   depth: float | None):
    r"""Intrinsic roots of components that each travel their own way, all solves shared.

    ``G(ω) = ω + u₀(θ) k(ω, θ) − ω_a`` with ``k`` from
    :func:`~estuarywaves.physics.dispersion.solve_towards` (every component on
    its own direction, one vectorised solve per step), by the secant method
    from the first-branch root of the uniform current ``u₀(θ)``
    (:func:`_uniform_roots`) and its closed-form Newton step; converged when
    ``|G| ≤ 10⁻¹³ ω_a`` or the step is below ``10⁻¹³ ω``.  ``k`` is that of the
    last iterate's dispersion solve (the finer grid, without the Richardson
    estimate), and the Jacobian ``1 + u₀ dk/dω`` a central difference (one more
    solve of ``ω ± δω``).  Returns ``(ω, k, u₀, jac, done)``;
    components not ``done`` (no uniform-current root, a critical layer, no
    convergence, or a root on the second branch) are left to the bracketed
    solve of their direction.
    """
    eng = to_surface_frame(current)
    c, s = np.cos(theta), np.sin(theta)
    u0 = (c * float(current.u_x.U(np.array(0.0))) + s * float(current.u_y.U(np.array(0.0))))
    n = omega_abs.size

    def k_of(w, sel):
        # k of the finer grid; the mapping does not use the Richardson estimate
        res = dispersion.solve_towards(w, theta[sel], eng, g, depth=depth, estimate_error=False)
        return np.where(res.converged & ~res.critical, res.k, np.nan)

    w0 = _uniform_roots(omega_abs, u0, g, depth)
    active = np.flatnonzero(np.isfinite(w0))
    omega = np.full(n, np.nan)
    k = np.full(n, np.nan)
    if active.size == 0:
        return omega, k, u0, omega.copy(), np.zeros(n, bool)
    a = w0[active]
    fa = a + u0[active] * k_of(a, active) - omega_abs[active]
    k_u = no_current_wavenumber(a, g, depth)
    slope = 1.0 + u0[active] * phase_to_group_ratio(k_u, depth) * k_u / a
    b = a - fa / slope
    for _ in range(_MAX_ITER):
        good = np.isfinite(fa) & np.isfinite(b) & (b > 0)
        idx, a, fa, b = active[good], a[good], fa[good], b[good]
        if idx.size == 0:
            break
        kb = k_of(b, idx)
        fb = b + u0[idx] * kb - omega_abs[idx]
        done = np.isfinite(fb) & ((np.abs(fb) <= _ROOT_RTOL * omega_abs[idx])
                                  | (np.abs(b - a) <= _ROOT_RTOL * b))
        omega[idx[done]], k[idx[done]] = b[done], kb[done]
        keep = ~done & np.isfinite(fb) & (fb != fa)
        nxt = b[keep] - fb[keep] * (b[keep] - a[keep]) / (fb[keep] - fa[keep])
        active, a, fa, b = idx[keep], b[keep], fb[keep], nxt
    found = np.flatnonzero(np.isfinite(omega))
    jac = np.full(n, np.nan)
    if found.size:
        w = omega[found]
        h = _DERIVATIVE_STEP * w
        kp, km = np.split(k_of(np.concatenate([w + h, w - h]), np.tile(found, 2)), 2)
        jac[found] = 1.0 + u0[found] * (kp - km) / (2.0 * h)
    done = np.isfinite(k) & (jac > 0)
    return omega, k, u0, jac, done


def _per_direction(freq: NDArray, current, theta, g: float, depth: float | None, *,
                   absolute: bool):
    """Both frames of every component, direction by direction.

    ``freq`` are absolute frequencies (``absolute``: the intrinsic ones are
    solved for) or intrinsic ones.  Returns ``(θ, ω, k, k̂·U₀, status, dω_a/dω,
    dispersion)``, the last the :class:`InterpolatedDispersion` of a single direction
    (None for several, or where the roots were not found on an interpolant);
    a component whose Jacobian is not positive is blocked (status 1).  Absolute
    frequencies on more than :data:`_SHARED_DIRECTIONS` directions of a vector
    current are first solved together (:func:`_towards_roots`); the components
    that leave, and the other cases, are solved direction by direction.
    """
    th, groups = _directions(current, theta, freq.size)
    omega = np.full(freq.size, np.nan)
    k = np.full(freq.size, np.nan)
    u_along = np.zeros(freq.size)
    status = np.zeros(freq.size, dtype=np.int8)
    jac = np.full(freq.size, np.nan)
    found = []
    if (absolute and not _BRACKETED_ONLY and isinstance(current, VectorProfile)
            and len(groups) > _SHARED_DIRECTIONS):
        w, kk, uu, jj, done = _towards_roots(freq, th, current, g, depth)
        omega[done], k[done], u_along[done], jac[done] = w[done], kk[done], uu[done], jj[done]
        groups = [(sel[~done[sel]], along) for sel, along in groups]
        groups = [(sel, along) for sel, along in groups if sel.size]
    for sel, along in groups:
        u0 = float(along.U(np.array(0.0)))
        engine = to_surface_frame(along)
        dk = None
        if absolute:
            w, kk, st, dk, interp = _solve_intrinsic(freq[sel], u0, engine, g, depth)
            found.append(interp)
        else:
            w = freq[sel]
            kk, st = _wavenumbers(w, engine, g, depth)
        ok = st == 0
        jj = np.full(sel.size, np.nan)
        if ok.any():
            jj[ok] = 1.0 + u0 * (dk[ok] if dk is not None else
                                 _dk_domega(w[ok], engine, g, depth))
        st = np.where(ok & ~(jj > 0), 1, st)
        omega[sel], k[sel], status[sel], jac[sel], u_along[sel] = w, kk, st, jj, u0
    return th, omega, k, u_along, status, jac, found[0] if len(found) == 1 else None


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
    th, omega, k, u_along, status, jac, interp = _per_direction(om_a, current, theta, g,
                                                                depth, absolute=True)
    blocked = status != 0
    omega = np.where(blocked, np.nan, omega)
    k = np.where(blocked, np.nan, k)
    dens = np.where(blocked, 0.0, dens_a * np.where(blocked, 0.0, jac))
    return FrameSpectrum(
        omega=omega, density=dens, omega_abs=np.where(blocked, np.nan, om_a),
        density_abs=np.where(blocked, 0.0, dens_a), k=k, doppler=k * u_along, theta=th,
        surface_current=u_along, blocked=blocked, reason=_REASONS[status],
        blocked_fraction=_blocked_share(om_a, dens_a, blocked, th),
        dispersion=interp if theta is None else None,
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
    th, _, k, u_along, status, jac, _ = _per_direction(om, current, theta, g, depth,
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


# --- the mappings of one prediction: its Earth-frame current, its peak, its notes, its spread

#: ``|k_p U(0)/ω_p|`` above which a row of an Earth-frame sea state carries a note.
DOPPLER_NOTE = 0.1

#: Directions on which a short-crested Earth-frame spectrum is mapped (uniform on 2π).
SPREAD_MAP_DIRECTIONS = 24

#: Most frequencies of a mapped short-crested spectrum's common grid.
MAX_SPREAD_GRID = 2048

#: Fewest unblocked components a mapped spectrum needs to be analysed.
MIN_MAPPED_COMPONENTS = 8


def earth_current(profile: Profile, u0: float) -> Profile:
    """The Earth-frame current of a surface-frame profile whose surface value is ``u0``."""
    return ShiftedProfile(profile, float(u0))


def earth_vector(vec_extrapolation) -> VectorProfile:
    """The Earth-frame vector current of a :class:`VectorExtrapolation`."""
    p = vec_extrapolation.profile
    u0 = vec_extrapolation.surface_current
    return vector(ShiftedProfile(p.u_x, float(u0[0])), ShiftedProfile(p.u_y, float(u0[1])))


def uniform_vector(u0: NDArray) -> VectorProfile:
    """A depth-uniform Earth-frame vector current ``(u_east, u_north)``."""
    return vector(ShiftedProfile(uniform(), float(u0[0])), ShiftedProfile(uniform(), float(u0[1])))


def peak(omega: NDArray, density: NDArray, profile: Profile, u0: float, g: float,
         depth: float | None) -> tuple[float, float, float]:
    """``(k_p U(0)/ω_p, T_p intrinsic, T_p absolute)`` at the largest density."""
    wp = float(omega[int(np.argmax(density))])
    kp = float(dispersion.wavenumber(np.array([wp]), profile, g, depth)[0])
    return kp * u0 / wp, 2 * np.pi / wp, 2 * np.pi / (wp + kp * u0)


def frame_notes(doppler_peak: float, blocked_share: float, frame: str) -> list[str]:
    """Validity notes of the frame mapping (Doppler shift, blocked variance)."""
    notes = []
    if frame == "earth" and abs(doppler_peak) > DOPPLER_NOTE:
        notes.append(f"Doppler shift at the peak k_p U(0)/omega_p = {doppler_peak:+.2f}: "
                     "the frame of the spectrum matters")
    if blocked_share > BLOCKED_LIMIT:
        notes.append(f"blocked share {blocked_share:.1%} of the measured variance exceeds "
                     f"{BLOCKED_LIMIT:.0%}: waves blocked by the opposing current; "
                     "not a valid prediction")
    elif blocked_share >= 1e-3:
        notes.append(f"{blocked_share:.1%} of the measured variance is blocked by the current "
                     "and omitted")
    return notes


def earth_fixed(sea: SeaState, doppler: NDArray) -> SeaState:
    """``sea`` as recorded at a point fixed in the Earth frame: ``ω → ω + k·U(0)``.

    ``doppler`` is ``k_i k̂_i·U(0)`` per component (rad/s); the kernels stay those
    of the intrinsic frequencies.  Raises ``ValueError`` if a component's absolute
    frequency is not positive.
    """
    omega_abs = sea.omega + np.asarray(doppler, dtype=float)
    if not np.all(omega_abs > 0):
        raise ValueError("a component's absolute frequency omega + k.U(0) is not positive "
                         "(a wave carried backwards by the current)")
    return replace(sea, omega=omega_abs)


def intrinsic_spread(omega_abs: NDArray, density_abs: NDArray, theta: NDArray,
                     spread_abs: NDArray, earth: Profile | VectorProfile, g: float = 9.81,
                     depth: float | None = None
                     ) -> tuple[NDArray, NDArray, NDArray, float]:
    r"""A short-crested Earth-frame spectrum in the engine's frame: ``(ω, S, D, share)``.

    Parameters
    ----------
    omega_abs : ndarray, shape (M,)
        Absolute angular frequencies ``ω_a`` (rad/s), increasing.
    density_abs : ndarray, shape (M,)
        ``S_a(ω_a)``, m²·s.
    theta : ndarray, shape (L,)
        The spread's direction grid (radians from +x, uniform on 2π).
    spread_abs : ndarray, shape (M, L)
        ``D(θ; ω_a)`` at every measured frequency (1/rad).
    earth : Profile or VectorProfile
        The Earth-frame current.
    g : float
    depth : float or None

    Returns
    -------
    (grid, total, distribution, share)
        The common intrinsic grid ``ω`` (rad/s, shape (K,)), ``S(ω)`` (shape (K,)),
        ``D(θ; ω)`` (shape (K, L)) and the blocked share of the variance.

    Notes
    -----
    The mapping of every ``ω_a`` (its intrinsic ``ω`` and Jacobian ``dω_a/dω``)
    depends on the direction only through the current along it: it is computed
    by :func:`intrinsic_spectrum` on ``SPREAD_MAP_DIRECTIONS`` directions (those
    within one of a direction with more than 10⁻⁴ of the largest density) and
    interpolated linearly in ``θ`` onto the spread's own direction grid, where
    the measured ``D(θ; ω_a)`` is kept as it is (directions outside the mapped
    ones carry less than 10⁻⁴ of the peak and give their share to the others).
    A direction next to a blocked one is blocked.
    ``S(ω, θ) = S_a(ω_a) D(θ; ω_a) dω_a/dω`` of every direction is interpolated
    (linearly, 0 outside its range) on a common intrinsic grid, the union of the
    mapped frequencies (thinned to at most ``MAX_SPREAD_GRID``; without a current
    the measured grid, and the mapping the identity); then
    ``S(ω) = Σ S(ω, θ) Δθ`` and ``D(θ; ω) = S(ω, θ)/S(ω)``.

    Raises
    ------
    ValueError
        Fewer than ``MIN_MAPPED_COMPONENTS`` components have a wave on the current.
    """
    n = SPREAD_MAP_DIRECTIONS
    dth = 2 * np.pi / n
    th = np.arange(n) * dth
    thf = np.asarray(theta, dtype=float)
    dthf = 2 * np.pi / thf.size
    dfine = spread_abs                                                    # (nω, nθ)
    coarse = np.array([np.interp(th, thf, row, period=2 * np.pi) for row in dfine])
    e = density_abs[:, None] * coarse
    used = e.max(axis=0) > 1e-4 * e.max()
    used = used | np.roll(used, 1) | np.roll(used, -1)
    idx = np.flatnonzero(used)
    fs = intrinsic_spectrum(np.repeat(omega_abs, idx.size), np.ones(omega_abs.size
                            * idx.size), as_vector(earth),
                            theta=np.tile(th[idx], omega_abs.size), g=g, depth=depth)
    w_c = fs.omega.reshape(omega_abs.size, idx.size)                    # NaN where blocked
    jac_c = fs.density.reshape(omega_abs.size, idx.size)                # dω_a/dω
    pos = np.full(n, -1)
    pos[idx] = np.arange(idx.size)
    j0 = np.floor(thf / dth + 1e-12).astype(int) % n
    j1 = (j0 + 1) % n
    frac = (thf - j0 * dth) / dth
    inside = used[j0] & used[j1]
    cols = np.flatnonzero(inside)
    a, b, f = pos[j0[cols]], pos[j1[cols]], frac[cols][None, :]
    same = w_c[:, a] == w_c[:, b]  # the same current along both (e.g. none): exact
    w = np.where(same, w_c[:, a], (1 - f) * w_c[:, a] + f * w_c[:, b])
    jac = np.where(same & (jac_c[:, a] == jac_c[:, b]), jac_c[:, a],
                   (1 - f) * jac_c[:, a] + f * jac_c[:, b])
    d = dfine[:, cols]
    d = d / np.maximum(d.sum(axis=1, keepdims=True) * dthf, np.finfo(float).tiny)
    weights = _quadrature_weights(np.asarray(omega_abs, dtype=float))
    var = density_abs[:, None] * d * weights[:, None] * dthf
    blocked = ~np.isfinite(w)
    share = float(var[blocked].sum() / var.sum()) if var.sum() > 0 else 0.0
    s = np.where(blocked, 0.0, density_abs[:, None] * d * np.where(blocked, 0.0, jac))
    if (~blocked).sum() < MIN_MAPPED_COMPONENTS:
        raise ValueError(f"short-crested spectrum blocked by the current: blocked share "
                         f"{share:.0%}")
    grid = np.unique(w[~blocked])
    if grid.size > MAX_SPREAD_GRID:
        grid = np.unique(np.concatenate([grid[:: grid.size // MAX_SPREAD_GRID + 1],
                                         grid[-1:]]))
    on_grid = np.zeros((grid.size, thf.size))
    for c, col in enumerate(cols):
        ok = ~blocked[:, c]
        if ok.sum() >= 2:
            order = np.argsort(w[ok, c])
            on_grid[:, col] = np.interp(grid, w[ok, c][order], s[ok, c][order], left=0.0,
                                        right=0.0)
    total = on_grid.sum(axis=1) * dthf
    with np.errstate(invalid="ignore", divide="ignore"):
        dist = np.where(total[:, None] > 0, on_grid / total[:, None], 1.0 / (2 * np.pi))
    return grid, total, dist, share
