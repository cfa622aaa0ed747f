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

With few columns the cost of a step is the overhead of a dozen array
operations on tiny arrays, not arithmetic.  For at most
``SCALAR_MAX_COLUMNS`` columns :func:`homogeneous` and :func:`forced`
therefore step each column with Python floats: the same operations in the
same order in IEEE double precision, so the same numbers to the last bit,
several times faster.  A column whose arithmetic leaves the
finite numbers (a division by zero, an overflow) falls back to the array
path, which follows NumPy's rules for infinities and NaN.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["homogeneous", "homogeneous_by_propagators", "forced", "rk4_homogeneous_step",
           "SCALAR_MAX_COLUMNS"]

SCALAR_MAX_COLUMNS = 12


def _step_sizes(h: NDArray, n: int) -> NDArray:
    h = np.asarray(h, dtype=float)
    if h.shape[0] != n:
        raise ValueError(f"vertical: {h.shape[0]} steps given for {n} intervals")
    return h


def _scalar_columns(c_nodes: NDArray, *arrays: NDArray) -> bool:
    """Whether the Python-float path applies: real float64 data and few columns."""
    if c_nodes.ndim != 2 or c_nodes.shape[1] > SCALAR_MAX_COLUMNS:
        return False
    return all(np.asarray(a).dtype == np.float64 for a in (c_nodes, *arrays))


def _column(x: NDArray, j: int) -> list[float]:
    """Column ``j`` of a (n, m) or (n, 1) array, or the whole of a (n,) array, as floats."""
    x = np.asarray(x)
    if x.ndim == 1:
        return x.tolist()
    return x[:, j if x.shape[1] > 1 else 0].tolist()


def _homogeneous_scalar(a_nodes, a_mid, h, w, dw, scale, keep):
    """One column of :func:`homogeneous` in Python floats (lists in, lists out)."""
    halves = [0.5 * x for x in h]
    sixths = [x / 6.0 for x in h]
    W, D, factors = [w], [dw], []
    for a0, am, a1, hi, half, sixth in zip(a_nodes[:-1], a_mid, a_nodes[1:], h, halves, sixths,
                                           strict=True):
        k1d = a0 * w
        k2w, k2d = dw + half * k1d, am * (w + half * dw)
        k3w, k3d = dw + half * k2d, am * (w + half * k2w)
        k4w, k4d = dw + hi * k3d, a1 * (w + hi * k3w)
        w = w + sixth * (dw + 2.0 * (k2w + k3w) + k4w)
        dw = dw + sixth * (k1d + 2.0 * (k2d + k3d) + k4d)
        s = abs(w) + abs(dw) / scale
        w, dw = w / s, dw / s
        if keep:
            W.append(w)
            D.append(dw)
            factors.append(s)
    if keep:
        # the logarithms as the array path forms them (numpy.log, then running sums)
        logs = np.zeros(len(W))
        logs[1:] = np.add.accumulate(np.log(np.array(factors)))
        return W, D, logs
    return w, dw


def _forced_scalar(c_n, c_m, a_n, a_m, b_n, b_m, h):
    """One column of :func:`forced` in Python floats."""
    Y = 0.0
    V = 0.0
    halves = [0.5 * x for x in h]
    sixths = [x / 6.0 for x in h]
    for c0, cm, c1, a0, am, a1, b0, bm, b1, hh, half, sixth in zip(
        c_n[:-1], c_m, c_n[1:], a_n[:-1], a_m, a_n[1:], b_n[:-1], b_m, b_n[1:], h, halves, sixths,
        strict=True,
    ):
        k1y, k1v = V - a0, c0 * Y + b0
        k2y, k2v = V + half * k1v - am, cm * (Y + half * k1y) + bm
        k3y, k3v = V + half * k2v - am, cm * (Y + half * k2y) + bm
        k4y, k4v = V + hh * k3v - a1, c1 * (Y + hh * k3y) + b1
        Y = Y + sixth * (k1y + 2.0 * (k2y + k3y) + k4y)
        V = V + sixth * (k1v + 2.0 * (k2v + k3v) + k4v)
    return Y, V - a_n[-1]


