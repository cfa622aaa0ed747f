"""The ``kernels`` subcommand: second-order kernels of a JONSWAP sea on a current profile.

``kernels`` prints the range of ``A±``, the steepness and the critical-layer
and resonant pairs omitted, and saves the matrices (``--save``, .npz) or one
row per pair (``--csv``, :func:`kernel_pairs`).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from estuarywaves.cli.options import (
    add_sea_options,
    physics_depth,
    profile_from_args,
    sea_from_args,
    sea_options,
)

if TYPE_CHECKING:
    import pandas as pd

    from estuarywaves.cli.console import Runner
    from estuarywaves.physics.second_order import KernelInfo

__all__ = ["build_kernels", "kernel_pairs"]


def kernel_pairs(omega: np.ndarray, a_plus: np.ndarray, a_minus: np.ndarray,
                 info: KernelInfo) -> pd.DataFrame:
    """One row per component pair ``i <= j``: ω, k, A± and whether the pair was omitted.

    Parameters
    ----------
    omega : ndarray, shape (N,)
        Component frequencies.
    a_plus, a_minus : ndarray, shape (N, N)
        Kernels of :func:`estuarywaves.physics.second_order.kernels`.
    info : KernelInfo
        Its diagnostics (wavenumbers, critical and resonant pairs).
    """
    import pandas as pd

    i, j = np.triu_indices(np.size(omega))
    return pd.DataFrame({
        "i": i, "j": j, "omega_i": omega[i], "omega_j": omega[j],
        "k_i": info.k[i], "k_j": info.k[j],
        "a_plus": a_plus[i, j], "a_minus": a_minus[i, j],
        "omitted_sum": info.omitted_plus[i, j], "omitted_difference": info.omitted_minus[i, j],
    })


def build_kernels(parser: argparse.ArgumentParser) -> Runner:
    parser.description = ("Second-order kernels A± for the equal-energy components of a "
                          "JONSWAP spectrum on a current profile; prints a summary, the "
                          "steepness and the critical-layer pairs omitted, and optionally "
                          "saves the matrices (.npz).")
    add_sea_options(parser)
    parser.add_argument("--save", type=Path, default=None,
                        help="write omega, k, A+ and A- to this .npz file (default: do not save)")
    parser.add_argument("--csv", type=Path, default=None,
                        help="write one row per pair i <= j (frequencies, wavenumbers, A+, A-, "
                        "omitted pairs) to this CSV file, units in the column names "
                        "(default: do not write)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")

    def run(args, log):
        import io as _io

        from estuarywaves.campaign import cost
        from estuarywaves.io.tables import unit_system, write_csv
        from estuarywaves.physics import dispersion, second_order
        from estuarywaves.physics.still_water import steepness
        from estuarywaves.runtime.atomic import atomic_write_bytes, check_file_target
        from estuarywaves.runtime.progress import ProgressBar
        from estuarywaves.seas import spectra
        from estuarywaves.theory.validity import steepness_flag

        opts = sea_options(args)
        if args.save:
            check_file_target(args.save, "option --save")
        if args.csv:
            check_file_target(args.csv, "option --csv")
        prof = profile_from_args(args)
        framed = args.frame == "earth" or args.surface_current != 0.0
        om, dens, w, energy = sea_from_args(args, prof if framed else None)
        est = cost.estimate(records=0, samples=0, components=opts.components, profiles=1)
        if est.seconds > 10:
            print(est.describe(), flush=True)
        est.check(what=f"kernels of {opts.components} components")
        t0 = time.perf_counter()
        depth = physics_depth(opts.depth)
        bar = ProgressBar("kernels", enabled=not args.quiet and opts.components >= 256,
                             unit="pair", numbered=False)
        try:
            ap, am, info = second_order.kernels(w, prof, args.g, depth, return_info=True,
                                                progress=bar)
        finally:
            bar.close()
        dt = time.perf_counter() - t0
        params = spectra.spectral_parameters(om, dens)
        kp = float(dispersion.wavenumber([params.omega_peak], prof, args.g, depth)[0])
        eps = steepness(kp, params.hs)
        share = second_order.critical_energy_fraction(info, np.sqrt(2.0 * energy))
        where = "deep water" if depth is None else f"depth {depth:g} (k_p h = {kp * depth:.3g})"
        print(f"{w.size} components, {w[0]:.4g} ≤ ω ≤ {w[-1]:.4g}, {where}; kernels in "
              f"{dt:.2f} s")
        print(f"A+ range [{ap.min():.4g}, {ap.max():.4g}], A- range [{am.min():.4g}, "
              f"{am.max():.4g}]; error estimate ≤ "
              f"{max(info.error_plus.max(), info.error_minus.max()):.2g}")
        print(f"steepness k_p Hs/2 = {eps:.3g}; {info.n_critical} critical-layer pair(s) "
              f"omitted ({100 * (share['sum'] + share['difference']):.2g}% of the pair energy)")
        if info.n_resonant:
            print(f"{info.n_resonant} pair(s) near the free-wave (long-wave) resonance omitted "
                  f"({100 * share['resonant_difference']:.2g}% of the difference-pair energy)")
        flag = steepness_flag(eps)
        if flag:
            print(f"validity: {flag}")
        if args.save:
            buf = _io.BytesIO()
            np.savez(buf, omega=w, k=info.k, a_plus=ap, a_minus=am)
            atomic_write_bytes(args.save, buf.getvalue())
            print(f"wrote {args.save}")
        if args.csv:
            length, duration = unit_system(args.g)
            write_csv(args.csv, kernel_pairs(w, ap, am, info), length=length, time=duration)
            print(f"wrote {args.csv}")
        return 0

    return run
