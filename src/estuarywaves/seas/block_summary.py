"""The summary of one record built from its time blocks, without the whole record.

:func:`estuarywaves.seas.record_statistics.summarise_record` needs the whole record in
memory.  :class:`BlockSummary` takes the record block by block, in order, and
keeps only what the summary is made of: the power sums and the histograms
(added block by block), the indices and values of the local maxima and the
zero crossings.  Each block is examined with the last two samples of the
previous one, so that every maximum (which needs its two neighbours) and
every crossing is found exactly once, from the same samples as in the whole
record.  The maxima, crests and counts are therefore those of
:func:`~estuarywaves.seas.record_statistics.summarise_record` on the joined record; the
power sums are added per block and agree to rounding.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from estuarywaves.seas import record_statistics
from estuarywaves.seas.record_statistics import (
    ROGUE_THRESHOLD,
    Histogram,
    MomentAccumulator,
    RecordSummary,
    maxima,
)

__all__ = ["BlockSummary"]


def _crests(up: NDArray[np.intp], down: NDArray[np.intp], mi: NDArray[np.intp],
            mv: NDArray[np.float64]) -> NDArray[np.float64]:
    """Highest maximum of every complete run ``[up, down)`` with one (the crests)."""
    return record_statistics.crests_between(up, down, mi, mv)


class BlockSummary:
    """Accumulate a record's :class:`~.record_statistics.RecordSummary` block by block.

    Parameters
    ----------
    sigma, hs : float
        Units of the elevation and maxima bins (``σ``) and of the crest bins (``Hs``).
    elevation_edges, maxima_edges, crest_edges : array_like
        Bin edges, as for :func:`~estuarywaves.seas.record_statistics.summarise_record`.
    """

    def __init__(self, sigma: float, hs: float, elevation_edges: ArrayLike,
                 maxima_edges: ArrayLike, crest_edges: ArrayLike) -> None:
        self.sigma = float(sigma)
        self.hs = float(hs)
        self._hist_e = Histogram(np.asarray(elevation_edges, dtype=float))
        self._maxima_edges = np.asarray(maxima_edges, dtype=float)
        self._crest_edges = np.asarray(crest_edges, dtype=float)
        self._sums = np.zeros(4)
        self._n = 0
        self._tail = np.empty(0)
        self._mi: list[NDArray[np.intp]] = []
        self._mv: list[NDArray[np.float64]] = []
        self._up: list[NDArray[np.intp]] = []
        self._down: list[NDArray[np.intp]] = []

    def add(self, block: ArrayLike) -> None:
        """The next block of the record (1-D, finite)."""
        z = np.asarray(block, dtype=float)
        if z.ndim != 1:
            raise ValueError(f"record must be 1-D, got shape {z.shape}")
        if not np.all(np.isfinite(z)):
            raise ValueError("record has NaN/inf values")
        start = self._n
        y = np.concatenate([self._tail, z])
        offset = start - self._tail.size
        # maxima at local 1 .. len-2: global start-1 .. start+len(z)-2, new ones only
        if y.size >= 3:
            mi, mv = maxima(y)
            self._mi.append(mi + offset)
            self._mv.append(mv)
        # crossings between samples i-1 and i, for the new samples i >= max(start, 1)
        pos = y >= 0
        first = max(start, 1) - offset
        prev, cur = pos[first - 1:-1], pos[first:]
        self._up.append(np.flatnonzero(~prev & cur) + first + offset)
        self._down.append(np.flatnonzero(prev & ~cur) + first + offset)
        zn = z / self.sigma
        z2 = zn * zn
        # einsum, not BLAS dot: BLAS threads would oversubscribe the cores of parallel workers
        self._sums += np.array(
            [zn.sum(), z2.sum(), np.einsum("i,i->", z2, zn), np.einsum("i,i->", z2, z2)]
        )
        self._hist_e.add(zn)
        self._n += z.size
        self._tail = y[-2:].copy()

    def result(self) -> RecordSummary:
        """The summary of the blocks added so far, as one record."""
        join = np.concatenate
        mi = join(self._mi) if self._mi else np.empty(0, dtype=np.intp)
        mv = join(self._mv) if self._mv else np.empty(0)
        c = _crests(join(self._up), join(self._down), mi, mv)
        mom = MomentAccumulator()
        mom.add(self._n, self._sums, np.zeros(2))
        r = mom.result()
        hist_m = Histogram(self._maxima_edges)
        hist_m.add(mv / self.sigma)
        hist_c = Histogram(self._crest_edges)
        hist_c.add(c / self.hs)
        return RecordSummary(
            n=self._n,
            sums=self._sums.copy(),
            skew_kurt=np.array([r["skewness"], r["kurtosis"]]),
            elevation_counts=self._hist_e,
            maxima_counts=hist_m,
            crest_counts=hist_c,
            n_crests=int(c.size),
            n_rogue=int(np.sum(c > ROGUE_THRESHOLD * self.hs)),
            maxima=mv / self.sigma,
            crest_values=c / self.sigma,
        )
