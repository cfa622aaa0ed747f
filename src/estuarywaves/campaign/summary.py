"""A campaign's tables: per sea state, per tidal phase, and the continuations compared.

:func:`summarise` is the last step of :func:`estuarywaves.campaign.pipeline.run_campaign`:
one row per sea state and profile (with the changes against the shear-free
reference on the same depth, the veering of the current and the notes on each
continuation), the per-phase risk table (means with t-intervals over sea
states, pooled rogue-wave probabilities with Wilson intervals, the deep-water
and short-crested counterparts) and the surface continuations side by side.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from estuarywaves.campaign import predictions, shear_effect, short_crested
from estuarywaves.campaign.inputs import G, SeaStateInput
from estuarywaves.campaign.intervals import mean_ci, pooled_rogue
from estuarywaves.fielddata import frames
from estuarywaves.physics import profiles, veering
from estuarywaves.seas import directions
from estuarywaves.theory.validity import validity_flags

if TYPE_CHECKING:
    from estuarywaves.campaign.config import CampaignConfig
    from estuarywaves.campaign.shear_effect import ProfileResult
    from estuarywaves.fielddata.extrapolation import Extrapolation

__all__ = ["summarise"]


def _phase_statistics(sel: pd.DataFrame, free: pd.DataFrame, prefix: str = "",
                      tag: str = "") -> dict:
    """Risk-table statistics of one phase: profile rows ``sel`` against shear-free ``free``.

    ``tag`` picks the change columns: ``""`` the shear effect
    (``nb_skewness_change``), ``"_current"`` the current effect
    (``nb_skewness_current_change``).

    Mean narrow-band and Monte Carlo skewness changes with t-intervals over sea
    states, pooled rogue probabilities with Wilson intervals, Forristall's
    shear-free reference; keys prefixed with ``prefix``.  The exact statistics
    of every sea state (``exact_*``): the mean leading-order skewness change,
    the mean rogue probabilities with and without shear and the mean of their
    per-sea-state ratio (``exact_rogue_ratio``: the shear effect on the rogue
    probability), the mean change of the largest crest among 1000 waves, each
    with its t-interval over sea states; and the pooled z-score of the Monte
    Carlo rogue counts against the exact probabilities of the ensembles' own
    components (``mc_rogue_z_*``, ``Σ(k − np)/sqrt(Σ np(1 − p))``).
    """
    ens = sel["ensemble"].to_numpy(dtype=bool)
    fens = free["ensemble"].to_numpy(dtype=bool)
    nb = mean_ci(sel[f"nb_skewness{tag}_change"].values)
    mc = mean_ci(sel.loc[ens, f"mc_skewness{tag}_change"].values)
    rs = pooled_rogue(list(zip(sel.loc[ens, "mc_rogue_count"], sel.loc[ens, "mc_crests"],
                                strict=True)))
    rf = pooled_rogue(list(zip(free.loc[fens, "mc_rogue_count"], free.loc[fens, "mc_crests"],
                                strict=True)))
    out = {
        "nb_skewness_change": nb[0], "nb_skewness_change_lo": nb[1],
        "nb_skewness_change_hi": nb[2],
        "nb_skewness_no_shear": float(free["nb_skewness"].mean()),
        "nb_rogue_no_shear": float(free["nb_rogue"].mean()),
        "nb_rogue_shear": float(sel["nb_rogue"].mean()),
        "mc_skewness_change": mc[0], "mc_skewness_change_lo": mc[1],
        "mc_skewness_change_hi": mc[2],
        "mc_skewness_no_shear": float(free.loc[fens, "mc_skewness"].mean()),
        "mc_rogue_no_shear": rf[0], "mc_rogue_no_shear_lo": rf[1], "mc_rogue_no_shear_hi": rf[2],
        "mc_rogue_shear": rs[0], "mc_rogue_shear_lo": rs[1], "mc_rogue_shear_hi": rs[2],
        "mc_rogue_ratio": rs[0] / rf[0] if rf[0] else np.nan,
        "mc_crests": int(rs[4]),
        "forristall_rogue_no_shear": float(free["forristall_rogue"].mean()),
    }
    for key, values in (("exact_skewness_change", sel[f"exact_skewness{tag}_change"]),
                        ("exact_rogue_shear", sel["exact_rogue"]),
                        ("exact_rogue_no_shear", free["exact_rogue"]),
                        ("exact_rogue_ratio", sel[f"exact_rogue{tag}_ratio"]),
                        ("exact_largest_crest_change",
                         sel[f"exact_largest_crest_1000{tag}_change"])):
        mean, lo, hi = mean_ci(values.to_numpy(dtype=float))
        out.update({key: mean, key + "_lo": lo, key + "_hi": hi})
    out["exact_skewness_no_shear"] = float(free["exact_skewness"].mean())
    out["exact_largest_crest_shear"] = float(sel["exact_largest_crest_1000"].mean())
    out["exact_largest_crest_no_shear"] = float(free["exact_largest_crest_1000"].mean())
    out["exact_components"] = int(sel["exact_components"].max()) if len(sel) else 0
    out["mc_rogue_z_shear"] = _pooled_z(sel.loc[ens])
    out["mc_rogue_z_no_shear"] = _pooled_z(free.loc[fens])
    return {prefix + k: v for k, v in out.items()}


#: The exact rogue probability's sensitivity columns (shear_effect.exact_sensitivity).
SENSITIVITY = ("cut3", "cut4", "double_n")


def _sensitivity(sel: pd.DataFrame, free: pd.DataFrame) -> dict[str, float]:
    """Mean relative change of the exact rogue probability, and of its shear ratio, when the
    spectrum is cut at 3 or 4 peak frequencies or doubled in components (the sea states
    that have them: ``sensitivity_<case>_rogue_change``, ``sensitivity_<case>_ratio_change``
    and ``sensitivity_<case>_sea_states``)."""
    base = free.set_index("index")
    out: dict[str, float] = {}
    for case in SENSITIVITY:
        col = f"exact_rogue_{case}"
        s = sel.set_index("index")
        idx = s.index[np.isfinite(s[col].to_numpy(dtype=float))]
        idx = [i for i in idx if i in base.index and np.isfinite(base.at[i, col])]
        if not idx:
            out.update({f"sensitivity_{case}_rogue_change": np.nan,
                        f"sensitivity_{case}_ratio_change": np.nan,
                        f"sensitivity_{case}_sea_states": 0})
            continue
        moved = s.loc[idx, col].to_numpy(float)
        full = s.loc[idx, "exact_rogue"].to_numpy(float)
        ratio = moved / base.loc[idx, col].to_numpy(float)
        full_ratio = full / base.loc[idx, "exact_rogue"].to_numpy(float)
        out[f"sensitivity_{case}_rogue_change"] = float(np.mean(moved / full - 1.0))
        out[f"sensitivity_{case}_ratio_change"] = float(np.mean(ratio / full_ratio - 1.0))
        out[f"sensitivity_{case}_sea_states"] = len(idx)
    return out


def _pooled_z(rows: pd.DataFrame) -> float:
    """``Σ(k − np)/sqrt(Σ np(1 − p))`` of the rows' Monte Carlo rogue counts ``k`` of ``n``
    crests against their exact probabilities ``p`` (NaN without any)."""
    p = rows["mc_rogue_exact"].to_numpy(dtype=float)
    k = rows["mc_rogue_count"].to_numpy(dtype=float)
    n = rows["mc_crests"].to_numpy(dtype=float)
    ok = np.isfinite(p) & (n > 0)
    var = float(np.sum(n[ok] * p[ok] * (1.0 - p[ok])))
    return float(np.sum(k[ok] - n[ok] * p[ok]) / np.sqrt(var)) if var > 0 else np.nan


def _veering_columns(state: SeaStateInput) -> dict[str, float]:
    """The veering report of the sea state's vector continuation (NaN without one).

    Angles in degrees, counter-clockwise from east: the direction of the peak
    wave's weighted mean shear against the mean wave direction (towards),
    and the turn of the current from the deepest to the shallowest bin.
    """
    keys = ("shear_wave_angle_deg", "veering_total_deg", "shear_along_1_s", "shear_cross_1_s",
            "z_effective_m")
    if state.vector is None:
        return {k: np.nan for k in keys}
    rep = veering.veering(state.vector.profile, 2 * np.pi / state.tp,
                          float(directions.nautical_from_to_engine(state.wave_dir_from)),
                          state.depth, G, surface_current=state.vector.surface_current)
    return dict(zip(keys, (float(np.rad2deg(rep.shear_wave_angle)),
                           float(np.rad2deg(rep.veering_total)), rep.shear_along,
                           rep.shear_cross, rep.z_effective), strict=True))


def _cross_current(state: SeaStateInput) -> float:
    """Surface current across the mean wave direction (m/s, positive to the left of travel).

    From the primary vector continuation where there is one, else the shallowest bin.
    """
    th = float(directions.nautical_from_to_engine(state.wave_dir_from))
    if state.vector is not None:
        ue, un = (float(x) for x in state.vector.surface_current)
    elif state.u_east.size:
        ue, un = float(state.u_east[-1]), float(state.u_north[-1])
    else:
        return np.nan
    return -np.sin(th) * ue + np.cos(th) * un


def references(per: pd.DataFrame, cfg: CampaignConfig) -> tuple[NDArray, NDArray]:
    """The reference prediction of every row: ``(shear, current)`` profile names.

    Shear effect: the uniform current with the row's ``U(0)`` (``no_shear`` for
    the primary continuation, ``no_shear/<method>`` for another one on an
    Earth-frame sea state; the deep-water and short-crested rows against their
    own ``no_shear``).  Current effect: ``no_current`` (Earth frame; surface
    frame: ``no_shear``, which coincides with it).
    """
    deep = shear_effect.DEEP_SUFFIX
    spread = short_crested.SPREAD_SUFFIX
    shear, current = [], []
    for name, frame in zip(per["profile"], per["frame"], strict=True):
        earth = frame == "earth"
        sfx = deep if name.endswith(deep) else spread if name.endswith(spread) else ""
        base = name[: len(name) - len(sfx)]
        if sfx == "" and earth and base in cfg.methods and base != cfg.primary:
            shear.append(predictions.UNIFORM_PREFIX + base)
        elif sfx == "" and base.startswith(predictions.UNIFORM_PREFIX):
            shear.append(name)
        else:
            shear.append("no_shear" + sfx)
        current.append((predictions.NO_CURRENT if earth else "no_shear") + sfx)
    return np.array(shear, dtype=object), np.array(current, dtype=object)


def summarise(
    cfg: CampaignConfig,
    states: Sequence[SeaStateInput],
    extraps: Mapping[int, Mapping[str, Extrapolation]],
    screened: Mapping[int, Sequence[ProfileResult]],
    simulated: Mapping[int, Sequence[ProfileResult]],
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """A campaign's three tables: per sea state, per tidal phase, and the continuations.

    Parameters
    ----------
    cfg : CampaignConfig
        The campaign: its continuations (``methods``) and the primary one.
    states : sequence of SeaStateInput
        The paired sea states.
    extraps : mapping
        Sea-state index → continuation name → its surface continuation.
    screened : mapping
        Sea-state index → the screened predictions (one per profile).
    simulated : mapping
        Sea-state index → the predictions with ensembles, for the sea states simulated;
        they replace the screened ones.

    Returns
    -------
    per_sea_state : pandas.DataFrame
        One row per sea state and profile, with the changes against the shear-free
        reference (``*_change = x / x_ref − 1``, ``*_ratio = x / x_ref``) and against
        no current (``*_current_change``, ``*_current_ratio``), and the references named
        (``shear_reference``, ``current_reference``).
    per_phase : pandas.DataFrame
        One row per tidal phase (ebb, flood, slack, unknown) with sea states of the
        primary continuation: means with t-intervals and pooled rogue-wave
        probabilities (:func:`_phase_row`).
    continuations : pandas.DataFrame
        The continuations side by side, with the change their ``U(0)`` alone makes
        (``*_u0_change``, 0 in the surface frame).

    All three are empty when there are no predictions.
    """
    per = pd.DataFrame(_sea_state_rows(states, extraps, screened, simulated))
    if per.empty:
        return per, pd.DataFrame(), pd.DataFrame()
    # changes relative to the shear-free reference on the same depth (deep rows: deep):
    # the shear effect (same U(0), uniform) and the current effect (no current)
    deep_row = per["profile"].str.endswith(shear_effect.DEEP_SUFFIX)
    spread_row = per["profile"].str.endswith(short_crested.SPREAD_SUFFIX)
    shear_ref, current_ref = references(per, cfg)
    free = per.set_index(["index", "profile"])
    _add_changes(per, free, shear_ref, current_ref)
    per["shear_reference"] = shear_ref
    per["current_reference"] = current_ref
    # per-phase risk table for the primary continuation
    phase_rows = []
    for phase in ("ebb", "flood", "slack", "unknown"):
        row = _phase_row(per, cfg, phase)
        if row is not None:
            phase_rows.append(row)
    per_phase = pd.DataFrame(phase_rows)
    comp = _continuations(per, cfg, free, deep_row, spread_row)
    return per, per_phase, comp


def _sea_state_rows(
    states: Sequence[SeaStateInput],
    extraps: Mapping[int, Mapping[str, Extrapolation]],
    screened: Mapping[int, Sequence[ProfileResult]],
    simulated: Mapping[int, Sequence[ProfileResult]],
) -> list[dict[str, object]]:
    """The rows of the per-sea-state table before the changes: one per sea state and profile.

    Each row has the sea state (time, phase, Hs in m, Tp in s, direction, depth in m,
    JONSWAP fit, spreading), the veering of its current, the prediction's columns
    (:meth:`ProfileResult.as_row`), the cross-wave surface current (m/s), the validity
    flags and, for a continued profile, its surface current (m/s) and notes.
    """
    rows = []
    for s in states:
        results = simulated.get(s.index, screened[s.index])
        ext = extraps[s.index]
        veer = _veering_columns(s)  # one per sea state, the same in each of its rows
        cross = _cross_current(s)
        for r in results:
            row = {
                "index": s.index,
                "time": pd.Timestamp(s.time),
                "phase": s.phase,
                "hs_m": s.hs,
                "tp_s": s.tp,
                "wave_dir_from_deg": s.wave_dir_from,
                "depth_m": np.nan if s.depth is None else s.depth,
                "depth_source": s.depth_source,
                "jonswap_gamma": s.fit["gamma"],
                "jonswap_r2": s.fit["r2"],
                "jonswap_ok": s.fit["ok"],
                "jonswap_flags": s.fit.get("flags", ""),
                "z_top_m": float(s.z[-1]),
                "ensemble": s.index in simulated,
                "spreading_source": "" if s.spreading is None else s.spreading.source,
                "spreading_note": s.spreading_note,
            }
            row.update(veer)
            row.update(r.as_row())
            row["frame"] = s.frame
            row["surface_current_along_m_s"] = row.pop("surface_current_along")
            row["surface_current_cross_m_s"] = cross
            row["tp_intrinsic_s"] = row.pop("tp_intrinsic")
            row["tp_absolute_s"] = row.pop("tp_absolute")
            row["validity"] = validity_flags(r)
            row["continuation_note"] = ""
            if r.profile in ext:
                e = ext[r.profile]
                row["surface_current_m_s"] = e.surface_current
                row["shear_fraction_above"] = float(e.shear_fraction_above[0])
                span = float(np.ptp(s.u))
                jump = abs(e.surface_current - float(s.u[-1]))
                notes = []
                if jump > max(span, 0.05):
                    notes.append(
                        f"continued surface current differs from the top bin by {jump:.2g} m/s, "
                        f"more than the measured range {span:.2g} m/s: unreliable"
                    )
                # departures of the fit from the bins (above the top bin only where the fit
                # itself is the continuation)
                notes += profiles.departures(e.profile, above=r.profile == "polynomial")
                row["continuation_note"] = "; ".join(notes)
            rows.append(row)
    return rows


def _add_changes(per: pd.DataFrame, free: pd.DataFrame, shear_ref: NDArray,
                 current_ref: NDArray) -> None:
    """Add to ``per`` the changes of each statistic against its two references, in place.

    ``free`` is ``per`` indexed by ``(index, profile)``; ``shear_ref`` and ``current_ref``
    name each row's reference (:func:`references`).  A change is ``x / x_ref − 1``, a
    ratio ``x / x_ref``; the current effect's columns carry ``_current``.
    """
    for reference, tag in ((shear_ref, ""), (current_ref, "_current")):
        keys = list(zip(per["index"], reference, strict=True))
        for col, ratio in (("nb_skewness", "nb_skewness_change"),
                           ("nb_rogue", "nb_rogue_ratio"),
                           ("mc_skewness", "mc_skewness_change"),
                           ("mc_rogue", "mc_rogue_ratio"),
                           ("exact_skewness", "exact_skewness_change"),
                           ("exact_rogue", "exact_rogue_ratio"),
                           ("exact_largest_crest_1000", "exact_largest_crest_1000_change")):
            ref = free[col].reindex(keys).to_numpy(dtype=float)
            with np.errstate(divide="ignore", invalid="ignore"):
                value = per[col].to_numpy(dtype=float) / ref
            name = ratio.replace("_change", tag + "_change").replace("_ratio", tag + "_ratio")
            per[name] = value - (1.0 if "change" in ratio else 0.0)


def _phase_row(per: pd.DataFrame, cfg: CampaignConfig, phase: str) -> dict[str, object] | None:
    """One row of the per-phase risk table, or ``None`` when the phase has no sea state.

    The primary continuation's sea states in ``phase``: counts, means of Hs (m), depth
    (m), ``k_p h``, surface shear (1/s) and ``k_p`` shift; the statistics against the
    shear-free sea on the measured depth and in deep water, against no current, and
    short-crested where there are spread sea states (:func:`_phase_statistics`); the
    sensitivity, omission, frame, Doppler and blocking columns.
    """
    deep = shear_effect.DEEP_SUFFIX
    sel = per[(per["phase"] == phase) & (per["profile"] == cfg.primary)]
    if sel.empty:
        return None
    in_phase = per[per["phase"] == phase]
    ens = sel["ensemble"].values
    row = {
        "phase": phase,
        "sea_states": int(len(sel)),
        "ensembles": int(ens.sum()),
        "hs_mean_m": float(sel["hs_m"].mean()),
        "depth_mean_m": float(sel["depth_m"].mean()),
        "kp_h_mean": float(sel["kp_h"].mean()),
        "invalid_sea_states": int((~sel["valid"].astype(bool)).sum()),
        "surface_shear_mean_1_s": float(sel["surface_shear"].mean()),
        "kp_shift_mean": float(sel["kp_shift"].mean()),
    }
    # the measured depth, and the deep-water assumption for the same sea states
    for prefix, suffix in (("", ""), ("deep_", deep)):
        row.update(_phase_statistics(
            in_phase[in_phase["profile"] == cfg.primary + suffix],
            in_phase[in_phase["profile"] == "no_shear" + suffix], prefix))
    # the current effect: against no current (surface frame: the same as no_shear)
    row.update(_phase_statistics(sel, reference_rows(in_phase, sel), "current_", "_current"))
    # short-crested: the measured spread on the vector current, against the
    # shear-free short-crested sea, on the sea states that have both
    spread = short_crested.SPREAD_SUFFIX
    sc_sel = in_phase[in_phase["profile"] == cfg.primary + spread]
    sc_free = in_phase[in_phase["profile"] == "no_shear" + spread]
    row["short_crested_sea_states"] = int(len(sc_sel))
    row["shear_wave_angle_mean_deg"] = float(sel["shear_wave_angle_deg"].mean())
    row["veering_total_mean_deg"] = float(sel["veering_total_deg"].mean())
    if len(sc_sel) and len(sc_free):
        row.update(_phase_statistics(sc_sel, sc_free, "sc_"))
        # the long-crested sea on the same sea states, like with like
        same = in_phase["index"].isin(sc_sel["index"])
        row.update(_phase_statistics(in_phase[same & (in_phase["profile"] == cfg.primary)],
                                     in_phase[same & (in_phase["profile"] == "no_shear")],
                                     "sc_lc_"))
        # the current effect: the Earth-frame ensembles share the no-current one's
        # components (short_crested.earth_frame_sea), so the difference is paired
        row.update(_phase_statistics(sc_sel, reference_rows(in_phase, sc_sel),
                                     "sc_current_", "_current"))
        # what spreading alone does to the shear-free skewness (same sea states)
        lc_free = in_phase[(in_phase["profile"] == "no_shear")
                           & in_phase["index"].isin(sc_free["index"])]
        row["sc_spreading_skewness_ratio"] = float(
            sc_free["mc_skewness"].mean() / lc_free["mc_skewness"].mean())
    row.update(_sensitivity(sel, in_phase[in_phase["profile"] == "no_shear"]))
    row["omission_flagged"] = int(sel.loc[ens, "omission_flag"].astype(bool).sum())
    row["omission_skewness_max"] = float(np.nanmax(np.abs(np.concatenate(
        [[0.0], sel.loc[ens, "omission_skewness_lo"].values,
         sel.loc[ens, "omission_skewness_hi"].values]))))
    row["frame"] = "/".join(sorted(set(sel["frame"])))
    row["surface_current_along_mean_m_s"] = float(sel["surface_current_along_m_s"].mean())
    row["doppler_peak_mean"] = float(sel["doppler_peak"].mean())
    row["blocked_share_max"] = float(sel["blocked_share"].max())
    row["blocked_flagged"] = int((sel["blocked_share"] > frames.BLOCKED_LIMIT).sum())
    return row


def _continuations(per: pd.DataFrame, cfg: CampaignConfig, free: pd.DataFrame,
                   deep_row: pd.Series, spread_row: pd.Series) -> pd.DataFrame:
    """The continuation comparison: the rows of each continuation, without the deep-water
    and short-crested ones, and the change its ``U(0)`` alone makes (``*_u0_change``,
    the uniform current of its ``U(0)`` against that of the primary, 0 in the surface frame).
    """
    comp_cols = ["index", "time", "phase", "profile", "kp_shift", "delta_max", "surface_shear",
                 "nb_skewness", "nb_skewness_change", "mc_skewness", "mc_skewness_se",
                 "critical_pairs", "omission_skewness", "omission_skewness_lo",
                 "omission_skewness_hi", "omission_flag",
                 "mc_skewness_change", "mc_rogue", "mc_rogue_ratio", "exact_skewness",
                 "exact_skewness_change", "exact_rogue", "exact_rogue_ratio"]
    comp = per[per["profile"].isin(cfg.methods) & ~deep_row & ~spread_row]
    comp = comp[comp_cols + ["frame", "surface_current_along_m_s", "doppler_peak",
                             "nb_skewness_current_change", "mc_skewness_current_change"]].copy()
    # how far the continuation's U(0), and with it the Doppler shift, moves the result:
    # the uniform current of its U(0) against that of the primary's (0 in the surface frame)
    keys = [(i, predictions.UNIFORM_PREFIX + m if m != cfg.primary else "no_shear")
            for i, m in zip(comp["index"], comp["profile"], strict=True)]
    base = [(i, "no_shear") for i in comp["index"]]
    for col in ("nb_skewness", "mc_skewness", "exact_skewness", "exact_rogue"):
        own = free[col].reindex(keys).to_numpy(dtype=float)
        ref = free[col].reindex(base).to_numpy(dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            change = own / ref - 1.0
        comp[f"{col}_u0_change"] = np.where(comp["frame"].to_numpy() == "earth", change, 0.0)
    comp = comp.reset_index(drop=True)
    return comp


def reference_rows(rows: pd.DataFrame, sel: pd.DataFrame,
                   column: str = "current_reference") -> pd.DataFrame:
    """The rows of ``rows`` that ``sel``'s rows name as their reference in ``column``."""
    wanted = set(zip(sel["index"], sel[column], strict=True))
    mask = [k in wanted for k in zip(rows["index"], rows["profile"], strict=True)]
    return rows[np.asarray(mask, dtype=bool)]
