"""Campaign and single-step subcommands of the ``estuarywaves`` command line.

``analyze CONFIG``
    The whole campaign described by a TOML file (:mod:`estuarywaves.campaign.config`).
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

Every check that can be made before computing is made first (options, files,
output targets, the dask scheduler, the estimated memory); user errors are
raised as :mod:`estuarywaves.runtime.errors` exceptions, which the command line turns
into one line and an exit status.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "build_analyze",
    "build_demo",
    "build_read",
    "build_fit",
    "build_kernels",
    "build_simulate",
    "kernel_pairs",
    "spectra_table",
    "add_depth_option",
    "DEMO_CONFIG",
    "DEMO_OUTPUT",
]

DEMO_CONFIG = "demo_campaign.toml"
#: Default output folder of ``estuarywaves demo``.
DEMO_OUTPUT = Path("output/demo")

#: Campaign options of ``analyze``/``demo`` and the TOML key each one overrides.
RUN_OPTIONS: dict[str, tuple[str, str, str]] = {
    "workers": ("run", "workers", "--workers"),
    "scheduler": ("run", "scheduler", "--scheduler"),
    "realisations": ("simulation", "realisations", "--realisations"),
    "max_ensembles": ("simulation", "max_ensembles", "--max-ensembles"),
    "seed": ("campaign", "seed", "--seed"),
    "depth": ("site", "depth", "--depth"),
}


def add_depth_option(parser: argparse.ArgumentParser, *, campaign: bool = False,
                     help: str | None = None) -> None:
    """``--depth``: water depth in m or ``deep`` (validated by :mod:`estuarywaves.campaign.schema`).

    On a campaign (``campaign=True``) a number given is the depth of every sea
    state, in place of the measured one (``[site] depth_source = "config"``).
    """
    if help is not None:
        text = help
    elif campaign:
        text = ("water depth in m of every sea state, used in place of the depth measured by "
                "the ADCP or stated in the buoy file, or 'deep' for the deep-water limit "
                "(default: the config's [site] depth and depth_source; without them, the "
                "measured depth)")
    else:
        text = ("water depth in the profile's length unit (m with g = 9.81), or 'deep' "
                "(default: deep water)")
    parser.add_argument("--depth", default=None, metavar="METRES|deep", help=text)


def physics_depth(value: float | str | None) -> float | None:
    """The ``depth`` argument of the physics functions: ``None`` (deep) for ``"deep"``/None."""
    return value if isinstance(value, float) else None


def _depth(args: argparse.Namespace) -> float | str | None:
    from estuarywaves.campaign.schema import parse_depth
    from estuarywaves.runtime.errors import UsageError

    try:
        return parse_depth(getattr(args, "depth", None))
    except ValueError as exc:
        raise UsageError(f"option --depth: {exc}") from None


def _overrides(args: argparse.Namespace) -> dict[tuple[str, str], tuple[object, str]]:
    out: dict[tuple[str, str], tuple[object, str]] = {}
    for attr, (section, key, option) in RUN_OPTIONS.items():
        value = getattr(args, attr, None)
        if value is not None:
            out[(section, key)] = (value, option)
    if getattr(args, "force", False):
        out[("run", "force")] = (True, "--force")
    depth = getattr(args, "depth", None)
    if depth is not None and _is_number(depth):
        # a depth given on the command line is the depth of every sea state
        out[("site", "depth_source")] = ("config", "--depth")
    return out


def _is_number(text: object) -> bool:
    try:
        float(str(text))
    except ValueError:
        return False
    return True


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--output", "-o", type=Path, default=None,
                        help="output folder (default: the config's [campaign] output)")
    parser.add_argument("--workers", type=int, default=None,
                        help="worker processes, >= 1; more than 1 starts a local dask cluster "
                        "(default: the config's [run] workers)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="address of an existing dask scheduler, e.g. tcp://host:8786 "
                        "(default: the config's [run] scheduler, none)")
    parser.add_argument("--realisations", type=int, default=None,
                        help="Monte Carlo records per profile and sea state, >= 0 "
                        "(default: the config's [simulation] realisations)")
    parser.add_argument("--max-ensembles", dest="max_ensembles", type=int, default=None,
                        help="sea states given a Monte Carlo ensemble after screening, >= 0 "
                        "(default: the config's [simulation] max_ensembles)")
    parser.add_argument("--seed", type=int, default=None,
                        help="campaign seed, >= 0 (default: the config's [campaign] seed)")
    add_depth_option(parser, campaign=True)
    parser.add_argument("--force", action="store_true",
                        help="run even when the estimated memory exceeds what is available")
    parser.add_argument("--no-figures", action="store_true", help="tables and provenance only")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def _preflight(cfg, args) -> None:
    """Checks that need the network or the files' formats, before any computation."""
    from estuarywaves.campaign.preflight import check_adcp_geometry, check_scheduler

    for path in cfg.adcp_files:
        check_adcp_geometry(path, cfg.geometry, where=f"{cfg.source}: [adcp] geometry")
    from_option = getattr(args, "scheduler", None) is not None
    check_scheduler(cfg.scheduler, "--scheduler" if from_option else f"{cfg.source}: "
                    "[run] scheduler", usage=from_option)


