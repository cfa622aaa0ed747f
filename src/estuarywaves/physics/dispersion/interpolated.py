r"""``k(ω)`` from a Chebyshev interpolant of dispersion solves.

A mapping between frames (:mod:`estuarywaves.fielddata.frames`) solves the
dispersion relation on Chebyshev nodes in ``ln k₀`` (``k₀(ω)`` the still-water
wavenumber, :func:`~estuarywaves.physics.still_water.no_current_wavenumber`)
and interpolates ``r = k(ω)/k₀(ω)``:

.. math::

    k(ω) = k₀(ω)\, \tilde r(\ln k₀), \qquad
    \tilde r(x) = \sum_j c_j T_j(t), \quad
    t = \frac{x - (x_{lo} + x_{hi})/2}{(x_{hi} - x_{lo})/2}.

:class:`InterpolatedDispersion` carries that interpolant, so that later
computations on the same current (the narrow-band coefficients of
:mod:`estuarywaves.physics.second_order.coefficients`) take ``k`` from it
instead of solving again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.still_water import no_current_wavenumber

__all__ = ["InterpolatedDispersion", "clenshaw"]


@njit(nogil=True, cache=True)
def clenshaw(coef, t):  # pragma: no cover - compiled
    """``Σ_j coef_j T_j(t)`` at every ``t`` (Clenshaw's recurrence)."""
    out = np.empty(t.size)
    n = coef.size
    for p in range(t.size):
        tt = t[p]
        b1 = 0.0
        b2 = 0.0
        for j in range(n - 1, 0, -1):
            b0 = coef[j] + 2.0 * tt * b1 - b2
            b2 = b1
            b1 = b0
        out[p] = coef[0] + tt * b1 - b2
    return out


@dataclass(frozen=True)
class InterpolatedDispersion:
    """``k(ω)`` in the engine's frame from the interpolant a mapping found its roots on.

    ``k = k₀(ω) r̃(ln k₀)`` (module docstring) on ``omega_lo ≤ ω ≤ omega_hi``
    (rad/s): within the interpolant tolerance of
    :mod:`estuarywaves.fielddata.frames` of the dispersion solves at its nodes;
    a solve at other frequencies, on its own grids, differs from it by that
    solve's discretization error (at most 5 % of its Richardson estimate, measured
    on the demo's sea states).  ``coef`` are the Chebyshev coefficients of ``r̃``
    on ``[lk_lo, lk_hi]`` in ``ln k₀``.
    """

    coef: NDArray[np.float64]
    lk_lo: float
    lk_hi: float
    omega_lo: float
    omega_hi: float
    g: float
    depth: float | None

    def covers(self, omega: ArrayLike) -> bool:
        """Whether every ``omega`` lies in the interpolant's range."""
        om = np.asarray(omega, dtype=float)
        return bool(np.all((om >= self.omega_lo) & (om <= self.omega_hi)))

    def __call__(self, omega: ArrayLike) -> NDArray[np.float64]:
        """``k`` (1/m) at ``omega`` (rad/s, within the range; any shape)."""
        om = np.asarray(omega, dtype=float)
        k0 = no_current_wavenumber(om.ravel(), self.g, self.depth)
        t = (np.log(k0) - 0.5 * (self.lk_lo + self.lk_hi)) / (0.5 * (self.lk_hi - self.lk_lo))
        return (k0 * clenshaw(self.coef, np.ascontiguousarray(t))).reshape(om.shape)
