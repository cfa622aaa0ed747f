r"""The continuum limit of a sea's leading-order statistics from kernels on a few components.

The leading-order third moment of a second-order sea is the double integral

.. math:: E[ζ₁²ζ₂] = 2 ∫∫ S(ω) S(ω') [A⁺ + A⁻](ω, ω') \, dω \, dω',

which ``N`` equal-energy components approximate by a sum.  Two things slow
that sum's convergence to ``O(1/N)``: the diagonal, where the discrete sea
sets ``A⁻_ii = 0`` (a constant level) while the continuum integrand has the
near-diagonal limit of ``A⁻`` there (the set-down on finite depth, the
Lagrangian correction of a surface-following hull); and filters that vary
over a few components (an instrument's high-pass acting on difference
frequencies, a band edge).  Here:

* :func:`continuum_diagonal` is that limit, ``A⁻(ω_i, ω → ω_i)``, from the
  off-diagonal entries of each row: the mean of the two one-sided linear
  extrapolations ``2A_{i,i∓1} − A_{i,i∓2}``, exact for a kernel linear on
  each side of the diagonal (as ``−|k_i − k_j|/4`` is);
* :func:`refined_sea` puts a sea's kernels, computed on ``N`` components (the
  costly part), onto ``M ≥ N`` equal-energy components of the same spectrum
  by bilinear interpolation in ``(ω_i, ω_j)`` of ``A±/(k_i + k_j)`` (which is
  ``1/4`` for ``A⁺`` in deep water without current, and varies slowly on a
  current; the diagonal of ``A⁻`` taking its continuum limit), with the
  wavenumbers solved at the new frequencies.
  The sensor's hull and filter are then applied at the ``M`` frequencies.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["QUADRATURE_COMPONENTS", "continuum_diagonal"]

#: Fewest components of the quadrature of a leading-order statistic.
QUADRATURE_COMPONENTS = 256


def continuum_diagonal(a_minus: ArrayLike) -> NDArray[np.float64]:
    """``A⁻(ω_i, ω → ω_i)`` of every row from its off-diagonal entries (module docstring).

    Parameters
    ----------
    a_minus : array_like, shape (N, N)
        Difference kernel (its diagonal is ignored), N >= 3.
    """
    am = np.asarray(a_minus, dtype=float)
    n = am.shape[0]
    if am.shape != (n, n) or n < 3:
        raise ValueError(f"continuum_diagonal: a square kernel of at least 3 rows expected, "
                         f"got {am.shape}")
    i = np.arange(n)
    left = np.full(n, np.nan)
    right = np.full(n, np.nan)
    left[2:] = 2.0 * am[i[2:], i[2:] - 1] - am[i[2:], i[2:] - 2]
    right[:-2] = 2.0 * am[i[:-2], i[:-2] + 1] - am[i[:-2], i[:-2] + 2]
    both = np.stack([left, right])
    return np.nanmean(both, axis=0)
