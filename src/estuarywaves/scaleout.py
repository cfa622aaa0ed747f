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

import sys
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["map_tasks", "Progress"]


class Progress:
    """Progress on stderr: a redrawn bar on a terminal, a line per 10 % otherwise."""

    def __init__(self, total: int, label: str, enabled: bool = True) -> None:
        self.total = max(int(total), 0)
        self.label = label
        self.done = 0
        self.enabled = enabled and self.total > 0
        self.tty = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self._last_decile = -1
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        frac = self.done / self.total
        if self.tty:
            width = 30
            bar = "#" * int(round(width * frac))
            sys.stderr.write(f"\r{self.label}: [{bar:<{width}}] {self.done}/{self.total}")
            if self.done >= self.total:
                sys.stderr.write("\n")
        else:
            decile = int(10 * frac)
            if decile == self._last_decile:
                return
            self._last_decile = decile
            sys.stderr.write(f"{self.label}: {self.done}/{self.total}\n")
        sys.stderr.flush()

    def update(self, n: int = 1) -> None:
        self.done = min(self.total, self.done + n)
        self._draw()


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
        for p in payloads:
            out.append(func(p))
            bar.update()
        return out
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as exc:  # pragma: no cover - dask is a dependency
        raise ImportError(
            "running on several workers needs dask.distributed: pip install 'dask[distributed]'"
        ) from exc
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(
            n_workers=int(workers),
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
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
        client.close()
        if cluster is not None:
            cluster.close()
