"""Measured statistics of an elevation record held against the predictions for its sensor.

:func:`validate_block` does one block (a campaign can call it per block, with
the block's spectrum and its paired current profile); :func:`validate_record`
cuts a record into blocks, pools them and states the power of the test.

Per block, from the block's full-band spectrum (the spectra file's at the block
start, else the block's own Welch spectrum) and the current profile (surface
frame; none: no current), for the sensor that measured
(:func:`estuarywaves.campaign.sensor_predictions.sensor_record`, the one
implementation the campaign uses too):

* the predicted skewness is the converged leading order
  ``λ₃ = 3 E[ζ₁²ζ₂]/σ³`` of the kernels of the sensor's record, with ``σ²``
  the block's measured variance, for ``fixed``, ``surface_following``,
  ``waverider``, ``spotter`` and the shear-free sea; the exact finite-``N``
  skewness of the second-order model on the wave band alone
  (``predicted_skewness_exact_band``) is a labelled sensitivity;
* the same band on both sides (:mod:`estuarywaves.records.band_split`,
  :mod:`estuarywaves.theory.band_skewness`): the wave band
  ``[band_lo_hz, band_hi_hz)`` (edges from the spectrum,
  :func:`~estuarywaves.records.band_split.band_edges`, or given) and the
  low-frequency part below it, measured on the record and predicted with the
  same zero-phase filters on the model: the wave band's skewness and the
  low-frequency contribution ``3 E[η_W² η_L]/σ³``, long-crested and, with a
  directional spread, short-crested (Eulerian kernels of the directional sea,
  filtered like the sensor's record);
* with a current (:mod:`estuarywaves.campaign.validation_current`): the
  sheared current, the depth-uniform current of the same ``U(0)`` and no
  current, the spectrum mapped to the engine's frame as the campaign maps it;
* the plausibility of the block as a sea
  (:mod:`estuarywaves.records.block_plausibility`): a block that fails is
  ``suspect`` with its reason; by default it is left out of every pooled
  statistic;
* the crest exceedance: exact, the second-order crest tail of the sensor's
  record on the components of the ensemble
  (:func:`estuarywaves.theory.second_order_tails`, with the quadrature
  kernels of a filter without linear phase); by Monte Carlo (an ensemble of
  records of the block's length and sample rate, for the chosen sensor, on
  the components of the full-band spectrum, whose band the row states);
  Forristall 2-D and 3-D, Tayfun (``A⁺(ω_m, ω_m)``) and Rayleigh as
  references.

Pooled: per model, ``χ² = Σ ((λ₃ − λ̂₃)/SE)²`` over the blocks (with its
p-value, ``n`` degrees of freedom) and the z-score of the inverse-variance
weighted mean difference.  Power: with a per-block SE ``s`` (rms over blocks)
and a mean predicted difference ``Δ`` between two models, ``n = (2 s/|Δ|)²``
blocks separate them at 2σ.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import xarray as xr
from scipy.stats import chi2

from estuarywaves.campaign import validation_current
from estuarywaves.campaign.sensor_predictions import record_skewness, sensor_record
from estuarywaves.physics.profiles import uniform
from estuarywaves.records.band_split import band_edges, band_moments
from estuarywaves.records.block_plausibility import PlausibilityOptions, block_plausibility
from estuarywaves.records.block_statistics import (
    EXCEEDANCE_LEVELS,
    BlockStatistics,
    block_edges,
    block_statistics,
)
from estuarywaves.seas.ensemble import StatisticsOptions, run_ensemble
from estuarywaves.seas.record_statistics import rogue_probability
from estuarywaves.seas.sensors import SENSOR_MODELS, Response
from estuarywaves.theory.band_skewness import band_skewness
from estuarywaves.theory.exact_tails import second_order_tails
from estuarywaves.theory.forristall import forristall_crest_exceedance, forristall_parameters
from estuarywaves.theory.narrow_band import crest_exceedance, rayleigh_crest_exceedance

__all__ = ["BlockValidation", "ValidationResult", "validate_block", "validate_record",
           "CREST_MODELS", "BAND_MODELS"]

#: Crest-exceedance predictions, by column suffix.
CREST_MODELS = ("exact", "mc", "forristall_2d", "forristall_3d", "tayfun", "rayleigh")
#: Band comparisons of the pooled table: (model, measured column, its SE, predicted column).
BAND_MODELS = (
    ("wave_band", "measured_wave_band_skewness", "measured_wave_band_skewness_se",
     "predicted_wave_band_skewness"),
    ("low_frequency", "measured_low_frequency_contribution",
     "measured_low_frequency_contribution_se", "predicted_low_frequency_contribution"),
    ("low_frequency_short_crested", "measured_low_frequency_contribution",
     "measured_low_frequency_contribution_se",
     "predicted_low_frequency_contribution_short_crested"),
)


@dataclass
class BlockValidation:
    """One block: a row of the block table and its crest-exceedance rows."""

    row: dict
    crest: pd.DataFrame
    measured: BlockStatistics = field(repr=False)


@dataclass
class ValidationResult:
    """Tables of :func:`validate_record` (column names without units; see ``write_csv``)."""

    blocks: pd.DataFrame
    crest_blocks: pd.DataFrame
    crest: pd.DataFrame
    pooled: pd.DataFrame
    power: dict
    parameters: dict
    summary: str = ""


def _spectrum_omega(freq, density):
    f = np.asarray(freq, dtype=float)
    e = np.asarray(density, dtype=float)
    ok = np.isfinite(e) & (f > 0)
    f, e = f[ok], np.maximum(e[ok], 0.0)
    if f.size < 4 or not np.any(e > 0):
        raise ValueError("spectrum has fewer than 4 valid bins")
    return 2.0 * np.pi * f, e / (2.0 * np.pi)


def _band_rows(row: dict, rec, sigma: float, sigma_wave: float, lo: float, hi: float,
               suffix: str = "") -> None:
    """The predicted band columns of one record's sea (``suffix`` names the prediction)."""
    b = band_skewness(rec.omega_record, rec.sea.energy, rec.sea.a_plus, rec.sea.a_minus, lo, hi,
                      sigma=sigma, sigma_wave=sigma_wave, diagonal_minus=rec.diagonal)
    row[f"predicted_wave_band_skewness{suffix}"] = b.wave_band_skewness
    row[f"predicted_wave_band_contribution{suffix}"] = b.wave_band_contribution
    row[f"predicted_low_frequency_contribution{suffix}"] = b.low_frequency_contribution


