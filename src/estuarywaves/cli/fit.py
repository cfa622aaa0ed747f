"""The ``fit`` subcommand: JONSWAP fits of every spectrum of a file, as CSV.

``fit FILE`` prints (or writes, ``--csv``) one row per spectrum: the fitted
parameters with standard errors, the goodness of fit and the flags, then a
summary and the meaning of every flag bit.
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from estuarywaves.cli.console import Runner

__all__ = ["build_fit"]


def _band(values: list[float] | None) -> tuple[float, float] | None:
    from estuarywaves.runtime.errors import UsageError

    if values is None:
        return None
    lo, hi = float(values[0]), float(values[1])
    if not (np.isfinite(lo) and np.isfinite(hi)) or not 0 <= lo < hi:
        raise UsageError(f"option --band {values[0]:g} {values[1]:g}: expected "
                         "0 <= F_LO < F_HI in Hz")
    return lo, hi


def build_fit(parser: argparse.ArgumentParser) -> Runner:
    parser.description = ("Least-squares JONSWAP fits (Hs, fp, γ, σa, σb with standard errors "
                          "and goodness of fit) of every spectrum of a file.  Column 'flag' is "
                          "a bit mask and 'flags' its names; 'ok' is false when any bit but 8 "
                          "(at_bound) is set.  A summary and the meaning of every bit follow "
                          "the table (on stderr when the table goes to stdout).")
    parser.add_argument("file", type=Path, help="spectra file (any supported format)")
    parser.add_argument("--band", nargs=2, type=float, default=None, metavar=("F_LO", "F_HI"),
                        help="fitting band in Hz (default: all frequencies)")
    parser.add_argument("--csv", type=Path, default=None,
                        help="write the table here (default: print it)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")

    def run(args, log):
        import sys

        import estuarywaves.io as io
        from estuarywaves.campaign.report import write_text
        from estuarywaves.fielddata import jonswap_fit
        from estuarywaves.io.tables import with_units
        from estuarywaves.runtime.atomic import check_file_target
        from estuarywaves.runtime.errors import DataError
        from estuarywaves.runtime.progress import ProgressBar

        band = _band(args.band)
        if args.csv:
            check_file_target(args.csv, "option --csv")
        ds = io.read_spectra(args.file)
        f = ds["freq"].values
        if band is not None and not np.any((f >= band[0]) & (f <= band[1])):
            raise DataError(f"option --band {band[0]:g} {band[1]:g}: no frequency of "
                            f"{args.file} lies in the band ({f.min():g} - {f.max():g} Hz)")
        n = ds.sizes["time"]
        bar = ProgressBar("JONSWAP fits", enabled=not args.quiet and n >= 50,
                             unit="spectrum", numbered=False)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                fits = jonswap_fit.fit_jonswap(ds, band=band, progress=bar)
        finally:
            bar.close()
        df = fits.drop_dims("freq", errors="ignore").to_dataframe().reset_index()
        df["flags"] = [
            "|".join(k for k, v in jonswap_fit.FIT_FLAGS.items() if int(f) & v) for f in df["flag"]
        ]
        text = with_units(df).to_csv(index=False)
        counts = ", ".join(f"{k} {fits.attrs[f'n_{k}']}" for k in jonswap_fit.FIT_FLAGS
                           if fits.attrs[f"n_{k}"])
        summary = (f"{fits.attrs['n_ok']} of {fits.attrs['n_fits']} fits ok"
                   + (f"; flagged: {counts}" if counts else "")
                   + "\nflag bits ('ok' is false when any bit but 8 is set):\n"
                   + jonswap_fit.flag_legend())
        if args.csv:
            write_text(args.csv, text)
            print(f"wrote {args.csv}\n{summary}")
        else:
            sys.stdout.write(text)
            print(summary, file=sys.stderr)
        return 0

    return run
