"""Counting values in equal-width bins: one compiled pass (the fast path of
:class:`estuarywaves.seas.record_statistics.Histogram`).

Bins are closed on the left, the last also on the right.  The bin of ``v`` is
``⌊(v − e₀)·nb/(e_nb − e₀)⌋``, corrected by one where round-off puts ``v`` on
the wrong side of the edge it is compared with (``v < e_i``: one down;
``v >= e_{i+1}``: one up), so that every value lands where ``numpy.histogram``
puts it, in the bin whose edges enclose it, including a value just below
``e_nb`` whose scaled offset rounds to ``nb``; ``v = e_nb`` counts in the last
bin.  Each value is read once and no temporary array is made, which matters
for the long records of an ensemble; consecutive values are counted in
:data:`LANES` separate arrays, summed at the end (a smooth record puts
neighbouring samples in the same bin).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["count_uniform", "uniform_bin", "record_pass", "LANES"]

#: Separate count arrays that consecutive values go to in turn: a smooth record puts
#: neighbouring samples in the same bin, and one array would make each count wait
#: for the previous one.
LANES = 4


@njit(cache=True, nogil=True)
def count_uniform(values: NDArray[np.float64], edges: NDArray[np.float64],
                  counts: NDArray[np.int64]) -> tuple[int, int]:
    """Add ``values`` to ``counts`` of the equal-width bins ``edges``.

    Parameters
    ----------
    values : ndarray, shape (n,)
        Values (NaN counts nowhere).
    edges : ndarray, shape (nb + 1,)
        Increasing, equally spaced bin edges.
    counts : ndarray of int64, shape (nb,)
        Counts, incremented in place.

    Returns
    -------
    below, above : int
        Number of values ``< e₀`` and ``> e_nb``.
    """
    nb = edges.size - 1
    first = edges[0]
    last = edges[nb]
    scale = nb / (last - first)
    below = 0
    above = 0
    lanes = np.zeros((LANES, nb), dtype=np.int64)
    for j in range(values.size):
        v = values[j]
        if v < first:
            below += 1
        elif v > last:
            above += 1
        # the bin of uniform_bin, written out (a call here costs a factor 10)
        x = (v - first) * scale
        if x >= 0.0:
            f = int(x) if x < nb + 1.0 else nb + 1
        else:
            f = -1
        if f >= 0 and f <= nb and v < edges[f]:
            f -= 1
        if f >= 0 and f < nb - 1 and v >= edges[f + 1]:
            f += 1
        if v == last:
            f = nb - 1
        if f >= 0 and f < nb:
            lanes[j & (LANES - 1), f] += 1
    _add_lanes(lanes, counts)
    return below, above


@njit(cache=True, nogil=True, inline="always")
def _add_lanes(lanes, counts):
    for lane in range(lanes.shape[0]):
        for b in range(lanes.shape[1]):
            counts[b] += lanes[lane, b]


@njit(cache=True, nogil=True)
def uniform_bin(v, edges, nb, first, last, scale):
    """The bin of ``v`` among the ``nb`` equal-width bins ``edges`` (−1: none), as above.

    ``⌊x⌋`` of ``x = (v − e₀)·nb/(e_nb − e₀)`` by integer truncation where
    ``x ≥ 0`` (every negative ``x``, and NaN, is outside either way).
    """
    x = (v - first) * scale
    if x >= 0.0:
        f = int(x) if x < nb + 1.0 else nb + 1
    else:
        f = -1
    if f >= 0 and f <= nb and v < edges[f]:
        f -= 1
    if f >= 0 and f < nb - 1 and v >= edges[f + 1]:
        f += 1
    if v == last:
        f = nb - 1
    if f >= 0 and f < nb:
        return f
    return -1


@njit(cache=True, nogil=True)
def record_pass(z, sigma, edges, counts, sums, maxima_index, maxima_value, crest_value):
    """One pass over a record for its summary: what
    :func:`estuarywaves.seas.record_statistics.summarise_record` computes from it.

    For ``zn = z/σ``: the power sums ``Σzn, Σzn², Σzn³, Σzn⁴`` into ``sums``
    (eight interleaved partial sums each, added in a fixed order: the same
    numbers whatever the record, within round-off of numpy's pairwise sums);
    the counts of ``zn`` in the equal-width bins ``edges`` (added to
    ``counts``, the bins of :func:`count_uniform`); the parabola-refined
    maxima (``maxima_index``, ``maxima_value``, in ``z`` units, the
    formula of :func:`~estuarywaves.seas.record_statistics.maxima`); and the
    crests, the highest maximum of every complete run from a zero up-crossing
    to the next down-crossing that holds one (``crest_value``, ``z`` units).

    Returns ``(below, above, n_maxima, n_crests, finite)``; with ``finite``
    False (a NaN or inf) the outputs are incomplete.
    """
    n = z.size
    nb = edges.size - 1
    first = edges[0]
    last = edges[nb]
    scale = nb / (last - first)
    below = 0
    above = 0
    # three loops, each short enough for the compiler to keep its state in registers
    part = np.zeros((4, 8))
    for j in range(n):
        v = z[j]
        if not np.isfinite(v):
            return below, above, 0, 0, False
        zn = v / sigma
        z2 = zn * zn
        lane = j & 7
        part[0, lane] += zn
        part[1, lane] += z2
        part[2, lane] += z2 * zn
        part[3, lane] += z2 * z2
    for m in range(4):
        acc = 0.0
        for lane in range(8):
            acc += part[m, lane]
        sums[m] = acc
    lanes = np.zeros((LANES, nb), dtype=np.int64)
    for j in range(n):
        zn = z[j] / sigma
        if zn < first:
            below += 1
        elif zn > last:
            above += 1
        # the bin of uniform_bin, written out (a call here costs a factor 10)
        x = (zn - first) * scale
        if x >= 0.0:
            f = int(x) if x < nb + 1.0 else nb + 1
        else:
            f = -1
        if f >= 0 and f <= nb and zn < edges[f]:
            f -= 1
        if f >= 0 and f < nb - 1 and zn >= edges[f + 1]:
            f += 1
        if zn == last:
            f = nb - 1
        if f >= 0 and f < nb:
            lanes[j & (LANES - 1), f] += 1
    _add_lanes(lanes, counts)
    n_max = 0
    n_crest = 0
    in_run = False
    has = False
    top = 0.0
    for j in range(1, n):
        # a crossing between samples j − 1 and j starts or ends a run at j
        prev_pos = z[j - 1] >= 0
        cur_pos = z[j] >= 0
        if not prev_pos and cur_pos:
            in_run = True
            has = False
        elif prev_pos and not cur_pos:
            if in_run and has:
                crest_value[n_crest] = top
                n_crest += 1
            in_run = False
        if j < n - 1:
            ym = z[j - 1]
            y0 = z[j]
            yp = z[j + 1]
            if y0 > ym and y0 >= yp:
                curv = 2.0 * y0 - ym - yp
                corr = (yp - ym) ** 2 / (8.0 * curv) if curv > 0 else 0.0
                val = y0 + corr
                maxima_index[n_max] = j
                maxima_value[n_max] = val
                n_max += 1
                if in_run:
                    if not has or val > top:
                        top = val
                    has = True
    return below, above, n_max, n_crest, True
