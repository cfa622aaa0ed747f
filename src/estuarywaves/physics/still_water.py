"""Linear waves without current: the still-water dispersion relation on any depth.

``ω² = g k tanh kh`` (``ω² = g k`` in deep water, ``depth=None``), the phase
and group velocities it implies, and nothing else: the module depends on
numpy alone, so that every other module (profiles, solvers, theory) can use
it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["no_current_wavenumber", "phase_to_group_ratio", "steepness"]


def no_current_wavenumber(
    omega: ArrayLike, g: float = 9.81, depth: float | None = None
) -> NDArray[np.float64]:
    """Wavenumber of ``ω² = g k tanh kh`` (``k = ω²/g`` in deep water).

    Newton's method from the explicit approximation of Fenton & McKee (1990),
    ``kh ≈ x / tanh(x^{3/4})^{2/3}`` with ``x = ω²h/g``, to round-off
    (relative change < 1e-15, at most 50 iterations); vectorised.

    Parameters
    ----------
    omega : array_like
        Angular frequencies, > 0 (rad/s).
    g : float
        Gravitational acceleration (m/s²).
    depth : float or None
        Water depth ``h`` (m); ``None`` for deep water.

    Returns
    -------
    ndarray
        ``k`` (1/m), same shape as ``omega``.
    """
    om = np.asarray(omega, dtype=float)
    if om.size and not np.all(np.isfinite(om) & (om > 0)):
        raise ValueError("no_current_wavenumber: omega must be finite and > 0")
    k_deep = om**2 / g
    if depth is None:
        return k_deep
    h = float(depth)
    x = k_deep * h
    kh = x / np.tanh(x**0.75) ** (2.0 / 3.0)
    for _ in range(50):
        t = np.tanh(kh)
        f = kh * t - x
        df = t + kh * (1.0 - t * t)
        step = f / df
        kh = kh - step
        if np.all(np.abs(step) <= 1e-15 * kh):
            break
    return kh / h


def phase_to_group_ratio(k: ArrayLike, depth: float | None = None) -> NDArray[np.float64]:
    """``c/c_g = 2/(1 + 2kh/sinh 2kh)`` of still-water waves (2 in deep water).

    Parameters
    ----------
    k : array_like
        Wavenumbers, 1/m (> 0).
    depth : float or None
        Water depth, m.
    """
    k = np.asarray(k, dtype=float)
    if depth is None:
        return np.full(k.shape, 2.0)
    x = 2.0 * k * float(depth)
    with np.errstate(over="ignore"):
        ratio = np.where(x < 700.0, x / np.sinh(np.minimum(x, 700.0)), 0.0)
    return 2.0 / (1.0 + ratio)


def steepness(k: ArrayLike, hs: ArrayLike) -> NDArray[np.float64] | float:
    """Steepness ``ε = k Hs / 2`` of waves of wavenumber ``k`` (1/m) and height ``Hs`` (m).

    With ``k = k_p``, the wavenumber of the peak frequency on the current and
    depth, it is the bulk steepness of a sea state (the paper's ε = 0.14).
    """
    out = 0.5 * np.asarray(k, dtype=float) * np.asarray(hs, dtype=float)
    return float(out) if out.ndim == 0 else out
