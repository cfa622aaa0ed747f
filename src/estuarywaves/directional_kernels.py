r"""Second-order kernels of short-crested seas on a current that may turn with depth.

Components travel towards directions ``θ_i`` (radians, counter-clockwise from
+x) with wavevectors ``k_i = k_i (cos θ_i, sin θ_i)``; at the point ``x = 0``
the second-order elevation is

.. math::

    ζ_2 = Σ_i Σ_j a_i a_j [A^+_{ij} \cos(ψ_i + ψ_j) + A^-_{ij} \cos(ψ_i − ψ_j)],

in the convention of :func:`estuarywaves.second_order.kernels` (real, signed,
symmetric, ``A⁻_ii = 0``).  The current is a horizontal vector
``U(z) = (u_x(z), u_y(z))`` in the surface frame, given as a scalar profile
(current along +x) or a vector profile with ``along(θ)``.

The derivation is in ``docs/second_order.md`` §10.  In short, a bound
component ``e^{i(K·x − Wt)}``, ``K = k_a ± k_b``, ``W = ω_a ± ω_b``, obeys the
two-dimensional problem of :mod:`estuarywaves.second_order` along its own
direction ``K̂``, with the projected current ``U_K = K̂·U`` and the forcing of
the three-dimensional products:

* each linear wave ``j`` has, besides ``(w, u_∥, p)`` of the Rayleigh problem
  on ``U_j = k̂_j·U``, a transverse velocity ``u_⊥ = −T_j' ω φ/Ω_j`` driven by
  the shear ``T_j'`` of the current component across it, and a vorticity
  ``ξ = (−u_⊥', ω(φ'' − k²φ)/k, ik u_⊥)`` in its frame ``(k̂_j, ẑ×k̂_j, ẑ)``;
* the interior forcing is the ``K̂⊥`` component of the curl of the nonlinear
  term, in divergence form
  ``R = −(iK Ĥ + Ĝ')``, ``Ĥ = [V_∥ξ_⊥ − ξ_∥V_⊥]^``, ``Ĝ = [wξ_⊥ − ξ_zV_⊥]^``
  (components along ``K̂`` and ``K̂⊥ = ẑ×K̂``);
* the surface terms carry the dot products ``u_a·k_b``, ``U'(0)·k_j`` and the
  projection of the horizontal advection on ``K̂``.

When every ``θ`` is equal these are the two-dimensional kernels on the
projected profile; without current they are the directional kernels of
Sharma & Dean (1981) (Longuet-Higgins 1963 in deep water).

Degenerate components
---------------------
* Two components of equal frequency give a steady difference component
  (``W = 0``).  In the surface frame ``Ω₂ = −K U_K(z)`` vanishes at the
  surface: where the current or the forcing is not negligible there, the
  component has a critical level at ``z = 0`` and is omitted like any other
  critical layer.  Without current (or where ``U_K`` and the forcing vanish)
  the elevation follows from the dynamic condition, which stays regular as
  ``W → 0``.
* Opposite wavevectors of equal length give ``K = 0``; the problem is solved
  at ``K = 10⁻⁹ max k``, whose kernel is the limit to that accuracy.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import dispersion, second_order
from .dispersion import CriticalLayerError, CriticalLayerWarning
from .profiles import ExponentialProfile, LinearProfile, Profile, exponential, linear
from .water_column import water_column

__all__ = ["DirectionalKernelInfo", "directional_kernels", "check_directions"]

_BLOCK = 1024
_TINY_K = 1e-9
_ACTIVE_TOL = 1e-8


@dataclass(frozen=True)
class DirectionalKernelInfo(second_order.KernelInfo):
    """:class:`~estuarywaves.second_order.KernelInfo` with the component directions.

    Attributes
    ----------
    theta : ndarray, shape (N,)
        Directions of travel (radians, counter-clockwise from +x).
    """

    theta: NDArray[np.float64] | None = None


def check_directions(omega: ArrayLike, theta: ArrayLike) -> tuple[NDArray, NDArray]:
    """Validate component frequencies and directions.

    Frequencies must be finite and > 0, directions finite, both 1-D of the
    same length, and no two components may share both frequency and direction.
    Returns ``(omega, theta)`` as float arrays, ``theta`` unchanged.
    """
    om = np.asarray(omega, dtype=float)
    th = np.asarray(theta, dtype=float)
    if om.ndim != 1 or om.size == 0:
        raise ValueError(f"omega must be a non-empty 1-D array, got shape {om.shape}")
    if th.shape != om.shape:
        raise ValueError(f"theta must have the shape of omega {om.shape}, got {th.shape}")
    bad = ~np.isfinite(om) | (om <= 0)
    if bad.any():
        raise ValueError(
            f"omega must be finite and > 0; bad value(s) at index {np.flatnonzero(bad)[:5].tolist()}"
        )
    if not np.all(np.isfinite(th)):
        raise ValueError(
            f"theta must be finite; bad value(s) at index "
            f"{np.flatnonzero(~np.isfinite(th))[:5].tolist()}"
        )
    key = np.stack([om, np.round(np.mod(th, 2 * np.pi), 12) % (2 * np.pi)], axis=1)
    _, first, counts = np.unique(key, axis=0, return_index=True, return_counts=True)
    if np.any(counts > 1):
        i = int(first[np.flatnonzero(counts > 1)[0]])
        raise ValueError(
            f"components must differ in frequency or direction; (omega, theta) = "
            f"({om[i]:g}, {th[i]:g}) appears {int(counts.max())} times"
        )
    return om, th


def _components(profile) -> tuple[Profile, Profile | None]:
    """``(u_x, u_y)`` of a vector profile; ``(profile, None)`` for a scalar one."""
    comps = getattr(profile, "components", None)
    if comps is not None:
        ux, uy = comps
        return ux, uy
    dispersion.check_profile(profile)
    return profile, None


def _along(profile, theta: float) -> Profile:
    """The scalar profile of the current component along ``theta``."""
    along = getattr(profile, "along", None)
    if along is not None:
        return along(theta)
    c = float(np.cos(theta))
    if isinstance(profile, LinearProfile):
        return linear(profile.shear * c)
    if isinstance(profile, ExponentialProfile):
        return exponential(profile.alpha, profile.beta * c)
    from .profiles import vector, uniform

    return vector(profile, uniform()).along(theta)


def _direction_groups(theta: NDArray) -> tuple[NDArray, list[NDArray]]:
    """Distinct directions (mod 2π) and the component indices of each."""
    key = np.round(np.mod(theta, 2 * np.pi), 12) % (2 * np.pi)
    dirs, inverse = np.unique(key, return_inverse=True)
    return dirs, [np.flatnonzero(inverse == i) for i in range(dirs.size)]


def _levels(profile, depth, k: NDArray, n: int) -> NDArray | None:
    """Shared RK4 levels, or ``None`` when the current vanishes (no interior forcing)."""
    comps = [c for c in _components(profile)
             if c is not None and not (c.is_linear and float(c.dU(np.array(0.0))) == 0.0)]
    if not comps:
        return None
    deep = -dispersion.DEPTH_FACTOR / (2.0 * k.min())
    if depth is not None:
        deep = max(deep, -float(depth))
    levels = [water_column(c, depth).uniform_level for c in comps]
    finite = [zu for zu in levels if np.isfinite(zu) and zu < 0]
    z_b = min(finite) if len(finite) == len(levels) else deep
    ell = min([1.0 / (2.0 * k.max())] + [dispersion.profile_length_scale(c) for c in comps])
    extra = np.concatenate([dispersion.sample_nodes(c, 2) for c in comps])
    return second_order.grid_levels(z_b, ell, extra, n)


@dataclass
class _Fields:
    """Linear fields of every component on the levels, real amplitudes, shape (nl, N)."""

    wr: NDArray      # ŵ = −i wr
    ur: NDArray      # û_∥ (along k̂_j)
    uzr: NDArray     # ∂z û_∥
    ut: NDArray      # û_⊥ (along ẑ×k̂_j)
    qr: NDArray      # ξ_⊥ (along ẑ×k̂_j)
    xr: NDArray      # ξ_∥ = −∂z û_⊥ (along k̂_j)
    zr: NDArray      # ξ̂_z = −i zr
    dphi0: NDArray   # φ'(0), shape (N,)
    du0: NDArray     # U_j'(0), shape (N,)
    ux: tuple[NDArray, NDArray, NDArray]  # u_x, u_x', u_x'' on the levels
    uy: tuple[NDArray, NDArray, NDArray]


def _fields(om, th, k, profile, depth, z, groups, dirs) -> _Fields:
    nl, n = z.size, om.size
    phi = np.empty((nl, n))
    dphi = np.empty((nl, n))
    d2phi = np.empty((nl, n))
    for d, idx in zip(dirs, groups):
        m = dispersion.linear_modes(om[idx], k[idx], _along(profile, float(d)), z, depth)
        phi[:, idx], dphi[:, idx], d2phi[:, idx] = m.phi, m.dphi, m.d2phi
    ux_p, uy_p = _components(profile)
    ux = (ux_p.U(z), ux_p.dU(z), ux_p.d2U(z))
    uy = (uy_p.U(z), uy_p.dU(z), uy_p.d2U(z)) if uy_p is not None else (
        np.zeros(nl), np.zeros(nl), np.zeros(nl))
    c, s = np.cos(th), np.sin(th)
    U = ux[0][:, None] * c + uy[0][:, None] * s
    dU = ux[1][:, None] * c + uy[1][:, None] * s
    d2U = ux[2][:, None] * c + uy[2][:, None] * s
    dT = -ux[1][:, None] * s + uy[1][:, None] * c
    d2T = -ux[2][:, None] * s + uy[2][:, None] * c
    Om = om - k * U
    wr = om * phi
    ut = -dT * om * phi / Om
    xr = om * (d2T * phi / Om + dT * dphi / Om + dT * phi * k * dU / Om**2)
    return _Fields(
        wr=wr,
        ur=om * dphi / k,
        uzr=om * d2phi / k,
        ut=ut,
        qr=-d2U * om * phi / Om,
        xr=xr,
        zr=-k * ut,
        dphi0=dphi[-1],
        du0=dU[-1],
        ux=ux,
        uy=uy,
    )


def _solve_block(om, th, k, f: _Fields, column, g, z, ia, ib, sign, curv_scale):
    """Kernel values, critical levels and free-wave residuals of the pairs (ia, ib)."""
    ka, kb = k[ia], k[ib]
    kx = ka * np.cos(th[ia]) + sign * kb * np.cos(th[ib])
    ky = ka * np.sin(th[ia]) + sign * kb * np.sin(th[ib])
    K = np.hypot(kx, ky)
    small = K < _TINY_K * k.max()
    Theta = np.where(small, th[ia] + 0.5 * np.pi, np.arctan2(ky, kx))
    K = np.where(small, _TINY_K * k.max(), K)
    W = om[ia] + sign * om[ib]
    cK, sK = np.cos(Theta), np.sin(Theta)
    ca, sa = np.cos(th[ia] - Theta), np.sin(th[ia] - Theta)
    cb, sb = np.cos(th[ib] - Theta), np.sin(th[ib] - Theta)
    delta = th[ia] - th[ib]
    cd_, sd_ = np.cos(delta), np.sin(delta)

    # surface terms
    top = -1
    ur_a, ur_b = f.ur[top, ia], f.ur[top, ib]
    ut_a, ut_b = f.ut[top, ia], f.ut[top, ib]
    u_a_kb = kb * (ur_a * cd_ - ut_a * sd_)
    u_b_ka = ka * (ur_b * cd_ + ut_b * sd_)
    upar_a, upar_b = ur_a * ca - ut_a * sa, ur_b * cb - ut_b * sb
    uzK_a = f.uzr[top, ia] * ca + f.xr[top, ia] * sa
    uzK_b = f.uzr[top, ib] * cb + f.xr[top, ib] * sb
    wz_a, wz_b = om[ia] * f.dphi0[ia], om[ib] * f.dphi0[ib]
    wr_a, wr_b = f.wr[top, ia], f.wr[top, ib]
    ck = 0.25 * ((wz_a + sign * wz_b) + (ka * f.du0[ia] + sign * kb * f.du0[ib])
                 + (u_b_ka + sign * u_a_kb))
    nx = 0.25 * (sign * u_a_kb * upar_b + u_b_ka * upar_a - (wr_a * uzK_b + sign * wr_b * uzK_a))
    cdyn = 0.25 * (om[ia] ** 2 + om[ib] ** 2)
    duK0 = f.ux[1][top] * cK + f.uy[1][top] * sK
    rhs = g * K**2 * ck + W * K * nx - W * K**2 * cdyn
    beta0 = g * K**2 - W * K * duK0
    zc = np.full(K.shape, np.nan)

    def elevation(Y0, dY0):
        kin = (Y0 + ck) / np.where(W > 0, W, 1.0)
        dyn = ((W * dY0 / K + duK0 * Y0 - nx) / K + cdyn) / g
        return np.where(W**2 > 0.01 * g * K, kin, dyn)

    if z.size == 2:
        adm = column.admittance(K)
        den = W**2 * adm - beta0
        res = np.abs(den) / (W**2 * np.abs(adm) + np.abs(beta0))
        B = rhs / den
        A = elevation(B, B * adm)
        return np.where(res < second_order.RESONANCE_TOL, 0.0, A), zc, res

    # interior: projections on K̂ and K̂⊥ of every field, per level and pair
    def par_perp(along, across, i, c, s):
        a, b = along[:, i], across[:, i]
        return a * c - b * s, a * s + b * c

    Vpa, Vpe_a = par_perp(f.ur, f.ut, ia, ca, sa)
    Vpb, Vpe_b = par_perp(f.ur, f.ut, ib, cb, sb)
    Xpa, Xpe_a = par_perp(f.xr, f.qr, ia, ca, sa)
    Xpb, Xpe_b = par_perp(f.xr, f.qr, ib, cb, sb)
    H = 0.25 * (Vpa * Xpe_b + Vpb * Xpe_a - Xpa * Vpe_b - Xpb * Vpe_a)
    G = 0.25 * (f.wr[:, ia] * Xpe_b + sign * f.wr[:, ib] * Xpe_a
                - f.zr[:, ia] * Vpe_b - sign * f.zr[:, ib] * Vpe_a)
    UK = f.ux[0][:, None] * cK + f.uy[0][:, None] * sK
    dUK = f.ux[1][:, None] * cK + f.uy[1][:, None] * sK
    d2UK = f.ux[2][:, None] * cK + f.uy[2][:, None] * sK
    Om = W - K * UK
    force = np.abs(H) + np.abs(G)
    fmax = force.max(axis=0)
    active_level = (np.abs(d2UK) > _ACTIVE_TOL * curv_scale) | (
        force > _ACTIVE_TOL * np.where(fmax > 0, fmax, np.inf))
    active = active_level.any(axis=0)
    zc = dispersion.highest_sign_change(Om, active_level, z)
    crit = np.isfinite(zc)
    Om_safe = np.where(crit[None, :] | (Om == 0), 1.0, Om)
    c = K**2 - K * d2UK / Om_safe
    s1 = K * G / Om_safe
    s2 = K**2 * H / Om_safe + K**2 * dUK * G / Om_safe**2
    Yh0, Vh0 = column.bed_state(K, z[0])
    Yp, dYp, Yh, dYh = second_order._integrate(c, s1, s2, np.diff(z[::2]), K, Yh0, Vh0)
    # a pair with neither forcing nor curvature has the exact bed solution
    adm = column.admittance(K)
    Yp = np.where(active, Yp, 0.0)
    dYp = np.where(active, dYp, 0.0)
    Yh = np.where(active, Yh, 1.0)
    dYh = np.where(active, dYh, adm)
    den = W**2 * dYh - beta0 * Yh
    res = np.abs(den) / (W**2 * np.abs(dYh) + np.abs(beta0) * np.abs(Yh))
    B = (rhs - W**2 * dYp + beta0 * Yp) / den
    A = elevation(Yp + B * Yh, dYp + B * dYh)
    return np.where(crit | (res < second_order.RESONANCE_TOL), 0.0, A), zc, res


def directional_kernels(
    omega: ArrayLike,
    theta: ArrayLike,
    profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = second_order.DEFAULT_STEPS,
    on_critical: str = "omit",
    return_info: bool = False,
    estimate_error: bool = True,
    progress: Callable[[int, int], None] | None = None,
):
    r"""Second-order kernels ``(A_plus, A_minus)`` of components travelling towards ``theta``.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Component angular frequencies, > 0 (rad/s; nondimensional with
        ``g = 1``).  Frequencies may repeat when directions differ.
    theta : array_like, shape (N,)
        Directions of travel, radians counter-clockwise from +x.
    profile : Profile or vector profile
        Horizontal current in the surface frame (``U(0) = 0``): a scalar
        profile is the current along +x; a vector profile
        (:func:`estuarywaves.profiles.vector`) gives both components.
    g : float
        Gravitational acceleration.
    depth : float or None
        Still-water depth ``h`` (flat bed, ``w₂(−h) = 0``); ``None`` is deep water.
    n_steps : int
        RK4 steps of the vertical integration (even, ≥ 16).
    on_critical : {"omit", "raise"}
        Treatment of pairs with a critical layer or near the free-wave
        resonance, as in :func:`~estuarywaves.second_order.kernels`.
    return_info : bool
        Also return a :class:`DirectionalKernelInfo`.
    estimate_error : bool
        Solve again on half the steps for the Richardson error estimate.
    progress : callable, optional
        ``progress(done, total)`` called after each block of pairs.

    Returns
    -------
    A_plus, A_minus : ndarray, shape (N, N)
        Real symmetric kernels (1/m); ``A_minus`` has a zero diagonal.
        With all ``theta`` equal to 0 they equal
        :func:`~estuarywaves.second_order.kernels` (for a vector profile, on
        its component along +x).
    info : DirectionalKernelInfo, optional
    """
    if on_critical not in ("omit", "raise"):
        raise ValueError(f"on_critical must be 'omit' or 'raise', got {on_critical!r}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    om, th = check_directions(omega, theta)
    ux_p, uy_p = _components(profile)
    column = water_column(ux_p, depth)
    if uy_p is not None:
        water_column(uy_p, depth)
    h = column.depth
    dirs, groups = _direction_groups(th)
    k = np.empty(om.size)
    for d, idx in zip(dirs, groups):
        k[idx] = dispersion.wavenumber(om[idx], _along(profile, float(d)), g, h)
    n = om.size
    z = _levels(profile, h, k, n_steps)
    if z is None:
        z_top = np.array([float(column.start_level(-dispersion.DEPTH_FACTOR / k.min())), 0.0])
        grids = [(z_top, _fields(om, th, k, profile, h, z_top, groups, dirs))]
        curved = False
    else:
        grids = [(z, _fields(om, th, k, profile, h, z, groups, dirs))]
        if estimate_error:
            grids.append((z[::2], _fields(om, th, k, profile, h, z[::2], groups, dirs)))
        curved = True
    f0 = grids[0][1]
    curv_scale = max(float(np.max(np.abs(f0.ux[2]))), float(np.max(np.abs(f0.uy[2]))))
    curv_scale = curv_scale if curv_scale > 0 else np.inf

    out = {sgn: [np.zeros((n, n)), np.zeros((n, n)), np.full((n, n), np.nan),
                 np.full((n, n), np.inf)] for sgn in (1, -1)}
    iu, ju = np.triu_indices(n)
    plans = []
    for sign in (1, -1):
        if sign == 1:
            ia, ib = iu, ju
        else:
            off = iu != ju
            lo, hi = iu[off], ju[off]
            swap = om[lo] > om[hi]
            ia, ib = np.where(swap, lo, hi), np.where(swap, hi, lo)
        plans.append((sign, ia, ib))
    total = sum(p[1].size for p in plans)
    done = 0
    for sign, ia, ib in plans:
        A, E, ZC, R = out[sign]
        for s in range(0, ia.size, _BLOCK):
            sl = slice(s, s + _BLOCK)
            vals = []
            for zz, fields in grids:
                val, zc_g, res_g = _solve_block(om, th, k, fields, column, g, zz,
                                                ia[sl], ib[sl], sign, curv_scale)
                vals.append(val)
                if len(vals) == 1:
                    zc, res = zc_g, res_g
            for (p, q) in ((ia[sl], ib[sl]), (ib[sl], ia[sl])):
                A[p, q] = vals[0]
                ZC[p, q] = zc
                R[p, q] = res
                if len(vals) > 1:
                    E[p, q] = 2.0 * np.abs(vals[0] - vals[1]) / 15.0
            done += vals[0].size
            if progress is not None:
                progress(done, total)
    a_plus, e_plus, zc_plus, r_plus = out[1]
    a_minus, e_minus, zc_minus, r_minus = out[-1]
    crit_p = np.isfinite(zc_plus)
    crit_m = np.isfinite(zc_minus)
    info = DirectionalKernelInfo(om, k, e_plus, e_minus, crit_p, crit_m, zc_plus, zc_minus,
                                 n_steps if curved else 0, h, r_plus, r_minus, th)
    if curved and not estimate_error:
        e_plus[:] = np.nan
        e_minus[:] = np.nan
    e_plus[info.omitted_plus] = 0.0
    e_minus[info.omitted_minus] = 0.0
    _report(info, om, th, on_critical)
    if return_info:
        return a_plus, a_minus, info
    return a_plus, a_minus


def _report(info: DirectionalKernelInfo, om, th, on_critical: str) -> None:
    """Warn about (or refuse) omitted pairs, naming a few of them."""
    def examples(mask_p, mask_m):
        pairs = np.argwhere(np.triu(mask_p) | np.triu(mask_m, 1))[:3]
        return [((float(om[i]), float(th[i])), (float(om[j]), float(th[j]))) for i, j in pairs]

    msgs = []
    if info.n_critical:
        msgs.append(
            f"{info.n_critical} component pair(s) have a critical layer (W = K·U(z) where the "
            f"current curves or forces the bound wave): "
            f"{int(np.triu(info.critical_plus).sum())} sum and "
            f"{int(np.triu(info.critical_minus, 1).sum())} difference component(s), e.g. "
            f"((ω_i, θ_i), (ω_j, θ_j)) = {examples(info.critical_plus, info.critical_minus)}"
        )
    if info.n_resonant:
        msgs.append(
            f"{info.n_resonant} component pair(s) force a bound component that is nearly a free "
            f"wave (relative residual < {second_order.RESONANCE_TOL:g}), e.g. "
            f"{examples(info.resonant_plus, info.resonant_minus)}"
        )
    for msg in msgs:
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; their kernel entries are set to 0", CriticalLayerWarning,
                      stacklevel=3)
