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
homogeneous solution).  The pairs go in groups of :data:`LANES`: the
coefficients of one pair are formed on every level at once (independent
levels, a vectorised loop), then the RK4 steps of the group's pairs are taken
side by side, one step of every pair before the next step, so that the vector
units work on as many independent recurrences; each pair's arithmetic is that of
the pair alone, to the last bit.  It also finds the highest level where ``Ω₂``
changes sign (or vanishes) at a level where the current curves along ``K̂`` or
either wave carries vorticity
(:func:`estuarywaves.physics.dispersion.highest_sign_change`).  The compiled
loop releases the GIL, so that blocks of pairs can run in parallel Python threads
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

from estuarywaves.physics.vertical import rk4_forced_step, rk4_homogeneous_step

__all__ = ["solve", "solve_along_x", "critical_scan", "LANES"]

#: pairs integrated side by side (the vector width the RK4 recurrence is spread over)
LANES = 16


@njit(inline="always", error_model="numpy")
def _highest_sign_change(z, omv, acv):  # pragma: no cover - compiled
    """``(z_c, active)`` of one pair from ``Ω₂`` (``omv``) and the active flags (``acv``) on
    the levels ``z``: the upper level of the highest sign change between consecutive
    levels with either active, or of a zero at an active level (NaN: none), and whether
    any level is active."""
    n = (z.size - 1) // 2
    any_active = acv[0]
    zc = np.nan
    prev_om, prev_ac = omv[0], acv[0]
    for i in range(n):
        lm, l1 = 2 * i + 1, 2 * i + 2
        omm, acm, om1, ac1 = omv[lm], acv[lm], omv[l1], acv[l1]
        if ((np.sign(prev_om) != np.sign(omm)) and (prev_ac or acm)) or (
                omm == 0.0 and acm):
            zc = z[lm]
        if ((np.sign(omm) != np.sign(om1)) and (acm or ac1)) or (
                om1 == 0.0 and ac1):
            zc = z[l1]
        any_active = any_active or acm or ac1
        prev_om, prev_ac = om1, ac1
    return zc, any_active


@njit(inline="always", error_model="numpy")
def _integrate_group(z, cc, s1, s2, Y, V, w, dw, kk):  # pragma: no cover - compiled
    """The RK4 steps of a group's pairs side by side, in place on ``Y, V`` (forced, from
    their start) and ``w, dw`` (homogeneous, rescaled by ``kk``): each pair's arithmetic
    is the same as alone, and the lanes fill the vector units the recurrence would
    leave idle.  ``cc, s1, s2``, shape (nl, LANES): ``c, s₁, s₂`` on the levels ``z``."""
    n = (z.size - 1) // 2
    for i in range(n):
        l0, lm, l1 = 2 * i, 2 * i + 1, 2 * i + 2
        hh = z[l1] - z[l0]
        for lane in range(Y.size):
            c0, cm, c1 = cc[l0, lane], cc[lm, lane], cc[l1, lane]
            # forced: Y' = V − s₁, V' = cY + s₂
            Y[lane], V[lane] = rk4_forced_step(
                Y[lane], V[lane], hh, c0, cm, c1, s1[l0, lane], s1[lm, lane],
                s1[l1, lane], s2[l0, lane], s2[lm, lane], s2[l1, lane])
            wl, dwl = w[lane], dw[lane]
            # homogeneous: Yh' = Vh, Vh' = c Yh, rescaled to stay O(1)
            w[lane], dw[lane], _ = rk4_homogeneous_step(wl, dwl, hh, c0, cm, c1, kk[lane])


@njit(inline="always", error_model="numpy")
def _buffers(m, nl):  # pragma: no cover - compiled
    """The arrays of a solve of ``m`` pairs on ``nl`` levels: the outputs ``(Y, dY, Yh,
    dYh, zc, active)`` (m,), one pair's rows ``(c, s₁, s₂, Ω₂, active)`` (nl,), the
    group's coefficients ``(c, s₁, s₂)`` (nl, LANES) and its state ``(Y, V, Yh, Vh, K)``
    (LANES,)."""
    out = (np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m),
           np.empty(m, dtype=np.bool_))
    rows = (np.empty(nl), np.empty(nl), np.empty(nl), np.empty(nl),
            np.empty(nl, dtype=np.bool_))
    lanes = (np.empty((nl, LANES)), np.empty((nl, LANES)), np.empty((nl, LANES)))
    state = (np.empty(LANES), np.empty(LANES), np.empty(LANES), np.empty(LANES),
             np.empty(LANES))
    return out, rows, lanes, state


