"""Ensembles of random realisations with streamed statistics.

Realisation ``r`` is generated from ``SeedSequence(seed, spawn_key=(r,))``
(:func:`estuarywaves.seas.random_sea.random_components`), summarised where it is
computed (:func:`estuarywaves.seas.record_statistics.summarise_record`) and the small
summaries are reduced **in realisation order** in the calling process, so the
numbers are identical whatever the number of workers or the chunk size.
Memory is constant in the number of realisations: at most ``2 × workers``
chunks are in flight and only fixed-size accumulators are kept.  A record
longer than the synthesis block (``time_block``) is synthesised and
summarised one time block at a time (:class:`~estuarywaves.seas.block_summary.BlockSummary`),
so that only the maxima and crossings of the whole record are kept, not the
record itself.
"""

from __future__ import annotations

import contextvars
import multiprocessing
import time
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from estuarywaves.runtime.threads import available_cores
from estuarywaves.seas import record_statistics
from estuarywaves.seas.block_summary import BlockSummary
from estuarywaves.seas.random_sea import SeaState, check_sampling, random_components, time_axis
from estuarywaves.seas.synthesis import NUFFT_TOLERANCE, Synthesizer

__all__ = [
    "StatisticsOptions",
    "EnsembleResult",
    "run_ensemble",
    "default_workers",
    "default_progress",
]

#: ``progress(done, total)`` used by :func:`run_ensemble` when it is given none
#: (the command line sets a progress bar here for the duration of a command).
default_progress: contextvars.ContextVar[Callable[[int, int], None] | None] = (
    contextvars.ContextVar("default_progress", default=None)
)


def default_workers() -> int:
    """Number of local cores available to this process (``threads.available_cores``)."""
    return available_cores()


@dataclass(frozen=True)
class StatisticsOptions:
    """Bins and settings of the ensemble statistics.

    Attributes
    ----------
    elevation_edges, maxima_edges : sequence of float
        Histogram edges in units of ``σ = sqrt(m₀)``.
    crest_edges : sequence of float
        Histogram edges of crest height in units of ``Hs`` (exceedance is exact at the edges).
    largest_n : sequence of int
        The ``N`` of the largest-crest-among-N estimate.
    n_segments : int
        Target number of segments of the largest-crest procedure (the paper: 160);
        the segment length in maxima is set from the expected number of linear
        maxima, ``R · T · sqrt(m₄/m₂)/(2π)``, and shared by both series; that of
        the zero-crossing variant from the expected number of linear zero
        up-crossings, ``R · T · sqrt(m₂/m₀)/(2π)``.
    windows_per_segment : int
        Random windows per segment and ``N`` (the paper: 1).
    alpha, ci_method : float, str
        Rogue-probability confidence interval (see :func:`record_statistics.rogue_probability`).
    """

    elevation_edges: Sequence[float] = field(
        default_factory=lambda: tuple(np.linspace(-6.0, 6.0, 241))
    )
    maxima_edges: Sequence[float] = field(
        default_factory=lambda: tuple(np.linspace(-4.0, 6.0, 201))
    )
    crest_edges: Sequence[float] = field(default_factory=lambda: tuple(np.linspace(0.0, 2.0, 801)))
    largest_n: Sequence[int] = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
    n_segments: int = 160
    windows_per_segment: int = 1
    alpha: float = 0.05
    ci_method: str = "wilson"


@dataclass
class EnsembleResult:
    """Statistics of an ensemble.

    Attributes
    ----------
    linear : record_statistics.SeriesResult
        Of ``ζ₁``.
    nonlinear : record_statistics.SeriesResult or None
        Of ``ζ₁ + ζ₂`` (None for a linear-only run).
    n_realisations, duration, dt, seed : as run
    segment_length : int
        Maxima per segment of the largest-crest procedure.
    elapsed : float
        Wall time, s.
    paired_skewness : dict or None
        ``difference``: skewness of ``ζ₁ + ζ₂`` minus that of ``ζ₁`` (pooled
        estimates); ``se``: its standard error from the spread of the
        per-record differences over records.  The linear record has skewness
        0 in expectation, so the difference estimates the second-order
        skewness, with the sampling noise of ``ζ₁``'s third moment, common to
        both records, removed.  None for a linear-only run.
    nufft_tolerance : (float, float)
        Tolerance the linear and the second-order transforms were made with
        (:attr:`estuarywaves.seas.synthesis.Synthesizer.tolerance`): the requested
        one, or the installed FINUFFT's floor above it.
    """

    linear: record_statistics.SeriesResult
    nonlinear: record_statistics.SeriesResult | None
    n_realisations: int
    duration: float
    dt: float
    seed: int
    segment_length: int
    elapsed: float
    workers: int
    paired_skewness: dict[str, float] | None = None
    nufft_tolerance: tuple[float, float] = (NUFFT_TOLERANCE, NUFFT_TOLERANCE)


