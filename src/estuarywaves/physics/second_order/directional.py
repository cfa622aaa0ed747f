r"""Second-order kernels of short-crested seas on a current that may turn with depth.

Components travel towards directions ``θ_i`` (radians, counter-clockwise from
+x) with wavevectors ``k_i = k_i (cos θ_i, sin θ_i)``; at the point ``x = 0``
the second-order elevation is

.. math::

    ζ_2 = Σ_i Σ_j a_i a_j [A^+_{ij} \cos(ψ_i + ψ_j) + A^-_{ij} \cos(ψ_i − ψ_j)],

in the convention of :func:`estuarywaves.physics.second_order.kernels` (real, signed,
symmetric, ``A⁻_ii = 0``).  The current is a horizontal vector
``U(z) = (u_x(z), u_y(z))`` in the surface frame, given as a scalar profile
(current along +x) or a vector profile with ``along(θ)``.

The derivation is in ``docs/second_order.md`` §10.  In short, a bound
component ``e^{i(K·x − Wt)}``, ``K = k_a ± k_b``, ``W = ω_a ± ω_b``, obeys the
two-dimensional problem of :mod:`estuarywaves.physics.second_order` along its own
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

The adaptive method
-------------------
With ``method="adaptive"`` every pair is first solved on a grid of ``n_steps/4`` steps and its
half; the coarse value ``A_c`` is kept where its estimate
``E_c = 2|A_c − A_{2c}|/15`` (the largest of its 3 × 3 neighbourhood of
sorted components) is at most ``0.1 · tolerance · max|A|``, ``max|A|`` the
largest entry of both kernels; every other pair is solved as ``"direct"``
does, and so is a deterministic sample of one kept pair in 127, as an
a-posteriori check: where a sampled ``|A_c − A|`` exceeds
``0.1 · tolerance · max|A|`` plus the full grid's estimate, the pairs
within two components of it are solved on the full grid too.  Critical
levels are searched on the levels of the full grid for every pair, so that
the pairs flagged critical (and their ``z_critical``) are those of
``"direct"``; a coarse residual below
``2 × RESONANCE_TOL``, a coarse grid that sees a critical level, or a
value that is not finite sends the pair to the full grid, so that the
resonant pairs are judged on it too.  Error contract: a refined entry is
the ``"direct"`` one (to round-off) with its estimate; a kept entry differs
from it by at most ``tolerance · max|A|``, its reported error (its coarse
estimate was ten times smaller; measured differences reach
``0.22 · tolerance · max|A|`` on 4096 components), so every entry is within
``tolerance · max|A|`` of the exact kernel wherever the direct estimate is
well within it.  The error estimate is always computed (``estimate_error`` is ignored).  It
needs the compiled solver and ``n_steps ≥ 64``; otherwise, and on a
current without curvature or forcing (a closed form), it is
``"direct"`` (``info.method`` says which ran).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import estuarywaves.physics.second_order.refinement as refinement
import estuarywaves.physics.second_order.solver as solver
from estuarywaves.physics import dispersion
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from estuarywaves.physics.profiles import Profile, VectorProfile
from estuarywaves.physics.second_order.long_crested import KernelInfo
from estuarywaves.physics.water_column import water_column
from estuarywaves.runtime.threads import thread_count

__all__ = ["DirectionalKernelInfo", "directional_kernels", "check_directions", "METHODS"]

_BLOCK = 4096
_COMPILED_BLOCK = 1 << 14
_TINY_K = 1e-9
_ACTIVE_TOL = 1e-8
#: the coarse vertical grid of the adaptive method has this many times fewer steps
_COARSE_FACTOR = 4
#: the coarse grid follows a sampled profile's bending to this tolerance (profile_nodes)
_COARSE_PROFILE_TOL = 1e-5
METHODS = ("direct", "adaptive")
#: the residual a first adaptive pass gives the pairs the full grid must solve
_MUST_REFINE = -1.0


@dataclass(frozen=True)
class DirectionalKernelInfo(KernelInfo):
    """:class:`~estuarywaves.physics.second_order.KernelInfo` with the component directions.

    Attributes
    ----------
    theta : ndarray, shape (N,)
        Directions of travel (radians, counter-clockwise from +x).
    method : str
        ``"direct"`` or ``"adaptive"``: how the kernels were computed (see
        :func:`directional_kernels`; ``"direct"`` also where the adaptive method
        had nothing to gain, on a current without curvature or forcing).
    coarse_steps : int
        RK4 steps of the coarse vertical grid of the adaptive method (0: none).
    n_refined : int
        Entries (of both matrices, each pair once) that the adaptive method solved
        again on the full grid because the coarse estimate exceeded its share of the
        tolerance, or the coarse residual was near the free-wave resonance.
    n_checked, n_check_failed : int
        Kept coarse entries solved again on the full grid as an a-posteriori check,
        and those whose difference exceeded their error estimate (their
        neighbourhoods were then solved on the full grid).
    full_plus, full_minus : ndarray of bool, shape (N, N), or None
        Adaptive method: the entries solved on the full grid (refined or checked);
        the others (critical ones aside) are the coarse values.  ``None`` for
        ``"direct"``.
    """

    theta: NDArray[np.float64] | None = None
    method: str = "direct"
    coarse_steps: int = 0
    n_refined: int = 0
    n_checked: int = 0
    n_check_failed: int = 0
    full_plus: NDArray[np.bool_] | None = None
    full_minus: NDArray[np.bool_] | None = None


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
        idx = np.flatnonzero(bad)[:5].tolist()
        raise ValueError(f"omega must be finite and > 0; bad value(s) at index {idx}")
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


def _levels(profile, depth, k: NDArray, n: int, tol: float | None = None) -> NDArray | None:
    """Shared RK4 levels, or ``None`` when the current vanishes (no interior forcing).

    ``tol`` is the tolerance of the nodes a sampled profile adds
    (:func:`~estuarywaves.physics.dispersion.profile_nodes`; default its own).
    """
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
    ell = min([1.0 / (2.0 * k.max())]
              + [dispersion.profile_length_scale(c, samples=False) for c in comps])
    base = solver.geometric_levels(z_b, ell, n // 2)
    kw = {} if tol is None else {"tol": tol}
    extra = np.concatenate([dispersion.profile_nodes(c, z_b, float(k.min()), base=base, **kw)
                            for c in comps])
    return solver.grid_levels(z_b, ell, extra, n)


@dataclass
class _Fields:
    """Linear fields of every component on the levels (real amplitudes).

    Level arrays have shape (nl, N) and are in the fixed frame: horizontal
    velocity ``(u_x, u_y)``, horizontal vorticity ``(ξ_x, ξ_y)``, and the
    real parts ``wr``, ``zr`` of ``ŵ = −i wr``, ``ξ̂_z = −i zr``.  Surface
    values in each wave's own frame have shape (N,).
    """

    ux: NDArray
    uy: NDArray
    xx: NDArray
    xy: NDArray
    wr: NDArray
    zr: NDArray
    ur0: NDArray     # û_∥(0), along k̂_j
    ut0: NDArray     # û_⊥(0), along ẑ×k̂_j
    uz0: NDArray     # ∂z û_∥(0)
    xr0: NDArray     # ξ_∥(0) = −∂z û_⊥(0)
    active: NDArray  # levels where the wave carries vorticity or transverse velocity
    z_critical: NDArray  # (N,) highest level where Ω_j = 0 with the wave's vorticity ≠ 0
    dphi0: NDArray   # φ'(0)
    du0: NDArray     # U_j'(0)
    cur: tuple[NDArray, ...]   # u_x, u_x', u_x'', u_y, u_y', u_y'' of the current on the levels

    def rows(self) -> tuple[NDArray, ...]:
        """``ux, uy, xx, xy, wr, zr, active`` with one contiguous row per wave, (N, nl)."""
        if not hasattr(self, "_rows"):
            self._rows = tuple(np.ascontiguousarray(x.T) for x in (
                self.ux, self.uy, self.xx, self.xy, self.wr, self.zr, self.active))
        return self._rows


def _fields(om, th, k, profile, depth, z) -> _Fields:
    nl = z.size
    m = dispersion.linear_modes_towards(om, th, k, profile, z, depth)
    phi, dphi, d2phi = m.phi, m.dphi, m.d2phi
    ux_p, uy_p = _components(profile)
    zero = np.zeros(nl)
    cur = (ux_p.U(z), ux_p.dU(z), ux_p.d2U(z)) + (
        (uy_p.U(z), uy_p.dU(z), uy_p.d2U(z)) if uy_p is not None else (zero, zero, zero))
    c, s = np.cos(th), np.sin(th)
    U = cur[0][:, None] * c + cur[3][:, None] * s
    dU = cur[1][:, None] * c + cur[4][:, None] * s
    d2U = cur[2][:, None] * c + cur[5][:, None] * s
    dT = -cur[1][:, None] * s + cur[4][:, None] * c
    d2T = -cur[2][:, None] * s + cur[5][:, None] * c
    Om = om - k * U
    ur = om * dphi / k
    ut = -dT * om * phi / Om
    qr = -d2U * om * phi / Om
    xr = om * (d2T * phi / Om + dT * dphi / Om + dT * phi * k * dU / Om**2)
    rot = np.abs(ut) + np.abs(qr) + np.abs(xr)
    active = rot > _ACTIVE_TOL * np.max(rot, axis=0, initial=0.0)[None, :].clip(1e-300)
    return _Fields(
        ux=ur * c - ut * s,
        uy=ur * s + ut * c,
        xx=xr * c - qr * s,
        xy=xr * s + qr * c,
        wr=om * phi,
        zr=-k * ut,
        ur0=ur[-1],
        ut0=ut[-1],
        uz0=(om * d2phi / k)[-1],
        xr0=xr[-1],
        active=active,
        z_critical=dispersion.highest_sign_change(Om, active, z),
        dphi0=dphi[-1],
        du0=dU[-1],
        cur=cur,
    )


@dataclass(frozen=True)
class _Block:
    """Pairs solved together: rows ``(r, j0, j1)`` of the pair triangle.

    Row ``r`` pairs component ``r`` with its partners ``j0 … j1 − 1``.  For the sum
    (``sign = +1``) ``a = r`` and ``b = j``; for the difference ``a = j`` (the
    higher or equal frequency, components being sorted by frequency) and ``b = r``.
    """

    sign: int
    rows: tuple[tuple[int, int, int], ...]

    def pairs(self) -> tuple[NDArray, NDArray]:
        rows = np.array(self.rows, dtype=np.intp).reshape(-1, 3)
        length = rows[:, 2] - rows[:, 1]
        r = np.repeat(rows[:, 0], length)
        start = np.repeat(rows[:, 1] - np.concatenate([[0], np.cumsum(length)[:-1]]), length)
        j = start + np.arange(r.size)
        return (r, j) if self.sign == 1 else (j, r)


def _blocks(n: int, size: int, width: int | None = None) -> list[_Block]:
    """Split the sum (``j ≥ r``) and difference (``j > r``) triangles into blocks of about
    ``size`` pairs.

    Without ``width``, a block holds whole rows.  With ``width``, the triangle is cut
    into column strips ``width`` partners wide and each strip into blocks of rows, so
    that a block's partners, whose fields every row reads again, stay in the cache.
    The blocks do not change any pair's arithmetic.
    """
    out = []
    strips = [(0, n)] if width is None or width >= n else [
        (c0, min(c0 + width, n)) for c0 in range(0, n, width)]
    for sign, first in ((1, 0), (-1, 1)):
        for c0, c1 in strips:
            rows, count = [], 0
            for r in range(min(n - first, c1 - first)):
                j0 = max(c0, r + first)
                rows.append((r, j0, c1))
                count += c1 - j0
                if count >= size:
                    out.append(_Block(sign, tuple(rows)))
                    rows, count = [], 0
            if rows:
                out.append(_Block(sign, tuple(rows)))
    return out


def _strip_width(levels: int, n: int) -> int | None:
    """Partners per strip of :func:`_blocks`: their fields (seven rows of ``levels``
    values each) about 256 kB, between 16 and 512; ``None`` when one strip holds all."""
    width = int(2 ** np.floor(np.log2(max(256_000 / (56.0 * levels), 1.0))))
    width = min(max(width, 16), 512)
    return None if width >= n else width


def _pair_geometry(om, th, k, ia, ib, sign):
    ka, kb = k[ia], k[ib]
    kx = ka * np.cos(th[ia]) + sign * kb * np.cos(th[ib])
    ky = ka * np.sin(th[ia]) + sign * kb * np.sin(th[ib])
    K = np.hypot(kx, ky)
    small = K < _TINY_K * k.max()
    Theta = np.where(small, th[ia] + 0.5 * np.pi, np.arctan2(ky, kx))
    K = np.where(small, _TINY_K * k.max(), K)
    return K, Theta, om[ia] + sign * om[ib]


@dataclass(frozen=True)
class _Problem:
    """What every pair of one call of :func:`directional_kernels` shares.

    Attributes
    ----------
    om, th, k : ndarray, shape (N,)
        Sorted component frequencies (rad/s), directions (rad) and wavenumbers (1/m).
    column : WaterColumn
        The water column of the current's x component.
    g : float
        Gravitational acceleration.
    curv_scale : float
        Largest current curvature ``|U''|`` over the levels (``inf`` if none).
    has_y : bool
        Whether the current has a y component.
    engine : module or None
        The compiled pair solver, or ``None`` for the numpy solve.
    """

    om: NDArray
    th: NDArray
    k: NDArray
    column: object
    g: float
    curv_scale: float
    has_y: bool
    engine: object = None


@dataclass(frozen=True)
class _Pairs:
    """A set of pairs ``(ia, ib)`` of one sign and their bound component.

    ``K`` (1/m), ``Theta`` (rad) and ``W`` (rad/s) are the wavenumber, direction
    and frequency of the bound component ``k_a ± k_b``, ``ω_a ± ω_b``.
    """

    ia: NDArray
    ib: NDArray
    sign: int
    K: NDArray
    Theta: NDArray
    W: NDArray


@dataclass(frozen=True)
class _SurfaceTerms:
    """The surface terms of :func:`_surface`: quadratic terms ``ck``, ``nx``, ``cdyn``,
    the surface shear along ``K̂`` (``duK0``), the forcing ``rhs`` and ``beta0``."""

    ck: NDArray
    nx: NDArray
    cdyn: NDArray
    duK0: NDArray
    rhs: NDArray
    beta0: NDArray


def _surface(prob: _Problem, f: _Fields, pairs: _Pairs) -> _SurfaceTerms:
    """Quadratic surface terms and the surface-condition coefficients of the pairs."""
    om, th, k, g = prob.om, prob.th, prob.k, prob.g
    ia, ib, sign, K, Theta, W = pairs.ia, pairs.ib, pairs.sign, pairs.K, pairs.Theta, pairs.W
    ka, kb = k[ia], k[ib]
    cK, sK = np.cos(Theta), np.sin(Theta)
    ca, sa = np.cos(th[ia] - Theta), np.sin(th[ia] - Theta)
    cb, sb = np.cos(th[ib] - Theta), np.sin(th[ib] - Theta)
    delta = th[ia] - th[ib]
    cd_, sd_ = np.cos(delta), np.sin(delta)
    ur_a, ur_b = f.ur0[ia], f.ur0[ib]
    ut_a, ut_b = f.ut0[ia], f.ut0[ib]
    u_a_kb = kb * (ur_a * cd_ - ut_a * sd_)
    u_b_ka = ka * (ur_b * cd_ + ut_b * sd_)
    upar_a, upar_b = ur_a * ca - ut_a * sa, ur_b * cb - ut_b * sb
    uzK_a = f.uz0[ia] * ca + f.xr0[ia] * sa
    uzK_b = f.uz0[ib] * cb + f.xr0[ib] * sb
    wz_a, wz_b = om[ia] * f.dphi0[ia], om[ib] * f.dphi0[ib]
    ck = 0.25 * ((wz_a + sign * wz_b) + (ka * f.du0[ia] + sign * kb * f.du0[ib])
                 + (u_b_ka + sign * u_a_kb))
    nx = 0.25 * (sign * u_a_kb * upar_b + u_b_ka * upar_a
                 - (om[ia] * uzK_b + sign * om[ib] * uzK_a))
    cdyn = 0.25 * (om[ia] ** 2 + om[ib] ** 2)
    duK0 = f.cur[1][-1] * cK + f.cur[4][-1] * sK
    rhs = g * K**2 * ck + W * K * nx - W * K**2 * cdyn
    beta0 = g * K**2 - W * K * duK0
    return _SurfaceTerms(ck, nx, cdyn, duK0, rhs, beta0)


def _elevation(Y0, dY0, pairs: _Pairs, surf: _SurfaceTerms, g):
    """``A`` from the kinematic condition, or from the dynamic one as ``W → 0``."""
    K, W = pairs.K, pairs.W
    ck, nx, cdyn, duK0 = surf.ck, surf.nx, surf.cdyn, surf.duK0
    kin = (Y0 + ck) / np.where(W > 0, W, 1.0)
    dyn = ((W * dY0 / K + duK0 * Y0 - nx) / K + cdyn) / g
    return np.where(W**2 > 0.01 * g * K, kin, dyn)


def _interior(f: _Fields, row_range: tuple[int, int, int], sign: int, K, Theta, W, curv_scale,
              has_y):
    """Coefficients ``c, s₁, s₂`` of the pairs of row ``r``, partners ``j0 …``, and their
    intrinsic frequency and active levels, each (nl, m); ``row_range`` is ``(r, j0, j1)``.

    ``H = ¼[(u_a × ξ_b)_z + (u_b × ξ_a)_z]`` (independent of ``K̂``) and
    ``G = ¼ K̂⊥·[w_a ξ_b + s w_b ξ_a − zr_a u_b − s zr_b u_a]``, ``K̂⊥ = (−sin Θ, cos Θ)``.
    """
    r, j0, j1 = row_range
    row = slice(r, r + 1)
    part = slice(j0, j1)
    a, b = (row, part) if sign == 1 else (part, row)
    uxa, uya, xxa, xya = f.ux[:, a], f.uy[:, a], f.xx[:, a], f.xy[:, a]
    uxb, uyb, xxb, xyb = f.ux[:, b], f.uy[:, b], f.xx[:, b], f.xy[:, b]
    wa, wb, za, zb = f.wr[:, a], f.wr[:, b], f.zr[:, a], f.zr[:, b]
    cK, sK = np.cos(Theta), np.sin(Theta)
    H = 0.25 * (uxa * xyb - uya * xxb + uxb * xya - uyb * xxa)
    Gx = wa * xxb - za * uxb + sign * (wb * xxa - zb * uxa)
    Gy = wa * xyb - za * uyb + sign * (wb * xya - zb * uya)
    G = 0.25 * (cK * Gy - sK * Gx)
    del Gx, Gy
    if has_y:
        UK = f.cur[0][:, None] * cK + f.cur[3][:, None] * sK
        dUK = f.cur[1][:, None] * cK + f.cur[4][:, None] * sK
        d2UK = f.cur[2][:, None] * cK + f.cur[5][:, None] * sK
    else:
        UK = f.cur[0][:, None] * cK
        dUK = f.cur[1][:, None] * cK
        d2UK = f.cur[2][:, None] * cK
    Om = W - K * UK
    active = f.active[:, a] | f.active[:, b] | (np.abs(d2UK) > _ACTIVE_TOL * curv_scale)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / Om
        c = K**2 - K * d2UK * inv
        s1 = K * G * inv
        s2 = K**2 * inv * (H + dUK * G * inv)
    return c, s1, s2, Om, active


def _rows_of(ia, ib, sign: int) -> tuple[tuple[int, int, int], ...]:
    """The rows ``(r, j0, j1)`` of :class:`_Block` that hold the pairs ``(ia, ib)`` in order."""
    r, j = (ia, ib) if sign == 1 else (ib, ia)
    if r.size == 0:
        return ()
    brk = np.flatnonzero((np.diff(r) != 0) | (np.diff(j) != 1)) + 1
    starts = np.concatenate([[0], brk])
    ends = np.concatenate([brk, [r.size]])
    return tuple((int(r[a]), int(j[a]), int(j[b - 1]) + 1) for a, b in zip(starts, ends,
                                                                         strict=True))


def _pair_blocks(sign: int, p: NDArray, q: NDArray, size: int) -> list[_Block]:
    """Blocks of about ``size`` of the pairs ``(p, q)`` of sorted components (``p ≤ q``)."""
    out = []
    for s0 in range(0, p.size, size):
        sl = slice(s0, s0 + size)
        a, b = (p[sl], q[sl]) if sign == 1 else (q[sl], p[sl])
        out.append(_Block(sign, _rows_of(a, b, sign)))
    return out


def _solve_block(prob: _Problem, f: _Fields, z, block: _Block):
    """Kernel values, critical levels and free-wave residuals of the pairs of a block."""
    ia, ib = block.pairs()
    return _solve_pairs(prob, f, z, block.sign, ia, ib, block.rows)


def _solve_pairs(prob: _Problem, f: _Fields, z, sign, ia, ib, rows=None, geometry=None):
    """Kernel values, critical levels and free-wave residuals of the pairs ``(ia, ib)``.

    ``rows`` are the rows of :class:`_Block` that hold the pairs (the numpy solve
    forms the coefficients row by row); they are found from the pairs if not given.
    ``geometry`` is ``(K, Θ, W)`` of the pairs if already known.
    """
    om, th, k, column, g = prob.om, prob.th, prob.k, prob.column, prob.g
    compiled = prob.engine
    K, Theta, W = geometry if geometry is not None else _pair_geometry(om, th, k, ia, ib,
                                                                        sign)
    pairs = _Pairs(ia, ib, sign, K, Theta, W)
    surf = _surface(prob, f, pairs)
    zc = np.full(K.shape, np.nan)
    adm = column.admittance(K)
    if z.size == 2:
        den = W**2 * adm - surf.beta0
        res = solver.free_wave_residual(den, W, W**2 * np.abs(adm), np.abs(surf.beta0), om[ia],
                                        om[ib])
        B = surf.rhs / den
        A = _elevation(B, B * adm, pairs, surf, g)
        return ia, ib, np.where(res < solver.RESONANCE_TOL, 0.0, A), zc, res
    if compiled is not None:
        cur = np.ascontiguousarray(np.stack(f.cur))
        Yh0, Vh0 = column.bed_state(K, z[0])
        rows = f.rows()
        Yp, dYp, Yh, dYh, zc, active = compiled.solve(
            z, ia, ib, float(sign), K, np.cos(Theta), np.sin(Theta), W, *rows, cur,
            _ACTIVE_TOL * prob.curv_scale, np.ascontiguousarray(Yh0), np.ascontiguousarray(Vh0),
            False)
        return _finish(prob, f, pairs, surf, adm, (Yp, dYp, Yh, dYh), zc, active)
    nl, m = z.size, K.size
    c, s1, s2 = np.empty((nl, m)), np.empty((nl, m)), np.empty((nl, m))
    active = np.zeros(m, dtype=bool)
    o = 0
    for r, j0, j1 in (rows if rows is not None else _rows_of(ia, ib, sign)):
        sl = slice(o, o + j1 - j0)
        cr, s1r, s2r, Om, act = _interior(f, (r, j0, j1), sign, K[sl], Theta[sl], W[sl],
                                          prob.curv_scale, prob.has_y)
        c[:, sl], s1[:, sl], s2[:, sl] = cr, s1r, s2r
        zc[sl] = dispersion.highest_sign_change(Om, act, z)
        active[sl] = act.any(axis=0)
        o = sl.stop
    Yh0, Vh0 = column.bed_state(K, z[0])
    with np.errstate(invalid="ignore", over="ignore"):
        Yp, dYp, Yh, dYh = solver.integrate(c, s1, s2, np.diff(z[::2]), K, Yh0, Vh0)
    del c, s1, s2
    return _finish(prob, f, pairs, surf, adm, (Yp, dYp, Yh, dYh), zc, active)


def _finish(prob: _Problem, f: _Fields, pairs: _Pairs, surf: _SurfaceTerms, adm, top, zc,
            active):
    """Kernel values from the top values ``top = (Yp, dYp, Yh, dYh)`` of the vertical
    solutions (see :func:`_solve_block`)."""
    om, g = prob.om, prob.g
    ia, ib, W = pairs.ia, pairs.ib, pairs.W
    beta0, rhs = surf.beta0, surf.rhs
    Yp, dYp, Yh, dYh = top
    # a linear wave whose intrinsic frequency vanishes where it has a transverse velocity
    # (a current across it that is sheared) is singular there, and so is its forcing
    zc = np.fmax(zc, np.fmax(f.z_critical[ia], f.z_critical[ib]))
    crit = np.isfinite(zc)
    # a pair with neither forcing nor curvature has the exact bed solution
    Yp = np.where(active, Yp, 0.0)
    dYp = np.where(active, dYp, 0.0)
    Yh = np.where(active, Yh, 1.0)
    dYh = np.where(active, dYh, adm)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        den = W**2 * dYh - beta0 * Yh
        res = solver.free_wave_residual(den, W, W**2 * np.abs(dYh), np.abs(beta0) * np.abs(Yh),
                                        om[ia], om[ib])
        B = (rhs - W**2 * dYp + beta0 * Yp) / den
        A = _elevation(Yp + B * Yh, dYp + B * dYh, pairs, surf, g)
    res = np.where(crit, np.inf, res)
    return ia, ib, np.where(crit | (res < solver.RESONANCE_TOL), 0.0, A), zc, res


def _coarse_steps(n_steps: int) -> int | None:
    """RK4 steps of the adaptive method's coarse grid (even, ≥ 16), or ``None``."""
    m = n_steps // _COARSE_FACTOR
    m -= m % 2
    return m if m >= 16 else None