def _cost_check(cfg, states, selected) -> None:
    """Print the estimated cost of the ensembles; refuse what cannot fit in memory."""
    from estuarywaves.campaign import cost

    if not selected or cfg.realisations == 0:
        return
    by_index = {s.index: s for s in states}
    samples = max(
        cost.samples_per_record(
            cfg.duration_peak_periods, cfg.steps_per_peak_period,
            float(by_index[i].omega.max()) * by_index[i].tp / (2 * np.pi),
        )
        for i in selected
    )
    n_prof = len(cfg.methods) + 1
    est = cost.estimate(
        records=len(selected) * n_prof * cfg.realisations, samples=samples,
        components=cfg.n_components, profiles=len(selected) * n_prof,
        workers=max(cfg.workers, 1),
    )
    print(est.describe(), flush=True)
    est.check(force=cfg.force, what=f"{len(selected)} ensemble(s) of {cfg.realisations} records")


def _run_campaign_and_report(cfg, args, log) -> int:
    from estuarywaves.campaign import pipeline as campaign
    from estuarywaves.campaign import report
    from estuarywaves.runtime.atomic import staged_folder

    t0 = time.perf_counter()
    _preflight(cfg, args)
    with staged_folder(cfg.output, "output folder") as stage:
        print(f"campaign {cfg.name!r}: {len(cfg.spectra_files)} spectra file(s), "
              f"{len(cfg.adcp_files)} ADCP file(s); output {cfg.output}", flush=True)
        result = campaign.run_campaign(cfg, progress=not args.quiet,
                                       before_ensembles=_cost_check)
        notes = result.inputs.notes
        notes += [f"warning: {m}" for m in log.messages if f"warning: {m}" not in notes]
        written = report.write_campaign(result, figures=not args.no_figures,
                                        folder=stage.path)
        written = {k: [stage.final(p) for p in v] for k, v in written.items()}
    for note in result.inputs.notes:
        if not note.startswith("warning: "):
            print(f"note: {note}")
    print(f"{len(result.sea_states)} sea states, {len(result.curves)} with Monte Carlo "
          f"ensembles, {len(result.skipped)} spectra skipped (see skipped.csv)")
    flagged = result.per_sea_state
    if "validity" in flagged:
        n_flag = int((flagged["validity"].fillna("") != "").sum())
        if n_flag:
            print(f"{n_flag} of {len(flagged)} rows carry validity flags (see the validity "
                  "column of per_sea_state.csv)")
    print()
    print(report.risk_table_markdown(result.per_phase))
    for paths in written.values():
        for p in paths:
            print(f"wrote {p}")
    if log.messages:
        print(f"{len(log.messages)} warning(s); every one is listed in "
              f"{Path(cfg.output) / 'warnings.csv'}, grouped by kind in summary.md")
    print(f"done in {time.perf_counter() - t0:.0f} s")
    return 0


def build_analyze(parser: argparse.ArgumentParser):
    parser.description = (
        "Analyse a field campaign described by a TOML config file: pair spectra with ADCP "
        "profiles, classify ebb/flood/slack, continue each profile to the surface, screen "
        "every sea state with the narrow-band theory, run Monte Carlo ensembles with and "
        "without shear for the sea states where shear matters most, and write per-sea-state, "
        "per-phase and continuation-comparison tables (CSV, Markdown), figures (PNG) and "
        "provenance (JSON).  The config format is documented in estuarywaves.campaign.config."
    )
    parser.add_argument("config", type=Path, help="campaign TOML file")
    _add_run_options(parser)

    def run(args, log):
        from estuarywaves.campaign.config import load_config, replace

        cfg = load_config(args.config, overrides=_overrides(args))
        if args.output is not None:
            cfg = replace(cfg, output=Path(args.output))
        return _run_campaign_and_report(cfg, args, log)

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
    for action in parser._actions:
        if action.dest == "output":
            action.help = f"output folder (default: {DEMO_OUTPUT})"

    def run(args, log):
        from estuarywaves.campaign.config import load_config, replace
        from estuarywaves.runtime.errors import UsageError

        path = Path(args.sample_data) / DEMO_CONFIG
        if not path.is_file():
            raise UsageError(f"option --sample-data: {path} not found; run from the repository "
                             "root or pass --sample-data FOLDER")
        cfg = load_config(path, overrides=_overrides(args))
        cfg = replace(cfg, output=Path(args.output) if args.output is not None else DEMO_OUTPUT)
        return _run_campaign_and_report(cfg, args, log)

    return run


