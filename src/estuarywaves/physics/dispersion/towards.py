r"""Linear waves travelling towards directions θ on a horizontal current vector.

A wave towards θ (radians counter-clockwise from +x) sees the current
component along it,

.. math::

    U_θ(z) = \cos θ\, u_x(z) + \sin θ\, u_y(z),

and its dispersion relation and eigenfunctions are those of waves along +x on
``U_θ`` (:func:`~estuarywaves.physics.dispersion.solve`,
:func:`~estuarywaves.physics.dispersion.linear_modes`).  Here they are
solved for one direction per component, vectorised: ``U_θ``, ``U_θ'`` and
``U_θ''`` are formed from the two components on the grids, and the components
whose projections keep the same current components (a weight below round-off
is dropped) share one grid and one secant iteration, started from
``k₀(1 + cos θ δ_ω[u_x] + sin θ δ_ω[u_y])``.
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.dispersion.along_x import DispersionResult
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
from estuarywaves.physics.dispersion.modes import LinearModes
from estuarywaves.physics.dispersion.rayleigh import (
    SampledColumn,
    check_omega,
    propagate,
    rayleigh_coefficient,
    secant_roots,
)
from estuarywaves.physics.profiles import (
    Profile,
    VectorProfile,
    as_vector,
    profile_parts,
    require_surface_frame,
    weak_shear_delta_omega,
)
from estuarywaves.physics.profiles.horizontal import ZERO_WEIGHT
from estuarywaves.physics.profiles.shear_integrals import GUESS_ORDER
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import water_column

__all__ = ["solve_towards", "wavenumber_towards", "linear_modes_towards"]


def _direction_groups(vec, theta: NDArray) -> list[tuple[NDArray, float]]:
    """Indices of the directions whose projections share their parts, with one of them.

    The projection ``cos θ u_x + sin θ u_y`` drops a component whose weight is
    zero to round-off (:meth:`estuarywaves.physics.profiles.VectorProfile.along`), and its
    levels and length scale are those of the components it keeps.
    """
    directions, which = np.unique(theta, return_inverse=True)
    which = np.ravel(which)
    groups: dict[tuple[int, ...], list[int]] = {}
    for j, th in enumerate(directions):
        along = vec.along(float(th))
        key = tuple(id(p) for p in (profile_parts(along) or (along,)))
        groups.setdefault(key, []).append(j)
    members = [np.flatnonzero(np.isin(which, v)) for v in groups.values()]
    return [(m, float(theta[m[0]])) for m in sorted(members, key=lambda m: int(m[0]))]


def _projected_values(vec, cos_t, sin_t, z):
    """``U, U', U''`` of ``cos θ u_x + sin θ u_y`` on ``z`` (columns along the last axis)."""
    ux, uy = vec.components
    return tuple(cos_t * a + sin_t * b
                 for a, b in zip(ux.derivatives(z), uy.derivatives(z), strict=True))


def _projected_column(vec, cos_t, sin_t, z) -> SampledColumn:
    zm = 0.5 * (z[1:] + z[:-1])
    u0, du0, d20 = _projected_values(vec, cos_t, sin_t, z)
    um, _, d2m = _projected_values(vec, cos_t, sin_t, zm)
    flat = bool(np.all(d20 == 0) and np.all(d2m == 0))
    return SampledColumn(z, u0, d20, um, d2m, np.diff(z, axis=0), flat, du0)


