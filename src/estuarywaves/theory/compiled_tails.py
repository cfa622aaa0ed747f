"""Compiled loops of the exact tails: the cumulant generating function of a diagonal form.

For ``X = c₀ + Σ_k (b_k y_k + λ_k y_k²) + r`` (independent standard normal
``y_k``, ``r`` normal of variance ``v``):

.. math:: K(s) = c_0 s + \\tfrac12 v s^2
          + \\sum_k \\Big[-\\tfrac12 \\log(1 - 2sλ_k) + \\frac{s^2 b_k^2}{2(1 - 2sλ_k)}\\Big],

its first two derivatives at real ``s``, the root of ``K'(s) − p/s = x`` by
safeguarded Newton, and ``K`` on the vertical line ``s = c + iy`` in real
arithmetic (``log d = ½ log|d|² + i arg d``, ``1/d = d̄/|d|²``).  Used by
:mod:`estuarywaves.theory.exact_tails`; tested through it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["cgf_derivatives", "cgf_on_line", "solve_saddlepoint"]


@njit(cache=True, nogil=True)
def cgf_derivatives(s, lam, b2, const, extra):
    """``(K, K', K'')`` at real ``s`` (``b2`` the squares ``b_k²``)."""
    k0 = const * s + 0.5 * extra * s * s
    k1 = const + extra * s
    k2 = extra
    for j in range(lam.size):
        lj, bj = lam[j], b2[j]
        d = 1.0 - 2.0 * s * lj
        k0 += -0.5 * np.log(d) + s * s * bj / (2.0 * d)
        k1 += lj / d + s * bj / d + s * s * lj * bj / (d * d)
        k2 += (2.0 * lj * lj / (d * d) + bj / d + 4.0 * s * lj * bj / (d * d)
               + 4.0 * s * s * lj * lj * bj / (d * d * d))
    return k0, k1, k2


@njit(cache=True, nogil=True)
def solve_saddlepoint(lam, b2, const, extra, target, pole_order, start, lo, hi):
    """Root of ``K'(s) − p/s = target`` in ``(lo, hi)`` (``p = pole_order``).

    The left side increases with ``s``; a bracket is kept, and a Newton step
    that leaves it is replaced by bisection or, towards an open end, by
    doubling the distance.  Stops when a step is below 1e-11 of ``max(1, |s|)``.
    """
    a, b = lo, hi
    s = start
    if not (lo < s < hi):
        if np.isfinite(lo) and np.isfinite(hi):
            s = 0.5 * (lo + hi)
        elif np.isfinite(lo):
            s = lo + 1.0
        else:
            s = hi - 1.0
    for _ in range(300):
        _, k1, k2 = cgf_derivatives(s, lam, b2, const, extra)
        f = k1 - target
        fp = k2
        if pole_order:
            f -= pole_order / s
            fp += pole_order / (s * s)
        if f > 0:
            b = s
        else:
            a = s
        new = s - f / fp
        if not (a < new < b):
            if np.isfinite(a) and np.isfinite(b):
                new = 0.5 * (a + b)
            elif np.isfinite(a):
                new = s + max(1.0, 2.0 * abs(s - a))
            else:
                new = s - max(1.0, 2.0 * abs(b - s))
        if abs(new - s) <= 1e-11 * max(1.0, abs(s)):
            return new
        s = new
    return s


@njit(cache=True, nogil=True)
def cgf_on_line(c, y, lam, b2, const, extra):
    """``(Re K, Im K)`` at ``s = c + i y`` for every ``y`` (arrays of the shape of ``y``)."""
    re = np.empty(y.size)
    im = np.empty(y.size)
    for i in range(y.size):
        yi = y[i]
        s2r, s2i = c * c - yi * yi, 2.0 * c * yi
        r = const * c + 0.5 * extra * s2r
        m = const * yi + 0.5 * extra * s2i
        for j in range(lam.size):
            lj = lam[j]
            dr, di = 1.0 - 2.0 * c * lj, -2.0 * yi * lj
            mod2 = dr * dr + di * di
            half_b2 = 0.5 * b2[j]
            r += -0.25 * np.log(mod2) + half_b2 * (s2r * dr + s2i * di) / mod2
            m += -0.5 * np.arctan2(di, dr) + half_b2 * (s2i * dr - s2r * di) / mod2
        re[i] = r
        im[i] = m
    return re, im
