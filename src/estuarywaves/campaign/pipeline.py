"""A field campaign: every paired spectrum and profile, with and without shear.

Steps (each a plain function; :func:`run_campaign` chains them):

1. :func:`load_inputs` reads the spectra and ADCP files, classifies every
   ADCP ensemble as ebb / flood / slack (:func:`estuarywaves.fielddata.tidal.tidal_phase`)
   and pairs every spectrum with the nearest ensemble in time
   (:func:`estuarywaves.fielddata.pairing.pair`).  A campaign whose records overlap
   nowhere in time is an error, raised before any computation.
2. :func:`build_sea_states` makes one :class:`SeaStateInput` per pair: the
   spectrum in the chosen band, its JONSWAP fit, the mean wave direction, and
   the ADCP profile projected on the wave propagation direction.  Pairs that
   cannot be used (no good bin, no energy in the band) are listed with the
   reason, never dropped silently.
3. :func:`screen` runs the narrow-band theory for every sea state and every
   surface continuation (fast), and :func:`select_for_ensembles` picks the sea
   states where the shear changes the narrow-band skewness most, phase by
   phase, for the Monte Carlo ensembles.
4. :func:`simulate_selected` runs the ensembles (every profile of a sea state
   on the same random components), in this process or on dask.
5. :func:`summarise` builds the tables: per sea state, per tidal phase (the
   risk table, against the shear-free prediction, with confidence intervals),
   and the comparison of the continuations.

Seeds: sea state ``i`` uses ``SeedSequence(seed, spawn_key=(i,))``, so its
numbers do not depend on which other sea states are run, on the number of
workers, or on the order of execution.
"""

from __future__ import annotations

import contextlib
import re
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.campaign import shear_effect as shear_comparison
from estuarywaves.campaign import short_crested
from estuarywaves.campaign.config import CampaignConfig, ConfigError
from estuarywaves.campaign.warning_summary import SEA_STATE_PREFIX
from estuarywaves.fielddata import (
    extrapolation,
    pairing,
    tidal,
    water_depth,
)
from estuarywaves.fielddata import jonswap_fit as fitting
from estuarywaves.physics import profiles, veering
from estuarywaves.runtime.scaleout import cluster, map_tasks
from estuarywaves.runtime.threads import single_threaded, solver_threads
from estuarywaves.seas import directions, spectra, spreading
from estuarywaves.theory.validity import validity_flags

__all__ = [
    "CampaignInputs",
    "SeaStateInput",
    "CampaignResult",
    "load_inputs",
    "build_sea_states",
    "sea_state_seed",
    "screen",
    "select_for_ensembles",
    "simulate_selected",
    "summarise",
    "run_campaign",
    "reasons_summary",
]

G = 9.81


@dataclass
class CampaignInputs:
    """Everything read from the campaign's files."""

    spectra: xr.Dataset
    adcp: list[xr.Dataset]
    phases: list[xr.Dataset]
    pairs: list[xr.Dataset]
    notes: list[str] = field(default_factory=list)


@dataclass
class SeaStateInput:
    """One paired spectrum and profile.

    Attributes
    ----------
    index : int
        Position of the spectrum in the campaign's spectra.
    time : numpy.datetime64
        Spectrum time (after the configured offset).
    phase : str
        ``ebb``, ``flood``, ``slack`` or ``unknown`` of the paired ensemble.
    omega, density : ndarray
        ``S(ω)`` in the band (rad/s, m²·s) used by the simulation: the measured
        spectrum or its JONSWAP fit.
    hs, tp : float
        ``4 sqrt(m₀)`` of the measured band (m) and the peak period (s).
    fit : dict
        JONSWAP fit parameters, ``r2`` and ``ok``.
    wave_dir_from : float
        Mean wave direction, degrees, coming from.
    z, u : ndarray
        Good ADCP bins (m, < 0) and the along-wave current (m/s, Earth frame).
    adcp_file, ensemble : int
        Which ADCP record and ensemble.
    dt_pair : float
        Profile time − spectrum time, s.
    depth : float or None
        Water depth, m; None for deep water (:mod:`estuarywaves.fielddata.water_depth`).
    depth_source : str
        ``adcp``, ``buoy``, ``config`` or ``deep``.
    u_east, u_north : ndarray
        The same bins' east and north current (m/s, Earth frame), for the
        vector continuation of the short-crested analysis.
    spreading : short_crested.SeaStateSpread or None
        The directional distribution; None when the short-crested analysis is
        off or impossible (``spreading_note`` says why).
    vector : extrapolation.VectorExtrapolation or None
        The primary continuation of both components (set with the continuations).
    """

    index: int
    time: np.datetime64
    phase: str
    omega: NDArray[np.float64]
    density: NDArray[np.float64]
    hs: float
    tp: float
    fit: dict
    wave_dir_from: float
    z: NDArray[np.float64]
    u: NDArray[np.float64]
    adcp_file: int
    ensemble: int
    dt_pair: float
    depth: float | None = None
    depth_source: str = "deep"
    u_east: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    u_north: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    spreading: short_crested.SeaStateSpread | None = None
    spreading_note: str = ""
    vector: extrapolation.VectorExtrapolation | None = None