@dataclass(frozen=True)
class _BlockSea:
    """The spectrum, current and sensor a block's predictions share.

    Attributes
    ----------
    w, s : ndarray
        Radian frequencies (rad/s) and density (m² s/rad) of the block's spectrum.
    prof : Profile
        Current along the waves, surface frame (uniform when there is none).
    sensor : str
        The sensor that measured the block.
    response : InstrumentResponse or DigitalResponse or None
        Its filter.
    kw : dict
        ``depth``, ``g`` and ``n_components`` of every sensor record.
    sigma : float
        Standard deviation of the measured elevation, m (``Hs/4``).
    """

    w: np.ndarray
    s: np.ndarray
    prof: object
    sensor: str
    response: Response | None
    kw: dict
    sigma: float


def _measured_row(m: BlockStatistics, start: np.datetime64 | None, n_block: int) -> dict:
    """The block-table row of a block's measured statistics, not yet valid.

    Parameters
    ----------
    m : BlockStatistics
        The block's measured statistics.
    start : datetime64 or None
        Block start.
    n_block : int
        Samples in the block.

    Returns
    -------
    dict
        Measured columns, with ``valid``, ``suspect`` False and empty reasons.
    """
    return {"block_start": start, "n_samples": n_block, "n_good": m.n_good,
            "hs_m": m.hs, "measured_skewness": m.skewness,
            "measured_skewness_se": m.skewness_se, "measured_kurtosis": m.kurtosis,
            "measured_kurtosis_se": m.kurtosis_se, "n_crests": m.n_crests,
            "largest_crest_m": m.largest_crest, "largest_crest_over_hs":
            m.largest_crest_over_hs, "welch_dof": m.dof, "valid": False,
            "suspect": False, "suspect_reason": "", "reason": ""}


