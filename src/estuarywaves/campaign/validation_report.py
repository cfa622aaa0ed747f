"""The Markdown report of :func:`estuarywaves.campaign.validation.validate_record`.

What was measured, which prediction it is held against and in which band,
which blocks were left out as suspect and why, and whether the data can tell
the models apart.
"""

from __future__ import annotations

import re
from typing import Protocol

import numpy as np
import pandas as pd
import xarray as xr

__all__ = ["summary_markdown", "band_table", "suspect_summary"]


class _Validated(Protocol):
    """What the report reads of a :class:`estuarywaves.campaign.validation.ValidationResult`:
    its per-block table, the test's power and the run's parameters."""

    blocks: pd.DataFrame
    power: dict
    parameters: dict


def _fmt_blocks(n: float) -> str:
    if not np.isfinite(n):
        return "no number of blocks (the models predict the same skewness)"
    return f"about {n:,.0f} blocks" if n >= 10 else f"{n:.1f} blocks"


def _mean_se(values: pd.Series, se: pd.Series | None = None) -> str:
    v = values[np.isfinite(values)]
    if v.empty:
        return "–"
    if se is None:
        return f"{v.mean():+.3f}"
    s = se[np.isfinite(values)]
    w = 1.0 / s**2
    return f"{float((v * w).sum() / w.sum()):+.3f} ± {float(1 / np.sqrt(w.sum())):.3f}"


def band_table(ok: pd.DataFrame) -> list[str]:
    """Markdown rows: measured and predicted skewness by band over the pooled blocks."""
    if ok.empty or "band_lo_hz" not in ok:
        return []
    lo, hi = float(ok["band_lo_hz"].median()), float(ok["band_hi_hz"].median())
    lines = [f"Wave band {lo:.3f}–{hi:.3f} Hz (median over blocks; "
             f"{ok['band_edges'].iloc[0]}); low-frequency band below {lo:.3f} Hz.", "",
             "| quantity | measured | predicted (long-crested) | short-crested |",
             "|---|---|---|---|"]

    def pred(col):
        return _mean_se(ok[col]) if col in ok else "–"

    lines.append(f"| full-band skewness λ₃ | {_mean_se(ok['measured_skewness'], ok['measured_skewness_se'])}"  # noqa: E501
                 f" | {pred('predicted_skewness')} | {pred('predicted_skewness_short_crested')} |")
    lines.append(f"| wave-band skewness E[η_W³]/σ_W³ | "
                 f"{_mean_se(ok['measured_wave_band_skewness'], ok['measured_wave_band_skewness_se'])}"  # noqa: E501
                 f" | {pred('predicted_wave_band_skewness')} | "
                 f"{pred('predicted_wave_band_skewness_short_crested')} |")
    lines.append(f"| wave-band contribution E[η_W³]/σ³ | "
                 f"{_mean_se(ok['measured_wave_band_contribution'])} | "
                 f"{pred('predicted_wave_band_contribution')} | "
                 f"{pred('predicted_wave_band_contribution_short_crested')} |")
    lines.append(f"| low-frequency contribution 3E[η_W²η_L]/σ³ | "
                 f"{_mean_se(ok['measured_low_frequency_contribution'], ok['measured_low_frequency_contribution_se'])}"  # noqa: E501
                 f" | {pred('predicted_low_frequency_contribution')} | "
                 f"{pred('predicted_low_frequency_contribution_short_crested')} |")
    corr = ok["measured_low_envelope_correlation"]
    lines += ["", f"Correlation of the low-frequency part with the wave band's envelope²: "
              f"{corr.mean():+.2f} (positive in {int((corr > 0).sum())} of {len(corr)} blocks; "
              "negative under a set-down)."]
    if "predicted_skewness_exact_band" in ok:
        lines += ["", f"Sensitivity: the exact skewness of the finite-N second-order model on "
                  f"the wave band alone is {ok['predicted_skewness_exact_band'].mean():.4f} "
                  "(not the prediction: its extra terms are of the order of the third-order "
                  "terms the model lacks)."]
    if "mc_band_lo_hz" in ok:
        lines += ["", f"The Monte Carlo crests are simulated on the components "
                  f"{ok['mc_band_lo_hz'].min():.3f}–{ok['mc_band_hi_hz'].max():.3f} Hz of the "
                  "full-band spectrum, for the chosen sensor."]
    return lines


