r"""Second-order bound waves on a depth-varying current: the kernels A⁺ and A⁻.

For linear components ``ζ₁ = Σ_i a_i cos ψ_i`` (``ψ_i = k_i x − ω_i t + θ_i``)
the second-order elevation is

.. math::

    ζ_2 = Σ_i Σ_j a_i a_j [A^+_{ij} \cos(ψ_i + ψ_j) + A^-_{ij} \cos(ψ_i − ψ_j)],

with real, signed, symmetric kernels and ``A⁻_ii = 0`` (the mean level is not
modelled).  Without current, ``A⁺_ij = (k_i + k_j)/4`` and
``A⁻_ij = −|k_i − k_j|/4`` (Longuet-Higgins 1963).

On a flat bed at ``z = −h`` (``depth=h``) the same kernels hold with the
finite-depth linear modes and the bed condition ``w₂(−h) = 0``; without
current they are the unidirectional kernels of Sharma & Dean (1981), and
``A⁻`` no longer vanishes as ``ω_j → ω_i`` (the set-down under a wave group).
The derivation (two dimensions, surface frame ``U(0) = 0``) is written out
step by step in ``docs/second_order.md``; in short, for the
component ``e^{i(Kx − Wt)}`` with ``K = k_i ± k_j``, ``W = ω_i ± ω_j`` and
``ŵ₂ = −i Y(z)``:

* Interior (vorticity equation, with ``Ω₂ = W − KU``)::

      Ω₂ (Y'' − K² Y) + K U'' Y = K R,   R = −(u₁ q₁ₓ + w₁ q₁_z)^

  where ``q₁ = −U'' ω φ / Ω`` is the linear perturbation vorticity.  Written
  in divergence form ``R = −[iK (u₁q₁)^ + ((w₁q₁)^)']`` and with
  ``V = Y' + K G/Ω₂`` it becomes the first-order system without derivatives of
  the forcing::

      Y' = V − K G / Ω₂
      V' = (K² − K U''/Ω₂) Y + K² H / Ω₂ + K² U' G / Ω₂²

  with the real products ``H = ¼(û_a q̂_b + û_b q̂_a)`` and
  ``G = ¼(w̃_a q̂_b ± w̃_b q̂_a)`` (``w̃ = ωφ``).
* Surface (kinematic and dynamic conditions expanded about ``z = 0``)::

      W² Y'(0) − (g K² − W K U'(0)) Y(0) = g K² c_k + W K n_x − W K² c_d
      A = (Y(0) + c_k) / W

  with ``c_k, n_x, c_d`` the quadratic surface terms listed in the docs.
* ``Y(−h) = 0`` on the bed (``Y → 0`` at depth in deep water).

Numerical method
----------------
All pairs share one geometric vertical grid from ``z_b`` to 0 (spacing
``≈ γ(|z| + ℓ)/n``, ``ℓ = min(1/(2 k_max), profile length scale)``), with
``z_b = max(z_u, −h)`` and ``z_u`` the level below which the profile is
uniform (there the forcing vanishes and the homogeneous solution is the bed
solution ``sinh K(z + h)``, ``e^{Kz}`` in deep water; see
:mod:`estuarywaves.water_column`).  The linear modes are
computed on the grid and its midpoints; for each pair the particular solution
(started at rest at ``z_b``) and the decaying homogeneous solution are
integrated upward by RK4, pair by pair in a compiled loop
(:func:`estuarywaves.bound_pairs.solve`) or vectorised over pairs in numpy
(``compiled=False``, the reference); the surface condition fixes the
homogeneous amplitude.  Convergence is ``O(n⁻⁴)``; the solution on
``n/2`` steps gives the Richardson error estimate ``2|A_n − A_{n/2}|/15``.
Profiles without curvature (uniform, linear) have no interior forcing and
``Y = B sinh K(z + h)/sinh Kh`` (``B e^{Kz}``) exactly, so no integration is
needed.

Long-wave resonance
-------------------
The homogeneous amplitude is ``B = (rhs − ...)/D`` with
``D = W² Yh'(0) − (gK² − WKU'(0)) Yh(0)``: the linear surface condition of a
free wave evaluated at the bound component's ``(K, W)``.  On finite depth a
difference component of long waves travels at nearly the shallow-water speed
(``W/K → sqrt(gh)`` as ``kh → 0``), ``D → 0`` and the bound response grows
without bound.  The relative residual
``|D| / (W²|Yh'(0)| + |gK² − WKU'(0)||Yh(0)|)`` is computed for every pair;
pairs where it is below ``RESONANCE_TOL = 0.05`` are treated like critical
layers.  Without current the residual is ``(1 − r²)/(1 + r²)`` with
``r = W/sqrt(gK tanh Kh)`` the phase speed over the free-wave speed, so the
flag is ``r > 0.951``, a response amplified more than ``1/(1 − r²) = 10.5``
times (:func:`estuarywaves.theory.long_wave_resonance`); these pairs are omitted with a
warning (``on_critical="omit"``) or an error (``"raise"``), and listed in
:class:`KernelInfo`.

Critical layers
---------------
A component whose phase speed ``W/K`` equals ``U(z)`` somewhere in the column
where ``U'' ≠ 0`` makes the interior equation singular.  Such pairs are
detected on the grid (a sign change of ``Ω₂`` at a level where
``|U''| > 1e-8 max|U''|``).  With ``on_critical="omit"`` (default) their
kernel entries are set to 0 (the bound component is left out of ζ₂), a
:class:`~estuarywaves.dispersion.CriticalLayerWarning` is issued, and the
affected pairs are returned in :class:`KernelInfo`;
:func:`critical_energy_fraction` tells how much of the spectrum's pair energy
they carry.  ``on_critical="raise"`` raises instead.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import dispersion, vertical
from .dispersion import CriticalLayerError, CriticalLayerWarning
from .profiles import Profile
from .threads import thread_count
from .water_column import WaterColumn, water_column

__all__ = [
    "KernelInfo",
    "kernels",
    "narrowband_coefficient",
    "stokes_coefficient",
    "setdown_coefficient",
    "narrowband_coefficients",
    "critical_energy_fraction",
    "check_frequencies",
]

DEFAULT_STEPS = 256
_BLOCK = 2048
_COMPILED_BLOCK = 4096
_CURVED_TOL = 1e-8
RESONANCE_TOL = 0.05


@dataclass(frozen=True)
class KernelInfo:
    """Diagnostics of a kernel computation.

    Attributes
    ----------
    omega, k : ndarray, shape (N,)
        Frequencies and their linear wavenumbers.
    error_plus, error_minus : ndarray, shape (N, N)
        Richardson estimates of the absolute discretisation error.
    critical_plus, critical_minus : ndarray of bool, shape (N, N)
        Pairs whose sum / difference component has a critical level.
    z_critical_plus, z_critical_minus : ndarray, shape (N, N)
        Depth of that critical level (NaN where none).
    n_steps : int
        RK4 steps of the vertical integration (0 for uncurved profiles).
    depth : float or None
        Water depth of the column (``None``: deep water).
    resonance_plus, resonance_minus : ndarray, shape (N, N)
        Relative free-wave residual ``|D|/scale`` of each bound component
        (small: near a free wave, see module docstring).
    resonant_plus, resonant_minus : ndarray of bool, shape (N, N)
        Pairs with ``resonance < RESONANCE_TOL``, omitted like critical layers.
    """

    omega: NDArray[np.float64]
    k: NDArray[np.float64]
    error_plus: NDArray[np.float64]
    error_minus: NDArray[np.float64]
    critical_plus: NDArray[np.bool_]
    critical_minus: NDArray[np.bool_]
    z_critical_plus: NDArray[np.float64]
    z_critical_minus: NDArray[np.float64]
    n_steps: int
    depth: float | None = None
    resonance_plus: NDArray[np.float64] | None = None
    resonance_minus: NDArray[np.float64] | None = None

    @property
    def resonant_plus(self) -> NDArray[np.bool_]:
        if self.resonance_plus is None:
            return np.zeros_like(self.critical_plus)
        return self.resonance_plus < RESONANCE_TOL

    @property
    def resonant_minus(self) -> NDArray[np.bool_]:
        if self.resonance_minus is None:
            return np.zeros_like(self.critical_minus)
        m = self.resonance_minus < RESONANCE_TOL
        np.fill_diagonal(m, False)
        return m

    @property
    def n_critical(self) -> int:
        """Number of unordered pairs with a critical layer (sum or difference)."""
        both = np.triu(self.critical_plus) | np.triu(self.critical_minus, 1)
        return int(both.sum())

    @property
    def n_resonant(self) -> int:
        """Number of unordered pairs near the free-wave resonance (sum or difference)."""
        both = np.triu(self.resonant_plus) | np.triu(self.resonant_minus, 1)
        return int(both.sum())

    @property
    def omitted_plus(self) -> NDArray[np.bool_]:
        """Sum components set to 0 (critical layer or resonance)."""
        return self.critical_plus | self.resonant_plus

    @property
    def omitted_minus(self) -> NDArray[np.bool_]:
        """Difference components set to 0 (critical layer or resonance)."""
        return self.critical_minus | self.resonant_minus


def check_frequencies(omega: ArrayLike, name: str = "omega") -> NDArray[np.float64]:
    """Validate component frequencies: 1-D, finite, > 0, strictly increasing."""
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


def _is_curved(profile: Profile) -> bool:
    return not profile.is_linear


def _surface_terms(om, k, phi0, dphi0, d2phi0, du0, ia, ib, sign):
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


def _grid(column: WaterColumn, k: NDArray, n: int) -> NDArray:
    """Levels for RK4 on the fine and the coarse grid, ascending, ending at 0.

    Coarse nodes are ``n/2`` geometric steps merged with the levels that
    resolve a sampled profile (:func:`~estuarywaves.dispersion.sample_nodes`);
    the fine nodes add the arithmetic midpoints of the coarse cells, and the
    levels add those of the fine cells, so that each solve finds its RK4
    midpoints among the levels.
    """
    profile = column.profile
    z_u = column.uniform_level
    z_b = z_u if np.isfinite(z_u) else -dispersion.DEPTH_FACTOR / (2.0 * k.min())
    ell = min(1.0 / (2.0 * k.max()), dispersion.profile_length_scale(profile))
    return grid_levels(z_b, ell, dispersion.sample_nodes(profile, 2), n)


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
    gamma = np.log1p(abs(z_b) / ell)
    t = np.linspace(1.0, 0.0, n // 2 + 1)
    coarse = z_b * np.expm1(gamma * t) / np.expm1(gamma)
    coarse[0] = z_b
    coarse[-1] = 0.0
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


def _integrate(c, s1, s2, h, K, Yh, Vh):
    """Particular (from rest) and homogeneous (from the bed state) solutions at the top.

    ``Y' = V − s1, V' = cY + s2`` and ``Yh' = Vh, Vh' = c Yh`` by
    :mod:`estuarywaves.vertical`; ``c, s1, s2`` are given on the levels (RK4
    nodes at even, midpoints at odd indices), ``h`` are the node spacings.
    Returns ``Y, Y', Yh, Yh'``.
    """
    Y, dY = vertical.forced(c[0::2], c[1::2], s1[0::2], s1[1::2], s2[0::2], s2[1::2], h)
    Yh, Vh = vertical.homogeneous(c[0::2], c[1::2], h, Yh, Vh, K)
    return Y, dY, Yh, Vh


def _pair_surface(om, k, modes, profile, g, ia, ib, sign):
    """``K, W``, the kinematic term ``c_k``, the surface forcing and ``gK² − WKU'(0)``."""
    K = k[ia] + sign * k[ib]
    W = om[ia] + sign * om[ib]
    du0 = float(profile.dU(np.array(0.0)))
    phi0, dphi0, d2phi0 = modes.phi[-1], modes.dphi[-1], modes.d2phi[-1]
    ck, nx, cd = _surface_terms(om, k, phi0, dphi0, d2phi0, du0, ia, ib, sign)
    rhs = g * K**2 * ck + W * K * nx - W * K**2 * cd
    beta0 = g * K**2 - W * K * du0
    return K, W, ck, rhs, beta0