def _sensor_predictions(row: dict, bs: _BlockSea, profile: object | None) -> tuple[dict, list]:
    """Predicted skewness for every sensor model, shear-free too, and the sea's bulk numbers.

    Parameters
    ----------
    row : dict
        The block's row; gains ``predicted_skewness_<model>``,
        ``predicted_skewness_shear_free``, ``predicted_skewness``, ``hs_spectrum_m``,
        ``tp_s`` and ``steepness`` (``k_p Hs/2``).
    bs : _BlockSea
        The block's spectrum, current and sensor.
    profile : Profile or None
        The current as given (None: the shear-free prediction is the sensor's own).

    Returns
    -------
    recs : dict
        Sensor record per model.
    notes : list of str
        The sensor record's warning, if any.
    """
    recs = {}
    for name in SENSOR_MODELS:
        recs[name] = sensor_record(bs.w, bs.s, bs.prof, name,
                                   response=bs.response if name == bs.sensor else None, **bs.kw)
        row[f"predicted_skewness_{name}"] = record_skewness(recs[name], sigma=bs.sigma)
    notes = [recs[bs.sensor].warning] if recs[bs.sensor].warning else []
    free = recs[bs.sensor] if profile is None else sensor_record(
        bs.w, bs.s, uniform(), bs.sensor, response=bs.response, **bs.kw)
    row["predicted_skewness_shear_free"] = record_skewness(free, sigma=bs.sigma)
    row["predicted_skewness"] = row[f"predicted_skewness_{bs.sensor}"]
    sea = recs[bs.sensor].eulerian
    p = sea.params
    kp = float(np.interp(p.omega_peak, sea.omega, sea.k)) if sea.k is not None else np.nan
    row.update({"hs_spectrum_m": p.hs, "tp_s": 2 * np.pi / p.omega_peak,
                "steepness": kp * p.hs / 2.0})
    return recs, notes


def _band_predictions(row: dict, bs: _BlockSea, rec, m: BlockStatistics, spectrum: tuple,
                      fs: float, band: tuple[float, float] | None) -> tuple:
    """Measured and predicted wave-band and low-frequency columns, on the same band.

    Parameters
    ----------
    row : dict
        The block's row; gains the band edges, the measured band moments, the
        predicted band columns and ``predicted_skewness_exact_band`` (with at least
        4 spectral bins in the band).
    bs : _BlockSea
        The block's spectrum, current and sensor.
    rec : SensorRecord
        The sensor's record.
    m : BlockStatistics
        The measured block (its Welch segments).
    spectrum : (freq, density)
        Hz and m²/Hz.
    fs : float
        Sample rate, Hz.
    band : (lo_hz, hi_hz) or None
        The wave band; None: from the spectrum.

    Returns
    -------
    bm : BandMoments
        The measured band moments.
    lo, hi : float
        Band edges, Hz.
    """
    lo, hi, how = (band[0], band[1], "given") if band is not None else band_edges(
        *spectrum, fs=fs)
    bm = band_moments(m.segments, fs, lo, hi)
    row.update({"band_lo_hz": lo, "band_hi_hz": hi, "band_edges": how,
                "measured_wave_band_skewness": bm.wave_band_skewness,
                "measured_wave_band_skewness_se": bm.wave_band_skewness_se,
                "measured_wave_band_contribution": bm.wave_band_contribution,
                "measured_low_frequency_contribution": bm.low_frequency_contribution,
                "measured_low_frequency_contribution_se": bm.low_frequency_contribution_se,
                "measured_low_envelope_correlation": bm.envelope_correlation,
                "measured_low_std_m": bm.sigma_low})
    _band_rows(row, rec, bs.sigma, bm.sigma_wave, lo, hi)
    w, s = bs.w, bs.s
    inband = (w >= 2 * np.pi * lo) & (w < 2 * np.pi * hi)
    if inband.sum() >= 4:
        exact = sensor_record(w[inband], s[inband], bs.prof, bs.sensor, response=bs.response,
                              **bs.kw)
        row["predicted_skewness_exact_band"] = record_skewness(exact, "exact")
    return bm, lo, hi


