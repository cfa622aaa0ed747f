"""Where a sea state or a second-order result stands with respect to the theory's validity.

Second-order random-sea theory needs moderate steepness (the paper works at
``ε = k_p Hs/2 = 0.14``); pairs with a critical layer are omitted from the
kernels (their entries set to 0); a profile on which no wave mode exists gives
no result.  :func:`validity_flags` states these for one
:class:`~estuarywaves.campaign.shear_effect.ProfileResult`, so that ``simulate``,
``kernels``, ``analyze`` and the Python API report them the same way, in the
output and not only as a warning.

The numbers behind the judgement of one sea state (:func:`second_order_validity`):

* the Stokes ratio ``r = A⁺(ω, ω) Hs/2`` of the second to the first harmonic:
  weakly nonlinear for ``r ≤ 0.1`` (a choice), a secondary crest in the
  trough for ``r ≥ 1/4`` (derived);
* the Ursell number ``Ur = Hs/(k² d³)`` (Forristall 2000), whose
  ``Hs L²/d³ = 4π² Ur < 8π²/3 ≈ 26.3`` is the shallow-water form of ``r < 1/4``;
* the closeness of a difference component ``(K, W)`` to a free long wave,
  ``W/sqrt(g K tanh Kd)``, flagged at ``sqrt((1 − tol)/(1 + tol)) ≈ 0.951``
  (:func:`long_wave_resonance`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics import still_water
from estuarywaves.physics.second_order.solver import RESONANCE_TOL

__all__ = [
    "STEEPNESS_LIMIT",
    "PAPER_STEEPNESS",
    "steepness_flag",
    "validity_flags",
    "ursell_number",
    "stokes_ratio",
    "SecondOrderValidity",
    "second_order_validity",
    "LongWaveResonance",
    "long_wave_resonance",
]

#: Bulk steepness ``k_p Hs/2`` above which a result is flagged as outside second-order theory.
STEEPNESS_LIMIT = 0.3
#: The steepness of the paper's cases.
PAPER_STEEPNESS = 0.14


def steepness_flag(steepness: float) -> str:
    """A flag for a bulk steepness ``ε = k_p Hs/2`` outside second-order theory, or ``""``."""
    if not math.isfinite(steepness) or steepness <= STEEPNESS_LIMIT:
        return ""
    if steepness > 0.44:  # Stokes limit of a regular wave (k H/2 ≈ 0.44)
        return (f"steepness {steepness:.3g} exceeds the breaking limit of a regular wave "
                "(0.44): the second-order statistics are meaningless")
    return (f"steepness {steepness:.3g} > {STEEPNESS_LIMIT:g}: outside second-order theory "
            f"(the paper uses {PAPER_STEEPNESS:g})")


def validity_flags(result: object) -> str:
    """Semicolon-separated validity flags of a profile result (``""`` when none apply).

    Parameters
    ----------
    result : ProfileResult
        Uses ``steepness``, ``critical_pairs``, ``critical_energy`` and ``error``.
    """
    flags = []
    error = str(getattr(result, "error", "") or "")
    if error:
        flags.append(f"invalid: {error}")
    s = steepness_flag(float(getattr(result, "steepness", math.nan)))
    if s:
        flags.append(s)
    n = int(getattr(result, "critical_pairs", 0) or 0)
    if n:
        share = float(getattr(result, "critical_energy", 0.0) or 0.0)
        flags.append(f"{n} critical-layer pair(s) omitted from the kernels "
                     f"({100 * share:.2g}% of the pair energy)")
    return "; ".join(flags)


# ---------------------------------------------------------------- second-order validity

STOKES_RATIO_WEAK = 0.1
"""Stokes ratio up to which the sea state is treated as weakly nonlinear (a choice)."""
STOKES_RATIO_SECONDARY_CREST = 0.25
"""Stokes ratio at which a regular second-order wave develops a secondary trough crest."""
URSELL_HL2_LIMIT = 8.0 * np.pi**2 / 3.0
"""``H L²/d³`` at which the shallow-water Stokes ratio reaches 1/4 (≈ 26.3)."""
LONG_WAVE_RESONANCE_THRESHOLD = float(np.sqrt((1.0 - RESONANCE_TOL) / (1.0 + RESONANCE_TOL)))
"""Phase speed of a difference component over the free-wave speed, flagged as near resonance.