def _kernel_values(K, W, ck, rhs, beta0, Yp, dYp, Yh, dYh, crit):
    """``A`` of the pairs from the top values of the particular and homogeneous solutions,
    0 where critical or near the free-wave resonance; and the free-wave residual."""
    den = W**2 * dYh - beta0 * Yh
    res = np.abs(den) / (W**2 * np.abs(dYh) + np.abs(beta0) * np.abs(Yh))
    B = (rhs - W**2 * dYp + beta0 * Yp) / den
    A = (Yp + B * Yh + ck) / W
    return np.where(crit | (res < RESONANCE_TOL), 0.0, A), res


def _wave_fields(modes):
    """``U, U', U''`` on the levels and the waves' ``w̃ = ωφ``, ``u = ωφ'/k`` and
    vorticity ``q = −U''ωφ/Ω``, each (levels, N)."""
    U, dU, d2U = modes.U[:, 0], modes.dU[:, 0], modes.d2U[:, 0]
    wr = modes.omega * modes.phi
    ur = modes.omega * modes.dphi / modes.k
    qr = -d2U[:, None] * modes.omega * modes.phi / (modes.omega - modes.k * U[:, None])
    return U, dU, d2U, wr, ur, qr


def _solve_pairs(om, k, modes, column, g, z, ia, ib, sign, curved):
    """Kernel values, critical levels and free-wave residuals for the pairs (ia, ib)."""
    K, W, ck, rhs, beta0 = _pair_surface(om, k, modes, column.profile, g, ia, ib, sign)
    zc = np.full(K.shape, np.nan)
    if not curved:
        # Y = B φ_K(z) with φ_K'(0) = K coth Kh: (W² K coth Kh − gK² + WKU'₀) B = rhs
        adm = column.admittance(K)
        den = W**2 * adm - beta0
        res = np.abs(den) / (W**2 * np.abs(adm) + np.abs(beta0))
        B = rhs / den
        A = (B + ck) / W
        return np.where(res < RESONANCE_TOL, 0.0, A), zc, res
    U, dU, d2U, wr, ur, qr = _wave_fields(modes)
    Om = W[None, :] - K[None, :] * U[:, None]
    curved_level = np.abs(d2U) > _CURVED_TOL * np.max(np.abs(d2U))
    zc = dispersion.highest_sign_change(Om, curved_level, z)
    crit = np.isfinite(zc)
    Om_safe = np.where(crit[None, :], 1.0, Om)
    H = 0.25 * (ur[:, ia] * qr[:, ib] + ur[:, ib] * qr[:, ia])
    G = 0.25 * (wr[:, ia] * qr[:, ib] + sign * wr[:, ib] * qr[:, ia])
    c = K**2 - K * d2U[:, None] / Om_safe
    s1 = K * G / Om_safe
    s2 = K**2 * H / Om_safe + K**2 * dU[:, None] * G / Om_safe**2
    Yh0, Vh0 = column.bed_state(K, z[0])
    Yp, dYp, Yh, dYh = _integrate(c, s1, s2, np.diff(z[::2]), K, Yh0, Vh0)
    A, res = _kernel_values(K, W, ck, rhs, beta0, Yp, dYp, Yh, dYh, crit)
    return A, zc, res


