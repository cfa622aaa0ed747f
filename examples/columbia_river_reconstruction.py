"""RECONSTRUCTION of the Mouth of the Columbia River case (Zheng, Li & Ellingsen 2023, §5.5).
==========================================================================================

This is *not* the measured data.  The paper used a wave spectrum and two
drifter-ADCP current profiles measured by Zippel & Thomson (2017); neither is
tabulated in the paper.  This script rebuilds the case from what the paper
states and nothing else, then compares with the paper's quoted results:

Spectrum
    JONSWAP, ``γ = 3.3``, ``σ_a = 0.07``, ``σ_b = 0.09`` (the fitted γ is not
    given), lower truncation ``0.01 ω_p`` (§4.1) and an upper truncation
    solved so that ``ν = sqrt(1 − m₂²/(m₀m₄)) = 0.6618`` (§5.5): about
    ``4.06 ω_p``, i.e. 0.51 Hz for the chosen peak period — close to the usual
    0.5 Hz upper limit of a wave buoy.  (With the paper's model-current cut-off
    2.6 ω_p no γ in [1, 3.3] gives more than ν ≈ 0.55.)  Peak period
    ``T_p = 8 s`` (a choice: the paper states none), deep water, and
    ``Hs = 2ε/k₀(ω_p)`` with ``ε = 0.14``: the paper uses ``ε = 0.14`` "in all
    cases" and gives no other value for this one.  Hs ≈ 4.45 m.
"Measured" profiles
    48 bins from 1.35 m to 25 m depth (≈ 0.5 m spacing, as an ADCP) of smooth
    synthetic profiles in the surface frame (surface current removed):

    * ebb (following shear): ``U(z) = ΔU (1 − e^{z/h})``, with ``ΔU`` and ``h``
      tuned so that, after the 7th-order polynomial continuation, the peak over
      ``k`` of ``δ(k) = sqrt(k/g) ∫ U' e^{2kz} dz`` is 0.095 and
      ``U_max/c_p = 0.2`` (``U_max = max |U|`` over the column, ``c_p = ω_p/k_p``
      the surface-frame phase speed of the peak wave on that profile): the two
      numbers the paper gives (§4.3).
    * flood (mostly opposing shear): the mirror image of the ebb shape at half
      its velocity difference (the paper gives no number for the flood
      profile; flood currents at the river mouth are weaker and less sheared
      than ebb currents), plus a weak jet at 18 m depth that reverses the
      shear below it, so that the shear is opposing over most but not all of
      the column.

    Each is continued to the surface by a 7th-order least-squares polynomial
    (the paper), and for appendix C also by the shifted and the zero-surface-
    shear continuations.

For each profile and the shear-free reference, on the same random components
(common random numbers): narrow-band skewness ``6σA⁺(ω_m, ω_m)`` and rogue
probability ``P(crest > 1.25 Hs)`` (shear-modified Tayfun), and a Monte Carlo
ensemble of second-order records (skewness ± SE, rogue probability with a 95 %
Wilson interval, crest exceedance).

Writes into ``--output`` (default ``output/columbia_river``), atomically:
``fig_profiles.png``, ``fig_delta.png``, ``fig_skewness.png``,
``fig_crest_exceedance.png``, ``results.csv``, ``comparison.csv``,
``summary.md`` and ``provenance.json``.

Usage::

    python examples/columbia_river_reconstruction.py [--quick] [--output DIR]
        [--realisations R] [--continuation-realisations R] [--seed S] [--workers W]
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import sys
import time
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import NDArray
from scipy import optimize

import estuarywaves
from estuarywaves.campaign import shear_effect, short_crested
from estuarywaves.cli.console import HelpFormatter
from estuarywaves.fielddata import extrapolation
from estuarywaves.io.tables import write_csv
from estuarywaves.physics import dispersion, profiles
from estuarywaves.physics.profiles import Profile
from estuarywaves.plotting.common import atomic_write_bytes, save_figure
from estuarywaves.seas import ensemble, spectra, spreading
from estuarywaves.theory import narrow_band

# the folder of this script (the gallery runs it from there, without __file__)
HERE = pathlib.Path(__file__).resolve().parent if "__file__" in globals() else pathlib.Path.cwd()
sys.path.insert(0, str(HERE))
from model_currents import markdown_table  # noqa: E402

LABEL = "RECONSTRUCTION (synthetic profiles and spectrum, not the measured data)"

G = 9.81
TP = 8.0
OMEGA_P = 2.0 * np.pi / TP
K0 = OMEGA_P**2 / G
EPSILON = 0.14
HS = 2.0 * EPSILON / K0
GAMMA = 3.3
LOWER_CUTOFF = 0.01
NU_TARGET = 0.6618
DELTA_PEAK_TARGET = 0.095
UMAX_OVER_C_TARGET = 0.2
FLOOD_SCALE = 0.5
FLOOD_JET = 0.15
FLOOD_JET_DEPTH = 18.0
FLOOD_JET_WIDTH = 4.0
BIN_TOP, BIN_BOTTOM, N_BINS = 1.35, 25.0, 48
POLY_DEGREE = 7

#: The paper's numbers (§4.3, §5.5, appendix C).
PAPER = {
    "nu": 0.6618,
    "epsilon": 0.14,
    "delta_peak_ebb": 0.095,
    "umax_over_c": 0.2,
    "skew_overprediction_ebb": 0.24,
    "skew_overprediction_flood": -0.13,
    "rogue_no_shear": 1.12e-4,
    "rogue_ebb": 6.20e-5,
    "rogue_flood": 1.52e-4,
}

#: Wavenumbers (units of k₀) on which the δ(k) peak is sought.
K_SCAN = np.geomspace(0.02, 20.0, 400)
#: Depths on which U_max is taken.
Z_SCAN = np.linspace(-BIN_BOTTOM, 0.0, 1001)


@dataclass(frozen=True)
class Choices:
    """The inputs the paper does not state, chosen freely (defaults: the module constants).

    Attributes
    ----------
    peak_period : float
        ``T_p``, s.
    gamma : float
        JONSWAP peak enhancement.
    flood_scale : float
        Flood velocity difference as a fraction of the ebb's.
    flood_jet, flood_jet_depth, flood_jet_width : float
        Relative amplitude, depth (m) and width (m) of the flood's subsurface jet.
    epsilon : float
        Bulk steepness ``k₀ Hs / 2`` with the shear-free deep-water ``k₀``.
    depth : float or None
        Water depth, m; ``None`` (default, as the paper): deep water.  ``Hs`` and
        the profiles do not depend on it, so a run at depth is the same sea
        state on a bed.
    """

    peak_period: float = TP
    gamma: float = GAMMA
    flood_scale: float = FLOOD_SCALE
    flood_jet: float = FLOOD_JET
    flood_jet_depth: float = FLOOD_JET_DEPTH
    flood_jet_width: float = FLOOD_JET_WIDTH
    epsilon: float = EPSILON
    depth: float | None = None

    @property
    def omega_p(self) -> float:
        """Peak frequency, rad/s."""
        return 2.0 * np.pi / self.peak_period

    @property
    def k0(self) -> float:
        """Shear-free deep-water peak wavenumber ``ω_p²/g``, 1/m."""
        return self.omega_p**2 / G

    @property
    def hs(self) -> float:
        """``Hs = 2ε/k₀``, m."""
        return 2.0 * self.epsilon / self.k0


DEFAULT = Choices()


@dataclass(frozen=True)
class Reconstruction:
    """The reconstructed case: spectrum, bins and tuned profile parameters."""

    choices: Choices
    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    params: spectra.SpectralParameters
    upper_cutoff: float
    z_bins: NDArray[np.float64]
    ebb_du: float
    ebb_h: float
    u_ebb: NDArray[np.float64]
    u_flood: NDArray[np.float64]


def bin_heights() -> NDArray[np.float64]:
    """ADCP-like bin heights, m (< 0): ``N_BINS`` from 25 m to 1.35 m depth."""
    return np.linspace(-BIN_BOTTOM, -BIN_TOP, N_BINS)


def spectrum_nu(upper: float, gamma: float | None = None, choices: Choices = DEFAULT) -> float:
    """Bandwidth ν of the JONSWAP spectrum truncated at ``[0.01, upper] ω_p``."""
    gamma = choices.gamma if gamma is None else gamma
    w = spectra.omega_grid(choices.omega_p, 20001, (LOWER_CUTOFF, upper))
    return spectra.spectral_parameters(
        w, spectra.jonswap(w, choices.hs, choices.omega_p, gamma)
    ).nu


def build_spectrum(
    nu: float = NU_TARGET, choices: Choices = DEFAULT
) -> tuple[NDArray[np.float64], NDArray[np.float64], spectra.SpectralParameters, float]:
    """JONSWAP ``S(ω)`` (m²·s on rad/s) of bandwidth ``nu``: ``(ω, S, params, upper cut-off)``."""
    upper = float(
        optimize.brentq(lambda u: spectrum_nu(u, choices=choices) - nu, 2.0, 8.0, xtol=1e-6)
    )
    w = spectra.omega_grid(choices.omega_p, 20001, (LOWER_CUTOFF, upper))
    s = spectra.jonswap(w, choices.hs, choices.omega_p, choices.gamma)
    return w, s, spectra.spectral_parameters(w, s), upper


def ebb_profile(z: NDArray[np.float64], du: float, h: float) -> NDArray[np.float64]:
    """Ebb (following shear), surface frame: ``ΔU (1 − e^{z/h})``, m/s."""
    return du * (1.0 - np.exp(z / h))


def flood_profile(
    z: NDArray[np.float64], du: float, h: float, choices: Choices = DEFAULT
) -> NDArray[np.float64]:
    """Flood (mostly opposing shear), surface frame, m/s.

    ``−s ΔU (1 − e^{z/h}) − j s ΔU exp(−((z + z_j)/w)²)`` with ``s``, ``j``,
    ``z_j``, ``w`` the flood scale, jet amplitude, jet depth and jet width of
    ``choices``.
    """
    a = choices.flood_scale * du
    jet = choices.flood_jet * a * np.exp(
        -(((z + choices.flood_jet_depth) / choices.flood_jet_width) ** 2)
    )
    return -a * (1.0 - np.exp(z / h)) - jet


def delta_peak(profile: Profile, choices: Choices = DEFAULT) -> float:
    """Signed ``δ(k)`` of largest magnitude over ``K_SCAN · k₀``."""
    d = profiles.weak_shear_delta(K_SCAN * choices.k0, profile, G)
    return float(d[int(np.argmax(np.abs(d)))])


def umax_over_c(profile: Profile, choices: Choices = DEFAULT) -> float:
    """``max |U(z)|`` over the column divided by ``c_p = ω_p / k(ω_p)``."""
    wp = choices.omega_p
    kp = float(dispersion.wavenumber(np.array([wp]), profile, G)[0])
    return float(np.max(np.abs(profile.U(Z_SCAN))) / (wp / kp))


def continue_profile(
    z: NDArray[np.float64], u: NDArray[np.float64], method: str, choices: Choices = DEFAULT
) -> Profile:
    """Surface-frame continuation of the bins by ``method`` (7th-order for the polynomial)."""
    kw: dict[str, object] = {"omega": np.array([choices.omega_p]), "g": G}
    if method == "polynomial":
        kw["degree"] = POLY_DEGREE
    return extrapolation.extrapolate(z, u, method, **kw).profile


def tune_ebb(z: NDArray[np.float64], choices: Choices = DEFAULT) -> tuple[float, float]:
    """``(ΔU, h)`` of the ebb profile giving the paper's δ peak and ``U_max/c_p``."""

    def resid(x: NDArray[np.float64]) -> list[float]:
        p = continue_profile(z, ebb_profile(z, x[0], x[1]), "polynomial", choices)
        return [
            abs(delta_peak(p, choices)) - DELTA_PEAK_TARGET,
            umax_over_c(p, choices) - UMAX_OVER_C_TARGET,
        ]

    scale = choices.peak_period / TP  # velocities scale with the phase speed g/ω_p
    msg = ""
    for start in ([2.5, 9.0], [5.3 * scale, 30.0], [5.3 * scale, 30.0 * scale]):
        sol, info, ier, msg = optimize.fsolve(resid, start, xtol=1e-8, full_output=True)
        if ier == 1 and np.max(np.abs(info["fvec"])) <= 1e-6 and sol[1] > 0:
            return float(sol[0]), float(sol[1])
    raise RuntimeError(f"ebb profile tuning did not converge: {msg}")


