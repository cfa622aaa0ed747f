"""Campaign and single-step subcommands of the ``estuarywaves`` command line.

``analyze CONFIG``
    The whole campaign described by a TOML file (:mod:`estuarywaves.config`).
``demo``
    ``analyze`` on the shipped sample campaign (``sample_data/demo_campaign.toml``).
``read FILE``
    Read a spectra or ADCP file (format detected) and print a summary.
``fit FILE``
    JONSWAP fits of every spectrum of a file, as CSV.
``kernels``
    Second-order kernels of a JONSWAP spectrum on a model or sampled profile.
``simulate``
    A Monte Carlo ensemble of one spectrum on one profile, with and without shear.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = [
    "build_analyze",
    "build_demo",
    "build_read",
    "build_fit",
    "build_kernels",
    "build_simulate",
    "DEMO_CONFIG",
]

DEMO_CONFIG = "demo_campaign.toml"


def _apply_overrides(cfg, args):
    import dataclasses

    changes = {}
    for key in ("workers", "realisations", "max_ensembles", "seed"):
        value = getattr(args, key, None)
        if value is not None:
            changes[key] = value
    if getattr(args, "scheduler", None):
        changes["scheduler"] = args.scheduler
    if getattr(args, "output", None) is not None:
        changes["output"] = Path(args.output)
    return dataclasses.replace(cfg, **changes) if changes else cfg


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--output", "-o", type=Path, default=None,
                        help="output folder (default: the config's [campaign] output)")
    parser.add_argument("--workers", type=int, default=None,
                        help="worker processes; more than 1 starts a local dask cluster "
                        "(default: the config's [run] workers)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="address of an existing dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--realisations", type=int, default=None,
                        help="Monte Carlo records per profile and sea state")
    parser.add_argument("--max-ensembles", dest="max_ensembles", type=int, default=None,
                        help="sea states given a Monte Carlo ensemble after screening")
    parser.add_argument("--seed", type=int, default=None, help="campaign seed")
    parser.add_argument("--no-figures", action="store_true", help="tables and provenance only")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def _run_campaign_and_report(cfg, args) -> int:
    from . import campaign, report

    t0 = time.perf_counter()
    print(f"campaign {cfg.name!r}: {len(cfg.spectra_files)} spectra file(s), "
          f"{len(cfg.adcp_files)} ADCP file(s); output {cfg.output}")
    from .config import ConfigError
    from .io import ReadError

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            result = campaign.run_campaign(cfg, progress=not args.quiet)
        except (ConfigError, ReadError) as exc:
            raise SystemExit(f"estuarywaves {args.command}: {exc}") from None
        written = report.write_campaign(result, figures=not args.no_figures)
    for note in result.inputs.notes:
        print(f"note: {note}")
    print(f"{len(result.sea_states)} sea states, {len(result.curves)} with Monte Carlo "
          f"ensembles, {len(result.skipped)} spectra skipped (see skipped.csv)")
    print()
    print(report.risk_table_markdown(result.per_phase))
    for paths in written.values():
        for p in paths:
            print(f"wrote {p}")
    print(f"done in {time.perf_counter() - t0:.0f} s")
    return 0


def build_analyze(parser: argparse.ArgumentParser):
    parser.description = (
        "Analyse a field campaign described by a TOML config file: pair spectra with ADCP "
        "profiles, classify ebb/flood/slack, continue each profile to the surface, screen "
        "every sea state with the narrow-band theory, run Monte Carlo ensembles with and "
        "without shear for the sea states where shear matters most, and write per-sea-state, "
        "per-phase and continuation-comparison tables (CSV, Markdown), figures (PNG) and "
        "provenance (JSON).  The config format is documented in estuarywaves.config."
    )
    parser.add_argument("config", type=Path, help="campaign TOML file")
    _add_run_options(parser)

    def run(args):
        from .config import ConfigError, load_config

        try:
            cfg = _apply_overrides(load_config(args.config), args)
        except ConfigError as exc:
            raise SystemExit(f"estuarywaves analyze: {exc}") from None
        return _run_campaign_and_report(cfg, args)

    return run


def build_demo(parser: argparse.ArgumentParser):
    parser.description = (
        "Run the sample campaign shipped in sample_data/ (CDIP 036 spectra and the CMAR "
        "Long Beach ADCP record, aligned in time for demonstration: they come from "
        "different sites and years) and write its tables, figures and provenance."
    )
    parser.add_argument("--sample-data", type=Path, default=Path("sample_data"),
                        help="folder with the sample data and demo_campaign.toml "
                        "(default: %(default)s)")
    _add_run_options(parser)

    def run(args):
        from .config import ConfigError, load_config

        path = Path(args.sample_data) / DEMO_CONFIG
        if not path.is_file():
            raise SystemExit(f"estuarywaves demo: {path} not found; run from the repository "
                             "root or pass --sample-data")
        try:
            cfg = _apply_overrides(load_config(path), args)
        except ConfigError as exc:
            raise SystemExit(f"estuarywaves demo: {exc}") from None
        if args.output is None:
            import dataclasses

            cfg = dataclasses.replace(cfg, output=Path("output/demo"))
        return _run_campaign_and_report(cfg, args)

    return run


def build_read(parser: argparse.ArgumentParser):
    parser.description = ("Read a wave-spectra or ADCP file (format detected from its "
                          "content) and print the resulting Dataset.")
    parser.add_argument("file", type=Path)
    parser.add_argument("--adcp", action="store_true", help="read as an ADCP file")
    parser.add_argument("--geometry", nargs="*", default=[], metavar="KEY=VALUE",
                        help="ADCP bin geometry where the format lacks it, e.g. "
                        "instrument_height=0.5 first_bin_range=1 bin_size=1")
    parser.add_argument("--timezone", default=None, metavar="ZONE",
                        help="zone of the file's clock where the file does not say it, e.g. "
                        "UTC, UTC-04:00 or America/Halifax (times are printed in UTC)")
    parser.add_argument("--netcdf", type=Path, default=None, help="also save as netCDF")

    def run(args):
        from . import io

        geometry = {}
        for item in args.geometry:
            key, _, value = item.partition("=")
            try:
                geometry[key] = float(value)
            except ValueError:
                raise SystemExit(
                    f"estuarywaves read: --geometry {item!r}: expected KEY=NUMBER"
                ) from None
        try:
            ds = (io.read_adcp(args.file, timezone=args.timezone, **geometry) if args.adcp
                  else io.read_spectra(args.file, timezone=args.timezone))
        except (io.ReadError, ValueError, FileNotFoundError) as exc:
            raise SystemExit(f"estuarywaves read: {exc}") from None
        print(ds)
        if "efth" in ds:
            hm0 = io.hm0(ds)
            print(f"\nHm0: median {float(np.nanmedian(hm0)):.3f} m, "
                  f"max {float(np.nanmax(hm0)):.3f} m")
        if args.netcdf:
            args.netcdf.parent.mkdir(parents=True, exist_ok=True)
            tmp = args.netcdf.with_suffix(args.netcdf.suffix + ".tmp")
            ds.to_netcdf(tmp)
            tmp.replace(args.netcdf)
            print(f"wrote {args.netcdf}")
        return 0

    return run


def build_fit(parser: argparse.ArgumentParser):
    parser.description = ("Least-squares JONSWAP fits (Hs, fp, γ, σa, σb with standard errors "
                          "and goodness of fit) of every spectrum of a file.  Column 'flag' is "
                          "a bit mask and 'flags' its names; 'ok' is false when any bit but 8 "
                          "(at_bound) is set.  A summary and the meaning of every bit follow "
                          "the table (on stderr when the table goes to stdout).")
    parser.add_argument("file", type=Path)
    parser.add_argument("--band", nargs=2, type=float, default=None, metavar=("F_LO", "F_HI"),
                        help="fitting band in Hz (default: all frequencies)")
    parser.add_argument("--csv", type=Path, default=None, help="write the table here")

    def run(args):
        from . import fitting, io
        from .report import write_text

        try:
            ds = io.read_spectra(args.file)
        except (io.ReadError, ValueError) as exc:
            raise SystemExit(f"estuarywaves fit: {exc}") from None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            fits = fitting.fit_jonswap(ds, band=tuple(args.band) if args.band else None)
        df = fits.drop_dims("freq", errors="ignore").to_dataframe().reset_index()
        df["flags"] = [
            "|".join(k for k, v in fitting.FIT_FLAGS.items() if int(f) & v) for f in df["flag"]
        ]
        text = df.to_csv(index=False)
        counts = ", ".join(f"{k} {fits.attrs[f'n_{k}']}" for k in fitting.FIT_FLAGS
                           if fits.attrs[f"n_{k}"])
        summary = (f"{fits.attrs['n_ok']} of {fits.attrs['n_fits']} fits ok"
                   + (f"; flagged: {counts}" if counts else "")
                   + "\nflag bits ('ok' is false when any bit but 8 is set):\n"
                   + fitting.flag_legend())
        if args.csv:
            write_text(args.csv, text)
            print(f"wrote {args.csv}\n{summary}")
        else:
            sys.stdout.write(text)
            print(summary, file=sys.stderr)
        return 0

    return run


def _profile_from_args(args):
    from . import profiles

    if args.profile == "uniform":
        return profiles.uniform()
    if args.profile == "linear":
        return profiles.linear(args.shear)
    if args.profile == "exponential":
        return profiles.exponential(args.alpha, args.beta)
    data = np.loadtxt(args.profile_file, delimiter=",", ndmin=2)
    return profiles.sampled(data[:, 0], data[:, 1], surface_frame=True)


def _add_sea_options(parser):
    parser.add_argument("--hs", type=float, default=0.14 * 2 * 2, help="Hs (default: "
                        "ε = 0.14 at ωp = 1, g = 1)")
    parser.add_argument("--omega-p", type=float, default=1.0, help="peak angular frequency")
    parser.add_argument("--gamma", type=float, default=3.3, help="JONSWAP peak enhancement")
    parser.add_argument("--g", type=float, default=1.0,
                        help="gravity (default 1: nondimensional as the paper)")
    parser.add_argument("--profile", choices=("uniform", "linear", "exponential", "sampled"),
                        default="exponential")
    parser.add_argument("--alpha", type=float, default=2.5, help="exponential profile α")
    parser.add_argument("--beta", type=float, default=0.3, help="exponential profile β")
    parser.add_argument("--shear", type=float, default=0.3, help="linear profile S")
    parser.add_argument("--profile-file", type=Path,
                        help="CSV of z, U (z <= 0) for --profile sampled")
    parser.add_argument("--components", type=int, default=128)


def build_kernels(parser: argparse.ArgumentParser):
    parser.description = ("Second-order kernels A± for the equal-energy components of a "
                          "JONSWAP spectrum on a current profile; prints a summary and "
                          "optionally saves the matrices (.npz).")
    _add_sea_options(parser)
    parser.add_argument("--save", type=Path, default=None, help="write omega, k, A+ and A- "
                        "to this .npz file")

    def run(args):
        from . import second_order, simulate, spectra
        from .plotting.common import atomic_write_bytes

        prof = _profile_from_args(args)
        om = spectra.omega_grid(args.omega_p)
        dens = spectra.jonswap(om, args.hs, args.omega_p, args.gamma)
        w, _, _ = simulate.equal_energy_components(om, dens, args.components)
        t0 = time.perf_counter()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ap, am, info = second_order.kernels(w, prof, args.g, return_info=True)
        dt = time.perf_counter() - t0
        for c in caught:
            print(f"warning: {c.message}")
        print(f"{w.size} components, {w[0]:.4g} ≤ ω ≤ {w[-1]:.4g}; kernels in {dt:.2f} s")
        print(f"A+ range [{ap.min():.4g}, {ap.max():.4g}], A- range [{am.min():.4g}, "
              f"{am.max():.4g}]; error estimate ≤ "
              f"{max(info.error_plus.max(), info.error_minus.max()):.2g}; "
              f"{info.n_critical} critical pairs")
        if args.save:
            import io as _io

            buf = _io.BytesIO()
            np.savez(buf, omega=w, k=info.k, a_plus=ap, a_minus=am)
            atomic_write_bytes(args.save, buf.getvalue())
            print(f"wrote {args.save}")
        return 0

    return run


def build_simulate(parser: argparse.ArgumentParser):
    parser.description = ("Monte Carlo ensemble of a JONSWAP sea on a current profile, with "
                          "and without shear: skewness, rogue-wave probability and the "
                          "narrow-band predictions.")
    _add_sea_options(parser)
    parser.add_argument("--realisations", type=int, default=100)
    parser.add_argument("--duration", type=float, default=897.0, help="record length in peak "
                        "periods")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=None)

    def run(args):
        from . import shear_comparison, spectra
        from .ensemble import default_workers

        prof = _profile_from_args(args)
        om = spectra.omega_grid(args.omega_p)
        dens = spectra.jonswap(om, args.hs, args.omega_p, args.gamma)
        settings = shear_comparison.SimulationSettings(
            n_components=args.components, realisations=args.realisations,
            duration_peak_periods=args.duration, seed=args.seed,
            workers=args.workers or default_workers(),
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = shear_comparison.analyse_sea_state(
                om, dens, {args.profile: prof}, settings, g=args.g
            )
        rows = pd.DataFrame([r.as_row() for r in res])
        cols = ["profile", "kp_shift", "a_plus_mm", "nb_skewness", "mc_skewness",
                "mc_skewness_se", "nb_rogue", "mc_rogue", "mc_rogue_lo", "mc_rogue_hi",
                "mc_crests", "critical_pairs",
                "omission_skewness", "omission_flag"]
        print(rows[cols].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
        failed = [r for r in res if r.error]
        for r in failed:
            print(f"estuarywaves simulate: profile {r.profile!r}: {r.error}", file=sys.stderr)
        return 1 if failed else 0

    return run