def _spread_and_current_predictions(
    row: dict, bs: _BlockSea, notes: list, spread: object | None,
    current: validation_current.BlockCurrent | None, band: tuple[float, float, float],
) -> None:
    """Short-crested predictions and those on the block's paired current.

    Parameters
    ----------
    row : dict
        The block's row; gains the short-crested and per-current columns, and
        ``predicted_skewness`` becomes the sheared current's when it is finite.
    bs : _BlockSea
        The block's spectrum, current and sensor.
    notes : list of str
        Gains a note for every current prediction that could not be made.
    spread : callable or (theta, omega, D) or None
        Directional spreading.
    current : BlockCurrent or None
        The paired current.
    band : (sigma_wave, lo, hi)
        Measured wave-band standard deviation (m) and band edges (Hz).
    """
    sigma_wave, lo, hi = band
    w, s, kw = bs.w, bs.s, bs.kw
    if spread is not None:
        from estuarywaves.campaign.validation_spread import short_crested_record

        sc = short_crested_record(w, s, spread, bs.prof, bs.sensor, response=bs.response, **kw)
        row["predicted_skewness_short_crested"] = record_skewness(sc, sigma=bs.sigma)
        _band_rows(row, sc, bs.sigma, sigma_wave, lo, hi, "_short_crested")
    if current is not None:
        for name, rec in validation_current.current_records(current, w, s, bs.sensor,
                                                            response=bs.response, **kw).items():
            if isinstance(rec, str):
                notes.append(f"{name}: {rec}")
                continue
            row[f"predicted_skewness_{name}"] = record_skewness(rec, sigma=bs.sigma)
            _band_rows(row, rec, bs.sigma, sigma_wave, lo, hi, f"_{name}")
        row.update(current.columns())
        if np.isfinite(row.get("predicted_skewness_sheared", np.nan)):
            row["predicted_skewness"] = row["predicted_skewness_sheared"]


def _monte_carlo_crests(row: dict, crest_rows: pd.DataFrame, mc_sea, fs: float, n_block: int,
                        n_realisations: int, seed: int):
    """Crest exceedance of a Monte Carlo ensemble of the sensor's record.

    Crests of the synthesis need ``dt <= π/(6 ω_max)`` (3 samples per sum-frequency
    half period); a coarser record is simulated at ``1/(m fs)``, the smallest
    integer ``m`` that does it.

    Parameters
    ----------
    row : dict
        The block's row; gains ``mc_dt_s``, ``mc_band_lo_hz`` and ``mc_band_hi_hz``.
    crest_rows : pandas.DataFrame
        Crest rows with ``level`` (in Hs); gains ``pred_mc``.
    mc_sea : SeaState
        The discretised sea of the sensor's record.
    fs : float
        Sample rate of the block, Hz.
    n_block : int
        Samples in the block (the records last ``(n_block − 1)/fs``).
    n_realisations, seed : int
        Ensemble size and seed.

    Returns
    -------
    EnsembleResult
    """
    x = crest_rows["level"].to_numpy()
    edges = np.unique(np.concatenate([np.linspace(0.0, 2.0, 401), x]))
    opts = StatisticsOptions(crest_edges=tuple(edges))
    sub = int(np.floor(6.0 * float(mc_sea.omega.max()) / (np.pi * fs))) + 1
    ens = run_ensemble(mc_sea, n_realisations, (n_block - 1) / fs, 1.0 / (sub * fs),
                       seed=seed, workers=1, options=opts)
    row["mc_dt_s"] = 1.0 / (sub * fs)
    row["mc_band_lo_hz"] = float(mc_sea.omega.min() / (2 * np.pi))
    row["mc_band_hi_hz"] = float(mc_sea.omega.max() / (2 * np.pi))
    h = ens.nonlinear.crests
    tail = np.concatenate([np.cumsum(h.counts[::-1])[::-1], [0]])
    total = max(int(ens.nonlinear.n_crests), 1)
    crest_rows["pred_mc"] = [tail[np.searchsorted(edges, v)] / total for v in x]
    return ens


