r"""Input uncertainty in the campaign's tables: per sea state, per phase, ebb − flood, budget.

Model of a phase (``n`` sea states, effects ``y_i``).  Each ``y_i`` is the true
effect of its sea state plus the input error ``e_i = Σ_k e_{ik}``.  Inputs
independent between sea states (the spectrum's χ² noise, the ADCP's ping
noise, the direction, the pairing) scatter the ``y_i``, so the sample variance
``s²`` already holds them; inputs common to the campaign
(:data:`~estuarywaves.fielddata.input_uncertainty.COMMON_INPUTS`: the sensor's
height, the depth datum) move every sea state together, by ``Δ_{ik}`` per
standard deviation, and the sample variance cannot see them.  The variance of
the phase mean is therefore

.. math::

    V = \frac{s^2}{n} + \sum_{k\ \mathrm{common}} \bar\Delta_k^2 ,
    \qquad \bar\Delta_k = \frac{1}{n}\sum_i \Delta_{ik},

with the Satterthwaite degrees of freedom ``V²/((s²/n)²/(n − 1))`` of the
t-quantile (the common part taken as known).  With no input noise ``V = s²/n``
and the interval is today's t-interval (statsmodels), exactly.

Ebb − flood: ``d = ȳ_e − ȳ_f``, ``V = s_e²/n_e + s_f²/n_f + Σ_k (Δ̄_{e,k} − Δ̄_{f,k})²``
(a common error cancels where it moves both phases alike), Welch–Satterthwaite
degrees of freedom, the two-sided p-value of ``d/√V``.

Budget: the shares of ``V`` of each independent input (``Σ_i σ_{ik}²/n²``), of
each common one (``Δ̄_k²``) and of the variation between sea states
(``s²/n`` less the independent inputs' part, at least 0).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy import stats

from estuarywaves.campaign.uncertainty import EFFECTS, Z95, Propagated
from estuarywaves.fielddata.input_uncertainty import COMMON_INPUTS, INPUTS

__all__ = ["PHASE_EFFECTS", "phase_interval", "sea_state_columns", "phase_columns",
           "phase_differences", "budget"]

#: Per-phase name of each propagated effect (the risk table's keys).
PHASE_EFFECTS = {
    "exact_skewness_change": "exact_skewness_change",
    "exact_rogue_shear": "exact_rogue",
    "exact_rogue_ratio": "exact_rogue_ratio",
    "exact_largest_crest_change": "exact_largest_crest_1000_change",
    "current_exact_skewness_change": "exact_skewness_current_change",
    "current_exact_rogue_ratio": "exact_rogue_current_ratio",
    "current_exact_largest_crest_change": "exact_largest_crest_1000_current_change",
}

#: The phases whose difference is tested.
DIFFERENCE = ("ebb", "flood")


def _common_mean(props: list[Propagated], effect: str) -> dict[str, float]:
    return {k: float(np.mean([p.signed(effect, k) for p in props])) for k in COMMON_INPUTS}


def _finite(values, props):
    v = np.asarray(values, dtype=float)
    ok = np.isfinite(v)
    return v[ok], [p for p, o in zip(props, ok, strict=True) if o]


def phase_interval(values: ArrayLike, props: list[Propagated], effect: str,
                   alpha: float = 0.05) -> tuple[float, float, float, float]:
    """``(mean, lo, hi, V)`` of a phase mean with the input uncertainty (module docstring).

    Parameters
    ----------
    values : array_like, shape (n,)
        The sea states' effects.
    props : list of Propagated
        Their propagations, in the same order.
    effect : str
        One of :data:`~estuarywaves.campaign.uncertainty.EFFECTS`.
    """
    from statsmodels.stats.weightstats import DescrStatsW

    v, props = _finite(values, props)
    if v.size < 2:
        return (float(v[0]) if v.size else np.nan, np.nan, np.nan, np.nan)
    d = DescrStatsW(v)
    sampling = float(d.std_mean) ** 2
    common = sum(x**2 for x in _common_mean(props, effect).values())
    if common == 0:
        lo, hi = d.tconfint_mean(alpha)
        return float(d.mean), float(lo), float(hi), sampling
    total = sampling + common
    df = total**2 / (sampling**2 / (v.size - 1)) if sampling > 0 else np.inf
    half = float(stats.t.ppf(1 - alpha / 2, df)) * np.sqrt(total)
    return float(d.mean), float(d.mean) - half, float(d.mean) + half, total


def sea_state_columns(per: pd.DataFrame, primary: str, props: dict[int, Propagated],
                      sources: dict[int, dict]) -> pd.DataFrame:
    """``per`` with the input columns: every row its sea state's inputs and their sources,
    the primary rows ``<effect>_input_lo/_hi/_std/_dominant`` and ``validity_input_changes``
    (:func:`estuarywaves.campaign.uncertainty.input_columns`)."""
    from estuarywaves.campaign.uncertainty import input_columns

    per = per.copy()
    src = pd.DataFrame([{"index": i, **c} for i, c in sources.items()])
    if not src.empty:
        per = per.merge(src, on="index", how="left")
    rows = []
    for pos, r in per[per["profile"] == primary].iterrows():
        if int(r["index"]) in props:
            values = {e: r[e] for e in EFFECTS}
            rows.append((pos, input_columns(props[int(r["index"])], values)))
    if rows:
        extra = pd.DataFrame([c for _, c in rows], index=[p for p, _ in rows])
        per = per.join(extra)
    return per


def _phase_props(per: pd.DataFrame, primary: str, props: dict[int, Propagated], phase: str):
    sel = per[(per["phase"] == phase) & (per["profile"] == primary)]
    sel = sel[sel["index"].isin(list(props))]
    return sel, [props[int(i)] for i in sel["index"]]


def phase_columns(per_phase: pd.DataFrame, per: pd.DataFrame, primary: str,
                  props: dict[int, Propagated]) -> pd.DataFrame:
    """``per_phase`` with ``<key>_input_lo`` and ``<key>_input_hi`` beside each effect's
    t-interval: the phase mean's interval with the input uncertainty (module docstring)."""
    out = per_phase.copy()
    for key, effect in PHASE_EFFECTS.items():
        lo, hi = [], []
        for phase in out["phase"]:
            sel, pr = _phase_props(per, primary, props, phase)
            _, a, b, _ = phase_interval(sel[effect].to_numpy(dtype=float), pr, effect)
            lo.append(a)
            hi.append(b)
        out[key + "_input_lo"] = lo
        out[key + "_input_hi"] = hi
    return out


