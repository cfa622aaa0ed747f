r"""Statistics of measured elevation records, per block, with standard errors.

A block (30 min by default) is cut into its *good runs*: maximal runs of
samples that passed QC and follow each other at one sample interval.  Runs
shorter than ``min_run`` seconds are dropped (counted).  Nothing is
interpolated; each run has the block's mean removed (the mean over all good
samples of the block).

* ``Hs = 4σ``, ``σ² = ⟨η²⟩`` over the good samples.
* Skewness ``λ₃ = ⟨η³⟩/σ³`` and kurtosis ``λ₄ = ⟨η⁴⟩/σ⁴`` (non-excess).
  Their standard errors account for the correlation of the samples: for a
  Gaussian process with autocorrelation ``ρ_k`` (lag ``k`` samples),

  .. math:: \mathrm{var}\,λ₃ ≈ \frac{6}{N} \sum_{k} ρ_k^3, \qquad
            \mathrm{var}\,λ₄ ≈ \frac{24}{N} \sum_{k} ρ_k^4,

  sums over ``|k| < K`` (both signs, ``ρ₀ = 1``), ``N`` the number of good
  samples; ``ρ_k`` is estimated from the runs (pairs inside runs only) and the
  sums are cut at ``K`` = ``max_lag`` seconds (default 300 s, many wave
  periods; ``ρ³`` decays fast).  For independent samples this is the
  textbook ``6/N`` and ``24/N``.  Checked against a moving-block bootstrap
  in the tests.
* Crests and troughs by zero up-crossing within each run
  (:func:`estuarywaves.seas.record_statistics.crests`, parabola-refined;
  troughs are the crests of ``−η``); exceedance ``P(ζ_c > x Hs)`` with
  Wilson binomial intervals
  (:func:`estuarywaves.seas.record_statistics.rogue_probability`, which
  treats crests as independent); the largest crest.
* The block's spectrum by Welch's method (Hann window, 50 % overlap,
  segments of ``segment`` seconds, one-sided, m²/Hz) over the runs; its
  equivalent degrees of freedom ``ν = 2K / (1 + 2 c²)`` for ``K`` segments with
  ``c = 0.167``, the correlation of 50 %-overlapped Hann segments
  (Welch 1967; Percival & Walden 1993 §6.17 give ``ν ≈ 36K/19`` for large K).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray
from scipy.signal import welch

from estuarywaves.records.qc import runs_of
from estuarywaves.seas.record_statistics import crests, rogue_probability

__all__ = ["BlockStatistics", "block_statistics", "block_segments", "good_runs",
           "lagged_products",
           "moment_standard_errors",
           "welch_spectrum", "block_edges", "EXCEEDANCE_LEVELS"]

#: Crest heights (in units of Hs) at which the exceedance is tabulated.
EXCEEDANCE_LEVELS = (0.2, 0.4, 0.6, 0.8, 1.0, 1.25)
_HANN_OVERLAP_CORRELATION = 0.167


def good_runs(eta: ArrayLike, good: ArrayLike, time: ArrayLike | None = None,
              fs: float | None = None) -> list[tuple[int, int]]:
    """``(start, stop)`` of the runs of good, finite samples that are one interval apart."""
    z = np.asarray(eta, dtype=float)
    ok = np.asarray(good, dtype=bool) & np.isfinite(z)
    runs = [tuple(r) for r in runs_of(ok)]
    if time is None or fs is None:
        return runs  # type: ignore[return-value]
    t = np.asarray(time).astype("datetime64[ns]").astype("int64")
    step = np.diff(t) / (1e9 / fs)
    breaks = np.flatnonzero(np.abs(step - 1.0) > 0.25) + 1
    out = []
    for a, b in runs:
        cuts = breaks[(breaks > a) & (breaks < b)]
        edges = [a, *cuts.tolist(), b]
        out.extend(zip(edges[:-1], edges[1:], strict=True))
    return out


def lagged_products(segments: list[NDArray], max_lag: int
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(Σ x_t x_{t+k}, number of pairs)`` for k = 0 … max_lag, pairs within segments."""
    num = np.zeros(max_lag + 1)
    cnt = np.zeros(max_lag + 1)
    for s in segments:
        m = s.size
        L = min(max_lag, m - 1)
        nfft = 1 << int(np.ceil(np.log2(2 * m)))
        f = np.fft.rfft(s, nfft)
        ac = np.fft.irfft(f * np.conj(f), nfft)[: L + 1]
        num[: L + 1] += ac
        cnt[: L + 1] += m - np.arange(L + 1)
    return num, cnt


