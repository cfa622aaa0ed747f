"""Convergence of short-crested statistics with the number of components.
======================================================================

The paper's JONSWAP sea (γ = 3.3, ω_p = 1, Hs = 0.28, g = 1) with a cos-2s
spread (s = 8 about θ = 0) on two currents: none, and a curved current that
turns with depth (``u_x = exponential(2.5, 0.25)``, ``u_y = exponential(1.2,
0.15)``), on depth ``h = 3`` (``k_p h = 3``).  For each discretisation the
script reports statistics that have no Monte Carlo error, so that their
convergence is visible at any size:

* the exact leading-order skewness of the discretised sea,
  ``λ₃ = 3E[ζ₁²ζ₂]/σ³`` from the kernels and the component variances
  (:func:`estuarywaves.theory.narrow_band.leading_order_skewness`);
* the sampled directional moments ``a1, b1`` against the distribution's;
* the share of pair energy left out at critical layers.

``"grid"`` sampling (``n_directions`` equal-probability directions per
frequency bin) is run for growing ``n_directions`` at fixed ``n_frequencies``
and for growing ``n_frequencies``; ``"random"`` sampling (one direction drawn
per component) is run for several seeds to show its scatter.  Writes a CSV and
a Markdown table into the output folder (default
``output/directional_convergence``).

Usage::

    python examples/directional_convergence.py [--quick] [--output DIR]
"""

from __future__ import annotations

import argparse
import pathlib
import time
import warnings

import numpy as np
import pandas as pd

from estuarywaves.campaign import report
from estuarywaves.physics import profiles, second_order
from estuarywaves.runtime import atomic
from estuarywaves.seas import directional_sampling, spectra, spreading
from estuarywaves.theory import narrow_band

DEPTH = 3.0
S_SPREAD = 8.0
THETA_MEAN = 0.0


def _sea():
    w = spectra.omega_grid(1.0, 20001)
    return w, spectra.jonswap(w, 0.28, 1.0)


def _distribution():
    theta = np.arange(1440) * (2 * np.pi / 1440)
    return theta, spreading.cos2s(theta, np.array([THETA_MEAN]), np.array([S_SPREAD]))


def _currents():
    return {
        "no current": profiles.uniform(),
        "veering": profiles.vector(profiles.exponential(2.5, 0.25),
                                   profiles.exponential(1.2, 0.15)),
    }


def _row(method, n_freq, n_dir, seed, current, prof):
    w, s = _sea()
    theta, d = _distribution()
    comps = directional_sampling.directional_components(
        w, s, d, n_frequencies=n_freq, n_directions=n_dir, method=method, theta_grid=theta,
        spreading_omega=np.array([1.0]), seed=seed, random_amplitudes=False)
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a_plus, a_minus, info = second_order.directional_kernels(
            comps.omega, comps.theta, prof, 1.0, DEPTH, return_info=True,
            estimate_error=False)
    share = second_order.critical_energy_fraction(info, np.sqrt(2 * comps.energy))
    a1, b1, _, _ = directional_sampling.sampled_moments(comps.theta, comps.energy)
    r1 = S_SPREAD / (S_SPREAD + 1.0)
    return {
        "current": current,
        "method": method,
        "seed": seed,
        "n_frequencies": n_freq,
        "n_directions": n_dir,
        "components": comps.n_components,
        "skewness_leading_order": narrow_band.leading_order_skewness(comps.energy, a_plus, a_minus),
        "a1_error": a1 - r1 * np.cos(THETA_MEAN),
        "b1_error": b1 - r1 * np.sin(THETA_MEAN),
        "critical_pair_energy": share["difference"] + share["sum"],
        "kernel_s": time.perf_counter() - t0,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=(__doc__ or "").partition("\n")[0],
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="smaller sizes (a smoke run)")
    parser.add_argument("--output", type=pathlib.Path,
                        default=pathlib.Path("output/directional_convergence"),
                        help="output folder")
    args = parser.parse_args(argv)
    dirs = (1, 2, 4, 8) if args.quick else (1, 2, 4, 8, 16)
    freqs = (16, 32) if args.quick else (16, 32, 64)
    base_f = 16 if args.quick else 32
    seeds = (1, 2, 3)
    rows = []
    for current, prof in _currents().items():
        for n_dir in dirs:
            rows.append(_row("grid", base_f, n_dir, 0, current, prof))
        for n_freq in freqs:
            rows.append(_row("grid", n_freq, 8, 0, current, prof))
        for seed in seeds:
            rows.append(_row("random", base_f, 8, seed, current, prof))
        print(f"{current}: done", flush=True)
    table = pd.DataFrame(rows).drop_duplicates(
        subset=["current", "method", "seed", "n_frequencies", "n_directions"])
    out = args.output
    with atomic.staged_folder(out, "--output") as stage:
        report.write_table(table, stage.path, "convergence")
    print(table.to_string(index=False))
    print(f"wrote {out / 'convergence.csv'} and {out / 'convergence.md'}")
    return 0


if __name__ == "__main__":
    main()
