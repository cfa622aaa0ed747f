"""The ``analyze`` and ``demo`` subcommands: a field campaign from its TOML file to its report.

``analyze CONFIG``
    The whole campaign described by a TOML file (:mod:`estuarywaves.campaign.config`).
``demo``
    ``analyze`` on the shipped sample campaign (``sample_data/demo_campaign.toml``).

Both run :func:`estuarywaves.campaign.pipeline.run_campaign` after the checks that
need the files or the network, print the estimated cost of the ensembles
before they start, write the report
(:func:`estuarywaves.campaign.report.write_campaign`) into a staged output folder
and print the risk table.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from estuarywaves.cli.options import add_depth_option

if TYPE_CHECKING:
    from estuarywaves.cli.console import Runner

__all__ = ["build_analyze", "build_demo", "DEMO_CONFIG", "DEMO_OUTPUT"]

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
    "reference_samples": ("simulation", "reference_samples", "--reference-samples"),
}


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
    parser.add_argument("--reference-samples", dest="reference_samples", type=int, default=None,
                        metavar="N", help="check every exact rogue probability against an "
                        "unbiased line-sampling estimate of N draws, >= 2; 0: none (default: "
                        "the config's [simulation] reference_samples)")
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
    spread = [by_index[i] for i in selected if by_index[i].spreading is not None]
    if cfg.short_crested and spread:
        sp = spread[0].spreading
        n_sc = max((s.spreading.frequencies or max(2, cfg.n_components // sp.directions))
                   * s.spreading.directions for s in spread)
        n_prof = 3 if any(s.frame == "earth" for s in spread) else 2
        est = cost.estimate(
            records=len(spread) * n_prof * cfg.realisations, samples=samples,
            components=n_sc, profiles=len(spread) * n_prof, workers=max(cfg.workers, 1))
        print(f"short-crested ({n_sc} components): {est.describe()}", flush=True)
        est.check(force=cfg.force, what=f"{len(spread)} short-crested ensemble(s) of "
                  f"{cfg.realisations} records on {n_sc} components")


def _run_campaign_and_report(cfg, args, log) -> int:
    from estuarywaves.campaign import pipeline, report
    from estuarywaves.runtime.atomic import staged_folder

    t0 = time.perf_counter()
    _preflight(cfg, args)
    with staged_folder(cfg.output, "output folder") as stage:
        print(f"campaign {cfg.name!r}: {len(cfg.spectra_files)} spectra file(s), "
              f"{len(cfg.adcp_files)} ADCP file(s); output {cfg.output}", flush=True)
        result = pipeline.run_campaign(cfg, progress=not args.quiet,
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


def build_analyze(parser: argparse.ArgumentParser) -> Runner:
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


def build_demo(parser: argparse.ArgumentParser) -> Runner:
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
