"""Quality control of surface-elevation records: every rejected sample counted by its reason.

Nothing is filled or interpolated: a rejected sample becomes a hole in the
record, and the statistics (:mod:`estuarywaves.records.block_statistics`) are computed on
the contiguous good runs only.  The tests, each on the samples not yet
rejected by the file's own flags:

``spike``
    a sample that stands out from the record *and* from its neighbours.  A
    candidate has ``|η_n − med_n| > spike_threshold · 1.4826 · MAD_n``, with
    ``med_n`` and ``MAD_n`` the median and the median absolute deviation in a
    centred window of ``spike_window`` seconds (a robust local scale: one spike
    does not raise it; ``1.4826 MAD`` is the standard deviation of a Gaussian,
    and the default threshold 6 passes a Gaussian sample with probability
    ``1 − 2·10⁻⁹``).  A high crest is a candidate too (a crest of 2 Hs is ``8σ``):
    what tells a spike from a crest is that a crest is smooth.  Each run of
    consecutive candidates is predicted from the two good samples on either
    side by the cubic through them; the run is a spike if, at one of its
    samples, the departure from that prediction exceeds ``spike_isolation``
    (default 0.55) of the departure from the median: between the ratio of a
    smooth crest sampled five or more times a period and that of a spike added
    to the record (``docs/validation.md``, "QC").  Runs longer than
    ``spike_seconds`` are not spikes; a run without two good samples on a side
    is judged by the first test alone.
``flat``
    a run of at least ``flat_seconds`` of identical values (a stuck sensor,
    or a buoy's hold-last-value), all of its samples.
``acceleration``
    ``|Δ²η|/Δt² > max_acceleration · g`` (central second difference), both
    samples on either side.  A free surface in gravity waves cannot accelerate
    downward faster than ``g`` (the crest of a limiting Stokes wave has
    ``−g/2``), and upward accelerations of real buoys stay below about
    ``g``; the default ``max_acceleration = 2`` (in units of g) is generous,
    so that only jumps are caught (a 0.5 m jump at 2.5 Hz is ``31 m/s² ≈ 3g``).
``gap``
    a sample missing from the uniform time grid (the reader put a hole
    there).  Counted, never filled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.ndimage import median_filter

__all__ = ["QCOptions", "QC_REASONS", "qc_masks", "runs_of"]

#: Reason name → (bit, meaning), in the order of the bit mask ``qc_flag``.
QC_REASONS: dict[str, tuple[int, str]] = {
    "missing": (1, "missing in the file (fill value or NaN)"),
    "file_flag": (2, "flagged bad by the file's own QC"),
    "gap": (4, "no sample at this time of the uniform grid"),
    "spike": (8, "spike: deviation from the local median above a multiple of the local MAD"),
    "flat": (16, "flat run: identical values for longer than the limit"),
    "acceleration": (32, "vertical acceleration above the physical limit"),
    "range": (64, "outside the valid range stated by the file"),
}


@dataclass(frozen=True)
class QCOptions:
    """Thresholds of :func:`qc_masks` (see the module docstring).

    Attributes
    ----------
    spike_threshold : float
        Multiple of the robust local standard deviation ``1.4826 MAD``.
    spike_window : float
        Length of the centred window of the median and MAD, s.
    spike_isolation : float
        Smallest share of a candidate's departure from the median that must
        depart from the smooth prediction by its neighbours for a spike.
    spike_seconds : float
        Longest run of candidates that can be a spike, s.
    flat_seconds : float
        Shortest flat run flagged, s.
    max_acceleration : float
        Largest acceptable ``|d²η/dt²|``, in units of ``g``.
    g : float
        Gravity, m/s².
    """

    spike_threshold: float = 6.0
    spike_window: float = 120.0
    spike_isolation: float = 0.55
    spike_seconds: float = 5.0
    flat_seconds: float = 5.0
    max_acceleration: float = 2.0
    g: float = 9.81


def runs_of(mask: ArrayLike) -> NDArray[np.intp]:
    """Start and stop indices (shape (n, 2), stop exclusive) of the runs of True in ``mask``."""
    m = np.asarray(mask, dtype=bool)
    d = np.diff(np.concatenate([[0], m.astype(np.int8), [0]]))
    return np.column_stack([np.flatnonzero(d == 1), np.flatnonzero(d == -1)]).astype(np.intp)


def _spikes(eta: NDArray, ok: NDArray, fs: float, opts: QCOptions) -> NDArray[np.bool_]:
    out = np.zeros(eta.size, dtype=bool)
    win = max(5, int(round(opts.spike_window * fs)) | 1)
    for a, b in runs_of(ok):
        seg = eta[a:b]
        if seg.size < 5:
            continue
        w = min(win, seg.size if seg.size % 2 else seg.size - 1)
        med = median_filter(seg, size=w, mode="reflect")
        dev = np.abs(seg - med)
        mad = median_filter(dev, size=w, mode="reflect")
        scale = 1.4826 * mad
        floor = 1.4826 * np.median(dev) * 1e-3 + 1e-12
        cand = dev > opts.spike_threshold * np.maximum(scale, floor)
        out[a:b] = _isolated(seg, seg - med, cand, max(1, int(opts.spike_seconds * fs)),
                             opts.spike_isolation)
    return out


def _isolated(seg: NDArray, dev: NDArray, cand: NDArray, longest: int,
              isolation: float) -> NDArray[np.bool_]:
    """The candidate runs of ``seg`` that depart from their neighbours' cubic (module docstring)."""
    out = np.zeros(seg.size, dtype=bool)
    n = seg.size
    for a, b in runs_of(cand):
        if b - a > longest:
            continue
        if a < 2 or b + 2 > n or cand[a - 2:a].any() or cand[b:b + 2].any():
            out[a:b] = True
            continue
        x = np.array([a - 2, a - 1, b, b + 1], dtype=float)
        coef = np.polyfit(x - a, seg[x.astype(int)], 3)
        pred = np.polyval(coef, np.arange(b - a, dtype=float))
        ratio = np.abs(seg[a:b] - pred) / np.abs(dev[a:b])
        out[a:b] = bool(np.any(ratio > isolation))
    return out


