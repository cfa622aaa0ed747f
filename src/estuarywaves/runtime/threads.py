"""How many threads the compiled solvers and the linear algebra use.

The compiled kernel solves (:func:`estuarywaves.physics.second_order.kernels`,
:func:`estuarywaves.physics.second_order.directional_kernels`) run blocks of pairs in
threads.  Given no ``workers``, they use :data:`solver_threads` if it is set,
else every core this process may use.  Work that runs in several processes
(the campaign's workers) runs each of them on one thread
(:func:`single_threaded`, :func:`single_threaded_process`: the solvers and, by
``threadpoolctl``, the BLAS library), so that its processes, not threads inside
each of them, share the cores.  The kernels never depend on the solvers'
thread count.
"""

from __future__ import annotations

import contextvars
import os
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["available_cores", "single_threaded", "single_threaded_process", "solver_threads",
           "thread_count"]

#: Threads of a compiled solve when the call names none (None: :func:`available_cores`).
solver_threads: contextvars.ContextVar[int | None] = contextvars.ContextVar(
    "solver_threads", default=None
)


def available_cores() -> int:
    """Number of local cores available to this process."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - platforms without affinity
        return max(1, os.cpu_count() or 1)


def thread_count(workers: int | None) -> int:
    """Threads of a solve: ``workers``, else :data:`solver_threads`, else the available cores."""
    if workers is None:
        return solver_threads.get() or available_cores()
    if int(workers) != workers or workers < 1:
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    return int(workers)


@contextmanager
def single_threaded() -> Iterator[None]:
    """For the duration: the compiled solvers and the BLAS library of this process on one thread."""
    from threadpoolctl import threadpool_limits

    token = solver_threads.set(1)
    try:
        with threadpool_limits(limits=1):
            yield
    finally:
        solver_threads.reset(token)


def single_threaded_process() -> None:
    """Initialiser of a pooled worker process: its solvers and BLAS on one thread from now on."""
    from threadpoolctl import threadpool_limits

    solver_threads.set(1)
    threadpool_limits(limits=1)
