"""Scaling of the engine with the number of components: kernels and ensembles, time and memory.

Each case runs in a fresh process (its peak resident memory is the case's own):

* long-crested kernels ``A±`` on ``exponential(2.5, 0.3)`` in deep water, N = 128, 512, 1024;
* directional kernels on the veering current of :mod:`bench_directional` on depth 3,
  N = 16 × 8, 32 × 16, 64 × 16 and 64 × 64 components, by the direct and by the adaptive
  method (``directional_kernels(method=...)``);
* ensembles of the paper's record (``t ≤ 5638``, ``dt = 0.1``) with N = 128, 512, 1024
  components, on one worker, time per realisation (the difference of two runs, so that
  the set-up of a run cancels).

The growth exponent between two sizes is ``log(t₂/t₁)/log(N₂/N₁)``.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

_CASE = r"""
import json, resource, sys, time, warnings
import numpy as np
kind, n = sys.argv[1], int(sys.argv[2])
warnings.simplefilter("ignore")
out = {}
if kind == "kernels":
    from estuarywaves.physics import profiles, second_order
    om = np.linspace(0.45, 2.6, n)
    second_order.kernels(om[:4], profiles.exponential(2.5, 0.3), g=1.0)
    t0 = time.perf_counter()
    second_order.kernels(om, profiles.exponential(2.5, 0.3), g=1.0)
    out["seconds"] = time.perf_counter() - t0
elif kind == "directional":
    sys.path.insert(0, sys.argv[3])
    from bench_directional import DEPTH, _profile, _sea
    from estuarywaves.physics import second_order
    method = sys.argv[5]
    n_dir = 8 if n <= 128 else (16 if n <= 1024 else 64)
    comps = _sea(n // n_dir, n_dir)
    second_order.directional_kernels(comps.omega[:4], comps.theta[:4], _profile(), 1.0, DEPTH,
                                     method=method)
    t0 = time.perf_counter()
    second_order.directional_kernels(comps.omega, comps.theta, _profile(), 1.0, DEPTH,
                                     method=method)
    out["seconds"] = time.perf_counter() - t0
else:
    from estuarywaves.seas import random_sea, spectra
    from estuarywaves.seas.ensemble import run_ensemble
    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = random_sea.equal_energy_components(w, s, n)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    sea = random_sea.sea_state(w, s, n_components=n, g=1.0, kernels=kern)
    reps = int(sys.argv[4])
    run_ensemble(sea, 2, 5638.0, 0.1, seed=1, workers=1)
    # the set-up of a run (plans, kept kernel values) cancels in the difference
    t0 = time.perf_counter()
    run_ensemble(sea, 2, 5638.0, 0.1, seed=1, workers=1)
    t1 = time.perf_counter()
    run_ensemble(sea, 2 + reps, 5638.0, 0.1, seed=1, workers=1)
    out["seconds"] = ((time.perf_counter() - t1) - (t1 - t0)) / reps
out["rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps(out))
"""


def _directions(n: int) -> int:
    """Directions of the grid sea of ``n`` components in the directional cases."""
    return 8 if n <= 128 else (16 if n <= 1024 else 64)


def _case(kind: str, n: int, reps: int = 20, method: str = "direct") -> dict:
    from pathlib import Path

    here = str(Path(__file__).resolve().parent)
    res = subprocess.run([sys.executable, "-c", _CASE, kind, str(n), here, str(reps), method],
                         check=True, capture_output=True, text=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def _table(title: str, sizes, rows, unit: str) -> None:
    print(f"   {title}")
    for i, (n, r) in enumerate(zip(sizes, rows, strict=True)):
        grow = ""
        if i:
            slope = np.log(r["seconds"] / rows[i - 1]["seconds"]) / np.log(n / sizes[i - 1])
            grow = f", growth exponent {slope:.2f}"
        val = r["seconds"] * (1e3 if unit == "ms" else 1.0)
        print(f"     N = {n:5d}: {val:8.2f} {unit}, peak RSS {r['rss_mb']:.0f} MB{grow}")


def bench_scaling(quick: bool) -> None:
    """Kernels (2-D and directional) and ensembles against N, each in its own process."""
    sizes = (32, 64, 128) if quick else (128, 512, 1024, 4096)
    _table("long-crested kernels, exponential(2.5, 0.3), deep water:", sizes,
           [_case("kernels", n) for n in sizes], "s")
    d_sizes = (32, 64, 128, 256) if quick else (128, 512, 1024, 4096)
    rows = {}
    for method in ("direct", "adaptive"):
        rows[method] = [_case("directional", n, method=method) for n in d_sizes]
        shapes = ", ".join(f"{n // _directions(n)}x{_directions(n)}" for n in d_sizes)
        _table(f"directional kernels, {method}, veering current, depth 3 ({shapes} components):",
               d_sizes, rows[method], "s")
    print("   direct / adaptive, same cores, this run: " + ", ".join(
        f"N = {n}: {d['seconds'] / a['seconds']:.2f}"
        for n, d, a in zip(d_sizes, rows["direct"], rows["adaptive"], strict=True)))
    _table("ensemble of the paper's record, one worker, per realisation:", sizes,
           [_case("ensemble", n, 4 if quick else (10 if n <= 1024 else 2)) for n in sizes],
           "ms")


BENCHMARKS = [bench_scaling]