def _flat(eta: NDArray, ok: NDArray, fs: float, opts: QCOptions) -> NDArray[np.bool_]:
    out = np.zeros(eta.size, dtype=bool)
    n_min = max(2, int(np.ceil(opts.flat_seconds * fs)))
    same = np.zeros(eta.size, dtype=bool)
    same[1:] = (eta[1:] == eta[:-1]) & ok[1:] & ok[:-1]
    for a, b in runs_of(same):
        # samples a-1 .. b-1 are identical: b - a + 1 of them
        if b - a + 1 >= n_min:
            out[a - 1:b] = True
    return out


def _acceleration(eta: NDArray, ok: NDArray, fs: float, opts: QCOptions) -> NDArray[np.bool_]:
    out = np.zeros(eta.size, dtype=bool)
    if eta.size < 3:
        return out
    acc = (eta[2:] - 2.0 * eta[1:-1] + eta[:-2]) * fs**2
    valid = ok[2:] & ok[1:-1] & ok[:-2]
    bad = valid & (np.abs(acc) > opts.max_acceleration * opts.g)
    idx = np.flatnonzero(bad) + 1
    out[idx] = True
    out[idx - 1] = True
    out[idx + 1] = True
    return out


def qc_masks(
    eta: ArrayLike, fs: float, ok: ArrayLike | None = None, options: QCOptions | None = None
) -> dict[str, NDArray[np.bool_]]:
    """Masks of the samples rejected by each test of the module docstring.

    Parameters
    ----------
    eta : array_like, shape (n,)
        Elevation on a uniform grid, m; NaN where missing.
    fs : float
        Sample rate, Hz.
    ok : array_like of bool, shape (n,), optional
        Samples still accepted before these tests (default: the finite ones).
    options : QCOptions, optional

    Returns
    -------
    dict
        ``{"spike": mask, "flat": mask, "acceleration": mask}``, each (n,) bool;
        a sample may be in several.  The spike test runs first; the
        acceleration test ignores the spikes it found (a spike is one reason,
        not two).
    """
    opts = options or QCOptions()
    z = np.asarray(eta, dtype=float)
    good = np.isfinite(z) if ok is None else (np.asarray(ok, dtype=bool) & np.isfinite(z))
    spike = _spikes(z, good, float(fs), opts)
    flat = _flat(z, good, float(fs), opts)
    acc = _acceleration(z, good & ~spike, float(fs), opts)
    return {"spike": spike & good, "flat": flat & good, "acceleration": acc & good & ~spike}
