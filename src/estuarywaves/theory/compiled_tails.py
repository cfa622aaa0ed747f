"""Compiled loops of the exact tails: the cumulant generating function of a diagonal form.

For ``X = c₀ + Σ_k (b_k y_k + λ_k y_k²) + r`` (independent standard normal
``y_k``, ``r`` normal of variance ``v``):

.. math:: K(s) = c_0 s + \\tfrac12 v s^2
          + \\sum_k \\Big[-\\tfrac12 \\log(1 - 2sλ_k) + \\frac{s^2 b_k^2}{2(1 - 2sλ_k)}\\Big],

its first two derivatives at real ``s``, the root of ``K'(s) − p/s = x`` by
safeguarded Newton, and ``K`` on the vertical line ``s = c + iy`` in real
arithmetic (``log d = ½ log|d|² + i arg d``, ``1/d = d̄/|d|²``).

:func:`tilted_positive_means` gives ``E[Y⁺]`` of the rate form ``Y`` under
real tilts of the elevation: the tilted ``Y`` in its eigenbasis, then the
inversion ``E[Y⁺] = (1/2πi)∫ e^{K_Y(t)} t⁻² dt`` through its saddlepoint.
Used by :mod:`estuarywaves.theory.exact_tails`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["cgf_derivatives", "cgf_on_line", "cgf_on_lines", "positive_mean", "solve_saddlepoint",
           "tilted_positive_means"]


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
def cgf_at(c, y, lam, b2, const, extra):
    """``(Re K, Im K)`` at ``s = c + i y``."""
    s2r, s2i = c * c - y * y, 2.0 * c * y
    r = const * c + 0.5 * extra * s2r
    m = const * y + 0.5 * extra * s2i
    for j in range(lam.size):
        lj = lam[j]
        dr, di = 1.0 - 2.0 * c * lj, -2.0 * y * lj
        mod2 = dr * dr + di * di
        half_b2 = 0.5 * b2[j]
        r += -0.25 * np.log(mod2) + half_b2 * (s2r * dr + s2i * di) / mod2
        m += -0.5 * np.arctan2(di, dr) + half_b2 * (s2i * dr - s2r * di) / mod2
    return r, m


@njit(cache=True, nogil=True)
def cgf_on_line(c, y, lam, b2, const, extra):
    """``(Re K, Im K)`` at ``s = c + i y`` for every ``y`` (arrays of the shape of ``y``)."""
    re = np.empty(y.size)
    im = np.empty(y.size)
    for i in range(y.size):
        re[i], im[i] = cgf_at(c, y[i], lam, b2, const, extra)
    return re, im


@njit(cache=True, nogil=True)
def cgf_on_lines(c, y, lam, b2, const, extra):
    """``(Re K, Im K)`` at ``s = c_i + i y_ij`` (``c`` shape (L,), ``y`` shape (L, M))."""
    re = np.empty(y.shape)
    im = np.empty(y.shape)
    for i in range(y.shape[0]):
        for j in range(y.shape[1]):
            re[i, j], im[i, j] = cgf_at(c[i], y[i, j], lam, b2, const, extra)
    return re, im


@njit(cache=True, nogil=True)
def positive_mean(lam, b2, const, extra, step, tol, chunk, max_nodes):
    """``E[Y⁺]`` of ``Y = c₀ + Σ_k (b_k y_k + λ_k y_k²) + r``, by inversion.

    ``E[Y⁺] = (1/π)∫_0^∞ Re[e^{K(t̂+iy)} (t̂ + iy)⁻²] dy`` through the root
    ``t̂ > 0`` of ``K'(t) = 2/t``, by the trapezoidal rule in ``u`` with
    ``y = a sinh u`` (``a`` the smaller of ``1/sqrt(K''(t̂) + 2/t̂²)`` and the
    distance to the nearest singularity), a block of ``chunk`` nodes at a time
    until the last third of a block adds less than ``tol`` of the sum.
    """
    hi = np.inf
    if lam.size and lam.max() > 0:
        hi = 0.5 / lam.max()
    start_t = 1.0 / np.sqrt(extra + np.sum(b2) + 2.0 * np.sum(lam * lam))
    t_hat = solve_saddlepoint(lam, b2, const, extra, 0.0, 2, start_t, 0.0, hi)
    k0, _, k2 = cgf_derivatives(t_hat, lam, b2, const, extra)
    a = min(1.0 / np.sqrt(k2 + 2.0 / (t_hat * t_hat)), min(hi - t_hat, t_hat))
    total = 0.0
    first = 0
    c2 = t_hat * t_hat
    while first < max_nodes:
        tail = 0.0
        for j in range(chunk):
            u = step * (first + j)
            y = a * np.sinh(u)
            re, im = cgf_at(t_hat, y, lam, b2, const, extra)
            mod2 = c2 + y * y
            # Re[e^{K − k₀} / t²] with 1/t² = (t̂ − iy)²/|t|⁴
            f = (np.exp(re - k0) * (np.cos(im) * (c2 - y * y) + np.sin(im) * 2.0 * t_hat * y)
                 / (mod2 * mod2) * a * np.cosh(u))
            if not np.isfinite(f):
                f = 0.0
            if first == 0 and j == 0:
                f *= 0.5
            total += f
            if 3 * j >= 2 * chunk:  # the block's last third
                tail = max(tail, abs(f))
        if tail <= tol * abs(total):
            break
        first += chunk
    return total * step / np.pi * np.exp(k0)


@njit(cache=True, nogil=True)
def tilted_positive_means(s_hats, lam, linear, rate_linear, rate_quadratic, in_phase, step,
                          tol, chunk, max_nodes):
    """``E_s[Y⁺]`` of the rate form under the real tilt ``e^{sX − K(s)}``, for each ``s``.

    Under the tilt the ``y_k`` of ``X = Σ (b_k y_k + λ_k y_k²)`` are independent
    normals of variance ``τ_k = 1/(1 − 2sλ_k)`` and mean ``μ_k = s b_k τ_k``, and
    ``Y = gᵀy + yᵀR'y`` becomes, in standard normals, ``c₀ + ℓᵀz + zᵀBz`` with
    ``c₀ = gᵀμ + μᵀR'μ``, ``ℓ = √τ (g + 2R'μ)``, ``B = √τ R' √τ``; in the eigenbasis of
    ``B`` it is a diagonal form (:func:`positive_mean`).  In phase (``B = [[0, W],
    [Wᵀ, 0]]``) the eigenvalues are ``±`` the singular values of ``W`` (directions
    with a singular value below 1e-8 of the largest stay linear, in the variance of
    ``r``).
    """
    n2 = lam.size
    n = n2 // 2
    out = np.empty(s_hats.size)
    for i in range(s_hats.size):
        s = s_hats[i]
        tau = 1.0 / (1.0 - 2.0 * s * lam)
        mu = s * linear * tau
        rt = np.sqrt(tau)
        rmu = rate_quadratic @ mu
        const = rate_linear @ mu + mu @ rmu
        lin = rt * (rate_linear + 2.0 * rmu)
        if in_phase:
            w = np.empty((n, n))
            for p in range(n):
                for q in range(n):
                    w[p, q] = rt[p] * rate_quadratic[p, n + q] * rt[n + q]
            sv2, v = np.linalg.eigh(np.ascontiguousarray(w.T) @ w)
            top = max(sv2.max(), 0.0) if sv2.size else 0.0
            kept = np.flatnonzero(sv2 > 1e-16 * top)
            m = kept.size
            mu_k = np.empty(2 * m)
            b_k = np.empty(2 * m)
            for jj in range(m):
                col = kept[jj]
                sv = np.sqrt(sv2[col])
                vc = np.ascontiguousarray(v[:, col])
                uc = (w @ vc) / sv
                pu = uc @ lin[:n]
                pv = vc @ lin[n:]
                mu_k[jj], mu_k[m + jj] = sv, -sv
                b_k[jj], b_k[m + jj] = (pu + pv) / np.sqrt(2.0), (pu - pv) / np.sqrt(2.0)
        else:
            bmat = np.empty((n2, n2))
            for p in range(n2):
                for q in range(n2):
                    bmat[p, q] = 0.5 * (rt[p] * rate_quadratic[p, q] * rt[q]
                                        + rt[q] * rate_quadratic[q, p] * rt[p])
            mu_k, vecs = np.linalg.eigh(bmat)
            b_k = np.ascontiguousarray(vecs.T) @ lin
        extra = max(lin @ lin - b_k @ b_k, 0.0)
        out[i] = positive_mean(mu_k, b_k * b_k, const, extra, step, tol, chunk, max_nodes)
    return out