def _model_crests(crest_rows: pd.DataFrame, sea, mc_sea, depth: float | None,
                  g: float) -> None:
    """Crest exceedance of the closed-form models and the exact second-order tail.

    Parameters
    ----------
    crest_rows : pandas.DataFrame
        Crest rows with ``level`` (in Hs); gains ``pred_forristall_2d``,
        ``pred_forristall_3d``, ``pred_tayfun``, ``pred_rayleigh`` and ``pred_exact``.
    sea : SeaState
        The Eulerian sea of the sensor's record (its parameters and ``A⁺``).
    mc_sea : SeaState
        The components of the ensemble, whose exact crest tail is taken.
    depth : float or None
        Water depth, m; None deep water.
    g : float
        Gravity, m/s².
    """
    x = crest_rows["level"].to_numpy()
    p = sea.params
    t1 = 2.0 * np.pi * p.m0 / p.m1
    fp = forristall_parameters(p.hs, t1, depth, g)
    crest_rows["pred_forristall_2d"] = forristall_crest_exceedance(x, fp.steepness, fp.ursell,
                                                                   "2d")
    crest_rows["pred_forristall_3d"] = forristall_crest_exceedance(x, fp.steepness, fp.ursell,
                                                                   "3d")
    a_mm = float(np.interp(p.omega_m, sea.omega, np.diag(sea.a_plus)))
    crest_rows["pred_tayfun"] = crest_exceedance(x, a_mm * p.sigma)
    crest_rows["pred_rayleigh"] = rayleigh_crest_exceedance(x)
    # the exact second-order tail of the sensor's record (the components of the ensemble)
    crest_rows["pred_exact"] = second_order_tails(mc_sea, x).crest


def validate_block(
    eta: np.ndarray, good: np.ndarray, fs: float, *, time: np.ndarray | None = None,
    start: np.datetime64 | None = None, spectrum: tuple[np.ndarray, np.ndarray] | None = None,
    profile: object | None = None, depth: float | None = None, sensor: str = "fixed",
    response: Response | None = None, n_components: int = 64,
    n_realisations: int = 16, seed: int = 0, g: float = 9.81,
    levels: tuple[float, ...] = EXCEEDANCE_LEVELS, min_good_fraction: float = 0.5,
    band: tuple[float, float] | None = None, spread: object | None = None,
    current: validation_current.BlockCurrent | None = None,
    plausibility: PlausibilityOptions | None = None,
) -> BlockValidation:
    """Measured statistics of one block and every prediction for it (module docstring).

    Parameters
    ----------
    eta, good, fs, time, start
        The block's samples (m), QC mask, sample rate (Hz), times, start.
    spectrum : (freq, density), optional
        Hz and m²/Hz; default the block's own Welch spectrum.
    profile : Profile, optional
        Current along the waves, surface frame (None: no current).
    depth : float or None
        m; None deep water.
    sensor : {"fixed", "surface_following", "waverider", "spotter"}
    response : InstrumentResponse or DigitalResponse, optional
        The filter of the sensor (default: Datawell DWR-MkIII for a waverider, the
        Spotter's documented processing for a spotter; none otherwise).
    n_components, n_realisations, seed
        Random-sea discretisation and Monte Carlo ensemble (seed of this block).
    band : (lo_hz, hi_hz), optional
        The wave band; default from the spectrum
        (:func:`~estuarywaves.records.band_split.band_edges`).
    spread : callable or (theta, omega, D), optional
        Directional spreading ``D(θ; ω)`` about the mean direction (engine
        convention, as :func:`estuarywaves.seas.directional_sampling.directional_components`
        takes it): short-crested predictions too.
    current : BlockCurrent, optional
        The block's paired current (:func:`estuarywaves.campaign.validation_current.
        block_currents`): predictions on the sheared current, the uniform one and none.
    plausibility : PlausibilityOptions, optional
        Thresholds of the block's plausibility tests.

    Returns
    -------
    BlockValidation
    """
    if sensor not in SENSOR_MODELS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_MODELS)}, got {sensor!r}")
    m = block_statistics(eta, good, fs, time=time, start=start)
    n_block = len(eta)
    row = _measured_row(m, start, n_block)
    crest_rows = pd.DataFrame({"level": np.asarray(levels, dtype=float)})
    if not np.isfinite(m.hs) or m.n_good < min_good_fraction * n_block:
        row["reason"] = (f"only {m.n_good} of {n_block} samples good "
                         f"(< {min_good_fraction:.0%})")
        return BlockValidation(row, crest_rows, m)
    if spectrum is None:
        spectrum = (m.freq, m.density)
        row["spectrum_source"] = "block Welch"
    else:
        row["spectrum_source"] = "spectra file"
    try:
        w, s = _spectrum_omega(*spectrum)
    except ValueError as exc:
        row["reason"] = f"{row['spectrum_source']} spectrum: {exc}"
        return BlockValidation(row, crest_rows, m)
    sigma = m.hs / 4.0
    prof = profile if profile is not None else uniform()
    kw = {"depth": depth, "g": g, "n_components": n_components}
    bs = _BlockSea(w, s, prof, sensor, response, kw, sigma)
    recs, notes = _sensor_predictions(row, bs, profile)
    sea = recs[sensor].eulerian
    p = sea.params
    kp = float(np.interp(p.omega_peak, sea.omega, sea.k)) if sea.k is not None else np.nan
    # the same band on both sides
    bm, lo, hi = _band_predictions(row, bs, recs[sensor], m, spectrum, fs, band)
    _spread_and_current_predictions(row, bs, notes, spread, current, (bm.sigma_wave, lo, hi))
    # is it a sea?
    pl = block_plausibility(m.segments, fs, m.hs, m.crests, m.kurtosis, m.kurtosis_se, kp=kp,
                            tp=2 * np.pi / p.omega_peak, options=plausibility)
    row.update({f"qc_{k}": v for k, v in pl.counts.items()})
    row["suspect"], row["suspect_reason"] = pl.suspect, pl.reason
    # crest exceedance predictions
    mc_sea = recs[sensor].discrete
    ens = _monte_carlo_crests(row, crest_rows, mc_sea, fs, n_block, n_realisations, seed)
    _model_crests(crest_rows, sea, mc_sea, depth, g)
    x = crest_rows["level"].to_numpy()
    exc = m.exceedance(x)
    crest_rows["n_exceed"] = exc["n_exceed"].to_numpy()
    crest_rows["n_crests"] = m.n_crests
    crest_rows["measured"] = exc["p"].to_numpy()
    crest_rows["measured_lo"] = exc["p_lo"].to_numpy()
    crest_rows["measured_hi"] = exc["p_hi"].to_numpy()
    row["mc_skewness"] = float(ens.nonlinear.moments.get("skewness", np.nan))
    row["notes"] = "; ".join(notes)
    row["valid"] = True
    return BlockValidation(row, crest_rows, m)


