"""Wave statistics of elevation records, as the paper defines them (§5).

* **Maxima**: every local maximum of the record (may be negative), located on
  the samples (``ζ[n−1] < ζ[n] >= ζ[n+1]``) and refined by the vertex of the
  parabola through the three samples.
* **Crests**: the highest point between a zero up-crossing and the next zero
  down-crossing (a run of samples with ``ζ >= 0``), i.e. the largest refined
  maximum inside the run.  Only complete runs count.
* **Skewness** ``λ₃ = ⟨(ζ−μ)³⟩/σ³`` and **kurtosis** ``λ₄ = ⟨(ζ−μ)⁴⟩/σ⁴``
  (non-excess) from pooled power sums; their standard errors come from the
  spread of the per-record values, ``SE = std_r / sqrt(R)``, which accounts
  for the correlation of samples within a record.
* **Crest exceedance** ``P(ζ_c > x·Hs)`` from crest counts.
* **Rogue probability** ``P(ζ_c > 1.25 Hs)`` with a binomial confidence
  interval (:func:`statsmodels.stats.proportion.proportion_confint`, Wilson
  score by default; it treats crests as independent).
* **Largest crest among N waves** (paper §5.3): the sequence of maxima (one
  per "wave", a time interval with one maximum and one minimum) is cut into
  consecutive segments of ``segment_length`` maxima; from each segment and
  for each ``N`` one window of ``N`` consecutive maxima is chosen at random
  and its highest value kept; the mean over segments is the estimate.  The
  same procedure on the sequence of zero-crossing crests gives the largest
  crest among ``N`` zero-crossing waves (``SeriesResult.largest_crests``);
  for a broad spectrum ``N`` maxima span fewer zero-crossing waves, about
  ``sqrt(1 − ν²) N`` for a linear sea.

Accumulators consume per-record summaries in a fixed order and keep constant
memory; :class:`SeriesStatistics` bundles them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "ROGUE_THRESHOLD",
    "maxima",
    "crests",
    "skewness_kurtosis",
    "exceedance",
    "rogue_probability",
    "Histogram",
    "MomentAccumulator",
    "LargestAmongN",
    "RecordSummary",
    "summarise_record",
    "SeriesStatistics",
    "SeriesResult",
    "largest_crest_among_n",
]

#: Rogue-wave criterion, crest / Hs.
ROGUE_THRESHOLD = 1.25


def _as_record(zeta: ArrayLike) -> NDArray[np.float64]:
    z = np.asarray(zeta, dtype=float)
    if z.ndim != 1:
        raise ValueError(f"record must be 1-D, got shape {z.shape}")
    if not np.all(np.isfinite(z)):
        raise ValueError("record has NaN/inf values")
    return z


def maxima(zeta: ArrayLike, refine: bool = True) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """All local maxima of a record.

    Parameters
    ----------
    zeta : array_like, shape (Nt,)
        Elevation record on a uniform time grid.
    refine : bool
        Refine each maximum by the vertex of the parabola through
        ``ζ[n−1], ζ[n], ζ[n+1]``: ``ζ_max = ζ[n] + (ζ[n+1]−ζ[n−1])² / (8 (2ζ[n]−ζ[n−1]−ζ[n+1]))``.

    Returns
    -------
    index : ndarray of int, shape (M,)
        Sample index of each maximum.
    value : ndarray, shape (M,)
        Its (refined) elevation, same units as ``zeta``.
    """
    z = _as_record(zeta)
    if z.size < 3:
        return np.empty(0, dtype=np.intp), np.empty(0)
    left, mid, right = z[:-2], z[1:-1], z[2:]
    idx = np.flatnonzero((mid > left) & (mid >= right)) + 1
    val = z[idx]
    if refine and idx.size:
        ym, y0, yp = z[idx - 1], z[idx], z[idx + 1]
        curv = 2.0 * y0 - ym - yp
        with np.errstate(divide="ignore", invalid="ignore"):
            corr = np.where(curv > 0, (yp - ym) ** 2 / (8.0 * curv), 0.0)
        val = y0 + corr
    return idx, val


def crests(zeta: ArrayLike, refine: bool = True) -> NDArray[np.float64]:
    """Crest heights: the highest point between a zero up-crossing and the next down-crossing.

    Parameters
    ----------
    zeta : array_like, shape (Nt,)
        Elevation record (zero mean level), uniform time grid.
    refine : bool
        Use parabola-refined maxima (see :func:`maxima`).

    Returns
    -------
    ndarray, shape (n_crests,)
        Crest heights of the complete positive runs, in order.
    """
    z = _as_record(zeta)
    mi, mv = maxima(z, refine)
    return _crests_from_maxima(z, mi, mv)


def _crests_from_maxima(z: NDArray[np.float64], mi: NDArray[np.intp],
                        mv: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`crests` of ``z`` given its maxima (indices ``mi``, values ``mv``)."""
    pos = z >= 0
    up = np.flatnonzero(~pos[:-1] & pos[1:]) + 1
    down = np.flatnonzero(pos[:-1] & ~pos[1:]) + 1
    return crests_between(up, down, mi, mv)


