r"""Measured current profiles: a smooth fit of samples ``u(z_i)`` and its departures from them.

:func:`sampled` fits the samples by a shape-preserving C² piecewise quintic
(``"monotone"``), a quintic spline (``"spline"``) or a least-squares polynomial
(``"polynomial"``), and continues the fit below the deepest sample ``z_b`` by a
tail whose shear decays over the length ``ℓ``; with ``s = z_b − z ≥ 0`` and
``c = U''(z_b) − U'(z_b)/ℓ``

.. math::

    U'(z)  &= (U'(z_b) − c s)\, e^{−s/ℓ}, \\
    U''(z) &= (c + (U'(z_b) − c s)/ℓ)\, e^{−s/ℓ}, \\
    U(z)   &= U(z_b) − U'(z_b)\, ℓ (1 − e^{−s/ℓ}) + c\,(ℓ² − ℓ (s + ℓ) e^{−s/ℓ}).

The monotone fit is, on ``[z_i, z_{i+1}]`` with ``h = z_{i+1} − z_i``,
``t = (z − z_i)/h`` and ``Δ = y_{i+1} − y_i``, the quintic Hermite interpolant
``Σ_m c_m t^m`` of values ``y``, slopes ``d`` and curvatures ``q``
(:func:`_hermite_quintic`), whose slopes and curvatures are reduced where it
leaves the range of its two samples (:func:`_shape_preserving`).

:class:`FitReport` measures how far a fit departs from its samples (between
samples, at the samples, above the shallowest one and in the tail) against the
tolerance ``overshoot · (max u − min u)``; :func:`departures` and
:func:`warn_departures` state them (:class:`ProfileFitWarning`).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray
from scipy import interpolate

from estuarywaves.physics.profiles.analytic import Profile
from estuarywaves.physics.profiles.structure import derived, profile_chain
from estuarywaves.physics.profiles.surface_frame import to_surface_frame
from estuarywaves.runtime.errors import EstuaryWavesWarning

__all__ = [
    "SampledProfile",
    "ProfileFitWarning",
    "FitReport",
    "DEFAULT_OVERSHOOT",
    "sampled",
    "combine_sampled",
    "departures",
    "warn_departures",
]


#: Default tolerance of a sampled fit, as a fraction of the samples' range ``max u − min u``.
DEFAULT_OVERSHOOT = 0.02

#: Points per sample interval at which a fit is checked against its samples.
CHECK_POINTS = 64


class ProfileFitWarning(EstuaryWavesWarning):
    """A fitted or continued sampled profile departs from its samples by more than the tolerance."""


@dataclass(frozen=True)
class FitReport:
    """How far a sampled fit departs from its samples (units of ``u``; depths in ``z`` units).

    Attributes
    ----------
    tolerance : float
        ``overshoot · (max u − min u)``: the documented tolerance.
    between_excess, between_z : float
        Largest distance by which the fit leaves the range of the two samples
        around it, ``[min(u_i, u_{i+1}), max(u_i, u_{i+1})]``, and where (0 if never).
    max_residual, residual_z : float
        Largest ``|U(z_i) − u_i|`` at a sample, and where.
    above_excess, above_z : float
        Largest distance outside ``[min u, max u]`` between the shallowest sample
        and ``z = 0`` (the continuation to the surface), and where.
    tail_excess : float
        Largest distance outside ``[min u, max u]`` below the deepest sample
        (exact: the tail's extremes are in closed form).
    taper_requested : float
        The taper length asked for; ``SampledProfile.taper`` may be shorter
        (see :class:`SampledProfile`).
    limited_nodes : int
        Samples at which the shape-preserving fit reduced the slope/curvature.
    """

    tolerance: float
    between_excess: float
    between_z: float
    max_residual: float
    residual_z: float
    above_excess: float
    above_z: float
    tail_excess: float
    taper_requested: float
    limited_nodes: int = 0

    def problems(self, residual_allowed: float) -> list[str]:
        """Human-readable departures larger than the tolerance (empty when none)."""
        out = []
        if self.between_excess > self.tolerance:
            out.append(
                f"between samples the fit leaves the range of its neighbouring samples by "
                f"{self.between_excess:.3g} at z = {self.between_z:.3g}"
            )
        if self.max_residual > max(self.tolerance, residual_allowed):
            out.append(
                f"the fit misses a sample by {self.max_residual:.3g} at z = {self.residual_z:.3g}"
            )
        if self.above_excess > self.tolerance:
            out.append(
                f"above the shallowest sample the continuation leaves the samples' range by "
                f"{self.above_excess:.3g} at z = {self.above_z:.3g}"
            )
        if self.tail_excess > self.tolerance:
            out.append(
                f"below the deepest sample the tail leaves the samples' range by "
                f"{self.tail_excess:.3g}"
            )
        return out


def _tail_range(u_b: float, du_b: float, d2u_b: float, ell: float) -> tuple[float, float]:
    """Exact ``(min U, max U)`` of the tail below the deepest sample.

    With ``x = s/ℓ`` the tail is ``U = u_b + ℓ[−U'_b(1 − e^{−x}) + (U''_b ℓ − U'_b)
    (1 − (1 + x) e^{−x})]``; its extremes are at ``x = 0``, at ``x → ∞``
    (``u_b + ℓ(U''_b ℓ − 2U'_b)``) and at ``x* = U'_b/(U''_b ℓ − U'_b)`` when positive.
    """
    a = d2u_b * ell - du_b
    vals = [u_b, u_b + ell * (d2u_b * ell - 2.0 * du_b)]
    if a != 0.0:
        xs = du_b / a
        if xs > 0:
            vals.append(u_b + ell * (-du_b * (1.0 - np.exp(-xs)) + a * (1.0 - (1.0 + xs)
                                                                        * np.exp(-xs))))
    return min(vals), max(vals)


@dataclass(frozen=True, eq=False)
class SampledProfile(Profile):
    """A measured profile represented by a smooth fit of its samples.

    Build it with :func:`sampled`.  Between the deepest sample ``z_b`` and the
    surface ``U`` is the fit.  Below ``z_b`` the shear decays exponentially over
    the length ``ℓ = taper`` so that ``U``, ``U'`` and ``U''`` stay continuous
    and the current becomes uniform at depth; with ``s = z_b − z ≥ 0`` and
    ``c = U''(z_b) − U'(z_b)/ℓ``::

        U'(z)  = (U'(z_b) − c s) e^{−s/ℓ}
        U''(z) = (c + (U'(z_b) − c s)/ℓ) e^{−s/ℓ}
        U(z)   = U(z_b) − U'(z_b) ℓ (1 − e^{−s/ℓ}) + c (ℓ² − ℓ (s + ℓ) e^{−s/ℓ})

    The tail is bounded: its extremes are known in closed form
    (:func:`_tail_range`), and :func:`sampled` shortens ``ℓ`` (halving it from
    the requested value) until the tail stays within the samples' range
    ``[min u, max u]`` widened by the fit's tolerance.  As ``ℓ → 0`` the tail's
    excursion vanishes like ``ℓ |U'(z_b)|``, so this always ends.

    ``z_min`` is the level ``z_b − 40 ℓ`` below which the profile is uniform
    to round-off.  ``report`` (:class:`FitReport`) says how far the fit departs
    from the samples.
    """

    z: NDArray[np.float64]
    u: NDArray[np.float64]
    method: str
    degree: int
    smoothing: float
    _fit: object = field(repr=False, compare=False)
    taper: float = 1.0
    report: FitReport | None = field(default=None, repr=False, compare=False)

    @property
    def z_bottom(self) -> float:
        """Deepest sample ``z_b``."""
        return float(self.z[0])

    @property
    def z_min(self) -> float:  # type: ignore[override]
        return self.z_bottom - 40.0 * self.taper

    def _fitted(self, z: NDArray, nu: int) -> NDArray[np.float64]:
        if self.method == "polynomial":
            return self._polynomial_values(np.asarray(z, dtype=float), nu)
        return np.asarray(self._fit(z, nu=nu), dtype=float)  # type: ignore[operator]

    def _polynomial_values(self, z: NDArray, nu: int) -> NDArray[np.float64]:
        """Derivative ``nu`` of the fitted polynomial at ``z``: the values of
        ``Polynomial.__call__`` (:func:`_polynomial_horner`), any shape."""
        coef, off, scl = self._polynomial(nu)
        flat = np.ascontiguousarray(z, dtype=float).ravel()
        return _polynomial_horner(coef, off, scl, flat).reshape(z.shape)

    def _polynomial(self, nu: int) -> tuple[NDArray[np.float64], float, float]:
        """The fitted polynomial's derivative ``nu`` (0, 1 or 2), formed once: its
        coefficients and the domain-to-window map ``x = off + scl z`` of
        ``Polynomial.__call__``."""
        cached = self.__dict__.get("_polynomial_cache")
        if cached is None:
            fit = self._fit
            cached = []
            for poly in (fit, fit.deriv(1), fit.deriv(2)):  # type: ignore[attr-defined]
                off, scl = np.polynomial.polyutils.mapparms(poly.domain, poly.window)
                cached.append((np.asarray(poly.coef, dtype=float), float(off), float(scl)))
            object.__setattr__(self, "_polynomial_cache", tuple(cached))
        return cached[nu]

    def _tail_constants(self) -> tuple[float, float, float]:
        cached = self.__dict__.get("_tail_cache")
        if cached is None:
            zb_arr = np.array(self.z_bottom)
            cached = (
                float(self._fitted(zb_arr, 0)),
                float(self._fitted(zb_arr, 1)),
                float(self._fitted(zb_arr, 2)),
            )
            object.__setattr__(self, "_tail_cache", cached)
        return cached

    def _tail(self, sd: NDArray, nu: int) -> NDArray[np.float64]:
        """Derivative ``nu`` of the exponential tail at ``sd = z_b − z > 0`` below the samples."""
        ell = self.taper
        u_b, du_b, d2u_b = self._tail_constants()
        c = d2u_b - du_b / ell
        decay = np.exp(-sd / ell)
        if nu == 0:
            return u_b - du_b * ell * (1.0 - decay) + c * (ell**2 - ell * (sd + ell) * decay)
        if nu == 1:
            return (du_b - c * sd) * decay
        return (c + (du_b - c * sd) / ell) * decay

    def _eval(self, z: ArrayLike, nu: int) -> NDArray[np.float64]:
        z = np.asarray(z, dtype=float)
        zb = self.z_bottom
        out = self._fitted(np.maximum(z, zb), nu)
        below = z < zb
        if np.any(below):
            out = np.array(out, dtype=float, copy=True)
            out[below] = self._tail(zb - z[below], nu)
        return out

    def derivatives(self, z: ArrayLike) -> tuple[NDArray, NDArray, NDArray]:
        """``(U, U', U'')`` at ``z``: in one pass for a piecewise-polynomial fit on
        ascending breakpoints (:func:`_ppoly_derivatives`: the values of
        ``PPoly.__call__``), compiled for a polynomial fit, else by the three methods."""
        fit = self._fit
        z = np.asarray(z, dtype=float)
        zb = self.z_bottom
        if self.method == "polynomial":
            top = np.maximum(z, zb)
            out = [self._polynomial_values(top, nu) for nu in range(3)]
        elif (isinstance(fit, interpolate.PPoly) and fit.c.ndim == 2 and fit.extrapolate
              and fit.c.shape[0] >= 3 and fit.x[-1] > fit.x[0]):
            # column by column (Fortran order): a grid's levels ascend down its columns, and
            # the interval search starts from the last interval found
            values = _ppoly_derivatives(fit.c, fit.x, np.maximum(z, zb).ravel(order="F"))
            out = [v.reshape(z.shape, order="F") for v in values]
        else:
            return self.U(z), self.dU(z), self.d2U(z)
        below = z < zb
        if np.any(below):
            sd = zb - z[below]
            for nu in range(3):
                out[nu][below] = self._tail(sd, nu)
        return out[0], out[1], out[2]

    def U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 0)

    def dU(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 1)

    def d2U(self, z: ArrayLike) -> NDArray[np.float64]:  # noqa: N802
        return self._eval(z, 2)

    @property
    def is_linear(self) -> bool:
        return derived(self, ("is_linear",), self._is_linear)

    def _is_linear(self) -> bool:
        zz = np.linspace(self.z_min, 0.0, 201)
        scale = max(np.max(np.abs(self.dU(zz))), 1e-300) / max(abs(self.z_min), 1e-300)
        return bool(np.max(np.abs(self.d2U(zz))) <= 1e-12 * scale)


@njit(nogil=True, cache=True, error_model="numpy")
def _polynomial_horner(c, off, scl, z):  # pragma: no cover - compiled
    """``Polynomial.__call__`` of the coefficients ``c`` (lowest degree first) with the
    domain-to-window map ``x = off + scl z`` at ``z`` (1-D): the operations of
    ``numpy.polynomial.polynomial.polyval`` in the same order, so the same values."""
    n = c.size
    out = np.empty(z.size)
    for p in range(z.size):
        x = off + scl * z[p]
        v = c[n - 1] + x * 0.0
        for i in range(2, n + 1):
            v = c[n - i] + v * x
        out[p] = v
    return out


@njit(nogil=True, cache=True, error_model="numpy")
def _ppoly_derivatives(c, x, z):  # pragma: no cover - compiled
    """Values and first two derivatives of the piecewise polynomial ``(c, x)`` of
    ``scipy.interpolate.PPoly`` at ``z`` (extrapolated with the end pieces; NaN at NaN).

    The interval search (from the last interval found, closed on the right at
    the end) and the sums are those of PPoly's own evaluation, term by term, so
    the three values are those of ``PPoly.__call__(z, nu)``, ``nu = 0, 1, 2``.
    """
    order = c.shape[0]
    nx = x.size
    out = np.empty((3, z.size))
    interval = 0
    a = x[0]
    b = x[nx - 1]
    for p in range(z.size):
        zp = z[p]
        if not (a <= zp <= b):
            if zp < a:
                i = 0
            elif zp > b:
                i = nx - 2
            else:
                out[0, p] = np.nan
                out[1, p] = np.nan
                out[2, p] = np.nan
                continue
        elif zp == b:
            i = nx - 2
        else:
            if zp >= x[interval]:
                low = interval
                high = nx - 2
            else:
                low = 0
                high = interval
            if zp < x[low + 1]:
                high = low
            while low < high:
                mid = (high + low) // 2
                if zp < x[mid]:
                    high = mid
                elif zp >= x[mid + 1]:
                    low = mid + 1
                else:
                    low = mid
                    break
            i = low
        interval = i
        s = zp - x[i]
        for nu in range(3):
            res = 0.0
            power = 1.0
            for kp in range(order):
                if kp < nu:
                    continue
                prefactor = 1.0
                for q in range(kp, kp - nu, -1):
                    prefactor *= q
                res = res + c[order - kp - 1, i] * power * prefactor
                if kp < order - 1:
                    power *= s
            out[nu, p] = res
    return out[0], out[1], out[2]


def _hermite_quintic(
    z: NDArray, y: NDArray, d: NDArray, q: NDArray
) -> interpolate.PPoly:
    """The C² piecewise quintic with values ``y``, slopes ``d`` and curvatures ``q`` at ``z``.

    On ``[z_i, z_{i+1}]`` (``h = z_{i+1} − z_i``, ``t = (z − z_i)/h``,
    ``Δ = y_{i+1} − y_i``) it is ``Σ_m c_m t^m`` with ``c₀ = y_i``,
    ``c₁ = h d_i``, ``c₂ = h² q_i/2`` and
    ``c₃ = 10Δ − 6h d_i − 4h d_{i+1} − 1.5h² q_i + 0.5h² q_{i+1}``,
    ``c₄ = −15Δ + 8h d_i + 7h d_{i+1} + 1.5h² q_i − h² q_{i+1}``,
    ``c₅ = 6Δ − 3h d_i − 3h d_{i+1} − 0.5h² q_i + 0.5h² q_{i+1}``.
    Beyond the end samples the end pieces continue.
    """
    h = np.diff(z)
    dy = np.diff(y)
    d0, d1, q0, q1 = h * d[:-1], h * d[1:], h**2 * q[:-1], h**2 * q[1:]
    c = np.empty((6, h.size))
    c[5] = y[:-1]
    c[4] = d0
    c[3] = 0.5 * q0
    c[2] = 10.0 * dy - 6.0 * d0 - 4.0 * d1 - 1.5 * q0 + 0.5 * q1
    c[1] = -15.0 * dy + 8.0 * d0 + 7.0 * d1 + 1.5 * q0 - q1
    c[0] = 6.0 * dy - 3.0 * d0 - 3.0 * d1 - 0.5 * q0 + 0.5 * q1
    c /= h[None, :] ** np.arange(5, -1, -1)[:, None]
    return interpolate.PPoly(c, z, extrapolate=True)


def _between_excess(fn, z: NDArray, y: NDArray) -> tuple[NDArray, NDArray]:
    """Per interval: how far ``fn`` leaves ``[min(y_i, y_{i+1}), max(y_i, y_{i+1})]``, and where.

    ``fn(z, nu)`` is evaluated at :data:`CHECK_POINTS` points per interval and,
    for a piecewise polynomial, also at the zeros of its derivative (then the
    extremes are exact).
    """
    t = np.linspace(0.0, 1.0, CHECK_POINTS + 1)
    zz = z[:-1, None] + np.diff(z)[:, None] * t[None, :]
    vals = fn(zz, 0)
    extra_z = np.empty(0)
    if isinstance(fn, interpolate.PPoly):
        roots = fn.derivative().roots(extrapolate=False)
        extra_z = roots[np.isfinite(roots) & (roots > z[0]) & (roots < z[-1])]
    lo = np.minimum(y[:-1], y[1:])
    hi = np.maximum(y[:-1], y[1:])
    exc = np.maximum(vals - hi[:, None], lo[:, None] - vals)
    j = np.argmax(exc, axis=1)
    excess = exc[np.arange(z.size - 1), j]
    where = zz[np.arange(z.size - 1), j]
    if extra_z.size:
        iv = np.clip(np.searchsorted(z, extra_z) - 1, 0, z.size - 2)
        ev = fn(extra_z, 0)
        e2 = np.maximum(ev - hi[iv], lo[iv] - ev)
        for i, e, ze in zip(iv, e2, extra_z, strict=True):
            if e > excess[i]:
                excess[i], where[i] = e, ze
    return np.maximum(excess, 0.0), where


def _shape_preserving(
    z: NDArray, y: NDArray, d: NDArray, q: NDArray, tol: float
) -> tuple[interpolate.PPoly, int]:
    """Limit node slopes/curvatures until no interval leaves its samples' range by > ``tol``.

    Starting from the spline's ``(d, q)`` at the samples, for every offending
    interval the curvatures at its two ends are set to 0, then their slopes
    are halved (up to 40 times, then set to 0).  With ``d = q = 0`` at both
    ends a piece is ``y_i + Δ (10t³ − 15t⁴ + 6t⁵)``, monotone between its
    samples, so the loop always ends.  Returns the fit and the number of
    limited samples.
    """
    d, q = d.copy(), q.copy()
    touched = np.zeros(z.size, bool)
    fit = _hermite_quintic(z, y, d, q)
    for it in range(42):
        excess, _ = _between_excess(fit, z, y)
        bad = np.flatnonzero(excess > tol)
        if bad.size == 0:
            break
        nodes = np.unique(np.concatenate([bad, bad + 1]))
        touched[nodes] = True
        q[nodes] = 0.0
        if it >= 1:
            d[nodes] = 0.0 if it >= 41 else 0.5 * d[nodes]
        fit = _hermite_quintic(z, y, d, q)
    return fit, int(touched.sum())


def _checked_samples(
    z: ArrayLike, u: ArrayLike, name: str, overshoot: float
) -> tuple[NDArray, NDArray]:
    """The samples of :func:`sampled` as float arrays, checked and sorted by ``z``.

    Parameters
    ----------
    z, u : array_like, shape (n,)
        Sample depths (``z <= 0``, strictly monotonic) and current.
    name : str
        Name of the velocity variable, used in error messages.
    overshoot : float
        Tolerance fraction; must be finite and ``>= 0``.

    Returns
    -------
    z, u : ndarray, shape (n,)
        The samples in increasing ``z``.

    Raises
    ------
    ValueError
        Wrong shapes, NaN or infinite samples, ``z > 0``, non-monotonic ``z`` or a
        bad ``overshoot``.
    """
    z = np.asarray(z, dtype=float)
    u = np.asarray(u, dtype=float)
    if z.ndim != 1 or u.ndim != 1:
        raise ValueError(
            f"sampled profile: z and {name} must be 1-D, got shapes {z.shape}, {u.shape}"
        )
    if z.shape != u.shape:
        raise ValueError(
            f"sampled profile: z has {z.size} samples but {name} has {u.size}; they must match"
        )
    for label, arr in (("z", z), (name, u)):
        bad = ~np.isfinite(arr)
        if bad.any():
            idx = np.flatnonzero(bad)[:5].tolist()
            raise ValueError(
                f"sampled profile: {label} has {bad.sum()} NaN/inf value(s) at index {idx}; "
                "remove invalid bins before fitting"
            )
    if np.any(z > 0):
        raise ValueError(
            f"sampled profile: z must be <= 0 (upward, surface at 0); max z = {z.max():g}"
        )
    dz = np.diff(z)
    if z.size > 1 and not (np.all(dz > 0) or np.all(dz < 0)):
        raise ValueError("sampled profile: z must be strictly monotonic (no repeats, no reversals)")
    if not (np.isfinite(overshoot) and overshoot >= 0):
        raise ValueError(f"sampled profile: overshoot must be >= 0, got {overshoot!r}")
    order = np.argsort(z)
    z, u = z[order], u[order]
    return z, u


def _fit_samples(
    z: NDArray, u: NDArray, method: str, degree: int | None, smoothing: float, tol: float
) -> tuple[object, int, int]:
    """The fit of :func:`sampled` through sorted samples, before its tail is bounded.

    Parameters
    ----------
    z, u : ndarray, shape (n,)
        Samples in increasing ``z``.
    method : {"monotone", "spline", "polynomial"}
        The fit (see :func:`sampled`).
    degree : int or None
        Spline order or polynomial degree; None for the method's default.
    smoothing : float
        Smoothing factor of a smoothing spline; 0 interpolates.
    tol : float
        Overshoot tolerance of the shape-preserving fit (units of ``u``).

    Returns
    -------
    fit : callable
        ``fit(z)`` (a polynomial, a spline or a :class:`scipy.interpolate.PPoly`).
    degree : int
        The degree used.
    limited : int
        Number of samples whose slope or curvature the shape-preserving fit limited.

    Raises
    ------
    ValueError
        Unknown method, bad spline degree or too few samples.
    """
    limited = 0
    if method == "polynomial":
        deg = 7 if degree is None else int(degree)
        need = deg + 2
        if z.size < need:
            raise ValueError(
                f"sampled profile: a degree-{deg} polynomial needs at least {need} samples, "
                f"got {z.size}; lower `degree` or use method='spline'"
            )
        fit = np.polynomial.Polynomial.fit(z, u, deg)
    elif method in ("spline", "monotone"):
        if method == "monotone" and degree is None:
            k = min(5, z.size - 1)
        else:
            k = 5 if degree is None else int(degree)
            if k not in (3, 5):
                raise ValueError(f"sampled profile: spline degree must be 3 or 5, got {k}")
        need = max(k + 1, 2)
        if z.size < need:
            raise ValueError(
                f"sampled profile: a degree-{k} spline needs at least {need} samples, got {z.size}"
            )
        if smoothing == 0:
            fit = interpolate.make_interp_spline(z, u, k=k)
        else:
            fit = interpolate.UnivariateSpline(z, u, k=k, s=float(smoothing), ext=0)
        deg = k
        if method == "monotone":
            y = np.asarray(fit(z), dtype=float)
            d = np.asarray(fit(z, nu=1), dtype=float)
            q = np.asarray(fit(z, nu=2), dtype=float) if k >= 2 else np.zeros(z.size)
            if smoothing == 0:
                y = u.copy()
            fit, limited = _shape_preserving(z, y, d, q, tol)
    else:
        raise ValueError(
            "sampled profile: method must be 'monotone', 'spline' or 'polynomial', "
            f"got {method!r}"
        )
    return fit, deg, limited


def bounded_taper(
    prof: SampledProfile, u: NDArray, tol: float, ell0: float
) -> tuple[float, float]:
    """The taper length below the deepest sample, halved until the tail stays in range.

    Parameters
    ----------
    prof : SampledProfile
        The fit with the requested taper length ``ell0``.
    u : ndarray, shape (n,)
        The samples' current.
    tol : float
        Tolerance (units of ``u``) on the tail leaving the samples' range.
    ell0 : float
        Requested taper length (units of ``z``).

    Returns
    -------
    ell : float
        The taper length used (``ell0`` halved up to 60 times).
    tail_excess : float
        How far the tail leaves the samples' range, ``>= 0``.
    """
    u_b, du_b, d2u_b = prof._tail_constants()
    lo, hi = min(float(u.min()), u_b), max(float(u.max()), u_b)
    ell = ell0
    for _ in range(60):
        t_lo, t_hi = _tail_range(u_b, du_b, d2u_b, ell)
        if t_lo >= lo - tol and t_hi <= hi + tol:
            break
        ell *= 0.5
    t_lo, t_hi = _tail_range(u_b, du_b, d2u_b, ell)
    tail_excess = max(0.0, float(u.min()) - t_lo, t_hi - float(u.max()))
    return ell, tail_excess


def _fit_report(
    prof: SampledProfile, u: NDArray, tol: float, *, tail_excess: float, ell0: float,
    limited: int,
) -> FitReport:
    """The departures of a sampled fit from its samples.

    Parameters
    ----------
    prof : SampledProfile
        The fit, on samples ``prof.z`` in increasing order, with its smoothing factor.
    u : ndarray, shape (n,)
        The samples' current.
    tol : float
        Tolerance (units of ``u``).
    tail_excess : float
        How far the tail below the deepest sample leaves the samples' range.
    ell0 : float
        Requested taper length.
    limited : int
        Number of samples the shape-preserving fit limited.

    Returns
    -------
    FitReport
        Largest excess between samples, largest residual, excess of the
        continuation to ``z = 0``, with their depths.
    """
    z, smoothing = prof.z, prof.smoothing
    # departures from the samples
    # a smoothing fit is compared with its own values at the samples (its residuals below)
    u_ref = u if smoothing == 0 else prof._fitted(z, 0)
    exc, where = (
        _between_excess(lambda zz, nu: prof._fitted(zz, nu), z, u_ref)
        if z.size > 1 else (np.zeros(1), z[:1])
    )
    ib = int(np.argmax(exc))
    res = np.abs(prof._fitted(z, 0) - u)
    ir = int(np.argmax(res))
    above_excess, above_z = 0.0, 0.0
    if z[-1] < 0:
        za = np.linspace(z[-1], 0.0, 4 * CHECK_POINTS + 1)
        ua = prof._fitted(za, 0)
        ea = np.maximum(ua - float(u.max()), float(u.min()) - ua)
        ia = int(np.argmax(ea))
        above_excess, above_z = max(0.0, float(ea[ia])), float(za[ia])
    return FitReport(
        tolerance=tol,
        between_excess=float(exc[ib]),
        between_z=float(where[ib]),
        max_residual=float(res[ir]),
        residual_z=float(z[ir]),
        above_excess=above_excess,
        above_z=above_z,
        tail_excess=tail_excess,
        taper_requested=ell0,
        limited_nodes=limited,
    )
def sampled(
    z: ArrayLike,
    u: ArrayLike,
    *,
    method: str = "monotone",
    degree: int | None = None,
    smoothing: float = 0.0,
    taper: float | None = None,
    surface_frame: bool = False,
    name: str = "u",
    overshoot: float = DEFAULT_OVERSHOOT,
    warn: bool = True,
    report: bool = True,
) -> SampledProfile:
    """A profile from samples ``u(z)``, with continuous first and second derivatives.

    Parameters
    ----------
    z : array_like, shape (n,)
        Sample depths, ``z <= 0`` (upward coordinate, still surface at 0),
        strictly monotonic (increasing or decreasing).
    u : array_like, shape (n,)
        Current along the wave direction at ``z`` (m/s or nondimensional).
    method : {"monotone", "spline", "polynomial"}
        ``"monotone"`` (default): shape-preserving C² piecewise quintic.  The
        spline of ``"spline"`` (same ``degree`` and ``smoothing``) is written as
        a quintic Hermite interpolant of its values, slopes and curvatures at
        the samples, which reproduces it exactly; on every interval where it
        leaves the range of its two samples by more than the tolerance, the
        curvatures and then the slopes at the interval's ends are reduced
        (:func:`_shape_preserving`).  So on smooth, well-sampled data it is the
        spline (error O(h⁶)), and between two samples it never leaves their
        range by more than ``overshoot·(max u − min u)``.  ``U''`` stays
        continuous; ``U'''`` may jump at samples.  ``"spline"``: a quintic
        spline, interpolating when ``smoothing == 0``
        (``scipy.interpolate.make_interp_spline``, C⁴) or smoothing
        (``scipy.interpolate.UnivariateSpline`` with ``s = smoothing``) for noisy
        data; it can overshoot badly on sparse data.  ``"polynomial"``: a
        least-squares polynomial of ``degree`` (default 7, as the paper) in
        ``z``; it needs at least ``degree + 2`` samples.
    degree : int, optional
        Spline order (default 5; ``"monotone"`` uses ``min(5, n − 1)`` for ``n``
        samples) or polynomial degree (default 7).
    smoothing : float
        Smoothing factor ``s`` of the smoothing spline (sum of squared residuals
        allowed, in units of ``u²``); 0 interpolates.  The penalised fit for
        noisy data (``"monotone"`` and ``"spline"``).
    taper : float, optional
        Length over which the shear decays below the deepest sample (same
        units as ``z``); default: the median sample spacing.  Shortened when
        needed to keep the tail within the tolerance (see :class:`SampledProfile`).
    surface_frame : bool
        If True, subtract the fitted ``U(0)`` so that ``U(0) = 0``.
    name : str
        Name of the velocity variable, used in error messages.
    overshoot : float
        Tolerance as a fraction of the samples' range (default
        :data:`DEFAULT_OVERSHOOT` = 2 %).
    warn : bool
        Issue a :class:`ProfileFitWarning` naming the numbers when the fit
        leaves the range of neighbouring samples, misses a sample by more than
        the tolerance (and, for a smoothing fit, than ``3 sqrt(s/n)``), or its
        continuation to ``z = 0`` leaves the samples' range, by more than the
        tolerance.
    report : bool
        Measure the departures from the samples (:class:`FitReport`); False
        skips them (``report`` None, no warning): the same fit, for callers
        that fit many noisy copies of one profile.

    Returns
    -------
    SampledProfile
        ``U`` is the fit above the deepest sample and tapers to a uniform
        current below it (see :class:`SampledProfile`); ``report`` holds the
        departures from the samples (:class:`FitReport`).  Above the shallowest
        sample (when it is below ``z = 0``) the fit simply continues; to choose
        how a measured profile reaches the surface use
        :mod:`estuarywaves.fielddata.extrapolation`.

    Raises
    ------
    ValueError
        NaN or infinite samples, ``z > 0``, non-monotonic or repeated ``z``,
        mismatched lengths, or fewer samples than the fit needs.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> z = np.array([0.0, -2.0, -4.0, -6.0, -8.0])
    >>> p = ew.sampled(z, 0.05 * z)  # a linear profile, sampled
    >>> round(float(p.U(-3.0)), 6), round(float(p.dU(-3.0)), 6)
    (-0.15, 0.05)
    """
    z, u = _checked_samples(z, u, name, overshoot)
    span = float(np.ptp(u)) if u.size else 0.0
    tol = overshoot * span + 1e-12 * max(float(np.max(np.abs(u))) if u.size else 0.0, 1e-300)
    fit, deg, limited = _fit_samples(z, u, method, degree, smoothing, tol)
    ell0 = float(np.median(np.diff(z))) if taper is None else float(taper)
    if not (np.isfinite(ell0) and ell0 > 0):
        raise ValueError(f"sampled profile: taper must be > 0, got {taper!r}")
    prof = SampledProfile(z, u, method, deg, float(smoothing), fit, ell0)
    ell, tail_excess = bounded_taper(prof, u, tol, ell0)
    if not report:
        prof = SampledProfile(z, u, method, deg, float(smoothing), fit, ell)
        return to_surface_frame(prof) if surface_frame else prof  # type: ignore[return-value]
    report = _fit_report(prof, u, tol, tail_excess=tail_excess, ell0=ell0, limited=limited)
    prof = SampledProfile(z, u, method, deg, float(smoothing), fit, ell, report)
    if warn:
        warn_departures(prof, name=name, stacklevel=3)
    if surface_frame:
        return to_surface_frame(prof)  # type: ignore[return-value]
    return prof


def departures(profile: Profile, *, above: bool = True) -> list[str]:
    """The departures from the samples of the sampled profile inside ``profile`` (its chain).

    As :meth:`FitReport.problems` (a smoothing fit may miss a sample by
    ``3 sqrt(s/n)``); ``above=False`` ignores the continuation above the
    shallowest sample.  Empty when there is none or no sampled profile.
    """
    sampled_ = next((p for p in profile_chain(profile) if isinstance(p, SampledProfile)), None)
    if sampled_ is None or sampled_.report is None:
        return []
    report = sampled_.report
    if not above:
        report = replace(report, above_excess=0.0)
    n = sampled_.z.size
    allowed = 3.0 * np.sqrt(sampled_.smoothing / n) if sampled_.smoothing > 0 else 0.0
    return report.problems(allowed)


def warn_departures(
    profile: SampledProfile, *, above: bool = True, name: str = "u", stacklevel: int = 2
) -> list[str]:
    """Issue a :class:`ProfileFitWarning` if the fit departs from its samples; return the reasons.

    The departures are those of :meth:`FitReport.problems` (a smoothing fit may
    miss a sample by ``3 sqrt(s/n)``); ``above=False`` ignores the
    continuation above the shallowest sample (for a caller that replaces it).
    """
    problems = departures(profile, above=above)
    n = profile.z.size
    report = profile.report
    if problems and report is not None:
        warnings.warn(
            f"sampled profile ({profile.method}, {n} samples, {name} in "
            f"[{profile.u.min():.3g}, {profile.u.max():.3g}], tolerance {report.tolerance:.2g}): "
            + "; ".join(problems),
            ProfileFitWarning,
            stacklevel=stacklevel + 1,
        )
    return problems


def combine_sampled(parts: Sequence[SampledProfile], weights: ArrayLike) -> Profile:
    r"""The linear combination ``U(z) = Σ_b w_b U_b(z)`` of sampled profiles of the same samples.

    Every part must be a fit of the same sample depths ``z`` by the same method:
    a piecewise polynomial on the same breakpoints (``"monotone"``), or a
    polynomial of the same domain (``"polynomial"``).  Above the deepest sample
    the combination is then one fit of the same kind, with coefficients
    ``Σ_b w_b c_b``.  Below it, every tail of the class docstring is linear in
    ``(U(z_b), U'(z_b), U''(z_b))`` for a given taper length ``ℓ``, so the
    parts are grouped by ``ℓ`` and each group is one :class:`SampledProfile`
    with the group's combined fit and taper ``ℓ``; several groups are summed in
    a :class:`~estuarywaves.physics.profiles.horizontal.ProjectedProfile` of
    unit weights.  The combination is exact (``U``, ``U'``, ``U''`` to
    round-off) and C² wherever every part is.

    Parameters
    ----------
    parts : sequence of SampledProfile, length B
        The fits; samples ``u`` of the result are ``Σ_b w_b u_b``.
    weights : array_like, shape (B,)
        ``w_b`` (nondimensional).

    Returns
    -------
    Profile
        A :class:`SampledProfile` (one taper length) or a ``ProjectedProfile``
        of them; ``report`` is None.

    Raises
    ------
    ValueError
        Parts of different samples, methods, breakpoints or domains, or
        mismatched lengths.
    """
    from estuarywaves.physics.profiles.horizontal import ProjectedProfile

    parts = list(parts)
    w = np.asarray(weights, dtype=float).ravel()
    if not parts or len(parts) != w.size:
        raise ValueError(f"combine_sampled: {len(parts)} parts but {w.size} weights")
    first = parts[0]
    for p in parts:
        if not isinstance(p, SampledProfile):
            raise ValueError(f"combine_sampled: parts must be sampled profiles, got "
                             f"{type(p).__name__}")
        if p.method != first.method or not np.array_equal(p.z, first.z):
            raise ValueError("combine_sampled: parts must fit the same samples by the same method")
    groups: dict[float, list[int]] = {}
    for i, p in enumerate(parts):
        groups.setdefault(float(p.taper), []).append(i)
    out = []
    for ell, idx in groups.items():
        fits = [parts[i]._fit for i in idx]
        if all(isinstance(f, interpolate.PPoly) for f in fits):
            x = fits[0].x
            if any(f.x.shape != x.shape or not np.array_equal(f.x, x) for f in fits):
                raise ValueError("combine_sampled: parts must share their breakpoints")
            c = np.tensordot(w[idx], np.stack([f.c for f in fits]), axes=1)
            fit: object = interpolate.PPoly(c, x, extrapolate=True)
        elif all(isinstance(f, np.polynomial.Polynomial) for f in fits):
            if any(not (np.array_equal(f.domain, fits[0].domain)
                        and np.array_equal(f.window, fits[0].window)) for f in fits):
                raise ValueError("combine_sampled: polynomial parts must share their domain")
            size = max(f.coef.size for f in fits)
            coef = sum(wi * np.pad(f.coef, (0, size - f.coef.size))
                       for wi, f in zip(w[idx], fits, strict=True))
            fit = np.polynomial.Polynomial(coef, domain=fits[0].domain, window=fits[0].window)
        else:
            raise ValueError("combine_sampled: parts must be piecewise-polynomial or "
                             "polynomial fits")
        u = np.tensordot(w[idx], np.stack([parts[i].u for i in idx]), axes=1)
        out.append(SampledProfile(first.z, u, first.method, first.degree, first.smoothing, fit,
                                  ell))
    return out[0] if len(out) == 1 else ProjectedProfile(tuple(out), (1.0,) * len(out))
