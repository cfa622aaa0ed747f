r"""The effect of the kernel entries omitted at critical layers, on skewness and crest exceedance.

:func:`estuarywaves.physics.second_order.kernels` sets to 0 the entries of pairs
whose sum or difference component has a critical level (``W/K = U(z_c)`` with
``U''(z_c) ≠ 0``).  This module estimates what those entries would have
contributed.

Leading-order skewness from the kernels
---------------------------------------
With ``ζ₁ = Σ a_i cos ψ_i``, ``ζ₂ = Σ_ij a_i a_j (A⁺_ij cos(ψ_i+ψ_j) +
A⁻_ij cos(ψ_i−ψ_j))`` and independent uniform phases,
``E[ζ₁² cos(ψ_i ± ψ_j)] = a_i a_j / 2`` (``i ≠ j``) and
``E[ζ₁² cos 2ψ_i] = a_i²/4``, so

.. math::

    λ_3 = \frac{3 E[ζ_1^2 ζ_2]}{σ^3},\qquad
    E[ζ_1^2 ζ_2] = \tfrac14 Σ_i \overline{a_i^4} A^+_{ii}
                 + \tfrac12 Σ_{i≠j} \overline{a_i^2}\,\overline{a_j^2} (A^+_{ij} + A^-_{ij}),

with ``σ² = Σ a̅_i²/2``.  For Rayleigh amplitudes ``E[a⁴] = 2 E[a²]²`` (the
diagonal counts twice); for fixed amplitudes ``a⁴``.  Narrow band without
current (``A⁺ + A⁻ → k/2``) this is ``3kσ = 6σA⁺(ω, ω)``, the narrow-band
skewness.  λ₃ is linear in the kernels: the effect of the omitted entries
is ``Δλ₃ = 3/σ³ Σ_omitted w_ij Â_ij`` for estimated entries ``Â``.

Estimating an omitted entry: neighbouring pairs
-----------------------------------------------
Each kernel is written as its shear-free deep-water value on the sheared
wavenumbers times a ratio, ``A⁺_ij = r⁺_ij (k_i + k_j)/4`` and
``A⁻_ij = −r⁻_ij |k_i − k_j|/4``; the ratio varies slowly over the
``(i, j)`` plane where the kernel is regular (it is 1 without current).  For
an omitted entry, along its row and its column and on both sides, the nearest
regular entry gives its ratio and, with the next regular entry on the same
side, the linear extrapolation of the ratio to the omitted entry (up to eight
candidates ``r_1 … r_m``; the diagonal of A⁻ carries no information and is
skipped).  The estimate uses their mean; the lower
and upper bounds take, for every omitted entry at once, the smallest and the
largest of the neighbours' values (all entries moved together, the most
pessimistic correlation; the weights of λ₃ are positive, so these bound it).
This says how large the omitted contribution would be if the bound component
continued smoothly through the critical level; the inviscid solution itself
is singular there, so it is an order of magnitude with a bracket, not a
solution.

Crest exceedance
----------------
The effect on ``P(ζ_c > h)`` is read from the shear-modified Tayfun
distribution (:func:`estuarywaves.theory.narrow_band.crest_exceedance`) with the
skewness-matched coefficient ``Aσ = λ₃/6``:
``ΔP = P(h; (λ₃ + Δλ₃)/6) − P(h; λ₃/6)``, with λ₃ from the kernels with zeros.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.theory import narrow_band

__all__ = [
    "OmissionEffect",
    "kernel_skewness",
    "neighbour_estimates",
    "omission_effect",
]


@dataclass(frozen=True)
class OmissionEffect:
    """Estimated effect of the omitted (critical-layer) kernel entries.

    Attributes
    ----------
    n_pairs : int
        Omitted unordered pairs (sum or difference).
    skewness : float
        ``λ₃`` of the kernels as computed (omitted entries 0).
    skewness_effect, skewness_effect_lo, skewness_effect_hi : float
        ``Δλ₃``: estimate and bracket (dimensionless).
    level : float
        Crest level ``h / Hs`` of the exceedance effect.
    exceedance : float
        ``P(ζ_c > h)`` of the skewness-matched Tayfun distribution (omitted entries 0).
    exceedance_effect, exceedance_effect_lo, exceedance_effect_hi : float
        ``ΔP`` at ``h``: estimate and bracket.
    unresolved : int
        Omitted entries without any regular neighbour (counted with ratio 1).
    """

    n_pairs: int
    skewness: float
    skewness_effect: float
    skewness_effect_lo: float
    skewness_effect_hi: float
    level: float
    exceedance: float
    exceedance_effect: float
    exceedance_effect_lo: float
    exceedance_effect_hi: float
    unresolved: int = 0

    @property
    def skewness_bound(self) -> float:
        """``max |Δλ₃|`` over the estimate and its bracket."""
        return float(max(abs(self.skewness_effect), abs(self.skewness_effect_lo),
                         abs(self.skewness_effect_hi)))

    @property
    def exceedance_bound(self) -> float:
        """``max |ΔP|`` over the estimate and its bracket."""
        return float(max(abs(self.exceedance_effect), abs(self.exceedance_effect_lo),
                         abs(self.exceedance_effect_hi)))


def kernel_skewness(
    a_plus: ArrayLike, a_minus: ArrayLike, amplitude: ArrayLike, *, random_amplitudes: bool = True
) -> float:
    """Leading-order skewness ``λ₃ = 3 E[ζ₁² ζ₂]/σ³`` of the kernels (module docstring).

    :func:`estuarywaves.theory.narrow_band.leading_order_skewness` with the component
    variances ``a_i²/2``.

    Parameters
    ----------
    a_plus, a_minus : array_like, shape (N, N)
        Kernels, 1/m (diagonal of ``a_minus`` ignored).
    amplitude : array_like, shape (N,)
        RMS component amplitudes ``sqrt(2 E_i)``, m (or the fixed amplitudes).
    random_amplitudes : bool
        Rayleigh amplitudes (``E[a⁴] = 2 E[a²]²``) or fixed ones.

    Returns
    -------
    float
        Dimensionless skewness.
    """
    a2 = np.asarray(amplitude, dtype=float) ** 2
    if a2.ndim != 1:
        raise ValueError(f"amplitude must be 1-D, got shape {a2.shape}")
    if not a2.sum() > 0:
        raise ValueError("amplitude: all zero")
    return narrow_band.leading_order_skewness(0.5 * a2, a_plus, a_minus,
                                              random_amplitudes=random_amplitudes)


def _nearest_regular(ratio: NDArray, regular: NDArray, targets: NDArray) -> list[NDArray]:
    """Candidate ratios per target: along its row and its column, on both sides, the nearest
    regular entry's ratio and its linear extrapolation from the two nearest on that side."""
    n = ratio.shape[0]
    rows = [np.flatnonzero(regular[i]) for i in range(n)]
    cols = [np.flatnonzero(regular[:, j]) for j in range(n)]
    out = []
    for i, j in targets:
        vals = []
        for line, pos, get in ((rows[i], j, lambda c, i=i: ratio[i, c]),
                               (cols[j], i, lambda r, j=j: ratio[r, j])):
            if not line.size:
                continue
            p = int(np.searchsorted(line, pos))
            for near, far in ((p, p + 1), (p - 1, p - 2)):
                if 0 <= near < line.size:
                    r0 = get(line[near])
                    vals.append(r0)
                    if 0 <= far < line.size:
                        # linear extrapolation from the two nearest on this side
                        r1 = get(line[far])
                        vals.append(r0 + (r0 - r1) * (pos - line[near]) / (line[near] - line[far]))
        out.append(np.asarray(vals, dtype=float))
    return out


