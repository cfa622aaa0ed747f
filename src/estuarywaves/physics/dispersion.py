r"""Linear waves on a depth-varying current: dispersion relation and eigenfunctions.

Waves ``∝ exp(i(kx − ωt))`` travel along +x on a current ``U(z)`` (surface
frame, ``U(0) = 0``) over a flat bed at ``z = −h`` (``depth=h``) or in deep
water (``depth=None``).  The vertical velocity amplitude ``ŵ(z)`` obeys the
Rayleigh equation

.. math::

    (kU - ω)(ŵ'' - k^2 ŵ) - k U'' ŵ = 0, \qquad ŵ(−h) = 0 \ (ŵ \to 0 \ \text{as}\ z \to -∞),

with the combined kinematic-dynamic surface condition

.. math::

    ω^2 ŵ'(0) = (g k^2 - ω k U'(0))\, ŵ(0).

For ``U = S z`` this gives ``ω² + Sω − gk = 0`` in deep water and
``ω² + Sω tanh kh − gk tanh kh = 0`` on depth ``h``; without current
``ω² = gk tanh kh``.

Method (direct integration, Li & Ellingsen 2019)
------------------------------------------------
For each ω the Rayleigh equation, written as the first-order system
``y = (ŵ, ŵ')``, ``y' = [[0, 1], [k² + kU''/(kU − ω), 0]] y``, is integrated
upward with the classical fourth-order Runge-Kutta scheme from a level ``z_b``
where the solution is known, the bed solution ``ŵ ∝ sinh k(z + h)`` of
``ŵ'' = k²ŵ`` (``e^{kz}`` in deep water; see
:mod:`estuarywaves.physics.water_column`):

* ``z_b = max(z_u, −L/k, −h)`` with ``L = 20`` (truncation weight
  ``e^{−2L}``), and ``z_u`` the level below which the profile is uniform
  (``U'' = 0``) to round-off: ``z_u = ln(1e-17)/α`` for an exponential
  profile, ``z_min`` of a sampled profile (40 taper lengths below its deepest
  sample), ``−∞`` for a linear profile.  Below ``max(z_u, −h)`` the bed
  solution is exact; a profile without curvature needs no integration at all.
* The grid is geometric, ``z(t) = z_b (e^{γt} − 1)/(e^{γ} − 1)`` with
  uniform ``t``: spacing ``≈ γ(|z| + ℓ)/n`` with ``ℓ = min(1/k, profile length
  scale)``, so that waves and profile are resolved near the surface where
  they matter.
* The surface condition is solved for ``ln k`` by a vectorised secant
  iteration started from the weak-shear estimate ``k₀(1 + δ_ω)``, with ``k₀``
  the no-current wavenumber on the same depth.

The scheme converges as ``n⁻⁴``.  Each ω is solved on ``n`` and ``n/2``
steps; the Richardson estimate ``|k_n − k_{n/2}| / (2⁴ − 1)`` of the error of
``k_n``, multiplied by a safety factor 2, is returned as ``error``.

Critical layers
---------------
Where ``ω − kU(z) = 0`` inside the water column and ``U'' ≠ 0`` there, the
Rayleigh equation is singular and the inviscid neutral mode does not exist.
Such ω are detected on the grid; :func:`wavenumber` raises
:class:`CriticalLayerError` (or returns NaN with a warning if
``on_critical="nan"``).  A linear profile has no singular term and never
triggers this.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import vertical
from estuarywaves.physics.profiles import (
    ExponentialProfile,
    LinearProfile,
    Profile,
    SampledProfile,
    breakpoints,
    profile_chain,
    profile_parts,
)
from estuarywaves.physics.profiles.horizontal import _ZERO_WEIGHT
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.physics.water_column import WaterColumn, uniform_level, water_column
from estuarywaves.runtime.chunking import chunked_over
from estuarywaves.runtime.errors import DataError, EstuaryWavesWarning

__all__ = [
    "CriticalLayerError",
    "CriticalLayerWarning",
    "DispersionResult",
    "LinearModes",
    "solve",
    "wavenumber",
    "linear_modes",
    "no_current_wavenumber",
    "uniform_level",
    "profile_length_scale",
    "sample_nodes",
    "check_profile",
    "highest_sign_change",
]

DEPTH_FACTOR = 20.0
DEFAULT_STEPS = 400
_TREE_MAX_COLUMNS = 48


class CriticalLayerError(DataError):
    """A critical level ``ω = kU(z)`` with ``U'' ≠ 0`` lies in the water column."""


class CriticalLayerWarning(EstuaryWavesWarning, RuntimeWarning):
    """Critical levels were found and treated as documented."""


def _base(profile: Profile) -> Profile:
    return profile_chain(profile)[-1]


def profile_length_scale(profile: Profile) -> float:
    """Length over which the profile's curvature changes (``inf`` for linear).

    A combination of profiles (:func:`~estuarywaves.physics.profiles.profile_parts`)
    takes the smallest length of its parts.
    """
    parts = profile_parts(profile)
    if parts:
        return min(profile_length_scale(p) for p in parts)
    base = _base(profile)
    if isinstance(base, ExponentialProfile):
        return 1.0 / base.alpha
    if isinstance(base, LinearProfile):
        return np.inf
    if isinstance(base, SampledProfile):
        return min(float(np.median(np.diff(base.z))) * 2.0, base.taper)
    return 1.0


def sample_nodes(profile: Profile, per_spacing: int) -> NDArray:
    """Levels that resolve a sampled profile wherever it was sampled.

    A measured profile can bend at any sampled depth, not only near the
    surface, so the geometric grids are merged with these levels: every
    sample depth, ``per_spacing`` equal sub-steps between consecutive samples
    and between the shallowest sample and the surface, steps of
    ``ℓ / per_spacing`` over the 10 taper lengths ``ℓ`` below the deepest
    sample, and the joins of a continued profile (the bottom and top of a
    zero-shear taper layer).  Empty for analytic profiles; for a combination
    of profiles, the union over its parts.
    """
    parts = profile_parts(profile)
    if parts:
        return np.unique(np.concatenate([sample_nodes(p, per_spacing) for p in parts]))
    base = _base(profile)
    if not isinstance(base, SampledProfile):
        return np.empty(0)
    zs = np.asarray(base.z, dtype=float)
    if zs[-1] < 0:
        zs = np.append(zs, 0.0)
    t = np.arange(per_spacing)[None, :] / per_spacing
    inner = (zs[:-1, None] + t * np.diff(zs)[:, None]).ravel()
    ell = base.taper
    tail = base.z_bottom - ell * np.arange(10 * per_spacing, 0, -1) / per_spacing
    nodes = np.concatenate([tail, inner, breakpoints(profile)])
    return np.unique(nodes[nodes < 0])


def _grid(z_b: NDArray, ell: NDArray, n: int, extra: NDArray | None = None) -> NDArray:
    """Geometric grids from ``z_b`` (row 0) up to 0 (last row), one column per ``z_b``.

    Shape (n + 1 + len(extra), m): ``extra`` levels (clipped to ``z_b``; a
    clipped level makes a zero-length step) are merged into every column.
    """
    gamma = np.log1p(np.abs(z_b) / ell)
    t = np.linspace(1.0, 0.0, n + 1)[:, None]
    with np.errstate(invalid="ignore"):
        z = z_b * np.expm1(gamma * t) / np.expm1(gamma)
    z[0] = z_b
    z[-1] = 0.0
    if extra is not None and extra.size:
        more = np.maximum(extra[:, None], z_b[None, :])
        z = np.sort(np.concatenate([z, more], axis=0), axis=0)
    return z


def _nodes_above(nodes: NDArray, column: WaterColumn) -> NDArray:
    """The levels of ``nodes`` inside the column (above the bed)."""
    return nodes[nodes > column.bed]


def _bottom(k: NDArray, column: WaterColumn) -> NDArray:
    return column.start_level(-DEPTH_FACTOR / k)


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
    return _critical_levels_of(k, omega, profile.U(z), profile.dU(z), profile.d2U(z), z)


def _critical_levels_of(k, omega, U, dU, d2U, z):
    """:func:`_critical_levels` from the profile's values on the levels ``z``."""
    omz = omega - k * U
    scale = np.max(np.abs(dU), axis=0) / np.maximum(np.abs(z[0]), 1e-300)
    curved = np.abs(d2U) > 1e-10 * np.maximum(scale, 1e-300)
    return highest_sign_change(omz, curved, z)