_FLOAT_TROUBLE = (ZeroDivisionError, OverflowError)


def homogeneous(
    c_nodes: NDArray,
    c_mid: NDArray,
    h: NDArray,
    y0: NDArray,
    v0: NDArray,
    scale: NDArray,
    *,
    keep: bool = False,
):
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
    if _scalar_columns(c_nodes, c_mid, h, y0, v0, scale):
        out = _homogeneous_columns(c_nodes, c_mid, h, y0, v0, scale, keep)
        if out is not None:
            return out
    elif not keep and _compiled_columns(c_nodes, c_mid, h, y0, v0, scale):
        m = c_nodes.shape[1]
        return _homogeneous_compiled(
            c_nodes, c_mid, np.broadcast_to(h.reshape(n, -1), (n, m)),
            *(np.broadcast_to(np.asarray(x, dtype=float), (m,)) for x in (y0, v0, scale)))
    return _homogeneous_arrays(c_nodes, c_mid, h, y0, v0, scale, keep)


def _compiled_columns(c_nodes: NDArray, *arrays) -> bool:
    """Whether the compiled path applies: real float64 data on a (n + 1, m) grid."""
    return c_nodes.ndim == 2 and all(np.asarray(a).dtype == np.float64
                                     for a in (c_nodes, *arrays))


@njit(inline="always", error_model="numpy")
def rk4_homogeneous_step(w, dw, hi, a0, am, a1, scale):  # pragma: no cover - compiled
    """One rescaled RK4 step of ``Y' = V, V' = c Y`` in compiled code: the operations of
    :func:`homogeneous` in the same order; returns ``(w, dw)`` divided by
    ``|w| + |dw|/scale`` and that factor."""
    half = 0.5 * hi
    k1w = dw
    k1d = a0 * w
    k2w = dw + half * k1d
    k2d = am * (w + half * k1w)
    k3w = dw + half * k2d
    k3d = am * (w + half * k2w)
    k4w = dw + hi * k3d
    k4d = a1 * (w + hi * k3w)
    w = w + hi / 6.0 * (k1w + 2.0 * (k2w + k3w) + k4w)
    dw = dw + hi / 6.0 * (k1d + 2.0 * (k2d + k3d) + k4d)
    s = np.abs(w) + np.abs(dw) / scale
    return w / s, dw / s, s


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


def _homogeneous_columns(c_nodes, c_mid, h, y0, v0, scale, keep):
    """:func:`homogeneous` column by column in Python floats; ``None`` if a column fails."""
    m = c_nodes.shape[1]
    n = c_mid.shape[0]
    y0, v0, scale = (np.broadcast_to(np.asarray(x, dtype=float), (m,)).tolist()
                     for x in (y0, v0, scale))
    cols = []
    try:
        for j in range(m):
            cols.append(_homogeneous_scalar(
                _column(c_nodes, j), _column(c_mid, j), _column(h, j),
                y0[j], v0[j], scale[j], keep))
    except _FLOAT_TROUBLE:
        return None
    if keep:
        return tuple(np.array([c[i] for c in cols]).T.reshape(n + 1, m) for i in range(3))
    return tuple(np.array([c[i] for c in cols]) for i in range(2))


def _mul(x, y):
    """Product of 2 × 2 matrices stored as tuples of arrays ``(a, b, c, d)``."""
    a1, b1, c1, d1 = x
    a2, b2, c2, d2 = y
    return (a1 * a2 + b1 * c2, a1 * b2 + b1 * d2, c1 * a2 + d1 * c2, c1 * b2 + d1 * d2)


