"""How the short-crested statistics of the sample campaign depend on the frequency bins.
=====================================================================================

The campaign's short-crested Monte Carlo sea has, by default, one frequency bin
per frequency of the buoy's spectrum in the band (``[simulation]
short_crested_frequencies = "file"``) and ``directions`` equal-probability
directions per bin.  This script takes sea states of the sample campaign
(``sample_data/demo_campaign.toml``: CDIP 036 spectra, Earth frame, on the
CMAR Long Beach currents), the largest Hs of each tidal phase, and discretises
each at half, once and twice the file's resolution exactly as the campaign
does (:func:`estuarywaves.campaign.short_crested.earth_frame_sea`: components
on the measured ``S_a(ω_a) D(θ; ω_a)``, mapped to the surface frame on the
Earth-frame current, adaptive directional kernels).  For each it reports
statistics without Monte Carlo error, so that the convergence is visible:

* the exact second-order skewness of the discretised record,
  :func:`estuarywaves.theory.narrow_band.second_order_skewness`, for the
  no-current sea and for the primary continuation;
* their ratio minus one, the current effect of the continuation;
* the time of the kernels.

Writes ``short_crested_resolution.csv`` and ``.md`` into the output folder
(default ``output/short_crested_resolution``).

Usage::

    python examples/short_crested_resolution.py [--quick] [--output DIR] [--states N]
"""

from __future__ import annotations

import argparse
import pathlib
import time
import warnings

import numpy as np
import pandas as pd

from estuarywaves.campaign import config, inputs, short_crested
from estuarywaves.campaign.shear_effect import resample
from estuarywaves.fielddata import frames
from estuarywaves.io.tables import write_csv
from estuarywaves.physics import profiles
from estuarywaves.runtime.atomic import atomic_write_bytes
from estuarywaves.seas import spectra
from estuarywaves.theory.narrow_band import second_order_skewness

# the folder of this script (the gallery runs it from there, without __file__)
HERE = pathlib.Path(__file__).resolve().parent if "__file__" in globals() else pathlib.Path.cwd()
ROOT = HERE.parent
FACTORS = (0.5, 1.0, 2.0)


def _states(cfg, per_phase: int):
    data = inputs.load_inputs(cfg)
    states, _ = inputs.build_sea_states(cfg, data)
    chosen = []
    for phase in ("ebb", "flood", "slack"):
        ranked = sorted((s for s in states if s.phase == phase and s.spreading is not None),
                        key=lambda s: -s.hs)
        chosen += ranked[:per_phase]
    for s in chosen:
        s.vector = inputs.vector_continuation(cfg, s)
    return chosen


def _exact(sea) -> float:
    return float(second_order_skewness(sea.energy, sea.a_plus, sea.a_minus))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--output", type=pathlib.Path,
                        default=ROOT / "output" / "short_crested_resolution")
    parser.add_argument("--states", type=int, default=1, help="sea states per tidal phase")
    parser.add_argument("--quick", action="store_true",
                        help="half and once the file's resolution only (no doubling)")
    args = parser.parse_args(argv)
    factors = FACTORS[:2] if args.quick else FACTORS
    cfg = config.load_config(ROOT / "sample_data" / "demo_campaign.toml")
    rows = []
    for s in _states(cfg, args.states):
        spread = s.spreading
        n_file = int(spread.frequencies)
        earth = frames.earth_vector(s.vector)
        measured = short_crested.EarthFrameSea(s.omega, s.density, spread, earth)
        still = short_crested.EarthFrameSea(s.omega, s.density, spread,
                                            frames.uniform_vector(np.zeros(2)))
        om, dens = resample(*spectra.check_density(s.omega, s.density), 16 * cfg.n_components)
        params = spectra.spectral_parameters(om, dens)
        for factor in factors:
            n_f = max(2, int(round(factor * n_file)))
            t0 = time.perf_counter()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                sea, info = short_crested.earth_frame_sea(
                    measured, s.vector.profile, n_f, spread.directions, cfg.seed, params,
                    depth=s.depth, components=cfg.n_components)
                ref, _ = short_crested.earth_frame_sea(
                    still, profiles.uniform(), n_f, spread.directions, cfg.seed, params,
                    depth=s.depth, components=cfg.n_components)
            seconds = time.perf_counter() - t0
            lam, lam0 = _exact(sea), _exact(ref)
            rows.append({
                "time": pd.Timestamp(s.time), "phase": s.phase, "hs_m": s.hs, "tp_s": s.tp,
                "depth_m": np.nan if s.depth is None else s.depth,
                "file_frequencies": n_file, "frequencies": n_f,
                "components": int(sea.draw_size), "skewness_no_current": lam0,
                "skewness_primary": lam, "current_effect": lam / lam0 - 1.0,
                "critical_pairs": int(info.n_critical), "kernel_seconds": seconds,
            })
            print(f"{s.phase:6s} {pd.Timestamp(s.time)}  {n_f:3d} bins x {spread.directions}: "
                  f"lambda3 no current {lam0:.5f}, primary {lam:.5f}, "
                  f"current effect {lam / lam0 - 1:+.2%} ({seconds:.1f} s)", flush=True)
    table = pd.DataFrame(rows)
    args.output.mkdir(parents=True, exist_ok=True)
    write_csv(args.output / "short_crested_resolution.csv", table,
              units={"time": "UTC", "hs_m": "m", "tp_s": "s", "depth_m": "m",
                     "file_frequencies": "-", "frequencies": "-", "components": "-",
                     "skewness_no_current": "-", "skewness_primary": "-",
                     "current_effect": "-", "critical_pairs": "-", "kernel_seconds": "s"})
    lines = ["| phase | time | bins (file: n) | components | λ₃ no current | λ₃ primary | "
             "current effect | kernels |", "|---|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['phase']} | {r['time']:%Y-%m-%d %H:%M} | {r['frequencies']} "
                     f"({r['file_frequencies']}) | {r['components']} | "
                     f"{r['skewness_no_current']:.5f} | {r['skewness_primary']:.5f} | "
                     f"{r['current_effect']:+.2%} | {r['kernel_seconds']:.1f} s |")
    atomic_write_bytes(args.output / "short_crested_resolution.md",
                       ("\n".join(lines) + "\n").encode())
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    main()
