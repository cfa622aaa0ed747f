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

**Records of a moored sensor** (:class:`EarthFrameSea`).  A spectrum measured in
the Earth frame is sampled into components *there*, on the measured
``S_a(ω_a) D(θ; ω_a)``, exactly as its no-current prediction samples it; each
component ``(ω_a, θ)`` is then mapped to its intrinsic ``(ω, k)`` on the
Earth-frame current along ``θ``
(:func:`estuarywaves.fielddata.frames.intrinsic_spectrum`; a discrete
component's variance ``a²/2`` is the same in both frames), the kernels are
those of the intrinsic components, and the records are sampled at a point fixed
in the Earth frame, every component at its measured ``ω_a``.  Blocked
components are left out, and the others keep their random amplitudes and
phases (``SeaState.draws``), so the ensemble shares its random numbers with the
no-current ensemble component by component: their difference is the effect of
the current, not of a different random sea.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import estuarywaves.theory as theory
from estuarywaves.campaign.shear_effect import (
    ProfileResult,
    SimulationSettings,
    analyse_or_report,
    ensemble_statistics,
    resample,
)
from estuarywaves.fielddata import frames
from estuarywaves.fielddata.frames import earth_fixed
from estuarywaves.physics import second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import Profile, VectorProfile, as_vector
from estuarywaves.seas import spectra
from estuarywaves.seas.directional_sampling import directional_components
from estuarywaves.seas.random_sea import SeaState
from estuarywaves.seas.record_statistics import ROGUE_THRESHOLD

__all__ = ["SPREAD_SUFFIX", "EarthFrameSea", "SeaStateSpread", "analyse_short_crested",
           "earth_frame_sea", "narrowband_spread"]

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
    frequencies : int or None
        Frequency bins of the Monte Carlo sea (``[simulation]
        short_crested_frequencies``: by default the file's frequencies in the
        band); None: ``n_components // directions``.
    """

    omega: NDArray[np.float64]
    theta: NDArray[np.float64]
    density: NDArray[np.float64]
    theta_mean: float
    source: str = ""
    directions: int = 8
    frequencies: int | None = None

    def at(self, omega: float) -> NDArray[np.float64]:
        """``D(θ; ω)`` on ``theta`` at one frequency (linear interpolation between rows)."""
        i = np.interp(omega, self.omega, np.arange(self.omega.size))
        lo = int(np.clip(np.floor(i), 0, self.omega.size - 1))
        hi = min(lo + 1, self.omega.size - 1)
        f = i - lo
        return (1.0 - f) * self.density[lo] + f * self.density[hi]


@dataclass(frozen=True)
class EarthFrameSea:
    """What a sensor fixed in the Earth frame measured, and the current it measured on.

    Attributes
    ----------
    omega : ndarray, shape (n,)
        Absolute angular frequencies ``ω_a`` of the measured spectrum, rad/s.
    density : ndarray, shape (n,)
        Measured ``S_a(ω_a)``, m²·s.
    spreading : SeaStateSpread
        Measured ``D(θ; ω_a)``, its rows at absolute frequencies.
    current : VectorProfile
        Earth-frame current (east, north), m/s; its value at ``z = 0`` is ``U₀``.
    """

    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    spreading: SeaStateSpread
    current: VectorProfile


def earth_frame_sea(
    earth: EarthFrameSea,
    profile: Profile | VectorProfile,
    n_frequencies: int,
    n_directions: int,
    seed: int,
    params: spectra.SpectralParameters,
    *,
    g: float = 9.81,
    depth: float | None = None,
    components: int | None = None,
) -> tuple[SeaState, second_order.KernelInfo]:
    """The Monte Carlo sea of an Earth-frame spectrum, as a moored sensor records it.

    Components are sampled on the measured ``S_a(ω_a) D(θ; ω_a)`` (resampled to
    ``16 × components`` frequencies, method ``"grid"``, as the no-current
    prediction samples them), mapped one by one to ``(ω, k)`` on
    ``earth.current`` along their direction (``ω_a = ω + k k̂·U₀``, their
    energy unchanged), and given the kernels of ``(ω, θ)`` on the surface-frame
    ``profile``; the returned sea has the absolute frequencies ``ω_a``
    (:func:`estuarywaves.fielddata.frames.earth_fixed`) and the random
    numbers of its components' positions (``draws``).  ``params`` are those of
    the intrinsic spectrum.

    Raises
    ------
    ValueError
        Fewer than two components have a wave on the current.
    """
    n_comp = int(components if components is not None else n_frequencies * n_directions)
    om_a, dens_a = spectra.check_density(earth.omega, earth.density)
    om_a, dens_a = resample(om_a, dens_a, 16 * n_comp)  # as analyse_short_crested resamples
    sp = earth.spreading
    comps = directional_components(
        om_a, dens_a, sp.density, n_frequencies=n_frequencies, n_directions=n_directions,
        method="grid", theta_grid=sp.theta, spreading_omega=sp.omega, seed=seed,
        random_amplitudes=False)
    fs = frames.intrinsic_spectrum(comps.omega, comps.energy, earth.current, theta=comps.theta,
                                   g=g, depth=depth)
    keep = np.flatnonzero(~fs.blocked)
    if keep.size < 2:
        raise ValueError(f"only {keep.size} of {comps.omega.size} components have a wave on "
                         "the current")
    omega, theta = fs.omega[keep], comps.theta[keep]
    a_plus, a_minus, info = _kernels(omega, theta, profile, g, depth, method=KERNEL_METHOD)
    sea = SeaState(omega=omega, energy=comps.energy[keep], a_plus=a_plus, a_minus=a_minus,
                   params=params, k=info.k, profile=profile, g=float(g),
                   depth=None if depth is None else float(depth), theta=theta,
                   draws=keep.astype(np.int64), draw_size=int(comps.omega.size))
    return earth_fixed(sea, comps.omega[keep] - omega), info


#: Method of the Monte Carlo sea's directional kernels (error ≤ 1e-6 of the largest entry,
#: critical and resonant pairs as the direct solve flags them).
KERNEL_METHOD = "adaptive"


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
    *,
    band: tuple[float, float] | None = None,
    g: float = 9.81,
    depth: float | None = None,
    earth: EarthFrameSea | None = None,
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
    ``omega``, ``density`` and ``spreading`` are the intrinsic (surface-frame)
    sea.  ``earth``: the sea was measured in the Earth frame (a moored buoy); the
    Monte Carlo records are then those of :func:`earth_frame_sea`, sampled at a
    point fixed in the Earth frame on the components of the measured spectrum.
    None: a point moving with the surface current, on the components of
    ``omega``, ``density`` and ``spreading``.
    """
    vec = as_vector(profile)
    along = vec.along(spreading.theta_mean)
    screen = SimulationSettings(n_components=settings.n_components, realisations=0,
                                seed=settings.seed, exact_tails=False)
    out = analyse_or_report(omega, density, along, name, screen, band=band, g=g, depth=depth)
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
    n_freq = (int(spreading.frequencies) if spreading.frequencies
              else max(2, settings.n_components // n_dir))
    if earth is not None:
        sea, info = earth_frame_sea(earth, vec, n_freq, n_dir, settings.seed, params, g=g,
                                    depth=depth, components=settings.n_components)
        return ensemble_statistics(out, sea, info, params, settings)
    comps = directional_components(
        om, dens, spreading.density, n_frequencies=n_freq, n_directions=n_dir, method="grid",
        theta_grid=spreading.theta, spreading_omega=spreading.omega, seed=settings.seed,
        random_amplitudes=False)
    a_plus, a_minus, info = _kernels(comps.omega, comps.theta, vec, g, depth,
                                     method=KERNEL_METHOD)
    sea = SeaState(omega=comps.omega, energy=comps.energy, a_plus=a_plus, a_minus=a_minus,
                   params=params, k=info.k, profile=vec, g=float(g),
                   depth=None if depth is None else float(depth), theta=comps.theta)
    return ensemble_statistics(out, sea, info, params, settings)
