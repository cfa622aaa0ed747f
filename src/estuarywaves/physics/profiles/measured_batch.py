"""The shape-preserving fit of :func:`~estuarywaves.physics.profiles.sampled` for many
noisy copies of one profile's samples at once.

:func:`sampled_many` gives, for every row of ``u``, the profile of
``sampled(z, u_row, method="monotone", degree=k, smoothing=s, warn=False,
report=False)``: the spline (interpolating, or smoothing with ``s``), its
values, slopes and curvatures at the samples, the limiter of
:func:`~estuarywaves.physics.profiles.measured._shape_preserving` (curvatures
and then slopes reduced on the intervals that leave their samples' range by
more than the tolerance, with the same checks: the check points of every
interval and the zeros of the derivative) and the bounded taper below the
deepest sample.  The limiter runs on every row at once (its quintic pieces,
their checks and the quartic zeros of their derivatives as arrays), which is
what a per-row fit spends most of its time on.  The fits agree with the
per-row ones to round-off (a check whose excess lands within round-off of the
tolerance may go either way).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import interpolate

from estuarywaves.physics.profiles.measured import (
    CHECK_POINTS,
    DEFAULT_OVERSHOOT,
    SampledProfile,
    bounded_taper,
)

__all__ = ["sampled_many"]

#: Limiter passes, as :func:`~estuarywaves.physics.profiles.measured._shape_preserving`.
_PASSES = 42


def _quintic_coefficients(z: NDArray, y: NDArray, d: NDArray, q: NDArray) -> NDArray:
    """PPoly coefficients ``(rows, 6, intervals)`` of the C² quintic Hermite pieces with
    values ``y``, slopes ``d`` and curvatures ``q`` (``(rows, n)``) at ``z``
    (:func:`~estuarywaves.physics.profiles.measured._hermite_quintic`, row by row)."""
    h = np.diff(z)[None, :]
    dy = np.diff(y, axis=1)
    d0, d1, q0, q1 = h * d[:, :-1], h * d[:, 1:], h**2 * q[:, :-1], h**2 * q[:, 1:]
    c = np.empty((y.shape[0], 6, h.size))
    c[:, 5] = y[:, :-1]
    c[:, 4] = d0
    c[:, 3] = 0.5 * q0
    c[:, 2] = 10.0 * dy - 6.0 * d0 - 4.0 * d1 - 1.5 * q0 + 0.5 * q1
    c[:, 1] = -15.0 * dy + 8.0 * d0 + 7.0 * d1 + 1.5 * q0 - q1
    c[:, 0] = 6.0 * dy - 3.0 * d0 - 3.0 * d1 - 0.5 * q0 + 0.5 * q1
    return c / h[:, None, :] ** np.arange(5, -1, -1)[None, :, None]


def _local_values(c: NDArray, x: NDArray) -> NDArray:
    """``Σ_m c_m x^{5−m}`` of every row and interval at local coordinates ``x``
    (``(rows, intervals, points)``), by Horner's rule."""
    out = np.broadcast_to(c[:, 0, :, None], x.shape).copy()
    for m in range(1, 6):
        out = out * x + c[:, m, :, None]
    return out


def _derivative_zeros(p: NDArray, h: NDArray) -> NDArray:
    """The real zeros inside ``[0, h]`` of quartics ``Σ_m p_m x^{4−m}`` (``p``: ``(k, 5)``,
    ``h``: ``(k,)``), shape ``(k, 4)``, NaN where none."""
    k = p.shape[0]
    scale = np.max(np.abs(p), axis=1)
    quartic = np.abs(p[:, 0]) > 1e-14 * scale
    roots = np.full((k, 4), np.nan, dtype=complex)
    if np.any(quartic):
        a = p[quartic]
        comp = np.zeros((a.shape[0], 4, 4))
        comp[:, 0, :] = -a[:, 1:] / a[:, :1]
        comp[:, 1:, :-1] = np.eye(3)
        roots[quartic] = np.linalg.eigvals(comp)
    for r in np.flatnonzero(~quartic):
        coef = np.trim_zeros(p[r], "f")
        if coef.size > 1:
            found = np.roots(coef)
            roots[r, : found.size] = found
    real = np.abs(roots.imag) <= 1e-10 * np.maximum(1.0, np.abs(roots.real))
    x = np.where(real, roots.real, np.nan)
    return np.where((x >= 0.0) & (x <= h[:, None]), x, np.nan)