def _pooled_row(model: str, meas: pd.Series, se: pd.Series, pred: pd.Series) -> dict | None:
    ok = np.isfinite(meas) & np.isfinite(se) & (se > 0) & np.isfinite(pred)
    if not ok.any():
        return None
    d = (meas - pred)[ok]
    se = se[ok]
    z = d / se
    w = 1.0 / se**2
    mean = float((d * w).sum() / w.sum())
    se_mean = float(1.0 / np.sqrt(w.sum()))
    c2 = float((z**2).sum())
    return {"model": model, "n_blocks": int(ok.sum()), "chi2": c2,
            "chi2_p": float(chi2.sf(c2, int(ok.sum()))), "mean_measured": float(meas[ok].mean()),
            "mean_predicted": float(pred[ok].mean()), "mean_difference": mean,
            "mean_difference_se": se_mean, "z_score": mean / se_mean}


def _pooled(blocks: pd.DataFrame, include_suspect: bool = False) -> pd.DataFrame:
    """χ² and z per model over the valid blocks (not the suspect ones unless asked)."""
    ok = _pooled_blocks(blocks, include_suspect)
    rows = []
    models = [*SENSOR_MODELS, "shear_free", "short_crested", *validation_current.PREDICTIONS]
    for model in models:
        col = f"predicted_skewness_{model}"
        if col in ok:
            rows.append(_pooled_row(model, ok["measured_skewness"], ok["measured_skewness_se"],
                                    ok[col]))
    for model, meas, se, pred in BAND_MODELS:
        if pred in ok:
            rows.append(_pooled_row(model, ok[meas], ok[se], ok[pred]))
    return pd.DataFrame([r for r in rows if r is not None])


def _pooled_blocks(blocks: pd.DataFrame, include_suspect: bool) -> pd.DataFrame:
    if blocks.empty:
        return blocks
    keep = blocks["valid"].astype(bool)
    if not include_suspect:
        keep &= ~blocks["suspect"].astype(bool)
    return blocks[keep]


def _blocks_needed(se_rms: float, delta: float) -> float:
    return float((2.0 * se_rms / abs(delta)) ** 2) if delta != 0 else float("inf")


