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

from . import dispersion, second_order, simulate, spectra, theory
from .dispersion import CriticalLayerWarning
from .ensemble import StatisticsOptions, run_ensemble
from .profiles import Profile, uniform, weak_shear_delta_omega

__all__ = [
    "ROGUE_THRESHOLD",
    "SimulationSettings",
    "ProfileResult",
    "narrowband",
    "shear_diagnostics",
    "analyse_profile",
    "analyse_sea_state",
]

#: Rogue-wave criterion: crest height above this multiple of Hs.
ROGUE_THRESHOLD = 1.25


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
    """

    n_components: int = 128
    realisations: int = 100
    duration_peak_periods: float = 897.0
    steps_per_peak_period: float | None = None
    seed: int = 0
    workers: int = 1
    largest_n: tuple[int, ...] = (10, 100, 1000)

    def __post_init__(self) -> None:
        if self.n_components < 2:
            raise ValueError(f"n_components must be >= 2, got {self.n_components}")
        if self.realisations < 0:
            raise ValueError(f"realisations must be >= 0, got {self.realisations}")
        if not self.duration_peak_periods > 0:
            raise ValueError("duration_peak_periods must be > 0")
        if self.steps_per_peak_period is not None and not self.steps_per_peak_period > 0:
            raise ValueError("steps_per_peak_period must be > 0")


@dataclass
class ProfileResult:
    """Statistics of one sea state on one profile (all dimensionless).

    ``mc_*`` fields are NaN when no ensemble was run.
    """

    profile: str
    kp_shift: float
    steepness: float
    delta_max: float
    surface_shear: float
    a_plus_mm: float
    nb_skewness: float
    nb_rogue: float
    critical_pairs: int = 0
    critical_energy: float = 0.0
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

    @property
    def validity(self) -> str:
        """Validity flags: steepness, omitted critical-layer pairs, errors ("" if none).

        See :func:`estuarywaves.validity.validity_flags`.
        """
        from .validity import validity_flags

        return validity_flags(self)

    def as_row(self) -> dict[str, object]:
        """Scalar fields only (for tables)."""
        d = asdict(self)
        for key in ("crest_levels", "crest_exceedance", "largest_n", "largest_crest"):
            d.pop(key)
        return d


def narrowband(params: spectra.SpectralParameters, profile: Profile, g: float = 9.81):
    """Narrow-band skewness and rogue probability on ``profile``.

    ``A = A⁺(ω_m, ω_m)``; ``λ₃ = 6σA``;
    ``P(ζ_c > 1.25 Hs) = exp[−(sqrt(1 + 20 Aσ) − 1)² / (8 (Aσ)²)]``.

    Returns
    -------
    (A, λ₃, P)
    """
    a = second_order.narrowband_coefficient(params.omega_m, profile, g)
    lam = theory.narrowband_skewness(params.sigma, a)
    rogue = float(theory.crest_exceedance(np.array(ROGUE_THRESHOLD), a * params.sigma))
    return a, lam, rogue


def shear_diagnostics(
    params: spectra.SpectralParameters,
    band: tuple[float, float],
    profile: Profile,
    g: float = 9.81,
) -> dict[str, float]:
    """``k(ω_p)/k₀ − 1``, bulk steepness ``ε = k_p Hs/2`` (k_p on the profile),
    ``max |δ_ω|`` over the band (signed value), and ``U'(0)``."""
    wp = params.omega_peak
    kp = float(dispersion.wavenumber(np.array([wp]), profile, g)[0])
    om = np.linspace(band[0], band[1], 64)
    d = weak_shear_delta_omega(om, profile, g)
    i = int(np.argmax(np.abs(d)))
    return {
        "kp_shift": kp / (wp**2 / g) - 1.0,
        "steepness": 0.5 * kp * params.hs,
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
    band: tuple[float, float] | None = None,
    g: float = 9.81,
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
    """
    om, dens = spectra.check_density(omega, density)
    om, dens = resample(om, dens, 16 * settings.n_components)
    params = spectra.spectral_parameters(om, dens)
    band = band or (float(om[0]), float(om[-1]))
    diag = shear_diagnostics(params, band, profile, g)
    a_mm, lam_nb, rogue_nb = narrowband(params, profile, g)
    out = ProfileResult(
        profile=name,
        kp_shift=diag["kp_shift"],
        steepness=diag["steepness"],
        delta_max=diag["delta_max"],
        surface_shear=diag["surface_shear"],
        a_plus_mm=float(a_mm),
        nb_skewness=float(lam_nb),
        nb_rogue=float(rogue_nb),
    )
    if settings.realisations == 0:
        return out
    w, _, _ = simulate.equal_energy_components(om, dens, settings.n_components)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        a_plus, a_minus, info = second_order.kernels(w, profile, g, return_info=True)
    sea = simulate.sea_state(
        om, dens, profile, settings.n_components, g, kernels=(a_plus, a_minus),
        wavenumbers=info.k,
    )
    if info.n_critical:
        amp = np.sqrt(2.0 * sea.energy)
        share = second_order.critical_energy_fraction(info, amp)
        out.critical_pairs = info.n_critical
        out.critical_energy = share["difference"] + share["sum"]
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
    return out


def analyse_sea_state(
    omega: ArrayLike,
    density: ArrayLike,
    profiles: dict[str, Profile],
    settings: SimulationSettings,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
) -> list[ProfileResult]:
    """:func:`analyse_profile` for the shear-free reference and every profile.

    The shear-free reference (``U = 0``) is always first and named ``"no_shear"``.
    A profile on which the analysis is impossible (no wave mode along +x, a
    critical layer of the linear waves) gives a result whose numbers are NaN
    and whose ``error`` says why; it is not left out.
    """
    results = [analyse_profile(omega, density, uniform(), "no_shear", settings, band, g)]
    for name, prof in profiles.items():
        try:
            results.append(analyse_profile(omega, density, prof, name, settings, band, g))
        except ValueError as exc:
            results.append(
                ProfileResult(
                    profile=name, kp_shift=np.nan, steepness=np.nan, delta_max=np.nan,
                    surface_shear=float(prof.dU(np.array(0.0))), a_plus_mm=np.nan,
                    nb_skewness=np.nan, nb_rogue=np.nan, error=str(exc),
                )
            )
    return results
