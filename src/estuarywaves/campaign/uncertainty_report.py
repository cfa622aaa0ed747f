"""The input uncertainty in ``summary.md``: the ebb − flood tests and the variance budget.

The tables come from :mod:`estuarywaves.campaign.uncertainty_summary`; the
per-sea-state and per-phase ``_input_lo`` / ``_input_hi`` columns are in the
CSV tables beside the t-intervals.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from estuarywaves.fielddata.input_uncertainty import INPUTS

__all__ = ["EFFECT_WORDS", "differences_markdown", "budget_markdown", "input_interval"]

#: How summary.md names each per-phase effect.
EFFECT_WORDS = {
    "exact_skewness_change": "shear effect on skewness",
    "exact_rogue_shear": "P(crest > 1.25 Hs), shear",
    "exact_rogue_ratio": "shear effect on P(crest > 1.25 Hs) (ratio)",
    "exact_largest_crest_change": "shear effect on the largest of 1000 crests",
    "current_exact_skewness_change": "current effect on skewness",
    "current_exact_rogue_ratio": "current effect on P(crest > 1.25 Hs) (ratio)",
    "current_exact_largest_crest_change": "current effect on the largest of 1000 crests",
}


def _num(v: float, fmt: str = "+.3g") -> str:
    return format(v, fmt) if np.isfinite(v) else "n/a"


def input_interval(row: pd.Series, key: str, scale: float = 100.0, offset: float = 0.0,
                   fmt: str = "+.1f") -> str:
    """``" (inputs [lo, hi])"``: the phase interval with the input uncertainty, or ``""``."""
    lo, hi = row.get(key + "_input_lo", np.nan), row.get(key + "_input_hi", np.nan)
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return ""
    return (f" (with inputs [{format(scale * (lo - offset), fmt)}, "
            f"{format(scale * (hi - offset), fmt)}])")


def differences_markdown(differences: pd.DataFrame) -> str:
    """Ebb − flood of every effect: the difference, its interval and p-value with the input
    uncertainty, and without it (Welch, the sea states only)."""
    if differences.empty or "difference" not in differences:
        return ""
    lines = ["| effect | ebb / flood sea states | ebb − flood | 95% interval, with inputs | "
             "p, with inputs | 95% interval, sea states only | p, sea states only |",
             "|---|---|---|---|---|---|---|"]
    for _, r in differences.iterrows():
        lines.append(
            f"| {EFFECT_WORDS.get(r['effect'], r['effect'])} | {r['ebb_sea_states']} / "
            f"{r['flood_sea_states']} | {_num(r['difference'])} | "
            f"[{_num(r['difference_lo'])}, {_num(r['difference_hi'])}] | "
            f"{_num(r['p_value'], '.3g')} | "
            f"[{_num(r['difference_sampling_lo'])}, {_num(r['difference_sampling_hi'])}] | "
            f"{_num(r['p_value_sampling'], '.3g')} |")
    return "\n".join(lines) + "\n"


def budget_markdown(budget: pd.DataFrame) -> str:
    """The share of each input, and of the variation between sea states, in the variance of
    each phase mean (percent)."""
    if budget.empty:
        return ""
    parts = [*INPUTS, "sea_states"]
    lines = ["| phase | effect | mean input std per sea state | "
             + " | ".join(p.replace("_", " ") for p in parts) + " |",
             "|---|---|---|" + "---|" * len(parts)]
    for _, r in budget.iterrows():
        shares = " | ".join(_num(100 * r[f"share_{p}"], ".0f") + "%" for p in parts)
        lines.append(f"| {r['phase']} | {EFFECT_WORDS.get(r['effect'], r['effect'])} | "
                     f"{_num(r['input_std_mean'], '.2g')} | {shares} |")
    return "\n".join(lines) + "\n"