@dataclass(frozen=True)
class _CompiledGrid:
    """The linear fields of one grid as :func:`estuarywaves.bound_pairs.solve` takes them.

    A long-crested sea is the directional problem with every wave and bound
    component along +x (``cos Θ = 1``, ``sin Θ = 0``): the horizontal
    velocity is ``u_x = ωφ'/k``, the vorticity ``ξ_y = q = −U''ωφ/Ω``, and
    the transverse velocity, ``ξ_x`` and ``ξ_z`` vanish.  Then the
    directional ``H = ¼(u_a ξ_b + u_b ξ_a)`` and ``G = ¼(w̃_a ξ_b ± w̃_b ξ_a)``
    are the two-dimensional products to the last bit.  No wave is flagged
    active: the curved levels are those where ``|U''| > tol``, as in
    :func:`_solve_pairs`.
    """

    z: NDArray
    rows: tuple[NDArray, ...]   # ux, uy, xx, xy, wr, zr, act, each (N, nl)
    cur: NDArray                # (6, nl): U, U', U'', 0, 0, 0
    still: NDArray              # cur with U = 0: Ω₂ ≡ 1 when W = 1
    tol: float

    @classmethod
    def of(cls, modes, z) -> _CompiledGrid:
        U, dU, d2U, wr, ur, qr = _wave_fields(modes)
        zero = np.zeros((modes.omega.size, z.size))
        rows = tuple(np.ascontiguousarray(x) for x in (ur.T, zero, zero, qr.T, wr.T, zero))
        rows += (np.zeros(zero.shape, dtype=np.bool_),)
        flat = np.zeros_like(U)
        cur = np.ascontiguousarray(np.stack([U, dU, d2U, flat, flat, flat]))
        still = cur.copy()
        still[0] = 0.0
        return cls(np.ascontiguousarray(z), rows, cur, still,
                   _CURVED_TOL * float(np.max(np.abs(d2U))))