def suspect_summary(blocks: pd.DataFrame, include_suspect: bool) -> list[str]:
    """Markdown lines: how many blocks are suspect, why, and whether they are pooled."""
    if blocks.empty or "suspect" not in blocks:
        return []
    valid = blocks[blocks["valid"].astype(bool)]
    sus = valid[valid["suspect"].astype(bool)]
    if sus.empty:
        return [f"Plausibility: all {len(valid)} valid blocks pass the sea-state tests "
                "(troughs, crests, excursions, accelerations, kurtosis)."]
    kinds: dict[str, int] = {}
    for reason in sus["suspect_reason"]:
        for part in str(reason).split("; "):
            key = re.sub(r"[\d.]+", "#", part.split(" (")[0])
            kinds[key] = kinds.get(key, 0) + 1
    why = "; ".join(f"{n} × {k}" for k, n in kinds.items())
    return [f"Plausibility: **{len(sus)} of {len(valid)} valid blocks are suspect** ({why}); "
            + ("they are included in the pooled statistics (--include-suspect)."
               if include_suspect else
               "they are left out of the pooled statistics and z-scores.")]


def summary_markdown(res: _Validated, record: xr.Dataset) -> str:
    """The report: what was measured, what was predicted, and whether the data can tell."""
    p = res.power
    par = res.parameters
    lines = [f"# Validation of {record.attrs.get('source_file', 'the record')}", "",
             f"Sensor: **{par['sensor']}** (record's kind: "
             f"{record.attrs.get('sensor_kind')}); sample rate {record.attrs['sample_rate_hz']:g}"
             f" Hz; blocks of {par['block_s'] / 60:g} min; depth "
             f"{par['depth'] or 'deep water'}; current: "
             f"{par.get('adcp') or par['profile'] or 'none (shear-free)'}.", "",
             "Prediction: the leading-order skewness 3E[ζ₁²ζ₂]/σ³ of the kernels of the "
             f"sensor's record, σ² the block's measured variance, from the block's full-band "
             f"spectrum on {par['n_components']} components (converged in the number of "
             "components).", "",
             "QC: " + ", ".join(f"{record.attrs.get('qc_count_' + k, 0)} {k}" for k in
                                ("missing", "file_flag", "gap", "spike", "flat",
                                 "acceleration", "range"))
             + f" of {record.attrs.get('n_samples')} samples.", ""]
    b = res.blocks
    nb = len(b)
    lines.append(f"{p['n_valid_blocks']} of {nb} blocks valid; {p['n_pooled_blocks']} pooled.")
    lines += [""] + suspect_summary(b, bool(par.get("include_suspect")))
    if p["n_pooled_blocks"] == 0:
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
              f"{_fmt_blocks(p['blocks_shear_vs_shear_free'])}."]
    if "delta_sheared_vs_uniform_current" in p:
        lines.append(f"* ADCP current, sheared vs uniform (Δλ₃ = "
                     f"{p['delta_sheared_vs_uniform_current']:.2e}): "
                     f"{_fmt_blocks(p['blocks_sheared_vs_uniform_current'])}.")
    lines.append("")
    n_ok = p["n_pooled_blocks"]
    if p["blocks_detect_second_order"] > n_ok:
        lines.append(f"**This record cannot test second-order theory**: its {n_ok} blocks are "
                     f"fewer than the {p['blocks_detect_second_order']:,.0f} needed to tell "
                     "the predicted skewness from zero, let alone one sensor model from "
                     "another. Agreement below is agreement with Gaussian noise, not a "
                     "confirmation.")
    else:
        lines.append(f"The record has enough blocks ({n_ok}) to detect second order.")
    ok = b[b["valid"].astype(bool)]
    if not par.get("include_suspect"):
        ok = ok[~ok["suspect"].astype(bool)]
    lines += ["", "## Skewness by band", ""] + band_table(ok)
    lines += ["", "## Pooled skewness", "",
              "| model | χ² (n) | p | mean measured | mean predicted | mean meas − pred | z |",
              "|---|---|---|---|---|---|---|"]
    for _, r in res.pooled.iterrows():
        lines.append(f"| {r['model']} | {r['chi2']:.1f} ({r['n_blocks']}) | {r['chi2_p']:.2f} "
                     f"| {r['mean_measured']:+.4f} | {r['mean_predicted']:+.4f} "
                     f"| {r['mean_difference']:+.4f} ± {r['mean_difference_se']:.4f} | "
                     f"{r['z_score']:+.2f} |")
    lines += ["", "## Blocks", "",
              "| start | Hs [m] | λ₃ measured ± SE | predicted | low-frequency meas / pred | "
              "suspect |", "|---|---|---|---|---|---|"]
    for _, r in b.iterrows():
        if r["valid"]:
            lines.append(f"| {r['block_start']} | {r['hs_m']:.2f} | {r['measured_skewness']:+.3f}"
                         f" ± {r['measured_skewness_se']:.3f} | {r['predicted_skewness']:.4f} | "
                         f"{r['measured_low_frequency_contribution']:+.3f} / "
                         f"{r['predicted_low_frequency_contribution']:+.3f} | "
                         f"{r['suspect_reason'] or '–'} |")
        else:
            lines.append(f"| {r['block_start']} | – | skipped: {r['reason']} | – | – | – |")
    return "\n".join(lines) + "\n"