def reconstruct(choices: Choices = DEFAULT) -> Reconstruction:
    """Build the spectrum and the two sampled profiles."""
    w, s, params, upper = build_spectrum(choices=choices)
    z = bin_heights()
    du, h = tune_ebb(z, choices)
    return Reconstruction(
        choices, w, s, params, upper, z, du, h, ebb_profile(z, du, h),
        flood_profile(z, du, h, choices),
    )


# ---------------------------------------------------------------------------------------------
# analysis


def analyse(rec: Reconstruction, args: argparse.Namespace) -> dict[str, dict]:
    """Narrow-band and Monte Carlo statistics of every case; keyed by case name."""
    main = shear_effect.SimulationSettings(
        n_components=args.components,
        realisations=args.realisations,
        duration_peak_periods=args.duration,
        seed=args.seed,
        workers=args.workers,
        exact_components=args.components,
    )
    cont = shear_effect.SimulationSettings(
        n_components=args.components,
        realisations=args.continuation_realisations,
        duration_peak_periods=args.duration,
        seed=args.seed,
        workers=args.workers,
        exact_components=args.components,
    )
    cases: list[tuple[str, str, str, Profile, shear_effect.SimulationSettings]] = [
        ("no_shear", "none", "none", profiles.uniform(), main)
    ]
    for tide, u in (("ebb", rec.u_ebb), ("flood", rec.u_flood)):
        for method in extrapolation.METHODS:
            prof = continue_profile(rec.z_bins, u, method, rec.choices)
            settings = main if method == "polynomial" else cont
            cases.append((f"{tide}_{method}", tide, method, prof, settings))
    out = {}
    for name, tide, method, prof, settings in cases:
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            res = shear_effect.analyse_profile(
                rec.omega, rec.density, prof, name, settings, g=G, depth=rec.choices.depth
            )
        out[name] = dict(
            tide=tide,
            method=method,
            profile=prof,
            result=res,
            delta_peak=delta_peak(prof, rec.choices) if tide != "none" else 0.0,
            umax_over_c=umax_over_c(prof, rec.choices) if tide != "none" else 0.0,
            seconds=time.perf_counter() - t0,
        )
        r, o = res, out[name]
        print(
            f"  {name:18s} δ peak {o['delta_peak']:+.4f}  U_max/c {o['umax_over_c']:.3f}"
            f"  skewness N.B. {r.nb_skewness:.4f}  MC {r.mc_skewness:.4f} ± {r.mc_skewness_se:.4f}"
            f"  P(>1.25Hs) N.B. {r.nb_rogue:.3g}  MC {r.mc_rogue:.3g} [{r.mc_rogue_lo:.2g}, "
            f"{r.mc_rogue_hi:.2g}] ({r.mc_rogue_count}/{r.mc_crests} crests)  "
            f"critical pairs {r.critical_pairs}: skewness effect {r.omission_skewness:+.4f} "
            f"[{r.omission_skewness_lo:+.4f}, {r.omission_skewness_hi:+.4f}]"
            f"{' > MC error' if r.omission_flag else ''}  "
            f"{o['seconds']:.0f} s",
            flush=True,
        )
    return out