@njit(inline="always", error_model="numpy")
def _enter_lane(z, lane, p, record, k_p, yh0, vh0, rows, lanes, state, out):  # pragma: no cover
    """Put pair ``p``'s rows (:func:`_buffers`) in its ``lane`` of the group, with its critical
    level and active flag in ``out`` when ``record`` (not a spare lane), and start its
    state: the forced solution from rest, the homogeneous one from the bed state."""
    crow, arow, brow, omv, acv = rows
    cc, s1, s2 = lanes
    for lev in range(z.size):
        cc[lev, lane] = crow[lev]
        s1[lev, lane] = arow[lev]
        s2[lev, lane] = brow[lev]
    if record:
        zc_out, act_out = out[4], out[5]
        zc_out[p], act_out[p] = _highest_sign_change(z, omv, acv)
    Y, V, w, dw, kk = state
    Y[lane] = 0.0
    V[lane] = 0.0
    w[lane] = yh0
    dw[lane] = vh0
    kk[lane] = k_p


@njit(inline="always", error_model="numpy")
def _finish_group(z, p0, nlane, lanes, state, out):  # pragma: no cover - compiled
    """Integrate the group that starts at pair ``p0`` and store the top values of its
    ``nlane`` pairs in ``out`` (``Y' = V − s₁`` at the top)."""
    cc, s1, s2 = lanes
    Y, V, w, dw, kk = state
    _integrate_group(z, cc, s1, s2, Y, V, w, dw, kk)
    y_out, dy_out, yh_out, dyh_out = out[0], out[1], out[2], out[3]
    top = z.size - 1
    for lane in range(nlane):
        p = p0 + lane
        y_out[p] = Y[lane]
        dy_out[p] = V[lane] - s1[top, lane]
        yh_out[p] = w[lane]
        dyh_out[p] = dw[lane]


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
    L = LANES
    out, rows, lanes, state = _buffers(m, nl)
    crow, arow, brow, omv, acv = rows
    u, du, d2u, v, dv, d2v = cur[0], cur[1], cur[2], cur[3], cur[4], cur[5]
    for p0 in range(0, m, L):
        nlane = min(L, m - p0)
        for lane in range(L):
            # the spare lanes of the last group repeat its first pair (and are dropped)
            p = p0 + lane if lane < nlane else p0
            a = ia[p]
            b = ib[p]
            k_p, c_p, s_p, w_p = K[p], cK[p], sK[p], W[p]
            # the coefficients of every level: independent, so the loop is vectorised
            uxa, uya, xxa, xya, wra, zra, aca = ux[a], uy[a], xx[a], xy[a], wr[a], zr[a], act[a]
            uxb, uyb, xxb, xyb, wrb, zrb, acb = ux[b], uy[b], xx[b], xy[b], wr[b], zr[b], act[b]
            for lev in range(nl):
                H = 0.25 * (uxa[lev] * xyb[lev] - uya[lev] * xxb[lev]
                            + uxb[lev] * xya[lev] - uyb[lev] * xxa[lev])
                gx = wra[lev] * xxb[lev] - zra[lev] * uxb[lev] + sign * (wrb[lev] * xxa[lev]
                                                                     - zrb[lev] * uxa[lev])
                gy = wra[lev] * xyb[lev] - zra[lev] * uyb[lev] + sign * (wrb[lev] * xya[lev]
                                                                     - zrb[lev] * uya[lev])
                G = 0.25 * (c_p * gy - s_p * gx)
                uk = u[lev] * c_p + v[lev] * s_p
                duk = du[lev] * c_p + dv[lev] * s_p
                d2uk = d2u[lev] * c_p + d2v[lev] * s_p
                om = w_p - k_p * uk
                if divide:
                    crow[lev] = k_p * k_p - k_p * d2uk / om
                    arow[lev] = k_p * G / om
                    brow[lev] = k_p * k_p * H / om + k_p * k_p * duk * G / (om * om)
                else:
                    inv = 1.0 / om if om != 0.0 else 1.0
                    crow[lev] = k_p * k_p - k_p * d2uk * inv
                    arow[lev] = k_p * G * inv
                    brow[lev] = k_p * k_p * H * inv + k_p * k_p * duk * G * inv * inv
                omv[lev] = om
                acv[lev] = aca[lev] or acb[lev] or abs(d2uk) > tol
            _enter_lane(z, lane, p, lane < nlane, k_p, yh0[p], vh0[p], rows, lanes, state, out)
        _finish_group(z, p0, nlane, lanes, state, out)
    return out