def _solve_pairs_compiled(engine, om, k, modes, grid: _CompiledGrid, column, g, ia, ib, sign,
                          critical_residual):
    """:func:`_solve_pairs` on a curved profile by the compiled per-pair solver.

    With ``critical_residual`` the pairs found critical are solved again with
    ``Ω₂`` replaced by 1, as :func:`_solve_pairs` does, for their free-wave
    residual (their kernel values are 0 either way).
    """
    K, W, ck, rhs, beta0 = _pair_surface(om, k, modes, column.profile, g, ia, ib, sign)
    Yh0, Vh0 = column.bed_state(K, grid.z[0])
    Yh0, Vh0 = np.ascontiguousarray(Yh0), np.ascontiguousarray(Vh0)
    one, zero = np.ones(K.shape), np.zeros(K.shape)
    ia, ib = np.ascontiguousarray(ia), np.ascontiguousarray(ib)

    def solve(sel, W_, cur):
        return engine.solve(grid.z, ia[sel], ib[sel], float(sign), K[sel], one[sel], zero[sel],
                            W_[sel], *grid.rows, cur, grid.tol, Yh0[sel], Vh0[sel], True)

    Yp, dYp, Yh, dYh, zc, _ = solve(slice(None), W, grid.cur)
    crit = np.isfinite(zc)
    if critical_residual and crit.any():
        sel = np.flatnonzero(crit)
        Yp[sel], dYp[sel], Yh[sel], dYh[sel], _, _ = solve(sel, one, grid.still)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        A, res = _kernel_values(K, W, ck, rhs, beta0, Yp, dYp, Yh, dYh, crit)
    return A, zc, res


