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


def _sampled_profile(bins: int = 41):
    """The veering current of :func:`_profile` measured in ``bins`` bins from the bed up."""
    from estuarywaves.physics import profiles

    z = np.linspace(-DEPTH, 0.0, bins)
    ux, uy = _profile().components
    return profiles.vector(profiles.sampled(z, ux.U(z)), profiles.sampled(z, uy.U(z)))


def _timed(comps, prof, method: str):
    from estuarywaves.physics import second_order

    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = second_order.directional_kernels(comps.omega, comps.theta, prof, 1.0, DEPTH,
                                               return_info=True, method=method)
    return time.perf_counter() - t0, out


def bench_directional_targets(quick: bool) -> None:
    """Direct against adaptive kernels, 64 x 16 and 64 x 64 components, sampled 41-bin veering
    profile on depth 3, measured one after the other in this run on the same cores."""
    from estuarywaves.physics import second_order

    prof = _sampled_profile()
    cases = ((16, 8, None), (16, 16, None)) if quick else ((64, 16, 10.0), (64, 64, 60.0))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for method in ("direct", "adaptive"):
            c = _sea(4, 2)
            second_order.directional_kernels(c.omega, c.theta, prof, 1.0, DEPTH, method=method)
    for n_freq, n_dir, target in cases:
        comps = _sea(n_freq, n_dir)
        t_d, (dp, dm, di) = _timed(comps, prof, "direct")
        t_a, (ap, am, ai) = _timed(comps, prof, "adaptive")
        scale = max(np.abs(dp).max(), np.abs(dm).max())
        bound = 0.1 * 1e-6 * scale
        err = max(np.abs(ap - dp).max(), np.abs(am - dm).max()) / scale
        # the contract holds where the direct kernels are themselves that accurate
        err_in = max(np.abs(ap - dp)[di.error_plus <= bound].max(),
                     np.abs(am - dm)[di.error_minus <= bound].max()) / scale
        loose = int(np.triu(di.error_plus > bound).sum() + np.triu(di.error_minus > bound, 1).sum())
        same = all(np.array_equal(getattr(di, x), getattr(ai, x)) for x in (
            "critical_plus", "critical_minus", "resonant_plus", "resonant_minus"))
        n = comps.n_components
        pairs = n * (n + 1) // 2
        met = "met" if target and t_a <= target else "NOT met"
        goal = f" (target <= {target:g} s: {met})" if target else ""
        print(f"   {n} components ({n_freq} x {n_dir}): direct {t_d:.1f} s, adaptive {t_a:.1f} s"
              f"{goal}; direct / adaptive = {t_d / t_a:.2f}")
        print(f"      adaptive - direct: {err_in:.1e} of the largest entry where the direct "
              f"estimate is below {0.1 * 1e-6:.0e} (contract 1e-06; {err:.1e} over all, {loose} "
              f"pairs have a larger direct estimate); flagged pairs identical: {same} "
              f"({di.n_critical} critical, "
              f"{di.n_resonant} resonant); {ai.n_refined} of {pairs} pairs refined, "
              f"{ai.n_checked} checked, {ai.n_check_failed} checks failed")
        del dp, dm, di, ap, am, ai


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
    from estuarywaves.seas import ensemble, random_sea, spectra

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
    sea = random_sea.SeaState(omega=comps.omega, energy=comps.energy, a_plus=a_plus,
                              a_minus=a_minus, params=params, g=1.0, depth=DEPTH,
                              theta=comps.theta)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    res = ensemble.run_ensemble(sea, n_real, DURATION, DT, seed=1)
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    from direct_baseline import baseline, describe

    a, ph = random_sea.random_components(sea, 1, 0)
    base = baseline(random_sea.time_axis(DURATION / 100, DT), sea.omega, a, ph, a_plus, a_minus,
                    int(DURATION / DT) + 1, res.workers, reps=1)
    direct = base["all_cores"]
    print(f"   kernels (no error estimate) {t_kernels:.1f} s; ensemble of {n_real} x "
          f"{comps.n_components} components, t <= {DURATION:g}, dt = {DT}: {res.elapsed:.1f} s "
          f"({1e3 * res.elapsed / n_real:.0f} ms/realisation, {res.workers} workers)")
    print(f"   direct double sum per realisation (a hundredth of the record, scaled, this run): "
          f"{describe(base, res.workers)} -> ensemble {n_real * direct / res.elapsed:.0f}x "
          f"faster on the same cores; peak RSS {rss0:.0f} MB before, {rss1:.0f} MB after the "
          "ensemble")


BENCHMARKS = [bench_directional_targets, bench_directional_kernels,
              bench_short_crested_ensemble]
