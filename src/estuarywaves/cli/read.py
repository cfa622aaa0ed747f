"""The ``read`` subcommand: a spectra or ADCP file read (format detected) and summarised.

``read FILE`` prints the Dataset, a note on missing bins and the median and
largest Hm0, and saves it as netCDF (``--netcdf``) or the spectra as a
long-form CSV (``--csv``, :func:`spectra_table`).
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from estuarywaves.cli.options import parse_geometry

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from estuarywaves.cli.console import Runner

__all__ = ["build_read", "spectra_table"]


def _missing_bins(ds) -> str:
    """A note on missing (NaN) bins of a spectra Dataset, or ``""``."""
    e = np.asarray(ds["efth"].values, dtype=float)
    if e.size == 0:
        return ""
    bad = ~np.isfinite(e)
    if not bad.any():
        return ""
    if bad.all():
        return "every bin of every spectrum is missing (NaN): the file holds no usable spectrum"
    rows = bad.any(axis=1)
    empty = bad.all(axis=1)
    text = (f"{int(bad.sum())} missing (NaN) bin(s) in {int(rows.sum())} of {e.shape[0]} "
            "spectra; Hm0 below interpolates across the gaps")
    if empty.any():
        text += f", {int(empty.sum())} spectra are entirely missing (Hm0 NaN)"
    return text


def _hm0_filled(ds) -> np.ndarray:
    """Hm0 (m) per spectrum with missing bins filled by linear interpolation in frequency."""
    f = np.asarray(ds["freq"].values, dtype=float)
    df = np.asarray(ds["df"].values, dtype=float)
    e = np.asarray(ds["efth"].values, dtype=float)
    out = np.full(e.shape[0], np.nan)
    for i, row in enumerate(e):
        ok = np.isfinite(row)
        if not ok.any():
            continue
        filled = np.interp(f, f[ok], row[ok], left=0.0, right=0.0)
        out[i] = 4.0 * np.sqrt(max(float(np.sum(filled * df)), 0.0))
    return out


def spectra_table(ds: xr.Dataset) -> pd.DataFrame:
    """A spectra Dataset in long form: one row per time and frequency.

    Columns ``time`` (ISO 8601 text with the UTC offset ``Z``), ``frequency``
    (Hz) and ``density`` (m²/Hz, NaN where missing), the form
    :func:`estuarywaves.io.read_csv` reads.
    """
    import pandas as pd

    times = pd.DatetimeIndex(ds["time"].values).strftime("%Y-%m-%dT%H:%M:%S.%fZ")
    f = np.asarray(ds["freq"].values, dtype=float)
    e = np.asarray(ds["efth"].values, dtype=float)
    return pd.DataFrame({"time": np.repeat(np.asarray(times), f.size),
                         "frequency": np.tile(f, len(times)), "density": e.reshape(-1)})


def build_read(parser: argparse.ArgumentParser) -> Runner:
    parser.description = ("Read a wave-spectra or ADCP file (format detected from its "
                          "content) and print the resulting Dataset.")
    parser.add_argument("file", type=Path, help="the file to read")
    parser.add_argument("--adcp", action="store_true", help="read as an ADCP file")
    parser.add_argument("--geometry", nargs="*", default=[], metavar="KEY=VALUE",
                        help="ADCP bin geometry where the format lacks it, e.g. "
                        "instrument_height=0.5 first_bin_range=1 bin_size=1 (default: none)")
    parser.add_argument("--timezone", default=None, metavar="ZONE",
                        help="zone of the file's clock where the file does not say it, e.g. "
                        "UTC, UTC-04:00 or America/Halifax (times are printed in UTC; "
                        "default: the file's own zone)")
    parser.add_argument("--netcdf", type=Path, default=None,
                        help="also save as netCDF (default: do not save)")
    parser.add_argument("--csv", type=Path, default=None,
                        help="also save the spectra as a long-form CSV (time [UTC], frequency "
                        "[Hz], density [m^2/Hz]; missing bins empty) that read and fit accept "
                        "(default: do not save)")

    def run(args, log):
        import estuarywaves.io as io
        from estuarywaves.campaign.preflight import check_adcp_geometry
        from estuarywaves.runtime.atomic import check_file_target, write_via_temporary
        from estuarywaves.runtime.errors import UsageError

        geometry = parse_geometry(args.geometry)
        if geometry and not args.adcp:
            raise UsageError("option --geometry applies to ADCP files; add --adcp")
        if args.netcdf:
            check_file_target(args.netcdf, "option --netcdf")
        if args.csv:
            if args.adcp:
                raise UsageError("option --csv applies to spectra files; use --netcdf for ADCP "
                                 "files")
            check_file_target(args.csv, "option --csv")
        try:
            if args.adcp:
                check_adcp_geometry(args.file, geometry, where="option --geometry", usage=True)
                ds = io.read_adcp(args.file, timezone=args.timezone, **geometry)
            else:
                ds = io.read_spectra(args.file, timezone=args.timezone)
        except io.WrongKindError as exc:
            advice = ("add --adcp to read it" if exc.kind == "adcp"
                      else "read it without --adcp")
            raise UsageError(f"{exc.path}: this is {exc.what}; {advice}") from None
        print(ds)
        if "efth" in ds:
            note = _missing_bins(ds)
            if note:
                warnings.warn(f"{args.file}: {note}", io.ReadWarning, stacklevel=1)
            hm0 = _hm0_filled(ds)
            if np.isfinite(hm0).any():
                print(f"\nHm0: median {float(np.nanmedian(hm0)):.3f} m, "
                      f"max {float(np.nanmax(hm0)):.3f} m")
            else:
                print("\nHm0: no valid spectrum")
        if args.netcdf:
            out = ds.copy()
            out.attrs = {k: v for k, v in ds.attrs.items()
                         if isinstance(v, str | int | float | np.number | list | tuple)}
            write_via_temporary(Path(args.netcdf), lambda tmp: out.to_netcdf(tmp))
            print(f"wrote {args.netcdf}")
        if args.csv:
            from estuarywaves.io.tables import write_csv

            write_csv(args.csv, spectra_table(ds))
            print(f"wrote {args.csv}")
        return 0

    return run
