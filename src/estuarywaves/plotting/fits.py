"""Goodness-of-fit figures for JONSWAP fits (matplotlib; not used by the physics modules)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

__all__ = ["plot_fit", "plot_fit_summary"]


def _text(fit: xr.Dataset, i: int) -> str:
    f = fit.isel(time=i)
    parts = []
    for p, fmt in (
        ("hs", ".2f"),
        ("fp", ".4f"),
        ("gamma", ".2f"),
        ("sigma_a", ".3f"),
        ("sigma_b", ".3f"),
    ):
        v, s = float(f[p]), float(f[f"{p}_std"])
        parts.append(
            f"{p} = {v:{fmt}} ± {s:{fmt}}" if np.isfinite(s) else f"{p} = {v:{fmt}} (bound)"
        )
    parts.append(f"r² = {float(f['r2']):.3f}  flag = {int(f['flag'])}")
    return "\n".join(parts)


def plot_fit(spectra: xr.Dataset, fit: xr.Dataset, index: int = 0, ax=None):  # type: ignore[no-untyped-def]
    """Measured and fitted spectrum at one time, with the parameters and r².

    Parameters
    ----------
    spectra : xarray.Dataset
        ``efth(time, freq)`` in m²/Hz.
    fit : xarray.Dataset
        From :func:`estuarywaves.fielddata.jonswap_fit.fit_jonswap` on ``spectra``.
    index : int
        Time index.
    ax : matplotlib Axes, optional
        Axes to draw on (a new figure otherwise).

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is None:
        ax = Figure(figsize=(6, 4)).add_subplot()
    f = spectra["freq"].values
    ax.plot(f, spectra["efth"].isel(time=index).values, "k.-", lw=0.8, label="measured")
    ax.plot(f, fit["efth_fit"].isel(time=index).values, "r-", lw=1.5, label="JONSWAP fit")
    lo, hi = fit.attrs.get("band_hz", (f[0], f[-1]))
    ax.axvspan(lo, hi, color="0.9", zorder=0, label="fit band")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("variance density (m²/Hz)")
    ax.set_title(str(np.datetime_as_string(spectra["time"].values[index], unit="m")))
    ax.text(
        0.98,
        0.97,
        _text(fit, index),
        transform=ax.transAxes,
        ha="right",
        va="top",
        fontsize=7,
        family="monospace",
    )
    ax.legend(loc="center right", fontsize=7)
    return ax


def plot_fit_summary(
    spectra: xr.Dataset, fit: xr.Dataset, path: str | Path | None = None, index: int | None = None
) -> Figure:
    """Four panels: an example fit, r² histogram, fitted Hs against Hm0, and r² in time.

    Parameters
    ----------
    spectra, fit : xarray.Dataset
        As for :func:`plot_fit`.
    path : path, optional
        Save the figure there (PNG by extension).
    index : int, optional
        Spectrum shown in the first panel (default: the median-r² fit).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = Figure(figsize=(10, 7), layout="constrained")
    axs = fig.subplots(2, 2)
    r2 = fit["r2"].values
    if index is None:
        finite = np.flatnonzero(np.isfinite(r2))
        index = int(finite[np.argsort(r2[finite])[finite.size // 2]]) if finite.size else 0
    plot_fit(spectra, fit, index, axs[0, 0])
    axs[0, 1].hist(
        r2[np.isfinite(r2)],
        bins=20,
        range=(min(0.0, np.nanmin(r2)) if np.isfinite(r2).any() else 0.0, 1.0),
        color="0.4",
    )
    axs[0, 1].set_xlabel("r²")
    axs[0, 1].set_ylabel("number of spectra")
    m0 = (spectra["efth"] * (spectra["df"] if "df" in spectra.coords else 1.0)).sum("freq")
    hm0 = 4 * np.sqrt(m0.values)
    ok = fit["ok"].values
    axs[1, 0].plot(hm0[ok], fit["hs"].values[ok], "b.", label="ok")
    axs[1, 0].plot(hm0[~ok], fit["hs"].values[~ok], "rx", label="flagged")
    lim = [0, np.nanmax(np.r_[hm0, fit["hs"].values, 1e-3]) * 1.05]
    axs[1, 0].plot(lim, lim, "k--", lw=0.8)
    axs[1, 0].set_xlabel("Hm0 of the measured spectrum (m)")
    axs[1, 0].set_ylabel("fitted Hs (m)")
    axs[1, 0].legend(fontsize=8)
    axs[1, 1].plot(fit["time"].values, r2, "k.", ms=3)
    axs[1, 1].set_ylabel("r²")
    axs[1, 1].tick_params(axis="x", labelrotation=30)
    fig.suptitle(f"JONSWAP fits: {fit.attrs.get('n_ok', '?')} of {fit.attrs.get('n_fits', '?')} ok")
    if path is not None:
        fig.savefig(path, dpi=100)
    return fig
