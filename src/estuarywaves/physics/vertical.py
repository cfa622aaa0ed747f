r"""The vertical integrator shared by the linear and second-order solvers.

Every vertical problem of the engine is a Rayleigh-type system for a state
``(Y, V)`` on levels ``z_0 < z_1 < … < z_n = 0`` of a water column,

.. math::

    Y' = V - s_1(z), \qquad V' = c(z)\, Y + s_2(z),

with the coefficient ``c = K² − K U''/Ω`` (``Ω`` the intrinsic frequency of
the component) and, for a forced (second-order) problem, the forcing terms
``s_1, s_2``.  The homogeneous problem (``s_1 = s_2 = 0``) gives the linear
modes and the homogeneous part of a bound component; the forced one, started
at rest, its particular part.

Both are integrated with the classical fourth-order Runge-Kutta scheme on
the given levels.  Coefficients are needed at every node and at every step
midpoint: arrays ``*_nodes`` of shape ``(n + 1, m)`` and ``*_mid`` of shape
``(n, m)`` for ``m`` independent columns (frequencies or pairs), steps ``h``
of shape ``(n,)`` or ``(n, m)``.  The homogeneous solution is rescaled at
every step to stay O(1) (``|Y| + |V|/scale``); the surface condition only
needs it up to a positive factor, and :func:`homogeneous` can return the
logarithms of the factors to undo it.

Real float64 problems are stepped in compiled code, column by column
(:func:`rk4_homogeneous_step`; :data:`COMPILED`): the operations of the
array path in the same order in IEEE double precision (no fast math), so the
same numbers to the last bit, without the overhead of a dozen array
operations per step on tiny arrays; a division by zero or an overflow gives
the infinities and NaN of NumPy's rules there too.  Other data (complex
coefficients) take the array path.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["homogeneous", "forced", "rk4_step", "rk4_homogeneous_step", "rk4_forced_step",
           "COMPILED"]

#: Whether real float64 problems are stepped in compiled code (else on the array path,
#: which gives the same bits; kept for tests).
COMPILED = True


def _step_sizes(h: NDArray, n: int) -> NDArray:
    h = np.asarray(h, dtype=float)
    if h.shape[0] != n:
        raise ValueError(f"vertical: {h.shape[0]} steps given for {n} intervals")
    return h


def homogeneous(
    c_nodes: NDArray,
    c_mid: NDArray,
    h: NDArray,
    y0: NDArray,
    v0: NDArray,
    scale: NDArray,
    *,
    keep: bool = False,
) -> tuple[NDArray, NDArray] | tuple[NDArray, NDArray, NDArray]:
    """RK4 for ``Y' = V, V' = c Y`` from ``(y0, v0)`` at the lowest level.

    Parameters
    ----------
    c_nodes, c_mid : ndarray, shapes (n + 1, m) and (n, m)
        The coefficient at the levels and at the step midpoints.
    h : ndarray, shape (n,) or (n, m)
        Step lengths.
    y0, v0 : ndarray, shape (m,)
        Initial state.
    scale : ndarray, shape (m,)
        Wavenumber scale of the rescaling norm ``|Y| + |V|/scale`` (> 0).
    keep : bool
        Also return the solution at every level.

    Returns
    -------
    (Y, V) at the top, each (m,); with ``keep``, ``(Y, V, log_factor)`` of
    shape (n + 1, m), where the true solution is ``(Y, V)·exp(log_factor)``.
    """
    n = c_mid.shape[0]
    h = _step_sizes(h, n)
    if COMPILED and _compiled_columns(c_nodes, c_mid, h, y0, v0, scale):
        m = c_nodes.shape[1]
        args = (c_nodes, c_mid, np.broadcast_to(h.reshape(n, -1), (n, m)),
                *(np.broadcast_to(np.asarray(x, dtype=float), (m,)) for x in (y0, v0, scale)))
        if not keep:
            return _homogeneous_compiled(*args)
        W, D, factors = _homogeneous_kept_compiled(*args)
        # the logarithms as the array path forms them: running sums of numpy.log
        logs = np.zeros(W.shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            np.cumsum(np.log(factors), axis=0, out=logs[1:])
        return W, D, logs
    return _homogeneous_arrays(c_nodes, c_mid, h, y0, v0, scale, keep)


def _compiled_columns(c_nodes: NDArray, *arrays) -> bool:
    """Whether the compiled path applies: real float64 data on a (n + 1, m) grid."""
    return c_nodes.ndim == 2 and all(np.asarray(a).dtype == np.float64
                                     for a in (c_nodes, *arrays))


@njit(inline="always", error_model="numpy")
def rk4_step(w, dw, hi, a0, am, a1):  # pragma: no cover - compiled
    """One RK4 step of ``Y' = V, V' = c Y`` (``c`` = ``a0``, ``am``, ``a1`` at the start,
    middle and end) in compiled code: the operations of :func:`homogeneous` in the same
    order, without its rescaling."""
    half = 0.5 * hi
    k1w = dw
    k1d = a0 * w
    k2w = dw + half * k1d
    k2d = am * (w + half * k1w)
    k3w = dw + half * k2d
    k3d = am * (w + half * k2w)
    k4w = dw + hi * k3d
    k4d = a1 * (w + hi * k3w)
    return (w + hi / 6.0 * (k1w + 2.0 * (k2w + k3w) + k4w),
            dw + hi / 6.0 * (k1d + 2.0 * (k2d + k3d) + k4d))


@njit(inline="always", error_model="numpy")
def rk4_homogeneous_step(w, dw, hi, a0, am, a1, scale):  # pragma: no cover - compiled
    """One rescaled RK4 step of ``Y' = V, V' = c Y`` in compiled code (:func:`rk4_step`);
    returns ``(w, dw)`` divided by ``|w| + |dw|/scale`` and that factor."""
    w, dw = rk4_step(w, dw, hi, a0, am, a1)
    s = np.abs(w) + np.abs(dw) / scale
    return w / s, dw / s, s


@njit(inline="always", error_model="numpy")
def rk4_forced_step(Y, V, hh, c0, cm, c1, a0, am, a1, b0, bm, b1):  # pragma: no cover
    """One RK4 step of ``Y' = V − s₁, V' = c Y + s₂`` in compiled code (``c``, ``s₁ = a``,
    ``s₂ = b`` at the start, middle and end): the operations of :func:`forced` in the
    same order."""
    half = 0.5 * hh
    k1y = V - a0
    k1v = c0 * Y + b0
    k2y = V + half * k1v - am
    k2v = cm * (Y + half * k1y) + bm
    k3y = V + half * k2v - am
    k3v = cm * (Y + half * k2y) + bm
    k4y = V + hh * k3v - a1
    k4v = c1 * (Y + hh * k3y) + b1
    return (Y + hh / 6.0 * (k1y + 2.0 * (k2y + k3y) + k4y),
            V + hh / 6.0 * (k1v + 2.0 * (k2v + k3v) + k4v))


@njit(nogil=True, cache=True, error_model="numpy")
def _homogeneous_compiled(c_nodes, c_mid, h, y0, v0, scale):  # pragma: no cover - compiled
    """:func:`homogeneous` without ``keep``, column by column: the operations of the array
    path in the same order, so the same numbers to the last bit (IEEE, no fast math)."""
    n, m = c_mid.shape
    w_out = np.empty(m)
    d_out = np.empty(m)
    for j in range(m):
        w = y0[j]
        dw = v0[j]
        sc = scale[j]
        for i in range(n):
            w, dw, _ = rk4_homogeneous_step(w, dw, h[i, j], c_nodes[i, j], c_mid[i, j],
                                            c_nodes[i + 1, j], sc)
        w_out[j] = w
        d_out[j] = dw
    return w_out, d_out


@njit(nogil=True, cache=True, error_model="numpy")
def _homogeneous_kept_compiled(c_nodes, c_mid, h, y0, v0, scale):  # pragma: no cover - compiled
    """:func:`homogeneous` with ``keep``: the rescaled state at every level and the factors
    ``|Y| + |V|/scale`` of every step (shapes (n + 1, m), (n + 1, m), (n, m))."""
    n, m = c_mid.shape
    W = np.empty((n + 1, m))
    D = np.empty((n + 1, m))
    factors = np.empty((n, m))
    for j in range(m):
        w = y0[j]
        dw = v0[j]
        sc = scale[j]
        W[0, j] = w
        D[0, j] = dw
        for i in range(n):
            w, dw, f = rk4_homogeneous_step(w, dw, h[i, j], c_nodes[i, j], c_mid[i, j],
                                            c_nodes[i + 1, j], sc)
            W[i + 1, j] = w
            D[i + 1, j] = dw
            factors[i, j] = f
    return W, D, factors


def _homogeneous_arrays(c_nodes, c_mid, h, y0, v0, scale, keep):
    """:func:`homogeneous` with NumPy arrays, all columns at once."""
    n = c_mid.shape[0]
    w, dw = y0, v0
    if keep:
        W = np.empty(c_nodes.shape)
        D = np.empty(c_nodes.shape)
        logs = np.zeros(c_nodes.shape)
        W[0], D[0] = w, dw
    for i in range(n):
        hi = h[i]
        a0, am, a1 = c_nodes[i], c_mid[i], c_nodes[i + 1]
        half = 0.5 * hi
        k1w, k1d = dw, a0 * w
        k2w, k2d = dw + half * k1d, am * (w + half * k1w)
        k3w, k3d = dw + half * k2d, am * (w + half * k2w)
        k4w, k4d = dw + hi * k3d, a1 * (w + hi * k3w)
        w = w + hi / 6.0 * (k1w + 2.0 * (k2w + k3w) + k4w)
        dw = dw + hi / 6.0 * (k1d + 2.0 * (k2d + k3d) + k4d)
        s = np.abs(w) + np.abs(dw) / scale
        w, dw = w / s, dw / s
        if keep:
            W[i + 1], D[i + 1] = w, dw
            logs[i + 1] = logs[i] + np.log(s)
    if keep:
        return W, D, logs
    return w, dw


def forced(
    c_nodes: NDArray,
    c_mid: NDArray,
    s1_nodes: NDArray,
    s1_mid: NDArray,
    s2_nodes: NDArray,
    s2_mid: NDArray,
    h: NDArray,
) -> tuple[NDArray, NDArray]:
    """RK4 for ``Y' = V − s₁, V' = c Y + s₂`` started at rest at the lowest level.

    Shapes as in :func:`homogeneous` (``s₁``, ``s₂`` like ``c``).  No
    rescaling: the particular solution grows like the forcing.

    Returns
    -------
    (Y, Y') at the top, each (m,), with ``Y' = V − s₁(0)``.
    """
    n = c_mid.shape[0]
    h = _step_sizes(h, n)
    if COMPILED and c_nodes.ndim == 2 and _compiled_columns(c_nodes, c_mid, s1_nodes, s1_mid,
                                                            s2_nodes, s2_mid, h):
        m = c_nodes.shape[1]
        return _forced_compiled(c_nodes, c_mid, s1_nodes, s1_mid, s2_nodes, s2_mid,
                                np.broadcast_to(h.reshape(n, -1), (n, m)))
    shape = c_nodes.shape[1:]
    Y = np.zeros(shape)
    V = np.zeros(shape)
    for i in range(n):
        hh = h[i]
        half = 0.5 * hh
        c0, cm, c1 = c_nodes[i], c_mid[i], c_nodes[i + 1]
        a0, am, a1 = s1_nodes[i], s1_mid[i], s1_nodes[i + 1]
        b0, bm, b1 = s2_nodes[i], s2_mid[i], s2_nodes[i + 1]
        k1y, k1v = V - a0, c0 * Y + b0
        y2, v2 = Y + half * k1y, V + half * k1v
        k2y, k2v = v2 - am, cm * y2 + bm
        y3, v3 = Y + half * k2y, V + half * k2v
        k3y, k3v = v3 - am, cm * y3 + bm
        y4, v4 = Y + hh * k3y, V + hh * k3v
        k4y, k4v = v4 - a1, c1 * y4 + b1
        Y = Y + hh / 6.0 * (k1y + 2.0 * (k2y + k3y) + k4y)
        V = V + hh / 6.0 * (k1v + 2.0 * (k2v + k3v) + k4v)
    return Y, V - s1_nodes[-1]


@njit(nogil=True, cache=True, error_model="numpy")
def _forced_compiled(c_n, c_m, a_n, a_m, b_n, b_m, h):  # pragma: no cover - compiled
    """:func:`forced` column by column: the operations of the array path in the same order."""
    n, m = c_m.shape
    Y_out = np.empty(m)
    D_out = np.empty(m)
    for j in range(m):
        Y = 0.0
        V = 0.0
        for i in range(n):
            Y, V = rk4_forced_step(Y, V, h[i, j], c_n[i, j], c_m[i, j], c_n[i + 1, j],
                                   a_n[i, j], a_m[i, j], a_n[i + 1, j], b_n[i, j], b_m[i, j],
                                   b_n[i + 1, j])
        Y_out[j] = Y
        D_out[j] = V - a_n[n, j]
    return Y_out, D_out