``sqrt((1 − tol)/(1 + tol)) ≈ 0.951`` with the kernels' ``RESONANCE_TOL = 0.05``: without
current the two criteria flag the same near-diagonal pairs (``|W| ≤ min(ω_a, ω_b)``, where
the long-wave resonance lies)."""


def ursell_number(hs: ArrayLike, k: ArrayLike, depth: float | None) -> NDArray[np.float64]:
    """Ursell number ``Ur = Hs/(k² d³)`` (Forristall 2000's definition), nondimensional.

    ``hs`` in m, ``k`` in rad/m (e.g. ``k₁`` at the mean period, or ``k_p``),
    ``depth`` in m; ``depth=None`` (deep water) gives 0.  The other common
    definition ``U_R = H L²/d³`` with ``L = 2π/k`` is ``4π² Ur`` (for ``H = Hs``).
    """
    hs = np.asarray(hs, dtype=float)
    k = np.asarray(k, dtype=float)
    if depth is None:
        return np.zeros(np.broadcast(hs, k).shape)
    return hs / (k**2 * float(depth) ** 3)


def stokes_ratio(a_plus_mm: ArrayLike, hs: ArrayLike) -> NDArray[np.float64]:
    """Second- to first-harmonic amplitude ratio ``A⁺(ω, ω)·a`` with ``a = Hs/2``.

    A regular second-order wave of first-harmonic amplitude ``a`` is
    ``ζ = a cos ψ + A⁺ a² cos 2ψ``, so the ratio is ``A⁺ a``; the amplitude used
    is that of the regular wave of height ``Hs``, ``a = Hs/2 = 2σ``.  With
    ``A⁺ = k/2`` (deep water, no current) it is ``k Hs/4 = ε/2``, with the
    paper's ``ε = k Hs/2``.  ``a_plus_mm`` in 1/m, ``hs`` in m.
    """
    return np.asarray(a_plus_mm, dtype=float) * 0.5 * np.asarray(hs, dtype=float)


class SecondOrderValidity(NamedTuple):
    """Second-order validity numbers and flags of one sea state (:func:`second_order_validity`)."""

    steepness: float
    """``ε = k Hs/2``."""
    stokes_ratio: float
    """``A⁺ Hs/2``."""
    ursell: float
    """``Hs/(k² d³)``; 0 in deep water."""
    ursell_hl2: float
    """``Hs L²/d³ = 4π² Ur``."""
    kd: float
    """Relative depth ``k d`` (inf in deep water)."""
    weakly_nonlinear: bool
    """``stokes_ratio <= stokes_ratio_max``."""
    no_secondary_crest: bool
    """``stokes_ratio < 1/4``."""
    stokes_regime: bool
    """``ursell_hl2 < 8π²/3``."""
    valid: bool
    """All three flags."""
    reasons: tuple[str, ...]
    """One message per failed criterion."""


def second_order_validity(
    hs: float,
    k: float,
    a_plus_mm: float,
    depth: float | None = None,
    stokes_ratio_max: float = STOKES_RATIO_WEAK,
) -> SecondOrderValidity:
    """Diagnostics of second-order validity for a sea state.

    Criteria:

    * **Stokes ratio** ``r = A⁺(ω, ω) Hs/2`` (:func:`stokes_ratio`; ``A⁺`` on the
      actual depth and current).  ``r ≤ 0.1`` (default ``stokes_ratio_max``)
      is treated as weakly nonlinear: a choice, not a derived bound; it
      keeps the third-order corrections, relatively ``O(r²)``, at the
      percent level, and corresponds in deep water without current to
      ``ε = k Hs/2 ≤ 0.2`` (the paper's model sea has ``ε = 0.14``, ``r = 0.07``).
    * **Secondary crest**: ``a cos ψ + r a cos 2ψ`` has a second maximum in
      the trough when ``r ≥ 1/4`` (``dζ/dψ = −sin ψ (a + 4 r a cos ψ)``); there
      the second-order wave profile is qualitatively wrong.  Derived.
    * **Ursell**: with the shallow-water Stokes coefficient ``3/(4k²d³)`` the
      condition ``r < 1/4`` reads ``Hs L²/d³ < 8π²/3 ≈ 26.3``, the frequently
      quoted bound ``U_R ≈ 26`` for second-order Stokes theory.  It is the
      shallow-water form of the previous criterion and is always met in deep
      water.  (Le Méhauté's (1976) diagram draws the same regions in
      ``H/(gT²)`` and ``d/(gT²)``.)

    Parameters
    ----------
    hs : float
        Significant wave height, m.
    k : float
        Wavenumber of the characteristic wave (peak or spectral mean), rad/m.
    a_plus_mm : float
        Its second-order Stokes coefficient ``A⁺(ω, ω)``, 1/m.
    depth : float or None
        Depth d, m (None: deep water).
    stokes_ratio_max : float
        Weak-nonlinearity bound on the Stokes ratio.
    """
    eps = still_water.steepness(k, hs)
    r = float(stokes_ratio(a_plus_mm, hs))
    ur = float(ursell_number(hs, k, depth))
    ur_hl2 = 4.0 * np.pi**2 * ur
    kd = np.inf if depth is None else float(k) * float(depth)
    weak = r <= stokes_ratio_max
    no_sec = r < STOKES_RATIO_SECONDARY_CREST
    stokes = ur_hl2 < URSELL_HL2_LIMIT
    reasons = []
    if not weak:
        reasons.append(f"Stokes ratio {r:.3f} exceeds {stokes_ratio_max:g} (weak nonlinearity)")
    if not no_sec:
        reasons.append(f"Stokes ratio {r:.3f} >= 1/4: a regular wave would have a secondary crest")
    if not stokes:
        reasons.append(
            f"Ursell number Hs L²/d³ = {ur_hl2:.1f} >= {URSELL_HL2_LIMIT:.1f}: shallow-water "
            "(cnoidal) regime"
        )
    return SecondOrderValidity(
        eps, r, ur, ur_hl2, kd, weak, no_sec, stokes, weak and no_sec and stokes, tuple(reasons)
    )


class LongWaveResonance(NamedTuple):
    """Closeness of difference components to free long-wave resonance."""

    ratio: NDArray[np.float64]
    """``(W/K)/sqrt(g d)``."""
    ratio_free: NDArray[np.float64]
    """``W/sqrt(g K tanh Kd)``: phase speed over the free-wave speed at the same ``K``."""
    near_resonance: NDArray[np.bool_]
    """``ratio_free >= threshold``."""
    threshold: float


def long_wave_resonance(
    big_k: ArrayLike,
    big_w: ArrayLike,
    depth: float | None,
    g: float = 9.81,
    threshold: float = LONG_WAVE_RESONANCE_THRESHOLD,
) -> LongWaveResonance:
    """How close a difference component ``(K, W)`` is to a free long wave on depth ``d``.

    The shear-free bound difference wave has the denominator
    ``g K tanh(Kd) − W² = K² (c_K² − (W/K)²)``, ``c_K² = g tanh(Kd)/K``; it
    vanishes when the component's phase speed ``W/K`` equals the free-wave
    speed ``c_K`` (which tends to ``sqrt(g d)`` as ``Kd → 0``), and the
    response is amplified by ``1/(1 − ratio_free²)`` over the quasi-static
    value.  For a narrow-band group ``W/K → c_g`` and the set-down carries
    ``1/(g d − c_g²)``.  The default threshold ≈ 0.951 (amplification ≥ 10.5)
    is a choice, the one the kernels use to omit such pairs
    (:data:`estuarywaves.physics.second_order.RESONANCE_TOL`: for a near-diagonal pair the
    relative free-wave residual ``(1 − r²)/(1 + r²)`` below 0.05): beyond it the second-order
    bound wave grows fast and is sensitive to depth, dissipation and the
    neglected free long waves.  On a sheared
    current the long-wave speed changes (on ``U = S z``:
    ``c² + S d c = g d``); this diagnostic is shear-free.

    Parameters
    ----------
    big_k : array_like
        ``K = |k_a − k_b|``, rad/m (> 0).
    big_w : array_like
        ``W = |ω_a − ω_b|``, rad/s.
    depth : float or None
        Depth, m; None: deep water (``ratio = 0``, ``c_K = sqrt(g/K)``).
    g : float
        Gravity, m/s².
    threshold : float
        Flag level for ``ratio_free``.
    """
    kk = np.abs(np.asarray(big_k, dtype=float))
    ww = np.abs(np.asarray(big_w, dtype=float))
    if depth is None:
        ratio = np.zeros(np.broadcast(kk, ww).shape)
        ratio_free = ww / np.sqrt(g * kk)
    else:
        d = float(depth)
        ratio = ww / (kk * np.sqrt(g * d))
        ratio_free = ww / np.sqrt(g * kk * np.tanh(kk * d))
    return LongWaveResonance(ratio, ratio_free, ratio_free >= threshold, float(threshold))
