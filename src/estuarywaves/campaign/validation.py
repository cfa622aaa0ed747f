"""Measured statistics of an elevation record held against the predictions for its sensor.

:func:`validate_block` does one block (a campaign can call it per block, with
the block's spectrum and its paired current profile); :func:`validate_record`
cuts a record into blocks, pools them and states the power of the test.

Per block, from the block's spectrum (the spectra file's at the block start,
else the block's own Welch spectrum) and the current profile (surface frame;
none: no current), for the sensor that measured:

* the second-order skewness, exact from the kernels of the sensor's record
  (:func:`estuarywaves.seas.sensors.sensor_sea`,
  :func:`estuarywaves.theory.second_order_skewness`), for ``fixed``,
  ``surface_following``, ``waverider``, ``spotter`` and the shear-free sea;
* the crest exceedance by Monte Carlo (an ensemble of records of the block's
  length and sample rate, for the chosen sensor), Forristall 2-D and 3-D,
  Tayfun (``A⁺(ω_m, ω_m)``) and Rayleigh.

Pooled: per model, ``χ² = Σ ((λ₃ − λ̂₃)/SE)²`` over the blocks (with its
p-value, ``n`` degrees of freedom) and the z-score of the inverse-variance
weighted mean difference.  Power: with a per-block SE ``s`` (rms over blocks)
and a mean predicted difference ``Δ`` between two models, ``n = (2 s/|Δ|)²``
blocks separate them at 2σ.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import xarray as xr
from scipy.stats import chi2

from estuarywaves.physics.profiles import uniform
from estuarywaves.seas.ensemble import StatisticsOptions, run_ensemble
from estuarywaves.seas.measured import (
    EXCEEDANCE_LEVELS,
    BlockStatistics,
    block_edges,
    block_statistics,
)
from estuarywaves.seas.random_sea import sea_state
from estuarywaves.seas.record_statistics import rogue_probability
from estuarywaves.seas.sensors import SENSOR_MODELS, Response, sensor_sea
from estuarywaves.theory.forristall import forristall_crest_exceedance, forristall_parameters
from estuarywaves.theory.narrow_band import (
    crest_exceedance,
    rayleigh_crest_exceedance,
    second_order_skewness,
)

__all__ = ["BlockValidation", "ValidationResult", "validate_block", "validate_record",
           "CREST_MODELS"]

#: Crest-exceedance predictions, by column suffix.
CREST_MODELS = ("mc", "forristall_2d", "forristall_3d", "tayfun", "rayleigh")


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
    w = 2.0 * np.pi * f
    fine = np.linspace(w[0], w[-1], 4000)
    return fine, np.interp(fine, w, e / (2.0 * np.pi))


def validate_block(
    eta: np.ndarray, good: np.ndarray, fs: float, *, time: np.ndarray | None = None,
    start: np.datetime64 | None = None, spectrum: tuple[np.ndarray, np.ndarray] | None = None,
    profile: object | None = None, depth: float | None = None, sensor: str = "fixed",
    response: Response | None = None, n_components: int = 64,
    n_realisations: int = 16, seed: int = 0, g: float = 9.81,
    levels: tuple[float, ...] = EXCEEDANCE_LEVELS, min_good_fraction: float = 0.5,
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

    Returns
    -------
    BlockValidation
    """
    if sensor not in SENSOR_MODELS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_MODELS)}, got {sensor!r}")
    m = block_statistics(eta, good, fs, time=time, start=start)
    n_block = len(eta)
    row: dict = {"block_start": start, "n_samples": n_block, "n_good": m.n_good,
                 "hs_m": m.hs, "measured_skewness": m.skewness,
                 "measured_skewness_se": m.skewness_se, "measured_kurtosis": m.kurtosis,
                 "measured_kurtosis_se": m.kurtosis_se, "n_crests": m.n_crests,
                 "largest_crest_m": m.largest_crest, "largest_crest_over_hs":
                 m.largest_crest_over_hs, "welch_dof": m.dof, "valid": False, "reason": ""}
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
    w, s = _spectrum_omega(*spectrum)
    prof = profile if profile is not None else uniform()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        sea = sea_state(w, s, prof, n_components=n_components, g=g, depth=depth)
        free = sea if profile is None else sea_state(w, s, uniform(), n_components=n_components,
                                                     g=g, depth=depth)
    p = sea.params
    kp = float(np.interp(p.omega_peak, sea.omega, sea.k)) if sea.k is not None else np.nan
    row.update({"hs_spectrum_m": p.hs, "tp_s": 2 * np.pi / p.omega_peak,
                "steepness": kp * p.hs / 2.0})
    preds = {}
    for name in SENSOR_MODELS:
        q = sensor_sea(sea, name, response=response if name == sensor != "fixed" else None)
        preds[name] = (q, second_order_skewness(q.energy, q.a_plus, q.a_minus))
        row[f"predicted_skewness_{name}"] = preds[name][1]
    qf = sensor_sea(free, sensor, response=response if sensor != "fixed" else None)
    row["predicted_skewness_shear_free"] = second_order_skewness(qf.energy, qf.a_plus,
                                                                 qf.a_minus)
    row["predicted_skewness"] = preds[sensor][1]
    # crest exceedance predictions
    x = crest_rows["level"].to_numpy()
    edges = np.unique(np.concatenate([np.linspace(0.0, 2.0, 401), x]))
    opts = StatisticsOptions(crest_edges=tuple(edges))
    # crests of the synthesis need dt <= π/(6 ω_max) (3 samples per sum-frequency half period);
    # a coarser record is simulated at 1/(m fs), the smallest integer m that does it
    sub = int(np.floor(6.0 * float(sea.omega.max()) / (np.pi * fs))) + 1
    ens = run_ensemble(preds[sensor][0], n_realisations, (n_block - 1) / fs, 1.0 / (sub * fs),
                       seed=seed, workers=1, options=opts)
    row["mc_dt_s"] = 1.0 / (sub * fs)
    h = ens.nonlinear.crests
    tail = np.concatenate([np.cumsum(h.counts[::-1])[::-1], [0]])
    total = max(int(ens.nonlinear.n_crests), 1)
    crest_rows["pred_mc"] = [tail[np.searchsorted(edges, v)] / total for v in x]
    t1 = 2.0 * np.pi * p.m0 / p.m1
    fp = forristall_parameters(p.hs, t1, depth, g)
    crest_rows["pred_forristall_2d"] = forristall_crest_exceedance(x, fp.steepness, fp.ursell,
                                                                   "2d")
    crest_rows["pred_forristall_3d"] = forristall_crest_exceedance(x, fp.steepness, fp.ursell,
                                                                   "3d")
    a_mm = float(np.interp(p.omega_m, sea.omega, np.diag(sea.a_plus)))
    crest_rows["pred_tayfun"] = crest_exceedance(x, a_mm * p.sigma)
    crest_rows["pred_rayleigh"] = rayleigh_crest_exceedance(x)
    exc = m.exceedance(x)
    crest_rows["n_exceed"] = exc["n_exceed"].to_numpy()
    crest_rows["n_crests"] = m.n_crests
    crest_rows["measured"] = exc["p"].to_numpy()
    crest_rows["measured_lo"] = exc["p_lo"].to_numpy()
    crest_rows["measured_hi"] = exc["p_hi"].to_numpy()
    row["mc_skewness"] = float(ens.nonlinear.moments.get("skewness", np.nan))
    row["valid"] = True
    return BlockValidation(row, crest_rows, m)