def _run_blocks(solve, blocks, n_workers: int, out: dict, total: int,
                progress: Callable[[int, int], None] | None) -> None:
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


def _compiled():
    """The compiled pair solver :mod:`estuarywaves.bound_pairs`, or ``None`` without numba."""
    try:
        from . import bound_pairs
    except ImportError:  # pragma: no cover - numba missing
        return None
    return bound_pairs


def kernels(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
    on_critical: str = "omit",
    return_info: bool = False,
    estimate_error: bool = True,
    progress: Callable[[int, int], None] | None = None,
    workers: int | None = None,
    compiled: bool | None = None,
):
    """Second-order kernels ``(A_plus, A_minus)`` for the given component frequencies.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Component angular frequencies, strictly increasing, > 0 (rad/s; or
        nondimensional with ``g = 1``).
    profile : Profile
        Current along the wave direction, surface frame (``U(0) = 0``), with
        ``U``, ``dU``, ``d2U``.
    g : float
        Gravitational acceleration.
    depth : float or None
        Still-water depth ``h`` (flat bed at ``z = −h``, ``w₂(−h) = 0``);
        ``None`` (default) is deep water, the limit ``h → ∞``.
    n_steps : int
        RK4 steps of the vertical integration (even, ≥ 16).
    on_critical : {"omit", "raise"}
        Treatment of pairs with a critical layer or near the free long-wave
        resonance (see module docstring).
    return_info : bool
        Also return a :class:`KernelInfo`.
    estimate_error : bool
        Solve a second time on half the steps for the Richardson error
        estimate (default).  ``False`` skips it (the errors in ``info`` are
        then NaN); the kernels are the same to the last bit.
    progress : callable, optional
        ``progress(done, total)`` after each block of pairs (sum and
        difference pairs counted together); ``None`` (default) is silent.
    workers : int, optional
        Threads solving blocks of pairs at once with the compiled solver
        (default: :data:`estuarywaves.threads.solver_threads` if set, else the CPUs
        this process may use; the numpy solve uses one).
        The kernels and ``info`` do not depend on it.
    compiled : bool, optional
        On a curved profile, solve the vertical problems pair by pair with
        the compiled loop :func:`estuarywaves.bound_pairs.solve` (numba), for
        the fine and the coarse grid: ``None`` (default) when numba can be
        imported, ``True`` to require it (``ImportError`` otherwise),
        ``False`` for the vectorised numpy solve, the reference.  Both form
        the same coefficients in the same order and run the same RK4 steps;
        they agree to round-off (to the last bit where tested).  Profiles
        without curvature have the closed form either way.

    Returns
    -------
    A_plus, A_minus : ndarray, shape (N, N)
        Real symmetric kernels (1/m) in the convention of the module
        docstring; ``A_minus`` has a zero diagonal.
    info : KernelInfo, optional
    """
    if on_critical not in ("omit", "raise"):
        raise ValueError(f"on_critical must be 'omit' or 'raise', got {on_critical!r}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    dispersion.check_profile(profile)
    om = check_frequencies(omega)
    column = water_column(profile, depth)
    h = column.depth
    k = np.asarray(dispersion.wavenumber(om, profile, g, h), dtype=float)
    n = om.size
    curved = _is_curved(profile)
    if curved:
        # fine solve on all levels; coarse solve (half the steps, its own linear
        # modes) on every other level, for the Richardson error estimate
        z = _grid(column, k, n_steps)
        grids = [(z, dispersion.linear_modes(om, k, profile, z, h))]
        if estimate_error:
            grids.append((z[::2], dispersion.linear_modes(om, k, profile, z[::2], h)))
    else:
        z = np.array([float(column.start_level(-dispersion.DEPTH_FACTOR / k.min())), 0.0])
        grids = [(z, dispersion.linear_modes(om, k, profile, z, h))]
    engine = _compiled() if curved and compiled is not False else None
    if compiled is True and _compiled() is None:
        raise ImportError("kernels: compiled=True needs numba")
    n_workers = thread_count(workers)
    if engine is not None:
        grids = [(zz, modes, _CompiledGrid.of(modes, zz)) for zz, modes in grids]
    else:
        grids = [(zz, modes, None) for zz, modes in grids]
    a_plus = np.zeros((n, n))
    a_minus = np.zeros((n, n))
    e_plus = np.zeros((n, n))
    e_minus = np.zeros((n, n))
    zc_plus = np.full((n, n), np.nan)
    zc_minus = np.full((n, n), np.nan)
    r_plus = np.full((n, n), np.inf)
    r_minus = np.full((n, n), np.inf)
    out = {1: (a_plus, e_plus, zc_plus, r_plus), -1: (a_minus, e_minus, zc_minus, r_minus)}
    iu, ju = np.triu_indices(n)
    off = iu != ju
    # for the difference use a = higher frequency so that K, W > 0
    pairs = {1: (iu, ju), -1: (ju[off], iu[off])}
    size = _BLOCK if engine is None else _COMPILED_BLOCK
    blocks = [(sign, slice(s, s + size)) for sign in (1, -1)
              for s in range(0, pairs[sign][0].size, size)]
    total_pairs = iu.size + int(np.count_nonzero(off))

    def solve(block):
        sign, sl = block
        ia, ib = pairs[sign][0][sl], pairs[sign][1][sl]
        vals = []
        for zz, modes, fields in grids:
            if fields is None:
                val, zc_g, res_g = _solve_pairs(om, k, modes, column, g, zz, ia, ib, sign,
                                                curved)
            else:
                val, zc_g, res_g = _solve_pairs_compiled(engine, om, k, modes, fields, column,
                                                         g, ia, ib, sign, not vals)
            vals.append(val)
            if len(vals) == 1:
                zc, res = zc_g, res_g
        err = 2.0 * np.abs(vals[0] - vals[1]) / 15.0 if len(vals) > 1 else None
        return sign, ia, ib, vals[0], err, zc, res

    n_workers = min(n_workers, len(blocks)) if engine is not None else 1
    _run_blocks(solve, blocks, n_workers, out, total_pairs, progress)
    crit_p = np.isfinite(zc_plus)
    crit_m = np.isfinite(zc_minus)
    info = KernelInfo(om, k, e_plus, e_minus, crit_p, crit_m, zc_plus, zc_minus,
                      n_steps if curved else 0, h, r_plus, r_minus)
    if curved and not estimate_error:
        e_plus[:] = np.nan
        e_minus[:] = np.nan
    # a pair omitted on the fine grid has no meaningful error estimate
    e_plus[info.omitted_plus] = 0.0
    e_minus[info.omitted_minus] = 0.0
    if info.n_critical:
        pairs = np.argwhere(np.triu(crit_p) | np.triu(crit_m, 1))
        msg = (
            f"{info.n_critical} frequency pair(s) have a critical layer (W/K = U(z) where "
            f"U'' ≠ 0): {int(np.triu(crit_p).sum())} sum and {int(np.triu(crit_m, 1).sum())} "
            f"difference component(s), e.g. (ω_i, ω_j) = "
            f"{[(float(om[i]), float(om[j])) for i, j in pairs[:3]]}"
        )
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; their kernel entries are set to 0", CriticalLayerWarning,
                      stacklevel=2)
    if info.n_resonant:
        pairs = np.argwhere(np.triu(info.resonant_plus) | np.triu(info.resonant_minus, 1))
        msg = (
            f"{info.n_resonant} frequency pair(s) force a bound component that is nearly a "
            f"free wave (relative residual of the free-wave condition < {RESONANCE_TOL:g}; "
            "without current on finite depth, the long-wave resonance W/K → sqrt(gh)), "
            "e.g. (ω_i, ω_j) = "
            f"{[(float(om[i]), float(om[j])) for i, j in pairs[:3]]}"
        )
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; their kernel entries are set to 0", CriticalLayerWarning,
                      stacklevel=2)
    if return_info:
        return a_plus, a_minus, info
    return a_plus, a_minus


