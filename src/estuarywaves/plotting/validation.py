"""Figures of ``estuarywaves validate``: crest exceedance and skewness, measured vs predicted."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_crest_exceedance", "plot_skewness_blocks", "plot_skewness_bands"]


def plot_crest_exceedance(crest: pd.DataFrame, title: str = "") -> Figure:
    """Pooled measured ``P(ζ_c > x Hs)`` with its Wilson interval against the predictions.

    ``crest`` has columns ``level``, ``measured``, ``measured_lo``, ``measured_hi`` and
    one column per prediction (``pred_<model>``).
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.6))
    ax = fig.add_subplot()
    x = crest["level"].to_numpy()
    y = crest["measured"].to_numpy()
    lo, hi = crest["measured_lo"].to_numpy(), crest["measured_hi"].to_numpy()
    ax.errorbar(x, np.maximum(y, 1e-6), yerr=[np.maximum(y - lo, 0), np.maximum(hi - y, 0)],
                fmt="ko", capsize=3, label="measured (95 % Wilson)")
    for col in crest.columns:
        if col.startswith("pred_"):
            ax.plot(x, np.maximum(crest[col].to_numpy(), 1e-6), "-", label=col[5:])
    ax.set_yscale("log")
    ax.set_xlabel("crest height / Hs")
    ax.set_ylabel("P(crest > x Hs)")
    ax.set_title(title or "crest exceedance, all blocks")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    return fig


def plot_skewness_blocks(blocks: pd.DataFrame, sensor: str, title: str = "") -> Figure:
    """Measured skewness ± 2 SE per block and the predictions for ``sensor`` and a fixed point."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.0, 4.2))
    ax = fig.add_subplot()
    t = pd.to_datetime(blocks["block_start"])
    ax.errorbar(t, blocks["measured_skewness"], yerr=2 * blocks["measured_skewness_se"],
                fmt="ko", capsize=3, label="measured ± 2 SE")
    ax.plot(t, blocks["predicted_skewness"], "rs-", label=f"predicted ({sensor})")
    if sensor != "fixed" and "predicted_skewness_fixed" in blocks:
        ax.plot(t, blocks["predicted_skewness_fixed"], "b^--", label="predicted (fixed point)")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_ylabel("skewness λ₃")
    ax.set_title(title or "skewness per block")
    ax.legend(fontsize=8)
    fig.autofmt_xdate()
    return fig


def plot_skewness_bands(blocks: pd.DataFrame, title: str = "") -> Figure:
    """Per block, measured (with SE) and predicted: full-band skewness, wave-band skewness and
    the low-frequency contribution ``3E[η_W²η_L]/σ³`` (columns of ``validation_blocks``)."""
    from matplotlib.figure import Figure

    panels = (("full band λ₃", "measured_skewness", "measured_skewness_se",
               "predicted_skewness"),
              ("wave band E[η_W³]/σ_W³", "measured_wave_band_skewness",
               "measured_wave_band_skewness_se", "predicted_wave_band_skewness"),
              ("low-frequency contribution 3E[η_W²η_L]/σ³",
               "measured_low_frequency_contribution", "measured_low_frequency_contribution_se",
               "predicted_low_frequency_contribution"))
    fig = Figure(figsize=(7.0, 7.5))
    axes = fig.subplots(3, 1, sharex=True)
    x = np.arange(len(blocks))
    suspect = blocks["suspect"].to_numpy(dtype=bool) if "suspect" in blocks else \
        np.zeros(len(blocks), bool)
    for ax, (name, meas, se, pred) in zip(axes, panels, strict=True):
        if meas not in blocks:
            continue
        y, e = blocks[meas].to_numpy(dtype=float), blocks[se].to_numpy(dtype=float)
        ax.errorbar(x[~suspect], y[~suspect], yerr=e[~suspect], fmt="ko", capsize=2,
                    label="measured ± SE")
        if suspect.any():
            ax.plot(x[suspect], y[suspect], "x", color="0.6", label="suspect (not pooled)")
        ax.plot(x, blocks[pred].to_numpy(dtype=float), "s-", mfc="none", label="predicted")
        if f"{pred}_short_crested" in blocks:
            ax.plot(x, blocks[f"{pred}_short_crested"].to_numpy(dtype=float), "^--", mfc="none",
                    label="short-crested")
        ax.axhline(0.0, color="0.8", lw=0.8)
        ax.set_ylabel(name, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_title(title or "skewness by band, per block")
    axes[-1].set_xlabel("block")
    return fig