_STATE: dict = {}


def _init_worker(
    sea: SeaState,
    t: NDArray,
    seed: int,
    random_amplitudes: bool,
    opts: StatisticsOptions,
    linear_only: bool,
    time_block: int | None = None,
) -> None:
    _STATE.clear()
    _STATE.update(
        sea=sea,
        seed=seed,
        random_amplitudes=random_amplitudes,
        opts=opts,
        linear_only=linear_only,
        synth=Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus, block=time_block),
    )


def _summarise(
    z: NDArray, sea: SeaState, opts: StatisticsOptions
) -> record_statistics.RecordSummary:
    return record_statistics.summarise_record(
        z, sea.sigma, sea.hs, opts.elevation_edges, opts.maxima_edges, opts.crest_edges
    )


def _summarise_blocks(synth: Synthesizer, a: NDArray, th: NDArray, sea: SeaState,
                      opts: StatisticsOptions, linear_only: bool):
    """Summaries of ``ζ₁`` and ``ζ₁ + ζ₂`` from the record's time blocks, one block alive."""
    edges = (opts.elevation_edges, opts.maxima_edges, opts.crest_edges)
    lin = BlockSummary(sea.sigma, sea.hs, *edges)
    nl = None if linear_only else BlockSummary(sea.sigma, sea.hs, *edges)
    for _, z1, z2 in synth.iter_blocks(a, th, linear_only=linear_only):
        lin.add(z1)
        if nl is not None:
            nl.add(z1 + z2)
    return lin.result(), None if nl is None else nl.result()


def _run_chunk(indices: range) -> list:
    sea, opts, synth = _STATE["sea"], _STATE["opts"], _STATE["synth"]
    out = []
    for r in indices:
        a, th = random_components(sea, _STATE["seed"], r, _STATE["random_amplitudes"])
        if synth.blocked:
            s1, s2 = _summarise_blocks(synth, a, th, sea, opts, _STATE["linear_only"])
        else:
            s2 = None
            if _STATE["linear_only"]:
                z1 = synth.linear(a, th)
            else:
                z1, z2 = synth(a, th)
                s2 = _summarise(z1 + z2, sea, opts)
            s1 = _summarise(z1, sea, opts)
        out.append((r, s1, s2))
    return out, synth.tolerance


def _segment_layout(
    sea: SeaState, n_real: int, duration: float, opts: StatisticsOptions
) -> tuple[tuple[list[int], int], tuple[list[int], int]]:
    """Segment lengths of the largest-among-N statistics of maxima and of crests.

    The expected count of maxima is ``R T sqrt(m₄/m₂)/(2π)`` and of crests
    ``R T sqrt(m₂/m₀)/(2π)`` over ``R`` records of length ``T``; each is cut into
    ``opts.n_segments`` segments, and only the ``N`` of ``opts.largest_n`` that
    fit in a segment are kept.

    Parameters
    ----------
    sea : SeaState
        The sea state; its spectral moments set the expected counts.
    n_real : int
        Number of records ``R``.
    duration : float
        Record length ``T``, s.
    opts : StatisticsOptions
        Segments and the ``N`` asked for.

    Returns
    -------
    maxima, crests : tuple of (list of int, int)
        ``(N values, segment length)`` for maxima and for crests.
    """
    p = sea.params
    expected_maxima = n_real * duration * np.sqrt(p.m4 / p.m2) / (2.0 * np.pi)
    seg_len = max(1, int(expected_maxima / opts.n_segments))
    n_values = [n for n in opts.largest_n if n <= seg_len]
    expected_crests = n_real * duration * np.sqrt(p.m2 / p.m0) / (2.0 * np.pi)
    seg_len_c = max(1, int(expected_crests / opts.n_segments))
    n_values_c = [n for n in opts.largest_n if n <= seg_len_c]
    return (n_values, seg_len), (n_values_c, seg_len_c)