def critical_energy_fraction(info: KernelInfo, amplitude: ArrayLike) -> dict[str, float]:
    """Share of the pair energy carried by omitted pairs (critical layers, resonance).

    With component energies ``E_i = a_i²/2`` the pair energy of (i, j) is
    ``E_i E_j``; the shares are ``Σ_omitted E_i E_j / Σ_all E_i E_j`` over
    unordered pairs (``i ≤ j`` for sums, ``i < j`` for differences).

    Returns
    -------
    dict
        ``{"sum": share, "difference": share, "pairs": count,
        "resonant_difference": share, "resonant_pairs": count}``: ``sum``,
        ``difference`` and ``pairs`` count critical layers, the ``resonant_``
        entries the pairs near the free-wave resonance.
    """
    a = np.asarray(amplitude, dtype=float)
    if a.shape != info.omega.shape:
        raise ValueError(f"amplitude must have shape {info.omega.shape}, got {a.shape}")
    e = 0.5 * a**2
    ee = np.outer(e, e)
    tp = np.triu(np.ones_like(ee, bool))
    tm = np.triu(np.ones_like(ee, bool), 1)
    norm_m = max(ee[tm].sum(), 1e-300)
    sp = float(ee[tp & info.critical_plus].sum() / ee[tp].sum())
    sm = float(ee[tm & info.critical_minus].sum() / norm_m)
    rm = float(ee[tm & info.resonant_minus].sum() / norm_m)
    return {
        "sum": sp,
        "difference": sm,
        "pairs": info.n_critical,
        "resonant_difference": rm,
        "resonant_pairs": info.n_resonant,
    }