def analyse_spread(rec: Reconstruction, args: argparse.Namespace) -> dict[str, dict]:
    """The shear-free, ebb and flood cases (polynomial continuation) as short-crested seas.

    The paper gives no directional data: the spread is an assumption, a cos-2s
    distribution with ``s = args.spread_s`` about the direction of the current
    (+x) at every frequency (``s = 10``: ``r1 = 10/11``, circular spread 24°).
    """
    if args.spread_s <= 0:
        return {}
    theta = np.arange(720) * (2 * np.pi / 720)
    d = spreading.cos2s(theta, np.array([0.0]), np.array([args.spread_s]))
    spread = short_crested.SeaStateSpread(np.array([rec.choices.omega_p]), theta, d, 0.0,
                                     f"cos-2s, s = {args.spread_s:g} (assumed)",
                                     args.directions)
    settings = shear_effect.SimulationSettings(
        n_components=args.components, realisations=args.continuation_realisations,
        duration_peak_periods=args.duration, seed=args.seed, workers=args.workers)
    cases = [("no_shear", profiles.uniform())]
    cases += [(f"{tide}_polynomial", continue_profile(rec.z_bins, u, "polynomial", rec.choices))
              for tide, u in (("ebb", rec.u_ebb), ("flood", rec.u_flood))]
    out = {}
    for name, prof in cases:
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            res = short_crested.analyse_short_crested(
                rec.omega, rec.density, name + short_crested.SPREAD_SUFFIX, prof, spread,
                settings, g=G, depth=rec.choices.depth)
        out[name] = dict(result=res, seconds=time.perf_counter() - t0)
        print(f"  {name + short_crested.SPREAD_SUFFIX:26s} skewness N.B. {res.nb_skewness:.4f}  "
              f"MC {res.mc_skewness:.4f} ± {res.mc_skewness_se:.4f}  P(>1.25Hs) MC "
              f"{res.mc_rogue:.3g} ({res.mc_rogue_count}/{res.mc_crests} crests)  critical pairs "
              f"{res.critical_pairs}  {out[name]['seconds']:.0f} s", flush=True)
    return out


#: Frequencies on which the sea is mapped between the frames (the variance is conserved).
MOORED_POINTS = 400

