"""One sea state with and without shear: narrow-band screening and Monte Carlo statistics.

A sea state is a measured frequency spectrum and the current profile(s) it met.
For each profile (the shear-free reference ``U = 0`` and every surface
continuation of the measured profile) this module computes, on the same
random components:

* shear diagnostics: ``k(ω_p)/k₀(ω_p) − 1``, the largest ``|δ_ω(ω)|`` over the
  spectrum's band, ``U'(0)``;
* the narrow-band theory: ``A⁺(ω_m, ω_m)``, skewness ``λ₃ = 6 σ A⁺`` and
  ``P(ζ_c > 1.25 Hs)`` from the shear-modified Tayfun distribution;
* optionally a Monte Carlo ensemble of second-order records: skewness with its
  standard error, rogue-wave probability with a binomial confidence interval,
  crest exceedance and the expected largest crest among N waves.

The ensemble of every profile uses the same seed, so its realisations share
amplitudes and phases (common random numbers): differences between profiles
are not blurred by sampling noise in the linear field.

Units are those of the inputs: frequencies in rad/s, densities in m²·s, depths
in m, currents in m/s, ``g = 9.81``.  The simulation is dimensional, which is
the same as simulating the spectrum nondimensionalised by its own peak
frequency (length ``g/ω_p²``, time ``1/ω_p``): every reported statistic is
dimensionless.  Durations and time steps are given in peak periods.
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

import estuarywaves.theory as theory
from estuarywaves.campaign import exact_statistics
from estuarywaves.fielddata.frames import earth_fixed
from estuarywaves.physics import dispersion, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile, uniform, weak_shear_delta_omega
from estuarywaves.physics.still_water import steepness
from estuarywaves.seas import random_sea, spectra
from estuarywaves.seas.ensemble import StatisticsOptions, run_ensemble
from estuarywaves.seas.record_statistics import ROGUE_THRESHOLD
from estuarywaves.theory import critical_omission

__all__ = [
    "DEEP_SUFFIX",
    "SimulationSettings",
    "ProfileResult",
    "narrowband",
    "forristall_rogue",
    "shear_summary",
    "analyse_profile",
    "analyse_or_report",
    "sea_state_jobs",
    "analyse_job",
    "analyse_sea_state",
]

#: Suffix of the deep-water reference results of a finite-depth sea state.
DEEP_SUFFIX = "@deep"


@dataclass(frozen=True)
class SimulationSettings:
    """Monte Carlo settings of one sea state.

    Attributes
    ----------
    n_components : int
        Random-sea components (equal-energy bins).
    realisations : int
        Records per profile; 0 skips the Monte Carlo ensemble.
    duration_peak_periods : float
        Record length in peak periods (the paper: 5638/(2π) ≈ 897).
    steps_per_peak_period : float or None
        Time step ``T_p / steps``.  None (default): 8 samples per period of the
        highest sum frequency ``2 ω_max`` of the components.
    seed : int
        Ensemble seed (shared by all profiles of the sea state).
    workers : int
        Processes for the ensemble (1: in this process).
    largest_n : tuple of int
        N of the expected-largest-crest estimate.
    exact_tails : bool
        Compute the exact second-order statistics of every prediction
        (:mod:`estuarywaves.campaign.exact_statistics`): its kernels on
        ``exact_components`` components, then the exact crest tails, rogue
        probability, largest crest and leading-order skewness.
    exact_components : int
        Components of the exact statistics (the kernels' cost grows as their
        square; the shear effect on the rogue probability is converged in
        them long before the probability itself, docs/rogue_probability.md).
    exact_sensitivity : bool
        Also the exact rogue probability with the spectrum cut at 3 and 4 peak
        frequencies and on twice the components
        (:func:`exact_sensitivity`).
    reference_samples : int
        Draws of the unbiased line-sampling reference of the exact rogue
        probability (:func:`estuarywaves.theory.line_sampling`, the seed of
        the ensemble); 0 (default): none.
    exact_levels : tuple of float
        Crest levels of the exact tails, in Hs
        (:func:`estuarywaves.campaign.exact_statistics.tail_columns`).
    narrowband : bool
        Compute the narrow-band references (default).  ``False``, for a
        prediction that needs only its exact statistics, leaves ``a_plus_mm``,
        ``a_minus_mm``, ``nb_skewness`` and ``nb_rogue`` NaN and the Stokes-ratio
        check undone (``valid`` False, the note says so).
    """

    n_components: int = 128
    realisations: int = 100
    duration_peak_periods: float = 897.0
    steps_per_peak_period: float | None = None
    seed: int = 0
    workers: int = 1
    largest_n: tuple[int, ...] = (10, 100, 1000)
    exact_tails: bool = True
    exact_components: int = 32
    exact_sensitivity: bool = False
    reference_samples: int = 0
    exact_levels: tuple[float, ...] = exact_statistics.EXACT_LEVELS
    narrowband: bool = True

    def __post_init__(self) -> None:
        if self.n_components < 2:
            raise ValueError(f"n_components must be >= 2, got {self.n_components}")
        if self.exact_components < 2:
            raise ValueError(f"exact_components must be >= 2, got {self.exact_components}")
        if self.reference_samples < 0 or self.reference_samples == 1:
            raise ValueError(f"reference_samples must be 0 or >= 2, got {self.reference_samples}")
        if self.realisations < 0:
            raise ValueError(f"realisations must be >= 0, got {self.realisations}")
        if not self.duration_peak_periods > 0:
            raise ValueError("duration_peak_periods must be > 0")
        if self.steps_per_peak_period is not None and not self.steps_per_peak_period > 0:
            raise ValueError("steps_per_peak_period must be > 0")


@dataclass
class ProfileResult:
    """Statistics of one sea state on one profile (all dimensionless).

    ``mc_*`` fields are NaN when no ensemble was run.  ``depth`` is the water
    depth in m (NaN: deep water), ``kp_h`` the peak wavenumber times depth
    (``inf`` in deep water), ``a_minus_mm`` the group set-down coefficient
    ``A⁻₀(ω_m)`` (1/m, 0 in deep water without current).  ``ursell``
    (``Hs/(k_m² h³)``), ``stokes_ratio`` (``A⁺(ω_m, ω_m) Hs/2``), ``valid`` and
    ``validity_note`` are the second-order validity diagnostics of
    :func:`estuarywaves.theory.validity.second_order_validity` for the spectral-mean
    wave on this profile; ``forristall_rogue`` is the shear-free
    ``P(ζ_c > 1.25 Hs)`` of Forristall's (2000) long-crested distribution
    (on the ``no_shear`` rows only; NaN elsewhere).
    ``omission_*``: the
    estimated effect of the kernel entries omitted at critical layers
    (:func:`estuarywaves.theory.critical_omission.omission_effect`) on the skewness
    and on ``P(ζ_c > 1.25 Hs)``, estimate and bracket; 0 without critical
    pairs, NaN when no kernels were computed (no ensemble).
    ``omission_flag``: the bracket's largest ``|effect|`` exceeds the Monte
    Carlo error (the skewness standard error, or half the width of the rogue
    probability's confidence interval).
    ``frame`` (``"earth"``/``"surface"``), ``surface_current_along`` (m/s,
    ``U(0)`` along the mean wave direction), ``doppler_peak``
    (``k_p U(0)/ω_p``), ``tp_intrinsic`` and ``tp_absolute`` (s) and
    ``blocked_share``: the frame of the spectrum and its mapping to the
    engine's frame (:mod:`estuarywaves.campaign.predictions`; empty / NaN
    outside a campaign).
    ``exact_*``: the exact second-order statistics of the prediction
    (:mod:`estuarywaves.campaign.exact_statistics`; NaN / empty when not
    computed).  ``mc_rogue_exact`` is the exact ``P(ζ_c > 1.25 Hs)`` of the
    ensemble's own components and kernels, and ``mc_rogue_z`` the z-score of
    the Monte Carlo count against it.  ``exact_rogue_cut3``, ``_cut4`` and
    ``_double_n``: the exact rogue probability with the spectrum cut at 3 and 4
    peak frequencies and on twice the components (:func:`exact_sensitivity`;
    NaN when not asked); ``exact_rogue_reference`` and ``_se``: its unbiased
    line-sampling estimate and standard error (NaN when not asked).
    """

    profile: str
    kp_shift: float
    steepness: float
    delta_max: float
    surface_shear: float
    a_plus_mm: float
    nb_skewness: float
    nb_rogue: float
    depth: float = np.nan
    kp_h: float = np.inf
    a_minus_mm: float = 0.0
    ursell: float = 0.0
    stokes_ratio: float = np.nan
    valid: bool = True
    validity_note: str = ""
    forristall_rogue: float = np.nan
    critical_pairs: int = 0
    critical_energy: float = 0.0
    resonant_pairs: int = 0
    resonant_energy: float = 0.0
    omission_skewness: float = np.nan
    omission_skewness_lo: float = np.nan
    omission_skewness_hi: float = np.nan
    omission_rogue: float = np.nan
    omission_rogue_lo: float = np.nan
    omission_rogue_hi: float = np.nan
    omission_flag: bool = False
    mc_skewness: float = np.nan
    mc_skewness_se: float = np.nan
    mc_kurtosis: float = np.nan
    mc_rogue: float = np.nan
    mc_rogue_lo: float = np.nan
    mc_rogue_hi: float = np.nan
    mc_crests: int = 0
    mc_rogue_count: int = 0
    mc_realisations: int = 0
    crest_levels: list[float] = field(default_factory=list)
    crest_exceedance: list[float] = field(default_factory=list)
    largest_n: list[int] = field(default_factory=list)
    largest_crest: list[float] = field(default_factory=list)
    error: str = ""
    frame: str = ""
    surface_current_along: float = np.nan
    doppler_peak: float = np.nan
    tp_intrinsic: float = np.nan
    tp_absolute: float = np.nan
    blocked_share: float = 0.0
    exact_skewness: float = np.nan
    exact_rogue: float = np.nan
    exact_largest_crest_1000: float = np.nan
    exact_components: int = 0
    exact_nonlinearity: float = np.nan
    exact_cutoff_hz: float = np.nan
    exact_crest_levels: list[float] = field(default_factory=list)
    exact_crest: list[float] = field(default_factory=list)
    exact_largest_crest: list[float] = field(default_factory=list)
    mc_rogue_exact: float = np.nan
    mc_rogue_z: float = np.nan
    exact_rogue_cut3: float = np.nan
    exact_rogue_cut4: float = np.nan
    exact_rogue_double_n: float = np.nan
    exact_rogue_reference: float = np.nan
    exact_rogue_reference_se: float = np.nan

    @property
    def validity(self) -> str:
        """Validity flags: steepness, omitted critical-layer pairs, errors ("" if none).

        See :func:`estuarywaves.theory.validity.validity_flags`.
        """
        from estuarywaves.theory.validity import validity_flags

        return validity_flags(self)

    def as_row(self) -> dict[str, object]:
        """Scalar fields only (for tables)."""
        d = asdict(self)
        for key in ("crest_levels", "crest_exceedance", "largest_n", "largest_crest",
                    "exact_crest_levels", "exact_crest", "exact_largest_crest"):
            d.pop(key)
        return d


def narrowband(
    params: spectra.SpectralParameters,
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    interpolant: dispersion.InterpolatedDispersion | None = None,
) -> tuple[float, float, float, float]:
    """Narrow-band skewness and rogue probability on ``profile``.

    ``A = A⁺(ω_m, ω_m)``, ``A⁻₀ = lim A⁻(ω_m ± δ)`` (the group set-down, 0 in
    deep water without current); ``λ₃ = 6σ(A + A⁻₀)``; ``P(ζ_c > 1.25 Hs)``
    from :func:`estuarywaves.theory.crest_exceedance` with both terms (in deep
    water ``exp[−(sqrt(1 + 20 Aσ) − 1)² / (8 (Aσ)²)]``).

    ``interpolant`` (:class:`~estuarywaves.physics.dispersion.InterpolatedDispersion`,
    optional) gives the wavenumbers where it covers them.

    Returns
    -------
    (A, A⁻₀, λ₃, P)
    """
    if depth is None:
        a, a0 = second_order.narrowband_coefficient(params.omega_m, profile, g,
                                                    interpolant=interpolant), 0.0
    else:
        a, a0 = second_order.narrowband_coefficients(params.omega_m, profile, g, depth,
                                                     interpolant=interpolant)
    lam = theory.narrowband_skewness(params.sigma, a + a0)
    rogue = float(theory.crest_exceedance(np.array(ROGUE_THRESHOLD), a * params.sigma,
                                          a0 * params.sigma))
    return a, a0, lam, rogue


def forristall_rogue(
    params: spectra.SpectralParameters, g: float = 9.81, depth: float | None = None
) -> float:
    """Shear-free ``P(ζ_c > 1.25 Hs)`` of Forristall's (2000) long-crested Weibull fit.

    Steepness ``S₁ = 2π Hs/(g T₁²)`` and Ursell number ``Hs/(k₁² h³)`` at the
    mean period ``T₁ = 2π/ω_m`` (:func:`estuarywaves.theory.forristall.forristall_parameters`).
    """
    fp = theory.forristall_parameters(params.hs, 2.0 * np.pi / params.omega_m, depth, g)
    return theory.forristall_rogue_probability(fp.steepness, fp.ursell,
                                               threshold=ROGUE_THRESHOLD)


def shear_summary(
    params: spectra.SpectralParameters,
    band: tuple[float, float],
    profile: Profile,
    g: float = 9.81,
    depth: float | None = None,
    interpolant: dispersion.InterpolatedDispersion | None = None,
) -> dict[str, float]:
    """``k(ω_p)/k₀ − 1`` (``k₀`` without current on the same depth), bulk
    steepness ``ε = k_p Hs/2`` (k_p on the profile), ``k_p h``, ``max |δ_ω|``
    over the band (signed value, on the same depth), and
    ``U'(0)``; ``km`` is ``k(ω_m)`` on the profile (from ``interpolant`` where it
    covers both frequencies, else solved)."""
    wp = params.omega_peak
    both = np.array([wp, params.omega_m])
    if interpolant is not None and interpolant.covers(both):
        kp, km = (float(x) for x in interpolant(both))
    else:
        kp, km = (float(x) for x in dispersion.wavenumber(both, profile, g, depth))
    k0 = float(dispersion.no_current_wavenumber(np.array([wp]), g, depth)[0])
    om = np.linspace(band[0], band[1], 64)
    d = weak_shear_delta_omega(om, profile, g, depth)
    i = int(np.argmax(np.abs(d)))
    return {
        "kp_shift": kp / k0 - 1.0,
        "steepness": steepness(kp, params.hs),
        "kp_h": np.inf if depth is None else kp * float(depth),
        "km": km,
        "delta_max": float(d[i]),
        "surface_shear": float(profile.dU(np.array(0.0))),
    }


def _ensemble_stats(res) -> dict[str, object]:
    nl = res.nonlinear
    mom = nl.moments
    levels = np.linspace(0.0, 1.6, 33)
    edges = nl.crests.edges
    counts = nl.crests.counts
    # exceedance at the histogram edges (exact there); sample the requested levels
    exc_edges = 1.0 - np.concatenate([[0.0], np.cumsum(counts)]) / max(counts.sum(), 1)
    exc = np.interp(levels, edges, exc_edges)
    largest_n, largest = [], []
    if nl.largest is not None:
        largest_n = [int(n) for n in nl.largest["n"]]
        largest = [float(v) for v in nl.largest["mean"]]
    p, lo, hi = nl.rogue
    return {
        "mc_skewness": float(mom["skewness"]),
        "mc_skewness_se": float(mom["skewness_se"]),
        "mc_kurtosis": float(mom["kurtosis"]),
        "mc_rogue": float(p),
        "mc_rogue_lo": float(lo),
        "mc_rogue_hi": float(hi),
        "mc_crests": int(nl.n_crests),
        "mc_rogue_count": int(nl.n_rogue),
        "mc_realisations": int(res.n_realisations),
        "crest_levels": [float(x) for x in levels],
        "crest_exceedance": [float(x) for x in exc],
        "largest_n": largest_n,
        "largest_crest": largest,
    }


def resample(omega: NDArray, density: NDArray, points: int) -> tuple[NDArray, NDArray]:
    """Piecewise-linear ``S(ω)`` on a grid of about ``points`` levels plus the original ones.

    Keeping the original frequencies makes every trapezoidal moment of the
    resampled spectrum equal to that of the input for ``m₀`` (and close for the
    others): measured spectra have too few bins for equal-energy discretisation.
    """
    if omega.size >= points:
        return omega, density
    fine = np.union1d(np.linspace(omega[0], omega[-1], points), omega)
    return fine, np.interp(fine, omega, density)


def analyse_profile(
    omega: ArrayLike,
    density: ArrayLike,
    profile: Profile,
    name: str,
    settings: SimulationSettings,
    *,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    surface_current: float = 0.0,
    interpolant: dispersion.InterpolatedDispersion | None = None,
) -> ProfileResult:
    """Narrow-band and Monte Carlo statistics of a spectrum on one profile.

    Parameters
    ----------
    omega, density : array_like, shape (n,)
        ``S(ω)`` in m²·s on rad/s.
    profile : Profile
        Surface-frame current along the waves.
    name : str
        Label of the profile in the results.
    settings : SimulationSettings
    band : (float, float), optional
        Frequency band (rad/s) of the δ diagnostic (default: the spectrum's).
    g : float
    depth : float or None
        Water depth, m (``None``: deep water).
    surface_current : float
        ``U(0)`` along the waves, m/s, of a sensor fixed in the Earth frame (a
        moored buoy): the Monte Carlo records are then sampled at a point fixed
        in the Earth frame, every component at its absolute frequency
        ``ω_a = ω + k U(0)`` and every bound pair at ``ω_a,i ± ω_a,j``, with the
        kernels of the intrinsic frequencies (the bound waves' amplitudes do not
        depend on the frame).  0 (default): a point moving with the surface
        current (the paper's records; a drifter).  The narrow-band values are
        one-point statistics, the same in both frames.
    interpolant : InterpolatedDispersion, optional
        ``k(ω)`` of the spectrum's mapping
        (:class:`~estuarywaves.physics.dispersion.InterpolatedDispersion`, to 1e-12 of the
        dispersion solve): the narrow-band wavenumbers where it covers them.
    """
    om, dens = spectra.check_density(omega, density)
    om, dens = resample(om, dens, 16 * settings.n_components)
    params = spectra.spectral_parameters(om, dens)
    band = band or (float(om[0]), float(om[-1]))
    diag = shear_summary(params, band, profile, g, depth, interpolant)
    if settings.narrowband:
        a_mm, a0_mm, lam_nb, rogue_nb = narrowband(params, profile, g, depth, interpolant)
    else:
        a_mm = a0_mm = lam_nb = rogue_nb = np.nan
    out = ProfileResult(
        profile=name,
        kp_shift=diag["kp_shift"],
        steepness=diag["steepness"],
        delta_max=diag["delta_max"],
        surface_shear=diag["surface_shear"],
        a_plus_mm=float(a_mm),
        nb_skewness=float(lam_nb),
        nb_rogue=float(rogue_nb),
        depth=np.nan if depth is None else float(depth),
        kp_h=diag["kp_h"],
        a_minus_mm=float(a0_mm),
    )
    validity = theory.second_order_validity(params.hs, diag["km"], a_mm, depth)
    out.ursell = validity.ursell
    out.stokes_ratio = validity.stokes_ratio
    reasons = list(validity.reasons)
    if not settings.narrowband:
        reasons = ["narrow-band references not computed (no Stokes-ratio check)"]
    elif not (np.isfinite(a_mm) and np.isfinite(a0_mm)):
        reasons.insert(0, "narrow-band coefficients undefined: a bound component of the "
                          "spectral-mean wave meets a critical layer or the free-wave resonance")
    out.valid = bool(validity.valid) and not reasons
    out.validity_note = "; ".join(reasons)
    ensemble = settings.realisations > 0
    sea = info = None
    if ensemble:
        sea, info = prediction_sea(om, dens, profile, settings.n_components, g, depth,
                                   surface_current)
    if settings.exact_tails:
        exact_sea = sea
        if not ensemble or settings.exact_components != settings.n_components:
            exact_sea, _ = prediction_sea(om, dens, profile, settings.exact_components, g, depth,
                                          surface_current, interpolant=interpolant,
                                          n_steps=exact_statistics.EXACT_PAIR_STEPS)
        largest_n = settings.largest_n if ensemble else ()  # beside the ensemble's own
        for key, value in exact_statistics.tail_columns(exact_sea, largest_n,
                                                        settings.exact_levels).items():
            setattr(out, key, value)
        if settings.exact_sensitivity:
            exact_sensitivity(out, om, dens, profile, settings, g=g, depth=depth,
                              surface_current=surface_current, omega_peak=params.omega_peak)
        if settings.reference_samples:
            ref = theory.line_sampling([theory.sea_quadratic_form(exact_sea)], [ROGUE_THRESHOLD],
                                       samples=settings.reference_samples, seed=settings.seed)
            out.exact_rogue_reference = float(ref.crest[0, 0])
            out.exact_rogue_reference_se = ref.crest_se(0, 0)
        if out.exact_nonlinearity > theory.NONLINEARITY_LIMIT:
            note = (f"exact tails: nonlinearity max|lambda| = {out.exact_nonlinearity:.2f} "
                    f"exceeds {theory.NONLINEARITY_LIMIT}, where the saddlepoint's error "
                    f"exceeds {theory.RATE_ERROR_BOUND:.1%}")
            out.validity_note = "; ".join(x for x in (out.validity_note, note) if x)
    if not ensemble:
        return out
    return ensemble_statistics(out, sea, info, params, settings)


def exact_sensitivity(
    out: ProfileResult, omega: NDArray, density: NDArray, profile: Profile,
    settings: SimulationSettings, *, g: float, depth: float | None, surface_current: float,
    omega_peak: float,
) -> None:
    """How the exact rogue probability moves with the spectrum's cut-off and with ``N``.

    ``exact_rogue_cut3`` and ``exact_rogue_cut4``: the spectrum cut at 3 and 4
    times the peak frequency (NaN where it already ends below), on
    ``exact_components`` components; ``exact_rogue_double_n``: the whole
    spectrum on twice the components.  Each in units of its own ``Hs = 4 sqrt(m₀)``
    (the convention of every crest statistic), so that the columns show what
    the bound waves of the high-frequency tail add, not the tail's linear
    variance.
    """
    n = settings.exact_components
    for name, cut, comps in (("exact_rogue_cut3", 3.0, n), ("exact_rogue_cut4", 4.0, n),
                             ("exact_rogue_double_n", None, 2 * n)):
        om, dens = omega, density
        if cut is not None:
            if cut * omega_peak >= om[-1]:
                continue
            keep = om <= cut * omega_peak
            om, dens = om[keep], dens[keep]
        sea, _ = prediction_sea(om, dens, profile, comps, g, depth, surface_current,
                                n_steps=exact_statistics.EXACT_PAIR_STEPS)
        setattr(out, name, float(theory.second_order_tails(sea, [ROGUE_THRESHOLD],
                                                           hs=sea.hs).crest[0]))


def prediction_sea(
    omega: NDArray, density: NDArray, profile: Profile, n_components: int, g: float,
    depth: float | None, surface_current: float = 0.0, *,
    interpolant: dispersion.InterpolatedDispersion | None = None,
    n_steps: int = second_order.PAIR_STEPS,
) -> tuple[random_sea.SeaState, second_order.KernelInfo]:
    """The long-crested sea state of a prediction on ``n_components`` components, and its
    kernels' :class:`~estuarywaves.physics.second_order.KernelInfo`.

    Kernels with critical-layer entries omitted (counted in the info); recorded at
    a point fixed in the Earth frame when ``surface_current`` is not 0
    (:func:`~estuarywaves.fielddata.frames.earth_fixed`).  ``interpolant``: ``k(ω)``
    of the spectrum's mapping, the components' wavenumbers where it covers them;
    ``n_steps``: RK4 steps of the kernels' pair grid on a curved profile.
    """
    w, _, _ = random_sea.equal_energy_components(omega, density, n_components)
    known = (interpolant(w) if interpolant is not None and interpolant.covers(w) else None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        a_plus, a_minus, info = second_order.kernels(w, profile, g, depth, return_info=True,
                                                     estimate_error=False, wavenumbers=known,
                                                     n_steps=n_steps)
        sea = random_sea.sea_state(omega, density, profile, n_components, g, depth,
                                   kernels=(a_plus, a_minus), wavenumbers=info.k)
    if surface_current:
        sea = earth_fixed(sea, np.asarray(info.k) * float(surface_current))
    return sea, info


def ensemble_statistics(
    out: ProfileResult,
    sea: random_sea.SeaState,
    info: second_order.KernelInfo,
    params: spectra.SpectralParameters,
    settings: SimulationSettings,
) -> ProfileResult:
    """Fill ``out`` with the Monte Carlo statistics of ``sea`` and the effect of its omissions.

    The omitted critical and resonant pairs of ``info`` are counted, with their
    share of the pair energy and their estimated effect on skewness and crest
    exceedance (:func:`estuarywaves.theory.critical_omission.omission_effect`); then
    the ensemble runs (``settings``: realisations, record length, time step,
    seed, workers), and ``omission_flag`` says whether that effect exceeds the
    Monte Carlo error.
    """
    a_plus, a_minus = sea.a_plus, sea.a_minus
    amp = np.sqrt(2.0 * sea.energy)
    effect = critical_omission.omission_effect(a_plus, a_minus, info, amp, level=ROGUE_THRESHOLD)
    if info.n_critical or info.n_resonant:
        share = second_order.critical_energy_fraction(info, amp)
        out.critical_pairs = info.n_critical
        out.critical_energy = share["difference"] + share["sum"]
        out.resonant_pairs = info.n_resonant
        out.resonant_energy = share["resonant_difference"]
    out.omission_skewness = effect.skewness_effect
    out.omission_skewness_lo = effect.skewness_effect_lo
    out.omission_skewness_hi = effect.skewness_effect_hi
    out.omission_rogue = effect.exceedance_effect
    out.omission_rogue_lo = effect.exceedance_effect_lo
    out.omission_rogue_hi = effect.exceedance_effect_hi
    tp = 2.0 * np.pi / params.omega_peak
    duration = settings.duration_peak_periods * tp
    if settings.steps_per_peak_period is None:
        dt = 2.0 * np.pi / (2.0 * float(sea.omega.max())) / 8.0
    else:
        dt = tp / settings.steps_per_peak_period
    opts = StatisticsOptions(largest_n=settings.largest_n)
    res = run_ensemble(
        sea, settings.realisations, duration, dt, settings.seed,
        workers=settings.workers, options=opts,
    )
    for key, value in _ensemble_stats(res).items():
        setattr(out, key, value)
    if settings.exact_tails:
        exact_check(out, sea, settings)
    half_ci = 0.5 * (out.mc_rogue_hi - out.mc_rogue_lo)
    out.omission_flag = bool(
        effect.n_pairs > 0
        and (effect.skewness_bound > out.mc_skewness_se or effect.exceedance_bound > half_ci)
    )
    return out


def exact_check(out: ProfileResult, sea: random_sea.SeaState, settings: SimulationSettings) -> None:
    """The exact rogue probability of the ensemble's own sea and the count's z-score.

    A prediction without exact statistics yet (a short-crested one, which has
    no screening) takes them from this sea.
    """
    if not out.exact_components:
        for key, value in exact_statistics.tail_columns(sea).items():
            setattr(out, key, value)
    if out.exact_components == sea.n_components:
        p = out.exact_rogue
    else:
        p = theory.second_order_tails(sea, [ROGUE_THRESHOLD], hs=sea.hs).crest[0]
    out.mc_rogue_exact = float(p)
    out.mc_rogue_z = exact_statistics.count_z_score(out.mc_rogue_count, out.mc_crests, p)


def analyse_or_report(
    omega: ArrayLike,
    density: ArrayLike,
    profile: Profile,
    name: str,
    settings: SimulationSettings,
    *,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    surface_current: float = 0.0,
    interpolant: dispersion.InterpolatedDispersion | None = None,
) -> ProfileResult:
    """:func:`analyse_profile`, or, where the analysis is impossible (``ValueError``: no
    wave mode along +x, a critical layer of the linear waves), a result whose numbers
    are NaN and whose ``error`` says why."""
    try:
        return analyse_profile(omega, density, profile, name, settings, band=band, g=g,
                               depth=depth, surface_current=surface_current,
                               interpolant=interpolant)
    except ValueError as exc:
        return ProfileResult(
            profile=name, kp_shift=np.nan, steepness=np.nan, delta_max=np.nan,
            surface_shear=float(profile.dU(np.array(0.0))), a_plus_mm=np.nan,
            nb_skewness=np.nan, nb_rogue=np.nan,
            depth=np.nan if depth is None else float(depth), error=str(exc),
        )


def sea_state_jobs(
    profiles: dict[str, Profile],
    depth: float | None = None,
    deep_reference: tuple[str, ...] = (),
) -> list[tuple[str, Profile, float | None]]:
    """The ``(name, profile, depth)`` analyses of a sea state, shear-free reference first.

    ``"no_shear"`` (``U = 0``) and every profile on ``depth``; on finite depth,
    the profiles named in ``deep_reference`` again in deep water, named
    ``"<name>" + DEEP_SUFFIX``.
    """
    jobs: list[tuple[str, Profile, float | None]] = [("no_shear", uniform(), depth)]
    jobs += [(name, prof, depth) for name, prof in profiles.items()]
    if depth is not None:
        known = {"no_shear": uniform(), **profiles}
        for name in deep_reference:
            if name not in known:
                raise ValueError(
                    f"deep_reference: unknown profile {name!r}; expected one of {sorted(known)}"
                )
            jobs.append((name + DEEP_SUFFIX, known[name], None))
    return jobs


def analyse_job(
    omega: ArrayLike,
    density: ArrayLike,
    name: str,
    profile: Profile,
    settings: SimulationSettings,
    *,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    surface_current: float = 0.0,
    interpolant: dispersion.InterpolatedDispersion | None = None,
) -> ProfileResult:
    """One analysis of :func:`sea_state_jobs` (``surface_current``: :func:`analyse_profile`).

    The shear-free reference (``no_shear``, also in deep water) must succeed
    and carries Forristall's shear-free crest reference
    (:func:`forristall_rogue`); any other profile goes through
    :func:`analyse_or_report`.
    """
    if name.split(DEEP_SUFFIX)[0] in ("no_shear", "no_current"):
        res = analyse_profile(omega, density, profile, name, settings, band=band, g=g,
                              depth=depth, surface_current=surface_current,
                              interpolant=interpolant)
        params = spectra.spectral_parameters(*spectra.check_density(omega, density))
        res.forristall_rogue = forristall_rogue(params, g, depth)
        return res
    return analyse_or_report(omega, density, profile, name, settings, band=band, g=g,
                             depth=depth, surface_current=surface_current,
                             interpolant=interpolant)


def analyse_sea_state(
    omega: ArrayLike,
    density: ArrayLike,
    profiles: dict[str, Profile],
    settings: SimulationSettings,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    deep_reference: tuple[str, ...] = (),
) -> list[ProfileResult]:
    """:func:`analyse_profile` for the shear-free reference and every profile.

    The shear-free reference (``U = 0``) is always first and named ``"no_shear"``.
    A profile on which the analysis is impossible (no wave mode along +x, a
    critical layer of the linear waves) gives a result whose numbers are NaN
    and whose ``error`` says why (:func:`analyse_or_report`); it is not left
    out.  Each profile's result depends only on its own inputs and the seed,
    so the profiles may as well be analysed in separate tasks
    (:func:`sea_state_jobs`, :func:`analyse_job`).

    On finite depth, ``deep_reference`` names profiles (``"no_shear"`` or keys
    of ``profiles``) that are also analysed in deep water, as
    ``"<name>" + DEEP_SUFFIX``: what the deep-water assumption would have
    predicted for the same sea state, on the same random components.
    """
    return [
        analyse_job(omega, density, name, prof, settings, band=band, g=g, depth=h)
        for name, prof, h in sea_state_jobs(profiles, depth, deep_reference)
    ]
