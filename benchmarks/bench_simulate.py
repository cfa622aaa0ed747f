"""Random-sea synthesis and ensemble statistics benchmarks.

The unit of work is the paper's ensemble: 2000 realisations of 128 components
over 0 <= t <= 5638 (g = 1, ω_p = 1), time step ``DT = 0.1`` (56 381 samples;
about 12 samples per period of the highest sum frequency 2 × 2.6 ω_p), on the
exponential profile α = 2.5, β = 0.3, kernels included.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time

import numpy as np

DURATION = 5638.0
DT = 0.1
N_COMPONENTS = 128
N_REALISATIONS = 2000

_ENSEMBLE_SCRIPT = r"""
import json, resource, sys, time, warnings
import numpy as np
from estuarywaves import ensemble, profiles, simulate, spectra
n_real, duration, dt, n = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
t0 = time.perf_counter()
w = spectra.omega_grid(1.0, 20001)
s = spectra.jonswap(w, 0.28, 1.0)
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    sea = simulate.sea_state(w, s, profiles.exponential(2.5, 0.3), n, g=1.0)
t_kernels = time.perf_counter() - t0
res = ensemble.run_ensemble(sea, n_real, duration, dt, seed=1)
total = time.perf_counter() - t0
rss = [resource.getrusage(who).ru_maxrss / 1024 for who in
       (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
print(json.dumps(dict(total=total, kernels=t_kernels, ensemble=res.elapsed,
                      workers=res.workers, rss_main=rss[0], rss_worker=rss[1],
                      skew=res.nonlinear.moments["skewness"])))
"""


def _run_ensemble_subprocess(n_real: int, duration: float) -> dict:
    out = subprocess.run(
        [
            sys.executable,
            "-c",
            _ENSEMBLE_SCRIPT,
            str(n_real),
            str(duration),
            str(DT),
            str(N_COMPONENTS),
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def _sea(n: int = N_COMPONENTS):
    from estuarywaves import simulate, spectra

    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = simulate.equal_energy_components(w, s, n)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    return simulate.sea_state(w, s, n_components=n, g=1.0, kernels=kern)


def bench_full_ensemble(quick: bool) -> None:
    """Paper ensemble wall time including kernels, and peak memory against realisations."""
    n_real = 100 if quick else N_REALISATIONS
    small = max(n_real // 10, 20)
    big = _run_ensemble_subprocess(n_real, DURATION)
    ref = _run_ensemble_subprocess(small, DURATION)
    print(
        f"   ensemble {n_real} x {N_COMPONENTS} comps, t <= {DURATION:g}, dt = {DT} "
        f"({int(DURATION / DT) + 1} samples), {big['workers']} workers"
    )
    print(
        f"   total {big['total']:.1f} s  (kernels {big['kernels']:.2f} s, "
        f"ensemble {big['ensemble']:.1f} s, {1e3 * big['ensemble'] / n_real:.1f} ms/realisation)"
    )
    from estuarywaves import simulate
    from estuarywaves.synthesis import elevation_direct

    sea = _sea()
    a, th = simulate.random_components(sea, 0, 0)
    t_short = simulate.time_axis(564.0, DT)
    t0 = time.perf_counter()
    elevation_direct(t_short, sea.omega, a, th, sea.a_plus, sea.a_minus)
    direct_full = (time.perf_counter() - t0) * (DURATION / DT + 1) / t_short.size
    print(
        f"   direct double sum, synthesis only: {direct_full:.2f} s/realisation -> "
        f"{n_real * direct_full:.0f} s for the ensemble on one core; the full pipeline above "
        f"is {n_real * direct_full / big['total']:.0f}x faster"
    )
    print(
        f"   peak RSS main/worker: {big['rss_main']:.0f}/{big['rss_worker']:.0f} MB with "
        f"{n_real} realisations vs {ref['rss_main']:.0f}/{ref['rss_worker']:.0f} MB with {small}"
    )


def bench_speedup_over_direct(quick: bool) -> None:
    """Fast (NUFFT) vs direct double sum per realisation, on a shorter record."""
    from estuarywaves import simulate
    from estuarywaves.synthesis import Synthesizer, elevation_direct

    sea = _sea()
    a, th = simulate.random_components(sea, 0, 0)
    t_short = simulate.time_axis(564.0 if not quick else 200.0, DT)
    t0 = time.perf_counter()
    z1d, z2d = elevation_direct(t_short, sea.omega, a, th, sea.a_plus, sea.a_minus)
    t_direct = time.perf_counter() - t0
    syn = Synthesizer(t_short, sea.omega, sea.a_plus, sea.a_minus)
    reps = 20
    t0 = time.perf_counter()
    for _ in range(reps):
        z1, z2 = syn(a, th)
    t_fast = (time.perf_counter() - t0) / reps
    err = max(np.max(np.abs(z1 - z1d)), np.max(np.abs(z2 - z2d))) / sea.hs
    print(
        f"   record of {t_short.size} samples: direct {1e3 * t_direct:.1f} ms, "
        f"fast {1e3 * t_fast:.2f} ms, speed-up {t_direct / t_fast:.0f}x, "
        f"max |fast - direct| = {err:.1e} Hs"
    )
    t_full = simulate.time_axis(DURATION, DT)
    syn = Synthesizer(t_full, sea.omega, sea.a_plus, sea.a_minus)
    t0 = time.perf_counter()
    for _ in range(5):
        syn(a, th)
    t_fast_full = (time.perf_counter() - t0) / 5
    t_direct_full = t_direct * t_full.size / t_short.size
    print(
        f"   full record ({t_full.size} samples): fast {1e3 * t_fast_full:.2f} ms vs direct "
        f"{t_direct_full:.2f} s (scaled from the short record): "
        f"{t_direct_full / t_fast_full:.0f}x; paper ensemble by direct sum "
        f"~{N_REALISATIONS * t_direct_full / 60:.0f} min on one core"
    )


BENCHMARKS = [bench_speedup_over_direct, bench_full_ensemble]