MOORED_COLUMNS = ["tide", "analysis", "surface_current_m_s", "doppler_peak", "tp_absolute_s",
                  "blocked_share", "nb_skewness", "mc_skewness", "mc_skewness_se",
                  "shear_effect_nb", "shear_effect_mc", "error_nb", "error_mc"]


def surface_current(profile: Profile) -> float:
    """Earth-frame surface current ``U(0)`` along the waves, m/s (an assumption).

    The paper's drifters measured in the surface frame and give no Earth-frame
    current.  Here the current is taken to vanish at the deepest bin
    (``BIN_BOTTOM``): ``U(0) = −U(−25 m)`` of the surface-frame profile, an ebb
    against the waves and a flood with them, strongest at the surface.
    """
    return -float(profile.U(np.array(-BIN_BOTTOM)))


def analyse_moored(rec: Reconstruction, runs: dict[str, dict],
                   args: argparse.Namespace) -> list[list[object]]:
    """What a moored buoy at the same place would have reported, and what follows from it.

    For the ebb and the flood (polynomial continuation), the reconstructed
    intrinsic sea is seen from the Earth frame
    (:func:`estuarywaves.fielddata.frames.absolute_spectrum` on the Earth-frame
    current ``U(0) + U(z)``, :func:`surface_current`): the buoy's spectrum.  It
    is then analysed as if measured moored, twice:

    * **with the Doppler step**: mapped back to the surface frame
      (:func:`~estuarywaves.fielddata.frames.intrinsic_spectrum`) on the same
      current, the records sampled at the buoy (``surface_current``), and the
      shear-free reference mapped on the uniform current ``U(0)``;
    * **skipping it**: the buoy's spectrum taken as intrinsic, as the engine did
      before frames were known, against the shear-free analysis of the same
      spectrum.

    ``error_*`` is the relative error of the skewness against the
    reconstruction's own (the surface-frame truth).
    """
    from estuarywaves.campaign import predictions
    from estuarywaves.fielddata import frames

    w = np.linspace(rec.omega[0], rec.omega[-1], MOORED_POINTS)
    dens = np.interp(w, rec.omega, rec.density)
    settings = shear_effect.SimulationSettings(
        n_components=args.components, realisations=args.continuation_realisations,
        duration_peak_periods=args.duration, seed=args.seed, workers=args.workers)
    depth = rec.choices.depth
    free_truth = runs["no_shear"]["result"]
    rows = []
    for tide in ("ebb", "flood"):
        prof = runs[f"{tide}_polynomial"]["profile"]
        truth = runs[f"{tide}_polynomial"]["result"]
        u0 = surface_current(prof)
        earth = frames.earth_current(prof, u0)
        buoy = frames.absolute_spectrum(w, dens, earth, g=G, depth=depth)
        keep = ~buoy.blocked
        wa, sa = buoy.omega_abs[keep], buoy.density_abs[keep]
        order = np.argsort(wa)
        wa, sa = wa[order], sa[order]
        i = int(np.argmax(sa))
        tp_abs = 2 * np.pi / wa[i]
        rows.append([tide, "truth (surface frame, the reconstruction)", u0, np.nan, tp_abs,
                     buoy.blocked_fraction, truth.nb_skewness, truth.mc_skewness,
                     truth.mc_skewness_se, overprediction(free_truth.nb_skewness,
                                                          truth.nb_skewness),
                     overprediction(free_truth.mc_skewness, truth.mc_skewness), 0.0, 0.0])
        cases = {}
        for name, p, earth_p, ref_p in (
                ("with the Doppler step", prof, earth, profiles.uniform()),
                ("Doppler step skipped", prof, None, profiles.uniform())):
            res = {}
            for key, pp, ep in (("shear", p, earth_p),
                                ("free", ref_p, None if earth_p is None else
                                 frames.earth_current(profiles.uniform(), u0))):
                # skipping the Doppler step ignores the current: U(0) = 0
                plan = predictions.Plan(key, pp, depth, ep, u0 if ep is not None else 0.0)
                mapped = predictions.map_plan(wa, sa, plan, "earth", g=G)
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    res[key] = predictions.analyse_plan(plan, mapped, settings, "earth", g=G)
            cases[name] = res
            r, f = res["shear"], res["free"]
            rows.append([tide, f"moored, {name}", u0, r.doppler_peak, tp_abs, r.blocked_share,
                         r.nb_skewness, r.mc_skewness, r.mc_skewness_se,
                         overprediction(f.nb_skewness, r.nb_skewness),
                         overprediction(f.mc_skewness, r.mc_skewness),
                         r.nb_skewness / truth.nb_skewness - 1.0,
                         r.mc_skewness / truth.mc_skewness - 1.0])
            print(f"  moored {tide:5s} {name:22s} U(0) {u0:+.2f} m/s  k_p U(0)/ω_p "
                  f"{r.doppler_peak:+.3f}  blocked {100 * buoy.blocked_fraction:.2g}%  skewness "
                  f"N.B. {r.nb_skewness:.4f} (truth {truth.nb_skewness:.4f})  MC "
                  f"{r.mc_skewness:.4f} ± {r.mc_skewness_se:.4f} (truth {truth.mc_skewness:.4f})",
                  flush=True)
    return rows


SPREAD_COLUMNS = ["case", "sea", "mc_skewness", "mc_skewness_se", "skewness_change",
                  "mc_rogue", "mc_rogue_lo", "mc_rogue_hi", "rogue_ratio", "critical_pairs",
                  "critical_energy", "omission_skewness", "omission_skewness_lo",
                  "omission_skewness_hi", "realisations"]


