"""Exact second-order tails: their cost against the kernels, and the screening with them.

* One sea state (a sampled, measured-like profile on 30 m depth): the kernels
  and the exact tails (the campaign's crest levels and the largest crest among 1000 waves)
  on the same components, each timed on one core in this run, at 64 and 128
  components.
* The demo's screening (its 73 sea states four times over, every long-crested
  prediction: no current, no shear, three continuations and their uniform
  currents, the deep-water references), on 2 workers without the exact tails
  and with them on 32 and 64 components, one after the other in this run; the
  CPU per sea state, and the wall time it implies for a year of half-hourly sea
  states (17,520) on 2 cores.
"""

from __future__ import annotations

import dataclasses
import pathlib
import resource
import time
import warnings

import numpy as np

import estuarywaves as ew
from estuarywaves.campaign import config, exact_statistics, pipeline, shear_effect
from estuarywaves.campaign.inputs import build_sea_states, continuations, load_inputs
from estuarywaves.runtime.threads import single_threaded
from estuarywaves.seas import random_sea

ROOT = pathlib.Path(__file__).resolve().parents[1]
YEAR = 17_520


def _cpu_seconds() -> float:
    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                resource.getrusage(resource.RUSAGE_CHILDREN)))


def _median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def bench_tails_against_kernels(quick: bool) -> None:
    z = -np.arange(1.5, 28.0, 0.5)[::-1]
    u = 0.5 * (np.exp(z / 6.0) - 1.0)
    prof = ew.sampled(np.r_[z, 0.0], np.r_[u, 0.0], warn=False)
    w = np.linspace(0.25, 2.8, 2000)
    s = ew.jonswap(w, 2.0, 2 * np.pi / 10)
    repeats = 3 if quick else 7
    with single_threaded(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for n in (32, 64, 128):
            sea, _ = shear_effect.prediction_sea(w, s, prof, n, 9.81, 30.0)
            kernels = _median_time(
                lambda n=n: (random_sea.clear_cache(),
                             shear_effect.prediction_sea(w, s, prof, n, 9.81, 30.0)), repeats)
            tails = _median_time(lambda sea=sea: exact_statistics.tail_columns(sea), repeats)
            print(f"   {n} components, one core: kernels {1e3 * kernels:.0f} ms, exact tails "
                  f"(the campaign's levels and the largest crest) {1e3 * tails:.0f} ms: "
                  f"tails / kernels {tails / kernels:.2f} (medians of {repeats})")


def _screen(cfg, states, extraps) -> tuple[float, float]:
    c0 = _cpu_seconds()
    t0 = time.perf_counter()
    pipeline.screen(cfg, states, extraps)
    return time.perf_counter() - t0, _cpu_seconds() - c0


def demo_sea_states(quick: bool):
    """``(cfg, inputs, states, extraps)`` of the demo campaign (its first 8 sea states when
    ``quick``)."""
    cfg = config.load_config(ROOT / "sample_data" / "demo_campaign.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        inputs = load_inputs(cfg)
        states, _ = build_sea_states(cfg, inputs)
        if quick:
            states = states[:8]
        extraps = {s.index: continuations(cfg, s) for s in states}
    return cfg, inputs, states, extraps


def bench_screening_with_tails(quick: bool) -> None:
    cfg, _, states, extraps = demo_sea_states(quick)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # four passes over the sea states, so that the workers' start-up weighs little
        states = states * (1 if quick else 4)
        n = len(states)
        predictions = len(pipeline.sea_state_plan(cfg, states[0], extraps[states[0].index]))
        rows = {"without the exact tails": _screen(dataclasses.replace(
            cfg, exact_tails=False, workers=2), states, extraps)}
        for comps in (32, 64):
            c = dataclasses.replace(cfg, exact_tails=True, exact_components=comps, workers=2)
            rows[f"with the exact tails on {comps} components"] = _screen(c, states, extraps)
    print(f"   the demo's screening: {n} sea states, {predictions} long-crested predictions "
          "each, 2 workers (the default: 32 components for the exact statistics):")
    _, c0 = rows["without the exact tails"]
    for label, (wall, cpu) in rows.items():
        added = "" if cpu == c0 else (f"; the tails add {1e3 * (cpu - c0) / n:.0f} ms CPU per "
                                      f"sea state, {1e3 * (cpu - c0) / n / predictions:.0f} ms "
                                      "per prediction")
        print(f"     {label}: {wall:.1f} s, CPU {1e3 * cpu / n:.0f} ms per sea state{added}; "
              f"a year ({YEAR} sea states) on 2 cores: {wall * YEAR / n / 60:.0f} min at this "
              f"run's pace, {cpu * YEAR / n / 2 / 60:.0f} min from its CPU time on 2 busy cores "
              "(aim with exact tails on every prediction: 30 min)")


BENCHMARKS = [bench_tails_against_kernels, bench_screening_with_tails]