def _along_bound(ux: NDArray, uy: NDArray, m: int = 2048) -> Callable[[NDArray], NDArray]:
    """A bound ``b(Θ) ≥ max_z (cos Θ u_x(z) + sin Θ u_y(z))`` over the levels.

    The largest projection is tabulated at ``m`` directions; between them it
    changes by at most ``|ΔΘ| max|U|`` (a support function is Lipschitz with the
    largest radius), which is added, with a margin for round-off.
    """
    ang = np.arange(m) * (2.0 * np.pi / m)
    table = np.max(ux[:, None] * np.cos(ang) + uy[:, None] * np.sin(ang), axis=0)
    radius = float(np.max(np.hypot(ux, uy)))
    slack = (np.pi / m + 1e-12) * radius + 1e-300

    def bound(theta: NDArray) -> NDArray:
        i = np.rint(np.mod(theta, 2.0 * np.pi) * (m / (2.0 * np.pi))).astype(np.intp) % m
        return table[i] + slack

    return bound


def _coarse_block(prob: _Problem, f: _Fields, z, coarse_grids, block: _Block, umax, order):
    """The first pass of the adaptive method over a block of pairs.

    Critical levels are found on the full grid ``z`` (as the direct solve finds
    them; a pair whose bound component is faster than the current along it at every
    level, ``W > K umax(Θ)`` with ``umax`` a bound of ``max_z K̂·U``, has none); the
    other pairs are solved on the coarse grid and its half, with the Richardson
    estimate.  An estimate is infinite where
    the coarse grid cannot be trusted to judge: it sees a critical level, a
    residual within twice the resonance tolerance, or a value that is not finite.
    A pair that fails the test above without a critical level (``Ω₂`` may change
    sign where neither the current curves nor the waves carry vorticity, or vanish,
    as for ``W = 0``) is not solved here but sent to the full grid (its residual is
    set to ``_MUST_REFINE``): both coarse grids may miss where ``Ω₂`` is small and
    agree with each other.
    """
    om, th, k, engine, curv_scale = prob.om, prob.th, prob.k, prob.engine, prob.curv_scale
    sign = block.sign
    ia, ib = block.pairs()
    K, Theta, W = _pair_geometry(om, th, k, ia, ib, sign)
    zc = np.full(K.shape, np.nan)
    maybe = np.flatnonzero(~(W > K * umax(Theta) * (1.0 + 1e-9)))
    if maybe.size:
        cK, sK = np.cos(Theta[maybe]), np.sin(Theta[maybe])
        cur = np.ascontiguousarray(np.stack(f.cur))
        zc[maybe] = engine.critical_scan(z, ia[maybe], ib[maybe], K[maybe], cK, sK, W[maybe],
                                         f.rows()[6], cur, _ACTIVE_TOL * curv_scale)
    zc = np.fmax(zc, np.fmax(f.z_critical[ia], f.z_critical[ib]))
    # Ω₂ may change sign (or vanish, as for W = 0) at levels where nothing is singular:
    # both coarse grids may miss where it is small, and agree with each other; such a
    # pair goes to the full grid without a coarse solve
    crossed = np.zeros(K.size, dtype=bool)
    crossed[maybe] = True
    val, err, res = np.zeros(K.size), np.zeros(K.size), np.full(K.size, np.inf)
    res[crossed & ~np.isfinite(zc)] = _MUST_REFINE
    live = np.flatnonzero(~np.isfinite(zc) & ~crossed)
    if live.size:
        vals = []
        geometry = (K[live], Theta[live], W[live])
        for zz, ff in coarse_grids:
            _, _, v, zc_c, r_c = _solve_pairs(prob, ff, zz, sign, ia[live], ib[live],
                                              geometry=geometry)
            if not vals:
                zc_first, r_first = zc_c, r_c
            vals.append(v)
        e = 2.0 * np.abs(vals[0] - vals[1]) / 15.0
        doubt = (np.isfinite(zc_first) | ~(r_first >= 2.0 * solver.RESONANCE_TOL)
                 | ~np.isfinite(vals[0]) | ~np.isfinite(e))
        val[live] = np.where(doubt, 0.0, vals[0])
        err[live] = np.where(doubt, np.inf, e)
        res[live] = r_first
    return sign, order[ia], order[ib], val, err, zc, res


