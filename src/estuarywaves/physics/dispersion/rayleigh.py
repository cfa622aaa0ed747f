r"""The Rayleigh equation integrated up a grid, and the root of its surface condition.

The vertical velocity amplitude ``ŵ(z)`` of a wave ``∝ exp(i(kx − ωt))`` on
the current ``U(z)`` obeys, as the first-order system ``y = (ŵ, ŵ')``,

.. math::

    y' = \begin{pmatrix} 0 & 1 \\ k^2 + \dfrac{kU''}{kU − ω} & 0 \end{pmatrix} y,

integrated upward with the classical fourth-order Runge-Kutta scheme from the
bed solution ``ŵ ∝ sinh k(z + h)`` (``e^{kz}`` in deep water; exact where
``U'' = 0``, see :mod:`estuarywaves.physics.water_column`).  The combined
kinematic-dynamic surface condition

.. math::

    ω^2 ŵ'(0) = (g k^2 − ω k U'(0))\, ŵ(0)

is solved for ``ln k`` by a secant iteration vectorised over frequencies, on
the residual ``(ω²ŵ' − (gk² − ωkU')ŵ)/(ω²|ŵ'| + gk²|ŵ|)`` at ``z = 0``.
The inputs every solve checks (frequencies, the profile's methods) are here too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import vertical
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.water_column import WaterColumn

__all__ = ["check_profile", "check_omega", "sample_column", "SampledColumn", "secant_roots",
           "propagate", "rayleigh_coefficient"]


def check_omega(omega: ArrayLike) -> NDArray[np.float64]:
    om = np.asarray(omega, dtype=float)
    if om.size == 0:
        raise ValueError("omega is empty; expected at least one frequency")
    bad = ~np.isfinite(om) | (om <= 0)
    if bad.any():
        raise ValueError(
            f"omega must be finite and > 0; got {np.asarray(om)[bad].ravel()[:5].tolist()} "
            f"({bad.sum()} bad value(s))"
        )
    return om


def check_profile(profile: Profile) -> None:
    """Raise ``TypeError`` unless ``profile`` provides ``U``, ``dU`` and ``d2U``."""
    for name in ("U", "dU", "d2U"):
        if not callable(getattr(profile, name, None)):
            raise TypeError(
                f"profile must provide {name}(z) (U, dU and d2U are all needed); "
                f"got {type(profile).__name__}"
            )


@dataclass(frozen=True)
class SampledColumn:
    """Profile sampled on the integration grids (nodes and midpoints)."""

    z: NDArray
    U0: NDArray
    d2U0: NDArray
    Um: NDArray
    d2Um: NDArray
    h: NDArray
    flat: bool
    dU0: NDArray


def sample_column(profile: Profile, z: NDArray) -> SampledColumn:
    zm = 0.5 * (z[1:] + z[:-1])
    u0, du0, d20 = profile.derivatives(z)
    um, _, d2m = profile.derivatives(zm)
    flat = bool(np.all(d20 == 0) and np.all(d2m == 0))
    return SampledColumn(z, u0, d20, um, d2m, np.diff(z, axis=0), flat, du0)


def rayleigh_coefficient(k: NDArray, omega: NDArray, U: NDArray, d2U: NDArray) -> NDArray:
    """``k² + kU''/(kU − ω)``."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return k**2 + k * d2U / (k * U - omega)


def propagate(k: NDArray, omega: NDArray, column: WaterColumn, col: SampledColumn, *,
              keep: bool = False) -> tuple[NDArray, NDArray]:
    """RK4 integration of the Rayleigh system up the grids ``col.z`` (n+1, m).

    :func:`estuarywaves.physics.vertical.homogeneous`, vectorised over columns;
    with ``keep`` the solution at every level, else the surface values (up to
    a positive factor, which the surface condition does not see).
    """
    z, h = col.z, col.h
    if col.flat:
        # U'' = 0: ŵ'' = k² ŵ, solved exactly by the bed solution
        if keep:
            return column.flat_modes(k, z)
        return column.bed_state(k, np.zeros_like(k))
    w, dw = column.bed_state(k, z[0])
    c0 = rayleigh_coefficient(k, omega, col.U0, col.d2U0)
    cm = rayleigh_coefficient(k, omega, col.Um, col.d2Um)
    out = vertical.homogeneous(c0, cm, h, w, dw, np.maximum(k, 1e-300), keep=keep)
    if keep:
        W, D, logs = out
        # stored values are the solution divided by exp(logs); undo relative to the top
        fac = np.exp(logs - logs[-1])
        return W * fac, D * fac
    return out