@chunked_over(4096)
def solve(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    *,
    depth: float | None = None,
    n_steps: int = DEFAULT_STEPS,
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

    Returns
    -------
    DispersionResult
        ``k`` is NaN where no wave along +x exists or a critical level was found.
    """
    from estuarywaves.physics.profiles import require_surface_frame, weak_shear_delta_omega

    om = _check_omega(omega)
    check_profile(profile)
    require_surface_frame(profile)
    column = water_column(profile, depth)
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    shape = om.shape
    om = om.ravel()
    k0 = no_current_wavenumber(om, g, column.depth)
    try:
        dw = weak_shear_delta_omega(om, profile, g, column.depth)
        guess = k0 * np.clip(1.0 + dw, 0.3, 3.0)
    except Exception:  # pragma: no cover - exotic user profiles
        guess = k0
    ell = np.minimum(1.0 / guess, profile_length_scale(profile))
    z_b = _bottom(guess, column)
    zf = _grid(z_b, ell, n_steps, _nodes_above(sample_nodes(profile, 4), column))
    k_f, ok_f = _secant(om, column, g, guess, _column(profile, zf))
    zc = _grid(z_b, ell, n_steps // 2, _nodes_above(sample_nodes(profile, 2), column))
    k_c, ok_c = _secant(om, column, g, np.where(ok_f, k_f, guess), _column(profile, zc))
    ok = ok_f & ok_c & (k_f > 0)
    err = 2.0 * np.abs(k_f - k_c) / 15.0
    zcrit = _critical_levels(np.where(ok, k_f, guess), om, profile, zf)
    crit = np.isfinite(zcrit)
    k = np.where(ok & ~crit, k_f, np.nan)
    return DispersionResult(
        omega=om.reshape(shape),
        k=k.reshape(shape),
        error=np.where(ok, err, np.nan).reshape(shape),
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
    n_steps: int = DEFAULT_STEPS,
    on_critical: str = "raise",
    return_error: bool = False,
):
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
        Also return the per-ω error estimate.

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
    """
    if on_critical not in ("raise", "nan"):
        raise ValueError(f"on_critical must be 'raise' or 'nan', got {on_critical!r}")
    res = solve(omega, profile, g, depth=depth, n_steps=n_steps)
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


# --- waves towards several directions on a horizontal current vector ----------------------


def _direction_groups(vec, theta: NDArray) -> list[tuple[NDArray, float]]:
    """Indices of the directions whose projections share their parts, with one of them.

    The projection ``cos θ u_x + sin θ u_y`` drops a component whose weight is
    zero to round-off (:meth:`estuarywaves.physics.profiles.VectorProfile.along`), and its
    levels and length scale are those of the components it keeps.
    """
    groups: dict[tuple[int, ...], list[int]] = {}
    for i, th in enumerate(theta):
        key = tuple(id(p) for p in (profile_parts(vec.along(float(th))) or
                                    (vec.along(float(th)),)))
        groups.setdefault(key, []).append(i)
    return [(np.asarray(v), float(theta[v[0]])) for v in groups.values()]


def _projected_values(vec, cos_t, sin_t, z):
    """``U, U', U''`` of ``cos θ u_x + sin θ u_y`` on ``z`` (columns along the last axis)."""
    ux, uy = vec.components
    return tuple(cos_t * getattr(ux, f)(z) + sin_t * getattr(uy, f)(z)
                 for f in ("U", "dU", "d2U"))


def _projected_column(vec, cos_t, sin_t, z) -> _Column:
    zm = 0.5 * (z[1:] + z[:-1])
    u0, _, d20 = _projected_values(vec, cos_t, sin_t, z)
    um, _, d2m = _projected_values(vec, cos_t, sin_t, zm)
    flat = bool(np.all(d20 == 0) and np.all(d2m == 0))
    return _Column(z, u0, d20, um, d2m, np.diff(z, axis=0), flat)


def solve_towards(
    omega: ArrayLike,
    theta: ArrayLike,
    profile,
    g: float = 9.81,
    *,
    depth: float | None = None,
    n_steps: int = DEFAULT_STEPS,
) -> DispersionResult:
    """:func:`solve` for waves travelling towards ``theta`` on a horizontal current.

    Component ``i`` has frequency ``omega[i]`` and direction ``theta[i]``
    (radians counter-clockwise from +x) and sees the current component along
    it, ``cos θ_i u_x + sin θ_i u_y`` (a scalar ``profile`` is the current
    along +x).  The same grids, starting guess and secant iteration as
    :func:`solve` on ``profile.along(θ_i)``, vectorised over all components
    (those whose projections keep the same current components share one
    call), so that a sea with a direction per component costs little more
    than one with a single direction.
    """
    from estuarywaves.physics.profiles import (
        as_vector,
        require_surface_frame,
        weak_shear_delta_omega,
    )

    vec = as_vector(profile)
    om = _check_omega(omega).ravel()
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
        c = np.where(np.abs(c) > _ZERO_WEIGHT * big, c, 0.0)
        s = np.where(np.abs(s) > _ZERO_WEIGHT * big, s, 0.0)
        k0 = no_current_wavenumber(w, g, column.depth)
        try:
            dw = (c * weak_shear_delta_omega(w, vec.u_x, g, column.depth)
                  + s * weak_shear_delta_omega(w, vec.u_y, g, column.depth))
            guess = k0 * np.clip(1.0 + dw, 0.3, 3.0)
        except Exception:  # pragma: no cover - exotic user profiles
            guess = k0
        du0 = _projected_values(vec, c, s, np.zeros(w.size))[1]
        ell = np.minimum(1.0 / guess, profile_length_scale(rep))
        z_b = _bottom(guess, column)
        zf = _grid(z_b, ell, n_steps, _nodes_above(sample_nodes(rep, 4), column))
        k_f, ok_f = _secant(w, column, g, guess, _projected_column(vec, c, s, zf), du0=du0)
        zc = _grid(z_b, ell, n_steps // 2, _nodes_above(sample_nodes(rep, 2), column))
        k_c, ok_c = _secant(w, column, g, np.where(ok_f, k_f, guess),
                            _projected_column(vec, c, s, zc), du0=du0)
        ok = ok_f & ok_c & (k_f > 0)
        zcrit = _critical_levels_of(np.where(ok, k_f, guess), w,
                                    *_projected_values(vec, c, s, zf), zf)
        crit = np.isfinite(zcrit)
        out["k"][idx] = np.where(ok & ~crit, k_f, np.nan)
        out["error"][idx] = np.where(ok, 2.0 * np.abs(k_f - k_c) / 15.0, np.nan)
        out["z_critical"][idx] = zcrit
        flags["critical"][idx] = crit
        flags["converged"][idx] = ok
    return DispersionResult(omega=om, k=out["k"], error=out["error"],
                            critical=flags["critical"], z_critical=out["z_critical"],
                            converged=flags["converged"])


def wavenumber_towards(
    omega: ArrayLike,
    theta: ArrayLike,
    profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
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
    profile,
    z: ArrayLike,
    depth: float | None = None,
) -> LinearModes:
    """:func:`linear_modes` of waves travelling towards ``theta`` (one direction per column).

    ``U``, ``dU``, ``d2U`` of the result are those of the current component
    along each wave's direction.
    """
    from estuarywaves.physics.profiles import as_vector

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
    W, D = _propagate(kk, om, column, col, keep=True)
    phi = W / W[-1]
    dphi = D / W[-1]
    coef = _rayleigh_coefficient(kk, om, col.U0, col.d2U0)
    return LinearModes(z=zz, omega=om, k=kk, phi=phi, dphi=dphi, d2phi=coef * phi,
                       U=col.U0, dU=_projected_values(vec, c, s, zz)[1], d2U=col.d2U0)


@dataclass(frozen=True)
class LinearModes:
    r"""Linear eigenfunctions on a grid, normalised to a unit surface elevation.

    For a wave ``ζ₁ = Re[ζ̂ e^{iψ}]`` with ``ζ̂ = 1`` the fields are
    ``Re[f̂(z) e^{iψ}]`` with

    * ``w_hat = −iω φ`` (vertical velocity), ``dw_hat = −iω φ'``
    * ``u_hat = ω φ'/k`` (horizontal velocity, from continuity),
      ``du_hat = ω φ''/k`` with ``φ'' = (k² + kU''/(kU − ω)) φ``
    * ``p_hat = (ω/k²)(Ωφ' + kU'φ)`` (dynamic pressure ``p/ρ + gz``),
      ``dp_hat = Ω ω φ``, with ``Ω = ω − kU``

    where ``φ(z) = ŵ(z)/ŵ(0)`` is real.  Arrays have shape (len(z), m).
    """

    z: NDArray[np.float64]
    omega: NDArray[np.float64]
    k: NDArray[np.float64]
    phi: NDArray[np.float64]
    dphi: NDArray[np.float64]
    d2phi: NDArray[np.float64]
    U: NDArray[np.float64]
    dU: NDArray[np.float64]
    d2U: NDArray[np.float64]

    @property
    def intrinsic(self) -> NDArray[np.float64]:
        """``Ω = ω − kU(z)``."""
        return self.omega - self.k * self.U

    @property
    def w_hat(self) -> NDArray[np.complex128]:
        return -1j * self.omega * self.phi

    @property
    def dw_hat(self) -> NDArray[np.complex128]:
        return -1j * self.omega * self.dphi

    @property
    def u_hat(self) -> NDArray[np.float64]:
        return self.omega * self.dphi / self.k

    @property
    def du_hat(self) -> NDArray[np.float64]:
        return self.omega * self.d2phi / self.k

    @property
    def p_hat(self) -> NDArray[np.float64]:
        return self.omega / self.k**2 * (self.intrinsic * self.dphi + self.k * self.dU * self.phi)

    @property
    def dp_hat(self) -> NDArray[np.float64]:
        return self.intrinsic * self.omega * self.phi


def linear_modes(
    omega: ArrayLike,
    k: ArrayLike,
    profile: Profile,
    z: ArrayLike,
    depth: float | None = None,
) -> LinearModes:
    """Integrate the Rayleigh equation on a given grid and normalise to ``ζ̂ = 1``.

    Parameters
    ----------
    omega, k : array_like, shape (m,)
        Frequencies and their wavenumbers (from :func:`wavenumber`).
    profile : Profile
        The current profile used to compute ``k``.
    z : array_like, shape (nz,) or (nz, m)
        Strictly increasing levels ending at ``z = 0``, inside the column
        (``z[0] ≥ −h``); the integration starts at ``z[0]`` from the bed
        solution ``ŵ ∝ sinh k(z + h)`` (``e^{kz}`` in deep water), so ``z[0]``
        must be at the bed, at the profile's uniform level, or deep enough
        (``e^{2k z[0]}`` negligible).  The RK4 step is the grid spacing: the
        grid must resolve ``1/k``.  Uncurved profiles are solved exactly.
    depth : float or None
        Still-water depth ``h``; ``None`` for deep water.

    Returns
    -------
    LinearModes
    """
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    kk = np.atleast_1d(np.asarray(k, dtype=float))
    zz = np.asarray(z, dtype=float)
    if zz.ndim == 1:
        zz = np.repeat(zz[:, None], om.size, axis=1)
    if zz.shape[1] != om.size or kk.shape != om.shape:
        raise ValueError("linear_modes: omega, k and the columns of z must match")
    if np.any(np.diff(zz, axis=0) <= 0) or np.any(zz[-1] != 0):
        raise ValueError("linear_modes: z must increase strictly and end at 0")
    column = water_column(profile, depth)
    if np.any(zz[0] < column.bed * (1.0 + 1e-12)):
        raise ValueError(
            f"linear_modes: z[0] = {zz[0].min():g} lies below the bed at {column.bed:g}"
        )
    col = _column(profile, zz)
    W, D = _propagate(kk, om, column, col, keep=True)
    phi = W / W[-1]
    dphi = D / W[-1]
    U = col.U0
    d2U = col.d2U0
    coef = _rayleigh_coefficient(kk, om, U, d2U)
    return LinearModes(
        z=zz,
        omega=om,
        k=kk,
        phi=phi,
        dphi=dphi,
        d2phi=coef * phi,
        U=U,
        dU=profile.dU(zz),
        d2U=d2U,
    )