def crests_between(up: NDArray[np.intp], down: NDArray[np.intp], mi: NDArray[np.intp],
                   mv: NDArray[np.float64]) -> NDArray[np.float64]:
    """Highest maximum of every complete run ``[up, down)`` that holds one (the crests).

    ``up``, ``down``: indices of the zero up- and down-crossings; ``mi``, ``mv``:
    indices and values of the maxima, ascending.
    """
    if up.size == 0 or down.size == 0:
        return np.empty(0)
    down = down[down > up[0]]
    n = min(up.size, down.size)
    up, down = up[:n], down[:n]
    if n == 0 or mi.size == 0:
        return np.empty(0)
    start = np.searchsorted(mi, up, side="left")
    stop = np.searchsorted(mi, down, side="left")
    ok = stop > start
    start, stop = start[ok], stop[ok]
    if start.size == 0:
        return np.empty(0)
    idx = np.empty(2 * start.size, dtype=np.intp)
    idx[0::2] = start
    idx[1::2] = stop
    return np.maximum.reduceat(np.append(mv, -np.inf), idx)[0::2]


def skewness_kurtosis(zeta: ArrayLike) -> tuple[float, float]:
    """Sample skewness ``λ₃ = m₃/m₂^{3/2}`` and kurtosis ``λ₄ = m₄/m₂²`` (central moments)."""
    z = _as_record(zeta)
    d = z - z.mean()
    d2 = d * d
    m2 = d2.mean()
    return float(np.dot(d2, d) / z.size / m2**1.5), float(np.dot(d2, d2) / z.size / m2**2)


def exceedance(values: ArrayLike, thresholds: ArrayLike) -> NDArray[np.float64]:
    """Empirical exceedance probability ``P(X > x)`` at each threshold ``x``."""
    v = np.sort(np.asarray(values, dtype=float))
    x = np.asarray(thresholds, dtype=float)
    if v.size == 0:
        return np.full(x.shape, np.nan)
    return (v.size - np.searchsorted(v, x, side="right")) / v.size


def rogue_probability(
    n_exceed: int, n_total: int, alpha: float = 0.05, method: str = "wilson"
) -> tuple[float, float, float]:
    """Proportion with a binomial confidence interval.

    Parameters
    ----------
    n_exceed : int
        Number of crests above the threshold.
    n_total : int
        Number of crests.
    alpha : float
        ``1 − confidence``.
    method : str
        Any method of ``statsmodels.stats.proportion.proportion_confint``;
        ``"wilson"`` (default) or ``"beta"`` (Clopper-Pearson).

    Returns
    -------
    p, low, high : float
    """
    from statsmodels.stats.proportion import proportion_confint

    if n_total <= 0:
        return float("nan"), float("nan"), float("nan")
    lo, hi = proportion_confint(int(n_exceed), int(n_total), alpha=alpha, method=method)
    # a probability's bounds lie in [0, 1]; statsmodels' Wilson bound of 0 exceedances is
    # zero to round-off, of either sign depending on the release
    return n_exceed / n_total, float(np.clip(lo, 0.0, 1.0)), float(np.clip(hi, 0.0, 1.0))


