"""Run independent tasks in order: in this process, on local worker processes, or on dask.

Each task is a pure function of its payload (every random number comes from a
seed in the payload), so the results do not depend on where or in which order
the tasks run; they are returned in payload order.

* ``workers == 1`` and no scheduler: a plain loop in this process;
* ``workers > 1``: ``workers`` forked processes (:class:`LocalPool`; a local
  ``dask.distributed`` cluster where ``fork`` does not exist), closed afterwards;
* ``scheduler="tcp://host:port"``: an existing dask cluster;
* ``client=``: a client from :func:`cluster`, shared by several calls.

Short tasks are sent in batches (``batch_size``), about eight per worker.
"""

from __future__ import annotations

import concurrent.futures
import logging
import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from estuarywaves.runtime.progress import ProgressBar
from estuarywaves.runtime.threads import single_threaded, single_threaded_process

__all__ = ["map_tasks", "cluster", "LocalPool"]


#: Batches per worker of :func:`map_tasks` by default: dask tasks cost milliseconds to
#: schedule, a local pool's a fraction of one, so that it can take smaller batches and
#: even out tasks of unequal length (the fits) better.
_DASK_BATCHES = 8
_LOCAL_BATCHES = 32


@dataclass(frozen=True)
class _Batch:
    """A function and the payloads it runs on, as one task.

    An object, not a ``(func, payloads)`` tuple: dask before 2024.11 reads a
    tuple that starts with a callable as a task of its own and would call
    ``func(payloads)``.
    """

    func: Callable[[Any], Any]
    payloads: list[Any]


def _run_batch(batch: _Batch) -> list[Any]:
    return [batch.func(p) for p in batch.payloads]


def _run_batch_on_one_thread(batch: _Batch) -> list[Any]:
    """A batch on a dask worker: its solvers and BLAS on one thread, as in a local pool."""
    with single_threaded():
        return _run_batch(batch)


class LocalPool:
    """Forked worker processes on this machine (they inherit the imported modules).

    Starting one costs milliseconds, against seconds for a local dask cluster
    whose workers import numpy, scipy and this package afresh.  Each process's
    compiled solvers and BLAS use one thread
    (:func:`estuarywaves.runtime.threads.single_threaded_process`): the processes share
    the cores.
    """

    def __init__(self, workers: int) -> None:
        ctx = multiprocessing.get_context("fork")
        self.workers = int(workers)
        self.executor = ProcessPoolExecutor(self.workers, mp_context=ctx,
                                            initializer=single_threaded_process)

    def close(self) -> None:
        self.executor.shutdown(wait=True, cancel_futures=True)


@contextmanager
def cluster(workers: int = 1, scheduler: str = "") -> Iterator[Any]:
    """Workers to share between several :func:`map_tasks` calls (None for one worker).

    ``scheduler``: a dask client of that existing cluster.  Otherwise, for
    ``workers > 1``: a :class:`LocalPool` of forked processes where ``fork``
    exists, else a local dask cluster.  A campaign starts one and uses it for
    all its steps.
    """
    if not scheduler and int(workers) <= 1:
        yield None
        return
    if not scheduler and "fork" in multiprocessing.get_all_start_methods():
        pool = LocalPool(int(workers))
        try:
            yield pool
        finally:
            pool.close()
        return
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as exc:  # pragma: no cover - dask is a dependency
        raise ImportError(
            "running on several workers needs dask.distributed: pip install 'dask[distributed]'"
        ) from exc
    local = None
    if scheduler:
        client = Client(scheduler, timeout="10s")
    else:  # pragma: no cover - platforms without fork
        local = LocalCluster(
            n_workers=int(workers),
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            # the cluster's own shutdown chatter is not the user's business; task errors
            # still reach the caller through the futures
            silence_logs=logging.CRITICAL,
        )
        client = Client(local)
    try:
        yield client
    finally:
        client.close()
        if local is not None:
            local.close()


def map_tasks(
    func: Callable[[Any], Any],
    payloads: Sequence[Any],
    *,
    workers: int = 1,
    scheduler: str = "",
    label: str = "tasks",
    progress: bool = True,
    client: Any = None,
    batch_size: int | None = None,
) -> list[Any]:
    """``[func(p) for p in payloads]``, possibly on dask; results in payload order.

    Parameters
    ----------
    func : callable
        A module-level function (it is sent to the workers).
    payloads : sequence
        One picklable payload per task.
    workers : int
        1: run here; more: that many local worker processes.
    scheduler : str
        Address of an existing dask scheduler (overrides ``workers``).
    label : str
        Progress-bar label.
    progress : bool
        Show a progress bar on stderr.
    client : LocalPool or dask.distributed.Client, optional
        Use these workers (from :func:`cluster`) instead of starting new ones.
    batch_size : int, optional
        Payloads per task.  Default: enough for about 8 tasks per dask worker
        (short tasks cost more in scheduling than in computing) or 32 per
        local-pool worker.  The results do not depend on it.
    """
    payloads = list(payloads)
    bar = ProgressBar(label, progress, unit="task", total=len(payloads))
    if not payloads:
        return []
    if client is None and not scheduler and int(workers) <= 1:
        out = []
        try:
            for p in payloads:
                out.append(func(p))
                bar.update()
        finally:
            bar.close()
        return out
    try:
        if client is None:
            with cluster(workers, scheduler) as own:
                return _map_on(own, func, payloads, bar, batch_size)
        return _map_on(client, func, payloads, bar, batch_size)
    finally:
        bar.close()


def _map_on(client: Any, func: Callable[[Any], Any], payloads: list[Any], bar: ProgressBar,
            batch_size: int | None) -> list[Any]:
    if isinstance(client, LocalPool):
        n_workers = client.workers
        per_worker = _LOCAL_BATCHES
    else:
        n_workers = max(1, len(client.scheduler_info().get("workers", {})))
        per_worker = _DASK_BATCHES
    size = batch_size or max(1, -(-len(payloads) // (per_worker * n_workers)))
    batches = [payloads[i : i + size] for i in range(0, len(payloads), size)]
    results: list[Any] = [None] * len(batches)
    if isinstance(client, LocalPool):
        futures = {client.executor.submit(_run_batch, _Batch(func, b)): i
                   for i, b in enumerate(batches)}
        for fut in concurrent.futures.as_completed(futures):
            i = futures[fut]
            results[i] = fut.result()
            bar.update(len(batches[i]))
        return [r for batch in results for r in batch]
    from dask.distributed import as_completed

    dfutures = client.map(_run_batch_on_one_thread, [_Batch(func, b) for b in batches], pure=False)
    index = {f.key: i for i, f in enumerate(dfutures)}
    for fut in as_completed(dfutures):
        i = index[fut.key]
        results[i] = fut.result()
        bar.update(len(batches[i]))
    return [r for batch in results for r in batch]
