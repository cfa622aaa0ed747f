"""Run independent tasks in order: in this process, or on dask.distributed.

Each task is a pure function of its payload (every random number comes from a
seed in the payload), so the results do not depend on where or in which order
the tasks run; they are returned in payload order.

* ``workers == 1`` and no scheduler: a plain loop in this process;
* ``workers > 1``: a local ``dask.distributed`` cluster of ``workers``
  single-threaded processes, closed afterwards;
* ``scheduler="tcp://host:port"``: an existing dask cluster.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["map_tasks", "Progress"]


class Progress:
    """Progress on stderr with the time left (a :mod:`tqdm` bar).

    On a terminal the bar is redrawn; otherwise it is written at most every
    30 s, so logs stay short.
    """

    def __init__(self, total: int, label: str, enabled: bool = True) -> None:
        from tqdm import tqdm

        self.total = max(int(total), 0)
        self.label = label
        self.enabled = enabled and self.total > 0
        tty = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self._bar = tqdm(
            total=self.total, desc=label, unit="task", file=sys.stderr, disable=not self.enabled,
            mininterval=0.5 if tty else 30.0, dynamic_ncols=tty, leave=True,
        )

    @property
    def done(self) -> int:
        """Tasks completed so far."""
        return int(self._bar.n)

    def update(self, n: int = 1) -> None:
        """Count ``n`` more finished tasks."""
        self._bar.update(min(n, self.total - self.done))
        if self.done >= self.total:
            self.close()

    def close(self) -> None:
        """End the bar (idempotent)."""
        self._bar.close()


def map_tasks(
    func: Callable[[Any], Any],
    payloads: Sequence[Any],
    *,
    workers: int = 1,
    scheduler: str = "",
    label: str = "tasks",
    progress: bool = True,
) -> list[Any]:
    """``[func(p) for p in payloads]``, possibly on dask; results in payload order.

    Parameters
    ----------
    func : callable
        A module-level function (it is sent to the workers).
    payloads : sequence
        One picklable payload per task.
    workers : int
        1: run here; more: a local dask cluster with that many processes.
    scheduler : str
        Address of an existing dask scheduler (overrides ``workers``).
    label : str
        Progress-bar label.
    progress : bool
        Show a progress bar on stderr.
    """
    payloads = list(payloads)
    bar = Progress(len(payloads), label, progress)
    if not payloads:
        return []
    if not scheduler and int(workers) <= 1:
        out = []
        try:
            for p in payloads:
                out.append(func(p))
                bar.update()
        finally:
            bar.close()
        return out
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as exc:  # pragma: no cover - dask is a dependency
        raise ImportError(
            "running on several workers needs dask.distributed: pip install 'dask[distributed]'"
        ) from exc
    cluster = None
    if scheduler:
        client = Client(scheduler, timeout="10s")
    else:
        cluster = LocalCluster(
            n_workers=int(workers),
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            # the cluster's own shutdown chatter (heartbeats to a closing scheduler) is not
            # the user's business; task errors still reach the caller through the futures
            silence_logs=logging.CRITICAL,
        )
        client = Client(cluster)
    try:
        futures = client.map(func, payloads, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        results: list[Any] = [None] * len(payloads)
        for fut in as_completed(futures):
            results[index[fut.key]] = fut.result()
            bar.update()
        return results
    finally:
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