@njit(nogil=True, cache=True, error_model="numpy")
def solve_along_x(z, ia, ib, sign, K, W, ux, xy, wr, cur, tol, yh0, vh0):
    """:func:`solve` of a long-crested sea (every wave and bound component along +x), to
    the last bit of ``solve(..., divide=True)`` with ``cos Θ = 1``, ``sin Θ = 0``,
    ``u_y = ξ_x = ξ_z = 0`` and no wave active: the terms that vanish are not formed.

    Parameters
    ----------
    z, ia, ib, sign, K, W, tol, yh0, vh0
        As for :func:`solve`.
    ux, xy, wr : ndarray, shape (N, nl)
        Horizontal velocity, vorticity and vertical velocity fields of the waves.
    cur : ndarray, shape (3, nl)
        ``U, U', U''`` of the current.

    Returns
    -------
    Y, dY, Yh, dYh, zc, active
        As for :func:`solve`.
    """
    m = K.size
    nl = z.size
    L = LANES
    out, rows, lanes, state = _buffers(m, nl)
    crow, arow, brow, omv, acv = rows
    u, du, d2u = cur[0], cur[1], cur[2]
    for p0 in range(0, m, L):
        nlane = min(L, m - p0)
        for lane in range(L):
            # the spare lanes of the last group repeat its first pair (and are dropped)
            p = p0 + lane if lane < nlane else p0
            a = ia[p]
            b = ib[p]
            k_p, w_p = K[p], W[p]
            uxa, xya, wra = ux[a], xy[a], wr[a]
            uxb, xyb, wrb = ux[b], xy[b], wr[b]
            for lev in range(nl):
                # solve's H, G and U_K with the vanishing products left out: the same bits
                H = 0.25 * (uxa[lev] * xyb[lev] + uxb[lev] * xya[lev])
                G = 0.25 * (wra[lev] * xyb[lev] + sign * (wrb[lev] * xya[lev]))
                om = w_p - k_p * u[lev]
                crow[lev] = k_p * k_p - k_p * d2u[lev] / om
                arow[lev] = k_p * G / om
                brow[lev] = k_p * k_p * H / om + k_p * k_p * du[lev] * G / (om * om)
                omv[lev] = om
                acv[lev] = abs(d2u[lev]) > tol
            _enter_lane(z, lane, p, lane < nlane, k_p, yh0[p], vh0[p], rows, lanes, state, out)
        _finish_group(z, p0, nlane, lanes, state, out)
    return out


@njit(nogil=True, cache=True, error_model="numpy")
def critical_scan(z, ia, ib, K, cK, sK, W, act, cur, tol):
    """The critical level of each pair, as :func:`solve` finds it, without the integration.

    Parameters are those of :func:`solve` (without the fields the forcing needs).
    Returns ``zc`` (shape (m,)): the upper level of the highest sign change (or
    zero) of ``Ω₂ = W − K U_K(z)`` at an active level, NaN where there is none;
    the same values as the ``zc`` of :func:`solve` on the same levels (the level
    ``l`` is recorded there when ``Ω₂`` changes sign between ``l − 1`` and ``l``
    with either active, or vanishes at an active ``l``; the last one recorded is
    the highest, which this scan finds from the top).
    """
    m = K.size
    nl = z.size
    zc_out = np.empty(m)
    omv = np.empty(nl)
    acv = np.empty(nl, dtype=np.bool_)
    u, v, d2u, d2v = cur[0], cur[3], cur[2], cur[5]
    for p in range(m):
        a = ia[p]
        b = ib[p]
        k_p, c_p, s_p, w_p = K[p], cK[p], sK[p], W[p]
        aca, acb = act[a], act[b]
        for lev in range(nl):
            # the expressions of solve, so that Ω₂ and the active flag are the same bits
            uk = u[lev] * c_p + v[lev] * s_p
            d2uk = d2u[lev] * c_p + d2v[lev] * s_p
            omv[lev] = w_p - k_p * uk
            acv[lev] = aca[lev] or acb[lev] or abs(d2uk) > tol
        zc = np.nan
        for lev in range(nl - 1, 0, -1):
            if ((np.sign(omv[lev - 1]) != np.sign(omv[lev])) and (acv[lev - 1] or acv[lev])) or (
                    omv[lev] == 0.0 and acv[lev]):
                zc = z[lev]
                break
        zc_out[p] = zc
    return zc_out