def _autocorrelation(segments: list[NDArray], max_lag: int) -> NDArray[np.float64]:
    """``ρ_k``, k = 0 … max_lag, from zero-mean segments (pairs within segments)."""
    num, cnt = lagged_products(segments, max_lag)
    var_sum = sum(float(np.dot(s, s)) for s in segments)
    n = sum(s.size for s in segments)
    with np.errstate(invalid="ignore", divide="ignore"):
        rho = (num / np.maximum(cnt, 1)) / (var_sum / max(n, 1))
    rho[cnt == 0] = 0.0
    return rho


def moment_standard_errors(segments: list[NDArray], fs: float, max_lag_s: float = 300.0
                           ) -> tuple[float, float, float]:
    """Standard errors of ``λ₃`` and ``λ₄`` for correlated samples (module docstring).

    Returns
    -------
    se_skewness, se_kurtosis, n_effective : float
        ``n_effective = N / Σ ρ_k³`` is the number of independent samples with
        the same skewness variance.
    """
    n = sum(s.size for s in segments)
    if n < 10:
        return float("nan"), float("nan"), float("nan")
    lag = max(1, int(round(max_lag_s * fs)))
    rho = _autocorrelation(segments, lag)
    s3 = 1.0 + 2.0 * float(np.sum(rho[1:] ** 3))
    s4 = 1.0 + 2.0 * float(np.sum(rho[1:] ** 4))
    return float(np.sqrt(6.0 * max(s3, 0.0) / n)), float(np.sqrt(24.0 * max(s4, 0.0) / n)), \
        float(n / s3) if s3 > 0 else float("nan")


