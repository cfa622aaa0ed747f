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
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import vertical
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.water_column import WaterColumn

__all__ = ["check_profile"]


def _check_omega(omega: ArrayLike) -> NDArray[np.float64]:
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
class _Column:
    """Profile sampled on the integration grids (nodes and midpoints)."""

    z: NDArray
    U0: NDArray
    d2U0: NDArray
    Um: NDArray
    d2Um: NDArray
    h: NDArray
    flat: bool


def _column(profile: Profile, z: NDArray) -> _Column:
    zm = 0.5 * (z[1:] + z[:-1])
    d20 = profile.d2U(z)
    d2m = profile.d2U(zm)
    flat = bool(np.all(d20 == 0) and np.all(d2m == 0))
    return _Column(z, profile.U(z), d20, profile.U(zm), d2m, np.diff(z, axis=0), flat)


def _rayleigh_coefficient(k, omega, U, d2U):
    """``k² + kU''/(kU − ω)``."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return k**2 + k * d2U / (k * U - omega)


#: Fewer columns than this take the surface values from the pairwise product of the step
#: propagators (:func:`estuarywaves.physics.vertical.homogeneous_by_propagators`).
_TREE_MAX_COLUMNS = 48


def _propagate(k, omega, column: WaterColumn, col: _Column, *, keep=False):
    """RK4 integration of the Rayleigh system up the grids ``col.z`` (n+1, m).

    Without ``keep`` and for few columns only the surface values are needed:
    :func:`estuarywaves.physics.vertical.homogeneous_by_propagators` forms the step
    propagators for all steps at once and multiplies them pairwise (the same
    RK4 solution up to a positive factor, which the surface condition does not
    see), avoiding a Python loop over steps.  Otherwise
    :func:`estuarywaves.physics.vertical.homogeneous` steps level by level, vectorised
    over columns.
    """
    z, h = col.z, col.h
    if col.flat:
        # U'' = 0: ŵ'' = k² ŵ, solved exactly by the bed solution
        if keep:
            return column.flat_modes(k, z)
        return column.bed_state(k, np.zeros_like(k))
    w, dw = column.bed_state(k, z[0])
    c0 = _rayleigh_coefficient(k, omega, col.U0, col.d2U0)
    cm = _rayleigh_coefficient(k, omega, col.Um, col.d2Um)
    if not keep and k.size < _TREE_MAX_COLUMNS:
        return vertical.homogeneous_by_propagators(c0, cm, h, w, dw)
    out = vertical.homogeneous(c0, cm, h, w, dw, np.maximum(k, 1e-300), keep=keep)
    if keep:
        W, D, logs = out
        # stored values are the solution divided by exp(logs); undo relative to the top
        fac = np.exp(logs - logs[-1])
        return W * fac, D * fac
    return out


def _surface_residual(k, omega, column, col, g, du0):
    w, dw = _propagate(k, omega, column, col)
    num = omega**2 * dw - (g * k**2 - omega * k * du0) * w
    den = omega**2 * np.abs(dw) + g * k**2 * np.abs(w)
    return num / den


def _secant(omega, column, g, k_guess, col, tol=1e-14, maxiter=60, du0=None):
    if du0 is None:
        du0 = column.profile.dU(np.zeros_like(k_guess))
    x0 = np.log(k_guess)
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