def _surface_residual(k, omega, column, col, g, du0):
    w, dw = propagate(k, omega, column, col)
    num = omega**2 * dw - (g * k**2 - omega * k * du0) * w
    den = omega**2 * np.abs(dw) + g * k**2 * np.abs(w)
    return num / den


def secant_roots(omega: ArrayLike, column: WaterColumn, g: float, k_guess: ArrayLike,
                 col: SampledColumn, tol: float = 1e-14, maxiter: int = 60,
                 du0: ArrayLike | None = None) -> tuple[NDArray, NDArray]:
    """Secant iteration on ``ln k`` of every column: ``(k, converged)``.

    Each column iterates on its own (its steps depend on its values only), in
    compiled code (:func:`_secant_compiled`) unless the profile is flat there
    (``U'' ≡ 0``: the bed solution, no integration).
    """
    if du0 is None:
        du0 = column.profile.dU(np.zeros_like(k_guess))
    omega = np.asarray(omega, dtype=float)
    shape = omega.shape
    du0 = np.broadcast_to(np.asarray(du0, dtype=float), shape)
    x0 = np.log(np.broadcast_to(np.asarray(k_guess, dtype=float), shape))
    if col.flat:
        return _secant_arrays(omega, column, g, x0, col, tol, maxiter, du0)
    m = omega.size
    z = np.asarray(col.z, dtype=float)
    z = np.broadcast_to(z.reshape(z.shape[0], -1), (z.shape[0], m))
    n = z.shape[0] - 1

    def cols(x, rows):
        return np.ascontiguousarray(np.broadcast_to(
            np.asarray(x, dtype=float).reshape(rows, -1), (rows, m)))

    h = cols(col.h, n)
    depth = np.nan if column.depth is None else float(column.depth)
    k, ok = _secant_compiled(omega.ravel(), x0.ravel(), np.ascontiguousarray(z[0]),
                             cols(col.U0, n + 1), cols(col.d2U0, n + 1), cols(col.Um, n),
                             cols(col.d2Um, n), h, depth, float(g), du0.ravel(), tol,
                             int(maxiter))
    return k.reshape(shape), ok.reshape(shape)


def _secant_arrays(omega, column, g, x0, col, tol, maxiter, du0):
    """:func:`secant_roots` vectorised over columns in NumPy (the flat case)."""
    x1 = x0 + 1e-3
    f0 = _surface_residual(np.exp(x0), omega, column, col, g, du0)
    f1 = _surface_residual(np.exp(x1), omega, column, col, g, du0)
    done = np.zeros(omega.shape, bool)
    for _ in range(maxiter):
        denom = f1 - f0
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(done | (denom == 0), 0.0, -f1 * (x1 - x0) / denom)
        step = np.clip(step, -0.5, 0.5)
        x0, f0 = x1, f1
        x1 = x1 + step
        f1 = _surface_residual(np.exp(x1), omega, column, col, g, du0)
        done |= np.abs(step) < tol
        if done.all():
            break
    ok = done & np.isfinite(x1) & (np.abs(f1) < 1e-9)
    return np.exp(x1), ok