def _rk4_step_matrices(c0: NDArray, cm: NDArray, h: NDArray):
    """RK4 propagators of ``y' = [[0, 1], [c, 0]] y`` for every step, as ``(a, b, c, d)``.

    With ``A(c)`` the system matrix at the start, middle and end of a step:
    ``K₁ = A₀``, ``K₂ = A_½(I + h/2 K₁)``, ``K₃ = A_½(I + h/2 K₂)``,
    ``K₄ = A₁(I + h K₃)``, ``M = I + h/6 (K₁ + 2K₂ + 2K₃ + K₄)``; each entry
    has shape (n, m).
    """
    zero = np.zeros_like(cm)
    one = np.ones_like(cm)
    A0 = (zero, one, c0[:-1], zero)
    Am = (zero, one, cm, zero)
    A1 = (zero, one, c0[1:], zero)

    def shifted(K, f):  # I + f K
        return (1.0 + f * K[0], f * K[1], f * K[2], 1.0 + f * K[3])

    K1 = A0
    K2 = _mul(Am, shifted(K1, 0.5 * h))
    K3 = _mul(Am, shifted(K2, 0.5 * h))
    K4 = _mul(A1, shifted(K3, h))
    f = h / 6.0
    return tuple(
        (1.0 if i in (0, 3) else 0.0) + f * (K1[i] + 2.0 * K2[i] + 2.0 * K3[i] + K4[i])
        for i in range(4)
    )


def _chain_product(M):
    """``M[n−1] ⋯ M[1] M[0]`` per column by pairwise products, up to a positive factor.

    The four entries are stacked in one array of shape (2, 2, n, m), so that
    every level of the pairwise product is a handful of array operations;
    each entry is still ``x₁y₁ + x₂y₂`` of the same two products, as in
    :func:`_mul`, and each level is divided by its largest entry.
    """
    P = np.stack(np.broadcast_arrays(*(np.asarray(x) for x in M))).reshape(
        (2, 2) + np.shape(M[0]))
    identity = np.array([1.0, 0.0, 0.0, 1.0]).reshape(2, 2, 1, *([1] * (P.ndim - 3)))
    while P.shape[2] > 1:
        if P.shape[2] % 2:
            pad = np.broadcast_to(identity, P.shape[:2] + (1,) + P.shape[3:])
            P = np.concatenate([P, pad], axis=2)
        left, right = P[:, :, 1::2], P[:, :, 0::2]
        # entry (i, k) of left · right: left[i, 0] right[0, k] + left[i, 1] right[1, k]
        P = left[:, 0:1] * right[0:1, :] + left[:, 1:2] * right[1:2, :]
        P = P / np.abs(P).max(axis=(0, 1))
    return P[0, 0, 0], P[0, 1, 0], P[1, 0, 0], P[1, 1, 0]


def homogeneous_by_propagators(
    c_nodes: NDArray, c_mid: NDArray, h: NDArray, y0: NDArray, v0: NDArray
) -> tuple[NDArray, NDArray]:
    """The top state of :func:`homogeneous`, up to a positive factor, without a step loop.

    The RK4 propagator of every step is formed at once and the propagators
    are multiplied pairwise (``log₂ n`` vectorised products, each rescaled):
    the same RK4 solution, faster when there are few columns ``m``.
    """
    h = _step_sizes(h, c_mid.shape[0])
    pa, pb, pc, pd = _chain_product(_rk4_step_matrices(c_nodes, c_mid, h))
    return pa * y0 + pb * v0, pc * y0 + pd * v0


def forced(
    c_nodes: NDArray,
    c_mid: NDArray,
    s1_nodes: NDArray,
    s1_mid: NDArray,
    s2_nodes: NDArray,
    s2_mid: NDArray,
    h: NDArray,
):
    """RK4 for ``Y' = V − s₁, V' = c Y + s₂`` started at rest at the lowest level.

    Shapes as in :func:`homogeneous` (``s₁``, ``s₂`` like ``c``).  No
    rescaling: the particular solution grows like the forcing.

    Returns
    -------
    (Y, Y') at the top, each (m,), with ``Y' = V − s₁(0)``.
    """
    n = c_mid.shape[0]
    h = _step_sizes(h, n)
    if _scalar_columns(c_nodes, c_mid, s1_nodes, s1_mid, s2_nodes, s2_mid, h):
        m = c_nodes.shape[1]
        cols = [
            _forced_scalar(*(_column(x, j) for x in (c_nodes, c_mid, s1_nodes, s1_mid,
                                                      s2_nodes, s2_mid, h)))
            for j in range(m)
        ]
        return np.array([c[0] for c in cols]), np.array([c[1] for c in cols])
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
