r"""Critical levels: where a wave's intrinsic frequency vanishes on a curved current.

At a level where

.. math::

    Ω(z) = ω − kU(z) = 0 \quad\text{and}\quad U''(z) ≠ 0

the Rayleigh equation ``(kU − ω)(ŵ'' − k²ŵ) − kU''ŵ = 0`` is singular and the
inviscid neutral mode does not exist.  Such levels are found on a grid as the
highest sign change of ``Ω`` between levels where ``|U''|`` is not negligible
(``|U''| > 10⁻¹⁰ max|U'|/|z_b|``); :class:`CriticalLayerError` and
:class:`CriticalLayerWarning` report them.  A linear profile has no singular
term and never has one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from estuarywaves.runtime.errors import DataError, EstuaryWavesWarning

__all__ = ["CriticalLayerError", "CriticalLayerWarning", "highest_sign_change",
           "critical_levels_of"]


class CriticalLayerError(DataError):
    """A critical level ``ω = kU(z)`` with ``U'' ≠ 0`` lies in the water column.

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.5, 2.6, 8)
    >>> try:
    ...     ew.kernels(omega, ew.exponential(2.5, -0.3), g=1.0, on_critical="raise")
    ... except ew.CriticalLayerError as err:
    ...     print(str(err).split(":")[0])
    4 frequency pair(s) have a critical layer (W/K = U(z) where U'' ≠ 0)
    """


class CriticalLayerWarning(EstuaryWavesWarning, RuntimeWarning):
    """Critical levels were found and treated as documented.

    Examples
    --------
    >>> import warnings
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.5, 2.6, 8)
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     a_plus, a_minus = ew.kernels(omega, ew.exponential(2.5, -0.3), g=1.0)
    >>> [w.category.__name__ for w in caught]
    ['CriticalLayerWarning']
    >>> int((a_minus == 0).sum()) - omega.size  # the omitted entries, off the diagonal
    8
    """


def highest_sign_change(values: NDArray, curved: NDArray, z: NDArray) -> NDArray:
    """Highest level where ``values`` changes sign between levels with ``U'' ≠ 0``.

    Parameters
    ----------
    values : ndarray, shape (n, m)
        An intrinsic frequency ``ω − kU(z)`` per level (rows, ascending ``z``)
        and column.
    curved : ndarray of bool, shape (n,) or (n, m)
        Levels where ``|U''|`` is not negligible.
    z : ndarray, shape (n,) or (n, m)
        The levels.

    Returns
    -------
    ndarray, shape (m,)
        The upper level of the highest sign change, NaN where there is none.
    """
    if curved.ndim == 1:
        curved = curved[:, None]
    sgn = np.sign(values)
    change = (sgn[1:] != sgn[:-1]) & (curved[1:] | curved[:-1])
    change |= (values[1:] == 0) & curved[1:]
    out = np.full(values.shape[1], np.nan)
    has = change.any(axis=0)
    if has.any():
        idx = change.shape[0] - 1 - np.argmax(change[::-1], axis=0)
        cols = np.flatnonzero(has)
        zz = z if z.ndim == 2 else np.broadcast_to(z[:, None], values.shape)
        out[cols] = zz[idx[cols] + 1, cols]
    return out


def _critical_levels(k, omega, profile, z):
    """Highest depth where ``ω − kU`` changes sign with ``U'' ≠ 0`` (NaN if none)."""
    return critical_levels_of(k, omega, profile.U(z), profile.dU(z), profile.d2U(z), z)


def critical_levels_of(k: NDArray, omega: NDArray, U: NDArray, dU: NDArray, d2U: NDArray,
                       z: NDArray) -> NDArray:
    """:func:`_critical_levels` from the profile's values on the levels ``z``."""
    omz = omega - k * U
    scale = np.max(np.abs(dU), axis=0) / np.maximum(np.abs(z[0]), 1e-300)
    curved = np.abs(d2U) > 1e-10 * np.maximum(scale, 1e-300)
    return highest_sign_change(omz, curved, z)