def _parse_geometry(items: list[str]) -> dict[str, object]:
    from estuarywaves.runtime.errors import UsageError

    geometry: dict[str, object] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"option --geometry {item!r}: expected KEY=VALUE")
        try:
            number = float(value)
        except ValueError:
            number = None
        if number is not None and not np.isfinite(number):
            raise UsageError(f"option --geometry {item!r}: expected a finite number")
        geometry[key] = number if number is not None else value
    return geometry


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


def spectra_table(ds) -> pd.DataFrame:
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


def build_read(parser: argparse.ArgumentParser):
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
        from estuarywaves import io
        from estuarywaves.campaign.preflight import check_adcp_geometry
        from estuarywaves.runtime.atomic import check_file_target, write_via_temporary
        from estuarywaves.runtime.errors import UsageError

        geometry = _parse_geometry(args.geometry)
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


def _band(values: list[float] | None) -> tuple[float, float] | None:
    from estuarywaves.runtime.errors import UsageError

    if values is None:
        return None
    lo, hi = float(values[0]), float(values[1])
    if not (np.isfinite(lo) and np.isfinite(hi)) or not 0 <= lo < hi:
        raise UsageError(f"option --band {values[0]:g} {values[1]:g}: expected "
                         "0 <= F_LO < F_HI in Hz")
    return lo, hi


def build_fit(parser: argparse.ArgumentParser):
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

        from estuarywaves import io
        from estuarywaves.campaign.report import write_text
        from estuarywaves.fielddata import jonswap_fit as fitting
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
                fits = fitting.fit_jonswap(ds, band=band, progress=bar)
        finally:
            bar.close()
        df = fits.drop_dims("freq", errors="ignore").to_dataframe().reset_index()
        df["flags"] = [
            "|".join(k for k, v in fitting.FIT_FLAGS.items() if int(f) & v) for f in df["flag"]
        ]
        text = with_units(df).to_csv(index=False)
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
    from estuarywaves.io.profile_file import read_profile_csv
    from estuarywaves.physics import profiles
    from estuarywaves.runtime.errors import UsageError

    if args.profile == "uniform":
        return profiles.uniform()
    if args.profile == "linear":
        return profiles.linear(args.shear)
    if args.profile == "exponential":
        return profiles.exponential(args.alpha, args.beta)
    if args.profile_file is None:
        raise UsageError("option --profile sampled needs --profile-file FILE (CSV of z, U)")
    z, u = read_profile_csv(args.profile_file)
    return profiles.sampled(z, u, surface_frame=True)


def _add_sea_options(parser):
    parser.add_argument("--hs", type=float, default=0.14 * 2 * 2,
                        help="significant wave height Hs, > 0 (default: %(default)s, "
                        "ε = 0.14 at ωp = 1, g = 1)")
    parser.add_argument("--omega-p", type=float, default=1.0,
                        help="peak angular frequency, > 0 (default: %(default)s)")
    parser.add_argument("--gamma", type=float, default=3.3,
                        help="JONSWAP peak enhancement, 1-20 (default: %(default)s)")
    parser.add_argument("--g", type=float, default=1.0,
                        help="gravity (default %(default)s: nondimensional as the paper)")
    parser.add_argument("--profile", choices=("uniform", "linear", "exponential", "sampled"),
                        default="exponential", help="current profile (default: %(default)s)")
    parser.add_argument("--alpha", type=float, default=2.5,
                        help="exponential profile α, > 0 (default: %(default)s)")
    parser.add_argument("--beta", type=float, default=0.3,
                        help="exponential profile β (default: %(default)s)")
    parser.add_argument("--shear", type=float, default=0.3,
                        help="linear profile S (default: %(default)s)")
    parser.add_argument("--profile-file", type=Path, default=None,
                        help="CSV of z, U (z <= 0, optional header) for --profile sampled "
                        "(default: none)")
    parser.add_argument("--components", type=int, default=128,
                        help="random-sea components N, 2-2048 (default: %(default)s)")
    add_depth_option(parser)