def phase_differences(per: pd.DataFrame, primary: str, props: dict[int, Propagated],
                      alpha: float = 0.05) -> pd.DataFrame:
    """Ebb − flood of every effect: difference, 95 % interval, p-value, degrees of freedom,
    with and without the input uncertainty (``_sampling``: today's Welch test)."""
    a_sel, a_pr = _phase_props(per, primary, props, DIFFERENCE[0])
    b_sel, b_pr = _phase_props(per, primary, props, DIFFERENCE[1])
    rows = []
    for key, effect in PHASE_EFFECTS.items():
        a, ap = _finite(a_sel[effect], a_pr)
        b, bp = _finite(b_sel[effect], b_pr)
        row = {"effect": key, "ebb_sea_states": int(a.size), "flood_sea_states": int(b.size)}
        if a.size < 2 or b.size < 2:
            rows.append(row)
            continue
        va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
        ca, cb = _common_mean(ap, effect), _common_mean(bp, effect)
        common = sum((ca[k] - cb[k]) ** 2 for k in COMMON_INPUTS)
        diff = float(a.mean() - b.mean())
        sampled = va + vb
        df = sampled**2 / (va**2 / (a.size - 1) + vb**2 / (b.size - 1)) if sampled else np.inf
        for tag, var in (("_sampling", sampled), ("", sampled + common)):
            df_t = df * (var / sampled) ** 2 if sampled else np.inf
            se = np.sqrt(var)
            half = float(stats.t.ppf(1 - alpha / 2, df_t)) * se
            row.update({f"difference{tag}": diff, f"difference{tag}_lo": diff - half,
                        f"difference{tag}_hi": diff + half, f"df{tag}": float(df_t),
                        f"p_value{tag}": float(2 * stats.t.sf(abs(diff) / se, df_t))
                        if se > 0 else np.nan})
        rows.append(row)
    return pd.DataFrame(rows)


def budget(per: pd.DataFrame, primary: str, props: dict[int, Propagated]) -> pd.DataFrame:
    """The share of each input, and of the variation between sea states, in the variance of
    each phase mean (one row per phase and effect; ``share_*`` sum to 1)."""
    rows = []
    for phase in ("ebb", "flood", "slack", "unknown"):
        sel, pr = _phase_props(per, primary, props, phase)
        if len(sel) < 2:
            continue
        for key, effect in PHASE_EFFECTS.items():
            v, p = _finite(sel[effect], pr)
            if v.size < 2:
                continue
            n = v.size
            parts = {}
            for k in INPUTS:
                if k in COMMON_INPUTS:
                    parts[k] = float(np.mean([x.signed(effect, k) for x in p])) ** 2
                else:
                    parts[k] = float(sum(x.variance(effect, k) for x in p)) / n**2
            indep = sum(parts[k] for k in INPUTS if k not in COMMON_INPUTS)
            parts["sea_states"] = max(float(v.var(ddof=1)) / n - indep, 0.0)
            total = sum(parts.values())
            row = {"phase": phase, "effect": key, "sea_states": n,
                   "input_std_mean": float(np.mean([np.sqrt(x.variance(effect)) for x in p])),
                   "interval_half_width": Z95 * np.sqrt(total)}
            row.update({f"share_{k}": (x / total if total > 0 else np.nan)
                        for k, x in parts.items()})
            rows.append(row)
    return pd.DataFrame(rows)