def stokes_coefficient(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
) -> NDArray[np.float64]:
    """Second-order Stokes coefficient ``A⁺(ω, ω)`` for each ω (any order).

    ``ζ = a cos ψ + A⁺ a² cos 2ψ``; without current ``A⁺ = k/2`` in deep water
    and ``(k/4) cosh kh (2 + cosh 2kh)/sinh³ kh`` on depth ``h``.  This solves
    the monochromatic problem for every ω independently (the diagonal of
    :func:`kernels`), so ω need not be sorted or distinct.

    Returns
    -------
    ndarray
        Same shape as ``omega`` (1/m); NaN where the component ``(2k, 2ω)``
        meets a critical layer or the free-wave resonance (omitted by
        :func:`kernels`, with its warning).
    """
    from .kernel_entries import kernel_entries

    om = np.asarray(omega, dtype=float)
    flat = om.ravel()
    out = np.empty_like(flat)
    for i, w in enumerate(flat):
        ap, _, bad, _ = kernel_entries(np.array([w]), profile, g, depth, plus=[(0, 0)],
                                       n_steps=n_steps)
        out[i] = np.nan if bad[0] else ap[0]
    return out.reshape(om.shape)


SETDOWN_STEP = 1e-3


def setdown_coefficient(
    omega: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
) -> float:
    """Near-diagonal limit ``A⁻₀(ω) = lim_{ω_j → ω_i = ω} A⁻_ij`` (the group set-down).

    ``A⁻_ij`` is a smooth, even function of ``δ = (ω_i − ω_j)/2`` on finite
    depth (the bed solution ``sinh K(z + h)`` is analytic in ``K``), so the
    limit is extrapolated from the pairs ``ω(1 ± ε)`` and ``ω(1 ± 2ε)``,
    ``ε = SETDOWN_STEP``: ``A⁻₀ ≈ (4 A⁻(ε) − A⁻(2ε))/3``, error ``O(ε⁴)``.
    In deep water ``A⁻_ij`` vanishes linearly in ``|δ|`` (``−|k_i − k_j|/4``
    without current, and likewise on the exponential profiles of the
    paper), so the extrapolation returns ``O(ε)`` there (a few 1e-4 of
    ``k``); the narrow-band theory takes ``A⁻₀ = 0`` in deep water.  Without
    current on depth ``h`` it is the classical set-down coefficient
    ``−g (2c_g/c − ½)/(2(gh − c_g²))`` (Longuet-Higgins & Stewart 1962).

    Returns
    -------
    float
        ``A⁻₀`` (1/m); the set-down under a group of envelope ``|B|`` is
        ``A⁻₀ (|B|² − ⟨|B|²⟩)``.
    """
    return narrowband_coefficients(omega, profile, g, depth, n_steps=n_steps)[1]