def spread_rows(runs: dict[str, dict], spread_runs: dict[str, dict]) -> list[list[object]]:
    """Long- and short-crested rows of the shear-free, ebb and flood cases.

    ``skewness_change`` and ``rogue_ratio`` are against the shear-free case of
    the same sea (long- or short-crested).
    """
    rows = []
    for sea, source in (("long-crested", runs), ("short-crested", spread_runs)):
        if "no_shear" not in source:
            continue
        free = source["no_shear"]["result"]
        for case in ("no_shear", "ebb_polynomial", "flood_polynomial"):
            r = source[case]["result"]
            rows.append([case, sea, r.mc_skewness, r.mc_skewness_se,
                         r.mc_skewness / free.mc_skewness - 1.0, r.mc_rogue, r.mc_rogue_lo,
                         r.mc_rogue_hi, r.mc_rogue / free.mc_rogue if free.mc_rogue else np.nan,
                         r.critical_pairs, r.critical_energy, r.omission_skewness,
                         r.omission_skewness_lo, r.omission_skewness_hi, r.mc_realisations])
    return rows


def overprediction(free: float, sheared: float) -> float:
    """Relative error of the shear-free value: ``free / sheared − 1``."""
    return free / sheared - 1.0


def rogue_change(n0: int, crests0: int, n: int, crests: int) -> tuple[float, float]:
    """Relative change ``p/p₀ − 1`` of two rogue proportions, with its SE from Poisson counts.

    ``SE = (p/p₀) sqrt(1/n + 1/n₀)``; NaN when either count is 0.
    """
    if n0 <= 0 or n <= 0:
        return float("nan"), float("nan")
    ratio = (n / crests) / (n0 / crests0)
    return ratio - 1.0, ratio * float(np.sqrt(1.0 / n + 1.0 / n0))


def comparison_rows(runs: dict[str, dict], rec: Reconstruction) -> list[list[object]]:
    """Rows ``[quantity, paper, reconstruction N.B., reconstruction MC, note]``."""
    r0 = runs["no_shear"]["result"]
    eb = runs["ebb_polynomial"]["result"]
    fl = runs["flood_polynomial"]["result"]

    def pct(x: float) -> str:
        return f"{100 * x:+.1f}%"

    def se_over(free_sk: float, free_se: float, sk: float, se: float) -> float:
        ratio = free_sk / sk
        return ratio * float(np.hypot(free_se / free_sk, se / sk))

    rows: list[list[object]] = [
        ["bandwidth ν", f"{PAPER['nu']:.4f}", f"{rec.params.nu:.4f}", "", "input (tuned)"],
        [
            "bulk steepness ε = k_p Hs/2 (shear-free k_p)",
            "0.14",
            f"{0.5 * rec.choices.k0 * rec.params.hs:.3f}",
            "",
            "input",
        ],
        [
            "ebb δ(k) peak",
            f"{PAPER['delta_peak_ebb']:.3f}",
            f"{abs(runs['ebb_polynomial']['delta_peak']):.4f}",
            "",
            "input (tuned)",
        ],
        [
            "U_max/c_p (ebb, flood)",
            "up to 0.2",
            f"{runs['ebb_polynomial']['umax_over_c']:.3f}, "
            f"{runs['flood_polynomial']['umax_over_c']:.3f}",
            "",
            f"input (ebb tuned; flood {rec.choices.flood_scale:g} × the ebb velocity "
            "difference)",
        ],
    ]
    for tide, r, key in ((
        "ebb", eb, "skew_overprediction_ebb"), ("flood", fl, "skew_overprediction_flood")
    ):
        mc = overprediction(r0.mc_skewness, r.mc_skewness)
        se = se_over(r0.mc_skewness, r0.mc_skewness_se, r.mc_skewness, r.mc_skewness_se)
        rows.append(
            [
                f"shear-free skewness vs {tide} (λ₀/λ − 1)",
                pct(PAPER[key]),
                pct(overprediction(r0.nb_skewness, r.nb_skewness)),
                f"{pct(mc)} ± {100 * se:.1f}% (1 SE)",
                "",
            ]
        )
    changes = []
    for r in (eb, fl):
        se = se_over(r.mc_skewness, r.mc_skewness_se, r0.mc_skewness, r0.mc_skewness_se)
        changes.append(f"{pct(r.mc_skewness / r0.mc_skewness - 1)} ± {100 * se:.1f}%")
    rows.append(
        [
            "skewness change with shear, ebb / flood (λ/λ₀ − 1)",
            "−24% / +13% (the same words read as a change relative to the shear-free value)",
            f"{pct(eb.nb_skewness / r0.nb_skewness - 1)} / "
            f"{pct(fl.nb_skewness / r0.nb_skewness - 1)}",
            " / ".join(changes),
            "",
        ]
    )
    for label, r, key in (
        ("no shear", r0, "rogue_no_shear"),
        ("ebb", eb, "rogue_ebb"),
        ("flood", fl, "rogue_flood"),
    ):
        rows.append(
            [
                f"P(crest > 1.25 Hs), {label}",
                f"{PAPER[key]:.3g}",
                f"{r.nb_rogue:.3g}",
                f"{r.mc_rogue:.3g} [{r.mc_rogue_lo:.3g}, {r.mc_rogue_hi:.3g}]",
                f"{r.mc_rogue_count} of {r.mc_crests} crests; exact {r.exact_rogue:.3g} "
                f"(count z = {r.mc_rogue_z:+.1f})",
            ]
        )
    for label, r, key in (("ebb", eb, "rogue_ebb"), ("flood", fl, "rogue_flood")):
        paper = PAPER[key] / PAPER["rogue_no_shear"] - 1
        mc, se = rogue_change(r0.mc_rogue_count, r0.mc_crests, r.mc_rogue_count, r.mc_crests)
        rows.append(
            [
                f"rogue probability change, {label} vs no shear",
                pct(paper),
                pct(r.nb_rogue / r0.nb_rogue - 1),
                f"{pct(mc)} ± {100 * se:.0f}% (1 SE)",
                "SE from Poisson counts as if independent (overstated: common random numbers); "
                f"exact second-order tails {pct(r.exact_rogue / r0.exact_rogue - 1)} (the paper: "
                "2000 Monte Carlo realisations)",
            ]
        )
    for tide in ("ebb", "flood"):
        sk = {m: runs[f"{tide}_{m}"]["result"] for m in extrapolation.METHODS}
        nb = [sk[m].nb_skewness for m in extrapolation.METHODS]
        mc = [sk[m].mc_skewness for m in extrapolation.METHODS]
        effect = abs(sk["polynomial"].mc_skewness - r0.mc_skewness)
        spread = max(mc) - min(mc)
        rows.append(
            [
                f"{tide}: skewness, polynomial / shifted / zero shear",
                "hardly discernible differences",
                " / ".join(f"{x:.4f}" for x in nb),
                " / ".join(f"{x:.4f}" for x in mc),
                f"MC spread {spread:.4f} = {100 * spread / effect:.0f}% of the shear effect "
                f"{effect:.4f}",
            ]
        )
    return rows