def _refine(out: dict, order, tolerance: float, size: int, solve_full, n_workers: int,
            progress) -> dict:
    """The second pass of the adaptive method: the full grid where the coarse one is not
    good enough, and on a sample of the rest, entered into ``out`` in place.

    A kept coarse entry's error estimate becomes the contract, ``tolerance × max|A|``:
    it was kept because its Richardson estimate was below ``KEEP_FRACTION`` of that,
    and the estimate of a coarse grid may be short of its error by a small factor (the
    checks test the estimate's own threshold, so that they see such a factor).
    """
    crit = {sgn: np.isfinite(out[sgn][2]) for sgn in (1, -1)}
    must = {sgn: out[sgn][3] == _MUST_REFINE for sgn in (1, -1)}
    trusted = [np.abs(out[sgn][0][np.isfinite(out[sgn][1]) & ~crit[sgn]]) for sgn in (1, -1)]
    scale = max([float(t.max()) for t in trusted if t.size] + [0.0])
    del trusted
    threshold = refinement.KEEP_FRACTION * tolerance * scale
    refine, check, kept_at = {}, {}, {}
    for sgn in (1, -1):
        est = out[sgn][1].copy()
        solver.neighbourhood_estimate(est, order, zero_diagonal=sgn == -1)
        refine[sgn] = refinement.refine_mask(est, crit[sgn], threshold) | must[sgn]
        del est
        kept = ~crit[sgn] & ~refine[sgn]
        if sgn == -1:
            np.fill_diagonal(refine[sgn], False)
            np.fill_diagonal(kept, False)
        out[sgn][1][kept] = tolerance * scale
        check[sgn] = refinement.sample_mask(kept, order, strict=sgn == -1)
        kept_at[sgn] = out[sgn][0][check[sgn]]

    def run(masks):
        blocks = [b for sgn in (1, -1)
                  for b in _pair_blocks(sgn, *refinement.sorted_pairs(
                      masks[sgn], order, strict=sgn == -1), size)]
        if blocks:
            total = sum(int(m.sum()) for m in masks.values())
            solver.run_blocks(solve_full, blocks, min(n_workers, len(blocks)), out, total,
                              progress)

    run({sgn: refine[sgn] | check[sgn] for sgn in (1, -1)})
    more, failed = {}, {}
    for sgn in (1, -1):
        diff = np.abs(kept_at[sgn] - out[sgn][0][check[sgn]])
        failed[sgn] = np.zeros_like(check[sgn])
        failed[sgn][check[sgn]] = ~(diff <= threshold + out[sgn][1][check[sgn]])
        more[sgn] = (refinement.failed_checks(failed[sgn], order) & ~crit[sgn]
                     & ~refine[sgn] & ~check[sgn])
        if sgn == -1:
            np.fill_diagonal(more[sgn], False)
    if any(m.any() for m in more.values()):
        run(more)

    def pairs(masks):
        return int(np.triu(masks[1]).sum() + np.triu(masks[-1], 1).sum())

    full = {s_: refine[s_] | more[s_] | check[s_] for s_ in (1, -1)}
    return {"refined": pairs({s_: refine[s_] | more[s_] for s_ in (1, -1)}),
            "checked": pairs(check), "failed": pairs(failed), "full": full}


