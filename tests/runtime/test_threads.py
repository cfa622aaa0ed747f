"""Threads of the compiled solvers: the default, the setting of pooled processes and campaigns."""

from __future__ import annotations

import pytest

from estuarywaves.campaign import pipeline
from estuarywaves.runtime import scaleout, threads


def _solver_threads(_):
    return threads.thread_count(None)


def _blas_threads():
    import numpy  # noqa: F401  (loads the BLAS library threadpoolctl looks for)
    from threadpoolctl import threadpool_info

    return sorted({i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"})


def _pooled_threads(_):
    return threads.thread_count(None), _blas_threads()


def test_thread_count_default_setting_and_explicit():
    assert threads.solver_threads.get() is None
    assert threads.thread_count(None) == threads.available_cores()
    token = threads.solver_threads.set(1)
    try:
        assert threads.thread_count(None) == 1
        assert threads.thread_count(3) == 3  # an explicit count wins
    finally:
        threads.solver_threads.reset(token)
    for bad in (0, -2, 1.5):
        with pytest.raises(ValueError, match="workers must be a positive integer"):
            threads.thread_count(bad)


def test_pooled_processes_use_one_thread_each():
    with scaleout.cluster(2) as pool:
        got = scaleout.map_tasks(_pooled_threads, range(4), client=pool)
    assert got == [(1, [1])] * 4


def test_dask_batches_run_on_one_thread():
    before = (threads.thread_count(None), _blas_threads())
    batch = scaleout._Batch(_pooled_threads, [0, 1])
    assert scaleout._run_batch_on_one_thread(batch) == [(1, [1])] * 2
    assert (threads.thread_count(None), _blas_threads()) == before


def test_campaign_runs_on_one_thread_per_process_and_restores(monkeypatch):
    seen = []
    monkeypatch.setattr(pipeline, "_run_campaign", lambda *a: seen.append(
        (threads.thread_count(None), _blas_threads())))
    before = _blas_threads()
    pipeline.run_campaign(None)
    assert seen == [(1, [1])]
    assert threads.solver_threads.get() is None and _blas_threads() == before
    token = threads.solver_threads.set(2)  # a caller's own setting is kept
    try:
        pipeline.run_campaign(None)
        assert seen[1] == (2, before)
    finally:
        threads.solver_threads.reset(token)
