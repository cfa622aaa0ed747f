r"""The input uncertainty of every sea state's effects: a linearised (delta-method) propagation.

Each input of a sea state (:mod:`estuarywaves.fielddata.input_uncertainty`) is
moved by one standard deviation along each of its independent shapes (modes),
and the screening's exact statistics are recomputed on the moved inputs
(continuation, frame mapping, kernels, tails) for the three predictions the
reported effects need: the primary continuation, its shear-free reference and
its no-current reference.  With ``Δ_{km}`` the change of an effect for mode
``m`` of input ``k``, the input variance of the effect is

.. math::

    \sigma^2 = \sum_k \sigma_k^2, \qquad \sigma_k^2 = \sum_m \Delta_{km}^2 ,

and its 95 % input interval ``y ± q σ``, ``q`` the t-quantile of the
Satterthwaite degrees of freedom of ``σ²`` (:meth:`Propagated.quantile`;
:data:`Z95` when every part is a mode).  The modes:

* ``spectrum`` (:data:`DRAWN`): the band noise has as many dimensions as the
  spectrum has bands, and the effects respond to all of them (through the
  components' frequencies), so it is not reduced to a few shapes but drawn:
  ``cfg.uncertainty_draws`` spectra with every band density times
  ``χ²_ν/ν``; ``σ²`` is the draws' mean square change, an estimate with as
  many degrees of freedom as draws, which the t-quantile accounts for;
* ``adcp``: the continued profile moved along the two leading components of the
  bound waves' effective current under the bins' noise, from continuations of
  noisy bins (:func:`adcp_effective_modes`; the continuation chooses its knots
  and limits its slopes from the bins, so its response to the noise is taken
  from the noisy bins themselves, not from a linearisation at the measured ones);
* ``bin_depth``: every bin shifted in height; ``depth``: the water depth;
  ``direction``: the mean wave direction (the along-wave current of the same
  bins); ``pairing``: the current's change over the pairing offset.

The effects are smooth in these inputs, so a step of one standard deviation
measures the slope (a secant); the ADCP's shapes and the direction
(:data:`CENTRAL`) are moved by +1 and −1 standard deviation, whose slope and
curvature give the second-order delta method.  :func:`bootstrap_effects` draws every input
at once (every band from its χ², every bin's noise, the direction, depth and
bins' height from their normal errors) for the check against a parametric
bootstrap.  Every screening is deterministic given its inputs, so the three
predictions of one draw share their random numbers (common random numbers).
"""

from __future__ import annotations

import re
import warnings
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray
from scipy import interpolate, stats

from estuarywaves.campaign import predictions, shear_effect
from estuarywaves.campaign.config import CampaignConfig
from estuarywaves.campaign.inputs import G, SeaStateInput, continue_profile, continued_profile
from estuarywaves.fielddata import input_uncertainty, pairing
from estuarywaves.fielddata.extrapolation import (
    Extrapolation,
    ZeroSurfaceShearProfile,
    combine_continued,
    continued_many,
)
from estuarywaves.fielddata.input_uncertainty import INPUTS, InputUncertainty
from estuarywaves.physics import profiles
from estuarywaves.physics.profiles import Profile, SampledProfile
from estuarywaves.physics.still_water import no_current_wavenumber
from estuarywaves.runtime.scaleout import map_tasks
from estuarywaves.theory.validity import validity_flags

if TYPE_CHECKING:
    import xarray as xr

    from estuarywaves.campaign.config import CampaignConfig
    from estuarywaves.campaign.inputs import CampaignInputs

__all__ = [
    "EFFECTS",
    "Z95",
    "Propagated",
    "sea_state_uncertainty",
    "modes",
    "adcp_modes",
    "adcp_noise",
    "adcp_antithetic_noise",
    "adcp_profile_modes",
    "adcp_effective_modes",
    "bound_wave_currents",
    "ProfileMove",
    "effects_of",
    "propagate_sea_state",
    "bootstrap_effects",
    "input_columns",
    "propagate",
]

#: The propagated effects of the primary continuation (per-sea-state column names).
EFFECTS = ("exact_skewness_change", "exact_rogue", "exact_rogue_ratio",
           "exact_largest_crest_1000_change", "exact_skewness_current_change",
           "exact_rogue_current_ratio", "exact_largest_crest_1000_current_change")

#: The standard normal 97.5 % quantile of the 95 % input intervals.
Z95 = 1.959963984540054


@dataclass
class Propagated:
    """One sea state's effects and their input variances.

    Attributes
    ----------
    effects : dict
        ``{effect: value}`` of the unperturbed inputs.
    deltas : dict
        ``{input: {effect: ndarray (modes,)}}``: the change of each effect
        under each one-standard-deviation mode.
    validity_changes : str
        The validity flags that a one-standard-deviation mode adds or removes
        (``"<input>: <flag>"``; empty when none does).
    held : dict
        ``{input: share}``: the share of the input's response its modes hold
        (:func:`adcp_modes`); its modes' variance is divided by it.
    """

    effects: dict[str, float]
    deltas: dict[str, dict[str, NDArray[np.float64]]]
    validity_changes: str = ""
    held: dict[str, float] = field(default_factory=dict)

    def variance(self, effect: str, name: str | None = None) -> float:
        """Input variance of ``effect`` (of input ``name`` alone, or of all): the mean
        square of the draws of a :data:`DRAWN` input, the sum of squares of the modes
        of the others over the share of the response they hold (the shapes left out
        taken to move the effect in proportion)."""
        names = INPUTS if name is None else (name,)
        total = 0.0
        for n in names:
            d = self.deltas.get(n, {}).get(effect)
            if d is None or not d.size:
                continue
            total += float(np.mean(d**2) if n in DRAWN else np.sum(d**2) / self.held.get(n, 1.0))
        return total

    def dof(self, effect: str) -> float:
        """Satterthwaite degrees of freedom of the input variance of ``effect`` (the
        draws' part estimated with as many degrees of freedom as draws; inf without)."""
        drawn = [(self.variance(effect, n), self.deltas[n][effect].size) for n in DRAWN
                 if n in self.deltas and self.deltas[n][effect].size]
        den = sum(v**2 / k for v, k in drawn)
        return self.variance(effect) ** 2 / den if den > 0 else np.inf

    def quantile(self, effect: str) -> float:
        """The 97.5 % quantile of the effect's input interval (t with :meth:`dof`)."""
        df = self.dof(effect)
        return Z95 if not np.isfinite(df) else float(stats.t.ppf(0.975, df))

    def signed(self, effect: str, name: str) -> float:
        """The change of ``effect`` under the single mode of a common input (0 without)."""
        d = self.deltas.get(name, {}).get(effect)
        return float(d[0]) if d is not None and d.size else 0.0