def neighbour_estimates(
    kernel: ArrayLike, omitted: ArrayLike, reference: ArrayLike, *, skip_diagonal: bool = False
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], int]:
    """Estimates of omitted entries of a symmetric kernel from its regular neighbours.

    Parameters
    ----------
    kernel : array_like, shape (N, N)
        The kernel with the omitted entries (any value there).
    omitted : array_like of bool, shape (N, N)
        Symmetric mask of the omitted entries.
    reference : array_like, shape (N, N)
        The shear-free kernel on the same wavenumbers; the ratio
        ``kernel/reference`` is what is carried over from the neighbours.
    skip_diagonal : bool
        Do not use diagonal entries as neighbours (for ``A⁻``).

    Returns
    -------
    estimate, low, high : ndarray, shape (N, N)
        Entries ``reference · r`` with the mean neighbour ratio, and the
        smallest and largest of ``reference · r_m`` over the neighbours (0 where
        nothing is omitted).
    unresolved : int
        Omitted entries (upper triangle) with no regular neighbour; they use ratio 1.
    """
    a = np.asarray(kernel, dtype=float)
    om = np.asarray(omitted, dtype=bool)
    ref = np.asarray(reference, dtype=float)
    n = a.shape[0]
    regular = ~om & (ref != 0.0)
    if skip_diagonal:
        regular &= ~np.eye(n, dtype=bool)
    ratio = np.divide(a, ref, out=np.zeros_like(a), where=ref != 0.0)
    est, lo, hi = np.zeros_like(a), np.zeros_like(a), np.zeros_like(a)
    targets = np.argwhere(np.triu(om))
    unresolved = 0
    for (i, j), vals in zip(targets, _nearest_regular(ratio, regular, targets), strict=True):
        if vals.size == 0:
            unresolved += 1
            vals = np.array([1.0])
        v = ref[i, j] * vals
        trio = (float(v.mean()), float(v.min()), float(v.max()))
        for arr, v in zip((est, lo, hi), trio, strict=True):
            arr[i, j] = arr[j, i] = v
    return est, lo, hi, unresolved


