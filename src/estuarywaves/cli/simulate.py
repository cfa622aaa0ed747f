"""The ``simulate`` subcommand: a Monte Carlo ensemble of one sea, with and without shear.

``simulate`` prints one row per profile (skewness, rogue-wave probability, the
exact second-order ones of the same components and kernels with the z-score of
the Monte Carlo count against them, the narrow-band predictions and the
validity flags) and writes it as CSV
(``--csv``); the estimated cost is printed, and checked, before the ensemble
starts.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from estuarywaves.cli.options import (
    add_sea_options,
    physics_depth,
    profile_from_args,
    sea_from_args,
    sea_options,
)

if TYPE_CHECKING:
    from estuarywaves.cli.console import Runner

__all__ = ["build_simulate"]


def _framed(om, dens, prof, args, opts, settings, depth, deep_reference):
    """The predictions of a sea given in a frame, on a surface current (``--frame``,
    ``--surface-current``): :func:`estuarywaves.campaign.predictions.plan_for`, each
    mapped and analysed; a line per prediction says what the mapping did."""
    from estuarywaves.campaign import predictions
    from estuarywaves.cli.options import frame_line

    plan = predictions.plan_for({args.profile: prof}, {args.profile: opts.surface_current},
                                args.profile, opts.frame, depth, deep_reference)
    out = []
    for p in plan:
        mapped = predictions.map_plan(om, dens, p, opts.frame, g=args.g)
        print(f"{p.name}: {frame_line(opts.frame, mapped)}")
        out.append(predictions.analyse_plan(p, mapped, settings, opts.frame, g=args.g))
    return out


def build_simulate(parser: argparse.ArgumentParser) -> Runner:
    parser.description = ("Monte Carlo ensemble of a JONSWAP sea on a current profile, with "
                          "and without shear: skewness and rogue-wave probability, beside "
                          "their exact second-order values for the same components and the "
                          "narrow-band predictions, with the validity flags of each row.")
    add_sea_options(parser)
    parser.add_argument("--realisations", type=int, default=100,
                        help="records per profile, >= 1 (default: %(default)s)")
    parser.add_argument("--duration", type=float, default=897.0,
                        help="record length in peak periods, > 0 (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="ensemble seed, >= 0 "
                        "(default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None,
                        help="processes, >= 1 (default: all local cores)")
    parser.add_argument("--force", action="store_true",
                        help="run even when the estimated memory exceeds what is available")
    parser.add_argument("--csv", type=Path, default=None,
                        help="write the table (one row per profile) to this CSV file, units in "
                        "the column names (default: do not write)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")

    def run(args, log):
        import pandas as pd

        from estuarywaves.campaign import cost, shear_effect
        from estuarywaves.io.tables import unit_system, write_csv
        from estuarywaves.runtime.atomic import check_file_target
        from estuarywaves.runtime.progress import ProgressBar
        from estuarywaves.seas.ensemble import default_progress, default_workers
        from estuarywaves.theory.validity import validity_flags

        opts = sea_options(args, realisations=args.realisations, duration=args.duration,
                            seed=args.seed, workers=args.workers)
        if args.csv:
            check_file_target(args.csv, "option --csv")
        prof = profile_from_args(args)
        om, dens, w, _ = sea_from_args(args)
        workers = opts.workers or default_workers()
        samples = cost.samples_per_record(opts.duration, None, float(w.max()) / opts.omega_p)
        est = cost.estimate(records=2 * opts.realisations, samples=samples,
                            components=opts.components, profiles=2,
                            workers=min(workers, opts.realisations))
        print(est.describe(), flush=True)
        est.check(force=args.force, what=f"{opts.realisations} records of {opts.duration:g} "
                  "peak periods")
        settings = shear_effect.SimulationSettings(
            n_components=opts.components, realisations=opts.realisations,
            duration_peak_periods=opts.duration, seed=opts.seed, workers=workers,
            exact_components=opts.components,
        )
        bar = ProgressBar("ensemble", enabled=not args.quiet, numbered=True)
        token = default_progress.set(bar)
        try:
            depth = physics_depth(opts.depth)
            deep_reference = ("no_shear", args.profile) if depth is not None else ()
            if args.frame == "surface" and opts.surface_current == 0.0:
                res = shear_effect.analyse_sea_state(om, dens, {args.profile: prof},
                                                     settings, g=args.g, depth=depth,
                                                     deep_reference=deep_reference)
            else:
                res = _framed(om, dens, prof, args, opts, settings, depth, deep_reference)
        finally:
            default_progress.reset(token)
            bar.close()
        rows = pd.DataFrame([r.as_row() for r in res])
        cols = ["profile", "depth", "kp_h", "steepness", "kp_shift", "a_plus_mm", "a_minus_mm",
                "exact_skewness", "nb_skewness", "mc_skewness", "mc_skewness_se", "exact_rogue",
                "nb_rogue", "forristall_rogue", "mc_rogue", "mc_rogue_lo", "mc_rogue_hi",
                "mc_crests", "mc_rogue_z", "exact_largest_crest_1000", "critical_pairs",
                "critical_energy", "resonant_pairs", "omission_skewness", "omission_flag",
                "valid"]
        if args.frame == "earth" or opts.surface_current != 0.0:
            cols[1:1] = ["surface_current_along", "doppler_peak", "tp_absolute",
                         "blocked_share"]
        print(rows[cols].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
        if args.csv:
            length, duration = unit_system(args.g)
            write_csv(args.csv, rows, length=length, time=duration)
            print(f"wrote {args.csv}")
        for r in res:
            flags = validity_flags(r)
            if flags:
                print(f"validity ({r.profile}): {flags}")
        failed = [r for r in res if r.error]
        for r in failed:
            print(f"estuarywaves simulate: profile {r.profile!r}: {r.error}", file=sys.stderr)
        return 1 if failed else 0

    return run