def _pooled_crest(crest_blocks: pd.DataFrame) -> pd.DataFrame:
    """Crest exceedance pooled over blocks: counts summed, predictions crest-weighted.

    Parameters
    ----------
    crest_blocks : pandas.DataFrame
        The blocks' crest rows (``level``, ``n_exceed``, ``n_crests`` and
        ``pred_<model>`` for every model of :data:`CREST_MODELS`).

    Returns
    -------
    pandas.DataFrame
        Per level: the pooled counts, the measured probability with its interval
        (:func:`~estuarywaves.seas.record_statistics.rogue_probability`) and each
        model's mean weighted by the blocks' crest counts.
    """
    g_ = crest_blocks.groupby("level", sort=True)
    n_exc = g_["n_exceed"].sum()
    n_tot = g_["n_crests"].sum()
    pooled_crest = pd.DataFrame({"level": n_exc.index.to_numpy()})
    ci = [rogue_probability(int(a), int(b)) for a, b in zip(n_exc, n_tot, strict=True)]
    pooled_crest["n_exceed"] = n_exc.to_numpy()
    pooled_crest["n_crests"] = n_tot.to_numpy()
    pooled_crest["measured"] = [c[0] for c in ci]
    pooled_crest["measured_lo"] = [c[1] for c in ci]
    pooled_crest["measured_hi"] = [c[2] for c in ci]
    for model in CREST_MODELS:
        col = f"pred_{model}"
        wsum = crest_blocks[col] * crest_blocks["n_crests"]
        # NaN where a model has no value (the exact crest tail below 0.5 Hs)
        pooled_crest[col] = (wsum.groupby(crest_blocks["level"]).sum(min_count=1)
                             / n_tot).to_numpy()
    return pooled_crest


def _power(blocks: pd.DataFrame, ok: pd.DataFrame, sensor: str, include_suspect: bool) -> dict:
    """Block counts, and how many blocks would tell each pair of predictions apart.

    A difference ``δ`` of mean predicted skewness is resolved at two standard errors
    by ``(2 se_rms/|δ|)²`` blocks, ``se_rms`` the RMS of the pooled blocks' skewness
    standard errors.

    Parameters
    ----------
    blocks : pandas.DataFrame
        The block table.
    ok : pandas.DataFrame
        The pooled blocks.
    sensor : str
        The record's sensor (its shear-free prediction is compared with it).
    include_suspect : bool
        Whether the suspect blocks are pooled.

    Returns
    -------
    dict
        Counts of valid, suspect and pooled blocks and, with pooled blocks, the
        mean differences ``delta_*`` and blocks needed ``blocks_*``.
    """
    valid = blocks[blocks["valid"].astype(bool)] if not blocks.empty else blocks
    suspect = valid[valid["suspect"].astype(bool)] if len(valid) else valid
    power: dict = {"n_valid_blocks": int(len(valid)), "n_suspect_blocks": int(len(suspect)),
                   "n_pooled_blocks": int(len(ok)), "include_suspect": bool(include_suspect)}
    if len(ok):
        se_rms = float(np.sqrt(np.mean(ok["measured_skewness_se"] ** 2)))
        power.update({
            "se_rms": se_rms, "hs_mean_m": float(ok["hs_m"].mean()),
            "steepness_mean": float(ok["steepness"].mean()),
            "predicted_skewness_mean": float(ok["predicted_skewness"].mean()),
        })
        for a_, b_ in (("fixed", "surface_following"), ("fixed", "waverider"),
                       ("fixed", "spotter"), (sensor, "shear_free")):
            key = "shear" if b_ == "shear_free" else b_
            delta = float((ok[f"predicted_skewness_{a_}"] - ok[f"predicted_skewness_{b_}"]
                           ).mean())
            power[f"delta_fixed_vs_{key}" if key != "shear" else "delta_shear_vs_shear_free"] = \
                delta
            power[f"blocks_fixed_vs_{key}" if key != "shear" else
                  "blocks_shear_vs_shear_free"] = _blocks_needed(se_rms, delta)
        if "predicted_skewness_sheared" in ok and "predicted_skewness_uniform_current" in ok:
            delta = float((ok["predicted_skewness_sheared"]
                           - ok["predicted_skewness_uniform_current"]).mean())
            power["delta_sheared_vs_uniform_current"] = delta
            power["blocks_sheared_vs_uniform_current"] = _blocks_needed(se_rms, delta)
        power["blocks_detect_second_order"] = _blocks_needed(
            se_rms, float(ok["predicted_skewness"].mean()))
    return power