# ---------------------------------------------------------------------------------------------
# outputs


def figures(runs: dict[str, dict], rec: Reconstruction, out: pathlib.Path) -> None:
    """The four PNG figures."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"ebb": "tab:red", "flood": "tab:blue", "none": "k"}
    styles = {"polynomial": "-", "shifted": "--", "zero_shear": ":"}
    tag = "Columbia River RECONSTRUCTION (synthetic, not measured)"

    # profiles and continuations
    fig, ax = plt.subplots(figsize=(6, 5.5))
    zz = np.linspace(-BIN_BOTTOM - 2, 0, 600)
    for tide, u in (("ebb", rec.u_ebb), ("flood", rec.u_flood)):
        base = extrapolation.polynomial(
            rec.z_bins, u, degree=POLY_DEGREE, omega=[rec.choices.omega_p], g=G
        )
        ax.plot(u - base.surface_current, rec.z_bins, "o", ms=3, color=colours[tide],
                mfc="none", label=f"{tide}: 'ADCP' bins (polynomial's surface frame)")
        for m in extrapolation.METHODS:
            p = runs[f"{tide}_{m}"]["profile"]
            ax.plot(p.U(zz), zz, styles[m], color=colours[tide], lw=1,
                    label=f"{tide}: {m.replace('_', ' ')} (U(0) = 0)")
    ax.axhline(-BIN_TOP, color="gray", lw=0.5)
    ax.set_xlabel("U(z) − U_poly(0)  [m/s]  (along the waves)")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{tag}\nprofiles and continuations above 1.35 m", fontsize=9)
    ax.legend(fontsize=6)
    fig.tight_layout()
    save_figure(fig, out / "fig_profiles.png")
    plt.close(fig)

    # delta(k)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for tide in ("ebb", "flood"):
        for m in extrapolation.METHODS:
            p = runs[f"{tide}_{m}"]["profile"]
            d = profiles.weak_shear_delta(K_SCAN * rec.choices.k0, p, G)
            ax.semilogx(K_SCAN, np.abs(d), styles[m], color=colours[tide], lw=1,
                        label=f"{tide}: {m.replace('_', ' ')}")
    ax.axhline(DELTA_PEAK_TARGET, color="gray", ls="-.", lw=0.8, label="paper: ebb peak ≈ 0.095")
    ax.set_xlabel("k / k₀(ω_p)")
    ax.set_ylabel("|δ(k)|")
    ax.set_title(f"{tag}\nwave-weighted shear δ(k)", fontsize=9)
    ax.legend(fontsize=6)
    fig.tight_layout()
    save_figure(fig, out / "fig_delta.png")
    plt.close(fig)

    # skewness
    fig, ax = plt.subplots(figsize=(7, 4.2))
    names = list(runs)
    x = np.arange(len(names))
    mc = np.array([runs[n]["result"].mc_skewness for n in names])
    se = np.array([runs[n]["result"].mc_skewness_se for n in names])
    nb = np.array([runs[n]["result"].nb_skewness for n in names])
    for i, n in enumerate(names):
        ax.errorbar(x[i], mc[i], 2 * se[i], fmt="o", capsize=3, color=colours[runs[n]["tide"]],
                    label="Monte Carlo (±2 SE)" if i == 0 else None)
    ax.plot(x, nb, "k_", ms=14, label="narrow band 6σA⁺(ω_m, ω_m)")
    r0 = runs["no_shear"]["result"].mc_skewness
    for tide, key in (("ebb", "skew_overprediction_ebb"), ("flood", "skew_overprediction_flood")):
        i = names.index(f"{tide}_polynomial")
        ax.plot(i, r0 / (1 + PAPER[key]), "s", mfc="none", color=colours[tide], ms=9,
                label=f"paper's {tide} ratio applied to this no-shear MC")
    ax.set_xticks(x, [n.replace("_", "\n") for n in names], fontsize=7)
    ax.set_ylabel("skewness λ₃")
    ax.set_title(f"{tag}\nskewness with and without shear", fontsize=9)
    ax.legend(fontsize=6)
    fig.tight_layout()
    save_figure(fig, out / "fig_skewness.png")
    plt.close(fig)

    # crest exceedance
    fig, ax = plt.subplots(figsize=(6, 4.5))
    xs = np.linspace(0, 1.6, 161)
    sigma = rec.params.sigma
    ax.semilogy(xs, narrow_band.rayleigh_crest_exceedance(xs), color="gray", lw=0.8,
                label="Rayleigh")
    for name, tide in (("no_shear", "none"), ("ebb_polynomial", "ebb"),
                       ("flood_polynomial", "flood")):
        r = runs[name]["result"]
        ex = np.asarray(r.crest_exceedance)
        ax.semilogy(r.crest_levels, np.where(ex > 0, ex, np.nan), "o", ms=3,
                    color=colours[tide], label=f"MC, {name.replace('_', ' ')}")
        ax.semilogy(xs, narrow_band.crest_exceedance(xs, r.a_plus_mm * sigma), "--",
                    color=colours[tide], lw=1, label=f"narrow band, {name.replace('_', ' ')}")
    for key, tide in (("rogue_no_shear", "none"), ("rogue_ebb", "ebb"), ("rogue_flood", "flood")):
        ax.plot(1.25, PAPER[key], "*", color=colours[tide], ms=9)
    ax.plot([], [], "k*", label="paper's P(>1.25 Hs)")
    ax.axvline(1.25, color="gray", ls=":")
    ax.set_xlim(0, 1.6)
    ax.set_ylim(1e-6, 1)
    ax.set_xlabel("ζ_c / Hs")
    ax.set_ylabel("P(crest > ζ_c)")
    ax.set_title(f"{tag}\ncrest exceedance", fontsize=9)
    ax.legend(fontsize=6)
    fig.tight_layout()
    save_figure(fig, out / "fig_crest_exceedance.png")
    plt.close(fig)


RESULT_COLUMNS = [
    "profile", "tide", "method", "delta_peak", "umax_over_c", "kp_shift", "a_plus_mm",
    "nb_skewness", "mc_skewness", "mc_skewness_se", "nb_rogue", "mc_rogue", "mc_rogue_lo",
    "mc_rogue_hi", "mc_rogue_count", "mc_crests", "mc_realisations", "critical_pairs",
    "critical_energy", "omission_skewness", "omission_skewness_lo", "omission_skewness_hi",
    "omission_rogue", "omission_rogue_lo", "omission_rogue_hi", "omission_flag", "exact_skewness",
    "exact_rogue", "mc_rogue_z", "seconds",
]

#: Units of the columns of ``results.csv`` that :mod:`estuarywaves.io.tables` does not know
#: (its header is ``name [unit]``: SI units, ``[-]`` dimensionless).
RESULT_UNITS = {"delta_peak": "-", "umax_over_c": "-", "seconds": "s"}


def result_rows(runs: dict[str, dict]) -> list[list[object]]:
    """One row per case with :data:`RESULT_COLUMNS`."""
    rows = []
    for name, r in runs.items():
        row = r["result"].as_row()
        row.update(tide=r["tide"], method=r["method"], delta_peak=r["delta_peak"],
                   umax_over_c=r["umax_over_c"], seconds=round(r["seconds"], 1), profile=name)
        rows.append([row[c] for c in RESULT_COLUMNS])
    return rows


def csv_text(header: list[str], rows: list[list[object]]) -> str:
    """Comma-separated text; cells with commas are quoted."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in r])
    return buf.getvalue()