def _bad_intervals(c: NDArray, z: NDArray, y: NDArray, tol: NDArray) -> NDArray:
    """Per row and interval: whether the piece leaves its two samples' range by more than
    the row's ``tol`` (:func:`~estuarywaves.physics.profiles.measured._between_excess`:
    the check points and the zeros of the derivative).

    The zeros are needed only where the check points cannot decide: between check
    points ``δ = h/64`` apart a piece exceeds its sampled maximum by at most
    ``max|p''| δ²/8``, so an interval whose check points stay that far inside the
    tolerance is within it.
    """
    h = np.diff(z)
    t = np.linspace(0.0, 1.0, CHECK_POINTS + 1)
    x = np.broadcast_to(h[None, :, None] * t[None, None, :], (c.shape[0], h.size, t.size))
    vals = _local_values(c, x)
    lo = np.minimum(y[:, :-1], y[:, 1:])
    hi = np.maximum(y[:, :-1], y[:, 1:])
    excess = np.max(np.maximum(vals - hi[:, :, None], lo[:, :, None] - vals), axis=2)
    tl = tol[:, None]
    bad = excess > tl
    # |p''(x)| <= Σ_m |c_m| (5 − m)(4 − m) x^{3−m} on [0, h]
    m = np.arange(4)
    curv = np.sum(np.abs(c[:, :4, :]) * ((5 - m) * (4 - m))[None, :, None]
                  * h[None, None, :] ** (3 - m)[None, :, None], axis=1)
    unsure = ~bad & (excess + curv * (h[None, :] / CHECK_POINTS) ** 2 / 8.0 > tl)
    if np.any(unsure):
        rows, ints = np.nonzero(unsure)
        p = c[rows, :5, ints] * np.arange(5, 0, -1)[None, :]
        xr = _derivative_zeros(p, h[ints])
        cc = c[rows, :, ints]
        ev = np.zeros(xr.shape)
        for j in range(6):
            ev = ev * np.nan_to_num(xr) + cc[:, j, None]
        e2 = np.where(np.isfinite(xr), np.maximum(ev - hi[rows, ints, None],
                                                  lo[rows, ints, None] - ev), -np.inf)
        bad[rows, ints] = np.max(e2, axis=1) > tl[rows, 0]
    return bad


def _shape_preserving_many(z: NDArray, y: NDArray, d: NDArray, q: NDArray, tol: NDArray
                           ) -> NDArray:
    """The limiter of :func:`~estuarywaves.physics.profiles.measured._shape_preserving` on
    every row: PPoly coefficients ``(rows, 6, intervals)``."""
    d, q = d.copy(), q.copy()
    c = _quintic_coefficients(z, y, d, q)
    active = np.ones(y.shape[0], bool)
    for it in range(_PASSES):
        rows = np.flatnonzero(active)
        bad = _bad_intervals(c[rows], z, y[rows], tol[rows])
        done = ~bad.any(axis=1)
        active[rows[done]] = False
        rows, bad = rows[~done], bad[~done]
        if rows.size == 0:
            break
        nodes = np.zeros((rows.size, z.size), bool)
        nodes[:, :-1] |= bad
        nodes[:, 1:] |= bad
        qr, dr = q[rows], d[rows]
        qr[nodes] = 0.0
        if it >= 1:
            dr[nodes] = 0.0 if it >= _PASSES - 1 else 0.5 * dr[nodes]
        q[rows], d[rows] = qr, dr
        c[rows] = _quintic_coefficients(z, y[rows], dr, qr)
    return c


def sampled_many(z: ArrayLike, u: ArrayLike, *, degree: int = 5, smoothing: float = 0.0,
                 overshoot: float = DEFAULT_OVERSHOOT) -> list[SampledProfile]:
    """``sampled(z, u_b, method="monotone", degree=degree, smoothing=smoothing,
    warn=False, report=False)`` for every row ``u_b`` of ``u``.

    Parameters
    ----------
    z : array_like, shape (n,)
        Sample depths, ascending, ``z <= 0`` (m).
    u : array_like, shape (rows, n)
        Currents at ``z``, finite (m/s).
    degree : int
        Spline order (3 or 5).
    smoothing : float
        Smoothing factor ``s`` (units of ``u²``); 0 interpolates.
    overshoot : float
        Tolerance as a fraction of each row's range.

    Returns
    -------
    list of SampledProfile
        One per row, without a fit report.
    """
    z = np.asarray(z, dtype=float)
    u = np.atleast_2d(np.asarray(u, dtype=float))
    if np.any(np.diff(z) <= 0) or not np.all(np.isfinite(u)):
        raise ValueError("sampled_many: z must ascend and u be finite")
    y, d, q = (np.empty_like(u) for _ in range(3))
    for b, row in enumerate(u):
        fit = (interpolate.make_interp_spline(z, row, k=degree) if smoothing == 0 else
               interpolate.UnivariateSpline(z, row, k=degree, s=float(smoothing), ext=0))
        y[b] = row if smoothing == 0 else fit(z)
        d[b], q[b] = fit(z, nu=1), fit(z, nu=2)
    span = np.ptp(u, axis=1)
    tol = overshoot * span + 1e-12 * np.maximum(np.max(np.abs(u), axis=1), 1e-300)
    coef = _shape_preserving_many(z, y, d, q, tol)
    ell0 = float(np.median(np.diff(z)))
    out = []
    for b in range(u.shape[0]):
        fit = interpolate.PPoly(coef[b], z, extrapolate=True)
        prof = SampledProfile(z, u[b], "monotone", degree, float(smoothing), fit, ell0)
        ell, _ = bounded_taper(prof, u[b], float(tol[b]), ell0)
        out.append(SampledProfile(z, u[b], "monotone", degree, float(smoothing), fit, ell))
    return out