@njit(nogil=True, cache=True, error_model="numpy")
def _residuals_compiled(k, omega, z_bottom, U0, d2U0, Um, d2Um, h, depth, g, du0,
                        out):  # pragma: no cover - compiled
    """Surface residuals of :func:`_surface_residual` of every column at wavenumbers ``k``.

    The bed state, then RK4 steps of ``ŵ'' = (k² + kU''/(kU − ω)) ŵ`` level by
    level, all columns in one inner loop (independent chains that the
    processor overlaps and vectorises), each step rescaled by
    ``|ŵ| + |ŵ'|/k`` (a positive factor, which the surface condition does not
    see); arrays are (levels, columns).
    """
    n = h.shape[0]
    m = k.size
    w = np.empty(m)
    dw = np.empty(m)
    a1 = np.empty(m)
    kk = np.empty(m)
    inv_scale = np.empty(m)
    for j in range(m):
        if np.isnan(depth):
            w[j] = 1.0
        else:
            w[j] = np.tanh(max(k[j] * (z_bottom[j] + depth), 0.0))
        dw[j] = k[j]
        kk[j] = k[j] * k[j]
        inv_scale[j] = 1.0 / max(k[j], 1e-300)
        a1[j] = kk[j] + k[j] * d2U0[0, j] / (k[j] * U0[0, j] - omega[j])
    for i in range(n):
        for j in range(m):
            kj = k[j]
            a0 = a1[j]
            am = kk[j] + kj * d2Um[i, j] / (kj * Um[i, j] - omega[j])
            an = kk[j] + kj * d2U0[i + 1, j] / (kj * U0[i + 1, j] - omega[j])
            ww, dd = vertical.rk4_step(w[j], dw[j], h[i, j], a0, am, an)
            inv = 1.0 / (np.abs(ww) + np.abs(dd) * inv_scale[j])
            w[j] = ww * inv
            dw[j] = dd * inv
            a1[j] = an
    for j in range(m):
        om2 = omega[j] * omega[j]
        num = om2 * dw[j] - (g * kk[j] - omega[j] * k[j] * du0[j]) * w[j]
        out[j] = num / (om2 * np.abs(dw[j]) + g * kk[j] * np.abs(w[j]))


@njit(nogil=True, cache=True, error_model="numpy")
def _secant_compiled(omega, x_start, z_bottom, U0, d2U0, Um, d2Um, h, depth, g, du0, tol,
                     maxiter):  # pragma: no cover - compiled
    """:func:`secant_roots` of every column in compiled code: ``(k, converged)``.

    Column ``j`` iterates ``x ← x − f·Δx/Δf`` on ``x = ln k`` (steps clipped to
    ±0.5) from ``x_start[j]`` and ``x_start[j] + 1e-3`` until a step is below
    ``tol``; converged also needs a finite root and ``|f| < 1e-9``.  The
    columns step together (:func:`_residuals_compiled`); a finished column
    keeps its root.
    """
    m = omega.size
    x0 = x_start.copy()
    x1 = x0 + 1e-3
    f0 = np.empty(m)
    f1 = np.empty(m)
    _residuals_compiled(np.exp(x0), omega, z_bottom, U0, d2U0, Um, d2Um, h, depth, g, du0, f0)
    _residuals_compiled(np.exp(x1), omega, z_bottom, U0, d2U0, Um, d2Um, h, depth, g, du0, f1)
    active = np.ones(m, dtype=np.bool_)
    done = np.zeros(m, dtype=np.bool_)
    f_new = np.empty(m)
    for _ in range(maxiter):
        for j in range(m):
            if not active[j]:
                continue
            denom = f1[j] - f0[j]
            step = 0.0 if denom == 0 else -f1[j] * (x1[j] - x0[j]) / denom
            if not np.isfinite(step):
                active[j] = False          # no root from here (NaN/inf residual)
                continue
            step = min(max(step, -0.5), 0.5)
            x0[j] = x1[j]
            f0[j] = f1[j]
            x1[j] = x1[j] + step
            if np.abs(step) < tol:
                done[j] = True
        _residuals_compiled(np.exp(x1), omega, z_bottom, U0, d2U0, Um, d2Um, h, depth, g, du0,
                            f_new)
        for j in range(m):
            if active[j]:
                f1[j] = f_new[j]
                if done[j]:
                    active[j] = False
        if not active.any():
            break
    ok = np.empty(m, dtype=np.bool_)
    for j in range(m):
        ok[j] = done[j] and np.isfinite(x1[j]) and np.abs(f1[j]) < 1e-9
    return np.exp(x1), ok
