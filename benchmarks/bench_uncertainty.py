"""The input uncertainty's cost against the demo's screening.

The demo's sea states (its configuration: 32 components for the exact
statistics, 2 workers): the screening of every long-crested prediction, then
the propagation of the input uncertainty (the spectrum's draws and every other
input's modes, each a screening of the three predictions of the effects, and
the continuations of noisy bins that give the ADCP noise's shapes), one after
the other in this run; the wall and CPU times and their ratio (the target: at
most 3), and the CPU time of the ADCP noise's shapes alone.
"""

from __future__ import annotations

import dataclasses
import time
import warnings

from bench_exact_tails import _cpu_seconds, demo_sea_states

from estuarywaves.campaign import pipeline, uncertainty


def _timed(fn) -> tuple[float, float]:
    c0 = _cpu_seconds()
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0, _cpu_seconds() - c0


def _adcp_shapes(cfg, states, inputs) -> None:
    for s in states:
        unc = uncertainty.sea_state_uncertainty(cfg, s, inputs.spectra, inputs.adcp[s.adcp_file])
        uncertainty.adcp_effective_modes(cfg, s, unc.velocity_std, seed=s.index)


def bench_uncertainty_against_screening(quick: bool) -> None:
    cfg, inputs, states, extraps = demo_sea_states(quick)
    cfg = dataclasses.replace(cfg, workers=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        screen = _timed(lambda: pipeline.screen(cfg, states, extraps))
        prop = _timed(lambda: uncertainty.propagate(cfg, states, inputs))
        shapes = _timed(lambda: _adcp_shapes(cfg, states, inputs))
    n = len(states)
    print(f"   the demo's {n} sea states, 2 workers, {cfg.exact_components} components, "
          f"{cfg.uncertainty_draws} draws of the spectrum:")
    for label, (wall, cpu) in (("screening", screen), ("input uncertainty", prop)):
        print(f"     {label}: {wall:.1f} s, CPU {1e3 * cpu / n:.0f} ms per sea state")
    print(f"     input uncertainty / screening: wall {prop[0] / screen[0]:.2f}, "
          f"CPU {prop[1] / screen[1]:.2f} (target: at most 3)")
    print(f"     of which the ADCP noise's shapes ({uncertainty.ADCP_PAIRS} antithetic pairs of "
          f"continuations, one process): CPU {1e3 * shapes[1] / n:.0f} ms per sea state")


BENCHMARKS = [bench_uncertainty_against_screening]
