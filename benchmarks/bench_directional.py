"""Short-crested engine benchmarks: directional kernels and a short-crested ensemble.

Sizes of the directional engine's targets: 1024 components (64 frequencies ×
16 directions) on a curved, veering current on finite depth (``g = 1``,
``ω_p = 1``; ``u_x = exponential(2.5, 0.25)``, ``u_y = exponential(1.2, 0.15)``,
``h = 3``), and 200 realisations of the paper's record (``t ≤ 5638``,
``dt = 0.1``).  The direct double sum is measured in the same run on a hundredth
of the record and scaled, on the same cores as the ensemble (:mod:`direct_baseline`).
"""

from __future__ import annotations

import resource
import time
import warnings

import numpy as np

DURATION = 5638.0
DT = 0.1
DEPTH = 3.0


def _sea(n_freq: int, n_dir: int):
    from estuarywaves.seas import directional_sampling, spectra, spreading

    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    theta = np.arange(720) * (2 * np.pi / 720)
    d = spreading.cos2s(theta, np.array([0.3]), np.array([8.0]))
    return directional_sampling.directional_components(
        w, s, d, n_frequencies=n_freq, n_directions=n_dir, theta_grid=theta,
        spreading_omega=np.array([1.0]), random_amplitudes=False)


def _profile():
    from estuarywaves.physics import profiles

    return profiles.vector(profiles.exponential(2.5, 0.25), profiles.exponential(1.2, 0.15))


def bench_directional_kernels(quick: bool) -> None:
    """Directional kernels of 64 × 16 components on a curved, veering current on finite depth."""
    from estuarywaves.physics import second_order

    n_freq, n_dir = (16, 8) if quick else (64, 16)
    comps = _sea(n_freq, n_dir)
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        second_order.directional_kernels(comps.omega[:4], comps.theta[:4], _profile(), 1.0, DEPTH)
    print(f"   first call (compiles the pair solver, cached on disk afterwards): "
          f"{time.perf_counter() - t0:.1f} s")
    for workers in (1, 2):
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _, _, info = second_order.directional_kernels(
                comps.omega, comps.theta, _profile(), 1.0, DEPTH, return_info=True,
                workers=workers)
        sec = time.perf_counter() - t0
        print(f"   {comps.n_components} components ({n_freq} x {n_dir}), {workers} thread(s): "
              f"{sec:.1f} s; {info.n_critical} critical pairs of "
              f"{comps.n_components * (comps.n_components + 1) // 2}")


def bench_short_crested_ensemble(quick: bool) -> None:
    """200 short-crested realisations of the paper's record against the direct double sum."""
    from estuarywaves.physics import second_order
    from estuarywaves.seas import ensemble, spectra
    from estuarywaves.seas import random_sea as simulate

    n_freq, n_dir = (16, 8) if quick else (64, 16)
    n_real = 20 if quick else 200
    comps = _sea(n_freq, n_dir)
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a_plus, a_minus = second_order.directional_kernels(
            comps.omega, comps.theta, _profile(), 1.0, DEPTH, estimate_error=False)
    t_kernels = time.perf_counter() - t0
    w = spectra.omega_grid(1.0, 20001)
    params = spectra.spectral_parameters(w, spectra.jonswap(w, 0.28, 1.0))
    sea = simulate.SeaState(omega=comps.omega, energy=comps.energy, a_plus=a_plus,
                            a_minus=a_minus, params=params, g=1.0, depth=DEPTH,
                            theta=comps.theta)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    res = ensemble.run_ensemble(sea, n_real, DURATION, DT, seed=1)
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    from direct_baseline import baseline, describe

    a, ph = simulate.random_components(sea, 1, 0)
    base = baseline(simulate.time_axis(DURATION / 100, DT), sea.omega, a, ph, a_plus, a_minus,
                    int(DURATION / DT) + 1, res.workers, reps=1)
    direct = base["all_cores"]
    print(f"   kernels (no error estimate) {t_kernels:.1f} s; ensemble of {n_real} x "
          f"{comps.n_components} components, t <= {DURATION:g}, dt = {DT}: {res.elapsed:.1f} s "
          f"({1e3 * res.elapsed / n_real:.0f} ms/realisation, {res.workers} workers)")
    print(f"   direct double sum per realisation (a hundredth of the record, scaled, this run): "
          f"{describe(base, res.workers)} -> ensemble {n_real * direct / res.elapsed:.0f}x "
          f"faster on the same cores; peak RSS {rss0:.0f} MB before, {rss1:.0f} MB after the "
          "ensemble")


BENCHMARKS = [bench_directional_kernels, bench_short_crested_ensemble]
