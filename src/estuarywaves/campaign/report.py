"""Campaign reports: CSV and Markdown tables, PNG figures and a provenance record.

Every file is written atomically (a temporary file in the same folder, then a
rename), so an interrupted run leaves either the previous file or the complete
new one, never a partial table.  ``provenance.json`` records the SHA-256 of
every input file, the full configuration, the seed, the package and library
versions and the time of the run.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import platform
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from estuarywaves._version import __version__
from estuarywaves.campaign.uncertainty_report import (
    budget_markdown,
    differences_markdown,
    input_interval,
)
from estuarywaves.campaign.warning_summary import (
    group_warnings,
    warning_groups_markdown,
    warnings_table,
)
from estuarywaves.fielddata.frames import BLOCKED_LIMIT
from estuarywaves.io.tables import with_units, write_csv
from estuarywaves.runtime.atomic import atomic_write_bytes

if TYPE_CHECKING:
    from estuarywaves.campaign.config import CampaignConfig
    from estuarywaves.campaign.pipeline import CampaignResult

__all__ = [
    "file_sha256",
    "provenance",
    "write_text",
    "write_table",
    "write_json",
    "write_campaign",
    "risk_table_markdown",
]


def file_sha256(path: str | Path) -> str:
    """SHA-256 of a file's bytes (hex)."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 text atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path: str | Path, data: dict) -> Path:
    """Write JSON atomically (NumPy scalars and NaN handled)."""

    def default(o):
        if isinstance(o, np.integer):
            return int(o)
        if isinstance(o, np.floating):
            return None if not np.isfinite(o) else float(o)
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, pd.Timestamp | np.datetime64 | _dt.datetime):
            return str(o)
        raise TypeError(f"not JSON serialisable: {type(o).__name__}")

    return write_text(path, json.dumps(data, indent=2, default=default, allow_nan=True) + "\n")


def _markdown(df: pd.DataFrame, floatfmt: str = ".4g") -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, row in df.iterrows():
        cells = []
        for v in row:
            if isinstance(v, float | np.floating):
                cells.append("" if not np.isfinite(v) else format(float(v), floatfmt))
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_table(df: pd.DataFrame, folder: str | Path, name: str) -> list[Path]:
    """``name.csv`` and ``name.md`` in ``folder``, both atomic, units in the column names.

    See :mod:`estuarywaves.io.tables` for the header convention (SI units).
    """
    folder = Path(folder)
    return [write_csv(folder / f"{name}.csv", df),
            write_text(folder / f"{name}.md", _markdown(with_units(df)))]


def provenance(config: CampaignConfig, inputs: list[Path], extra: dict | None = None) -> dict:
    """The provenance record of a run."""
    import scipy
    import xarray

    return {
        "package": "estuarywaves",
        "version": __version__,
        "created": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "xarray": xarray.__version__,
        "inputs": [{"path": str(p), "sha256": file_sha256(p), "bytes": Path(p).stat().st_size}
                   for p in inputs],
        "config": config.as_dict() if hasattr(config, "as_dict") else dict(config),
        **(extra or {}),
    }