def sea_state_uncertainty(
    cfg: CampaignConfig, state: SeaStateInput, spectra: xr.Dataset, adcp: xr.Dataset,
) -> InputUncertainty:
    """The input uncertainty of one sea state, from its files or ``cfg.uncertainty``.

    ``spectra`` is the campaign's spectra Dataset and ``adcp`` the paired
    ADCP record (:class:`~estuarywaves.campaign.inputs.CampaignInputs`).
    """
    d = cfg.uncertainty
    freq = state.omega / (2 * np.pi)
    dof, dof_src = input_uncertainty.spectrum_dof(spectra, state.index, freq, d.spectrum_dof)
    std, std_src = input_uncertainty.velocity_std(adcp, state.ensemble, state.z.size,
                                                  d.velocity_std_m_s)
    depth_m = 0.0 if state.depth is None else float(d.depth_m.get(state.depth_source, 0.0))
    shift = (input_uncertainty.pairing_shift(adcp, state.ensemble, state.z, state.wave_dir_from,
                                             state.dt_pair)
             if d.pairing else np.zeros(state.z.size))
    sources = {"spectrum": dof_src, "adcp": std_src, "bin_depth": "default",
               "depth": "default" if state.depth is not None else "deep",
               "direction": "default", "pairing": "data" if d.pairing else "off"}
    return InputUncertainty(dof, std, float(d.bin_depth_m), depth_m, float(d.direction_deg),
                            shift, sources, float(d.scale))


def _currents(state: SeaStateInput, du: NDArray) -> SeaStateInput:
    return replace(state, u=state.u + du)


#: Inputs propagated by a few random draws (their variance is the draws' mean square,
#: with as many degrees of freedom as draws); the others by one-standard-deviation modes.
DRAWN = ("spectrum",)

#: Inputs whose modes are moved by +1 and −1 standard deviation: the slope ``f'`` of the
#: central difference and the curvature ``f''`` give ``Var ≈ f'²σ² + f''²σ⁴/2`` (the
#: second-order delta method: the effects are curved in the profile's shapes, and the
#: along-wave current is stationary in the direction where the current runs along the waves).
CENTRAL = ("adcp", "direction")

#: Modes of the ADCP noise: the leading shapes of the continuation's response.
ADCP_MODES = 2

#: Heights of the continuation's response, as fractions of the measured span above the
#: deepest bin, then up to the surface.
RESPONSE_POINTS = 40


def _density_draw(state: SeaStateInput, unc: InputUncertainty,
                  rng: np.random.Generator) -> SeaStateInput:
    """The spectrum with every band density times ``1 + scale (χ²_ν/ν − 1)``."""
    dof = unc.spectrum_dof
    chi = rng.chisquare(dof) / dof
    return replace(state, density=state.density * (1.0 + unc.scale * (chi - 1.0)))