@dataclass
class Histogram:
    """Counts of values in fixed bins (constant memory).

    Attributes
    ----------
    edges : ndarray, shape (nb + 1,)
        Bin edges (increasing).
    counts : ndarray of int, shape (nb,)
    below, above : int
        Values below the first or at/above the last edge.
    """

    edges: NDArray[np.float64]
    counts: NDArray[np.int64] = field(default=None)  # type: ignore[assignment]
    below: int = 0
    above: int = 0

    def __post_init__(self) -> None:
        self.edges = np.asarray(self.edges, dtype=float)
        if self.counts is None:
            self.counts = np.zeros(self.edges.size - 1, dtype=np.int64)
        e = self.edges
        width = (e[-1] - e[0]) / (e.size - 1)
        self._uniform = bool(e.size > 1 and np.max(np.abs(np.diff(e) - width)) <= 1e-9 * width)

    def add(self, values: ArrayLike) -> None:
        """Count ``values`` (bins closed on the left, the last also on the right).

        Equal-width bins (to 1e-9 of the width) are counted in one compiled
        pass (:func:`estuarywaves.seas.histograms.count_uniform`), others by
        :func:`numpy.histogram`; both put every value in the same bin.
        """
        v = np.ascontiguousarray(values, dtype=float).ravel()
        e = self.edges
        if self._uniform and self.counts.dtype == np.int64:
            from estuarywaves.seas.histograms import count_uniform

            below, above = count_uniform(v, e, self.counts)
            self.below += int(below)
            self.above += int(above)
            return
        c, _ = np.histogram(v, e)
        self.counts += c
        self.below += int(np.count_nonzero(v < e[0]))
        self.above += int(np.count_nonzero(v > e[-1]))

    def merge(self, other: Histogram) -> None:
        self.counts += other.counts
        self.below += other.below
        self.above += other.above

    @property
    def total(self) -> int:
        return int(self.counts.sum()) + self.below + self.above

    @property
    def centres(self) -> NDArray[np.float64]:
        return 0.5 * (self.edges[1:] + self.edges[:-1])

    def density(self) -> NDArray[np.float64]:
        """Probability density per bin (normalised by all values, including out of range)."""
        n = self.total
        return self.counts / (max(n, 1) * np.diff(self.edges))

    def exceedance(self) -> NDArray[np.float64]:
        """``P(X > edge)`` at every edge, shape (nb + 1,) (exact up to values on edges)."""
        n = self.total
        above_edge = np.concatenate([np.cumsum(self.counts[::-1])[::-1], [0]]) + self.above
        return above_edge / max(n, 1)


@dataclass
class MomentAccumulator:
    """Pooled moments with between-record standard errors.

    ``add`` takes the power sums of one record; skewness and kurtosis are
    computed from the pooled sums, their standard errors from the spread of
    the per-record values (Welford's algorithm over records).
    """

    n: int = 0
    sums: NDArray[np.float64] = field(default_factory=lambda: np.zeros(4))
    records: int = 0
    _mean: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    _m2: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))

    def add(self, n: int, sums: ArrayLike, skew_kurt: ArrayLike) -> None:
        self.n += int(n)
        self.sums += np.asarray(sums, dtype=float)
        x = np.asarray(skew_kurt, dtype=float)
        self.records += 1
        delta = x - self._mean
        self._mean += delta / self.records
        self._m2 += delta * (x - self._mean)

    def result_spread(self) -> NDArray[np.float64]:
        """Standard errors of the mean per-record ``(skewness, kurtosis)``: ``std_r / sqrt(R)``."""
        if self.records > 1:
            return np.sqrt(self._m2 / (self.records - 1) / self.records)
        return np.full(2, np.nan)

    def result(self) -> dict[str, float]:
        """Mean, standard deviation, skewness, kurtosis (non-excess) and their SEs."""
        if self.n == 0:
            return {}
        s1, s2, s3, s4 = self.sums / self.n
        mu = s1
        c2 = s2 - mu**2
        c3 = s3 - 3 * mu * s2 + 2 * mu**3
        c4 = s4 - 4 * mu * s3 + 6 * mu**2 * s2 - 3 * mu**4
        se = self.result_spread()
        return {
            "mean": float(mu),
            "std": float(np.sqrt(c2)),
            "skewness": float(c3 / c2**1.5),
            "kurtosis": float(c4 / c2**2),
            "skewness_se": float(se[0]),
            "kurtosis_se": float(se[1]),
            "records": self.records,
            "samples": self.n,
        }