def _new_series(
    opts: StatisticsOptions,
    seed: int,
    maxima: tuple[list[int], int],
    crests: tuple[list[int], int],
) -> record_statistics.SeriesStatistics:
    """An empty streaming summary of records, with the options' bins and largest-crest layout.

    Parameters
    ----------
    opts : StatisticsOptions
        Bins, interval level and method, windows per segment.
    seed : int
        Seed of the largest-among-N windows.
    maxima, crests : tuple of (list of int, int)
        ``(N values, segment length)`` from :func:`_segment_layout`; no
        largest-among-N statistic when the list is empty.

    Returns
    -------
    SeriesStatistics
    """
    n_values, seg_len = maxima
    n_values_c, seg_len_c = crests
    largest = (
        record_statistics.LargestAmongN(n_values, seg_len, seed, opts.windows_per_segment)
        if n_values
        else None
    )
    largest_c = (
        record_statistics.LargestAmongN(n_values_c, seg_len_c, seed, opts.windows_per_segment)
        if n_values_c
        else None
    )
    return record_statistics.SeriesStatistics(
        opts.elevation_edges,
        opts.maxima_edges,
        opts.crest_edges,
        largest,
        opts.alpha,
        opts.ci_method,
        largest_crests=largest_c,
    )


class _Reduction:
    """Adds each chunk's record summaries to the ensemble's streaming statistics.

    Parameters
    ----------
    lin, nl : SeriesStatistics or None
        Summaries of the linear and (unless linear only) second-order records.
    n_real : int
        Total number of records, passed to ``progress``.
    progress : callable or None
        Called as ``progress(done, total)`` after each chunk.

    Attributes
    ----------
    paired : MomentAccumulator
        Per-record skewness and kurtosis differences, second order minus linear.
    used : list of float
        Largest NUFFT tolerances reported by the chunks.
    done : int
        Records reduced so far.
    """

    def __init__(
        self,
        lin: record_statistics.SeriesStatistics,
        nl: record_statistics.SeriesStatistics | None,
        n_real: int,
        progress: Callable[[int, int], None] | None,
    ) -> None:
        self.lin, self.nl, self.n_real, self.progress = lin, nl, n_real, progress
        self.done = 0
        # per-record skewness differences (second minus linear)
        self.paired = record_statistics.MomentAccumulator()
        self.used = [0.0, 0.0]

    def __call__(self, chunk: tuple[list, tuple[float, float]]) -> None:
        results, tolerance = chunk
        self.used[:] = np.maximum(self.used, tolerance).tolist()
        for _, s1, s2 in results:
            self.lin.add(s1)
            if self.nl is not None:
                self.nl.add(s2)
                self.paired.add(0, np.zeros(4), s2.skew_kurt - s1.skew_kurt)
        self.done += len(results)
        if self.progress is not None:
            self.progress(self.done, self.n_real)


def _run_chunks(
    chunks: Iterator[range],
    initargs: tuple,
    workers: int,
    start_method: str | None,
    reduce: Callable[[tuple[list, tuple[float, float]]], None],
) -> None:
    """Run every chunk of realisations, in this process or a pool, reducing them in order.

    Parameters
    ----------
    chunks : iterator of range
        Realisation indices per task.
    initargs : tuple
        Arguments of :func:`_init_worker`.
    workers : int
        Processes; 1 runs in this process (and restores the worker state after).
    start_method : str or None
        ``multiprocessing`` start method (default ``"fork"`` where available).
    reduce : callable
        Called with each chunk's result, in the chunks' order; at most
        ``2 workers`` chunks are in flight.
    """
    if workers == 1:
        saved = dict(_STATE)
        try:
            _init_worker(*initargs)
            for ch in chunks:
                reduce(_run_chunk(ch))
        finally:
            _STATE.clear()
            _STATE.update(saved)
    else:
        method = start_method or (
            "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
        )
        ctx = multiprocessing.get_context(method)
        with ProcessPoolExecutor(
            workers, mp_context=ctx, initializer=_init_worker, initargs=initargs
        ) as ex:
            pending: deque = deque()
            it = iter(chunks)
            for ch in it:
                pending.append(ex.submit(_run_chunk, ch))
                if len(pending) >= 2 * workers:
                    break
            while pending:
                reduce(pending.popleft().result())
                nxt = next(it, None)
                if nxt is not None:
                    pending.append(ex.submit(_run_chunk, nxt))