def directional_kernels(
    omega: ArrayLike,
    theta: ArrayLike,
    profile: Profile | VectorProfile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = solver.PAIR_STEPS,
    on_critical: str = "omit",
    return_info: bool = False,
    estimate_error: bool = True,
    progress: Callable[[int, int], None] | None = None,
    workers: int | None = None,
    compiled: bool | None = None,
    method: str = "direct",
    tolerance: float = 1e-6,
) -> tuple[NDArray, NDArray] | tuple[NDArray, NDArray, DirectionalKernelInfo]:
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
        (:func:`estuarywaves.physics.profiles.vector`) gives both components.
    g : float
        Gravitational acceleration.
    depth : float or None
        Still-water depth ``h`` (flat bed, ``w₂(−h) = 0``); ``None`` is deep water.
    n_steps : int
        RK4 steps of the vertical integration (even, ≥ 16).
    on_critical : {"omit", "raise"}
        Treatment of pairs with a critical layer or near the free-wave
        resonance, as in :func:`~estuarywaves.physics.second_order.kernels`.
    return_info : bool
        Also return a :class:`DirectionalKernelInfo`.
    estimate_error : bool
        Solve again on half the steps for the Richardson error estimate.
    progress : callable, optional
        ``progress(done, total)`` called after each block of pairs.
    workers : int, optional
        Threads solving pairs at once (default:
        :data:`estuarywaves.runtime.threads.solver_threads` if set, else the CPUs this
        process may use).  The kernels do not depend on it.
    compiled : bool, optional
        Solve the vertical problems with the compiled loops of
        :mod:`estuarywaves.physics.second_order.compiled_pairs` (numba; default when numba is
        installed) or with vectorised numpy (``False``).  The two agree to
        round-off.
    method : {"direct", "adaptive"}
        How the vertical problem of each pair is resolved.

        ``"direct"`` (default): every pair on the RK4 grid of ``n_steps`` steps
        (and, with ``estimate_error``, on its every other level for the Richardson
        estimate ``E = 2|A_h − A_{2h}|/15``).

        ``"adaptive"``: a coarse grid first, the full one where it is not good
        enough (module docstring, "The adaptive method").
    tolerance : float
        Relative accuracy of ``"adaptive"`` (see above), in (0, 1); default 1e-6.

    Returns
    -------
    A_plus, A_minus : ndarray, shape (N, N)
        Real symmetric kernels (1/m); ``A_minus`` has a zero diagonal.
        With all ``theta`` equal to 0 they equal
        :func:`~estuarywaves.physics.second_order.kernels` (for a vector profile, on
        its component along +x).
    info : DirectionalKernelInfo, optional

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega, profile = [1.0, 1.2], ew.exponential(2.5, 0.2)
    >>> a_plus, a_minus = ew.directional_kernels(omega, [0.0, 0.0], profile, g=1.0)
    >>> bool(np.allclose(a_plus, ew.kernels(omega, profile, g=1.0)[0]))  # all along +x
    True
    >>> a_plus, _ = ew.directional_kernels(omega, [0.0, np.pi / 2], ew.uniform(), g=1.0)
    >>> round(float(a_plus[0, 0]), 6), round(float(a_plus[0, 1]), 6)  # k/2; crossing waves
    (0.5, -0.030771)
    """
    _check_options(on_critical, method, tolerance, n_steps)
    om, th = check_directions(omega, theta)
    ux_p, uy_p = _components(profile)
    column = water_column(ux_p, depth)
    if uy_p is not None:
        water_column(uy_p, depth)
    h = column.depth
    order = np.lexsort((th, om))
    om_s, th_s = om[order], th[order]
    k_s = dispersion.wavenumber_towards(om_s, th_s, profile, g, h)
    k = np.empty(om.size)
    k[order] = k_s
    n = om.size
    z, levels, curved, coarse_steps, adaptive = _vertical_grids(
        profile, h, k_s, k, column, n_steps, method, estimate_error)
    grids = [(zz, _fields(om_s, th_s, k_s, profile, h, zz)) for zz in levels]
    f0 = grids[0][1]
    curv_scale = max(float(np.max(np.abs(f0.cur[2]))), float(np.max(np.abs(f0.cur[5]))))
    curv_scale = curv_scale if curv_scale > 0 else np.inf
    has_y = uy_p is not None
    out = {sgn: [np.zeros((n, n)), np.zeros((n, n)), np.full((n, n), np.nan),
                 np.full((n, n), np.inf)] for sgn in (1, -1)}
    engine = solver.compiled_engine() if compiled is not False else None
    if compiled is True and engine is None:
        raise ImportError("directional_kernels: compiled=True needs numba")
    run = _Run(profile, h, coarse_steps, curved and adaptive and engine is not None,
               _COMPILED_BLOCK if engine is not None else _BLOCK, thread_count(workers),
               progress, tolerance)
    prob = _Problem(om_s, th_s, k_s, column, g, curv_scale, has_y, engine)
    counts = _solve_all(prob, grids, out, order, run)
    a_plus, e_plus, zc_plus, r_plus = out[1]
    a_minus, e_minus, zc_minus, r_minus = out[-1]
    info = _info(out, counts, om, k, th, h, n_steps if curved else 0)
    if curved and not (estimate_error or counts):
        e_plus[:] = np.nan
        e_minus[:] = np.nan
    elif curved:
        solver.neighbourhood_estimate(e_plus, order)
        solver.neighbourhood_estimate(e_minus, order, zero_diagonal=True)
    e_plus[info.omitted_plus] = 0.0
    e_minus[info.omitted_minus] = 0.0
    _report(info, om, th, on_critical)
    if return_info:
        return a_plus, a_minus, info
    return a_plus, a_minus


def _check_options(on_critical: str, method: str, tolerance: float, n_steps: int) -> None:
    """Raise :class:`ValueError` on an option :func:`directional_kernels` does not take."""
    if on_critical not in ("omit", "raise"):
        raise ValueError(f"on_critical must be 'omit' or 'raise', got {on_critical!r}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if not (np.isfinite(tolerance) and 0 < tolerance < 1):
        raise ValueError(f"tolerance must be in (0, 1), got {tolerance!r}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")


def _vertical_grids(profile, h, k_s, k, column, n_steps: int, method: str,
                    estimate_error: bool):
    """The vertical levels of the solve and whether the adaptive method may run.

    Returns ``(z, levels, curved, coarse_steps, adaptive)``: ``z`` the full grid
    (m, upward, its two end levels only on a current without curvature or forcing,
    ``curved`` false), ``levels`` the grids solved on (``z`` and, for the Richardson
    estimate or the adaptive method, its every other level), ``coarse_steps`` the
    steps of the adaptive method's coarse grid (``None`` if too few), ``adaptive``
    whether ``method`` asks for it and it can run.
    """
    z = _levels(profile, h, k_s, n_steps)
    if z is None:
        z = np.array([float(column.start_level(-dispersion.DEPTH_FACTOR / k.min())), 0.0])
        return z, [z], False, None, False
    coarse_steps = _coarse_steps(n_steps)
    adaptive = method == "adaptive" and coarse_steps is not None
    levels = [z, z[::2]] if estimate_error or adaptive else [z]
    return z, levels, True, coarse_steps, adaptive


@dataclass(frozen=True)
class _Run:
    """How :func:`_solve_all` runs the blocks of pairs.

    Attributes
    ----------
    profile : Profile or vector profile
        The current (surface frame).
    h : float or None
        Still-water depth, m (``None`` deep water).
    coarse_steps : int or None
        RK4 steps of the adaptive method's coarse grid.
    adaptive : bool
        Whether the adaptive method runs.
    size : int
        Pairs per block.
    n_workers : int
        Threads solving blocks at once.
    progress : callable or None
        ``progress(done, total)``.
    tolerance : float
        Relative accuracy of the adaptive method.
    """

    profile: object
    h: float | None
    coarse_steps: int | None
    adaptive: bool
    size: int
    n_workers: int
    progress: Callable[[int, int], None] | None
    tolerance: float


def _solver_of(prob: _Problem, grids_, order):
    """The solve of one block on each of the grids ``grids_``, with its Richardson estimate."""
    def solve(block: _Block):
        vals = []
        for zz, fields in grids_:
            ia, ib, val, zc_g, res_g = _solve_block(prob, fields, zz, block)
            vals.append(val)
            if len(vals) == 1:
                zc, res = zc_g, res_g
        err = 2.0 * np.abs(vals[0] - vals[1]) / 15.0 if len(vals) > 1 else None
        return block.sign, order[ia], order[ib], vals[0], err, zc, res
    return solve


def _solve_all(prob: _Problem, grids, out: dict, order, run: _Run) -> dict:
    """Solve every pair, directly or by the adaptive method, into ``out`` in place.

    Returns the counts of the adaptive method (:func:`_refine`, and ``coarse_steps``),
    empty when the direct method ran.
    """
    n = prob.om.size
    z, f0 = grids[0]
    engine = prob.engine
    solved_levels = (_levels(run.profile, run.h, prob.k, run.coarse_steps,
                             _COARSE_PROFILE_TOL).size
                     if run.adaptive else z.size)
    blocks = _blocks(n, run.size,
                     _strip_width(solved_levels, n) if engine is not None else None)
    n_workers, progress = run.n_workers, run.progress
    counts = {}
    if run.adaptive:
        coarse = _levels(run.profile, run.h, prob.k, run.coarse_steps, _COARSE_PROFILE_TOL)
        coarse_grids = [(zz, _fields(prob.om, prob.th, prob.k, run.profile, run.h, zz))
                        for zz in (coarse, coarse[::2])]
        umax = _along_bound(f0.cur[0], f0.cur[3])

        def first(block: _Block):
            return _coarse_block(prob, f0, z, coarse_grids, block, umax, order)

        solver.run_blocks(first, blocks, min(n_workers, len(blocks)), out, n * n, progress)
        counts = _refine(out, order, run.tolerance, run.size, _solver_of(prob, grids, order),
                         n_workers, progress)
        counts["coarse_steps"] = run.coarse_steps
    else:
        solver.run_blocks(_solver_of(prob, grids, order), blocks, min(n_workers, len(blocks)),
                          out, n * n, progress)
    return counts


def _info(out: dict, counts: dict, om, k, th, h, n_steps: int) -> DirectionalKernelInfo:
    """The :class:`DirectionalKernelInfo` of the solved kernels ``out``."""
    _, e_plus, zc_plus, r_plus = out[1]
    _, e_minus, zc_minus, r_minus = out[-1]
    crit_p = np.isfinite(zc_plus)
    crit_m = np.isfinite(zc_minus)
    return DirectionalKernelInfo(om, k, e_plus, e_minus, crit_p, crit_m, zc_plus, zc_minus,
                                 n_steps, h, r_plus, r_minus, th,
                                 "adaptive" if counts else "direct",
                                 counts.get("coarse_steps", 0), counts.get("refined", 0),
                                 counts.get("checked", 0), counts.get("failed", 0),
                                 *(counts["full"][sgn] for sgn in (1, -1)) if counts else ())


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
            f"wave (relative residual < {solver.RESONANCE_TOL:g}), e.g. "
            f"{examples(info.resonant_plus, info.resonant_minus)}"
        )
    for msg in msgs:
        if on_critical == "raise":
            raise CriticalLayerError(msg)
        warnings.warn(msg + "; their kernel entries are set to 0", CriticalLayerWarning,
                      stacklevel=3)