def welch_spectrum(segments: list[NDArray], fs: float, segment_s: float = 200.0
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """Welch spectrum over the runs (module docstring).

    Returns
    -------
    freq : ndarray, Hz
    density : ndarray, m²/Hz (average over all segments of all runs, weighted by count)
    dof : float
        Equivalent degrees of freedom.
    """
    nper = max(16, int(round(segment_s * fs)))
    nper = 1 << int(np.round(np.log2(nper)))
    total = None
    k_total = 0
    for s in segments:
        if s.size < nper:
            continue
        k = 1 + (s.size - nper) // (nper // 2)
        f, p = welch(s, fs=fs, window="hann", nperseg=nper, noverlap=nper // 2, detrend=False)
        total = p * k if total is None else total + p * k
        k_total += k
    if total is None:
        return np.empty(0), np.empty(0), 0.0
    c = _HANN_OVERLAP_CORRELATION
    return f, total / k_total, 2.0 * k_total / (1.0 + 2.0 * c**2)


@dataclass
class BlockStatistics:
    """Measured statistics of one block (module docstring); lengths in m."""

    start: np.datetime64
    n_good: int
    n_runs: int
    n_short_dropped: int
    hs: float
    skewness: float
    skewness_se: float
    kurtosis: float
    kurtosis_se: float
    n_effective: float
    n_crests: int
    largest_crest: float
    largest_crest_over_hs: float
    crests: NDArray[np.float64] = field(repr=False)
    troughs: NDArray[np.float64] = field(repr=False)
    freq: NDArray[np.float64] = field(repr=False)
    density: NDArray[np.float64] = field(repr=False)
    dof: float = 0.0
    segments: list = field(default_factory=list, repr=False)

    def exceedance(self, levels: ArrayLike = EXCEEDANCE_LEVELS, alpha: float = 0.05
                   ) -> pd.DataFrame:
        """``P(ζ_c > x Hs)`` with Wilson intervals, one row per level ``x``."""
        rows = []
        for x in np.atleast_1d(np.asarray(levels, dtype=float)):
            n_exc = int(np.sum(self.crests > x * self.hs))
            p, lo, hi = rogue_probability(n_exc, self.n_crests, alpha=alpha)
            rows.append({"level": x, "n_exceed": n_exc, "p": p, "p_lo": lo, "p_hi": hi})
        return pd.DataFrame(rows)


def block_statistics(
    eta: ArrayLike, good: ArrayLike, fs: float, *, time: ArrayLike | None = None,
    start: np.datetime64 | None = None, min_run_s: float = 60.0, max_lag_s: float = 300.0,
    segment_s: float = 200.0,
) -> BlockStatistics:
    """Statistics of one block of a record (module docstring).

    Parameters
    ----------
    eta : array_like, shape (n,)
        Elevation, m (NaN where missing).
    good : array_like of bool, shape (n,)
        QC result (``good`` of :func:`estuarywaves.io.read_elevation`).
    fs : float
        Sample rate, Hz.
    time : array_like of datetime64, optional
        Sample times: runs are also cut where the step is not one interval.
    start : datetime64, optional
        Block start (reported).
    min_run_s, max_lag_s, segment_s : float
        Shortest run kept; lag cut of the SE sums; Welch segment, s.
    """
    segs, n_runs, dropped = block_segments(eta, good, fs, time=time, min_run_s=min_run_s)
    n = sum(s.size for s in segs)
    n_min = int(np.ceil(min_run_s * fs))
    nan = float("nan")
    if n < max(10, n_min):
        return BlockStatistics(start, n, n_runs, dropped, nan, nan, nan, nan, nan, nan, 0,
                               nan, nan, np.empty(0), np.empty(0), np.empty(0), np.empty(0), 0.0)
    allz = np.concatenate(segs)
    m2 = float(np.mean(allz**2))
    sk = float(np.mean(allz**3) / m2**1.5)
    ku = float(np.mean(allz**4) / m2**2)
    se3, se4, neff = moment_standard_errors(segs, fs, max_lag_s)
    cr = np.concatenate([crests(s) for s in segs]) if segs else np.empty(0)
    tr = np.concatenate([crests(-s) for s in segs]) if segs else np.empty(0)
    f, p, dof = welch_spectrum(segs, fs, segment_s)
    hs = 4.0 * np.sqrt(m2)
    big = float(cr.max()) if cr.size else nan
    return BlockStatistics(start, n, n_runs, dropped, hs, sk, se3, ku, se4, neff, int(cr.size),
                           big, big / hs, cr, tr, f, p, dof, segs)


def block_segments(eta: ArrayLike, good: ArrayLike, fs: float, *, time: ArrayLike | None = None,
                   min_run_s: float = 60.0) -> tuple[list[NDArray[np.float64]], int, int]:
    """The block's good runs of at least ``min_run_s`` with the block's mean removed.

    Returns
    -------
    segments : list of ndarray
        m.
    n_runs, n_short_dropped : int
        Runs kept and runs dropped as too short.
    """
    z = np.asarray(eta, dtype=float)
    runs = good_runs(z, good, time, fs)
    n_min = int(np.ceil(min_run_s * fs))
    kept = [(a, b) for a, b in runs if b - a >= n_min]
    segs = [z[a:b] for a, b in kept]
    if segs:
        mean = float(np.concatenate(segs).mean())
        segs = [s - mean for s in segs]
    return segs, len(kept), len(runs) - len(kept)


def block_edges(time: ArrayLike, block_s: float = 1800.0,
                starts: ArrayLike | None = None) -> list[tuple[np.datetime64, np.datetime64]]:
    """Block ``[start, stop)`` intervals: at ``starts`` (e.g. the spectra times) or on a grid.

    Without ``starts``, blocks start at multiples of ``block_s`` from midnight
    UTC of the first sample (so that 30-min blocks start at :00 and :30, like
    buoy spectra).
    """
    t = np.asarray(time).astype("datetime64[ns]")
    width = np.timedelta64(int(round(block_s * 1e9)), "ns")
    if starts is not None:
        s = np.asarray(starts).astype("datetime64[ns]")
    else:
        day = t[0].astype("datetime64[D]").astype("datetime64[ns]")
        first = day + ((t[0] - day) // width) * width
        s = np.arange(first, t[-1], width)
    return [(a, a + width) for a in s]
