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
from estuarywaves.physics import profiles
from estuarywaves.seas import ensemble, random_sea, spectra
n_real, duration, dt, n = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
t0 = time.perf_counter()
w = spectra.omega_grid(1.0, 20001)
s = spectra.jonswap(w, 0.28, 1.0)
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    sea = random_sea.sea_state(w, s, profiles.exponential(2.5, 0.3), n, g=1.0)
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
    from estuarywaves.seas import random_sea, spectra

    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = random_sea.equal_energy_components(w, s, n)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    return random_sea.sea_state(w, s, n_components=n, g=1.0, kernels=kern)


def _direct_baseline(sea, workers: int) -> dict[str, float]:
    """The direct sum per realisation on one core and on ``workers`` cores, measured now
    (:mod:`direct_baseline`; a tenth of the paper's record, scaled)."""
    from direct_baseline import baseline

    from estuarywaves.seas import random_sea

    a, th = random_sea.random_components(sea, 0, 0)
    t_stretch = random_sea.time_axis(DURATION / 10, DT)
    return baseline(t_stretch, sea.omega, a, th, sea.a_plus, sea.a_minus,
                    int(DURATION / DT) + 1, workers)


def _elevation_seconds_per_call(sea, reps: int) -> float:
    """``random_sea.elevation`` on the paper's record (cached plan), best of 3 batches."""
    from estuarywaves.seas import random_sea

    a, th = random_sea.random_components(sea, 0, 0)
    t_full = random_sea.time_axis(DURATION, DT)
    kern = (sea.a_plus, sea.a_minus)
    random_sea.clear_cache()
    random_sea.elevation(t_full, sea.omega, a, th, kernels=kern)  # plan set-up, cached
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(reps):
            random_sea.elevation(t_full, sea.omega, a, th, kernels=kern)
        best = min(best, (time.perf_counter() - t0) / reps)
    return best


def bench_full_ensemble(quick: bool) -> None:
    """Paper ensemble wall time including kernels against the direct sum on the same cores:
    three rounds, each the direct sum then the ensemble, alternated; medians of three both
    sides.  And ``random_sea.elevation`` per call on one core."""
    from direct_baseline import describe

    from estuarywaves.seas.ensemble import default_workers

    n_real = 100 if quick else N_REALISATIONS
    rounds = 1 if quick else 3
    small = max(n_real // 10, 20)
    sea = _sea()
    workers = default_workers()
    bases, runs = [], []
    for _ in range(rounds):
        bases.append(_direct_baseline(sea, workers))
        runs.append(_run_ensemble_subprocess(n_real, DURATION))
    per_call = _elevation_seconds_per_call(sea, 5 if quick else 20)
    ref = _run_ensemble_subprocess(small, DURATION)
    base = {key: float(np.median([b[key] for b in bases])) for key in bases[0]}
    direct = base["all_cores"]
    total = float(np.median([r["total"] for r in runs]))
    big = min(runs, key=lambda r: abs(r["total"] - total))   # the median run
    per_round = [n_real * b["all_cores"] / r["total"] for b, r in zip(bases, runs, strict=True)]
    print(
        f"   ensemble {n_real} x {N_COMPONENTS} comps, t <= {DURATION:g}, dt = {DT} "
        f"({int(DURATION / DT) + 1} samples), {big['workers']} workers"
    )
    print(
        f"   direct double sum per realisation (median of {rounds} measurements of this run): "
        f"{describe(base, workers)} -> baseline {direct:.3f} s, {n_real * direct:.0f} s for the "
        "ensemble"
    )
    print(
        f"   total (median of {rounds} runs) {total:.1f} s (median run: kernels "
        f"{big['kernels']:.2f} s, ensemble {big['ensemble']:.1f} s, "
        f"{1e3 * big['ensemble'] / n_real:.2f} ms/realisation) -> "
        f"{n_real * direct / total:.0f}x the direct sum on the same cores, kernels included"
    )
    print("   rounds (direct sum, then ensemble): "
          + ", ".join(f"{r:.0f}x" for r in per_round))
    print(
        f"   random_sea.elevation, one realisation of the same record on one core: "
        f"{1e3 * per_call:.2f} ms per call -> {base['one_core'] / per_call:.0f}x the direct sum "
        f"on one core ({direct / per_call:.0f}x its time on {workers} cores)"
    )
    print(
        f"   target 3: paper ensemble {n_real * direct / total:.0f}x the direct sum (medians of "
        f"{rounds}, kernels included, {workers} cores each; target >= 150x), "
        f"random_sea.elevation {base['one_core'] / per_call:.0f}x per realisation (one core each)"
    )
    print(
        f"   peak RSS main/worker: {big['rss_main']:.0f}/{big['rss_worker']:.0f} MB with "
        f"{n_real} realisations vs {ref['rss_main']:.0f}/{ref['rss_worker']:.0f} MB with {small}"
    )


def bench_speedup_over_direct(quick: bool) -> None:
    """Per realisation on one core: the public ``random_sea.elevation`` (cached plan) and the
    synthesizer against the direct sum."""
    from estuarywaves.seas import random_sea
    from estuarywaves.seas.synthesis import Synthesizer, elevation_direct

    sea = _sea()
    a, th = random_sea.random_components(sea, 0, 0)
    t_short = random_sea.time_axis(200.0 if quick else 564.0, DT)
    z1d, z2d = elevation_direct(t_short, sea.omega, a, th, sea.a_plus, sea.a_minus)
    z1, z2 = Synthesizer(t_short, sea.omega, sea.a_plus, sea.a_minus)(a, th)
    err = max(np.max(np.abs(z1 - z1d)), np.max(np.abs(z2 - z2d))) / sea.hs
    t_full = random_sea.time_axis(DURATION, DT)
    kern = (sea.a_plus, sea.a_minus)
    reps = 5 if quick else 20
    timings: dict[str, float] = {}

    def measure(label, call):
        call()  # plan set-up (cached afterwards)
        best = np.inf
        for _ in range(3):
            t0 = time.perf_counter()
            for _ in range(reps):
                call()
            best = min(best, (time.perf_counter() - t0) / reps)
        timings[label] = best

    direct = _direct_baseline(sea, 1)["one_core"]
    random_sea.clear_cache()
    measure("elevation", lambda: random_sea.elevation(t_full, sea.omega, a, th, kernels=kern))
    syn = Synthesizer(t_full, sea.omega, *kern)
    measure("Synthesizer", lambda: syn(a, th))
    direct = min(direct, _direct_baseline(sea, 1)["one_core"])
    print(f"   short record ({t_short.size} samples): max |fast - direct| = {err:.1e} Hs")
    print(f"   full record ({t_full.size} samples), direct double sum on one core {direct:.3f} s "
          f"(scaled from a tenth of the record, best of two measurements of this run):")
    for label, sec in timings.items():
        print(f"     {label:16s} {1e3 * sec:6.2f} ms per call on one core -> "
              f"{direct / sec:4.0f}x the direct sum")
    print(f"   paper ensemble by direct sum ~{N_REALISATIONS * direct / 60:.0f} min on one core")


BENCHMARKS = [bench_speedup_over_direct, bench_full_ensemble]
