r"""Compiled vertical solves of many bound components at once (directional kernels).

For every pair ``(a, b)`` of a block, with the bound component's
``K = |k_a ± k_b|``, direction ``(cos Θ, sin Θ)`` and frequency ``W``, this
forms on each level the interior coefficients of
:mod:`estuarywaves.physics.second_order.directional` from the linear fields of the two
waves,

.. math::

    H = ¼[(u_a × ξ_b)_z + (u_b × ξ_a)_z],\qquad
    G = ¼\,\hat K_⊥·[w̃_a ξ_b + s w̃_b ξ_a − z̃_a u_b − s z̃_b u_a],

    Ω₂ = W − K U_K,\quad c = K² − K U_K''/Ω₂,\quad s₁ = K G/Ω₂,\quad
    s₂ = K² H/Ω₂ + K² U_K' G/Ω₂²,

and integrates ``Y' = V − s₁, V' = cY + s₂`` from rest and ``Yh' = Vh,
Vh' = c Yh`` from the bed state, by the classical RK4 of
:mod:`estuarywaves.physics.vertical` (the same stages, the same rescaling of the
homogeneous solution), level by level, without storing the coefficients.
It also finds the highest level where ``Ω₂`` changes sign (or vanishes) at a
level where the current curves along ``K̂`` or either wave carries vorticity
(:func:`estuarywaves.physics.dispersion.highest_sign_change`).  The compiled loop
releases the GIL, so that blocks of pairs can run in parallel Python threads
without a threading layer of its own (which could not survive a later
``fork`` of the process pools); each pair's arithmetic is independent of the
others', so the results do not depend on the number of threads.

The long-crested kernels of :func:`estuarywaves.physics.second_order.kernels` are the
special case of waves and bound components all along +x (``cos Θ = 1``,
``sin Θ = 0``, ``u_y = ξ_x = ξ_z = 0``): ``H`` and ``G`` reduce to the
two-dimensional products exactly, and with ``divide=True`` the coefficients
are formed as the numpy solve forms them.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["solve", "critical_scan"]


@njit(cache=True, inline="always", error_model="numpy")
def _coefficients(lev, a, b, sign, K, cK, sK, W, ux, uy, xx, xy, wr, zr, act, cur, tol,
                  divide):
    H = 0.25 * (ux[a, lev] * xy[b, lev] - uy[a, lev] * xx[b, lev]
                + ux[b, lev] * xy[a, lev] - uy[b, lev] * xx[a, lev])
    gx = wr[a, lev] * xx[b, lev] - zr[a, lev] * ux[b, lev] + sign * (wr[b, lev] * xx[a, lev]
                                                             - zr[b, lev] * ux[a, lev])
    gy = wr[a, lev] * xy[b, lev] - zr[a, lev] * uy[b, lev] + sign * (wr[b, lev] * xy[a, lev]
                                                             - zr[b, lev] * uy[a, lev])
    G = 0.25 * (cK * gy - sK * gx)
    uk = cur[0, lev] * cK + cur[3, lev] * sK
    duk = cur[1, lev] * cK + cur[4, lev] * sK
    d2uk = cur[2, lev] * cK + cur[5, lev] * sK
    om = W - K * uk
    active = act[a, lev] or act[b, lev] or abs(d2uk) > tol
    if divide:
        c = K * K - K * d2uk / om
        s1 = K * G / om
        s2 = K * K * H / om + K * K * duk * G / (om * om)
    else:
        inv = 1.0 / om if om != 0.0 else 1.0
        c = K * K - K * d2uk * inv
        s1 = K * G * inv
        s2 = K * K * H * inv + K * K * duk * G * inv * inv
    return c, s1, s2, om, active


@njit(nogil=True, cache=True, error_model="numpy")
def solve(z, ia, ib, sign, K, cK, sK, W, ux, uy, xx, xy, wr, zr, act, cur, tol, yh0, vh0,
          divide=False):
    """Top values ``Y, Y', Yh, Yh'``, the critical level and the active flag of each pair.

    Parameters
    ----------
    z : ndarray, shape (nl,)
        Levels, ascending to 0: RK4 nodes at even indices, step midpoints at odd.
    ia, ib : ndarray of int, shape (m,)
        The two waves of each pair (columns of the field arrays).
    sign : float
        +1 for sum components, −1 for difference components.
    K, cK, sK, W : ndarray, shape (m,)
        Wavenumber, direction cosines and frequency of each bound component.
    ux, uy, xx, xy, wr, zr : ndarray, shape (N, nl)
        Linear fields of the waves, one row per wave (see
        :mod:`estuarywaves.physics.second_order.directional`).
    act : ndarray of bool, shape (N, nl)
        Levels where a wave carries vorticity or transverse velocity.
    cur : ndarray, shape (6, nl)
        ``u_x, u_x', u_x'', u_y, u_y', u_y''`` of the current.
    tol : float
        ``|U_K''|`` above which a level counts as curved.
    yh0, vh0 : ndarray, shape (m,)
        Bed state of the homogeneous solution at ``z[0]``.
    divide : bool
        Form ``c, s₁, s₂`` by dividing by ``Ω₂`` in the order of operations of
        the numpy solve of :func:`estuarywaves.physics.second_order.kernels` (a zero
        ``Ω₂`` gives infinities, as there); ``False`` (default) multiplies by
        ``1/Ω₂``, taken as 1 where ``Ω₂ = 0``.

    Returns
    -------
    Y, dY, Yh, dYh : ndarray, shape (m,)
        Particular solution (from rest) and its derivative ``V − s₁`` at the
        top; homogeneous solution up to a positive factor.
    zc : ndarray, shape (m,)
        Upper level of the highest sign change of ``Ω₂`` at active levels (NaN: none).
    active : ndarray of bool, shape (m,)
        Pairs with an active level (otherwise the bed solution is exact).
    """
    m = K.size
    nl = z.size
    n = (nl - 1) // 2
    Y_out = np.empty(m)
    dY_out = np.empty(m)
    Yh_out = np.empty(m)
    dYh_out = np.empty(m)
    zc_out = np.empty(m)
    act_out = np.empty(m, dtype=np.bool_)
    for p in range(m):
        a = ia[p]
        b = ib[p]
        k_p, c_p, s_p, w_p = K[p], cK[p], sK[p], W[p]
        c0, a0, b0, om0, ac0 = _coefficients(0, a, b, sign, k_p, c_p, s_p, w_p, ux, uy, xx,
                                             xy, wr, zr, act, cur, tol, divide)
        any_active = ac0
        zc = np.nan
        Y = 0.0
        V = 0.0
        w = yh0[p]
        dw = vh0[p]
        prev_om, prev_ac = om0, ac0
        for i in range(n):
            cm, am, bm, omm, acm = _coefficients(2 * i + 1, a, b, sign, k_p, c_p, s_p, w_p,
                                                 ux, uy, xx, xy, wr, zr, act, cur, tol, divide)
            c1, a1, b1, om1, ac1 = _coefficients(2 * i + 2, a, b, sign, k_p, c_p, s_p, w_p,
                                                 ux, uy, xx, xy, wr, zr, act, cur, tol, divide)
            # critical levels: a sign change between consecutive levels, one of them active,
            # or a zero at an active level (the upper level is recorded)
            if ((np.sign(prev_om) != np.sign(omm)) and (prev_ac or acm)) or (
                    omm == 0.0 and acm):
                zc = z[2 * i + 1]
            if ((np.sign(omm) != np.sign(om1)) and (acm or ac1)) or (om1 == 0.0 and ac1):
                zc = z[2 * i + 2]
            any_active = any_active or acm or ac1
            prev_om, prev_ac = om1, ac1
            hh = z[2 * i + 2] - z[2 * i]
            half = 0.5 * hh
            # forced: Y' = V − s₁, V' = cY + s₂
            k1y = V - a0
            k1v = c0 * Y + b0
            y2 = Y + half * k1y
            v2 = V + half * k1v
            k2y = v2 - am
            k2v = cm * y2 + bm
            y3 = Y + half * k2y
            v3 = V + half * k2v
            k3y = v3 - am
            k3v = cm * y3 + bm
            y4 = Y + hh * k3y
            v4 = V + hh * k3v
            k4y = v4 - a1
            k4v = c1 * y4 + b1
            Y = Y + hh / 6.0 * (k1y + 2.0 * (k2y + k3y) + k4y)
            V = V + hh / 6.0 * (k1v + 2.0 * (k2v + k3v) + k4v)
            # homogeneous: Yh' = Vh, Vh' = c Yh, rescaled to stay O(1)
            q1w = dw
            q1d = c0 * w
            q2w = dw + half * q1d
            q2d = cm * (w + half * q1w)
            q3w = dw + half * q2d
            q3d = cm * (w + half * q2w)
            q4w = dw + hh * q3d
            q4d = c1 * (w + hh * q3w)
            w = w + hh / 6.0 * (q1w + 2.0 * (q2w + q3w) + q4w)
            dw = dw + hh / 6.0 * (q1d + 2.0 * (q2d + q3d) + q4d)
            scale = abs(w) + abs(dw) / k_p
            w = w / scale
            dw = dw / scale
            c0, a0, b0 = c1, a1, b1
        Y_out[p] = Y
        dY_out[p] = V - a0
        Yh_out[p] = w
        dYh_out[p] = dw
        zc_out[p] = zc
        act_out[p] = any_active
    return Y_out, dY_out, Yh_out, dYh_out, zc_out, act_out


@njit(cache=True, inline="always", error_model="numpy")
def _intrinsic(lev, a, b, K, cK, sK, W, act, cur, tol):
    # the expressions of _coefficients, so that Ω₂ and the active flag are the same bits
    uk = cur[0, lev] * cK + cur[3, lev] * sK
    d2uk = cur[2, lev] * cK + cur[5, lev] * sK
    om = W - K * uk
    active = act[a, lev] or act[b, lev] or abs(d2uk) > tol
    return om, active


@njit(nogil=True, cache=True, error_model="numpy")
def critical_scan(z, ia, ib, K, cK, sK, W, act, cur, tol):
    """The critical level of each pair, as :func:`solve` finds it, without the integration.

    Parameters are those of :func:`solve` (without the fields the forcing needs).
    Returns ``zc`` (shape (m,)): the upper level of the highest sign change (or
    zero) of ``Ω₂ = W − K U_K(z)`` at an active level, NaN where there is none;
    the same values as the ``zc`` of :func:`solve` on the same levels.
    """
    m = K.size
    n = (z.size - 1) // 2
    zc_out = np.empty(m)
    for p in range(m):
        a = ia[p]
        b = ib[p]
        k_p, c_p, s_p, w_p = K[p], cK[p], sK[p], W[p]
        prev_om, prev_ac = _intrinsic(0, a, b, k_p, c_p, s_p, w_p, act, cur, tol)
        zc = np.nan
        for i in range(n):
            omm, acm = _intrinsic(2 * i + 1, a, b, k_p, c_p, s_p, w_p, act, cur, tol)
            om1, ac1 = _intrinsic(2 * i + 2, a, b, k_p, c_p, s_p, w_p, act, cur, tol)
            if ((np.sign(prev_om) != np.sign(omm)) and (prev_ac or acm)) or (
                    omm == 0.0 and acm):
                zc = z[2 * i + 1]
            if ((np.sign(omm) != np.sign(om1)) and (acm or ac1)) or (om1 == 0.0 and ac1):
                zc = z[2 * i + 2]
            prev_om, prev_ac = om1, ac1
        zc_out[p] = zc
    return zc_out
