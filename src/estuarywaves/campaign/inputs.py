"""A campaign's inputs: its files read and paired, and one sea state per usable pair.

The first two steps of a campaign (:mod:`estuarywaves.campaign.pipeline` chains them
with the others):

1. :func:`load_inputs` reads the spectra and ADCP files, classifies every
   ADCP ensemble as ebb / flood / slack (:func:`estuarywaves.fielddata.tidal.tidal_phase`)
   and pairs every spectrum with the nearest ensemble in time
   (:func:`estuarywaves.fielddata.pairing.pair`).  A campaign whose records overlap
   nowhere in time is an error, raised before any computation.
2. :func:`build_sea_states` makes one :class:`SeaStateInput` per pair: the
   spectrum in the chosen band, its JONSWAP fit, the mean wave direction, the
   ADCP profile projected on the wave propagation direction and, for the
   short-crested analysis, the directional distribution
   (:func:`sea_state_spreading`).  Pairs that cannot be used (no good bin, no
   energy in the band) are listed with the reason, never dropped silently.

Each sea state's profile is then continued to the surface (:func:`continuations`,
and :func:`vector_continuation` for both components of the current).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.campaign import short_crested
from estuarywaves.campaign.config import CampaignConfig, ConfigError
from estuarywaves.fielddata import (
    extrapolation,
    jonswap_fit,
    pairing,
    tidal,
    water_depth,
)
from estuarywaves.physics.profiles import Profile
from estuarywaves.runtime.scaleout import map_tasks
from estuarywaves.seas import directions, spectra, spreading

__all__ = [
    "CampaignInputs",
    "SeaStateInput",
    "load_inputs",
    "build_sea_states",
]

#: Gravity of every campaign computation, m/s².
G = 9.81


@dataclass
class CampaignInputs:
    """Everything read from the campaign's files."""

    spectra: xr.Dataset
    adcp: list[xr.Dataset]
    phases: list[xr.Dataset]
    pairs: list[xr.Dataset]
    notes: list[str] = field(default_factory=list)
    #: Frame of each spectra file (``"earth"`` or ``"surface"``), in ``cfg.spectra_files`` order.
    frames: list[str] = field(default_factory=list)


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
    frame : str
        ``"earth"`` (a moored buoy: ``omega`` are absolute frequencies, mapped
        to the surface frame per continuation by
        :mod:`estuarywaves.campaign.predictions`) or ``"surface"`` (a drifter:
        ``omega`` are intrinsic).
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
    frame: str = "surface"



# ---------------------------------------------------------------- inputs


def load_inputs(cfg: CampaignConfig) -> CampaignInputs:
    """Read, classify and pair; raise :class:`ConfigError` if nothing pairs."""
    import estuarywaves.io as io

    notes = []
    parts = []
    frames = []
    for n, path in enumerate(cfg.spectra_files):
        ds = io.read_spectra(path, timezone=cfg.spectra_timezone)
        _require_utc(ds, "spectra")
        frame = cfg.spectra_frame(n, ds.attrs.get("frame"))
        frames.append(frame)
        ds = ds.assign(frame=("time", np.full(ds.sizes["time"], frame)))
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
    return CampaignInputs(spec, adcps, phases, pairs, notes, frames)


def _require_utc(ds: xr.Dataset, what: str) -> None:
    try:
        pairing.require_utc(ds, what)
    except ValueError as exc:
        raise ConfigError(str(exc).removeprefix("pair: ")) from None


# ---------------------------------------------------------------- sea states


def _band(ds: xr.Dataset, i: int, band_hz: tuple[float, float]):
    f = ds["freq"].values
    e = ds["efth"].isel(time=i).values
    keep = (f >= band_hz[0]) & (f <= band_hz[1]) & np.isfinite(e)
    return f[keep], np.maximum(e[keep], 0.0)


@dataclass(frozen=True, eq=False)
class FitTask:
    """One spectrum's JONSWAP fit: ``freq`` (Hz), ``density`` (m²/Hz) and the fit ``band`` (Hz)."""

    freq: NDArray[np.float64]
    density: NDArray[np.float64]
    band: tuple[float, float]


