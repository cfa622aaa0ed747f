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
:mod:`estuarywaves.physics.water_column`).  The linear modes are
computed on the grid and its midpoints; for each pair the particular solution
(started at rest at ``z_b``) and the decaying homogeneous solution are
integrated upward by RK4, pair by pair in a compiled loop
(:func:`estuarywaves.physics.second_order.compiled_pairs.solve`) or vectorised over pairs in numpy
(``compiled=False``, the reference); the surface condition fixes the
homogeneous amplitude.  Convergence is ``O(n⁻⁴)``; the solution on
``n/2`` steps gives the Richardson error estimate ``2|A_n − A_{n/2}|/15``,
taken at each entry as the largest over the entry and its neighbours in
``(ω_i, ω_j)`` (the difference of the two solutions crosses zero along curves
of that plane, where the estimate of one entry alone would vanish).  On a
sampled profile the grid follows the profile's curvature under the waves,
not its samples (:func:`estuarywaves.physics.dispersion.profile_nodes`), so
the cost does not grow with the number of ADCP bins.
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
without bound.  The residual of every pair is ``D`` relative to its two terms,
``|D| / (W²|Yh'(0)| + |gK² − WKU'(0)||Yh(0)|)`` (the bound component's
frequency mismatch relative to ``W``), times ``|W|/min(ω_a, ω_b, |W|)``: the
mismatch in units of the triad's smallest frequency
(:func:`estuarywaves.physics.second_order.solver.free_wave_residual`).  The
factor keeps regular long-short pairs away from the threshold: in deep water
without current the residual is at least 2/3 (sum) and 1/2 (difference) at
every frequency ratio, so their kernels are the closed forms
``(k_i + k_j)/4`` and ``−|k_i − k_j|/4``.  Pairs where it is below
``RESONANCE_TOL = 0.05`` are treated like critical layers.  For a
near-diagonal difference pair (``|W| ≤ min(ω_a, ω_b)``) without current the
residual is ``(1 − r²)/(1 + r²)`` with ``r = W/sqrt(gK tanh Kh)`` the phase
speed over the free-wave speed, so the flag is ``r > 0.951``, a response
amplified more than ``1/(1 − r²) = 10.5`` times
(:func:`estuarywaves.theory.validity.long_wave_resonance`); these pairs are
omitted with a warning (``on_critical="omit"``) or an error (``"raise"``), and
listed in :class:`KernelInfo`.

Critical layers
---------------
A component whose phase speed ``W/K`` equals ``U(z)`` somewhere in the column
where ``U'' ≠ 0`` makes the interior equation singular.  Such pairs are
detected on the grid (a sign change of ``Ω₂`` at a level where
``|U''| > 1e-8 max|U''|``).  With ``on_critical="omit"`` (default) their
kernel entries are set to 0 (the bound component is left out of ζ₂), a
:class:`~estuarywaves.physics.dispersion.CriticalLayerWarning` is issued, and the
affected pairs are returned in :class:`KernelInfo`;
:func:`critical_energy_fraction` tells how much of the spectrum's pair energy
they carry.  ``on_critical="raise"`` raises instead.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import dispersion
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from estuarywaves.physics.profiles import Profile
from estuarywaves.physics.second_order.solver import (
    BLOCK,
    COMPILED_BLOCK,
    PAIR_STEPS,
    RESONANCE_TOL,
    CompiledGrid,
    check_component_frequencies,
    compiled_engine,
    component_wavenumbers,
    is_curved,
    neighbourhood_estimate,
    pair_grid,
    run_blocks,
    solve_pairs,
    solve_pairs_compiled,
)
from estuarywaves.physics.water_column import water_column
from estuarywaves.runtime.threads import thread_count

__all__ = [
    "KernelInfo",
    "kernels",
    "critical_energy_fraction",
]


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