def write_text(path: pathlib.Path, text: str) -> None:
    """Atomic UTF-8 text write."""
    atomic_write_bytes(path, text.encode("utf-8"))


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(
        description="Reconstruction (not the measured data) of the paper's Columbia River case",
        formatter_class=HelpFormatter,
    )
    ap.add_argument("--quick", action="store_true",
                    help="a ~1 min run: 64 components, 60 + 20 realisations of 300 T_p")
    ap.add_argument("--output", type=pathlib.Path, default=pathlib.Path("output/columbia_river"),
                    help="output folder (default: %(default)s)")
    ap.add_argument("--realisations", type=int, default=None,
                    help="records per main case (no shear, ebb, flood); default 10000")
    ap.add_argument("--continuation-realisations", type=int, default=None,
                    help="records per appendix-C case (shifted, zero shear); default 2000")
    ap.add_argument("--components", type=int, default=None,
                    help="random-sea components (default: 128; 64 with --quick)")
    ap.add_argument("--duration", type=float, default=None,
                    help="record length in peak periods; default 897 (the paper's t ≤ 5638)")
    ap.add_argument("--seed", type=int, default=2017, help="ensemble seed (default: %(default)s)")
    ap.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    ap.add_argument("--peak-period", type=float, default=TP,
                    help=f"T_p in s, a free choice (default {TP:g})")
    ap.add_argument("--gamma", type=float, default=GAMMA,
                    help=f"JONSWAP γ, a free choice (default {GAMMA:g})")
    ap.add_argument("--flood-scale", type=float, default=FLOOD_SCALE,
                    help="flood velocity difference over the ebb's, a free choice "
                    f"(default {FLOOD_SCALE:g})")
    ap.add_argument("--flood-jet", type=float, default=FLOOD_JET,
                    help=f"relative amplitude of the flood's jet, a free choice "
                    f"(default {FLOOD_JET:g})")
    ap.add_argument("--spread-s", type=float, default=10.0,
                    help="cos-2s spreading parameter s assumed for the short-crested cases "
                    "(0: long-crested only)")
    ap.add_argument("--directions", type=int, default=8,
                    help="short-crested: components per frequency bin")
    ap.add_argument("--depth", type=float, default=None,
                    help="water depth in m (default: deep water, as the paper; the profiles "
                    f"reach {BIN_BOTTOM:g} m, so the depth must be at least that)")
    args = ap.parse_args(argv)
    if args.depth is not None and not args.depth >= BIN_BOTTOM:
        ap.error(f"--depth must be >= {BIN_BOTTOM:g} m (the deepest profile bin), "
                 f"got {args.depth:g}")
    if args.realisations is None:
        args.realisations = 60 if args.quick else 10000
    if args.continuation_realisations is None:
        args.continuation_realisations = 20 if args.quick else 2000
    if args.components is None:
        args.components = 64 if args.quick else 128
    if args.duration is None:
        args.duration = 300.0 if args.quick else 897.0
    if args.workers is None:
        args.workers = ensemble.default_workers()
    return args