def run_ensemble(
    sea: SeaState,
    n_realisations: int,
    duration: float,
    dt: float,
    seed: int = 0,
    *,
    workers: int | None = None,
    chunk_size: int = 8,
    random_amplitudes: bool = True,
    options: StatisticsOptions | None = None,
    linear_only: bool = False,
    progress: Callable[[int, int], None] | None = None,
    start_method: str | None = None,
    time_block: int | None = None,
) -> EnsembleResult:
    """Simulate ``n_realisations`` records of ``0 <= t <= duration`` and stream their statistics.

    Parameters
    ----------
    sea : SeaState
        Components and kernels (:func:`estuarywaves.seas.random_sea.sea_state`).
    n_realisations : int
        Number of independent records ``R``.
    duration, dt : float
        Record length and time step, s (checked by :func:`random_sea.check_sampling`).
    seed : int
        Ensemble seed; realisation ``r`` uses ``SeedSequence(seed, spawn_key=(r,))``.
    workers : int, optional
        Processes (default: all local cores); 1 runs in this process.
    chunk_size : int
        Realisations per task.
    random_amplitudes : bool
        Rayleigh amplitudes (default) or deterministic ``sqrt(2E_i)``.
    options : StatisticsOptions, optional
        Bins and largest-crest settings.
    linear_only : bool
        Skip the second-order part.
    progress : callable, optional
        Called as ``progress(done, total)`` after each chunk (default:
        :data:`default_progress`, if set).
    start_method : str, optional
        ``multiprocessing`` start method of the worker pool (default ``"fork"``
        where available; ``"spawn"``/``"forkserver"`` need the caller's script
        to be import-safe, ``if __name__ == "__main__":``).
    time_block : int, optional
        Samples per transform of a record's synthesis (default
        :data:`estuarywaves.seas.synthesis.TIME_BLOCK`): longer records are
        synthesised block by block, so that the transforms' memory is bounded
        by the block whatever the record length, and the record is summarised
        block by block without being held whole; the statistics agree with
        those of a one-transform synthesis within the NUFFT tolerance.

    Returns
    -------
    EnsembleResult

    Examples
    --------
    >>> import numpy as np
    >>> import estuarywaves as ew
    >>> omega = np.linspace(0.3, 4.0, 400)
    >>> sea = ew.sea_state(omega, ew.jonswap(omega, 0.28, 1.0), ew.uniform(), n_components=16,
    ...                    g=1.0)
    >>> result = ew.run_ensemble(sea, n_realisations=4, duration=500.0, dt=0.5, seed=1, workers=1)
    >>> result.n_realisations, result.linear.moments["records"], result.linear.moments["samples"]
    (4, 4, 4004)
    >>> round(result.linear.moments["std"], 3)  # of ζ₁/σ
    1.063
    """
    t_start = time.perf_counter()
    if progress is None:
        progress = default_progress.get()
    if int(n_realisations) < 1:
        raise ValueError(f"run_ensemble: n_realisations must be >= 1, got {n_realisations}")
    if int(chunk_size) < 1:
        raise ValueError(f"run_ensemble: chunk_size must be >= 1, got {chunk_size}")
    check_sampling(sea, duration, dt)
    opts = options or StatisticsOptions()
    t = time_axis(duration, dt)
    n_real = int(n_realisations)
    workers = default_workers() if workers is None else int(workers)
    workers = max(1, min(workers, -(-n_real // int(chunk_size))))

    maxima, crests = _segment_layout(sea, n_real, duration, opts)
    seg_len = maxima[1]
    lin = _new_series(opts, seed, maxima, crests)
    nl = None if linear_only else _new_series(opts, seed, maxima, crests)
    # a generator: the list of a hundred million chunks alone would fill the memory
    step = int(chunk_size)
    chunks = (range(s, min(s + step, n_real)) for s in range(0, n_real, step))
    initargs = (sea, t, int(seed), bool(random_amplitudes), opts, bool(linear_only), time_block)
    reduce = _Reduction(lin, nl, n_real, progress)
    paired, used = reduce.paired, reduce.used
    _run_chunks(chunks, initargs, workers, start_method, reduce)

    lin_res = lin.result()
    nl_res = None if nl is None else nl.result()
    paired_skewness = None
    if nl_res is not None:
        spread = paired.result_spread()
        paired_skewness = {
            "difference": nl_res.moments["skewness"] - lin_res.moments["skewness"],
            "se": spread[0],
        }
    return EnsembleResult(
        linear=lin_res,
        nonlinear=nl_res,
        n_realisations=n_real,
        duration=float(duration),
        dt=float(dt),
        seed=int(seed),
        segment_length=seg_len,
        elapsed=time.perf_counter() - t_start,
        workers=workers,
        paired_skewness=paired_skewness,
        nufft_tolerance=(used[0], used[1]),
    )