def kernels(
    omega: ArrayLike,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    *,
    n_steps: int = PAIR_STEPS,
    on_critical: str = "omit",
    return_info: bool = False,
    estimate_error: bool = True,
    progress: Callable[[int, int], None] | None = None,
    workers: int | None = None,
    compiled: bool | None = None,
    wavenumbers: ArrayLike | None = None,
) -> tuple[NDArray, NDArray] | tuple[NDArray, NDArray, KernelInfo]:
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
        (default: :data:`estuarywaves.runtime.threads.solver_threads` if set, else the CPUs
        this process may use; the numpy solve uses one).
        The kernels and ``info`` do not depend on it.
    compiled : bool, optional
        On a curved profile, solve the vertical problems pair by pair with
        the compiled loop :func:`.compiled_pairs.solve` (numba), for
        the fine and the coarse grid: ``None`` (default) when numba can be
        imported, ``True`` to require it (``ImportError`` otherwise),
        ``False`` for the vectorised numpy solve, the reference.  Both form
        the same coefficients in the same order and run the same RK4 steps;
        they agree to round-off.  Profiles
        without curvature have the closed form either way.
    wavenumbers : array_like, shape (N,), optional
        ``k`` of ``omega`` (1/m) where already known, e.g. from the interpolant of a
        spectrum's mapping (:class:`~estuarywaves.physics.dispersion.InterpolatedDispersion`,
        to about 1e-12 of the dispersion solve); else solved
        (:func:`~estuarywaves.physics.dispersion.wavenumber`).

    Returns
    -------
    A_plus, A_minus : ndarray, shape (N, N)
        Real symmetric kernels (1/m) in the convention of the module
        docstring; ``A_minus`` has a zero diagonal.
    info : KernelInfo, optional

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> a_plus, a_minus = ew.kernels([1.0, 1.2], ew.uniform(), g=1.0)
    >>> np.round(a_plus, 6)  # (k_i + k_j)/4 with k = ω²/g
    array([[0.5 , 0.61],
           [0.61, 0.72]])
    >>> np.round(a_minus, 6)  # −|k_i − k_j|/4, and 0 on the diagonal
    array([[ 0.  , -0.11],
           [-0.11,  0.  ]])
    """
    if on_critical not in ("omit", "raise"):
        raise ValueError(f"on_critical must be 'omit' or 'raise', got {on_critical!r}")
    if n_steps < 16 or n_steps % 2:
        raise ValueError(f"n_steps must be an even integer >= 16, got {n_steps}")
    dispersion.check_profile(profile)
    om = check_component_frequencies(omega)
    column = water_column(profile, depth)
    h = column.depth
    k = component_wavenumbers(om, profile, g, h, wavenumbers, "kernels")
    curved = is_curved(profile)
    grids = _grids(om, k, profile, column, n_steps, curved, estimate_error)
    engine = compiled_engine() if curved and compiled is not False else None
    if compiled is True and compiled_engine() is None:
        raise ImportError("kernels: compiled=True needs numba")
    n_workers = thread_count(workers)
    if engine is not None:
        grids = [(zz, modes, CompiledGrid.of(modes, zz)) for zz, modes in grids]
    else:
        grids = [(zz, modes, None) for zz, modes in grids]
    problem = _Problem(om, k, column, g, curved, engine)
    out = _solve_all(problem, grids, n_workers, progress)
    a_plus, e_plus, zc_plus, r_plus = out[1]
    a_minus, e_minus, zc_minus, r_minus = out[-1]
    crit_p = np.isfinite(zc_plus)
    crit_m = np.isfinite(zc_minus)
    info = KernelInfo(om, k, e_plus, e_minus, crit_p, crit_m, zc_plus, zc_minus,
                      n_steps if curved else 0, h, r_plus, r_minus)
    if curved and not estimate_error:
        e_plus[:] = np.nan
        e_minus[:] = np.nan
    elif curved:
        neighbourhood_estimate(e_plus)
        neighbourhood_estimate(e_minus, zero_diagonal=True)
    # a pair omitted on the fine grid has no meaningful error estimate
    e_plus[info.omitted_plus] = 0.0
    e_minus[info.omitted_minus] = 0.0
    _report(info, om, on_critical)
    if return_info:
        return a_plus, a_minus, info
    return a_plus, a_minus


def _grids(om: NDArray, k: NDArray, profile: Profile, column, n_steps: int, curved: bool,
           estimate_error: bool) -> list:
    """The vertical grids of the solve, each ``(z, linear modes on z)``.

    On a curved profile the fine grid of ``n_steps`` RK4 steps and, with
    ``estimate_error``, its every other level (half the steps, its own linear modes)
    for the Richardson estimate; otherwise the two end levels of the closed form.
    """
    h = column.depth
    if curved:
        # fine solve on all levels; coarse solve (half the steps, its own linear
        # modes) on every other level, for the Richardson error estimate
        z = pair_grid(column, k, n_steps)
        grids = [(z, dispersion.linear_modes(om, k, profile, z, h))]
        if estimate_error:
            grids.append((z[::2], dispersion.linear_modes(om, k, profile, z[::2], h)))
    else:
        z = np.array([float(column.start_level(-dispersion.DEPTH_FACTOR / k.min())), 0.0])
        grids = [(z, dispersion.linear_modes(om, k, profile, z, h))]
    return grids


@dataclass(frozen=True)
class _Problem:
    """What every pair of one call of :func:`kernels` shares: the frequencies ``om``
    (rad/s) and wavenumbers ``k`` (1/m), the water column, ``g``, whether the profile
    curves, and the compiled pair solver (``None`` for the numpy solve)."""

    om: NDArray
    k: NDArray
    column: object
    g: float
    curved: bool
    engine: object = None


def _solve_all(problem: _Problem, grids: list, n_workers: int,
               progress: Callable[[int, int], None] | None) -> dict:
    """Solve every sum pair ``i ≤ j`` and difference pair ``i < j`` in blocks.

    Returns ``{1: (A⁺, E⁺, z_c⁺, r⁺), −1: (A⁻, E⁻, z_c⁻, r⁻)}``, each (N, N): kernel
    values (1/m), their Richardson estimates (on the first grid against the second),
    critical levels (m, NaN if none) and free-wave residuals (``inf`` if not solved).
    """
    om, k, column, g = problem.om, problem.k, problem.column, problem.g
    curved, engine = problem.curved, problem.engine
    n = om.size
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
    size = BLOCK if engine is None else COMPILED_BLOCK
    blocks = [(sign, slice(s, s + size)) for sign in (1, -1)
              for s in range(0, pairs[sign][0].size, size)]
    total_pairs = iu.size + int(np.count_nonzero(off))

    def solve(block):
        sign, sl = block
        ia, ib = pairs[sign][0][sl], pairs[sign][1][sl]
        vals = []
        for zz, modes, fields in grids:
            if fields is None:
                val, zc_g, res_g = solve_pairs(om, k, modes, column, g, zz, ia=ia, ib=ib,
                                                sign=sign, curved=curved)
            else:
                val, zc_g, res_g = solve_pairs_compiled(engine, om, k, modes, fields, column,
                                                         g, ia=ia, ib=ib, sign=sign,
                                                         critical_residual=not vals)
            vals.append(val)
            if len(vals) == 1:
                zc, res = zc_g, res_g
        err = 2.0 * np.abs(vals[0] - vals[1]) / 15.0 if len(vals) > 1 else None
        return sign, ia, ib, vals[0], err, zc, res

    n_workers = min(n_workers, len(blocks)) if engine is not None else 1
    run_blocks(solve, blocks, n_workers, out, total_pairs, progress)
    return out


def _report(info: KernelInfo, om: NDArray, on_critical: str) -> None:
    """Warn about (or, with ``on_critical="raise"``, refuse) the omitted pairs, naming a few."""
    crit_p, crit_m = info.critical_plus, info.critical_minus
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
                      stacklevel=3)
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
                      stacklevel=3)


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