def validate_record(
    record: xr.Dataset, *, spectra: xr.Dataset | None = None, depth: float | None = None,
    sensor: str | None = None, block_s: float = 1800.0, profile: object | None = None,
    response: Response | None = None, n_components: int = 64,
    n_realisations: int = 16, seed: int = 0, g: float = 9.81,
    band: tuple[float, float] | None = None, spread: object | None = None,
    currents: validation_current.RecordCurrents | None = None,
    include_suspect: bool = False, plausibility: PlausibilityOptions | None = None,
) -> ValidationResult:
    """Validate the predictions for a record's sensor over its blocks (module docstring).

    Parameters
    ----------
    record : xarray.Dataset
        From :func:`estuarywaves.io.read_elevation`.
    spectra : xarray.Dataset, optional
        From :func:`estuarywaves.io.read_spectra`; blocks start at its times
        (those inside the record) and use its spectra.  Default: blocks on a
        ``block_s`` grid, each with its own Welch spectrum.
    sensor : str, optional
        Default the record's ``sensor_kind``.
    depth, block_s, profile, response, n_components, n_realisations, seed, g, band, spread
        See :func:`validate_block`; block ``i`` uses seed ``seed + i``.  ``spread`` may
        also be a function of the block start returning the block's spreading (or None).
    currents : RecordCurrents, optional
        ADCP profiles paired with the blocks
        (:func:`estuarywaves.campaign.validation_current.record_currents`).
    include_suspect : bool
        Pool the suspect blocks too (default: they are left out and counted).
    plausibility : PlausibilityOptions, optional
    """
    sensor = sensor or str(record.attrs.get("sensor_kind", "fixed"))
    fs = float(record.attrs["sample_rate_hz"])
    t = record["time"].values
    eta = record["eta"].values
    good = record["good"].values if "good" in record else np.isfinite(eta)
    starts = None
    if spectra is not None:
        st = spectra["time"].values
        starts = st[(st >= t[0] - np.timedelta64(int(block_s * 1e9), "ns")) & (st <= t[-1])]
        if starts.size == 0:
            raise ValueError(f"no spectrum of {spectra.attrs.get('source_file', 'the spectra')} "
                             f"lies within the record ({t[0]} – {t[-1]})")
    rows, crests = [], []
    for i, (a, b) in enumerate(block_edges(t, block_s, starts)):
        sel = (t >= a) & (t < b)
        if not sel.any():
            continue
        spec = None
        if spectra is not None:
            e = spectra["efth"].sel(time=a).values
            spec = (spectra["freq"].values, e)
        block_spread = spread(a) if callable(spread) else spread
        cur = currents.block(a, b) if currents is not None else None
        bv = validate_block(eta[sel], good[sel], fs, time=t[sel], start=a, spectrum=spec,
                            profile=profile, depth=depth, sensor=sensor, response=response,
                            n_components=n_components, n_realisations=n_realisations,
                            seed=seed + i, g=g, band=band, spread=block_spread, current=cur,
                            plausibility=plausibility)
        rows.append(bv.row)
        if bv.row["valid"] and (include_suspect or not bv.row["suspect"]):
            c = bv.crest.copy()
            c.insert(0, "block_start", a)
            crests.append(c)
    blocks = pd.DataFrame(rows)
    crest_blocks = pd.concat(crests, ignore_index=True) if crests else pd.DataFrame()
    pooled_crest = _pooled_crest(crest_blocks) if crests else pd.DataFrame()
    ok = _pooled_blocks(blocks, include_suspect)
    power = _power(blocks, ok, sensor, include_suspect)
    params = {"sensor": sensor, "depth": depth, "block_s": block_s,
              "n_components": n_components, "n_realisations": n_realisations, "seed": seed,
              "g": g, "spectra": None if spectra is None else spectra.attrs.get("source_file"),
              "profile": None if profile is None else repr(profile),
              "response": None if response is None else repr(response),
              "band_hz": None if band is None else list(band),
              "spread": None if spread is None else getattr(spread, "source", "given"),
              "adcp": None if currents is None else currents.source,
              "prediction": "leading order 3E[z1^2 z2]/sigma^3, sigma^2 the block's variance",
              "include_suspect": include_suspect}
    res = ValidationResult(blocks, crest_blocks, pooled_crest, _pooled(blocks, include_suspect)
                           if len(ok) else pd.DataFrame(), power, params)
    from estuarywaves.campaign.validation_report import summary_markdown

    res.summary = summary_markdown(res, record)
    return res