def _pooled(blocks: pd.DataFrame) -> pd.DataFrame:
    ok = blocks[blocks["valid"]]
    rows = []
    for model in (*SENSOR_MODELS, "shear_free"):
        col = f"predicted_skewness_{model}"
        if ok.empty or col not in ok:
            continue
        d = ok["measured_skewness"] - ok[col]
        se = ok["measured_skewness_se"]
        z = d / se
        w = 1.0 / se**2
        mean = float((d * w).sum() / w.sum())
        se_mean = float(1.0 / np.sqrt(w.sum()))
        c2 = float((z**2).sum())
        rows.append({"model": model, "n_blocks": int(len(ok)), "chi2": c2,
                     "chi2_p": float(chi2.sf(c2, len(ok))), "mean_difference": mean,
                     "mean_difference_se": se_mean, "z_score": mean / se_mean})
    return pd.DataFrame(rows)


def _blocks_needed(se_rms: float, delta: float) -> float:
    return float((2.0 * se_rms / abs(delta)) ** 2) if delta != 0 else float("inf")


def validate_record(
    record: xr.Dataset, *, spectra: xr.Dataset | None = None, depth: float | None = None,
    sensor: str | None = None, block_s: float = 1800.0, profile: object | None = None,
    response: Response | None = None, n_components: int = 64,
    n_realisations: int = 16, seed: int = 0, g: float = 9.81,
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
    depth, block_s, profile, response, n_components, n_realisations, seed, g
        See :func:`validate_block`; block ``i`` uses seed ``seed + i``.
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
        bv = validate_block(eta[sel], good[sel], fs, time=t[sel], start=a, spectrum=spec,
                            profile=profile, depth=depth, sensor=sensor, response=response,
                            n_components=n_components, n_realisations=n_realisations,
                            seed=seed + i, g=g)
        rows.append(bv.row)
        if bv.row["valid"]:
            c = bv.crest.copy()
            c.insert(0, "block_start", a)
            crests.append(c)
    blocks = pd.DataFrame(rows)
    crest_blocks = pd.concat(crests, ignore_index=True) if crests else pd.DataFrame()
    pooled_crest = pd.DataFrame()
    if crests:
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
            pooled_crest[col] = (wsum.groupby(crest_blocks["level"]).sum() / n_tot).to_numpy()
    ok = blocks[blocks["valid"]] if not blocks.empty else blocks
    power: dict = {"n_valid_blocks": int(len(ok))}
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
        power["blocks_detect_second_order"] = _blocks_needed(
            se_rms, float(ok["predicted_skewness"].mean()))
    params = {"sensor": sensor, "depth": depth, "block_s": block_s,
              "n_components": n_components, "n_realisations": n_realisations, "seed": seed,
              "g": g, "spectra": None if spectra is None else spectra.attrs.get("source_file"),
              "profile": None if profile is None else repr(profile),
              "response": None if response is None else repr(response)}
    res = ValidationResult(blocks, crest_blocks, pooled_crest, _pooled(blocks) if len(ok)
                           else pd.DataFrame(), power, params)
    res.summary = summary_markdown(res, record)
    return res


def _fmt_blocks(n: float) -> str:
    if not np.isfinite(n):
        return "no number of blocks (the models predict the same skewness)"
    return f"about {n:,.0f} blocks" if n >= 10 else f"{n:.1f} blocks"


def summary_markdown(res: ValidationResult, record: xr.Dataset) -> str:
    """The report: what was measured, what was predicted, and whether the data can tell."""
    p = res.power
    lines = [f"# Validation of {record.attrs.get('source_file', 'the record')}", "",
             f"Sensor: **{res.parameters['sensor']}** (record's kind: "
             f"{record.attrs.get('sensor_kind')}); sample rate {record.attrs['sample_rate_hz']:g}"
             f" Hz; blocks of {res.parameters['block_s'] / 60:g} min; depth "
             f"{res.parameters['depth'] or 'deep water'}; current profile: "
             f"{res.parameters['profile'] or 'none (shear-free)'}.", "",
             "QC: " + ", ".join(f"{record.attrs.get('qc_count_' + k, 0)} {k}" for k in
                                ("missing", "file_flag", "gap", "spike", "flat",
                                 "acceleration", "range"))
             + f" of {record.attrs.get('n_samples')} samples.", ""]
    b = res.blocks
    nb = len(b)
    lines.append(f"{p['n_valid_blocks']} of {nb} blocks valid.")
    if p["n_valid_blocks"] == 0:
        return "\n".join(lines) + "\n"
    lines += ["", "## Power", "",
              f"Mean Hs {p['hs_mean_m']:.2f} m, mean steepness k_p Hs/2 = "
              f"{p['steepness_mean']:.4f}; predicted skewness {p['predicted_skewness_mean']:.4f} "
              f"against a per-block standard error of {p['se_rms']:.3f}.", "",
              f"* Detecting second order at all (skewness ≠ 0) at 2σ needs "
              f"{_fmt_blocks(p['blocks_detect_second_order'])} of this steepness.",
              f"* fixed vs surface_following (Δλ₃ = {p['delta_fixed_vs_surface_following']:.2e})"
              f": {_fmt_blocks(p['blocks_fixed_vs_surface_following'])}.",
              f"* fixed vs waverider (Δλ₃ = {p['delta_fixed_vs_waverider']:.2e}): "
              f"{_fmt_blocks(p['blocks_fixed_vs_waverider'])}.",
              f"* fixed vs spotter (Δλ₃ = {p['delta_fixed_vs_spotter']:.2e}): "
              f"{_fmt_blocks(p['blocks_fixed_vs_spotter'])}.",
              f"* sheared vs shear-free (Δλ₃ = {p['delta_shear_vs_shear_free']:.2e}): "
              f"{_fmt_blocks(p['blocks_shear_vs_shear_free'])}.", ""]
    n_ok = p["n_valid_blocks"]
    if p["blocks_detect_second_order"] > n_ok:
        lines.append(f"**This record cannot test second-order theory**: its {n_ok} blocks are "
                     f"fewer than the {p['blocks_detect_second_order']:,.0f} needed to tell "
                     "the predicted skewness from zero, let alone one sensor model from "
                     "another. Agreement below is agreement with Gaussian noise, not a "
                     "confirmation.")
    else:
        lines.append(f"The record has enough blocks ({n_ok}) to detect second order.")
    lines += ["", "## Pooled skewness", "", "| model | χ² (n) | p | mean meas − pred | z |",
              "|---|---|---|---|---|"]
    for _, r in res.pooled.iterrows():
        lines.append(f"| {r['model']} | {r['chi2']:.1f} ({r['n_blocks']}) | {r['chi2_p']:.2f} "
                     f"| {r['mean_difference']:+.4f} ± {r['mean_difference_se']:.4f} | "
                     f"{r['z_score']:+.2f} |")
    lines += ["", "## Blocks", "", "| start | Hs [m] | λ₃ measured ± SE | predicted |",
              "|---|---|---|---|"]
    for _, r in b.iterrows():
        if r["valid"]:
            lines.append(f"| {r['block_start']} | {r['hs_m']:.2f} | {r['measured_skewness']:+.3f}"
                         f" ± {r['measured_skewness_se']:.3f} | {r['predicted_skewness']:.4f} |")
        else:
            lines.append(f"| {r['block_start']} | – | skipped: {r['reason']} | – |")
    return "\n".join(lines) + "\n"