def _fit_task(task: FitTask):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return jonswap_fit.fit_jonswap_1d(task.freq, task.density, band=task.band)


def build_sea_states(cfg: CampaignConfig, inputs: CampaignInputs, *, progress: bool = False,
                     client: Any = None) -> tuple[list[SeaStateInput], pd.DataFrame]:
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
    fits = map_tasks(_fit_task, [FitTask(c[1], c[2], cfg.band_hz) for c in candidates],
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
                spreading_note=note, frame=str(spec["frame"].values[i]),
            )
        )
    skipped.sort(key=lambda r: r["index"])
    return states, pd.DataFrame(skipped, columns=["index", "time", "reason"])


def continuations(
    cfg: CampaignConfig, state: SeaStateInput
) -> dict[str, extrapolation.Extrapolation]:
    """The configured surface continuations of the sea state's profile
    (:func:`continue_profile` with the campaign's methods, degree and noise)."""
    return continue_profile(state.z, state.u, state.tp, cfg.methods, cfg.polynomial_degree,
                            cfg.noise_m_s)


def continue_profile(
    z: NDArray[np.float64], u: NDArray[np.float64], tp: float, methods: tuple[str, ...],
    degree: int, noise_m_s: float,
) -> dict[str, extrapolation.Extrapolation]:
    """Surface continuations of one profile's good bins, by method.

    The shifted and zero-shear continuations represent the bins by a smoothing
    spline with ``s = n σ²`` (``σ = noise_m_s``, ``n`` bins): measured profiles are
    noisy and an interpolating spline turns noise into spurious shear.  ``tp``
    (s) is the peak period of the diagnostics, ``degree`` the polynomial's.
    """
    wp = 2 * np.pi / tp
    out = {}
    smoothing = z.size * noise_m_s**2
    for m in methods:
        kw = {"degree": degree} if m == "polynomial" else {"smoothing": smoothing}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            out[m] = extrapolation.extrapolate(z, u, m, omega=np.array([wp]), g=G, **kw)
    return out


def continued_profile(z: NDArray[np.float64], u: NDArray[np.float64], method: str, degree: int,
                      noise_m_s: float) -> Profile:
    """The profile of ``continue_profile(z, u, tp, (method,), degree, noise_m_s)[method]``
    in the bins' frame (before the surface shift), without its diagnostics
    (:func:`estuarywaves.fielddata.extrapolation.continued`)."""
    kw = ({"degree": degree} if method == "polynomial"
          else {"smoothing": z.size * noise_m_s**2})
    return extrapolation.continued(z, u, method, **kw)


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
                                        cfg.directions, _frequency_bins(cfg, f.size)), "")
    missing = ~np.all(np.isfinite(d), axis=1)
    note = ""
    if missing.any():
        good = np.flatnonzero(~missing)
        nearest = good[np.abs(good[None, :] - np.flatnonzero(missing)[:, None]).argmin(axis=1)]
        d[missing] = d[nearest]
        note = (f"{int(missing.sum())} of {f.size} frequencies without directional data "
                "take the nearest frequency's distribution")
    return short_crested.SeaStateSpread(2 * np.pi * f, theta, d, theta_mean, source,
                                   cfg.directions, _frequency_bins(cfg, f.size)), note


def _frequency_bins(cfg: CampaignConfig, in_band: int) -> int:
    """Frequency bins of the short-crested Monte Carlo sea: the file's ``in_band``
    frequencies (``short_crested_frequencies = "file"``), or the configured number."""
    n = cfg.short_crested_frequencies
    return max(2, int(in_band)) if n == "file" else int(n)


def vector_continuation(cfg: CampaignConfig, state: SeaStateInput
                        ) -> extrapolation.VectorExtrapolation:
    """The primary continuation of both current components (engine frame, surface frame)."""
    wp = 2 * np.pi / state.tp
    m = cfg.primary
    kw = ({"degree": cfg.polynomial_degree} if m == "polynomial"
          else {"smoothing": state.z.size * cfg.noise_m_s**2})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return extrapolation.extrapolate_vector(state.z, state.u_east, state.u_north, m,
                                                omega=np.array([wp]), g=G, **kw)