def risk_table_markdown(per_phase: pd.DataFrame) -> str:
    """The ebb / flood / slack risk table in words and numbers (Markdown).

    The skewness change is the exact leading-order one of every sea state's
    kernels, the narrow band its labelled reference and the Monte Carlo its
    check on the ensembles; the rogue probabilities are the exact ones of every
    sea state (mean and t-interval over sea states), their shear effect the
    mean per-sea-state ratio, and the last column the z-scores of the Monte
    Carlo counts against the exact probabilities, without / with shear.
    """
    if per_phase.empty:
        return "No sea state was analysed.\n"

    def prob(v, lo=np.nan, hi=np.nan):
        if not np.isfinite(v):
            return "n/a"
        s = f"{v:.2e}"
        if np.isfinite(lo) and np.isfinite(hi):
            s += f" [{lo:.1e}, {hi:.1e}]"
        return s

    def get(r, key):
        return (r.get(key, np.nan), r.get(key + "_lo", np.nan), r.get(key + "_hi", np.nan))

    def z(v):
        return f"{v:+.1f}" if np.isfinite(v) else "n/a"

    lines = [
        "| phase | sea states (ensembles) | mean Hs (m) | skewness change | "
        "skewness change, narrow band (reference) | skewness change, Monte Carlo | "
        "P(crest > 1.25 Hs), no shear | P(crest > 1.25 Hs), shear | "
        "shear effect on P(crest > 1.25 Hs) | Monte Carlo count against exact (z) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in per_phase.iterrows():
        lines.append(
            f"| {r['phase']} | {r['sea_states']} ({r['ensembles']}) | {r['hs_mean_m']:.2f} | "
            f"{change_text(r, 'exact_skewness_change')}"
            f"{input_interval(r, 'exact_skewness_change')} | "
            f"{change_text(r, 'nb_skewness_change')} | {change_text(r, 'mc_skewness_change')} | "
            f"{prob(*get(r, 'exact_rogue_no_shear'))} | {prob(*get(r, 'exact_rogue_shear'))}"
            f"{input_interval(r, 'exact_rogue_shear', 1.0, 0.0, '.1e')} | "
            f"{change_text(r, 'exact_rogue_ratio', offset=1.0)}"
            f"{input_interval(r, 'exact_rogue_ratio', 100, 1)} | "
            f"{z(r.get('mc_rogue_z_no_shear', np.nan))} / {z(r.get('mc_rogue_z_shear', np.nan))} |"
        )
    from estuarywaves.campaign.measured_columns import risk_table_columns

    lines = risk_table_columns(lines, per_phase)
    return "\n".join(lines) + "\n"


#: What each frame of the spectra means, in the words of summary.md.
FRAME_WORDS = {
    "earth": "moored: absolute frequencies, mapped to the surface-current frame with the "
             "Doppler shift of each continuation",
    "surface": "drifting with the surface: intrinsic frequencies",
}


def effects_table_markdown(per_phase: pd.DataFrame) -> str:
    """The current effect and the shear effect side by side, by tidal phase (Markdown).

    Current effect: the primary continuation against ``no_current`` (the
    measured spectrum taken as intrinsic, no current); shear effect: against
    ``no_shear`` (a uniform current equal to the continuation's surface
    current: the Doppler shift only).  Long-crested rows, then short-crested
    ones where the campaign has them.  Empty without the columns.
    """
    if per_phase.empty or "current_mc_skewness_change" not in per_phase:
        return ""

    def pct(r, key):
        return change_text(r, key)

    def num(v, fmt):
        return format(v, fmt) if np.isfinite(v) else "n/a"

    def ratio(r, key):
        return change_text(r, key, offset=1.0)

    lines = [
        "| phase | sea | frame | mean U(0) along (m/s) | mean k_p U(0)/ω_p | "
        "current effect | current effect, narrow band | current effect, Monte Carlo | "
        "shear effect | shear effect, narrow band | shear effect, Monte Carlo | "
        "shear effect on P(crest > 1.25 Hs) | largest blocked share |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in per_phase.iterrows():
        common = (f"| {r['phase']} | {{sea}} | {r.get('frame', '')} | "
                  f"{num(r.get('surface_current_along_mean_m_s', np.nan), '+.2f')} | "
                  f"{num(r.get('doppler_peak_mean', np.nan), '+.3f')} | ")
        lines.append(common.format(sea="long-crested")
                     + f"{pct(r, 'current_exact_skewness_change')} | "
                     f"{pct(r, 'current_nb_skewness_change')} | "
                     f"{pct(r, 'current_mc_skewness_change')} | "
                     f"{pct(r, 'exact_skewness_change')} | {pct(r, 'nb_skewness_change')} | "
                     f"{pct(r, 'mc_skewness_change')} | {ratio(r, 'exact_rogue_ratio')} | "
                     f"{num(r.get('blocked_share_max', np.nan), '.1%')} |")
        if np.isfinite(r.get("sc_mc_skewness_change", np.nan)):
            lines.append(common.format(sea="short-crested")
                         + f"{pct(r, 'sc_current_exact_skewness_change')} | "
                         f"{pct(r, 'sc_current_nb_skewness_change')} | "
                         f"{pct(r, 'sc_current_mc_skewness_change')} | "
                         f"{pct(r, 'sc_exact_skewness_change')} | "
                         f"{pct(r, 'sc_nb_skewness_change')} | {pct(r, 'sc_mc_skewness_change')} "
                         f"| {ratio(r, 'sc_exact_rogue_ratio')} | |")
    return "\n".join(lines) + "\n"


def change_text(row: pd.Series, key: str, *, offset: float = 0.0, digits: int = 1) -> str:
    """``row[key] − offset`` in percent with its ``_lo``/``_hi`` interval ("n/a" if missing)."""
    v, lo, hi = (row.get(key, np.nan), row.get(key + "_lo", np.nan), row.get(key + "_hi", np.nan))
    if not np.isfinite(v):
        return "n/a"
    out = f"{100 * (v - offset):+.{digits}f}%"
    if np.isfinite(lo) and np.isfinite(hi):
        out += f" [{100 * (lo - offset):+.{digits}f}, {100 * (hi - offset):+.{digits}f}]"
    return out


def largest_crest_table_markdown(per_phase: pd.DataFrame) -> str:
    """The expected largest crest among 1000 waves, exact, by tidal phase (Markdown; empty
    without the columns): without and with shear, long- and short-crested, and the change."""
    if per_phase.empty or "exact_largest_crest_change" not in per_phase:
        return ""

    def num(v):
        return f"{v:.3f}" if np.isfinite(v) else "n/a"

    def pct(r, key):
        return change_text(r, key, digits=2)

    lines = ["| phase | largest crest / Hs, no shear | shear | change by shear | "
             "short-crested: no shear / shear / change |", "|---|---|---|---|---|"]
    for _, r in per_phase.iterrows():
        sc = (f"{num(r.get('sc_exact_largest_crest_no_shear', np.nan))} / "
              f"{num(r.get('sc_exact_largest_crest_shear', np.nan))} / "
              f"{pct(r, 'sc_exact_largest_crest_change')}")
        lines.append(f"| {r['phase']} | {num(r['exact_largest_crest_no_shear'])} | "
                     f"{num(r['exact_largest_crest_shear'])} | "
                     f"{pct(r, 'exact_largest_crest_change')} | {sc} |")
    return "\n".join(lines) + "\n"


def sensitivity_table_markdown(per_phase: pd.DataFrame) -> str:
    """How the exact rogue probability and its shear effect move with the spectrum's
    cut-off (3 and 4 peak frequencies) and with twice the components, by tidal phase
    (Markdown; empty without the columns)."""
    if per_phase.empty or "sensitivity_cut3_rogue_change" not in per_phase:
        return ""

    def pct(v):
        return f"{100 * v:+.1f}%" if np.isfinite(v) else "n/a"

    lines = ["| phase | sea states | P(crest > 1.25 Hs): cut at 3 f_p / 4 f_p / 2N | "
             "shear effect on it: cut at 3 f_p / 4 f_p / 2N |", "|---|---|---|---|"]
    for _, r in per_phase.iterrows():
        n = int(r.get("sensitivity_double_n_sea_states", 0) or 0)
        if not n:
            continue
        lines.append(
            f"| {r['phase']} | {n} | " + " / ".join(
                pct(r[f"sensitivity_{c}_rogue_change"]) for c in ("cut3", "cut4", "double_n"))
            + " | " + " / ".join(
                pct(r[f"sensitivity_{c}_ratio_change"]) for c in ("cut3", "cut4", "double_n"))
            + " |")
    return "\n".join(lines) + "\n" if len(lines) > 2 else ""


def split_notes(notes: list[str]) -> tuple[list[str], list[str]]:
    """``(notes, warnings)``: the campaign's notes, and its ``"warning: "`` lines' texts."""
    plain = [n for n in notes if not n.startswith("warning: ")]
    warned = [n[len("warning: "):] for n in notes if n.startswith("warning: ")]
    return plain, warned


def depth_table_markdown(per_phase: pd.DataFrame) -> str:
    """Finite depth against the deep-water assumption, by tidal phase (Markdown).

    Empty when no sea state had a finite depth.  Monte Carlo skewness on the
    measured depth and in deep water, on the same random components, the exact
    rogue probabilities (mean over sea states) and Forristall's (2000)
    shear-free reference.
    """
    if per_phase.empty or "deep_mc_rogue_no_shear" not in per_phase:
        return ""
    if not np.isfinite(per_phase["depth_mean_m"].to_numpy(dtype=float)).any():
        return ""

    def num(v, fmt):
        return format(v, fmt) if np.isfinite(v) else "n/a"

    def pct(v):
        return f"{100 * v:+.1f}%" if np.isfinite(v) else "n/a"

    lines = [
        "| phase | mean depth (m) | mean k_p h | skewness no shear, depth / deep | "
        "skewness change, depth / deep | P(crest > 1.25 Hs) no shear, depth / deep / "
        "Forristall | P(crest > 1.25 Hs) shear, depth / deep | outside second order |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in per_phase.iterrows():
        lines.append(
            f"| {r['phase']} | {num(r['depth_mean_m'], '.1f')} | {num(r['kp_h_mean'], '.2f')} | "
            f"{num(r['mc_skewness_no_shear'], '.3f')} / "
            f"{num(r['deep_mc_skewness_no_shear'], '.3f')} | "
            f"{pct(r['mc_skewness_change'])} / {pct(r['deep_mc_skewness_change'])} | "
            f"{num(r['exact_rogue_no_shear'], '.2e')} / "
            f"{num(r['deep_exact_rogue_no_shear'], '.2e')} / "
            f"{num(r['forristall_rogue_no_shear'], '.2e')} | "
            f"{num(r['exact_rogue_shear'], '.2e')} / {num(r['deep_exact_rogue_shear'], '.2e')} | "
            f"{int(r['invalid_sea_states'])} of {int(r['sea_states'])} |"
        )
    return "\n".join(lines) + "\n"


def short_crested_table_markdown(per_phase: pd.DataFrame) -> str:
    """Long-crested and short-crested predictions side by side, by tidal phase (Markdown).

    Empty when no sea state had a short-crested ensemble.  Monte Carlo
    skewness without shear and its change by the shear, exact rogue
    probabilities with and without shear (95% t-intervals over the sea states
    with a short-crested ensemble, long- and short-crested alike), for the
    long-crested sea along the mean direction and for the measured spread on
    the vector current, with Forristall's (2000) long- and short-crested
    shear-free references.
    """
    if per_phase.empty or "sc_mc_rogue_no_shear" not in per_phase:
        return ""

    def num(v, fmt):
        return format(v, fmt) if np.isfinite(v) else "n/a"

    def pct(v):
        return f"{100 * v:+.1f}%" if np.isfinite(v) else "n/a"

    def ci(r, key):
        return (f"{num(r[key], '.2e')} [{num(r[key + '_lo'], '.1e')}, "
                f"{num(r[key + '_hi'], '.1e')}]")

    lines = [
        "| phase | sea states | skewness no shear, long / short-crested | "
        "skewness change by shear, long / short-crested | P(crest > 1.25 Hs) no shear, "
        "long-crested / short-crested | Forristall 2-D / 3-D | P(crest > 1.25 Hs) shear, "
        "long-crested / short-crested |",
        "|---|---|---|---|---|---|---|",
    ]
    for _, r in per_phase.iterrows():
        if not int(r.get("short_crested_sea_states", 0) or 0):
            continue
        lines.append(
            f"| {r['phase']} | {int(r['short_crested_sea_states'])} | "
            f"{num(r['mc_skewness_no_shear'], '.3f')} / "
            f"{num(r['sc_mc_skewness_no_shear'], '.3f')} | "
            f"{pct(r['mc_skewness_change'])} / {pct(r['sc_mc_skewness_change'])} | "
            f"{ci(r, 'sc_lc_exact_rogue_no_shear')} / {ci(r, 'sc_exact_rogue_no_shear')} | "
            f"{num(r['forristall_rogue_no_shear'], '.2e')} / "
            f"{num(r['sc_forristall_rogue_no_shear'], '.2e')} | "
            f"{ci(r, 'sc_lc_exact_rogue_shear')} / {ci(r, 'sc_exact_rogue_shear')} |"
        )
    return "\n".join(lines) + "\n" if len(lines) > 2 else ""


def _write_tables(result: CampaignResult, out: Path) -> list[Path]:
    """Write the campaign's data tables, each as CSV and Markdown, into ``out``.

    Parameters
    ----------
    result : CampaignResult
        The campaign's tables: ``per_sea_state``, ``per_phase``, ``extrapolation``,
        ``skipped`` and, when present and not empty, ``differences`` and ``budget``.
    out : Path
        Output folder.

    Returns
    -------
    list of Path
        The files written, in order.
    """
    tables: list[Path] = []
    tables += write_table(result.per_sea_state, out, "per_sea_state")
    tables += write_table(result.per_phase, out, "per_phase")
    tables += write_table(result.extrapolation, out, "extrapolation_comparison")
    tables += write_table(result.skipped, out, "skipped")
    for name in ("differences", "budget"):
        table = getattr(result, name, None)
        if table is not None and not table.empty:
            tables += write_table(table, out, {"differences": "ebb_flood_differences",
                                               "budget": "uncertainty_budget"}[name])
    return tables


def _summary_head(result: CampaignResult) -> list[str]:
    """Title, method paragraph and risk table of the campaign summary.

    Parameters
    ----------
    result : CampaignResult
        The campaign; its configuration names the campaign and the primary continuation.

    Returns
    -------
    list of str
        Markdown lines; the input-uncertainty paragraph stands before the risk table
        when ``per_phase`` carries input intervals.
    """
    cfg = result.config
    summary = [
        f"# {cfg.name}: shear effects on second-order wave statistics",
        "",
        f"Primary surface continuation: `{cfg.primary}`. Changes are relative to the "
        "shear-free prediction from the same spectrum; brackets are 95% t-intervals over the "
        "phase's sea states. The skewness change is the exact leading-order one of every sea "
        "state's second-order kernels, with the narrow-band value as a labelled reference and "
        "the Monte Carlo ensembles as a check. The rogue probabilities are exact: the "
        "second-order crest tail of every sea state's own kernels (docs/rogue_probability.md), "
        "not a count; their shear effect is the mean per-sea-state ratio, and the last column "
        "sets the Monte Carlo counts of the ensembles against the exact probabilities of the "
        "same components (z-scores without / with shear).",
        "",
        risk_table_markdown(result.per_phase),
    ]
    if "exact_skewness_change_input_lo" in result.per_phase:
        summary[-1:-1] = [
            "\"With inputs\": the interval of the phase mean when the measurement's own "
            "uncertainty is added (spectrum, ADCP noise, bin depth, water depth, direction, "
            "pairing; docs/uncertainty.md): the sea states' scatter already holds the errors "
            "independent between sea states, and the common ones (the bins' height, the "
            "depth datum) are added to it.",
            "",
        ]
    return summary


def _summary_uncertainty(result: CampaignResult) -> list[str]:
    """Ebb − flood differences and the variance budget of the campaign summary.

    Parameters
    ----------
    result : CampaignResult
        The campaign; ``differences`` and ``budget`` may be absent or empty.

    Returns
    -------
    list of str
        Markdown lines, empty when neither table has rows.
    """
    summary: list[str] = []
    differences = differences_markdown(getattr(result, "differences", pd.DataFrame()))
    if differences:
        summary += [
            "Ebb − flood, per effect (the primary continuation): the difference of the phase "
            "means with its 95% interval and p-value, with the input uncertainty and with the "
            "sea states' scatter only (Welch).",
            "",
            differences,
        ]
    budget = budget_markdown(getattr(result, "budget", pd.DataFrame()))
    if budget:
        summary += [
            "Variance budget: the share of each input, and of the variation between sea "
            "states, in the variance of each phase mean (`uncertainty_budget.csv`; the "
            "per-sea-state input intervals are the `_input_lo` / `_input_hi` columns of "
            "per_sea_state, and `<effect>_input_dominant` names the input that dominates each).",
            "",
            budget,
        ]
    return summary


def _summary_crests(result: CampaignResult) -> list[str]:
    """Largest-crest and tail-sensitivity sections of the campaign summary.

    Parameters
    ----------
    result : CampaignResult
        The campaign; the sections appear only when ``per_phase`` has their columns.

    Returns
    -------
    list of str
        Markdown lines, possibly empty.
    """
    summary: list[str] = []
    largest = largest_crest_table_markdown(result.per_phase)
    if largest:
        summary += [
            "The expected largest crest among 1000 waves (exact up-crossing rates, Rice–Poisson: "
            "about 2 % above the Monte Carlo mean, the grouping of high crests, "
            "docs/rogue_probability.md), in units of each sea state's Hs; mean over the "
            "phase's sea states, the change with its 95% t-interval:",
            "",
            largest,
        ]
    sensitivity = sensitivity_table_markdown(result.per_phase)
    if sensitivity:
        summary += [
            "What the exact rogue probability owes to the spectrum's high-frequency tail and "
            "to the number of components (the primary continuation and no shear, on the "
            "ensembles' sea states; mean relative changes against the full spectrum on "
            f"{int(result.per_phase['exact_components'].max())} components, each in units of "
            "its own Hs): bound waves grow with the components' wavenumbers, so every "
            "statistic beyond leading order depends on the cut-off.",
            "",
            sensitivity,
        ]
    return summary


def _summary_predictions(result: CampaignResult) -> list[str]:
    """Frame, water-depth and short-crested sections of the campaign summary.

    Parameters
    ----------
    result : CampaignResult
        The campaign; each section appears only when ``per_phase`` has its columns.

    Returns
    -------
    list of str
        Markdown lines, possibly empty.
    """
    summary: list[str] = []
    effects = effects_table_markdown(result.per_phase)
    if effects:
        frames_used = sorted(set(result.inputs.frames)) or ["earth"]
        summary += [
            "Frame of the spectra: " + ", ".join(
                f"`{f}` ({FRAME_WORDS[f]})" for f in frames_used) + ". "
            "Three predictions per sea state: `no_current` (the measured spectrum as "
            "intrinsic, no current), `no_shear` (a uniform current equal to the "
            "continuation's surface current U(0): the Doppler shift only) and each "
            "continuation with its own U(0). The current effect is a continuation against "
            "`no_current`; the shear effect (the paper's quantity) against the uniform "
            "current with the same U(0). For a drifter the two coincide.",
            "",
            effects,
        ]
    depth_table = depth_table_markdown(result.per_phase)
    if depth_table:
        summary += [
            "Water depth: the same sea states on their measured depth and under the "
            "deep-water assumption (Monte Carlo on the same random components; "
            "`no_shear@deep` and `<profile>@deep` rows in per_sea_state), with Forristall's "
            "(2000) long-crested second-order crest distribution as the shear-free reference "
            "marine engineers use.",
            "",
            depth_table,
        ]
    sc_table = short_crested_table_markdown(result.per_phase)
    if sc_table:
        summary += [
            "Short-crested seas: the same sea states with their measured directional spread "
            "on the vector current (`no_shear~spread` and `<profile>~spread` rows in "
            "per_sea_state; `spreading_source` says where each distribution comes from), "
            "beside the long-crested sea along the mean direction. The long-crested "
            "columns are over all sea states with an ensemble.",
            "",
            sc_table,
        ]
    return summary


def _continuation_notes(per: pd.DataFrame) -> list[str]:
    """Notes on continuations that leave the measured range, and on steep rows.

    Parameters
    ----------
    per : pandas.DataFrame
        The per-sea-state table, with columns ``profile`` and ``continuation_note``
        (``steepness`` optional).

    Returns
    -------
    list of str
        One note per profile with flagged rows.
    """
    notes: list[str] = []
    flagged = per[per["continuation_note"].fillna("") != ""]
    for name, grp in flagged.groupby("profile"):
        total = int((per["profile"] == name).sum())
        notes.append(f"{len(grp)} of {total} `{name}` continuations leave the measured "
                     "range by more than its width or depart from the bins by more than "
                     "the fit tolerance (continuation_note in per_sea_state)")
    steep = per[per["steepness"] > 0.3] if "steepness" in per else per.iloc[:0]
    for name, grp in steep.groupby("profile"):
        notes.append(f"{len(grp)} `{name}` rows have a bulk steepness k_p Hs/2 above 0.3, "
                     "far outside second-order theory (the paper uses 0.14)")
    return notes


def _omission_notes(per: pd.DataFrame) -> list[str]:
    """Notes on omitted critical-layer pairs, invalid rows and blocked components.

    Parameters
    ----------
    per : pandas.DataFrame
        The per-sea-state table; the columns ``omission_flag``, ``valid`` and
        ``blocked_share`` are each optional.

    Returns
    -------
    list of str
        One note per profile and kind of flag.
    """
    notes: list[str] = []
    if "omission_flag" in per:
        flagged = per[per["omission_flag"].fillna(False).astype(bool)]
        for name, grp in flagged.groupby("profile"):
            worst = float(np.nanmax(np.abs(grp[["omission_skewness_lo",
                                                "omission_skewness_hi"]].values)))
            notes.append(
                f"{len(grp)} `{name}` ensembles omit critical-layer pairs whose estimated "
                f"effect exceeds the Monte Carlo error (up to {worst:.2g} in skewness; "
                "columns omission_* and omission_flag in per_sea_state)"
            )
    if "valid" in per:
        bad = per[~per["valid"].fillna(True).astype(bool)]
        for name, grp in bad.groupby("profile"):
            notes.append(
                f"{len(grp)} `{name}` rows are outside second-order validity "
                "(validity_note in per_sea_state: Stokes ratio A⁺Hs/2 > 0.1, a secondary "
                "crest, or Ursell number Hs L²/d³ > 26.3); they are reported, not dropped"
            )
    if "blocked_share" in per:
        blocked = per[per["blocked_share"].fillna(0) > 0]
        for name, grp in blocked.groupby("profile"):
            over = int((grp["blocked_share"] > BLOCKED_LIMIT).sum())
            notes.append(
                f"{len(grp)} `{name}` rows omit wave components blocked by the opposing "
                f"current (up to {100 * grp['blocked_share'].max():.2g}% of the variance; "
                f"{over} above {100 * BLOCKED_LIMIT:.0f}%, flagged invalid; blocked_share "
                "in per_sea_state)")
    return notes


def _pair_notes(per: pd.DataFrame) -> list[str]:
    """Notes on resonant and critical-layer pairs and on rows that failed.

    Parameters
    ----------
    per : pandas.DataFrame
        The per-sea-state table; the columns ``resonant_pairs``, ``critical_pairs``
        (with ``critical_energy``) and ``error`` are each optional.

    Returns
    -------
    list of str
        One note per profile and kind of flag.
    """
    notes: list[str] = []
    if "resonant_pairs" in per:
        res = per[per["resonant_pairs"].fillna(0) > 0]
        for name, grp in res.groupby("profile"):
            notes.append(
                f"{len(grp)} `{name}` ensembles omit pairs near the free long-wave "
                "resonance (resonant_pairs, resonant_energy in per_sea_state)"
            )
    crit = per[per["critical_pairs"] > 0] if "critical_pairs" in per else per.iloc[:0]
    for name, grp in crit.groupby("profile"):
        notes.append(f"{len(grp)} `{name}` rows omit critical-layer pairs from the kernels "
                     f"(at most {100 * grp['critical_energy'].max():.2g}% of the pair "
                     "energy; see the validity column)")
    failed = per[per["error"].fillna("") != ""] if "error" in per else per.iloc[:0]
    for name, grp in failed.groupby("profile"):
        notes.append(f"{len(grp)} `{name}` rows could not be analysed (see the error column)")
    return notes


def _summary_tail(result: CampaignResult, notes: list[str], warned: list[str]) -> list[str]:
    """Notes, grouped warnings and skipped spectra that close the campaign summary.

    Parameters
    ----------
    result : CampaignResult
        The campaign; its per-sea-state flags add notes and its ``skipped`` table
        is counted by reason.
    notes : list of str
        The campaign's plain notes; the per-sea-state notes are appended to it.
    warned : list of str
        The campaign's warnings (written to ``warnings.csv``).

    Returns
    -------
    list of str
        Markdown lines.
    """
    summary: list[str] = []
    per = result.per_sea_state
    if "continuation_note" in per:
        notes += _continuation_notes(per)
        notes += _omission_notes(per)
        notes += _pair_notes(per)
    if notes:
        summary += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
    summary += warning_groups_markdown(group_warnings(warned), len(warned), "warnings.csv")
    if len(result.skipped):
        counts = result.skipped["reason"].value_counts()
        summary += [f"Skipped spectra: {len(result.skipped)}", ""]
        summary += [f"- {n} × {reason}" for reason, n in counts.items()] + [""]
    return summary


def _write_provenance(result: CampaignResult, out: Path, written: dict[str, list[Path]]) -> Path:
    """Write ``provenance.json``: input hashes, parameters, seed and the outputs written.

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    out : Path
        Output folder.
    written : dict
        The files written so far, by kind; their names are listed as outputs.

    Returns
    -------
    Path
        The provenance file.
    """
    cfg = result.config
    inputs = list(cfg.spectra_files) + list(cfg.adcp_files)
    inputs += list(getattr(cfg, "elevation_files", ()))
    if cfg.source is not None:
        inputs.append(Path(cfg.source))
    prov = provenance(
        cfg,
        inputs,
        {
            "seed": cfg.seed,
            "sea_states": len(result.sea_states),
            "ensembles": sorted(int(i) for i in result.curves),
            "skipped": int(len(result.skipped)),
            "notes": list(result.inputs.notes),
            "spectra_frames": {str(p): f for p, f in zip(cfg.spectra_files,
                                                         result.inputs.frames, strict=False)},
            "outputs": [str(p.name) for v in written.values() for p in v],
        },
    )
    return write_json(out / "provenance.json", prov)


def write_campaign(
    result: CampaignResult, *, figures: bool = True, folder: str | Path | None = None
) -> dict[str, list[Path]]:
    """Write every table, figure and the provenance of a campaign to ``config.output``.

    Parameters
    ----------
    result : CampaignResult
    figures : bool
        Also write the PNG figures.
    folder : path, optional
        Write here instead of ``config.output`` (the staging folder of
        :func:`estuarywaves.runtime.atomic.staged_folder`).

    Returns
    -------
    dict
        ``{"tables": [...], "figures": [...], "provenance": [...]}`` paths.
    """
    cfg = result.config
    out = Path(cfg.output) if folder is None else Path(folder)
    written: dict[str, list[Path]] = {"tables": [], "figures": [], "provenance": []}
    written["tables"] += _write_tables(result, out)
    summary = _summary_head(result)
    summary += _summary_uncertainty(result)
    summary += _summary_crests(result)
    summary += _summary_predictions(result)
    notes, warned = split_notes(result.inputs.notes)
    if warned:
        written["tables"].append(write_csv(out / "warnings.csv", warnings_table(warned)))
    summary += _summary_tail(result, notes, warned)
    written["tables"].append(write_text(out / "summary.md", "\n".join(summary)))
    if figures:
        from estuarywaves.plotting import campaign as campaign_plots

        written["figures"] = campaign_plots.save_campaign_figures(result, out)
    written["provenance"].append(_write_provenance(result, out, written))
    return written