def omission_effect(
    a_plus: ArrayLike,
    a_minus: ArrayLike,
    info: object,
    amplitude: ArrayLike,
    *,
    level: float = 1.25,
    random_amplitudes: bool = True,
) -> OmissionEffect:
    """Effect of the critical-layer entries on skewness and crest exceedance (module docstring).

    Parameters
    ----------
    a_plus, a_minus : array_like, shape (N, N)
        Kernels as returned by :func:`estuarywaves.physics.second_order.kernels`
        (omitted entries 0).
    info : KernelInfo
        From ``kernels(..., return_info=True)``: ``k``, ``critical_plus``, ``critical_minus``.
    amplitude : array_like, shape (N,)
        RMS component amplitudes ``sqrt(2 E_i)``, m.
    level : float
        Crest level ``h/Hs`` of the exceedance effect (default 1.25: the rogue-wave criterion).
    random_amplitudes : bool
        Rayleigh amplitudes (the ensembles) or fixed.

    Returns
    -------
    OmissionEffect
    """
    ap = np.asarray(a_plus, dtype=float)
    am = np.asarray(a_minus, dtype=float)
    k = np.asarray(info.k, dtype=float)  # type: ignore[attr-defined]
    crit_p = np.asarray(info.critical_plus, dtype=bool)  # type: ignore[attr-defined]
    crit_m = np.asarray(info.critical_minus, dtype=bool).copy()  # type: ignore[attr-defined]
    np.fill_diagonal(crit_m, False)
    amp = np.asarray(amplitude, dtype=float)
    lam = kernel_skewness(ap, am, amp, random_amplitudes=random_amplitudes)
    ref_p = 0.25 * (k[:, None] + k[None, :])
    ref_m = -0.25 * np.abs(k[:, None] - k[None, :])
    n_pairs = int((np.triu(crit_p) | np.triu(crit_m, 1)).sum())

    def exceed(lam3: float) -> float:
        return float(narrow_band.crest_exceedance(np.array(level), lam3 / 6.0))

    p0 = exceed(lam)
    if n_pairs == 0:
        return OmissionEffect(0, lam, 0.0, 0.0, 0.0, level, p0, 0.0, 0.0, 0.0, 0)
    ep = neighbour_estimates(ap, crit_p, ref_p)
    em = neighbour_estimates(am, crit_m, ref_m, skip_diagonal=True)
    zero_p = np.where(crit_p, 0.0, ap)
    zero_m = np.where(crit_m, 0.0, am)
    base = kernel_skewness(zero_p, zero_m, amp, random_amplitudes=random_amplitudes)
    effects = []
    for idx in range(3):
        fp = zero_p + ep[idx]
        fm = zero_m + em[idx]
        effects.append(kernel_skewness(fp, fm, amp, random_amplitudes=random_amplitudes) - base)
    d_est, d_a, d_b = effects
    d_lo, d_hi = min(d_a, d_b, d_est), max(d_a, d_b, d_est)
    return OmissionEffect(
        n_pairs=n_pairs,
        skewness=lam,
        skewness_effect=d_est,
        skewness_effect_lo=d_lo,
        skewness_effect_hi=d_hi,
        level=float(level),
        exceedance=p0,
        exceedance_effect=exceed(lam + d_est) - p0,
        exceedance_effect_lo=min(exceed(lam + d_lo) - p0, exceed(lam + d_hi) - p0),
        exceedance_effect_hi=max(exceed(lam + d_lo) - p0, exceed(lam + d_hi) - p0),
        unresolved=ep[3] + em[3],
    )
