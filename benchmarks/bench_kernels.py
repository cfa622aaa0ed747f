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


BENCHMARKS = [bench_kernels_128]
