r"""A measured record split into its low-frequency part and its wave band, and their moments.

Each good run of a block (:func:`estuarywaves.records.block_statistics.good_runs`, the
block's mean removed) is split by zero-phase band indicators in the Fourier
domain: ``η_L`` the part below ``lo_hz``, ``η_W`` the part in
``[lo_hz, hi_hz)``.  These are the filters the predictions apply to the model's
record (:mod:`estuarywaves.theory.band_skewness`), so both sides see the same
band.  From them:

* ``E[η_W³]/σ_W³``, the wave band's own skewness, and ``E[η_W³]/σ³``;
* ``3 E[η_W² η_L]/σ³``, the low-frequency contribution to the skewness of the
  whole record (``σ²`` the record's variance);
* ``corr(η_L, |η_W + i H η_W|²)``, the correlation of the low-frequency part
  with the squared envelope of the wave band (``H`` the Hilbert transform):
  negative under a set-down, positive under a set-up.

Standard errors treat each product series ``p_t`` (e.g. ``η_W² η_L``) as a
correlated stationary series: ``var p̄ = (1/N) Σ_{|k|<K} γ_p(k)``, ``γ_p`` its
autocovariance within runs, cut at ``max_lag_s``.  A run shorter than four
periods of ``lo_hz`` is too short to tell its low frequencies and is not
used (counted).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import hilbert

from estuarywaves.records.block_statistics import lagged_products

__all__ = ["BandMoments", "split_run", "band_moments", "band_edges"]


def split_run(x: ArrayLike, fs: float, lo_hz: float, hi_hz: float
              ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(η_L, η_W)`` of one run by zero-phase indicators in the Fourier domain."""
    x = np.asarray(x, dtype=float)
    spec = np.fft.rfft(x)
    f = np.fft.rfftfreq(x.size, 1.0 / fs)
    low = np.fft.irfft(np.where(f < lo_hz, spec, 0.0), x.size)
    wave = np.fft.irfft(np.where((f >= lo_hz) & (f < hi_hz), spec, 0.0), x.size)
    return low, wave


def _mean_se(series: list[NDArray], fs: float, max_lag_s: float) -> tuple[float, float]:
    """Mean of concatenated correlated series and its standard error (module docstring)."""
    allp = np.concatenate(series)
    n = allp.size
    mean = float(allp.mean())
    lag = max(1, int(round(max_lag_s * fs)))
    num, cnt = lagged_products([s - mean for s in series], lag)
    gamma = np.where(cnt > 0, num / np.maximum(cnt, 1), 0.0)
    var = (gamma[0] + 2.0 * float(np.sum(gamma[1:]))) / n
    return mean, float(np.sqrt(max(var, gamma[0] / n)))


@dataclass(frozen=True)
class BandMoments:
    """Measured moments of a block's bands (module docstring).

    Attributes
    ----------
    lo_hz, hi_hz : float
        Band edges, Hz.
    sigma, sigma_wave, sigma_low : float
        Standard deviations of the record, of ``η_W`` and of ``η_L``, m.
    wave_band_skewness, wave_band_skewness_se : float
    wave_band_contribution : float
        ``E[η_W³]/σ³``.
    low_frequency_contribution, low_frequency_contribution_se : float
        ``3 E[η_W² η_L]/σ³``.
    envelope_correlation : float
        ``corr(η_L, envelope²)``.
    n_runs_used, n_runs_short : int
    """

    lo_hz: float
    hi_hz: float
    sigma: float
    sigma_wave: float
    sigma_low: float
    wave_band_skewness: float
    wave_band_skewness_se: float
    wave_band_contribution: float
    low_frequency_contribution: float
    low_frequency_contribution_se: float
    envelope_correlation: float
    n_runs_used: int
    n_runs_short: int


