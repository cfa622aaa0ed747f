"""Measured columns of a campaign: the statistics of elevation records beside the predictions.

When a campaign lists elevation records (``[elevation] files = [...]``), each
record is read with :func:`estuarywaves.io.read_elevation` before any long
computation (:func:`read_records`), and after the tables are built
(:func:`add_measured_columns`):

* every sea state gets the block of record aligned with its spectrum time:
  ``[t, t + block)`` for ``align = "start"`` (the default, as
  :func:`estuarywaves.campaign.validation.validate_record`), ``[t − block/2,
  t + block/2)`` for ``"centre"``, ``[t − block, t)`` for ``"end"``; ``block``
  defaults to the median interval of the spectra (30 min for a single
  spectrum).  Where several records cover the block, the one with the most good
  samples in it is used.  The block's statistics are those of
  :func:`estuarywaves.records.block_statistics.block_statistics` on its samples: ``Hs =
  4σ``, skewness and kurtosis with their standard errors for correlated
  samples, the zero up-crossing crests and ``P(crest > 1.25 Hs)`` with its
  Wilson interval, and the QC counts of the block's samples.  A block with no
  record, or whose good samples (in runs of at least a minute) are fewer than
  :data:`MIN_GOOD_FRACTION` of the block, gets NaN statistics and the reason in
  ``measured_reason``; its sea state keeps its rows.
* the per-phase risk table gets, over the sea states of the phase that have a
  measured block (the rows of the ``primary`` continuation): their number, the
  mean measured Hs, the mean measured skewness and kurtosis with 95%
  t-intervals over sea states, the narrow-band skewness predicted for the same
  sea states (with and without shear), the mean difference measured −
  predicted with its t-interval, and the pooled measured ``P(crest > 1.25 Hs)``
  with its Wilson interval (the intervals of
  :mod:`estuarywaves.campaign.summary`).

  Beside them, the skewness that the block's sensor records
  (``predicted_skewness_sensor``, and ``_no_shear`` for the shear-free
  prediction; :mod:`estuarywaves.campaign.sensor_predictions`), and the mean
  difference measured − predicted for the sensor, with its t-interval.

The other predictions of the campaign are for a fixed sensor (the Eulerian
elevation); a surface-following or filtered buoy records a different
second-order quantity.  The sensor of each block is in ``measured_sensor`` and
a note says so.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike

from estuarywaves.campaign.config import CampaignConfig, ConfigError
from estuarywaves.campaign.intervals import mean_ci, pooled_rogue
from estuarywaves.records.block_statistics import block_statistics
from estuarywaves.records.qc import QC_REASONS
from estuarywaves.seas.record_statistics import ROGUE_THRESHOLD

if TYPE_CHECKING:
    from estuarywaves.campaign.inputs import SeaStateInput

__all__ = ["MIN_GOOD_FRACTION", "ElevationRecords", "read_records",
           "block_interval", "block_sensor", "sea_state_columns", "phase_columns",
           "add_measured_columns",
           "risk_table_columns", "SEA_STATE_COLUMNS", "PHASE_COLUMNS"]

#: Smallest fraction of a block's samples that must be good for its statistics.
MIN_GOOD_FRACTION = 0.5

#: Columns added to ``per_sea_state`` (in this order, after the existing ones).
SEA_STATE_COLUMNS = (
    "measured_file", "measured_sensor", "measured_block_start", "measured_samples",
    "measured_good_samples", *(f"measured_qc_{r}" for r in QC_REASONS), "measured_hs_m",
    "measured_skewness", "measured_skewness_se", "measured_kurtosis", "measured_kurtosis_se",
    "measured_crests", "measured_rogue_count", "measured_rogue", "measured_rogue_lo",
    "measured_rogue_hi", "measured_largest_crest_over_hs", "measured_reason",
    "predicted_skewness_sensor", "predicted_skewness_sensor_no_shear", "sensor_prediction_note",
)
#: Columns added to ``per_phase``.
PHASE_COLUMNS = (
    "measured_sea_states", "measured_hs_mean_m", "measured_skewness", "measured_skewness_lo",
    "measured_skewness_hi", "measured_kurtosis", "measured_kurtosis_lo", "measured_kurtosis_hi",
    "predicted_skewness_nb", "predicted_skewness_nb_no_shear",
    "measured_minus_predicted_skewness", "measured_minus_predicted_skewness_lo",
    "measured_minus_predicted_skewness_hi", "predicted_skewness_sensor",
    "predicted_skewness_sensor_no_shear", "measured_minus_predicted_skewness_sensor",
    "measured_minus_predicted_skewness_sensor_lo", "measured_minus_predicted_skewness_sensor_hi",
    "measured_rogue", "measured_rogue_lo", "measured_rogue_hi", "measured_rogue_count",
    "measured_crests",
)


@dataclass
class ElevationRecords:
    """The campaign's elevation records and how they are cut into blocks."""

    records: list[xr.Dataset]
    files: tuple[Path, ...]
    block: pd.Timedelta
    align: str

    def window(self, time: np.datetime64) -> tuple[np.datetime64, np.datetime64]:
        """``[start, stop)`` of the block of a sea state at spectrum time ``time``."""
        t = pd.Timestamp(time).to_datetime64().astype("datetime64[ns]")
        width = self.block.to_timedelta64().astype("timedelta64[ns]")
        start = {"start": t, "centre": t - width // 2, "end": t - width}[self.align]
        return start, start + width


def block_interval(spectra_times: ArrayLike, configured: pd.Timedelta | None = None
                   ) -> pd.Timedelta:
    """The block length: ``configured``, else the median spectra interval, else 30 min."""
    if configured is not None:
        return pd.Timedelta(configured)
    t = np.unique(np.asarray(spectra_times).astype("datetime64[ns]"))
    if t.size < 2:
        return pd.Timedelta("30min")
    return pd.Timedelta(np.median(np.diff(t)).astype("timedelta64[ns]"))


def read_records(cfg: CampaignConfig, spectra_times: ArrayLike | None = None
                 ) -> ElevationRecords | None:
    """Read every ``[elevation]`` record (``None`` when the campaign lists none).

    Raises
    ------
    ConfigError
        A record whose clock zone is neither in the file nor configured.
    ReadError
        A record the readers reject (names the file).
    """
    if not cfg.elevation_files:
        return None
    from estuarywaves.io.elevation_records import read_elevation

    where = f"{cfg.source}: " if cfg.source else ""
    records = []
    for path in cfg.elevation_files:
        ds = read_elevation(path, units=cfg.elevation_units, start=cfg.elevation_start,
                            timezone=cfg.elevation_timezone, sensor_kind=cfg.elevation_sensor)
        if ds.attrs.get("time_zone") != "UTC":
            raise ConfigError(
                f"{where}[elevation] timezone: the clock of {path} is not stated in the file "
                f"({ds.attrs.get('time_note', 'zone unknown')}); set [elevation] timezone "
                "(and start, for times in seconds)"
            )
        records.append(ds)
    return ElevationRecords(records, tuple(cfg.elevation_files),
                            block_interval([] if spectra_times is None else spectra_times,
                                           cfg.elevation_block), cfg.elevation_align)


def _empty_row(start, reason: str) -> dict:
    row: dict = {c: np.nan for c in SEA_STATE_COLUMNS}
    row.update({"measured_file": "", "measured_sensor": "", "measured_block_start": start,
                "measured_reason": reason})
    return row


def _best_record(records: ElevationRecords, time):
    """``(n_good, path, record, i0, i1)`` of the record with the most good samples in the
    block of ``time`` (None: no record covers it)."""
    a, b = records.window(time)
    best = None
    for path, ds in zip(records.files, records.records, strict=True):
        t = ds["time"].values
        i0, i1 = int(np.searchsorted(t, a)), int(np.searchsorted(t, b))
        if i1 <= i0:
            continue
        n_good = int(np.count_nonzero(ds["good"].values[i0:i1]))
        if best is None or n_good > best[0]:
            best = (n_good, path, ds, i0, i1)
    return best


def block_sensor(records: ElevationRecords, time: np.datetime64) -> str | None:
    """The ``sensor_kind`` of the record that measures the block of a sea state at ``time``
    (None: no record has :data:`MIN_GOOD_FRACTION` of the block's samples good)."""
    best = _best_record(records, time)
    if best is None:
        return None
    n_good, _, ds, _, _ = best
    expected = records.block.total_seconds() * float(ds.attrs["sample_rate_hz"])
    return str(ds.attrs["sensor_kind"]) if n_good >= MIN_GOOD_FRACTION * expected else None


def _block(records: ElevationRecords, time) -> dict:
    a, b = records.window(time)
    best = _best_record(records, time)
    if best is None:
        return _empty_row(pd.Timestamp(a), f"no elevation record covers the block "
                          f"{pd.Timestamp(a)} - {pd.Timestamp(b)}")
    _, path, ds, i0, i1 = best
    fs = float(ds.attrs["sample_rate_hz"])
    t = ds["time"].values[i0:i1]
    stats = block_statistics(ds["eta"].values[i0:i1], ds["good"].values[i0:i1], fs, time=t,
                             start=a)
    flags = ds["qc_flag"].values[i0:i1]
    expected = int(round(records.block.total_seconds() * fs))
    row = _empty_row(pd.Timestamp(a), "")
    row.update({"measured_file": Path(path).name, "measured_sensor": ds.attrs["sensor_kind"],
                "measured_samples": int(i1 - i0), "measured_good_samples": int(stats.n_good)})
    for name, (bit, _) in QC_REASONS.items():
        row[f"measured_qc_{name}"] = int(np.count_nonzero(flags & bit))
    if not np.isfinite(stats.hs) or stats.n_good < MIN_GOOD_FRACTION * expected:
        outside = expected - (i1 - i0)
        qc = ", ".join(f"{row[f'measured_qc_{r}']} {r}" for r in QC_REASONS
                       if row[f"measured_qc_{r}"])
        detail = "; ".join(x for x in (qc and f"QC: {qc}",
                                       outside > 0 and f"{outside} outside the record") if x)
        row["measured_reason"] = (
            f"only {stats.n_good} of {expected} samples of the block {pd.Timestamp(a)} - "
            f"{pd.Timestamp(b)} good in runs of at least a minute (< {MIN_GOOD_FRACTION:.0%})"
            + (f"; {detail}" if detail else ""))
        return row
    exc = stats.exceedance([ROGUE_THRESHOLD]).iloc[0]
    row.update({
        "measured_hs_m": stats.hs, "measured_skewness": stats.skewness,
        "measured_skewness_se": stats.skewness_se, "measured_kurtosis": stats.kurtosis,
        "measured_kurtosis_se": stats.kurtosis_se, "measured_crests": int(stats.n_crests),
        "measured_rogue_count": int(exc["n_exceed"]), "measured_rogue": float(exc["p"]),
        "measured_rogue_lo": float(exc["p_lo"]), "measured_rogue_hi": float(exc["p_hi"]),
        "measured_largest_crest_over_hs": stats.largest_crest_over_hs,
    })
    return row


def sea_state_columns(records: ElevationRecords, states: Sequence[SeaStateInput],
                      sensed: dict | None = None
                      ) -> pd.DataFrame:
    """One row of :data:`SEA_STATE_COLUMNS` per sea state, indexed by the sea state's index.

    ``sensed``: the predictions for the block's sensor
    (:func:`estuarywaves.campaign.pipeline.predict_for_sensors`), by index.
    """
    rows = {s.index: _block(records, s.time) for s in states}
    for index, entry in (sensed or {}).items():
        if index in rows and np.isfinite(rows[index]["measured_hs_m"]):
            rows[index]["predicted_skewness_sensor"] = entry.get("primary", np.nan)
            rows[index]["predicted_skewness_sensor_no_shear"] = entry.get("no_shear", np.nan)
            rows[index]["sensor_prediction_note"] = "; ".join(entry["notes"])
    for row in rows.values():
        if not isinstance(row["sensor_prediction_note"], str):
            row["sensor_prediction_note"] = ""
    out = pd.DataFrame.from_dict(rows, orient="index", columns=list(SEA_STATE_COLUMNS))
    out["measured_block_start"] = pd.to_datetime(out["measured_block_start"])
    return out


def _no_round_off(lo: float) -> float:
    """A Wilson lower bound of 0 crests is 0 (statsmodels returns about 1e-18)."""
    return 0.0 if abs(lo) < 1e-12 else float(lo)


def phase_columns(per: pd.DataFrame, primary: str) -> pd.DataFrame:
    """:data:`PHASE_COLUMNS` per tidal phase (index ``phase``) from ``per_sea_state`` rows
    that carry the measured columns."""
    rows = {}
    for phase in ("ebb", "flood", "slack", "unknown"):
        sel = per[(per["phase"] == phase) & (per["profile"] == primary)]
        if sel.empty:
            continue
        free = per[(per["phase"] == phase) & (per["profile"] == "no_shear")]
        ok = sel[np.isfinite(sel["measured_hs_m"].to_numpy(dtype=float))]
        pred = ok["nb_skewness"].to_numpy(dtype=float)
        meas = ok["measured_skewness"].to_numpy(dtype=float)
        free_ok = free[free["index"].isin(ok["index"])]
        sk, ku, diff = (mean_ci(meas), mean_ci(ok["measured_kurtosis"].to_numpy(dtype=float)),
                        mean_ci(meas - pred))
        nan = pd.Series(np.nan, index=ok.index)
        sensed = ok.get("predicted_skewness_sensor", nan).to_numpy(dtype=float)
        sensed_free = ok.get("predicted_skewness_sensor_no_shear", nan).to_numpy(dtype=float)
        has = np.isfinite(sensed)
        sensor = (float(np.mean(sensed[has])) if has.any() else np.nan,
                  float(np.nanmean(sensed_free)) if np.isfinite(sensed_free).any() else np.nan,
                  *mean_ci(meas[has] - sensed[has]))
        rogue = pooled_rogue([(int(k), int(n)) for k, n in
                               zip(ok["measured_rogue_count"], ok["measured_crests"],
                                   strict=True)])
        rows[phase] = dict(zip(PHASE_COLUMNS, (
            int(len(ok)), float(ok["measured_hs_m"].mean()) if len(ok) else np.nan,
            *sk, *ku, float(np.mean(pred)) if len(ok) else np.nan,
            float(free_ok["nb_skewness"].mean()) if len(free_ok) else np.nan,
            *diff, *sensor, rogue[0], _no_round_off(rogue[1]), rogue[2], int(rogue[3]),
            int(rogue[4]),
        ), strict=True))
    return pd.DataFrame.from_dict(rows, orient="index", columns=list(PHASE_COLUMNS))


def add_measured_columns(cfg: CampaignConfig, records: ElevationRecords | None,
                         states: Sequence[SeaStateInput],
                         per: pd.DataFrame, per_phase: pd.DataFrame,
                         notes: list[str] | None = None, sensed: dict | None = None
                         ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``per_sea_state`` and ``per_phase`` with the measured columns after their own.

    Without records, the tables are returned as they are.  ``notes`` (the
    campaign's notes) gains a line on the blocks and their sensors.  ``sensed``:
    the predictions for each block's sensor (:func:`sea_state_columns`).
    """
    if records is None or per.empty:
        return per, per_phase
    cols = sea_state_columns(records, states, sensed)
    per = per.join(cols, on="index")
    if not per_phase.empty:
        per_phase = per_phase.join(phase_columns(per, cfg.primary), on="phase")
        for c in ("measured_sea_states", "measured_rogue_count", "measured_crests"):
            per_phase[c] = per_phase[c].fillna(0).astype(int)
    if notes is not None:
        n_ok = int(np.isfinite(cols["measured_hs_m"].to_numpy(dtype=float)).sum())
        sensors = sorted({str(r.attrs["sensor_kind"]) for r in records.records})
        notes.append(
            f"elevation records: {len(records.records)} file(s), sensor {', '.join(sensors)}; "
            f"blocks of {_duration(records.block)} ({records.align} at the spectrum time); "
            f"{n_ok} of "
            f"{len(cols)} sea states have a measured block (measured_reason in per_sea_state "
            "says why the others have none); predicted_skewness_sensor is the skewness that "
            "sensor records (the leading order 3E[z1^2 z2]/sigma^3 of the kernels of its record, "
            "the continuum integral), the other predictions are "
            "for a fixed sensor (Eulerian elevation)"
        )
    return per, per_phase


def _duration(d: pd.Timedelta) -> str:
    minutes = d.total_seconds() / 60.0
    return f"{minutes:g} min" if minutes < 120 else f"{minutes / 60:g} h"


def risk_table_columns(lines: list[str], per_phase: pd.DataFrame) -> list[str]:
    """The risk table's Markdown ``lines`` with the measured columns appended (unchanged when
    ``per_phase`` has none)."""
    if "measured_skewness" not in per_phase or len(lines) != len(per_phase) + 2:
        return lines

    def num(v, fmt, lo=np.nan, hi=np.nan):
        if not np.isfinite(v):
            return "n/a"
        s = format(v, fmt)
        if np.isfinite(lo) and np.isfinite(hi):
            s += f" [{format(lo, fmt)}, {format(hi, fmt)}]"
        return s

    out = [lines[0] + " measured sea states | skewness measured | skewness predicted "
           "(narrow band) | skewness predicted for the sensor | P(crest > 1.25 Hs), measured |",
           lines[1] + "---|---|---|---|---|"]
    for line, (_, r) in zip(lines[2:], per_phase.iterrows(), strict=True):
        out.append(
            line + f" {int(r['measured_sea_states'])} | "
            f"{num(r['measured_skewness'], '.3f', r['measured_skewness_lo'], r['measured_skewness_hi'])} | "  # noqa: E501
            f"{num(r['predicted_skewness_nb'], '.3f')} | "
            f"{num(r['predicted_skewness_sensor'], '.3f')} | "
            f"{num(r['measured_rogue'], '.2e', r['measured_rogue_lo'], r['measured_rogue_hi'])}"
            + (f" ({int(r['measured_rogue_count'])} of {int(r['measured_crests'])} crests)"
               if int(r["measured_crests"]) else "") + " |"
        )
    return out