def main(argv: list[str] | None = None) -> int:
    """Run the reconstruction; returns the exit code."""
    args = parse_args(argv)
    t0 = time.perf_counter()
    print(f"Columbia River case — {LABEL}")
    choices = Choices(
        peak_period=args.peak_period,
        gamma=args.gamma,
        flood_scale=args.flood_scale,
        flood_jet=args.flood_jet,
        depth=args.depth,
    )
    rec = reconstruct(choices)
    p = rec.params
    print(
        f"spectrum: JONSWAP γ={choices.gamma:g}, T_p={choices.peak_period:g} s, "
        f"Hs={p.hs:.3f} m (ε={choices.epsilon}), truncated "
        f"{LOWER_CUTOFF}-{rec.upper_cutoff:.4f} ω_p, ν={p.nu:.4f}, ν_L={p.nu_l:.4f}, "
        f"ω_m/ω_p={p.omega_m / choices.omega_p:.4f}"
    )
    print(
        f"bins: {N_BINS} from {BIN_TOP} to {BIN_BOTTOM} m depth; ebb U = ΔU(1 − e^(z/h)) with "
        f"ΔU={rec.ebb_du:.3f} m/s, h={rec.ebb_h:.2f} m; flood = −{choices.flood_scale:g}× "
        f"mirror + jet {choices.flood_jet:g}"
    )
    print(
        f"{args.realisations} realisations (main), {args.continuation_realisations} "
        f"(continuations) × {args.components} components × {args.duration:g} T_p, seed "
        f"{args.seed}, {args.workers} worker(s)"
    )
    runs = analyse(rec, args)
    spread_runs = analyse_spread(rec, args)
    print("\nA moored buoy at the same place (Earth frame):")
    moored = analyse_moored(rec, runs, args)
    out = args.output
    figures(runs, rec, out)
    rows = result_rows(runs)
    write_csv(out / "results.csv", pd.DataFrame(rows, columns=RESULT_COLUMNS),
              units=RESULT_UNITS, float_format="%.6g")
    comp = comparison_rows(runs, rec)
    comp_header = ["quantity", "paper", "reconstruction, narrow band", "reconstruction, MC",
                   "note"]
    write_text(out / "comparison.csv", csv_text(comp_header, comp))
    write_csv(out / "moored.csv", pd.DataFrame(moored, columns=MOORED_COLUMNS),
              units={"surface_current_m_s": "m/s", "doppler_peak": "-", "tp_absolute_s": "s",
                     "blocked_share": "-", "shear_effect_nb": "-", "shear_effect_mc": "-",
                     "error_nb": "-", "error_mc": "-"}, float_format="%.6g")
    sc_rows = spread_rows(runs, spread_runs) if spread_runs else []
    if sc_rows:
        write_csv(out / "short_crested.csv", pd.DataFrame(sc_rows, columns=SPREAD_COLUMNS),
                  units={"skewness_change": "-", "rogue_ratio": "-", "realisations": "-"},
                  float_format="%.6g")
    md = [
        f"# Columbia River case — {LABEL}",
        "",
        f"JONSWAP γ = {choices.gamma:g}, T_p = {choices.peak_period:g} s, Hs = {p.hs:.3f} m, "
        f"ν = {p.nu:.4f}, flood scale {choices.flood_scale:g}, flood jet {choices.flood_jet:g}, "
        f"{'deep water' if choices.depth is None else f'depth {choices.depth:g} m'}; "
        f"{args.realisations} realisations per main case, seed {args.seed}.",
        "",
        "## Comparison with the paper",
        "",
        markdown_table(comp_header, comp),
        "",
        "## All cases",
        "",
        markdown_table(RESULT_COLUMNS, rows),
        "",
    ]
    md += [
        "## What a moored buoy would have reported",
        "",
        "The same intrinsic sea seen from the Earth frame (the paper's drifters measured in "
        f"the surface frame), on an Earth-frame current assumed to vanish at {BIN_BOTTOM:g} m "
        f"(ebb U(0) = {moored[0][2]:+.2f} m/s against the waves, flood "
        f"{moored[3][2]:+.2f} m/s with them), then analysed as if measured "
        "moored, with and without the Doppler step. `shear_effect_*`: against the "
        "shear-free prediction of the same analysis; `error_*`: skewness against the truth "
        f"({args.continuation_realisations} realisations per moored case).",
        "",
        markdown_table(MOORED_COLUMNS, moored),
        "",
    ]
    if sc_rows:
        md += [
            f"## Short-crested seas (assumed cos-2s spread, s = {args.spread_s:g})",
            "",
            f"{args.continuation_realisations} realisations per short-crested case, "
            f"{args.directions} directions per frequency bin; changes against the "
            "shear-free sea of the same kind. The long-crested rows are those above.",
            "",
            markdown_table(SPREAD_COLUMNS, sc_rows),
            "",
        ]
    write_text(out / "summary.md", "\n".join(md))
    prov = dict(
        label=LABEL,
        package="estuarywaves",
        version=estuarywaves.__version__,
        python=platform.python_version(),
        numpy=np.__version__,
        command=" ".join([pathlib.Path(sys.argv[0]).name, *(argv or sys.argv[1:])]),
        seed=args.seed,
        parameters=dict(
            g=G, peak_period_s=choices.peak_period, omega_p=choices.omega_p, hs_m=p.hs,
            epsilon=choices.epsilon, gamma=choices.gamma,
            truncation_omega_p=[LOWER_CUTOFF, rec.upper_cutoff], nu=p.nu, nu_l=p.nu_l,
            bins_m=[float(x) for x in rec.z_bins], ebb_delta_u=rec.ebb_du, ebb_h=rec.ebb_h,
            flood_scale=choices.flood_scale, flood_jet=choices.flood_jet,
            flood_jet_depth=choices.flood_jet_depth, flood_jet_width=choices.flood_jet_width,
            polynomial_degree=POLY_DEGREE,
            u_ebb=[float(x) for x in rec.u_ebb], u_flood=[float(x) for x in rec.u_flood],
            realisations=args.realisations,
            continuation_realisations=args.continuation_realisations,
            components=args.components, duration_peak_periods=args.duration,
            workers=args.workers, quick=args.quick, depth_m=choices.depth,
            spread_s=args.spread_s, directions=args.directions,
            moored_surface_current_m_s={"ebb": moored[0][2], "flood": moored[3][2]},
        ),
        paper=PAPER,
        elapsed_s=time.perf_counter() - t0,
    )
    write_text(out / "provenance.json", json.dumps(prov, indent=2))
    print(f"\nComparison with the paper ({LABEL})")
    for q, pa, nb, mc, note in comp:
        print(f"  {q:50s} paper {pa:>12s} | N.B. {nb:>14s} | MC {mc:>24s}  {note}")
    print(f"\nwrote figures, tables and provenance to {out}/ in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    main()