class LargestAmongN:
    """Streaming estimate of the mean largest maximum among ``N`` consecutive waves.

    Parameters
    ----------
    n_values : array_like of int
        The ``N`` (each <= ``segment_length``).
    segment_length : int
        Maxima per segment.
    seed : int
        Seed of the window positions.
    windows_per_segment : int
        Random windows per segment and ``N`` (the paper: 1).
    """

    def __init__(
        self, n_values: ArrayLike, segment_length: int, seed: int = 0, windows_per_segment: int = 1
    ) -> None:
        self.n_values = np.asarray(n_values, dtype=int)
        self.segment_length = int(segment_length)
        if np.any(self.n_values < 1) or np.any(self.n_values > self.segment_length):
            raise ValueError(
                f"LargestAmongN: every N must be in [1, segment_length={self.segment_length}]"
            )
        self.windows = int(windows_per_segment)
        self._rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(2**31,)))
        self._pending: list[NDArray[np.float64]] = []
        self._n_pending = 0
        self.segments = 0
        self._sum = np.zeros(self.n_values.size)
        self._sumsq = np.zeros(self.n_values.size)

    def add(self, maxima_values: ArrayLike) -> None:
        """Append the maxima of the next record (in order)."""
        values = np.asarray(maxima_values, dtype=float).ravel()
        self._pending.append(values)
        self._n_pending += values.size
        L = self.segment_length
        if self._n_pending < L:
            return
        buf = np.concatenate(self._pending)
        n_full = buf.size // L
        for s in range(n_full):
            seg = buf[s * L : (s + 1) * L]
            for j, n in enumerate(self.n_values.tolist()):
                starts = self._rng.integers(0, L - n + 1, self.windows)
                if self.windows == 1:
                    # the mean of one value is that value: no arrays for the paper's case
                    a = int(starts[0])
                    best = float(seg[a : a + n].max())
                else:
                    best = np.array([seg[a : a + n].max() for a in starts]).mean()
                self._sum[j] += best
                self._sumsq[j] += best**2
            self.segments += 1
        rest = buf[n_full * L :].copy()
        self._pending = [rest]
        self._n_pending = rest.size

    def result(self) -> dict[str, NDArray[np.float64]]:
        """``n``, ``mean`` and its standard error ``se`` over segments, per ``N``."""
        s = max(self.segments, 1)
        mean = self._sum / s
        var = (self._sumsq / s - mean**2) * s / max(s - 1, 1)
        return {
            "n": self.n_values.copy(),
            "mean": mean if self.segments else np.full(mean.shape, np.nan),
            "se": np.sqrt(np.maximum(var, 0.0) / s)
            if self.segments > 1
            else np.full(mean.shape, np.nan),
            "segments": np.array(self.segments),
        }


