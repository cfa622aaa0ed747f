"""Figures of a campaign: time series, exceedance per tidal phase, profiles."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy.interpolate import PchipInterpolator  # noqa: E402

from estuarywaves.plotting.common import save_figure

__all__ = ["timeseries_figure", "exceedance_figure", "profiles_figure", "input_uncertainty_figure",
           "save_campaign_figures"]

PHASE_COLOURS = {"ebb": "tab:red", "flood": "tab:blue", "slack": "tab:gray", "unknown": "k"}


def timeseries_figure(result):
    """Hs, tidal phase and the predicted change of skewness against time."""
    per = result.per_sea_state
    cfg = result.config
    prim = per[per["profile"] == cfg.primary].sort_values("time")
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for phase, grp in prim.groupby("phase"):
        c = PHASE_COLOURS.get(phase, "k")
        axes[0].plot(grp["time"], grp["hs_m"], ".", color=c, label=phase)
        axes[1].plot(grp["time"], 100 * grp["nb_skewness_change"], ".", color=c)
        axes[2].plot(grp["time"], 100 * grp["kp_shift"], ".", color=c)
    ens = prim[prim["ensemble"]]
    if len(ens):
        se = 100 * ens["mc_skewness_se"] / ens["index"].map(
            per[per["profile"] == "no_shear"].set_index("index")["mc_skewness"]
        )
        axes[1].errorbar(ens["time"], 100 * ens["mc_skewness_change"], yerr=se, fmt="o",
                         mfc="none", color="k", label="Monte Carlo (± 1 s.e.)")
        axes[1].legend(loc="best", fontsize=8)
    axes[0].set_ylabel("Hs (m)")
    axes[0].legend(loc="best", fontsize=8, ncol=4)
    axes[1].set_ylabel("skewness change vs\nno shear (%)")
    axes[1].axhline(0, color="k", lw=0.5)
    axes[2].set_ylabel("k(ωp)/k0 − 1 (%)")
    axes[2].axhline(0, color="k", lw=0.5)
    axes[0].set_title(f"{cfg.name}: sea states and shear effects ({cfg.primary} continuation)")
    fig.autofmt_xdate()
    fig.tight_layout()
    return fig


#: Line styles of the exact curves, by prediction (other continuations: solid, thin).
EXACT_STYLES = {"no_current": ":", "no_shear": "--"}


def _exact_curves(result, phase_of, phase):
    """``{prediction: (levels, mean exact crest exceedance, rows)}`` over the phase's sea
    states: long-crested predictions on the measured depth, valid rows only."""
    curves: dict[str, list] = {}
    levels: dict[str, np.ndarray] = {}
    for i, res in (result.predictions or result.curves).items():
        if phase_of[i] != phase:
            continue
        for r in res:
            if (r.exact_crest and r.valid and "@" not in r.profile
                    and "~" not in r.profile):
                curves.setdefault(r.profile, []).append(np.asarray(r.exact_crest))
                levels[r.profile] = np.asarray(r.exact_crest_levels)
    return {k: (levels[k], np.nanmean(v, axis=0), len(v)) for k, v in curves.items()}


def _monte_carlo_points(result, phase_of, phase, name, at):
    """Pooled Monte Carlo crest exceedance of prediction ``name`` at levels ``at``, with
    95 % Wilson intervals: ``(p, lo, hi)`` (NaN without ensembles)."""
    from statsmodels.stats.proportion import proportion_confint

    k = np.zeros(at.size)
    n = 0
    for i, res in result.curves.items():
        if phase_of[i] != phase:
            continue
        for r in res:
            if r.profile == name and r.crest_exceedance and r.mc_crests:
                k += np.interp(at, r.crest_levels, r.crest_exceedance) * r.mc_crests
                n += r.mc_crests
    if n == 0:
        return np.full((3, at.size), np.nan)
    k = np.round(k)
    lo, hi = proportion_confint(k, n, alpha=0.05, method="wilson")
    return np.vstack([k / n, lo, hi])


def exceedance_figure(result):
    """Exact crest exceedance per tidal phase for every prediction, with Monte Carlo checks.

    Lines: the mean over the phase's sea states of the exact
    ``P(crest > x·Hs)`` (:mod:`estuarywaves.theory.exact_tails`) of each
    long-crested prediction on the measured depth, 0.5 to 1.6 Hs, over its valid
    rows (the legend gives their number); the uniform currents of the other
    continuations' ``U(0)`` thin and dashed.  Points: the
    pooled Monte Carlo counts of the shear-free and primary predictions on the
    ensembles' sea states, with 95 % Wilson intervals (the exact curves are
    means over all the phase's sea states, the points over its ensembles').
    """
    cfg = result.config
    phase_of = {s.index: s.phase for s in result.sea_states}
    source = result.predictions or result.curves
    phases = sorted({phase_of[i] for i in source})
    fig, axes = plt.subplots(1, max(len(phases), 1), figsize=(4.8 * max(len(phases), 1), 4.2),
                             squeeze=False)
    at = np.array([0.5, 0.75, 1.0, 1.25, 1.5])
    for ax, phase in zip(axes[0], phases, strict=False):
        colour = PHASE_COLOURS.get(phase, "k")
        def smooth(x, mean):
            # the exact curve between its levels: monotone in log P
            ok = mean > 0
            fine = np.linspace(x[ok][0], min(x[ok][-1], 1.6), 120)
            return fine, np.exp(PchipInterpolator(x[ok], np.log(mean[ok]))(fine))

        uniform_label = "uniform currents of the others' U(0)"
        palette = iter(("tab:green", "tab:purple", "tab:olive", "tab:cyan", "tab:brown"))
        for name, (x, mean, rows) in sorted(_exact_curves(result, phase_of, phase).items()):
            primary = name == cfg.primary
            if name.startswith("no_shear/"):
                ax.semilogy(*smooth(x, mean), "--", color="0.7", lw=0.7, label=uniform_label)
                uniform_label = None
                continue
            style = EXACT_STYLES.get(name, "-")
            other = "k" if name in EXACT_STYLES else next(palette)
            ax.semilogy(*smooth(x, mean), style, color=colour if primary else other,
                        lw=2.2 if primary else 1.0, label=f"{name.replace('_', ' ')} ({rows})")
        for name, marker in (("no_shear", "s"), (cfg.primary, "o")):
            p, lo, hi = _monte_carlo_points(result, phase_of, phase, name, at)
            ok = p > 0
            if ok.any():
                ax.errorbar(at[ok], p[ok], yerr=[p[ok] - lo[ok], hi[ok] - p[ok]], fmt=marker,
                            mfc="none", ms=5, color=colour if name == cfg.primary else "k",
                            label=f"{name.replace('_', ' ')}, Monte Carlo (95 %)")
        x = np.linspace(0, 1.6, 100)
        ax.semilogy(x, np.exp(-8 * x**2), ":", color="gray", lw=0.8, label="Rayleigh")
        ax.axvline(1.25, color="gray", lw=0.5)
        ax.set_ylim(1e-7, 1.5)
        ax.set_xlim(0.4, 1.65)
        ax.set_xlabel("crest height / Hs")
        ax.set_title(phase)
        ax.legend(fontsize=6, loc="lower left")
    axes[0][0].set_ylabel("P(crest > x·Hs), exact (lines)")
    fig.tight_layout()
    return fig


def profiles_figure(result, max_profiles: int = 2):
    """Measured along-wave profiles and their surface continuations (Earth frame).

    The horizontal axis spans the measured range widened by that range on each
    side; a continuation that leaves it is cut at the frame.
    """
    picks = []
    for phase in ("ebb", "flood", "slack"):
        for s in result.sea_states:
            if s.phase == phase and (s.index in result.curves or not result.curves):
                picks.append(s)
                break
    picks = picks[:max_profiles] or result.sea_states[:1]
    fig, axes = plt.subplots(1, len(picks), figsize=(4.5 * len(picks), 5), squeeze=False)
    for ax, s in zip(axes[0], picks, strict=True):
        ax.plot(s.u, s.z, "ko", ms=3, label="ADCP bins")
        zz = np.linspace(min(s.z.min(), -1.0), 0.0, 300)
        for name, ext in result.profiles[s.index].items():
            ax.plot(ext.profile.U(zz) + ext.surface_current, zz, label=name.replace("_", " "))
        ax.axhline(s.z[-1], color="gray", lw=0.5, ls=":")
        span = max(float(np.ptp(s.u)), 0.1)
        ax.set_xlim(float(s.u.min()) - span, float(s.u.max()) + span)
        ax.set_xlabel("current along the waves (m/s)")
        ax.set_title(f"{pd.Timestamp(s.time):%Y-%m-%d %H:%M} ({s.phase})")
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("z (m)")
    fig.tight_layout()
    return fig


#: The effects of the input-uncertainty figure: (column, label, scale, offset).
INPUT_PANELS = (("exact_skewness_change", "shear effect on\nskewness (%)", 100.0, 0.0),
                ("exact_rogue_ratio", "shear effect on\nP(crest > 1.25 Hs) (%)", 100.0, 1.0),
                ("exact_skewness_current_change", "current effect on\nskewness (%)", 100.0,
                 0.0))


def input_uncertainty_figure(result):
    """The effects of every sea state against time, with their 95 % input intervals as error
    bars, coloured by tidal phase (the primary continuation); None without the columns."""
    per = result.per_sea_state
    if "exact_skewness_change_input_lo" not in per:
        return None
    prim = per[per["profile"] == result.config.primary].sort_values("time")
    fig, axes = plt.subplots(len(INPUT_PANELS), 1, figsize=(10, 8), sharex=True)
    for ax, (col, label, scale, offset) in zip(axes, INPUT_PANELS, strict=True):
        for phase, grp in prim.groupby("phase"):
            y = scale * (grp[col].to_numpy(float) - offset)
            lo = scale * (grp[col + "_input_lo"].to_numpy(float) - offset)
            hi = scale * (grp[col + "_input_hi"].to_numpy(float) - offset)
            ax.errorbar(grp["time"], y, yerr=np.vstack([y - lo, hi - y]), fmt="o", ms=3,
                        capsize=2, color=PHASE_COLOURS.get(phase, "k"), label=phase)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_ylabel(label)
    axes[0].legend(loc="best", fontsize=8, ncol=4)
    axes[0].set_title(f"{result.config.name}: effects with their 95% input intervals "
                      f"({result.config.primary} continuation)")
    fig.autofmt_xdate()
    fig.tight_layout()
    return fig


def save_campaign_figures(result, folder: str | Path) -> list[Path]:
    """Save the figures as PNG (atomically) and return their paths."""
    folder = Path(folder)
    out = []
    for name, make in (("timeseries", timeseries_figure), ("exceedance_by_phase",
                                                           exceedance_figure),
                       ("profiles", profiles_figure),
                       ("input_uncertainty", input_uncertainty_figure)):
        fig = make(result)
        if fig is None:
            continue
        out.append(save_figure(fig, folder / f"{name}.png"))
        plt.close(fig)
    return out