def solve_towards(
    omega: ArrayLike,
    theta: ArrayLike,
    profile: Profile | VectorProfile,
    g: float = 9.81,
    *,
    depth: float | None = None,
    n_steps: int = DISPERSION_STEPS,
    estimate_error: bool = True,
) -> DispersionResult:
    """:func:`solve` for waves travelling towards ``theta`` on a horizontal current.

    Component ``i`` has frequency ``omega[i]`` and direction ``theta[i]``
    (radians counter-clockwise from +x) and sees the current component along
    it, ``cos θ_i u_x + sin θ_i u_y`` (a scalar ``profile`` is the current
    along +x).  The same grids, starting guess and secant iteration as
    :func:`solve` on ``profile.along(θ_i)``, vectorised over all components
    (those whose projections keep the same current components share one
    call), so that a sea with a direction per component costs little more
    than one with a single direction.  ``estimate_error`` as in :func:`solve`:
    without it the coarser grid's solve is skipped (``error`` NaN) and ``k``
    is the same, that of the finer grid.
    """
    vec = as_vector(profile)
    om = check_omega(omega).ravel()
    th = np.asarray(theta, dtype=float).ravel()
    if th.shape != om.shape or not np.all(np.isfinite(th)):
        raise ValueError(f"theta must be finite with the shape of omega {om.shape}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    require_surface_frame(vec)
    out = {name: np.empty(om.size) for name in ("k", "error", "z_critical")}
    flags = {name: np.zeros(om.size, bool) for name in ("critical", "converged")}
    for idx, th_rep in _direction_groups(vec, th):
        rep = vec.along(th_rep)
        column = water_column(rep, depth)
        w = om[idx]
        c, s = np.cos(th[idx]), np.sin(th[idx])
        # the weights the projection keeps (VectorProfile.along drops those below round-off)
        big = np.maximum(np.abs(c), np.abs(s))
        c = np.where(np.abs(c) > ZERO_WEIGHT * big, c, 0.0)
        s = np.where(np.abs(s) > ZERO_WEIGHT * big, s, 0.0)
        k0 = no_current_wavenumber(w, g, column.depth)
        try:
            dw = (c * weak_shear_delta_omega(w, vec.u_x, g, column.depth,
                                              order=GUESS_ORDER)
                  + s * weak_shear_delta_omega(w, vec.u_y, g, column.depth,
                                              order=GUESS_ORDER))
            guess = k0 * np.clip(1.0 + dw, 0.3, 3.0)
        except Exception:  # pragma: no cover - exotic user profiles
            guess = k0
        du0 = _projected_values(vec, c, s, np.zeros(w.size))[1]
        ell = np.minimum(1.0 / guess, profile_length_scale(rep, samples=False))
        z_b = bottom_level(guess, column)
        nodes = nodes_above(profile_nodes(rep, float(z_b.min()), float(guess.min())), column)
        zf = integration_grid(z_b, ell, n_steps, bisected(nodes))
        fine = _projected_column(vec, c, s, zf)
        k_f, ok_f = secant_roots(w, column, g, guess, fine, du0=du0)
        ok = ok_f & (k_f > 0)
        if estimate_error:
            zc = integration_grid(z_b, ell, n_steps // 2, nodes)
            k_c, ok_c = secant_roots(w, column, g, np.where(ok_f, k_f, guess),
                                     _projected_column(vec, c, s, zc), du0=du0)
            ok &= ok_c
            out["error"][idx] = np.where(ok, 2.0 * np.abs(k_f - k_c) / 15.0, np.nan)
        else:
            out["error"][idx] = np.nan
        zcrit = critical_levels_of(np.where(ok, k_f, guess), w, fine.U0, fine.dU0, fine.d2U0,
                                    zf)
        crit = np.isfinite(zcrit)
        out["k"][idx] = np.where(ok & ~crit, k_f, np.nan)
        out["z_critical"][idx] = zcrit
        flags["critical"][idx] = crit
        flags["converged"][idx] = ok
    return DispersionResult(omega=om, k=out["k"], error=out["error"],
                            critical=flags["critical"], z_critical=out["z_critical"],
                            converged=flags["converged"])


def wavenumber_towards(
    omega: ArrayLike,
    theta: ArrayLike,
    profile: Profile | VectorProfile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DISPERSION_STEPS,
    on_critical: str = "raise",
) -> NDArray[np.float64]:
    """Wavenumbers ``k_i`` of waves of frequency ``ω_i`` travelling towards ``θ_i``.

    :func:`wavenumber` on the current component along each direction
    (:func:`solve_towards`); shapes (N,), 1/m.  Raises as :func:`wavenumber`.
    """
    if on_critical not in ("raise", "nan"):
        raise ValueError(f"on_critical must be 'raise' or 'nan', got {on_critical!r}")
    res = solve_towards(omega, theta, profile, g, depth=depth, n_steps=n_steps)
    th = np.asarray(theta, dtype=float).ravel()
    if res.critical.any():
        msg = (
            f"critical layer: ω − k U_θ(z) = 0 with U_θ'' ≠ 0 inside the water column for "
            f"{int(res.critical.sum())} component(s), e.g. (ω, θ) = "
            f"{_examples(res.omega, th, res.critical)}"
        )
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; k set to NaN", CriticalLayerWarning, stacklevel=2)
    missing = ~res.converged & ~res.critical
    if missing.any():
        raise ValueError(
            f"no wave exists for {int(missing.sum())} component(s), e.g. (ω, θ) = "
            f"{_examples(res.omega, th, missing)} "
            "(on a following shear a wave needs roughly ω > |U_θ'(0)|)"
        )
    return res.k


def _examples(omega, theta, mask, n=3):
    return list(zip(omega[mask][:n].tolist(), theta[mask][:n].tolist(), strict=True))


def linear_modes_towards(
    omega: ArrayLike,
    theta: ArrayLike,
    k: ArrayLike,
    profile: Profile | VectorProfile,
    z: ArrayLike,
    depth: float | None = None,
) -> LinearModes:
    """:func:`linear_modes` of waves travelling towards ``theta`` (one direction per column).

    ``U``, ``dU``, ``d2U`` of the result are those of the current component
    along each wave's direction.
    """
    vec = as_vector(profile)
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    th = np.atleast_1d(np.asarray(theta, dtype=float))
    kk = np.atleast_1d(np.asarray(k, dtype=float))
    zz = np.asarray(z, dtype=float)
    if zz.ndim == 1:
        zz = np.repeat(zz[:, None], om.size, axis=1)
    if zz.shape[1] != om.size or kk.shape != om.shape or th.shape != om.shape:
        raise ValueError("linear_modes_towards: omega, theta, k and the columns of z must match")
    if np.any(np.diff(zz, axis=0) <= 0) or np.any(zz[-1] != 0):
        raise ValueError("linear_modes_towards: z must increase strictly and end at 0")
    column = water_column(vec.along(0.25 * np.pi), depth)
    if np.any(zz[0] < column.bed * (1.0 + 1e-12)):
        raise ValueError(
            f"linear_modes_towards: z[0] = {zz[0].min():g} lies below the bed at {column.bed:g}"
        )
    c, s = np.cos(th), np.sin(th)
    col = _projected_column(vec, c, s, zz)
    W, D = propagate(kk, om, column, col, keep=True)
    phi = W / W[-1]
    dphi = D / W[-1]
    coef = rayleigh_coefficient(kk, om, col.U0, col.d2U0)
    return LinearModes(z=zz, omega=om, k=kk, phi=phi, dphi=dphi, d2phi=coef * phi,
                       U=col.U0, dU=_projected_values(vec, c, s, zz)[1], d2U=col.d2U0)
