r"""Surface elevation from a subsurface pressure record, by the linear transfer function.

A pressure sensor at height ``z_b`` above the bed, in water of mean depth
``h`` (so at ``z = z_b − h`` below the mean surface), records the hydrostatic
pressure of the mean depth (slowly changing with the tide) plus the dynamic
pressure of the waves, ``p̂(ω) = ρ g K_p(ω) η̂(ω)`` per Fourier component
(:mod:`estuarywaves.physics.pressure_transfer`: ``K_p = cosh(k z_b)/cosh(kh)``,
``k`` from the dispersion relation on depth ``h``, Doppler-shifted by an
optional uniform current along the waves).  :func:`pressure_to_elevation`
inverts it block by block:

1. the record is cut into its runs of good samples (never joined across a
   gap) and each run into blocks of ``block_s`` seconds (the last block of a
   run takes the remainder, down to ``min_block_s``; a shorter run is not
   converted and is counted);
2. each block's mean depth is ``h = p̄/(ρ g) + z_b`` from its own mean gauge
   pressure (the tide moves it from block to block), unless ``depth`` is given;
3. the block, extended by ``pad_s`` seconds of its neighbours in the same run,
   has its mean and linear trend removed (the tide within the block), is
   extended by its mirror image (even extension: no jump at the ends), Fourier
   transformed, divided by ``ρ g K_p(ω)``, set to zero at and above the cut-off
   ``ω_c`` where ``1/K_p = max_gain`` (and at zero frequency), transformed back,
   and the block's own samples are kept.

The cut-off of every block (Hz), its depth and its number of samples are
returned; the elevation has no energy above ``ω_c``, by construction.  A
pressure record gives the *linear* elevation: bound (second-order) waves are
divided by the transfer function of free waves of their frequency, which is not
theirs, so second-order statistics of the result (skewness, crest heights) are
not those of the Eulerian elevation.

Units: pressure in Pa relative to the atmosphere (gauge), lengths in m, ``ρ`` in
kg/m³, ``g`` in m/s², the sample rate in Hz.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.physics.pressure_transfer import (
    doppler_wavenumber,
    pressure_cutoff,
    pressure_response,
)
from estuarywaves.records.qc import runs_of

__all__ = ["PressureElevation", "pressure_to_elevation", "elevation_gain"]


@dataclass(frozen=True)
class PressureElevation:
    """The result of :func:`pressure_to_elevation`.

    Attributes
    ----------
    eta : ndarray, shape (n,)
        Elevation, m (zero mean per block); NaN where the record was bad or in a
        run too short to convert.
    block_start, block_stop : ndarray of int, shape (nb,)
        Sample indices of every block (stop exclusive).
    block_depth : ndarray, shape (nb,)
        Mean depth used, m.
    block_cutoff_hz : ndarray, shape (nb,)
        Cut-off frequency, Hz (absolute frequency, as the sensor records it).
    n_short : int
        Good samples left unconverted (runs shorter than ``min_block_s``).
    n_edge : int
        Good samples left unconverted within ``edge_s`` of a run's ends.
    max_gain : float
        The largest ``1/K_p`` allowed.
    taper : float
        Relative width of the cosine taper below the cut-off.
    """

    eta: NDArray[np.float64]
    block_start: NDArray[np.intp]
    block_stop: NDArray[np.intp]
    block_depth: NDArray[np.float64]
    block_cutoff_hz: NDArray[np.float64]
    n_short: int
    n_edge: int
    max_gain: float
    taper: float


def elevation_gain(
    omega_abs: ArrayLike, sensor_height: float, depth: float, *, max_gain: float = 10.0,
    current: float = 0.0, taper: float = 0.1, rho: float = 1025.0, g: float = 9.81,
) -> tuple[NDArray[np.float64], float]:
    """The factor ``1/(ρ g K_p(ω))`` turning pressure (Pa) into elevation (m), and ``ω_c``.

    Parameters
    ----------
    omega_abs : array_like
        Absolute angular frequencies, rad/s (≥ 0).
    sensor_height : float
        Height of the sensor above the bed, m (``0 ≤ z_b ≤ h``).
    depth : float
        Mean depth ``h``, m.
    max_gain, current, taper, rho, g
        See :func:`pressure_to_elevation`.

    Returns
    -------
    factor : ndarray
        m/Pa: ``1/(ρ g K_p)`` below ``(1 − taper) ω_c``, times a cosine taper
        ``(1 + cos πx)/2``, ``x = (ω − (1 − taper) ω_c)/(taper ω_c)``, up to ``ω_c``;
        zero at ``ω = 0``, at and above the cut-off and where blocked.
    omega_c : float
        The cut-off, rad/s (:func:`~estuarywaves.physics.pressure_transfer.pressure_cutoff`).
    """
    z = float(sensor_height) - float(depth)
    omega_c, _ = pressure_cutoff(min(z, 0.0), depth, max_gain, current=current, g=g)
    if not (0.0 <= taper < 1.0):
        raise ValueError(f"taper must be in [0, 1), got {taper}")
    w = np.asarray(omega_abs, dtype=float)
    out = np.zeros(w.shape)
    keep = (w > 0) & (w < omega_c)
    if np.any(keep):
        k = doppler_wavenumber(w[keep], depth, current=current, g=g)
        kp = pressure_response(np.nan_to_num(k, nan=0.0), min(z, 0.0), depth)
        out[keep] = np.where(np.isfinite(k), 1.0 / (rho * g * kp), 0.0)
        if taper > 0 and np.isfinite(omega_c):
            w_t = (1.0 - taper) * omega_c
            x = np.clip((w[keep] - w_t) / (omega_c - w_t), 0.0, 1.0)
            out[keep] *= 0.5 * (1.0 + np.cos(np.pi * x))
    return out, omega_c


def _blocks(a: int, b: int, n_block: int, n_min: int) -> list[tuple[int, int]]:
    out = []
    s = a
    while b - s >= n_min:
        e = min(s + n_block, b)
        if b - e < n_min:  # a short tail joins the block before it
            e = b
        out.append((s, e))
        s = e
    return out


def pressure_to_elevation(
    pressure: ArrayLike, sample_rate: float, *, sensor_height: float,
    depth: float | None = None, good: ArrayLike | None = None, current: float = 0.0,
    max_gain: float = 10.0, taper: float = 0.1, block_s: float = 600.0, pad_s: float = 120.0,
    min_block_s: float = 60.0, edge_s: float = 60.0, rho: float = 1025.0, g: float = 9.81,
) -> PressureElevation:
    """Elevation from a gauge-pressure record on a uniform time grid (module docstring).

    Parameters
    ----------
    pressure : array_like, shape (n,)
        Gauge pressure (relative to the atmosphere), Pa, sampled at ``sample_rate``.
    sample_rate : float
        Hz.
    sensor_height : float
        Height of the pressure sensor above the bed, m (≥ 0).
    depth : float, optional
        Mean water depth, m, the same for every block; default each block's
        ``p̄/(ρ g) + sensor_height``.
    good : array_like of bool, shape (n,), optional
        Samples to use (default: the finite ones).
    current : float
        Uniform current along the waves, m/s (negative: opposing); default 0 (no
        Doppler shift; a stated assumption).
    max_gain : float
        Largest ``1/K_p`` allowed (default 10: pressure fluctuations attenuated to
        less than a tenth are not amplified back); sets the cut-off.
    taper : float
        Relative width of the cosine taper of the factor below the cut-off
        (default 0.1: exact below ``0.9 ω_c``).  It keeps the reconstruction's
        impulse response short, so that a block's padding shields it.
    block_s, pad_s, min_block_s : float
        Block length, padding taken from the neighbours, shortest block, s.
    edge_s : float
        Samples within this time of either end of a run are not converted (NaN,
        counted in ``n_edge``): there the even extension stands in for the
        missing record and the error reaches the size of the waves
        (``docs/validation.md``).
    rho : float
        Water density, kg/m³ (default 1025, sea water).
    g : float
        m/s².

    Returns
    -------
    PressureElevation

    Raises
    ------
    ValueError
        A parameter out of range, or a block whose mean pressure puts the sensor
        above the surface (``p̄ ≤ 0``).
    """
    p = np.asarray(pressure, dtype=float)
    fs = float(sample_rate)
    if p.ndim != 1:
        raise ValueError(f"pressure must be one-dimensional, got shape {p.shape}")
    if not np.isfinite(fs) or fs <= 0:
        raise ValueError(f"sample_rate must be > 0 Hz, got {sample_rate}")
    zb = float(sensor_height)
    if not np.isfinite(zb) or zb < 0:
        raise ValueError(f"sensor_height must be >= 0 m above the bed, got {sensor_height}")
    if depth is not None and not (np.isfinite(float(depth)) and float(depth) > zb):
        raise ValueError(f"depth must exceed sensor_height ({zb:g} m), got {depth}")
    for name, v in (("block_s", block_s), ("min_block_s", min_block_s)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be > 0 s, got {v}")
    for name, v in (("pad_s", pad_s), ("edge_s", edge_s)):
        if not (np.isfinite(v) and v >= 0):
            raise ValueError(f"{name} must be >= 0 s, got {v}")
    ok = np.isfinite(p) if good is None else (np.asarray(good, dtype=bool) & np.isfinite(p))
    n_block = max(int(round(block_s * fs)), 2)
    n_min = max(int(round(min_block_s * fs)), 2)
    n_pad = int(round(pad_s * fs))
    n_edge = int(round(edge_s * fs))
    eta = np.full(p.size, np.nan)
    starts, stops, depths, cutoffs = [], [], [], []
    n_short = 0
    n_edges = 0
    for a, b in runs_of(ok):
        blocks = _blocks(int(a), int(b), n_block, n_min)
        if not blocks:
            n_short += int(b - a)
            continue
        for s, e in blocks:
            core = p[s:e]
            mean_p = float(core.mean())
            if mean_p <= 0:
                raise ValueError(f"samples {s}–{e}: mean gauge pressure {mean_p:g} Pa puts the "
                                 "sensor at or above the surface (out of the water, or an "
                                 "absolute pressure given as gauge?)")
            h = float(depth) if depth is not None else mean_p / (rho * g) + zb
            ps, pe = max(int(a), s - n_pad), min(int(b), e + n_pad)
            seg = p[ps:pe]
            t = np.arange(seg.size, dtype=float)
            coef = np.polyfit(t, seg, 1) if seg.size > 2 else np.array([0.0, seg.mean()])
            det = seg - np.polyval(coef, t)
            ext = np.concatenate([det, det[::-1]])  # even extension: no jump at the ends
            spec = np.fft.rfft(ext)
            w = 2.0 * np.pi * np.fft.rfftfreq(ext.size, d=1.0 / fs)
            factor, omega_c = elevation_gain(w, zb, h, max_gain=max_gain, current=current,
                                             taper=taper, rho=rho, g=g)
            rec = np.fft.irfft(spec * factor, n=ext.size)
            eta[s:e] = rec[s - ps: e - ps]
            starts.append(s)
            stops.append(e)
            depths.append(h)
            cutoffs.append(omega_c / (2.0 * np.pi))
        edge = min(n_edge, (int(b) - int(a)) // 2)
        eta[int(a): int(a) + edge] = np.nan
        eta[int(b) - edge: int(b)] = np.nan
        n_edges += 2 * edge
    return PressureElevation(
        eta=eta, block_start=np.asarray(starts, dtype=np.intp),
        block_stop=np.asarray(stops, dtype=np.intp), block_depth=np.asarray(depths, dtype=float),
        block_cutoff_hz=np.asarray(cutoffs, dtype=float), n_short=n_short, n_edge=n_edges,
        max_gain=float(max_gain), taper=float(taper),
    )