def narrowband_coefficients(
    omega: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
) -> tuple[float, float]:
    """``(A⁺(ω, ω), A⁻₀(ω))`` from one kernel computation.

    The kernels of ``ω·(1 − 2ε, 1 − ε, 1, 1 + ε, 1 + 2ε)`` (``ε =
    SETDOWN_STEP``) give the Stokes coefficient on the diagonal and the
    set-down limit of :func:`setdown_coefficient` from the symmetric pairs;
    only these three entries are solved
    (:func:`estuarywaves.kernel_entries.kernel_entries`).
    Either is NaN when a component it needs meets a critical layer or the
    free-wave resonance (omitted by :func:`kernels`, with its warning).
    """
    w = float(omega)
    eps = SETDOWN_STEP
    om = w * np.array([1.0 - 2.0 * eps, 1.0 - eps, 1.0, 1.0 + eps, 1.0 + 2.0 * eps])
    from .kernel_entries import kernel_entries

    ap, am, bad_p, bad_m = kernel_entries(om, profile, g, depth, plus=[(2, 2)],
                                          minus=[(1, 3), (0, 4)], n_steps=n_steps)
    a_plus = np.nan if bad_p[0] else float(ap[0])
    a_minus = np.nan if bad_m.any() else float((4.0 * am[0] - am[1]) / 3.0)
    return a_plus, a_minus


def narrowband_coefficient(
    omega_m: float,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = DEFAULT_STEPS,
) -> float:
    """``A⁺(ω_m, ω_m)``, the superharmonic coefficient of the spectral mean wave.

    Enters the narrow-band skewness ``λ₃ = 6 σ (A⁺(ω_m, ω_m) + A⁻₀(ω_m))``
    (with :func:`setdown_coefficient`) and the shear-modified
    Tayfun/Forristall crest distribution.
    """
    return float(
        stokes_coefficient(np.array([float(omega_m)]), profile, g, depth, n_steps=n_steps)[0]
    )


def __getattr__(name: str):
    # the short-crested kernels live in their own module, which builds on this one
    if name == "directional_kernels":
        from .directional_kernels import directional_kernels

        return directional_kernels
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
