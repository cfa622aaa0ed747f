"""Second-order kernels: time to build the 128 × 128 A± on a measured-like profile.

Each case is timed in deep water and on a finite depth (the profile's 25 m
column, nondimensional ``h = 25/15.9``; ``h = 1`` for the analytic profiles),
in the same run.
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerWarning


def _measured_like_profile() -> profiles.Profile:
    """A sampled ebb-like profile: 0.5 m bins from 1.35 m to 25 m, nondimensionalised.

    ``U`` follows an exponential with a small measurement-like ripple, in the
    units of an 8 s peak period (length g/ωp² ≈ 15.9 m).
    """
    length = 9.81 / (2 * np.pi / 8.0) ** 2
    z = -np.arange(1.35, 25.0, 0.5)[::-1] / length
    z = np.append(z, 0.0)
    u = -0.2 * np.expm1(3.0 * z) + 0.003 * np.sin(40 * z)
    return profiles.sampled(z, u, surface_frame=True)


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def bench_kernels_128(quick: bool) -> None:
    n = 32 if quick else 128
    omega = np.linspace(0.45, 2.6, n)
    prof = _measured_like_profile()
    h_sampled = 25.0 / (9.81 / (2 * np.pi / 8.0) ** 2)
    n_samples = profiles.profile_chain(prof)[-1].z.size
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        for label, depth in (("deep water", None), (f"depth {h_sampled:.3g}", h_sampled)):
            (ap, am, info), dt = _timed(lambda d=depth: second_order.kernels(
                omega, prof, g=1.0, depth=d, return_info=True))
            err = max(info.error_plus.max(), info.error_minus.max()) / np.abs(ap).max()
            print(f"   kernels {n}x{n}, sampled profile ({n_samples} samples), {label}: "
                  f"{dt:.2f} s (n_steps = {info.n_steps}, max error estimate {err:.1e} of the "
                  f"largest entry, {info.n_critical} critical, {info.n_resonant} resonant pairs)")
        for label, depth in (("deep water", None), ("depth 1", 1.0)):
            _, dt_exp = _timed(lambda d=depth: second_order.kernels(
                omega, profiles.exponential(2.5, 0.3), g=1.0, depth=d))
            _, dt_lin = _timed(lambda d=depth: second_order.kernels(
                omega, profiles.linear(0.3), g=1.0, depth=d))
            print(f"   kernels {n}x{n}, exponential(2.5, 0.3), {label}: {dt_exp:.2f} s")
            print(f"   kernels {n}x{n}, linear shear (no interior forcing), {label}: "
                  f"{dt_lin:.3f} s")


def _every_sample_grid(column, k, n):
    """The reference grid: geometric steps merged with every sample (4 sub-steps each)."""
    from estuarywaves.physics import dispersion
    from estuarywaves.physics.second_order import solver

    prof = column.profile
    z_u = column.uniform_level
    z_b = z_u if np.isfinite(z_u) else -dispersion.DEPTH_FACTOR / (2.0 * k.min())
    ell = min(1.0 / (2.0 * k.max()), dispersion.profile_length_scale(prof))
    return solver.grid_levels(z_b, ell, dispersion.sample_nodes(prof, 4), n)


def _reference(omega, prof, depth):
    """Kernels on every sample at 1024 steps: the grid the solver used before it followed
    the curvature, four times finer."""
    from estuarywaves.physics.second_order import long_crested

    saved = long_crested.pair_grid
    long_crested.pair_grid = _every_sample_grid
    try:
        return second_order.kernels(omega, prof, g=1.0, depth=depth, n_steps=1024,
                                    estimate_error=False)
    finally:
        long_crested.pair_grid = saved


def bench_kernels_sampling(quick: bool) -> None:
    """Kernel cost against the ADCP's sampling: one exponential profile, analytic and
    sampled at 13, 25 and 201 bins over a 25 m column, finite depth; times alternated
    between the profiles, median of three; accuracy as the error estimate and, for the
    sampled profiles, the error against a much finer solve on every sample."""
    length = 9.81 / (2 * np.pi / 8.0) ** 2
    depth = 25.0 / length
    n = 32 if quick else 128
    omega = np.linspace(0.45, 2.6, n)
    analytic = profiles.exponential(3.0, -0.2)
    cases = {"analytic": analytic}
    for bins in (13, 25, 201):
        z = np.append(np.linspace(-25.0 / length, -1.35 / length, bins), 0.0)
        cases[f"{bins} bins"] = profiles.sampled(z, analytic.U(z), surface_frame=True)
    second_order.kernels(omega[:4], cases["25 bins"], g=1.0, depth=depth)  # compile
    times: dict[str, list[float]] = {name: [] for name in cases}
    out = {}
    for _ in range(3):
        for name, prof in cases.items():
            out[name], dt = _timed(lambda p=prof: second_order.kernels(
                omega, p, g=1.0, depth=depth, return_info=True))
            times[name].append(dt)
    med = {name: float(np.median(t)) for name, t in times.items()}
    sub = slice(None, None, 4)
    for name, prof in cases.items():
        ap, am, info = out[name]
        scale = np.abs(ap).max()
        est = max(info.error_plus.max(), info.error_minus.max()) / scale
        line = (f"   kernels {n}x{n}, exponential(3, -0.2) {name}, depth {depth:.3g}: "
                f"{med[name]:.2f} s (median of 3), error estimate {est:.1e}")
        if name != "analytic":
            rp, rm = _reference(omega[sub], prof, depth)
            true = max(np.abs(ap[sub, sub] - rp).max(), np.abs(am[sub, sub] - rm).max())
            line += (f", error against every sample at 1024 steps {true / scale:.1e} "
                     f"(on {rp.shape[0]} of the frequencies)")
        print(line)
    print(f"   target 1: 201 bins / 25 bins = {med['201 bins'] / med['25 bins']:.2f}, "
          f"201 bins / analytic = {med['201 bins'] / med['analytic']:.2f} (target ≤ 1.3 each)")


BENCHMARKS = [bench_kernels_128, bench_kernels_sampling]