@dataclass
class CampaignResult:
    """Tables (pandas DataFrames) and the inputs behind them."""

    config: CampaignConfig
    sea_states: list[SeaStateInput]
    skipped: pd.DataFrame
    per_sea_state: pd.DataFrame
    per_phase: pd.DataFrame
    extrapolation: pd.DataFrame
    curves: dict[int, list[shear_comparison.ProfileResult]]
    profiles: dict[int, dict[str, extrapolation.Extrapolation]]
    inputs: CampaignInputs


# ---------------------------------------------------------------- 1. inputs


def load_inputs(cfg: CampaignConfig) -> CampaignInputs:
    """Read, classify and pair; raise :class:`ConfigError` if nothing pairs."""
    from estuarywaves import io

    notes = []
    parts = []
    for path in cfg.spectra_files:
        ds = io.read_spectra(path, timezone=cfg.spectra_timezone)
        _require_utc(ds, "spectra")
        parts.append(ds)
    if len(parts) > 1:
        freqs = [p["freq"].values for p in parts]
        if any(f.shape != freqs[0].shape or not np.allclose(f, freqs[0]) for f in freqs):
            raise ConfigError(
                "spectra files have different frequency grids; analyse them as separate campaigns"
            )
        spec = xr.concat(parts, dim="time", data_vars="minimal", coords="minimal",
                         compat="override", join="override").sortby("time")
    else:
        spec = parts[0].sortby("time")
    if cfg.time_offset != pd.Timedelta(0):
        spec = spec.assign_coords(time=spec["time"].values + cfg.time_offset.to_timedelta64())
        notes.append(f"spectra times shifted by {cfg.time_offset} (configured time_offset)")
    if cfg.start is not None or cfg.end is not None:
        t = pd.DatetimeIndex(spec["time"].values)
        keep = np.ones(t.size, bool)
        if cfg.start is not None:
            keep &= t >= cfg.start
        if cfg.end is not None:
            keep &= t <= cfg.end
        notes.append(f"{int(keep.sum())} of {t.size} spectra inside the window "
                     f"{cfg.start} - {cfg.end}")
        spec = spec.isel(time=np.flatnonzero(keep))
        if spec.sizes["time"] == 0:
            raise ConfigError(f"no spectrum lies in the window {cfg.start} - {cfg.end}")
    adcps, phases, pairs = [], [], []
    for path in cfg.adcp_files:
        ds = io.read_adcp(path, timezone=cfg.adcp_timezone, **cfg.geometry)
        _require_utc(ds, "adcp")
        adcps.append(ds)
        phases.append(
            tidal.tidal_phase(ds, flood_direction=cfg.flood_direction, slack_speed=cfg.slack_speed)
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            pairs.append(pairing.pair(spec, ds, tolerance=cfg.tolerance.to_timedelta64()))
    n_paired = sum(int(p["paired"].sum()) for p in pairs)
    if n_paired == 0:
        t_s = (spec["time"].values.min(), spec["time"].values.max())
        spans = [(str(a["time"].values.min()), str(a["time"].values.max())) for a in adcps]
        raise ConfigError(
            f"no spectrum lies within {cfg.tolerance} of an ADCP ensemble: spectra span "
            f"{t_s[0]} - {t_s[1]}, ADCP files span {spans}; check the files or time_offset"
        )
    return CampaignInputs(spec, adcps, phases, pairs, notes)


def _require_utc(ds: xr.Dataset, what: str) -> None:
    try:
        pairing.require_utc(ds, what)
    except ValueError as exc:
        raise ConfigError(str(exc).removeprefix("pair: ")) from None


# ---------------------------------------------------------------- 2. sea states


def _band(ds: xr.Dataset, i: int, band_hz: tuple[float, float]):
    f = ds["freq"].values
    e = ds["efth"].isel(time=i).values
    keep = (f >= band_hz[0]) & (f <= band_hz[1]) & np.isfinite(e)
    return f[keep], np.maximum(e[keep], 0.0)


def _fit_task(payload):
    f, e, band = payload
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fitting.fit_jonswap_1d(f, e, band=band)


def build_sea_states(cfg: CampaignConfig, inputs: CampaignInputs, *, progress: bool = False,
                     client=None):
    """One :class:`SeaStateInput` per paired spectrum, and a table of skipped pairs.

    The JONSWAP fits run through :func:`~estuarywaves.runtime.scaleout.map_tasks`
    (on dask when ``workers > 1``).  Each sea state's water depth comes from
    :func:`estuarywaves.fielddata.water_depth.sea_state_depth` (the ADCP ensemble, then
    the spectra file, then ``[site] depth``); a sea state without a valid
    depth is skipped with the reason.
    """
    spec = inputs.spectra
    if cfg.wave_direction is None and "dir" not in spec:
        raise ConfigError(
            "the spectra carry no wave direction; set [pairing] wave_direction = <degrees from>"
        )
    mean_dir = None
    if cfg.wave_direction is None:
        mean_dir = pairing.mean_wave_direction(spec, band=cfg.band_hz).values
    times = spec["time"].values
    states, skipped, candidates = [], [], []
    for i in range(times.size):
        best = None
        for j, pr in enumerate(inputs.pairs):
            if bool(pr["paired"].values[i]):
                dt = abs(float(pr["dt"].values[i]))
                if best is None or dt < best[0]:
                    best = (dt, j, int(pr["profile_index"].values[i]), float(pr["dt"].values[i]))
        if best is None:
            skipped.append(
                {"index": i, "time": times[i], "reason": "no ADCP ensemble in tolerance"}
            )
            continue
        _, j, ens, dt_pair = best
        f, e = _band(spec, i, cfg.band_hz)
        if f.size < 8 or not np.any(e > 0):
            skipped.append({"index": i, "time": times[i],
                            "reason": f"fewer than 8 valid bins or no energy in {cfg.band_hz} Hz"})
            continue
        wdir = cfg.wave_direction if cfg.wave_direction is not None else float(mean_dir[i])
        if not np.isfinite(wdir):
            skipped.append({"index": i, "time": times[i], "reason": "no mean wave direction"})
            continue
        try:
            z, u = pairing.along_wave_profile(inputs.adcp[j], ens, wdir)
            _, ue, un = pairing.east_north_profile(inputs.adcp[j], ens)
        except ValueError as exc:
            skipped.append({"index": i, "time": times[i], "reason": str(exc)})
            continue
        if cfg.drop_top_bins:
            z, u = z[: -cfg.drop_top_bins], u[: -cfg.drop_top_bins]
            ue, un = ue[: -cfg.drop_top_bins], un[: -cfg.drop_top_bins]
        if z.size < 4:
            skipped.append({"index": i, "time": times[i],
                            "reason": f"only {z.size} good ADCP bins (need 4)"})
            continue
        try:
            depth = water_depth.sea_state_depth(inputs.adcp[j], ens, spec, i, cfg.depth,
                                                depth_source=cfg.depth_source, z_good=z)
        except ValueError as exc:
            skipped.append({"index": i, "time": times[i], "reason": str(exc)})
            continue
        phase = str(inputs.phases[j]["phase"].values[ens])
        candidates.append((i, f, e, wdir, (z, u, ue, un), j, ens, dt_pair, phase, depth))
    fits = map_tasks(_fit_task, [(c[1], c[2], cfg.band_hz) for c in candidates],
                     workers=cfg.workers, scheduler=cfg.scheduler, label="JONSWAP fits",
                     progress=progress, client=client)
    for (i, f, e, wdir, bins, j, ens, dt_pair, phase, depth), fit in zip(candidates, fits,
                                                                           strict=True):
        z, u, ue, un = bins
        fp = fit.params
        fit_d = {"hs": fp["hs"], "fp": fp["fp"], "gamma": fp["gamma"], "r2": fit.r2,
                 "ok": bool(fit.ok), "flags": "|".join(fit.flag_names())}
        omega = 2 * np.pi * f
        if cfg.spectrum == "jonswap":
            if not fit.ok:
                skipped.append({"index": i, "time": times[i],
                                "reason": "JONSWAP fit flagged (spectrum = 'jonswap')"})
                continue
            om = np.linspace(omega[0], omega[-1], 512)
            dens = spectra.jonswap(om, fp["hs"], 2 * np.pi * fp["fp"], fp["gamma"],
                                   fp["sigma_a"], fp["sigma_b"])
        else:
            om, dens = omega, e / (2 * np.pi)
        params = spectra.spectral_parameters(om, dens)
        spread, note = (sea_state_spreading(cfg, spec, i, wdir) if cfg.short_crested
                        else (None, "short-crested analysis off"))
        states.append(
            SeaStateInput(
                index=i, time=times[i], phase=phase, omega=om, density=dens, hs=params.hs,
                tp=2 * np.pi / params.omega_peak, fit=fit_d, wave_dir_from=wdir, z=z, u=u,
                adcp_file=j, ensemble=ens, dt_pair=dt_pair, depth=depth.depth,
                depth_source=depth.source, u_east=ue, u_north=un, spreading=spread,
                spreading_note=note,
            )
        )
    skipped.sort(key=lambda r: r["index"])
    return states, pd.DataFrame(skipped, columns=["index", "time", "reason"])


def sea_state_label(time) -> str:
    """A sea state's time as warnings and tables name it: ``YYYY-MM-DDTHH:MMZ`` (UTC)."""
    return pd.Timestamp(time).strftime("%Y-%m-%dT%H:%MZ")


@contextlib.contextmanager
def sea_state_warnings(time):
    """Re-issue the block's warnings with ``"sea state <time>: "`` in front, in their category.

    The warnings pass the caller's filters as before; only their text gains the
    sea state they concern (:data:`estuarywaves.campaign.warning_summary.SEA_STATE_PREFIX`).
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    label = sea_state_label(time)
    for w in caught:
        warnings.warn_explicit(f"{SEA_STATE_PREFIX}{label}: {w.message}", w.category,
                               w.filename, w.lineno)


def continuations(
    cfg: CampaignConfig, state: SeaStateInput
) -> dict[str, extrapolation.Extrapolation]:
    """The configured surface continuations of the sea state's profile.

    The shifted and zero-shear continuations represent the bins by a smoothing
    spline with ``s = n σ²`` (``σ = noise_m_s``, ``n`` bins): measured profiles are
    noisy and an interpolating spline turns noise into spurious shear.
    """
    wp = 2 * np.pi / state.tp
    out = {}
    smoothing = state.z.size * cfg.noise_m_s**2
    for m in cfg.methods:
        kw = {"degree": cfg.polynomial_degree} if m == "polynomial" else {"smoothing": smoothing}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            out[m] = extrapolation.extrapolate(state.z, state.u, m, omega=np.array([wp]), g=G,
                                               **kw)
    return out


#: Directions of the campaign's ``D(θ; f)`` grid (uniform on ``[0, 2π)``).
SPREADING_DIRECTIONS = 360


def sea_state_spreading(
    cfg: CampaignConfig, spec: xr.Dataset, i: int, wave_dir_from: float
) -> tuple[short_crested.SeaStateSpread | None, str]:
    """The directional distribution of spectrum ``i`` in the band, engine convention.

    In order of preference: the file's moments ``a1 … b2`` (``cfg.spreading``:
    maximum entropy or cos-2s); the file's mean direction and spread per
    frequency (cos-2s with ``r1 = 1 − σ²/2``, ``σ`` the circular spread in
    radians, ``s = r1/(1 − r1)``); the configured ``spread_s`` about the mean
    wave direction (an assumption, said so in ``source``).  Frequencies where
    the file's values are missing take the assumption, or the nearest valid
    frequency's distribution, and the note counts them.  Returns
    ``(None, reason)`` when there is nothing to build it from.
    """
    f = spec["freq"].values
    keep = (f >= cfg.band_hz[0]) & (f <= cfg.band_hz[1])
    f = f[keep]
    theta = np.arange(SPREADING_DIRECTIONS) * (2.0 * np.pi / SPREADING_DIRECTIONS)
    theta_mean = float(directions.nautical_from_to_engine(wave_dir_from))

    def values(name):
        return np.asarray(spec[name].isel(time=i).values, dtype=float)[keep]

    d, source = None, ""
    if all(m in spec for m in ("a1", "b1", "a2", "b2")):
        mom = directions.moments_nautical_to_engine(*(values(m) for m in ("a1", "b1", "a2", "b2")))
        ok = np.all(np.isfinite(np.stack(mom)), axis=0)
        if ok.any():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", spreading.SpreadingWarning)
                d = np.full((f.size, theta.size), np.nan)
                d[ok] = spreading.from_moments(theta, *(m[ok] for m in mom), method=cfg.spreading)
            source = f"{cfg.spreading} from the file's a1..b2"
    elif "dir" in spec and "spread" in spec:
        sigma = np.deg2rad(values("spread"))
        r1 = np.clip(1.0 - 0.5 * sigma**2, 0.0, spreading.R1_MAX)
        th1 = directions.nautical_from_to_engine(values("dir"))
        ok = np.isfinite(r1) & np.isfinite(th1) & (sigma > 0)
        if ok.any():
            d = np.full((f.size, theta.size), np.nan)
            d[ok] = spreading.cos2s(theta, th1[ok], r1[ok] / (1.0 - r1[ok]))
            source = "cos-2s from the file's mean direction and spread"
    if d is None:
        if cfg.spread_s is None:
            return None, ("no directional spread in the spectra and no [simulation] spread_s: "
                          "short-crested analysis skipped")
        d = spreading.cos2s(theta, np.full(f.size, theta_mean), np.full(f.size, cfg.spread_s))
        return (short_crested.SeaStateSpread(2 * np.pi * f, theta, d, theta_mean,
                                        f"cos-2s, s = {cfg.spread_s:g} (assumed)",
                                        cfg.directions), "")
    missing = ~np.all(np.isfinite(d), axis=1)
    note = ""
    if missing.any():
        good = np.flatnonzero(~missing)
        nearest = good[np.abs(good[None, :] - np.flatnonzero(missing)[:, None]).argmin(axis=1)]
        d[missing] = d[nearest]
        note = (f"{int(missing.sum())} of {f.size} frequencies without directional data "
                "take the nearest frequency's distribution")
    return short_crested.SeaStateSpread(2 * np.pi * f, theta, d, theta_mean, source,
                                   cfg.directions), note


def vector_continuation(cfg: CampaignConfig, state: SeaStateInput):
    """The primary continuation of both current components (engine frame, surface frame)."""
    wp = 2 * np.pi / state.tp
    m = cfg.primary
    kw = ({"degree": cfg.polynomial_degree} if m == "polynomial"
          else {"smoothing": state.z.size * cfg.noise_m_s**2})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return extrapolation.extrapolate_vector(state.z, state.u_east, state.u_north, m,
                                                omega=np.array([wp]), g=G, **kw)


def short_crested_jobs(cfg: CampaignConfig, state: SeaStateInput) -> list:
    """``(name, profile)`` of the short-crested analyses: shear-free, then the primary
    continuation as a vector current (empty without a directional distribution)."""
    if state.spreading is None:
        return []
    jobs = [("no_shear" + short_crested.SPREAD_SUFFIX, profiles.uniform())]
    if state.vector is not None:
        jobs.append((cfg.primary + short_crested.SPREAD_SUFFIX, state.vector.profile))
    return jobs


def sea_state_seed(seed: int, index: int) -> int:
    """Ensemble seed of sea state ``index``: ``SeedSequence(seed, spawn_key=(index,))``."""
    ss = np.random.SeedSequence(int(seed), spawn_key=(int(index),))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


# ---------------------------------------------------------------- 3. screening


def _screen_task(payload):
    omega, density, profs, depth, deep_reference = payload
    settings = shear_comparison.SimulationSettings(realisations=0)
    return shear_comparison.analyse_sea_state(omega, density, profs, settings, g=G, depth=depth,
                                              deep_reference=deep_reference)


def _simulate_task(payload):
    omega, density, name, prof, settings, depth, spread = payload
    if spread is not None:
        return short_crested.analyse_short_crested(omega, density, name, prof, spread, settings,
                                                   g=G, depth=depth)
    return shear_comparison.analyse_job(omega, density, name, prof, settings, g=G, depth=depth)


def deep_reference(cfg: CampaignConfig) -> tuple[str, ...]:
    """Profiles also analysed in deep water on finite-depth sea states: the shear-free
    reference and the primary continuation (what the deep-water assumption predicts)."""
    return ("no_shear", cfg.primary)


def screen(cfg, states, extraps, *, progress=False, client=None):
    """Narrow-band results for every sea state: ``{index: [ProfileResult, ...]}``."""
    payloads = [
        (s.omega, s.density, {m: e.profile for m, e in extraps[s.index].items()}, s.depth,
         deep_reference(cfg))
        for s in states
    ]
    out = map_tasks(_screen_task, payloads, workers=cfg.workers, scheduler=cfg.scheduler,
                    label="screening", progress=progress, client=client)
    return {s.index: r for s, r in zip(states, out, strict=True)}


def select_for_ensembles(cfg, states, screened) -> list[int]:
    """Sea states for the Monte Carlo ensembles (at most ``max_ensembles``).

    Within each tidal phase the sea states are ranked by the narrow-band
    ``|λ₃(primary)/λ₃(no shear) − 1|``; phases take turns (ebb, flood, slack,
    unknown) until the budget is spent.  Returns spectrum indices, sorted.
    """
    budget = cfg.max_ensembles if cfg.realisations > 0 else 0
    ranked: dict[str, list[tuple[float, int]]] = {}
    for s in states:
        res = {r.profile: r for r in screened[s.index]}
        change = abs(res[cfg.primary].nb_skewness / res["no_shear"].nb_skewness - 1.0)
        ranked.setdefault(s.phase, []).append((change, s.index))
    for v in ranked.values():
        v.sort(key=lambda x: (-x[0], x[1]))
    order = [p for p in ("ebb", "flood", "slack", "unknown") if p in ranked]
    chosen: list[int] = []
    while len(chosen) < budget and any(ranked[p] for p in order):
        for p in order:
            if ranked[p] and len(chosen) < budget:
                chosen.append(ranked[p].pop(0)[1])
    return sorted(chosen)


def _ensemble_cost(payload) -> float:
    """Relative cost of an ensemble task: the kernels dominate it, the directional ones most,
    those of a curved profile more than the closed form of an uncurved one."""
    if payload[6] is not None:
        return 8.0
    return 1.0 if getattr(payload[3], "is_linear", False) else 4.0


def simulate_selected(cfg, states, extraps, selected, *, progress=False, client=None):
    """Monte Carlo ensembles of the selected sea states: ``{index: [ProfileResult, ...]}``."""
    by_index = {s.index: s for s in states}
    payloads, counts = [], []
    for i in selected:
        s = by_index[i]
        settings = shear_comparison.SimulationSettings(
            n_components=cfg.n_components,
            realisations=cfg.realisations,
            duration_peak_periods=cfg.duration_peak_periods,
            steps_per_peak_period=cfg.steps_per_peak_period,
            seed=sea_state_seed(cfg.seed, i),
            workers=1,
        )
        # one task per profile (the shear-free reference first), so that the workers
        # share the ensembles evenly; each profile's numbers depend only on the seed
        jobs = shear_comparison.sea_state_jobs(
            {m: e.profile for m, e in extraps[i].items()}, s.depth, deep_reference(cfg)
        )
        payloads += [(s.omega, s.density, name, prof, settings, depth, None)
                     for name, prof, depth in jobs]
        # the short-crested sea on the vector current (the same seed)
        sc_jobs = short_crested_jobs(cfg, s)
        payloads += [(s.omega, s.density, name, prof, settings, s.depth, s.spreading)
                     for name, prof in sc_jobs]
        counts.append(len(jobs) + len(sc_jobs))
    # longest tasks first, so that no worker is left with a long one at the end; the
    # results come back in payload order whatever the order of execution
    order = sorted(range(len(payloads)), key=lambda i: -_ensemble_cost(payloads[i]))
    done = map_tasks(_simulate_task, [payloads[i] for i in order], workers=cfg.workers,
                     scheduler=cfg.scheduler, label="ensembles", progress=progress,
                     client=client, batch_size=1)
    out = [None] * len(payloads)
    for i, r in zip(order, done, strict=True):
        out[i] = r
    results, pos = {}, 0
    for i, n in zip(selected, counts, strict=True):
        results[i] = out[pos : pos + n]
        pos += n
    return results


# ---------------------------------------------------------------- 5. tables


def _mean_ci(values: NDArray[np.float64], alpha: float = 0.05) -> tuple[float, float, float]:
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (np.nan, np.nan, np.nan)
    if v.size == 1:
        return (float(v[0]), np.nan, np.nan)
    from statsmodels.stats.weightstats import DescrStatsW

    d = DescrStatsW(v)
    lo, hi = d.tconfint_mean(alpha)
    return (float(d.mean), float(lo), float(hi))


def _pooled_rogue(counts: list[tuple[int, int]], alpha: float = 0.05):
    from statsmodels.stats.proportion import proportion_confint

    k = sum(c for c, _ in counts)
    n = sum(m for _, m in counts)
    if n == 0:
        return (np.nan, np.nan, np.nan, 0, 0)
    lo, hi = proportion_confint(k, n, alpha=alpha, method="wilson")
    return (k / n, float(lo), float(hi), k, n)


def _phase_statistics(sel: pd.DataFrame, free: pd.DataFrame, prefix: str = "") -> dict:
    """Risk-table statistics of one phase: profile rows ``sel`` against shear-free ``free``.

    Mean narrow-band and Monte Carlo skewness changes with t-intervals over sea
    states, pooled rogue probabilities with Wilson intervals, Forristall's
    shear-free reference; keys prefixed with ``prefix``.
    """
    ens = sel["ensemble"].to_numpy(dtype=bool)
    fens = free["ensemble"].to_numpy(dtype=bool)
    nb = _mean_ci(sel["nb_skewness_change"].values)
    mc = _mean_ci(sel.loc[ens, "mc_skewness_change"].values)
    rs = _pooled_rogue(list(zip(sel.loc[ens, "mc_rogue_count"], sel.loc[ens, "mc_crests"],
                                strict=True)))
    rf = _pooled_rogue(list(zip(free.loc[fens, "mc_rogue_count"], free.loc[fens, "mc_crests"],
                                strict=True)))
    out = {
        "nb_skewness_change": nb[0], "nb_skewness_change_lo": nb[1],
        "nb_skewness_change_hi": nb[2],
        "nb_skewness_no_shear": float(free["nb_skewness"].mean()),
        "nb_rogue_no_shear": float(free["nb_rogue"].mean()),
        "nb_rogue_shear": float(sel["nb_rogue"].mean()),
        "mc_skewness_change": mc[0], "mc_skewness_change_lo": mc[1],
        "mc_skewness_change_hi": mc[2],
        "mc_skewness_no_shear": float(free.loc[fens, "mc_skewness"].mean()),
        "mc_rogue_no_shear": rf[0], "mc_rogue_no_shear_lo": rf[1], "mc_rogue_no_shear_hi": rf[2],
        "mc_rogue_shear": rs[0], "mc_rogue_shear_lo": rs[1], "mc_rogue_shear_hi": rs[2],
        "mc_rogue_ratio": rs[0] / rf[0] if rf[0] else np.nan,
        "mc_crests": int(rs[4]),
        "forristall_rogue_no_shear": float(free["forristall_rogue"].mean()),
    }
    return {prefix + k: v for k, v in out.items()}


def _veering_columns(state: SeaStateInput) -> dict[str, float]:
    """The veering report of the sea state's vector continuation (NaN without one).

    Angles in degrees, counter-clockwise from east: the direction of the peak
    wave's weighted mean shear against the mean wave direction (towards),
    and the turn of the current from the deepest to the shallowest bin.
    """
    keys = ("shear_wave_angle_deg", "veering_total_deg", "shear_along_1_s", "shear_cross_1_s",
            "z_effective_m")
    if state.vector is None:
        return {k: np.nan for k in keys}
    rep = veering.veering(state.vector.profile, 2 * np.pi / state.tp,
                          float(directions.nautical_from_to_engine(state.wave_dir_from)),
                          state.depth, G, surface_current=state.vector.surface_current)
    return dict(zip(keys, (float(np.rad2deg(rep.shear_wave_angle)),
                           float(np.rad2deg(rep.veering_total)), rep.shear_along,
                           rep.shear_cross, rep.z_effective), strict=True))


def summarise(cfg, states, extraps, screened, simulated):
    """Per-sea-state, per-phase and continuation-comparison tables."""
    rows = []
    for s in states:
        results = simulated.get(s.index, screened[s.index])
        ext = extraps[s.index]
        veer = _veering_columns(s)  # one per sea state, the same in each of its rows
        for r in results:
            row = {
                "index": s.index,
                "time": pd.Timestamp(s.time),
                "phase": s.phase,
                "hs_m": s.hs,
                "tp_s": s.tp,
                "wave_dir_from_deg": s.wave_dir_from,
                "depth_m": np.nan if s.depth is None else s.depth,
                "depth_source": s.depth_source,
                "jonswap_gamma": s.fit["gamma"],
                "jonswap_r2": s.fit["r2"],
                "jonswap_ok": s.fit["ok"],
                "jonswap_flags": s.fit.get("flags", ""),
                "z_top_m": float(s.z[-1]),
                "ensemble": s.index in simulated,
                "spreading_source": "" if s.spreading is None else s.spreading.source,
                "spreading_note": s.spreading_note,
            }
            row.update(veer)
            row.update(r.as_row())
            row["validity"] = validity_flags(r)
            row["continuation_note"] = ""
            if r.profile in ext:
                e = ext[r.profile]
                row["surface_current_m_s"] = e.surface_current
                row["shear_fraction_above"] = float(e.shear_fraction_above[0])
                span = float(np.ptp(s.u))
                jump = abs(e.surface_current - float(s.u[-1]))
                notes = []
                if jump > max(span, 0.05):
                    notes.append(
                        f"continued surface current differs from the top bin by {jump:.2g} m/s, "
                        f"more than the measured range {span:.2g} m/s: unreliable"
                    )
                # departures of the fit from the bins (above the top bin only where the fit
                # itself is the continuation)
                notes += profiles.departures(e.profile, above=r.profile == "polynomial")
                row["continuation_note"] = "; ".join(notes)
            rows.append(row)
    per = pd.DataFrame(rows)
    if per.empty:
        return per, pd.DataFrame(), pd.DataFrame()
    # changes relative to the shear-free reference on the same depth (deep rows: deep)
    deep_row = per["profile"].str.endswith(shear_comparison.DEEP_SUFFIX)
    spread_row = per["profile"].str.endswith(short_crested.SPREAD_SUFFIX)
    reference = np.where(deep_row, "no_shear" + shear_comparison.DEEP_SUFFIX,
                         np.where(spread_row, "no_shear" + short_crested.SPREAD_SUFFIX,
                                  "no_shear"))
    free = per.set_index(["index", "profile"])
    keys = list(zip(per["index"], reference, strict=True))
    for col, ratio in (("nb_skewness", "nb_skewness_change"), ("nb_rogue", "nb_rogue_ratio"),
                       ("mc_skewness", "mc_skewness_change"), ("mc_rogue", "mc_rogue_ratio")):
        ref = free[col].reindex(keys).to_numpy(dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            value = per[col].to_numpy(dtype=float) / ref
        per[ratio] = value - (1.0 if "change" in ratio else 0.0)
    # per-phase risk table for the primary continuation
    phase_rows = []
    deep = shear_comparison.DEEP_SUFFIX
    for phase in ("ebb", "flood", "slack", "unknown"):
        sel = per[(per["phase"] == phase) & (per["profile"] == cfg.primary)]
        if sel.empty:
            continue
        in_phase = per[per["phase"] == phase]
        ens = sel["ensemble"].values
        row = {
            "phase": phase,
            "sea_states": int(len(sel)),
            "ensembles": int(ens.sum()),
            "hs_mean_m": float(sel["hs_m"].mean()),
            "depth_mean_m": float(sel["depth_m"].mean()),
            "kp_h_mean": float(sel["kp_h"].mean()),
            "invalid_sea_states": int((~sel["valid"].astype(bool)).sum()),
            "surface_shear_mean_1_s": float(sel["surface_shear"].mean()),
            "kp_shift_mean": float(sel["kp_shift"].mean()),
        }
        # the measured depth, and the deep-water assumption for the same sea states
        for prefix, suffix in (("", ""), ("deep_", deep)):
            row.update(_phase_statistics(
                in_phase[in_phase["profile"] == cfg.primary + suffix],
                in_phase[in_phase["profile"] == "no_shear" + suffix], prefix))
        # short-crested: the measured spread on the vector current, against the
        # shear-free short-crested sea, on the sea states that have both
        spread = short_crested.SPREAD_SUFFIX
        sc_sel = in_phase[in_phase["profile"] == cfg.primary + spread]
        sc_free = in_phase[in_phase["profile"] == "no_shear" + spread]
        row["short_crested_sea_states"] = int(len(sc_sel))
        row["shear_wave_angle_mean_deg"] = float(sel["shear_wave_angle_deg"].mean())
        row["veering_total_mean_deg"] = float(sel["veering_total_deg"].mean())
        if len(sc_sel) and len(sc_free):
            row.update(_phase_statistics(sc_sel, sc_free, "sc_"))
            # what spreading alone does to the shear-free skewness (same sea states)
            lc_free = in_phase[(in_phase["profile"] == "no_shear")
                               & in_phase["index"].isin(sc_free["index"])]
            row["sc_spreading_skewness_ratio"] = float(
                sc_free["mc_skewness"].mean() / lc_free["mc_skewness"].mean())
        row["omission_flagged"] = int(sel.loc[ens, "omission_flag"].astype(bool).sum())
        row["omission_skewness_max"] = float(np.nanmax(np.abs(np.concatenate(
            [[0.0], sel.loc[ens, "omission_skewness_lo"].values,
             sel.loc[ens, "omission_skewness_hi"].values]))))
        phase_rows.append(row)
    per_phase = pd.DataFrame(phase_rows)
    # continuation comparison
    comp_cols = ["index", "time", "phase", "profile", "kp_shift", "delta_max", "surface_shear",
                 "nb_skewness", "nb_skewness_change", "mc_skewness", "mc_skewness_se",
                 "critical_pairs", "omission_skewness", "omission_skewness_lo",
                 "omission_skewness_hi", "omission_flag",
                 "mc_skewness_change", "mc_rogue", "mc_rogue_ratio"]
    comp = per[(per["profile"] != "no_shear") & ~deep_row & ~spread_row][comp_cols]
    comp = comp.reset_index(drop=True)
    return per, per_phase, comp


def reasons_summary(reasons: Iterable[str]) -> str:
    """Reasons that differ only in their numbers and times, counted once each.

    ``"73 × water depth 1.00 m (config) at 2019-01-18 00:00:00 is shallower
    than ... (e.g.)"``: the count and the first reason of each kind.
    """
    groups: dict[str, list[str]] = {}
    for reason in reasons:
        groups.setdefault(re.sub(r"\d+(?:[.:-]\d+)*", "#", str(reason)), []).append(str(reason))
    return "; ".join(f"{len(v)} × {v[0]}" + (" (e.g.)" if len(v) > 1 else "")
                     for v in groups.values())


def run_campaign(
    cfg: CampaignConfig,
    *,
    progress: bool = False,
    before_ensembles: Callable[[CampaignConfig, list[SeaStateInput], list[int]], None]
    | None = None,
) -> CampaignResult:
    """Load, pair, screen, simulate and summarise (see the module docstring).

    ``progress`` draws a bar with the time left on stderr for the fits, the
    screening and the ensembles (default: silent, as the command line with
    ``--quiet``).

    ``before_ensembles(cfg, states, selected)``, if given, is called after the
    screening and before the Monte Carlo ensembles (e.g. to estimate their
    cost and refuse what cannot fit).  With ``workers > 1`` one pool of
    worker processes serves every step.  The ``workers`` are the cores the
    campaign uses: each process runs its compiled kernel solves and its BLAS
    on one thread (:func:`estuarywaves.runtime.threads.single_threaded`, unless the
    caller set :data:`estuarywaves.runtime.threads.solver_threads`).
    """
    if solver_threads.get() is not None:
        return _run_campaign(cfg, progress, before_ensembles)
    with single_threaded():
        return _run_campaign(cfg, progress, before_ensembles)


def _run_campaign(cfg, progress, before_ensembles) -> CampaignResult:
    inputs = load_inputs(cfg)
    with cluster(cfg.workers, cfg.scheduler) as client:
        states, skipped = build_sea_states(cfg, inputs, progress=progress, client=client)
        if not states:
            raise ConfigError(
                f"none of the {int(sum(int(p['paired'].sum()) for p in inputs.pairs))} paired "
                f"spectra is usable: {reasons_summary(skipped['reason'])}"
            )
        extraps, usable = {}, []
        extra_skips = []
        for s in states:
            with sea_state_warnings(s.time):
                try:
                    extraps[s.index] = continuations(cfg, s)
                    usable.append(s)
                except ValueError as exc:
                    extra_skips.append({"index": s.index, "time": s.time, "reason": str(exc)})
                    continue
                try:
                    if s.spreading is not None:
                        s.vector = vector_continuation(cfg, s)
                except ValueError as exc:
                    s.spreading_note = f"no vector continuation of the current: {exc}"
        if extra_skips:
            skipped = pd.concat([skipped, pd.DataFrame(extra_skips)], ignore_index=True)
        states = usable
        if not states:
            raise ConfigError(
                f"no profile could be continued to the surface: {extra_skips[:3]}"
            )
        screened = screen(cfg, states, extraps, progress=progress, client=client)
        selected = select_for_ensembles(cfg, states, screened)
        if before_ensembles is not None:
            before_ensembles(cfg, states, selected)
        simulated = simulate_selected(cfg, states, extraps, selected, progress=progress,
                                      client=client)
    per, per_phase, comp = summarise(cfg, states, extraps, screened, simulated)
    return CampaignResult(cfg, states, skipped, per, per_phase, comp, simulated, extraps, inputs)