def _response(
    cfg: CampaignConfig, state: SeaStateInput, u: NDArray, zg: NDArray, weight: NDArray,
) -> NDArray:
    """The weighted continued current on ``zg`` (surface frame: less its ``U(0)``)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        e = continue_profile(state.z, u, state.tp, (cfg.primary,), cfg.polynomial_degree,
                             cfg.noise_m_s)[cfg.primary]
    earth = e.surface_current if state.frame == "earth" else 0.0
    return weight * (np.asarray(e.profile.U(zg), dtype=float) + earth)


def adcp_modes(
    cfg: CampaignConfig, state: SeaStateInput, std: NDArray,
) -> tuple[list[NDArray], float]:
    r"""The leading independent one-standard-deviation shapes of the bins' noise.

    The continuation's response to each bin's noise, ``R_{gj}`` (the continued
    current on heights ``z_g`` from the deepest bin to the surface, weighted by
    ``exp(k_p z_g)``, per standard deviation ``σ_j`` of bin ``j``), is
    decomposed ``R = U S Vᵀ``; the modes are ``σ ⊙ V_m`` for the
    :data:`ADCP_MODES` largest singular values: independent, each of one
    standard deviation, and the directions of the noise that move the
    continued profile most where the waves feel it.  Also returns the share
    ``Σ_{m ≤ M} S_m² / Σ S_m²`` of the response's variance they hold (1
    without noise).
    """
    sd = np.asarray(std, dtype=float)
    if not np.any(sd > 0):
        return [], 1.0
    wp = 2 * np.pi / state.tp
    kp = wp**2 / G
    zg = np.linspace(float(state.z[0]), 0.0, RESPONSE_POINTS)
    weight = np.exp(kp * zg)
    base = _response(cfg, state, state.u, zg, weight)
    cols = []
    for j in range(state.z.size):
        du = np.zeros(state.z.size)
        du[j] = sd[j]
        cols.append(_response(cfg, state, state.u + du, zg, weight) - base)
    _, sv, vt = np.linalg.svd(np.stack(cols, axis=1), full_matrices=False)
    keep = [m for m in range(min(ADCP_MODES, sv.size)) if sv[m] > 1e-12 * sv[0]]
    held = float(np.sum(sv[keep] ** 2) / np.sum(sv**2)) if keep else 1.0
    return [sd * vt[m] for m in keep], held


#: Antithetic pairs of draws of the bins' noise whose continuations give the ADCP's shapes
#: of :func:`adcp_effective_modes` (at least ``n + 1`` for ``n`` bins, to whiten them).
ADCP_PAIRS = 50

#: Continuations of noisy bins whose covariance gives the ADCP's shapes of
#: :func:`adcp_profile_modes` (at least four per bin).  The standard deviation of an effect
#: from ``B`` independent draws has a relative standard error ``1/sqrt(2(B − 1))`` (5 % at
#: 200, for normal draws); the draws are moment-matched (:func:`adcp_noise`), so the part
#: of the response linear in the bins carries none.
ADCP_DRAWS = 200

#: The kept principal components hold at least this share of the weighted variance of
#: the continued profile (:func:`adcp_profile_modes`).
ADCP_SHARE = 0.95

#: ``spawn_key`` of the ADCP draws under a sea state's seed (the spectrum's draws use
#: ``(b,)`` with ``b < uncertainty_draws``).
ADCP_STREAM = 2**20

#: Levels per bin spacing of the grid on which the weighted variance is measured.
GRID_PER_SPACING = 4


@dataclass(frozen=True)
class ProfileMove:
    """A move of the continued profile itself: ``state`` with its primary continuation
    replaced by ``primary`` (an :class:`~estuarywaves.fielddata.extrapolation.Extrapolation`
    without diagnostics)."""

    state: SeaStateInput
    primary: Extrapolation


def adcp_noise(bins: int, draws: int, seed: int) -> NDArray[np.float64]:
    r"""Moment-matched standard normal draws of the bins' noise, shape (draws, bins).

    ``Z`` from ``SeedSequence(seed, spawn_key=(ADCP_STREAM,))``, centred and
    whitened, ``ε = (Z − \bar Z) L^{-T}`` with ``L Lᵀ`` the sample covariance
    of ``Z``: the draws' mean is exactly 0 and their sample covariance
    ``εᵀε/(draws − 1)`` exactly the identity (moment matching), so a
    continuation linear in the bins gets its exact covariance ``J Σ Jᵀ`` from
    the draws.  Needs ``draws > bins + 1``.
    """
    if draws <= bins + 1:
        raise ValueError(f"adcp_noise: {draws} draws cannot whiten {bins} bins")
    rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(ADCP_STREAM,)))
    z = rng.standard_normal((draws, bins))
    z -= z.mean(axis=0)
    chol = np.linalg.cholesky(z.T @ z / (draws - 1))
    return np.linalg.solve(chol, z.T).T


def adcp_antithetic_noise(bins: int, pairs: int, seed: int) -> NDArray[np.float64]:
    r"""Antithetic, moment-matched standard normal draws of the bins' noise, shape
    (2 pairs, bins): ``[E; −E]``.

    ``Z`` (pairs × bins) from ``SeedSequence(seed, spawn_key=(ADCP_STREAM,))``,
    ``E = Z L^{-T}`` with ``L Lᵀ = 2 ZᵀZ/(2·pairs − 1)``: the draws' mean is
    exactly 0 and their sample covariance ``εᵀε/(2·pairs − 1)`` exactly the
    identity.  Each draw comes with its mirror image, so in a sample covariance
    the product of a part of the response odd in the noise (the linear one)
    with a part even in it (the continuation's knots and limiter respond to
    the noise's size, not its sign) cancels pair by pair.  Needs
    ``pairs ≥ bins``.
    """
    if pairs < bins:
        raise ValueError(f"adcp_antithetic_noise: {pairs} pairs cannot whiten {bins} bins")
    rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(ADCP_STREAM,)))
    z = rng.standard_normal((pairs, bins))
    chol = np.linalg.cholesky(2.0 * z.T @ z / (2 * pairs - 1))
    e = np.linalg.solve(chol, z.T).T
    return np.concatenate([e, -e])


def _levels(state: SeaStateInput, kp: float) -> tuple[NDArray, NDArray]:
    """Levels from the bed (deep water: ``min(z_b − 10 h, −3/k_p)``) to the surface,
    :data:`GRID_PER_SPACING` per bin spacing ``h`` and every bin, and their trapezoid
    weights (m)."""
    zb = float(state.z[0])
    h = float(np.median(np.diff(state.z))) if state.z.size > 1 else 1.0
    lo = -float(state.depth) if state.depth is not None else min(zb - 10.0 * h, -3.0 / kp)
    n = int(np.ceil(-lo / h * GRID_PER_SPACING)) + 1
    zg = np.unique(np.concatenate([np.linspace(lo, 0.0, n), state.z[state.z > lo]]))
    dz = np.diff(zg)
    q = np.zeros(zg.size)
    q[:-1] += 0.5 * dz
    q[1:] += 0.5 * dz
    return zg, q


def _grid(state: SeaStateInput, kp: float) -> tuple[NDArray, NDArray]:
    """The levels of :func:`_levels` and their trapezoid weights times ``exp(2 k_p z)``."""
    zg, q = _levels(state, kp)
    return zg, q * np.exp(2.0 * kp * zg)


def _noisy_continuations(cfg: CampaignConfig, state: SeaStateInput, sd: NDArray, eps: NDArray
                         ) -> tuple[Extrapolation, Profile, list[Profile]]:
    """The primary continuation of the bins (with its diagnostics), its profile in the bins'
    frame, and the continuations of the bins plus ``sd ⊙ ε_b`` for every row of ``eps``
    (without diagnostics, in the bins' frame; all at once:
    :func:`~estuarywaves.fielddata.extrapolation.continued_many`)."""
    method = cfg.primary
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        e0 = continue_profile(state.z, state.u, state.tp, (method,), cfg.polynomial_degree,
                              cfg.noise_m_s)[method]
        base = continued_profile(state.z, state.u, method, cfg.polynomial_degree, cfg.noise_m_s)
        parts = continued_many(state.z, state.u + sd * eps, method, degree=cfg.polynomial_degree,
                               smoothing=state.z.size * cfg.noise_m_s**2)
    return e0, base, parts


def _with_taper(profile: Profile, ell: float) -> Profile:
    """``profile`` (a sampled profile, or a zero-shear one over a sampled profile) with the
    tail below its deepest bin tapered over ``ell`` (m) instead of its own length."""
    if isinstance(profile, ZeroSurfaceShearProfile):
        return replace(profile, base=_with_taper(profile.base, ell))
    return replace(profile, taper=float(ell))


def _tail_length(profile: Profile) -> float:
    """The tail length below the deepest bin of a continuation of :func:`_noisy_continuations`."""
    inner = profile.base if isinstance(profile, ZeroSurfaceShearProfile) else profile
    return float(inner.taper)


def _combinations(parts: list[Profile], weights: list[NDArray]) -> list[Profile]:
    """``[combine_continued(parts, w) for w in weights]``, the parts' fits stacked once when
    they are zero-shear continuations over piecewise polynomials of one tail length (the
    same profiles: :func:`~estuarywaves.fielddata.extrapolation.combine_continued` of one
    group)."""
    inner = [p.base if isinstance(p, ZeroSurfaceShearProfile) else None for p in parts]
    first = parts[0]
    if not (all(isinstance(q, SampledProfile) and isinstance(q._fit, interpolate.PPoly)
                and q.taper == inner[0].taper and np.array_equal(q._fit.x, inner[0]._fit.x)
                for q in inner)
            and all(p.z_top == first.z_top and p.taper == first.taper for p in parts)):
        return [combine_continued(parts, w) for w in weights]
    coef = np.stack([q._fit.c for q in inner])
    vals = np.stack([q.u for q in inner])
    q0 = inner[0]
    out = []
    for w in weights:
        fit = interpolate.PPoly(np.tensordot(w, coef, axes=1), q0._fit.x, extrapolate=True)
        comb = SampledProfile(q0.z, np.tensordot(w, vals, axes=1), q0.method, q0.degree,
                              q0.smoothing, fit, q0.taper)
        out.append(ZeroSurfaceShearProfile(comb, first.z_top, first.taper))
    return out


def _values_many(parts: list[Profile], zg: NDArray) -> NDArray | None:
    """``U_b(zg)`` of every part, shape (parts, levels), in one evaluation of their stacked
    fits, when they are zero-shear continuations over piecewise polynomials on the same
    breakpoints (the fit between the bins, the tail of each part's own length below the
    deepest bin and the taper layer above the shallowest: the profiles' own formulas,
    :class:`~estuarywaves.physics.profiles.SampledProfile`,
    :class:`~estuarywaves.fielddata.extrapolation.ZeroSurfaceShearProfile`); None
    otherwise."""
    inner = [p.base if isinstance(p, ZeroSurfaceShearProfile) else None for p in parts]
    first = parts[0]
    if not (all(isinstance(q, SampledProfile) and isinstance(q._fit, interpolate.PPoly)
                and np.array_equal(q._fit.x, inner[0]._fit.x) for q in inner)
            and all(p.z_top == first.z_top and p.taper == first.taper for p in parts)):
        return None
    pp = interpolate.PPoly(np.stack([q._fit.c for q in inner], axis=-1), inner[0]._fit.x,
                           extrapolate=True)
    z = np.asarray(zg, dtype=float)
    zb, zt, tau = inner[0].z_bottom, float(first.z_top), float(first.taper)
    out = np.asarray(pp(np.maximum(np.minimum(z, zt), zb)), dtype=float)
    low = z < zb
    if np.any(low):
        ell = np.array([q.taper for q in inner])
        ub, dub, d2ub = (np.asarray(pp(np.array(zb), nu), dtype=float) for nu in range(3))
        sd = (zb - z[low])[:, None]
        c = d2ub - dub / ell
        decay = np.exp(-sd / ell)
        out[low] = ub - dub * ell * (1.0 - decay) + c * (ell**2 - ell * (sd + ell) * decay)
    up = z > zt
    if np.any(up):
        s_, u0 = (np.asarray(pp(np.array(zt), nu), dtype=float) for nu in (1, 0))
        q_ = np.asarray(pp(np.array(zt), 2), dtype=float) if tau > 0 else np.zeros_like(u0)
        xi = (np.clip((z[up] - zt) / tau, 0.0, 1.0) if tau > 0 else np.ones(int(up.sum())))
        xi = xi[:, None]
        out[up] = u0 + tau * (s_ * (xi - xi**3 + 0.5 * xi**4)
                              + q_ * tau * (0.5 * xi**2 - 2.0 * xi**3 / 3.0 + 0.25 * xi**4))
    return out.T


def _component_moves(e0: Extrapolation, base: Profile, parts: list[Profile], pm: NDArray,
                     kept: int) -> list[tuple[Extrapolation, Extrapolation]]:
    r"""``(U_0 + φ_m, U_0 − φ_m)`` for the first ``kept`` columns of ``pm``, ``φ_m = Σ_b a_{bm}
    U_b`` with ``a_{bm} = (P_{bm} − \bar P_m)/sqrt(B − 1)``, in the surface frame.

    Every continuation shares the bins and so the fit's breakpoints; below the deepest
    bin each tapers to a uniform current over a length it chose from its own bins.  The
    parts are taken with the tail length of the measured bins' continuation ``U_0``, so
    that a move is one continuation (one fit, one tail, C²:
    :func:`~estuarywaves.fielddata.extrapolation.combine_continued`): exactly the
    combination above the deepest bin, and its own tail below it.
    """
    draws = len(parts)
    ell = _tail_length(base)
    same = [base, *(_with_taper(p, ell) for p in parts)]
    weights = []
    for m in range(kept):
        a = (pm[:, m] - pm[:, m].mean()) / np.sqrt(draws - 1)
        weights += [np.concatenate([[1.0], a]), np.concatenate([[1.0], -a])]
    raws = iter(_combinations(same, weights))
    moves = []
    for _ in range(kept):
        pair = []
        for _sign in (1.0, -1.0):
            raw = next(raws)
            pair.append(replace(e0, profile=profiles.to_surface_frame(raw),
                                surface_current=float(raw.surface_value),
                                omega=np.empty(0), delta_k=np.empty(0),
                                delta_omega=np.empty(0), shear_fraction_above=np.empty(0)))
        moves.append((pair[0], pair[1]))
    return moves


def _continued_values(state: SeaStateInput, parts: list[Profile], zg: NDArray) -> NDArray:
    """The continued currents on ``zg``, shape (draws, levels); in the surface frame less
    their value at the surface (``zg[-1] = 0``)."""
    v = _values_many(parts, zg)
    if v is None:
        v = np.stack([np.asarray(p.U(zg), dtype=float) for p in parts])
    return v if state.frame == "earth" else v - v[:, -1:]


def adcp_profile_modes(cfg: CampaignConfig, state: SeaStateInput, std: NDArray, seed: int = 0
                       ) -> tuple[list[tuple[Extrapolation, Extrapolation]], float]:
    r"""The principal components of the continued profile under the bins' noise, ±1 σ.

    ``B = max(ADCP_DRAWS, 4 n)`` continuations ``U_b`` of the bins plus
    ``σ ⊙ ε_b`` (:func:`adcp_noise`; the primary method, without diagnostics;
    in the surface frame less their ``U_b(0)``) estimate the covariance of the
    continued profile, ``C = Σ_b (U_b − Ū)(U_b − Ū)ᵀ/(B − 1)``, in the metric
    ``⟨f, g⟩ = ∫ f g e^{2 k_p z} dz`` (:func:`_grid`): with ``X = D W/sqrt(B − 1)``,
    ``D`` the deviations on the grid and ``W² `` the quadrature weights,
    ``X = P S Qᵀ``, and component ``m`` is

    .. math::

        φ_m(z) = \sum_b a_{bm} U_b(z), \qquad a_{bm} = (P_{bm} − \bar P_m)/\sqrt{B − 1},

    of weighted variance ``S_m²`` (``Σ_m φ_m φ_mᵀ = C``).  The kept components
    are the fewest whose ``Σ S_m² / Σ S²`` reaches :data:`ADCP_SHARE`.  Each
    move is the continued profile of the measured bins ``U_0`` plus or minus
    one component, ``U_0 ± φ_m`` (one continuation, C² as the continuations are,
    exactly the combination above the deepest bin and with ``U_0``'s tail below
    it: :func:`_component_moves`), shifted to the surface frame.

    Returns
    -------
    moves : list of (Extrapolation, Extrapolation)
        ``(U_0 + φ_m, U_0 − φ_m)`` per kept component.
    held : float
        The share of the weighted variance they hold (1 without noise).
    """
    sd = np.asarray(std, dtype=float)
    if not np.any(sd > 0):
        return [], 1.0
    draws = max(ADCP_DRAWS, 4 * state.z.size)
    e0, base, parts = _noisy_continuations(cfg, state, sd, adcp_noise(state.z.size, draws, seed))
    kp = (2 * np.pi / state.tp) ** 2 / G
    zg, q = _grid(state, kp)
    v = _continued_values(state, parts, zg)
    x = (v - v.mean(axis=0)) * np.sqrt(q) / np.sqrt(draws - 1)
    pm, sv, _ = np.linalg.svd(x, full_matrices=False)
    total = float(np.sum(sv**2))
    if not total > 0:
        return [], 1.0
    share = np.cumsum(sv**2) / total
    kept = int(np.searchsorted(share, ADCP_SHARE - 1e-12)) + 1
    return _component_moves(e0, base, parts, pm, kept), float(share[kept - 1])


#: ``|c Δ|`` below which :func:`_exponential_hat_weights` takes the series (the closed form
#: loses ``1e-16/x²`` to cancellation, the five-term series ``x⁵/5040``).
_SERIES_BELOW = 0.02


def _exponential_hat_weights(zg: NDArray, c: NDArray) -> NDArray:
    r"""``W_{ig} = ∫ e^{c_i z} φ_g(z) dz`` over ``[zg_0, zg_{-1}]``, ``φ_g`` the hat functions
    of the levels ``zg`` (so that ``W f(zg)`` integrates ``e^{c z}`` against the
    piecewise-linear interpolant of ``f`` exactly), shape (rates, levels).

    On ``[a, b]``, ``Δ = b − a``: ``∫ e^{cz}(b − z)/Δ dz = (e^{cb} − e^{ca}(1 + cΔ))/(c²Δ)``
    and ``∫ e^{cz}(z − a)/Δ dz = (e^{cb}(cΔ − 1) + e^{ca})/(c²Δ)``; ``|c Δ|`` below
    :data:`_SERIES_BELOW` takes their series ``e^{ca}Δ Σ_n x^n/(n!(n + 1)(n + 2))`` and
    ``e^{ca}Δ Σ_n x^n/(n!(n + 2))``, ``x = cΔ``, ``n ≤ 4``.
    """
    z = np.asarray(zg, dtype=float)
    cc = np.asarray(c, dtype=float)[:, None]
    lo, hi = z[None, :-1], z[None, 1:]
    dz = hi - lo
    x = cc * dz
    ea, eb = np.exp(cc * lo), np.exp(cc * hi)
    small = np.abs(x) < _SERIES_BELOW
    n = np.arange(5)
    fact = np.cumprod(np.concatenate([[1.0], np.arange(1.0, 5.0)]))
    powers = x[..., None] ** n
    with np.errstate(divide="ignore", invalid="ignore"):
        left = np.where(small, ea * dz * (powers @ (1.0 / (fact * (n + 1) * (n + 2)))),
                        (eb - ea * (1.0 + x)) / (cc**2 * dz))
        right = np.where(small, ea * dz * (powers @ (1.0 / (fact * (n + 2)))),
                         (eb * (x - 1.0) + ea) / (cc**2 * dz))
    w = np.zeros((cc.shape[0], z.size))
    w[:, :-1] += left
    w[:, 1:] += right
    return w


def bound_wave_currents(state: SeaStateInput, zg: NDArray) -> NDArray:
    r"""The rows ``w_i K(κ_i, ·)`` that give the bound waves' effective currents from a current
    on the levels ``zg`` (ascending, from the bed or below the bins to 0), shape
    (components, levels).

    For each band ``ω_i`` of the sea state's spectrum, ``k_i`` the still-water
    wavenumber of ``ω_i² = g k tanh(k h)`` and ``κ_i = 2 k_i`` that of the
    sum-frequency bound wave of the band with itself, the effective current
    (the depth-weighted current that shifts the dispersion of a wave ``κ``:
    Stewart & Joy 1974, Kirby & Chen 1989 on finite depth) is

    .. math::

        \tilde U(κ) = \frac{2 κ}{\sinh 2 κ h} \int_{-h}^{0} U(z) \cosh 2κ(z + h)\, dz
        \quad (\text{deep water: } 2κ \int_{-∞}^{0} U e^{2κ z} dz),

    a weighted mean of ``U`` (1 for a uniform current), integrated exactly
    against the piecewise-linear interpolant of ``U`` on ``zg``
    (:func:`_exponential_hat_weights`; in deep water ``U(zg_0)`` below the
    levels).  Each row is times the band's amplitude ``sqrt(S_i Δω_i)`` over
    that of the whole band (``w_i``, of unit norm), so that a band counts as
    much as its waves.
    """
    z = np.asarray(zg, dtype=float)
    kappa = 2.0 * no_current_wavenumber(state.omega, G, state.depth)
    if state.depth is None:
        rows = 2.0 * kappa[:, None] * _exponential_hat_weights(z, 2.0 * kappa)
        rows[:, 0] += np.exp(2.0 * kappa * z[0])
    else:
        h = float(state.depth)
        # cosh(2κ(z + h))/sinh(2κh) = (e^{2κz} + e^{−2κ(z + 2h)})/(1 − e^{−4κh})
        up = _exponential_hat_weights(z, 2.0 * kappa)
        down = np.exp(-4.0 * kappa * h)[:, None] * _exponential_hat_weights(z, -2.0 * kappa)
        rows = 2.0 * kappa[:, None] * (up + down) / (1.0 - np.exp(-4.0 * kappa * h))[:, None]
    amp = np.sqrt(np.maximum(np.asarray(state.density, dtype=float), 0.0)
                  * np.abs(np.gradient(np.asarray(state.omega, dtype=float))))
    norm = float(np.sqrt(np.sum(amp**2)))
    w = amp / norm if norm > 0 else np.full(amp.size, 1.0 / np.sqrt(max(amp.size, 1)))
    return w[:, None] * rows


def adcp_effective_modes(cfg: CampaignConfig, state: SeaStateInput, std: NDArray, seed: int = 0
                         ) -> tuple[list[tuple[Extrapolation, Extrapolation]], float]:
    r"""The leading components of the bound waves' effective current under the bins' noise, ±1 σ.

    ``B = 2 max(ADCP_PAIRS, n + 1)`` continuations ``U_b`` (m/s) of the ``n`` bins
    plus ``σ ⊙ ε_b`` (``σ`` the bins' noise, m/s; ``ε_b`` antithetic and
    moment-matched: :func:`adcp_antithetic_noise`) sample the continued
    profile under the noise, with the continuation's own response to it (its
    smoothing spline's knots, the shape-preserving limiter and the bounded tail
    all chosen from the noisy bins, as in a bootstrap draw).  Each is reduced
    to the effective currents ``f_b = K U_b`` at the bound waves' wavenumbers
    (:func:`bound_wave_currents`, on the levels of :func:`_levels`; the
    functionals through which the second-order statistics feel the current);
    with ``X = (F − \bar F)/sqrt(B − 1) = P S Qᵀ`` the components are

    .. math::

        φ_m(z) = \sum_b a_{bm} U_b(z), \qquad a_{bm} = (P_{bm} − \bar P_m)/\sqrt{B − 1},

    the continued profiles whose effective currents are the principal
    components of their sample covariance (``K φ_m = S_m Q_m``).  The
    :data:`ADCP_MODES` leading ones are kept, and each move is the continued
    profile of the measured bins plus or minus one component, ``U_0 ± φ_m``
    (one continuation, C², exactly the combination above the deepest bin and
    with ``U_0``'s tail below it: :func:`_component_moves`).

    Returns
    -------
    moves : list of (Extrapolation, Extrapolation)
        ``(U_0 + φ_m, U_0 − φ_m)`` per kept component.
    held : float
        The share ``Σ_{m ≤ M} S_m² / Σ S²`` of the effective currents' variance
        they hold (1 without noise).
    """
    sd = np.asarray(std, dtype=float)
    if not np.any(sd > 0):
        return [], 1.0
    pairs = max(ADCP_PAIRS, state.z.size + 1)
    draws = 2 * pairs
    e0, base, parts = _noisy_continuations(cfg, state, sd,
                                           adcp_antithetic_noise(state.z.size, pairs, seed))
    kp = (2 * np.pi / state.tp) ** 2 / G
    zg, _ = _levels(state, kp)
    f = _continued_values(state, parts, zg) @ bound_wave_currents(state, zg).T
    x = (f - f.mean(axis=0)) / np.sqrt(draws - 1)
    pm, sv, _ = np.linalg.svd(x, full_matrices=False)
    total = float(np.sum(sv**2))
    if not total > 0:
        return [], 1.0
    kept = min(ADCP_MODES, int(np.sum(sv > 1e-12 * sv[0])))
    return (_component_moves(e0, base, parts, pm, kept),
            float(np.sum(sv[:kept] ** 2) / total))


def modes(cfg: CampaignConfig, state: SeaStateInput, unc: InputUncertainty, seed: int = 0,
          held: dict | None = None, adcp_shapes: str = "effective"
          ) -> dict[str, list[SeaStateInput | ProfileMove]]:
    """``{input: [moved sea state, ...]}``: the draws of :data:`DRAWN` inputs
    (``cfg.uncertainty_draws`` of them, draw ``b`` from ``SeedSequence(seed,
    spawn_key=(b,))``), one sea state per one-standard-deviation mode of the others
    (two, +1 and −1, for :data:`CENTRAL` inputs).  ``held``, if given, receives the
    share of the ADCP response the modes hold.  ``adcp_shapes``: ``"effective"``
    (:func:`adcp_effective_modes`, the default: the continued profile moved along the
    leading components of the bound waves' effective current under the noise),
    ``"profile"`` (:func:`adcp_profile_modes`: along the principal components of the
    continued profile) or ``"response"`` (:func:`adcp_modes`: the bins moved along the
    leading shapes of the continuation's linear response at the measured bins)."""
    s = unc.scale
    out: dict[str, list[SeaStateInput]] = {name: [] for name in INPUTS}
    if s == 0:
        return out
    out["spectrum"] = [_density_draw(state, unc, np.random.default_rng(
        np.random.SeedSequence(int(seed), spawn_key=(b,)))) for b in range(cfg.uncertainty_draws)]
    if adcp_shapes in ("profile", "effective"):
        fn = adcp_profile_modes if adcp_shapes == "profile" else adcp_effective_modes
        moves, share = fn(cfg, state, s * unc.velocity_std, seed)
        out["adcp"] = [ProfileMove(state, m) for pair in moves for m in pair]
    else:
        shapes, share = adcp_modes(cfg, state, s * unc.velocity_std)
        for shape in shapes:
            out["adcp"] += [_currents(state, shape), _currents(state, -shape)]
    if held is not None:
        held["adcp"] = share
    if unc.bin_depth_m:
        dz = s * unc.bin_depth_m
        # deeper bins (the surface higher above the sensor); every bin stays below the surface
        out["bin_depth"].append(replace(state, z=state.z - dz))
    if unc.depth_m and state.depth is not None:
        out["depth"].append(replace(state, depth=state.depth + s * unc.depth_m))
    if unc.direction_deg:
        for sign in (1.0, -1.0):
            wdir = state.wave_dir_from + sign * s * unc.direction_deg
            u = pairing.along_wave_component(state.u_east, state.u_north, wdir)
            out["direction"].append(replace(state, u=np.asarray(u, dtype=float),
                                            wave_dir_from=wdir))
    if np.any(unc.pairing_shift):
        out["pairing"].append(_currents(state, s * unc.pairing_shift))
    return out


def _plan(cfg: CampaignConfig, state: SeaStateInput, extraps: dict) -> list[predictions.Plan]:
    """The predictions of the effects: the primary continuation and its two references."""
    ext = {cfg.primary: extraps[cfg.primary]}
    return predictions.long_crested_plan(state, ext, cfg.primary, ())


#: Crest levels (in Hs) of the perturbed screenings: the rogue level and those about
#: the largest of 1000 crests (the base and every move on the same levels).
LEVELS = (1.25, 1.8)


def _settings(cfg) -> shear_effect.SimulationSettings:
    return shear_effect.SimulationSettings(realisations=0, exact_tails=True,
                                               exact_components=cfg.exact_components,
                                               exact_levels=LEVELS, narrowband=False)


def _screen(cfg: CampaignConfig, state: SeaStateInput, keep: dict | None = None,
            primary: Extrapolation | None = None) -> dict:
    """``{name: ProfileResult}`` of the effects' predictions on ``state``'s inputs.

    ``keep`` holds results that the move cannot change (the no-current
    prediction when only the current moved), reused as they are; ``primary``,
    if given, is the primary continuation (a :class:`ProfileMove`'s).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ext = ({cfg.primary: primary} if primary is not None else
               continue_profile(state.z, state.u, state.tp, (cfg.primary,),
                                cfg.polynomial_degree, cfg.noise_m_s))
        out = {}
        for p in _plan(cfg, state, ext):
            if keep and p.name in keep:
                out[p.name] = keep[p.name]
                continue
            m = predictions.map_plan(state.omega, state.density, p, state.frame, g=G)
            out[p.name] = predictions.analyse_plan(p, m, _settings(cfg), state.frame, g=G)
    return out


def effects_of(cfg: CampaignConfig, results: dict, frame: str) -> tuple[dict[str, float], str]:
    """The :data:`EFFECTS` of the primary continuation, and its validity flags.

    The same ratios as :func:`estuarywaves.campaign.summary.summarise`: the
    shear effect against ``no_shear``, the current effect against
    ``no_current`` (``no_shear`` in the surface frame).
    """
    prim = results[cfg.primary]
    shear = results[predictions.NO_SHEAR]
    current = results[predictions.NO_CURRENT if frame == "earth" else predictions.NO_SHEAR]
    out = {"exact_rogue": float(prim.exact_rogue)}
    with np.errstate(divide="ignore", invalid="ignore"):
        for ref, tag in ((shear, ""), (current, "_current")):
            out[f"exact_skewness{tag}_change"] = float(prim.exact_skewness / ref.exact_skewness
                                                       - 1.0)
            out[f"exact_rogue{tag}_ratio"] = float(prim.exact_rogue / ref.exact_rogue)
            out[f"exact_largest_crest_1000{tag}_change"] = float(
                prim.exact_largest_crest_1000 / ref.exact_largest_crest_1000 - 1.0)
    return out, validity_flags(prim)


def _kinds(flags: str) -> set[str]:
    """Validity flags without their numbers (a flag that only moves is not a change)."""
    return {re.sub(r"[-+]?\d[\d.eE+-]*%?", "#", f.strip()) for f in flags.split(";")
            if f.strip()}


def propagate_sea_state(cfg: CampaignConfig, state: SeaStateInput, unc: InputUncertainty,
                        seed: int = 0, adcp_shapes: str = "effective") -> Propagated:
    """The effects of one sea state and their change under every input draw and mode
    (the draws from ``seed``, :func:`modes` with ``adcp_shapes``)."""
    base = _screen(cfg, state)
    effects, flags = effects_of(cfg, base, state.frame)
    kinds = _kinds(flags)
    deltas: dict[str, dict[str, NDArray]] = {}
    changes = []
    same_spectrum = {predictions.NO_CURRENT: base[predictions.NO_CURRENT]} if (
        predictions.NO_CURRENT in base) else {}
    held: dict[str, float] = {}
    for name, moved in modes(cfg, state, unc, seed, held, adcp_shapes).items():
        rows = []
        keep = same_spectrum if name in ("adcp", "bin_depth", "direction", "pairing") else None
        for s in moved:
            st, prim = (s.state, s.primary) if isinstance(s, ProfileMove) else (s, None)
            eff, fl = effects_of(cfg, _screen(cfg, st, keep, prim), st.frame)
            rows.append([eff[e] - effects[e] for e in EFFECTS])
            for k in sorted(_kinds(fl) ^ kinds):
                changes.append(f"{name}: {k}")
        arr = np.asarray(rows, dtype=float).reshape(len(rows), len(EFFECTS))
        if name in CENTRAL:
            # second-order delta method: Var ≈ f'²σ² + f''²σ⁴/2 from g(±σ) − g(0)
            plus, minus = arr[0::2], arr[1::2]
            arr = np.concatenate([0.5 * (plus - minus), (plus + minus) / np.sqrt(2.0)])
        deltas[name] = {e: arr[:, j] for j, e in enumerate(EFFECTS)}
    return Propagated(effects, deltas, "; ".join(dict.fromkeys(changes)), held)


def draw_inputs(state: SeaStateInput, unc: InputUncertainty, rng: np.random.Generator,
                inputs: tuple[str, ...] = INPUTS) -> SeaStateInput:
    """One parametric-bootstrap draw of a sea state's ``inputs``.

    Every band density times ``1 + scale (χ²_ν/ν − 1)``; every bin's current
    plus ``N(0, σ_b²)``; the bins' height, the depth and the direction moved by
    normal errors of their standard deviations; the pairing error ``N(0, 1)``
    times the current's change over the offset.  The normal values are drawn
    for every input, in this order, whether it is drawn or not (a draw's
    numbers do not depend on the selection).
    """
    s = unc.scale
    chi = rng.chisquare(unc.spectrum_dof) / unc.spectrum_dof
    noise = rng.standard_normal(state.z.size)
    zb, zh, zd, zp = rng.standard_normal(4)
    use = {k: (s if k in inputs else 0.0) for k in INPUTS}
    density = state.density * (1.0 + use["spectrum"] * (chi - 1.0))
    wdir = state.wave_dir_from + use["direction"] * unc.direction_deg * zd
    turn = (np.asarray(pairing.along_wave_component(state.u_east, state.u_north, wdir))
            - np.asarray(pairing.along_wave_component(state.u_east, state.u_north,
                                                      state.wave_dir_from)))
    u = (state.u + use["adcp"] * unc.velocity_std * noise + turn
         + use["pairing"] * unc.pairing_shift * zp)
    depth = None if state.depth is None else state.depth + use["depth"] * unc.depth_m * zh
    return replace(state, density=density, u=u, z=state.z - use["bin_depth"] * unc.bin_depth_m * zb,
                   depth=depth, wave_dir_from=wdir)


def bootstrap_effects(cfg: CampaignConfig, state: SeaStateInput, unc: InputUncertainty, draws: int,
                      seed: int, inputs: tuple[str, ...] = INPUTS) -> NDArray[np.float64]:
    """The :data:`EFFECTS` of ``draws`` parametric-bootstrap draws of ``inputs``, shape
    (draws, effects); draw ``b`` uses ``SeedSequence(seed, spawn_key=(b,))``."""
    out = np.empty((draws, len(EFFECTS)))
    for b in range(draws):
        rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(b,)))
        moved = draw_inputs(state, unc, rng, inputs)
        eff, _ = effects_of(cfg, _screen(cfg, moved), state.frame)
        out[b] = [eff[e] for e in EFFECTS]
    return out


def input_columns(prop: Propagated, values: dict[str, float]) -> dict[str, object]:
    """Per-sea-state columns of the primary row: ``<effect>_input_lo/_hi/_std``, the input
    that dominates each, and the validity flags the inputs can change.

    ``values`` are the row's own effects (the screening's), about which the
    intervals are centred: with no input noise they are the point itself.
    """
    out: dict[str, object] = {}
    for e in EFFECTS:
        var = prop.variance(e)
        sd = float(np.sqrt(var))
        v = float(values[e])
        q = prop.quantile(e)
        out[f"{e}_input_std"] = sd
        out[f"{e}_input_lo"] = v - q * sd
        out[f"{e}_input_hi"] = v + q * sd
        shares = {n: prop.variance(e, n) for n in INPUTS}
        out[f"{e}_input_dominant"] = max(shares, key=shares.get) if var > 0 else ""
    out["validity_input_changes"] = prop.validity_changes
    return out


@dataclass(frozen=True, eq=False)
class PropagateTask:
    """One sea state's input propagation: the campaign ``cfg``, the ``state`` (without its
    spreading and current vector), its input uncertainty ``unc`` and the ``seed`` of its draws."""

    cfg: CampaignConfig
    state: SeaStateInput
    unc: InputUncertainty
    seed: int


def _propagate_task(task: PropagateTask) -> Propagated:
    return propagate_sea_state(task.cfg, task.state, task.unc, task.seed,
                               adcp_shapes=task.cfg.uncertainty_adcp_shapes)


def sea_state_seed(seed: int, index: int) -> int:
    """Seed of sea state ``index``'s draws: ``SeedSequence(seed, spawn_key=(index, 28))``
    (apart from the ensembles' ``spawn_key=(index,)``)."""
    ss = np.random.SeedSequence(int(seed), spawn_key=(int(index), 28))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


def propagate(cfg: CampaignConfig, states: list[SeaStateInput], inputs: CampaignInputs, *,
              progress: bool = False, client: Any = None
              ) -> tuple[dict[int, Propagated], dict[int, dict]]:
    """Every sea state's propagation, and its input columns (values and sources).

    Returns ``({index: Propagated}, {index: InputUncertainty.columns()})``; one
    task per sea state through :func:`~estuarywaves.runtime.scaleout.map_tasks`.
    """
    uncs = [sea_state_uncertainty(cfg, s, inputs.spectra, inputs.adcp[s.adcp_file])
            for s in states]
    light = [replace(s, spreading=None, vector=None) for s in states]
    seeds = [sea_state_seed(cfg.seed, s.index) for s in states]
    tasks = [PropagateTask(cfg, s, u, k) for s, u, k in zip(light, uncs, seeds, strict=True)]
    out = map_tasks(_propagate_task, tasks,
                    workers=cfg.workers, scheduler=cfg.scheduler, label="input uncertainty",
                    progress=progress, client=client)
    return ({s.index: p for s, p in zip(states, out, strict=True)},
            {s.index: u.columns() for s, u in zip(states, uncs, strict=True)})