def largest_crest_among_n(
    maxima_values: ArrayLike,
    n_values: ArrayLike,
    n_segments: int = 160,
    seed: int = 0,
    windows_per_segment: int = 1,
) -> dict[str, NDArray[np.float64]]:
    """The paper's largest-crest procedure on one long sequence of maxima.

    The sequence is cut into ``n_segments`` equal segments; see
    :class:`LargestAmongN`.  Values keep the units of ``maxima_values``.
    """
    v = np.asarray(maxima_values, dtype=float)
    acc = LargestAmongN(n_values, v.size // int(n_segments), seed, windows_per_segment)
    acc.add(v)
    return acc.result()


@dataclass
class RecordSummary:
    """Everything the ensemble statistics need from one record (small)."""

    n: int
    sums: NDArray[np.float64]
    skew_kurt: NDArray[np.float64]
    elevation_counts: Histogram
    maxima_counts: Histogram
    crest_counts: Histogram
    n_crests: int
    n_rogue: int
    maxima: NDArray[np.float64]
    crest_values: NDArray[np.float64] | None = None


def summarise_record(
    zeta: ArrayLike,
    sigma: float,
    hs: float,
    elevation_edges: ArrayLike,
    maxima_edges: ArrayLike,
    crest_edges: ArrayLike,
) -> RecordSummary:
    """Summarise one record.

    Elevations and maxima are binned in units of ``sigma``, crests in units
    of ``hs``; the maxima sequence is kept in units of ``sigma``.  With
    equal-width elevation bins the record is read in one compiled pass
    (:func:`estuarywaves.seas.histograms.record_pass`: the same counts, maxima
    and crests; the power sums within round-off of numpy's).
    """
    hist_e = Histogram(np.asarray(elevation_edges, dtype=float))
    z = np.asarray(zeta, dtype=float)
    if z.ndim == 1 and z.size >= 3 and hist_e._uniform and z.flags.c_contiguous:
        # one compiled pass (equal-width elevation bins)
        from estuarywaves.seas.histograms import record_pass

        sums = np.zeros(4)
        half = z.size // 2 + 1
        mi_all, mv_all, c_all = np.empty(half, dtype=np.intp), np.empty(half), np.empty(half)
        below, above, n_max, n_crest, finite = record_pass(
            z, float(sigma), hist_e.edges, hist_e.counts, sums, mi_all, mv_all, c_all)
        if not finite:
            _as_record(z)
        hist_e.below += int(below)
        hist_e.above += int(above)
        mv, c = mv_all[:n_max], c_all[:n_crest]
    else:
        z = _as_record(zeta)
        zn = z / sigma
        mi, mv = maxima(z)
        c = _crests_from_maxima(z, mi, mv)
        z2 = zn * zn
        # einsum, not BLAS dot: BLAS threads would oversubscribe the cores of parallel workers
        sums = np.array(
            [zn.sum(), z2.sum(), np.einsum("i,i->", z2, zn), np.einsum("i,i->", z2, z2)]
        )
        hist_e.add(zn)
    mom = MomentAccumulator()
    mom.add(z.size, sums, np.zeros(2))
    r = mom.result()
    hist_m = Histogram(np.asarray(maxima_edges, dtype=float))
    hist_m.add(mv / sigma)
    hist_c = Histogram(np.asarray(crest_edges, dtype=float))
    hist_c.add(c / hs)
    return RecordSummary(
        n=z.size,
        sums=sums,
        skew_kurt=np.array([r["skewness"], r["kurtosis"]]),
        elevation_counts=hist_e,
        maxima_counts=hist_m,
        crest_counts=hist_c,
        n_crests=int(c.size),
        n_rogue=int(np.sum(c > ROGUE_THRESHOLD * hs)),
        maxima=mv / sigma,
        crest_values=c / sigma,
    )


@dataclass
class SeriesResult:
    """Ensemble statistics of one kind of elevation (linear or second-order)."""

    moments: dict[str, float]
    elevation: Histogram
    maxima: Histogram
    crests: Histogram
    n_crests: int
    n_rogue: int
    rogue: tuple[float, float, float]
    largest: dict[str, NDArray[np.float64]] | None
    largest_crests: dict[str, NDArray[np.float64]] | None = None


class SeriesStatistics:
    """Accumulates :class:`RecordSummary` objects in order (constant memory).

    Parameters
    ----------
    elevation_edges, maxima_edges : array_like
        Bin edges in units of ``σ``.
    crest_edges : array_like
        Bin edges in units of ``Hs``.
    largest : LargestAmongN, optional
        Largest-among-N accumulator fed with each record's maxima (units of ``σ``).
    alpha, ci_method : float, str
        Confidence level and method of the rogue-probability interval.
    largest_crests : LargestAmongN, optional
        The same, fed with each record's zero-crossing crests (units of ``σ``).
    """

    def __init__(
        self,
        elevation_edges: ArrayLike,
        maxima_edges: ArrayLike,
        crest_edges: ArrayLike,
        largest: LargestAmongN | None = None,
        alpha: float = 0.05,
        ci_method: str = "wilson",
        largest_crests: LargestAmongN | None = None,
    ) -> None:
        self.elevation = Histogram(np.asarray(elevation_edges, dtype=float))
        self.maxima = Histogram(np.asarray(maxima_edges, dtype=float))
        self.crests = Histogram(np.asarray(crest_edges, dtype=float))
        self.moments = MomentAccumulator()
        self.largest = largest
        self.largest_crests = largest_crests
        self.n_crests = 0
        self.n_rogue = 0
        self.alpha = alpha
        self.ci_method = ci_method

    def add(self, summary: RecordSummary) -> None:
        self.moments.add(summary.n, summary.sums, summary.skew_kurt)
        self.elevation.merge(summary.elevation_counts)
        self.maxima.merge(summary.maxima_counts)
        self.crests.merge(summary.crest_counts)
        self.n_crests += summary.n_crests
        self.n_rogue += summary.n_rogue
        if self.largest is not None:
            self.largest.add(summary.maxima)
        if self.largest_crests is not None and summary.crest_values is not None:
            self.largest_crests.add(summary.crest_values)

    def result(self) -> SeriesResult:
        return SeriesResult(
            moments=self.moments.result(),
            elevation=self.elevation,
            maxima=self.maxima,
            crests=self.crests,
            n_crests=self.n_crests,
            n_rogue=self.n_rogue,
            rogue=rogue_probability(self.n_rogue, self.n_crests, self.alpha, self.ci_method),
            largest=None if self.largest is None else self.largest.result(),
            largest_crests=None if self.largest_crests is None else self.largest_crests.result(),
        )
