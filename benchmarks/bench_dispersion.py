"""Timing of ``dispersion.wavenumber`` for 128 and 1024 frequencies (one run, printed).

Profiles: a sampled profile (the exponential profile ``α = 2.5, β = 0.3``
sampled every 0.05 down to ``z = −8``, quintic spline) and the analytic
``exponential(2.5, 0.3)``; ``g = 1``, ``0.3 ≤ ω ≤ 3``.  Each call solves every
ω on one grid of ``n`` RK4 steps (the Richardson solve on ``n/2`` steps is made
only when the error is asked for), all frequencies together.  Every case is
timed in deep water and on depth ``h = 8`` (the sampled profile's column;
``kh`` from 0.95 to 72) in the same run.
"""

from __future__ import annotations

import time

import numpy as np

from estuarywaves.physics import dispersion, profiles


def _profiles() -> dict[str, profiles.Profile]:
    exp = profiles.exponential(2.5, 0.3)
    z = np.arange(0.0, -8.0 - 1e-9, -0.05)
    return {"sampled (161 pts)": profiles.sampled(z, exp.U(z)), "exponential": exp}


def bench_wavenumber(quick: bool = False) -> None:
    """Print the wall time of ``wavenumber`` for 128 and 1024 frequencies per profile."""
    sizes = (128,) if quick else (128, 1024)
    dispersion.wavenumber(np.array([1.0]), profiles.exponential(2.5, 0.3), g=1.0)  # warm-up
    for name, prof in _profiles().items():
        for depth in (None, 8.0):
            label = f"{name}, {'deep' if depth is None else f'h = {depth:g}'}"
            times = {}
            for m in sizes:
                omega = np.linspace(0.3, 3.0, m)
                t0 = time.perf_counter()
                k = dispersion.wavenumber(omega, prof, g=1.0, depth=depth)
                times[m] = time.perf_counter() - t0
                assert np.all(np.isfinite(k))
                print(f"   wavenumber, {label:27s} {m:5d} frequencies: "
                      f"{times[m] * 1e3:8.1f} ms ({times[m] / m * 1e6:6.1f} µs per frequency)",
                      flush=True)
            if len(sizes) == 2:
                print(f"   {label}: time(1024)/time(128) = {times[1024] / times[128]:.2f}")


BENCHMARKS = [bench_wavenumber]


def run(quick: bool = False) -> None:
    """Run every benchmark of this module."""
    for bench in BENCHMARKS:
        bench(quick)


if __name__ == "__main__":
    run()