def _sea_options(args, **extra):
    """Validate the sea options through the schema; a bad one is a usage error."""
    from pydantic import ValidationError

    from estuarywaves.campaign.schema import SeaOptions, format_errors
    from estuarywaves.runtime.errors import UsageError

    names = ("hs", "omega_p", "gamma", "g", "alpha", "beta", "shear", "components")
    values = {n: getattr(args, n) for n in names}
    values.update(extra)
    values["depth"] = getattr(args, "depth", None)
    options = {(n,): "--" + n.replace("_", "-") for n in values}
    try:
        return SeaOptions.model_validate(values)
    except ValidationError as exc:
        msg, _ = format_errors(exc, options=options)
        raise UsageError(msg) from None


def _sea(args):
    """Frequency grid, JONSWAP density and equal-energy components of the options' sea."""
    from estuarywaves.seas import random_sea as simulate
    from estuarywaves.seas import spectra

    om = spectra.omega_grid(args.omega_p, n=max(4001, 32 * args.components))
    dens = spectra.jonswap(om, args.hs, args.omega_p, args.gamma)
    w, energy, _ = simulate.equal_energy_components(om, dens, args.components)
    return om, dens, w, energy


def kernel_pairs(omega: np.ndarray, a_plus: np.ndarray, a_minus: np.ndarray,
                 info) -> pd.DataFrame:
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


def build_kernels(parser: argparse.ArgumentParser):
    parser.description = ("Second-order kernels A± for the equal-energy components of a "
                          "JONSWAP spectrum on a current profile; prints a summary, the "
                          "steepness and the critical-layer pairs omitted, and optionally "
                          "saves the matrices (.npz).")
    _add_sea_options(parser)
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

        opts = _sea_options(args)
        if args.save:
            check_file_target(args.save, "option --save")
        if args.csv:
            check_file_target(args.csv, "option --csv")
        prof = _profile_from_args(args)
        om, dens, w, energy = _sea(args)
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


def build_simulate(parser: argparse.ArgumentParser):
    parser.description = ("Monte Carlo ensemble of a JONSWAP sea on a current profile, with "
                          "and without shear: skewness, rogue-wave probability and the "
                          "narrow-band predictions, with the validity flags of each row.")
    _add_sea_options(parser)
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

        from estuarywaves.campaign import cost
        from estuarywaves.campaign import shear_effect as shear_comparison
        from estuarywaves.io.tables import unit_system, write_csv
        from estuarywaves.runtime.atomic import check_file_target
        from estuarywaves.runtime.progress import ProgressBar
        from estuarywaves.seas.ensemble import default_progress, default_workers
        from estuarywaves.theory.validity import validity_flags

        opts = _sea_options(args, realisations=args.realisations, duration=args.duration,
                            seed=args.seed, workers=args.workers)
        if args.csv:
            check_file_target(args.csv, "option --csv")
        prof = _profile_from_args(args)
        om, dens, w, _ = _sea(args)
        workers = opts.workers or default_workers()
        samples = cost.samples_per_record(opts.duration, None, float(w.max()) / opts.omega_p)
        est = cost.estimate(records=2 * opts.realisations, samples=samples,
                            components=opts.components, profiles=2,
                            workers=min(workers, opts.realisations))
        print(est.describe(), flush=True)
        est.check(force=args.force, what=f"{opts.realisations} records of {opts.duration:g} "
                  "peak periods")
        settings = shear_comparison.SimulationSettings(
            n_components=opts.components, realisations=opts.realisations,
            duration_peak_periods=opts.duration, seed=opts.seed, workers=workers,
        )
        bar = ProgressBar("ensemble", enabled=not args.quiet, numbered=True)
        token = default_progress.set(bar)
        try:
            depth = physics_depth(opts.depth)
            deep_reference = ("no_shear", args.profile) if depth is not None else ()
            res = shear_comparison.analyse_sea_state(om, dens, {args.profile: prof}, settings,
                                                     g=args.g, depth=depth,
                                                     deep_reference=deep_reference)
        finally:
            default_progress.reset(token)
            bar.close()
        rows = pd.DataFrame([r.as_row() for r in res])
        cols = ["profile", "depth", "kp_h", "steepness", "kp_shift", "a_plus_mm", "a_minus_mm",
                "nb_skewness", "mc_skewness", "mc_skewness_se", "nb_rogue", "forristall_rogue",
                "mc_rogue", "mc_rogue_lo", "mc_rogue_hi", "mc_crests", "critical_pairs",
                "critical_energy", "resonant_pairs", "omission_skewness", "omission_flag",
                "valid"]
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
