r"""The pair problems shared by every second-order kernel: grids, integration, surface terms.

A bound component ``e^{i(Kx − Wt)}`` of the pair ``(a, b)`` solves the
inhomogeneous Rayleigh problem of ``docs/second_order.md`` (the interior system
``Y' = V − KG/Ω₂``, ``V' = (K² − KU''/Ω₂)Y + K²H/Ω₂ + K²U'G/Ω₂²`` and the surface
condition ``W²Y'(0) − (gK² − WKU'(0))Y(0) = gK²c_k + WKn_x − WK²c_d``).  This
module holds what the long-crested (:mod:`.kernels`), short-crested
(:mod:`.directional`) and single-entry (:mod:`.entries`) solvers share: the
vertical grids, the RK4 integration of the particular and homogeneous
solutions, the quadratic surface terms, the kernel value from the top values,
the compiled per-pair run and the threaded block runner.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass
from types import ModuleType

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import ndimage

from estuarywaves.physics import dispersion, vertical
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.water_column import WaterColumn

__all__ = [
    "PAIR_STEPS", "BLOCK", "COMPILED_BLOCK", "CURVED_TOL", "RESONANCE_TOL", "is_curved",
    "surface_terms", "pair_grid", "geometric_levels", "grid_levels", "integrate", "pair_surface",
    "kernel_values",
    "wave_fields", "solve_pairs", "CompiledGrid", "solve_pairs_compiled", "run_blocks",
    "compiled_engine", "check_component_frequencies", "component_wavenumbers",
    "neighbourhood_estimate",
    "free_wave_residual",
]

#: RK4 steps of the vertical grid of every pair problem (the pair grid).
PAIR_STEPS = 256
BLOCK = 2048
COMPILED_BLOCK = 4096
CURVED_TOL = 1e-8
RESONANCE_TOL = 0.05


def free_wave_residual(
    den: NDArray, W: NDArray, first: NDArray, second: NDArray, omega_a: NDArray,
    omega_b: NDArray,
) -> NDArray:
    r"""How far the bound component ``(K, W)`` of a pair is from a free wave.

    The kernel's denominator ``D = W² Y_h'(0) − (gK² − WKU'(0)) Y_h(0)`` is
    the free-wave surface condition at ``(K, W)``; ``first`` and ``second``
    are the magnitudes of its two terms.  Shifting ``W`` by ``δW`` moves ``D``
    by about ``2 δW/W`` times ``first``, so ``|D| / (first + second)`` is the
    bound component's frequency mismatch relative to ``W``.  Relative to ``W``
    this mismatch shrinks with the frequency ratio of a regular pair (a long
    wave modulating a short one: ``x/(1 + x + x²)`` for a sum and ``x`` for a
    difference in deep water, ``x = ω_low/ω_high``), while the pair's forcing
    shrinks at the same rate.  The residual therefore measures the mismatch
    in units of the smallest frequency of the triad ``(ω_a, ω_b, |W|)``:

    .. math:: r = \frac{|D|}{|W^2 Y_h'| + |β_0 Y_h|}
              \frac{|W|}{\min(ω_a, ω_b, |W|)}.

    In deep water without current ``r = (1 + x)/(1 + x + x²) ≥ 2/3`` for a sum
    and ``r = max(x, 1 − x) ≥ 1/2`` for a difference pair at every frequency
    ratio; a near-diagonal difference pair (``|W| ≤ ω_b``) keeps the
    shear-free ``(1 − q²)/(1 + q²)``, ``q`` the bound component's phase speed
    over the free-wave speed, which vanishes at the long-wave resonance
    ``W/K → sqrt(gh)``.  Pairs with ``r < RESONANCE_TOL`` are omitted.

    Parameters
    ----------
    den : ndarray
        ``D`` of the pairs.
    W : ndarray
        Bound frequencies ``ω_a ± ω_b``, rad/s.
    first, second : ndarray
        ``|W² Y_h'(0)|`` and ``|(gK² − WKU'(0)) Y_h(0)|``.
    omega_a, omega_b : ndarray
        The pair's frequencies, rad/s.

    Returns
    -------
    ndarray
        ``r`` (``|D|/(first + second)`` where ``W = 0``).
    """
    aw = np.abs(W)
    low = np.minimum(np.minimum(np.abs(omega_a), np.abs(omega_b)), aw)
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.abs(den) / (first + second)
        return np.where(low > 0, rel * aw / np.where(low > 0, low, 1.0), rel)


def is_curved(profile: Profile) -> bool:
    return not profile.is_linear


def surface_terms(
    om: NDArray, k: NDArray, phi0: NDArray, dphi0: NDArray, d2phi0: NDArray, du0: float, *,
    ia: NDArray, ib: NDArray, sign: int,
) -> tuple[NDArray, NDArray, NDArray]:
    """Quadratic surface terms ``c_k``, ``n_x``, ``c_d`` for the pairs (a, b)."""
    oa, ob, ka, kb = om[ia], om[ib], k[ia], k[ib]
    ur_a, ur_b = oa * dphi0[ia] / ka, ob * dphi0[ib] / kb
    wr_a, wr_b = oa * phi0[ia], ob * phi0[ib]
    wz_a, wz_b = oa * dphi0[ia], ob * dphi0[ib]
    uz_a, uz_b = oa * d2phi0[ia] / ka, ob * d2phi0[ib] / kb
    pz_a, pz_b = oa**2 * phi0[ia], ob**2 * phi0[ib]
    ck = 0.25 * ((wz_a + sign * wz_b) + du0 * (ka + sign * kb) + (ur_b * ka + sign * ur_a * kb))
    nx = 0.25 * (ur_a * ur_b * (ka + sign * kb) - (wr_a * uz_b + sign * wr_b * uz_a))
    cd = 0.25 * (pz_a + pz_b)
    return ck, nx, cd


def pair_grid(column: WaterColumn, k: NDArray, n: int) -> NDArray:
    """Levels for RK4 on the fine and the coarse grid, ascending, ending at 0.

    Coarse nodes are ``n/2`` geometric steps merged with the few levels that
    resolve a sampled profile's curvature under the waves
    (:func:`~estuarywaves.physics.dispersion.profile_nodes`), so that the cost
    does not grow with the number of bins that measured it;
    the fine nodes add the arithmetic midpoints of the coarse cells, and the
    levels add those of the fine cells, so that each solve finds its RK4
    midpoints among the levels.
    """
    profile = column.profile
    z_u = column.uniform_level
    z_b = z_u if np.isfinite(z_u) else -dispersion.DEPTH_FACTOR / (2.0 * k.min())
    ell = min(1.0 / (2.0 * k.max()), dispersion.profile_length_scale(profile, samples=False))
    extra = dispersion.profile_nodes(profile, z_b, float(k.min()),
                                     base=geometric_levels(z_b, ell, n // 2))
    return grid_levels(z_b, ell, extra, n)


def geometric_levels(z_b: float, ell: float, m: int) -> NDArray:
    """``m`` geometric steps from ``z_b`` to 0, finest (about ``ℓ``) at the surface."""
    gamma = np.log1p(abs(z_b) / ell)
    t = np.linspace(1.0, 0.0, m + 1)
    coarse = z_b * np.expm1(gamma * t) / np.expm1(gamma)
    coarse[0] = z_b
    coarse[-1] = 0.0
    return coarse


def grid_levels(z_b: float, ell: float, extra: NDArray, n: int) -> NDArray:
    """The nested RK4 levels of :func:`kernels` from ``z_b`` to 0.

    Parameters
    ----------
    z_b : float
        Lowest level (< 0).
    ell : float
        Length scale of the finest geometric cell at the surface.
    extra : ndarray
        Levels that must be coarse nodes (samples of a measured profile).
    n : int
        Steps of the fine grid (even).

    Returns
    -------
    ndarray
        Levels, ascending, ending at 0: even indices are the nodes of the
        fine grid, indices divisible by 4 those of the coarse grid.
    """
    coarse = geometric_levels(z_b, ell, n // 2)
    coarse = np.unique(np.concatenate([coarse, extra[extra > z_b]]))
    # drop nodes closer than round-off to their neighbour (bisection must stay strict)
    keep = np.concatenate([[True], np.diff(coarse) > 1e-9 * abs(z_b)])
    keep[-1] = True
    coarse = coarse[keep]
    if coarse.size > 1 and coarse[-2] >= coarse[-1]:
        coarse = np.delete(coarse, -2)
    fine = np.empty(2 * coarse.size - 1)
    fine[::2] = coarse
    fine[1::2] = 0.5 * (coarse[1:] + coarse[:-1])
    levels = np.empty(2 * fine.size - 1)
    levels[::2] = fine
    levels[1::2] = 0.5 * (fine[1:] + fine[:-1])
    return levels


def integrate(
    c: NDArray, s1: NDArray, s2: NDArray, h: NDArray, K: NDArray, Yh: NDArray, Vh: NDArray,
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Particular (from rest) and homogeneous (from the bed state) solutions at the top.

    ``Y' = V − s1, V' = cY + s2`` and ``Yh' = Vh, Vh' = c Yh`` by
    :mod:`estuarywaves.physics.vertical`; ``c, s1, s2`` are given on the levels (RK4
    nodes at even, midpoints at odd indices), ``h`` are the node spacings.
    Returns ``Y, Y', Yh, Yh'``.
    """
    Y, dY = vertical.forced(c[0::2], c[1::2], s1[0::2], s1[1::2], s2[0::2], s2[1::2], h)
    Yh, Vh = vertical.homogeneous(c[0::2], c[1::2], h, Yh, Vh, K)
    return Y, dY, Yh, Vh


def pair_surface(
    om: NDArray, k: NDArray, modes: dispersion.LinearModes, profile: Profile, g: float,
    ia: NDArray, ib: NDArray, sign: int,
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    """``K, W``, the kinematic term ``c_k``, the surface forcing and ``gK² − WKU'(0)``."""
    K = k[ia] + sign * k[ib]
    W = om[ia] + sign * om[ib]
    du0 = float(profile.dU(np.array(0.0)))
    phi0, dphi0, d2phi0 = modes.phi[-1], modes.dphi[-1], modes.d2phi[-1]
    ck, nx, cd = surface_terms(om, k, phi0, dphi0, d2phi0, du0, ia=ia, ib=ib, sign=sign)
    rhs = g * K**2 * ck + W * K * nx - W * K**2 * cd
    beta0 = g * K**2 - W * K * du0
    return K, W, ck, rhs, beta0


def kernel_values(
    K: NDArray, W: NDArray, ck: NDArray, rhs: NDArray, beta0: NDArray, *, Yp: NDArray,
    dYp: NDArray, Yh: NDArray, dYh: NDArray, crit: NDArray, om_a: NDArray, om_b: NDArray,
) -> tuple[NDArray, NDArray]:
    """``A`` of the pairs from the top values of the particular and homogeneous solutions,
    0 where critical or near the free-wave resonance; and the free-wave residual."""
    den = W**2 * dYh - beta0 * Yh
    res = free_wave_residual(den, W, W**2 * np.abs(dYh), np.abs(beta0) * np.abs(Yh),
                             om_a, om_b)
    B = (rhs - W**2 * dYp + beta0 * Yp) / den
    A = (Yp + B * Yh + ck) / W
    return np.where(crit | (res < RESONANCE_TOL), 0.0, A), res


def wave_fields(
    modes: dispersion.LinearModes,
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray, NDArray]:
    """``U, U', U''`` on the levels and the waves' ``w̃ = ωφ``, ``u = ωφ'/k`` and
    vorticity ``q = −U''ωφ/Ω``, each (levels, N)."""
    U, dU, d2U = modes.U[:, 0], modes.dU[:, 0], modes.d2U[:, 0]
    wr = modes.omega * modes.phi
    ur = modes.omega * modes.dphi / modes.k
    qr = -d2U[:, None] * modes.omega * modes.phi / (modes.omega - modes.k * U[:, None])
    return U, dU, d2U, wr, ur, qr


def solve_pairs(
    om: NDArray, k: NDArray, modes: dispersion.LinearModes, column: WaterColumn, g: float,
    z: NDArray, *, ia: NDArray, ib: NDArray, sign: int, curved: bool,
) -> tuple[NDArray, NDArray, NDArray]:
    """Kernel values, critical levels and free-wave residuals for the pairs (ia, ib)."""
    K, W, ck, rhs, beta0 = pair_surface(om, k, modes, column.profile, g, ia, ib, sign)
    zc = np.full(K.shape, np.nan)
    if not curved:
        # Y = B φ_K(z) with φ_K'(0) = K coth Kh: (W² K coth Kh − gK² + WKU'₀) B = rhs
        adm = column.admittance(K)
        den = W**2 * adm - beta0
        res = free_wave_residual(den, W, W**2 * np.abs(adm), np.abs(beta0), om[ia], om[ib])
        B = rhs / den
        A = (B + ck) / W
        return np.where(res < RESONANCE_TOL, 0.0, A), zc, res
    U, dU, d2U, wr, ur, qr = wave_fields(modes)
    Om = W[None, :] - K[None, :] * U[:, None]
    curved_level = np.abs(d2U) > CURVED_TOL * np.max(np.abs(d2U))
    zc = dispersion.highest_sign_change(Om, curved_level, z)
    crit = np.isfinite(zc)
    Om_safe = np.where(crit[None, :], 1.0, Om)
    H = 0.25 * (ur[:, ia] * qr[:, ib] + ur[:, ib] * qr[:, ia])
    G = 0.25 * (wr[:, ia] * qr[:, ib] + sign * wr[:, ib] * qr[:, ia])
    c = K**2 - K * d2U[:, None] / Om_safe
    s1 = K * G / Om_safe
    s2 = K**2 * H / Om_safe + K**2 * dU[:, None] * G / Om_safe**2
    Yh0, Vh0 = column.bed_state(K, z[0])
    Yp, dYp, Yh, dYh = integrate(c, s1, s2, np.diff(z[::2]), K, Yh0, Vh0)
    A, res = kernel_values(K, W, ck, rhs, beta0, Yp=Yp, dYp=dYp, Yh=Yh, dYh=dYh, crit=crit,
                           om_a=om[ia], om_b=om[ib])
    return A, zc, res


@dataclass(frozen=True)
class CompiledGrid:
    """The linear fields of one grid as :func:`.compiled_pairs.solve_along_x` takes them.

    A long-crested sea is the directional problem with every wave and bound
    component along +x (``cos Θ = 1``, ``sin Θ = 0``): the horizontal
    velocity is ``u_x = ωφ'/k``, the vorticity ``ξ_y = q = −U''ωφ/Ω``, and
    the transverse velocity, ``ξ_x`` and ``ξ_z`` vanish.  Then the
    directional ``H = ¼(u_a ξ_b + u_b ξ_a)`` and ``G = ¼(w̃_a ξ_b ± w̃_b ξ_a)``
    are the two-dimensional products to the last bit.  No wave is flagged
    active: the curved levels are those where ``|U''| > tol``, as in
    :func:`solve_pairs`.
    """

    z: NDArray
    rows: tuple[NDArray, ...]   # u_x, ξ_y, w̃, each (N, nl)
    cur: NDArray                # (3, nl): U, U', U''
    still: NDArray              # cur with U = 0: Ω₂ ≡ 1 when W = 1
    tol: float

    @classmethod
    def of(cls, modes: dispersion.LinearModes, z: NDArray) -> CompiledGrid:
        U, dU, d2U, wr, ur, qr = wave_fields(modes)
        rows = tuple(np.ascontiguousarray(x) for x in (ur.T, qr.T, wr.T))
        cur = np.ascontiguousarray(np.stack([U, dU, d2U]))
        still = cur.copy()
        still[0] = 0.0
        return cls(np.ascontiguousarray(z), rows, cur, still,
                   CURVED_TOL * float(np.max(np.abs(d2U))))


def solve_pairs_compiled(
    engine: ModuleType, om: NDArray, k: NDArray, modes: dispersion.LinearModes,
    grid: CompiledGrid, column: WaterColumn, g: float, *, ia: NDArray, ib: NDArray, sign: int,
    critical_residual: bool,
) -> tuple[NDArray, NDArray, NDArray]:
    """:func:`solve_pairs` on a curved profile by the compiled per-pair solver
    (:func:`.compiled_pairs.solve_along_x`).

    With ``critical_residual`` the pairs found critical are solved again with
    ``Ω₂`` replaced by 1, as :func:`solve_pairs` does, for their free-wave
    residual (their kernel values are 0 either way).
    """
    K, W, ck, rhs, beta0 = pair_surface(om, k, modes, column.profile, g, ia, ib, sign)
    Yh0, Vh0 = column.bed_state(K, grid.z[0])
    Yh0, Vh0 = np.ascontiguousarray(Yh0), np.ascontiguousarray(Vh0)
    one = np.ones(K.shape)
    ia, ib = np.ascontiguousarray(ia), np.ascontiguousarray(ib)

    def solve(sel, W_, cur):
        return engine.solve_along_x(grid.z, ia[sel], ib[sel], float(sign), K[sel], W_[sel],
                                    *grid.rows, cur, grid.tol, Yh0[sel], Vh0[sel])

    Yp, dYp, Yh, dYh, zc, _ = solve(slice(None), W, grid.cur)
    crit = np.isfinite(zc)
    if critical_residual and crit.any():
        sel = np.flatnonzero(crit)
        Yp[sel], dYp[sel], Yh[sel], dYh[sel], _, _ = solve(sel, one, grid.still)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        A, res = kernel_values(K, W, ck, rhs, beta0, Yp=Yp, dYp=dYp, Yh=Yh, dYh=dYh,
                               crit=crit, om_a=om[ia], om_b=om[ib])
    return A, zc, res


def neighbourhood_estimate(err: NDArray, order: NDArray | None = None, *,
                           zero_diagonal: bool = False) -> None:
    """Each entry of a Richardson estimate takes the largest of its neighbourhood, in place.

    The difference between the solutions on the two grids crosses zero along
    curves of the ``(ω_i, ω_j)`` plane, where the estimate of one entry alone
    would vanish; the 3 × 3 neighbourhood, with the components sorted by
    ``order`` (by frequency, then direction), closes those gaps.  With
    ``zero_diagonal`` the diagonal (``A⁻_ii = 0`` by convention) stays 0.
    """
    if order is None:
        err[:] = ndimage.maximum_filter(err, size=3, mode="nearest")
    else:
        ix = np.ix_(order, order)
        err[ix] = ndimage.maximum_filter(err[ix], size=3, mode="nearest")
    if zero_diagonal:
        np.fill_diagonal(err, 0.0)


def run_blocks(solve: Callable[[object], tuple], blocks: Iterable, n_workers: int, out: dict,
               total: int, progress: Callable[[int, int], None] | None) -> None:
    """Solve the blocks of pairs (in ``n_workers`` threads) and enter them symmetrically.

    ``solve(block)`` returns ``(sign, ia, ib, values, errors or None, critical levels,
    residuals)``; ``out[sign]`` holds the matrices ``(A, E, ZC, R)`` they go into, in
    the order the blocks were given, whatever the number of threads.
    """
    done = 0
    with ThreadPoolExecutor(max_workers=n_workers) if n_workers > 1 else nullcontext() as pool:
        results = pool.map(solve, blocks) if pool is not None else map(solve, blocks)
        for sign, ia, ib, val, err, zc, res in results:
            A, E, ZC, R = out[sign]
            for u, v in ((ia, ib), (ib, ia)):
                A[u, v] = val
                ZC[u, v] = zc
                R[u, v] = res
                if err is not None:
                    E[u, v] = err
            done += val.size
            if progress is not None:
                progress(min(done, total), total)


def compiled_engine() -> ModuleType | None:
    """The compiled pair solver :mod:`.compiled_pairs`, or ``None`` without numba."""
    try:
        from estuarywaves.physics.second_order import compiled_pairs
    except ImportError:  # pragma: no cover - numba missing
        return None
    return compiled_pairs


def check_component_frequencies(omega: ArrayLike, name: str = "omega") -> NDArray[np.float64]:
    """Validate the angular frequencies of wave components, rad/s, as a float array.

    They must be 1-D, finite, > 0 and strictly increasing (so distinct); a
    :class:`ValueError` names ``name`` and the first offending index otherwise.
    """
    om = np.asarray(omega, dtype=float)
    if om.ndim != 1 or om.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {om.shape}")
    bad = ~np.isfinite(om) | (om <= 0)
    if bad.any():
        idx = np.flatnonzero(bad)[:5].tolist()
        raise ValueError(f"{name} must be finite and > 0; bad value(s) at index {idx}")
    d = np.diff(om)
    if np.any(d == 0):
        raise ValueError(
            f"{name} has repeated frequencies at index {np.flatnonzero(d == 0)[:5].tolist()}; "
            "components must have distinct frequencies"
        )
    if np.any(d < 0):
        raise ValueError(
            f"{name} must be sorted in increasing order (first decrease at index "
            f"{int(np.flatnonzero(d < 0)[0]) + 1})"
        )
    return om


def component_wavenumbers(om: NDArray, profile: Profile, g: float, depth: float | None,
                          wavenumbers: ArrayLike | None, name: str) -> NDArray[np.float64]:
    """``k`` of the component frequencies ``om`` (1/m): ``wavenumbers`` where given (checked:
    one finite value > 0 per frequency, else ``ValueError`` naming ``name``), else
    solved (:func:`~estuarywaves.physics.dispersion.wavenumber`)."""
    if wavenumbers is None:
        return np.asarray(dispersion.wavenumber(om, profile, g, depth), dtype=float)
    k = np.asarray(wavenumbers, dtype=float)
    if k.shape != om.shape or not np.all(np.isfinite(k) & (k > 0)):
        raise ValueError(f"{name}: wavenumbers must be {om.size} finite values > 0, one per "
                         "frequency")
    return k