def band_moments(segments: list[NDArray], fs: float, lo_hz: float, hi_hz: float, *,
                 max_lag_s: float = 300.0) -> BandMoments:
    """Band moments of a block's zero-mean good runs ``segments`` (module docstring).

    Parameters
    ----------
    segments : list of ndarray
        The block's good runs, m, with the block's mean removed.
    fs : float
        Sample rate, Hz.
    lo_hz, hi_hz : float
        The wave band ``[lo_hz, hi_hz)``, Hz.
    max_lag_s : float
        Lag cut of the standard errors, s.
    """
    if not 0.0 < lo_hz < hi_hz:
        raise ValueError(f"band_moments: need 0 < lo_hz < hi_hz, got {lo_hz}, {hi_hz}")
    shortest = int(np.ceil(4.0 * fs / lo_hz))
    used = [np.asarray(s, dtype=float) for s in segments if len(s) >= shortest]
    nan = float("nan")
    if not used:
        return BandMoments(lo_hz, hi_hz, nan, nan, nan, nan, nan, nan, nan, nan, nan, 0,
                           len(segments))
    lows, waves = zip(*(split_run(s, fs, lo_hz, hi_hz) for s in used), strict=True)
    z = np.concatenate(used)
    sigma = float(np.sqrt(np.mean(z**2)))
    w_all, l_all = np.concatenate(waves), np.concatenate(lows)
    sw = float(np.sqrt(np.mean(w_all**2)))
    sl = float(np.sqrt(np.mean(l_all**2)))
    www, www_se = _mean_se([w**3 for w in waves], fs, max_lag_s)
    wwl, wwl_se = _mean_se([w**2 * lo for w, lo in zip(waves, lows, strict=True)], fs,
                           max_lag_s)
    env = np.concatenate([np.abs(hilbert(w)) ** 2 for w in waves])
    corr = (float(np.corrcoef(l_all, env)[0, 1]) if sl > 0 and np.std(env) > 0 else nan)
    return BandMoments(lo_hz, hi_hz, sigma, sw, sl, www / sw**3, www_se / sw**3,
                       www / sigma**3, 3.0 * wwl / sigma**3, 3.0 * wwl_se / sigma**3, corr,
                       len(used), len(segments) - len(used))


def band_edges(freq: ArrayLike, density: ArrayLike, *, fs: float | None = None,
               low_fraction: float = 0.5, floor_fraction: float = 1e-3
               ) -> tuple[float, float, str]:
    """Wave-band edges ``(lo_hz, hi_hz, how)`` chosen from a spectrum.

    ``lo_hz = low_fraction · f_p`` (half the peak frequency by default): below
    it a wind sea or swell has no free energy of its own, and the difference
    components of its groups (set-down) and any infragravity waves lie there.
    ``hi_hz`` is the lowest frequency above the peak where the spectrum falls
    below ``floor_fraction`` of its peak (an ``f⁻⁴`` tail reaches ``10⁻³`` at
    about ``5.6 f_p``), at most the spectrum's last frequency and
    ``0.8 fs/2``: above it a record holds noise more than waves.

    Parameters
    ----------
    freq, density : array_like
        Hz and m²/Hz.
    fs : float, optional
        Sample rate of the record, Hz.
    """
    f = np.asarray(freq, dtype=float)
    e = np.asarray(density, dtype=float)
    ok = np.isfinite(e) & (f > 0)
    f, e = f[ok], e[ok]
    if f.size < 4 or not np.any(e > 0):
        raise ValueError("band_edges: the spectrum has fewer than 4 valid bins")
    ip = int(np.argmax(e))
    fp = float(f[ip])
    lo = low_fraction * fp
    above = np.flatnonzero((f > fp) & (e < floor_fraction * e[ip]))
    hi = float(f[above[0]]) if above.size else float(f[-1])
    hi = min(hi, float(f[-1]))
    if fs is not None:
        hi = min(hi, 0.4 * float(fs))
    how = (f"lo = {low_fraction:g} f_p (f_p = {fp:.4f} Hz); hi = where S < "
           f"{floor_fraction:g} S(f_p) above the peak"
           + (", at most 0.8 × Nyquist" if fs is not None else ""))
    return float(lo), float(hi), how
