"""A few entries of the second-order kernels, without the full matrices.

The narrow-band theory needs three kernel entries of the spectral-mean wave:
the Stokes coefficient ``A⁺(ω, ω)`` and the two symmetric difference pairs of
the set-down limit (:func:`estuarywaves.physics.second_order.narrowband_coefficients`).
:func:`estuarywaves.physics.second_order.kernels` solves all ``N(N + 1)/2`` sum and
``N(N − 1)/2`` difference pairs of its frequencies.  Every pair is an
independent vertical problem on a grid and linear modes shared by all pairs,
so :func:`kernel_entries` builds the same wavenumbers, grid and linear modes
and solves only the requested pairs: the entries equal those of
:func:`~estuarywaves.physics.second_order.kernels` (with ``estimate_error=False``)
to the last bit, at a fraction of the cost.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

import estuarywaves.physics.second_order.solver as solver
from estuarywaves.physics import dispersion
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.water_column import water_column

__all__ = ["kernel_entries"]


def _pair_indices(pairs: Sequence[tuple[int, int]], sign: int, n: int):
    """``(ia, ib)`` in the convention of the kernel solver (difference: ``ia`` higher)."""
    p = np.asarray(pairs, dtype=int).reshape(-1, 2)
    if p.size and (p.min() < 0 or p.max() >= n):
        raise ValueError(f"kernel_entries: pair index out of range for {n} frequencies")
    lo, hi = np.minimum(p[:, 0], p[:, 1]), np.maximum(p[:, 0], p[:, 1])
    if sign < 0 and np.any(lo == hi):
        raise ValueError("kernel_entries: a difference pair needs two distinct frequencies")
    return (lo, hi) if sign > 0 else (hi, lo)


def kernel_entries(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    plus: Sequence[tuple[int, int]] = (),
    minus: Sequence[tuple[int, int]] = (),
    n_steps: int = solver.PAIR_STEPS,
    on_critical: str = "omit",
    wavenumbers: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_]]:
    """Entries ``A⁺[i, j]`` and ``A⁻[i, j]`` of :func:`~estuarywaves.physics.second_order.kernels`.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Component frequencies, as for :func:`~estuarywaves.physics.second_order.kernels`
        (strictly increasing, > 0); they set the wavenumbers and the shared
        vertical grid, hence the values of the entries.
    profile : Profile
    g : float
    depth : float or None
    plus : sequence of (i, j)
        Sum pairs wanted (any order, ``i = j`` allowed).
    minus : sequence of (i, j)
        Difference pairs wanted (``i ≠ j``).
    n_steps : int
        RK4 steps, as for :func:`~estuarywaves.physics.second_order.kernels`.
    on_critical : {"omit", "raise"}
        Requested pairs with a critical layer or near the free-wave resonance
        are set to 0 with a :class:`~estuarywaves.physics.dispersion.CriticalLayerWarning`
        (``"omit"``) or raise :class:`~estuarywaves.physics.dispersion.CriticalLayerError`.
    wavenumbers : array_like, shape (N,), optional
        ``k`` of ``omega`` where already known (e.g. from the interpolant of a
        spectrum's mapping, :class:`~estuarywaves.physics.dispersion.InterpolatedDispersion`);
        else solved (:func:`~estuarywaves.physics.dispersion.wavenumber`).  The
        entries are those of :func:`~estuarywaves.physics.second_order.kernels` to
        the last bit only with the solved ``k``.

    Returns
    -------
    a_plus, a_minus : ndarray, shapes (len(plus),) and (len(minus),)
        The entries (1/m), equal to those of ``kernels(omega, profile, g,
        depth, n_steps=n_steps, estimate_error=False)``.
    omitted_plus, omitted_minus : ndarray of bool
        Entries set to 0 (``KernelInfo.omitted_plus`` / ``omitted_minus``).
    """
    if on_critical not in ("omit", "raise"):
        raise ValueError(f"on_critical must be 'omit' or 'raise', got {on_critical!r}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    dispersion.check_profile(profile)
    om = solver.check_component_frequencies(omega)
    column = water_column(profile, depth)
    h = column.depth
    k = solver.component_wavenumbers(om, profile, g, h, wavenumbers, "kernel_entries")
    curved = solver.is_curved(profile)
    if curved:
        z = solver.pair_grid(column, k, n_steps)
    else:
        z = np.array([float(column.start_level(-dispersion.DEPTH_FACTOR / k.min())), 0.0])
    modes = dispersion.linear_modes(om, k, profile, z, h)
    values, omitted, bad_pairs = [], [], []
    for sign, pairs in ((1, plus), (-1, minus)):
        ia, ib = _pair_indices(pairs, sign, om.size)
        if ia.size == 0:
            values.append(np.zeros(0))
            omitted.append(np.zeros(0, bool))
            continue
        val, zc, res = solver.solve_pairs(om, k, modes, column, g, z, ia=ia, ib=ib,
                                          sign=sign, curved=curved)
        values.append(np.asarray(val, dtype=float))
        bad = np.isfinite(zc) | (res < solver.RESONANCE_TOL)
        omitted.append(bad)
        kind = "sum" if sign > 0 else "difference"
        bad_pairs += [(kind, float(om[i]), float(om[j])) for i, j in zip(ia[bad], ib[bad],
                                                                           strict=True)]
    if bad_pairs:
        n_req = int(omitted[0].size + omitted[1].size)
        msg = (
            f"{len(bad_pairs)} of {n_req} requested kernel entries force a bound component "
            "with a critical layer or nearly a free wave (see estuarywaves.physics.second_order), "
            "e.g. (component, ω_i, ω_j) = "
            f"{[(kd, round(a, 6), round(b, 6)) for kd, a, b in bad_pairs[:3]]}"
        )
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; they are set to 0", CriticalLayerWarning, stacklevel=2)
    return values[0], values[1], omitted[0], omitted[1]
