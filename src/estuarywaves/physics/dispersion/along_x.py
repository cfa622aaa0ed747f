r"""The dispersion relation ``k(ω)`` of waves travelling along +x on a current ``U(z)``.

For each ω, the wavenumber ``k > 0`` for which the Rayleigh equation

.. math::

    (kU − ω)(ŵ'' − k^2 ŵ) − k U'' ŵ = 0, \qquad ŵ(−h) = 0 \ (ŵ \to 0 \ \text{as}\ z \to −∞),

has a solution that meets the surface condition
``ω² ŵ'(0) = (gk² − ωkU'(0)) ŵ(0)`` (:mod:`.rayleigh`).  The secant iteration
starts from the weak-shear estimate ``k₀(1 + δ_ω)``
(:func:`~estuarywaves.physics.profiles.weak_shear_delta_omega`), with ``k₀``
the no-current wavenumber, ``ω² = gk₀ tanh k₀h``.  Each ω is solved on ``n``
and ``n/2`` steps of the grid of :mod:`.grids`; the RK4 scheme converges as
``n⁻⁴``, so the Richardson estimate ``2 |k_n − k_{n/2}| / (2⁴ − 1)`` (safety
factor 2) is the ``error`` returned (the coarser solve is skipped with
``estimate_error=False``; ``k`` is that of the finer grid either way).
Frequencies with a critical level (:mod:`.critical_levels`) have ``k = NaN``.
Without current (``U ≡ 0``) ``k`` is the still-water root of ``ω² = gk tanh kh``
(:func:`~estuarywaves.physics.still_water.no_current_wavenumber`) and the error 0.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion.critical_levels import (
    CriticalLayerError,
    CriticalLayerWarning,
    critical_levels_of,
)
from estuarywaves.physics.dispersion.grids import (
    DISPERSION_STEPS,
    bisected,
    bottom_level,
    integration_grid,
    nodes_above,
    profile_length_scale,
    profile_nodes,
)
from estuarywaves.physics.dispersion.rayleigh import (
    check_omega,
    check_profile,
    sample_column,
    secant_roots,
)
from estuarywaves.physics.profiles import (
    LinearProfile,
    Profile,
    require_surface_frame,
    weak_shear_delta_omega,
)
from estuarywaves.physics.profiles.shear_integrals import GUESS_ORDER
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import water_column
from estuarywaves.runtime.chunking import chunked_over

__all__ = ["DispersionResult", "solve", "wavenumber"]


@dataclass(frozen=True)
class DispersionResult:
    """Solution of the dispersion problem for an array of frequencies.

    Attributes
    ----------
    omega : ndarray
        Angular frequencies (rad/s or nondimensional), shape (m,).
    k : ndarray
        Wavenumbers (1/m), shape (m,); NaN where no mode was found.
    error : ndarray
        Estimated absolute error of ``k`` (Richardson, two resolutions).
    critical : ndarray of bool
        True where a critical level ``ω = kU(z)`` with ``U'' ≠ 0`` lies in
        the column.
    z_critical : ndarray
        Depth of the (highest) critical level, NaN where none.
    converged : ndarray of bool
        True where the root finder converged to ``k > 0``.
    """

    omega: NDArray[np.float64]
    k: NDArray[np.float64]
    error: NDArray[np.float64]
    critical: NDArray[np.bool_]
    z_critical: NDArray[np.float64]
    converged: NDArray[np.bool_]


def _grids(profile: Profile, z_b: NDArray, ell: NDArray, n: int, extra: NDArray):
    """The grids of every frequency (:func:`~.grids._grid`) and the profile on them.

    A grid depends only on its bottom ``z_b`` and scale ``ℓ``: frequencies that share
    both (long waves on finite depth, or above a profile's uniform level) share one
    grid and one evaluation of the profile; the values are the same.
    """
    keys = np.stack([z_b, ell], axis=1)
    distinct, inverse = np.unique(keys, axis=0, return_inverse=True)
    if distinct.shape[0] == keys.shape[0]:
        z = integration_grid(z_b, ell, n, extra)
        return z, sample_column(profile, z)
    inverse = np.ravel(inverse)
    z_d = integration_grid(distinct[:, 0], distinct[:, 1], n, extra)
    col = sample_column(profile, z_d)
    z = z_d[:, inverse]
    return z, replace(col, z=z, U0=col.U0[:, inverse], d2U0=col.d2U0[:, inverse],
                      Um=col.Um[:, inverse], d2Um=col.d2Um[:, inverse], h=col.h[:, inverse],
                      dU0=col.dU0[:, inverse])


@chunked_over(4096)
def solve(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    *,
    depth: float | None = None,
    n_steps: int = DISPERSION_STEPS,
    estimate_error: bool = True,
) -> DispersionResult:
    """Solve the Rayleigh dispersion problem for every ω (no exceptions on failure).

    Parameters
    ----------
    omega : array_like, shape (m,)
        Angular frequencies, > 0 (rad/s, or nondimensional with ``g = 1``).
    profile : Profile
        Current along the wave direction, surface frame (``U(0) = 0``).
    g : float
        Gravitational acceleration.
    depth : float or None
        Still-water depth ``h`` (flat bed at ``z = −h``), ``None`` for deep water.
    n_steps : int
        RK4 steps on the geometric grid (even, ≥ 16).
    estimate_error : bool
        Also solve on the coarser grid for the Richardson estimate (``error``;
        NaN without it).  ``k`` is the same either way: that of the finer grid.

    Returns
    -------
    DispersionResult
        ``k`` is NaN where no wave along +x exists or a critical level was found.
    """
    om = check_omega(omega)
    check_profile(profile)
    require_surface_frame(profile)
    column = water_column(profile, depth)
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    shape = om.shape
    om = om.ravel()
    k0 = no_current_wavenumber(om, g, column.depth)
    if isinstance(profile, LinearProfile) and profile.shear == 0.0:
        # U ≡ 0: the still-water root ω² = gk tanh kh, exact (no integration, no error)
        return DispersionResult(
            omega=om.reshape(shape), k=k0.reshape(shape), error=np.zeros(shape),
            critical=np.zeros(shape, bool), z_critical=np.full(shape, np.nan),
            converged=np.ones(shape, bool))
    try:
        dw = weak_shear_delta_omega(om, profile, g, column.depth,
                                            order=GUESS_ORDER)
        guess = k0 * np.clip(1.0 + dw, 0.3, 3.0)
    except Exception:  # pragma: no cover - exotic user profiles
        guess = k0
    ell = np.minimum(1.0 / guess, profile_length_scale(profile, samples=False))
    z_b = bottom_level(guess, column)
    nodes = nodes_above(profile_nodes(profile, float(z_b.min()), float(guess.min())), column)
    zf, fine = _grids(profile, z_b, ell, n_steps, bisected(nodes))
    k_f, ok_f = secant_roots(om, column, g, guess, fine)
    ok = ok_f & (k_f > 0)
    if estimate_error:
        _, coarse = _grids(profile, z_b, ell, n_steps // 2, nodes)
        k_c, ok_c = secant_roots(om, column, g, np.where(ok_f, k_f, guess), coarse)
        ok &= ok_c
        err = np.where(ok, 2.0 * np.abs(k_f - k_c) / 15.0, np.nan)
    else:
        err = np.full(om.shape, np.nan)
    zcrit = critical_levels_of(np.where(ok, k_f, guess), om, fine.U0, fine.dU0, fine.d2U0, zf)
    crit = np.isfinite(zcrit)
    k = np.where(ok & ~crit, k_f, np.nan)
    return DispersionResult(
        omega=om.reshape(shape),
        k=k.reshape(shape),
        error=err.reshape(shape),
        critical=crit.reshape(shape),
        z_critical=zcrit.reshape(shape),
        converged=ok.reshape(shape),
    )


def wavenumber(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DISPERSION_STEPS,
    on_critical: str = "raise",
    return_error: bool = False,
) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Wavenumber ``k(ω)`` of waves travelling along +x on ``profile``.

    Parameters
    ----------
    omega : array_like
        Angular frequencies, > 0, any shape (rad/s; nondimensional if ``g = 1``).
    profile : Profile
        Current along the wave direction in the surface frame (``U(0) = 0``).
    g : float
        Gravitational acceleration (m/s²).
    depth : float or None
        Still-water depth ``h`` (m): flat bed at ``z = −h`` where ``ŵ = 0``.
        ``None`` (default) is deep water, the limit ``h → ∞``.
    n_steps : int
        RK4 steps of the direct integration (convergence ``n⁻⁴``).
    on_critical : {"raise", "nan"}
        What to do where a critical level lies in the column.
    return_error : bool
        Also return the per-ω error estimate (the coarser Richardson solve is
        made only then; ``k`` is the same either way).

    Returns
    -------
    k : ndarray
        Same shape as ``omega`` (1/m).
    error : ndarray, optional
        Estimated absolute error of ``k``.

    Raises
    ------
    ValueError
        Where no wave along +x exists (e.g. ``ω ≤ −S`` on a following linear
        shear ``U = S z``, ``S < 0``), or for invalid input.
    CriticalLayerError
        Where a critical level exists and ``on_critical="raise"``.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> round(float(ew.wavenumber(1.0, ew.uniform())), 6)  # deep water, no current: ω²/g
    0.101937
    >>> k = ew.wavenumber([1.0, 2.0], ew.linear(0.1), g=1.0)  # U = S z: ω² + S ω = g k
    >>> [round(float(x), 6) for x in k]
    [1.1, 4.2]
    >>> round(float(ew.wavenumber(1.0, ew.uniform(), depth=5.0)), 6)  # ω² = g k tanh(k h)
    0.156104
    """
    if on_critical not in ("raise", "nan"):
        raise ValueError(f"on_critical must be 'raise' or 'nan', got {on_critical!r}")
    res = solve(omega, profile, g, depth=depth, n_steps=n_steps, estimate_error=return_error)
    om = np.asarray(res.omega)
    if res.critical.any():
        bad = om[res.critical].ravel()
        msg = (
            f"critical layer: ω − kU(z) = 0 with U'' ≠ 0 inside the water column for "
            f"{bad.size} frequency(ies), e.g. ω = {bad[:5].tolist()} at z = "
            f"{res.z_critical[res.critical].ravel()[:5].tolist()}; the Rayleigh equation "
            "is singular there and no neutral wave mode exists"
        )
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; k set to NaN", CriticalLayerWarning, stacklevel=2)
    missing = ~res.converged & ~res.critical
    if missing.any():
        bad = om[missing].ravel()
        du0 = float(profile.dU(np.array(0.0)))
        hint = ""
        if du0 < 0:
            hint = (
                f" (on a following shear a wave along +x needs roughly ω > |U'(0)| = "
                f"{abs(du0):g})"
            )
        raise ValueError(
            f"no wave travelling along +x with k > 0 exists for {bad.size} frequency(ies), "
            f"e.g. ω = {bad[:5].tolist()}{hint}"
        )
    if return_error:
        return res.k, res.error
    return res.k
