r"""Short-crested statistics of a sea state: its directional spread on a vector current.

The long-crested analysis (:mod:`estuarywaves.campaign.shear_effect`) sends every
component towards the mean direction on the current component along it.  Here
the components keep the measured directional distribution ``D(θ; ω)``
(:mod:`estuarywaves.seas.spreading`), sampled on equal-probability direction bins
(:func:`estuarywaves.seas.directional_sampling.directional_components`, method
``"grid"``: fixed directions, so the kernels are computed once per sea state),
and the current is the full horizontal vector (the frame is the engine's:
``+x`` east, ``+y`` north, θ counter-clockwise from east, towards which the
waves travel).  The kernels are
:func:`estuarywaves.physics.second_order.directional_kernels`.

References beside the Monte Carlo values:

* narrow-band: ``λ₃ = 6σ wᵀ(A⁺ + A⁻)w`` over directions at the mean frequency
  (:func:`estuarywaves.theory.narrow_band.narrowband_skewness_spread`), with the weights
  ``w`` of ``D(θ; ω_m)`` and the collinear ``A⁺(ω_m, ω_m) + A⁻₀`` on the
  diagonal.  On a sheared current the steady difference components of two
  directions (equal frequency) have a critical level at the surface and are
  left out (counted in ``critical_pairs`` of the narrow-band row note);
* Forristall (2000), short-crested (``"3d"``) Weibull fit, shear-free.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import estuarywaves.theory as theory
from estuarywaves.campaign.shear_effect import (
    ROGUE_THRESHOLD,
    ProfileResult,
    SimulationSettings,
    analyse_or_report,
    earth_fixed,
    ensemble_statistics,
    resample,
)
from estuarywaves.physics import second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile, VectorProfile, as_vector
from estuarywaves.seas import spectra
from estuarywaves.seas.directional_sampling import directional_components
from estuarywaves.seas.random_sea import SeaState

__all__ = ["SPREAD_SUFFIX", "SeaStateSpread", "analyse_short_crested", "narrowband_spread"]

#: Suffix of the short-crested results of a sea state.
SPREAD_SUFFIX = "~spread"

#: Directions of the narrow-band reference's quadrature.
NARROWBAND_DIRECTIONS = 24


@dataclass(frozen=True)
class SeaStateSpread:
    """The directional distribution of one sea state, engine convention.

    Attributes
    ----------
    omega : ndarray, shape (nω,)
        Angular frequencies of the rows of ``density``, rad/s, increasing.
    theta : ndarray, shape (nθ,)
        Directions of travel, radians counter-clockwise from east, uniform on ``[0, 2π)``.
    density : ndarray, shape (nω, nθ)
        ``D(θ; ω)``, 1/rad, ``∫ D dθ = 1`` on every row.
    theta_mean : float
        Energy-weighted mean direction of travel of the spectrum, radians.
    source : str
        Where ``D`` comes from (e.g. ``"mem from a1..b2"``, ``"cos-2s, s = 10 (assumed)"``).
    directions : int
        Components per frequency bin of the Monte Carlo sea.
    """

    omega: NDArray[np.float64]
    theta: NDArray[np.float64]
    density: NDArray[np.float64]
    theta_mean: float
    source: str = ""
    directions: int = 8

    def at(self, omega: float) -> NDArray[np.float64]:
        """``D(θ; ω)`` on ``theta`` at one frequency (linear interpolation between rows)."""
        i = np.interp(omega, self.omega, np.arange(self.omega.size))
        lo = int(np.clip(np.floor(i), 0, self.omega.size - 1))
        hi = min(lo + 1, self.omega.size - 1)
        f = i - lo
        return (1.0 - f) * self.density[lo] + f * self.density[hi]


def _kernels(omega, theta, profile, g, depth, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        return second_order.directional_kernels(omega, theta, profile, g, depth,
                                                return_info=True, **kw)


def narrowband_spread(
    params: spectra.SpectralParameters,
    spreading: SeaStateSpread,
    profile: Profile | VectorProfile,
    g: float = 9.81,
    depth: float | None = None,
) -> tuple[float, int]:
    """Narrow-band skewness of the spread sea and the number of pairs it leaves out.

    Directions are ``NARROWBAND_DIRECTIONS`` uniform bins weighted by
    ``D(θ; ω_m)``, all at ``ω_m``; ``A⁺ + A⁻`` between them from the directional
    kernels.  On the diagonal, ``A⁺_ii`` is the Stokes coefficient along ``θ_i``
    and ``A⁻`` takes its limit between two directions ``10⁻³`` rad apart (at
    equal frequency the difference component is steady; in deep water without
    current the limit is 0, on finite depth ``−(k/4)(1 − T²)/T``,
    ``T = tanh kh``, from Sharma & Dean's kernels).
    """
    n = NARROWBAND_DIRECTIONS
    theta = (np.arange(n) + 0.5) * (2.0 * np.pi / n)
    d = np.interp(theta, spreading.theta, spreading.at(params.omega_m), period=2.0 * np.pi)
    keep = d > 1e-6 * d.max()
    theta, w = theta[keep], d[keep]
    m = theta.size
    both = np.concatenate([theta, theta + 1e-3])
    om = np.full(both.size, params.omega_m)
    a_plus, a_minus, info = _kernels(om, both, profile, g, depth, estimate_error=False)
    total = a_plus[:m, :m] + a_minus[:m, :m]
    idx = np.arange(m)
    total[idx, idx] = a_plus[idx, idx] + a_minus[idx, m + idx]
    omitted = int((np.triu(info.omitted_plus[:m, :m], 1)
                   | np.triu(info.omitted_minus[:m, :m], 1)).sum()
                  + info.omitted_minus[idx, m + idx].sum())
    return theory.narrowband_skewness_spread(params.sigma, w, total), omitted


def analyse_short_crested(
    omega: ArrayLike,
    density: ArrayLike,
    name: str,
    profile: Profile | VectorProfile,
    spreading: SeaStateSpread,
    settings: SimulationSettings,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    surface_current: ArrayLike | None = None,
) -> ProfileResult:
    """Short-crested narrow-band and Monte Carlo statistics of one sea state on one profile.

    The profile-only diagnostics (``kp_shift``, ``steepness``, ``δ``, validity)
    are those of the long-crested analysis on the current component along the
    mean direction; ``nb_skewness`` is :func:`narrowband_spread`; with
    ``settings.realisations > 0`` the ensemble runs on
    ``settings.n_components`` components (``spreading.directions`` per frequency
    bin) with the directional kernels, and the omitted critical pairs' effect
    is estimated as in the long-crested case.  ``forristall_rogue`` holds the
    short-crested Forristall reference on the shear-free row.
    ``surface_current`` ``(u_east, u_north)``, m/s: the records are sampled at a
    point fixed in the Earth frame (a moored buoy), every component at
    ``ω + k k̂·U(0)`` (:func:`estuarywaves.campaign.shear_effect.earth_fixed`);
    None: a point moving with the surface current.
    """
    vec = as_vector(profile)
    along = vec.along(spreading.theta_mean)
    screen = SimulationSettings(n_components=settings.n_components, realisations=0,
                                seed=settings.seed)
    out = analyse_or_report(omega, density, along, name, screen, band, g, depth)
    if out.error:
        return out
    om, dens = spectra.check_density(omega, density)
    om, dens = resample(om, dens, 16 * settings.n_components)
    params = spectra.spectral_parameters(om, dens)
    lam, omitted = narrowband_spread(params, spreading, vec, g, depth)
    out.nb_skewness = float(lam)
    out.nb_rogue = np.nan
    if omitted:
        note = (f"narrow-band spread reference leaves out {omitted} direction pair(s) "
                "at a critical level (steady difference components on the shear)")
        out.validity_note = "; ".join(x for x in (out.validity_note, note) if x)
    if name.split(SPREAD_SUFFIX)[0] == "no_shear":
        fp = theory.forristall_parameters(params.hs, 2.0 * np.pi / params.omega_m, depth, g)
        out.forristall_rogue = theory.forristall_rogue_probability(
            fp.steepness, fp.ursell, kind="3d", threshold=ROGUE_THRESHOLD)
    if settings.realisations == 0:
        return out
    n_dir = max(1, int(spreading.directions))
    n_freq = max(2, settings.n_components // n_dir)
    comps = directional_components(
        om, dens, spreading.density, n_frequencies=n_freq, n_directions=n_dir, method="grid",
        theta_grid=spreading.theta, spreading_omega=spreading.omega, seed=settings.seed,
        random_amplitudes=False)
    a_plus, a_minus, info = _kernels(comps.omega, comps.theta, vec, g, depth)
    sea = SeaState(omega=comps.omega, energy=comps.energy, a_plus=a_plus, a_minus=a_minus,
                   params=params, k=info.k, profile=vec, g=float(g),
                   depth=None if depth is None else float(depth), theta=comps.theta)
    if surface_current is not None:
        u0 = np.asarray(surface_current, dtype=float)
        sea = earth_fixed(sea, np.asarray(info.k) * (np.cos(comps.theta) * u0[0]
                                                     + np.sin(comps.theta) * u0[1]))
    return ensemble_statistics(out, sea, info, params, settings)
