"""``estuarywaves validate``: measured statistics of an elevation record against predictions.

Writes, atomically into ``--output``: ``validation_blocks.csv`` (one row per
block), ``validation_crest_blocks.csv`` and ``validation_crest.csv`` (crest
exceedance per block and pooled, measured with Wilson intervals and each
prediction), ``validation_pooled.csv`` (χ² and z per model and band),
``crest_exceedance.png``, ``skewness_blocks.png``, ``skewness_bands.png``,
``summary.md`` (the band table, the suspect blocks, the power statement) and
``provenance.json``.  See :mod:`estuarywaves.campaign.validation`.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from estuarywaves.cli.console import Runner

__all__ = ["build_validate"]


def _duration(text: str) -> float:
    units = {"s": 1.0, "min": 60.0, "m": 60.0, "h": 3600.0}
    t = text.strip().lower()
    for u in ("min", "s", "m", "h"):
        if t.endswith(u):
            try:
                v = float(t[: -len(u)]) * units[u]
                break
            except ValueError:
                raise argparse.ArgumentTypeError(f"expected a duration such as 30min, "
                                                 f"1800s or 1h, got {text!r}") from None
    else:
        try:
            v = float(t)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a duration such as 30min, 1800s or "
                                             f"1h, got {text!r}") from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"the block duration must be > 0, got {text!r}")
    return v


def _depth(text: str) -> float | None:
    if text.strip().lower() == "deep":
        return None
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a depth in m or 'deep', got {text!r}") \
            from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"the depth must be > 0 m, got {text!r}")
    return v


def _add_record_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``estuarywaves validate`` that say what was measured, where and how.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        Gains the record, ``--spectra``, ``--depth``, ``--sensor``, ``--block``,
        ``--start``, ``--units``, ``--source`` and ``--sensor-height``.
    """
    parser.add_argument("record", type=Path, help="the elevation record")
    parser.add_argument("--spectra", type=Path, default=None,
                        help="spectra file whose times and spectra the blocks use (default: "
                        "each block's own Welch spectrum)")
    parser.add_argument("--depth", type=_depth, default=None, metavar="M|deep",
                        help="water depth in m, or 'deep' (default: deep)")
    parser.add_argument("--sensor", choices=("fixed", "surface_following", "waverider",
                                             "spotter"),
                        default=None, help="the sensor model (default: the record's kind)")
    parser.add_argument("--block", type=_duration, default=1800.0, metavar="DURATION",
                        help="block length, e.g. 30min, 1800s, 1h (default: 30min)")
    parser.add_argument("--start", default=None, metavar="ISO-TIME",
                        help="clock of a record whose times are seconds from its start "
                        "(default: none)")
    parser.add_argument("--units", default=None, choices=("m", "cm", "mm", "ft"),
                        help="elevation unit of a text record that does not state it (default: the "
                        "header's; none is an error)")
    parser.add_argument("--source", choices=("surface", "pressure"), default="surface",
                        help="'surface': the elevation the file records (default); 'pressure': "
                        "an ADCP's or a pressure logger's pressure record, converted by the "
                        "linear transfer function (needs --sensor-height unless the file "
                        "states it)")
    parser.add_argument("--sensor-height", type=float, default=None, metavar="M",
                        help="height of the pressure sensor above the bed, m (--source "
                        "pressure; default: the file's h_deploy, else an error)")


def _add_prediction_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``estuarywaves validate`` that shape the predictions and the output.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        Gains ``--components``, ``--band``, ``--spread``, the ADCP options,
        ``--include-suspect``, ``--realisations``, ``--seed`` and ``--output``.
    """
    parser.add_argument("--components", type=int, default=64, metavar="N",
                        help="components of the discrete sea of each prediction (default: 64; "
                        "the leading-order prediction is converged by about 32)")
    parser.add_argument("--band", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                        help="wave band in Hz (default: from each block's spectrum, 0.5 f_p to "
                        "where the spectrum falls below 1e-3 of its peak)")
    parser.add_argument("--spread", type=float, default=None, metavar="S",
                        help="cos-2s spreading parameter s about the mean direction: "
                        "short-crested predictions too (default: the --spectra file's "
                        "directional moments, if it has them)")
    parser.add_argument("--adcp", type=Path, default=None, metavar="FILE",
                        help="ADCP profiles paired with the blocks: predictions on the "
                        "sheared current, the uniform current of the same U(0) and no current "
                        "(default: none)")
    parser.add_argument("--wave-direction", type=float, default=None, metavar="DEG",
                        help="mean wave direction, degrees coming from, to project the ADCP "
                        "current on (default: the --spectra file's mean direction)")
    parser.add_argument("--frame", choices=("earth", "surface"), default="earth",
                        help="with --adcp: 'earth' for a moored sensor (default), 'surface' "
                        "for a drifter")
    parser.add_argument("--adcp-tolerance", default="30min", metavar="DURATION",
                        help="largest time between a block's middle and its ADCP ensemble "
                        "(default: 30min)")
    parser.add_argument("--include-suspect", action="store_true",
                        help="pool the blocks that fail the plausibility tests too (default: "
                        "they are left out and counted)")
    parser.add_argument("--realisations", type=int, default=16,
                        help="Monte Carlo records per block (default: 16)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    parser.add_argument("--output", type=Path, default=Path("validation"),
                        help="output folder (default: ./validation)")


def _units(res) -> dict[str, str]:
    """Units of every column of the validation tables, ``"-"`` for dimensionless ones.

    Parameters
    ----------
    res : ValidationResult
        The tables; every ``measured_*``, ``predicted_*``, ``pred_*`` and ``qc_*``
        column without a listed unit is dimensionless.

    Returns
    -------
    dict
        Column name to unit.
    """
    units = {"block_start": "UTC", "n_samples": "-", "n_good": "-", "hs_m": "m",
             "hs_spectrum_m": "m", "tp_s": "s", "steepness": "-", "n_crests": "-",
             "largest_crest_m": "m", "largest_crest_over_hs": "-", "welch_dof": "-",
             "mc_dt_s": "s", "level": "-", "n_exceed": "-", "measured": "-",
             "measured_lo": "-", "measured_hi": "-", "n_blocks": "-", "chi2": "-",
             "chi2_p": "-", "mean_difference": "-", "mean_difference_se": "-",
             "z_score": "-", "mc_skewness": "-", "band_lo_hz": "Hz", "band_hi_hz": "Hz",
             "mc_band_lo_hz": "Hz", "mc_band_hi_hz": "Hz", "adcp_time": "UTC",
             "adcp_dt_s": "s", "adcp_z_top_m": "m", "current_u0_m_s": "m/s",
             "current_surface_shear_1_s": "1/s", "adcp_bins": "-", "measured_low_std_m": "m"}
    for df in (res.blocks, res.crest, res.crest_blocks, res.pooled):
        for c in df.columns:
            if c.startswith(("measured_", "predicted_", "pred_", "qc_")):
                units.setdefault(c, "-")
    return units


def _write_outputs(folder: Path, res, units: dict[str, str], rec, args: argparse.Namespace,
                   t0: float) -> None:
    """Write the validation tables, figures, summary and provenance into ``folder``.

    Parameters
    ----------
    folder : Path
        The staging folder of the output.
    res : ValidationResult
        The validation.
    units : dict
        Column units of the tables.
    rec : xarray.Dataset
        The elevation record (its QC counts go into the provenance).
    args : argparse.Namespace
        The command's options.
    t0 : float
        ``time.perf_counter()`` at the start of the run.
    """
    from estuarywaves._version import __version__
    from estuarywaves.campaign.report import file_sha256
    from estuarywaves.io.tables import write_csv
    from estuarywaves.plotting.common import save_figure
    from estuarywaves.plotting.validation import (
        plot_crest_exceedance,
        plot_skewness_bands,
        plot_skewness_blocks,
    )
    from estuarywaves.runtime.atomic import atomic_write_bytes

    write_csv(folder / "validation_blocks.csv", res.blocks, units=units)
    write_csv(folder / "validation_crest_blocks.csv", res.crest_blocks, units=units)
    write_csv(folder / "validation_crest.csv", res.crest, units=units)
    write_csv(folder / "validation_pooled.csv", res.pooled, units=units)
    if not res.crest.empty:
        save_figure(plot_crest_exceedance(res.crest), folder / "crest_exceedance.png")
        valid = res.blocks[res.blocks["valid"]]
        save_figure(plot_skewness_blocks(valid, res.parameters["sensor"]),
                    folder / "skewness_blocks.png")
        save_figure(plot_skewness_bands(valid), folder / "skewness_bands.png")
    atomic_write_bytes(folder / "summary.md", res.summary.encode())
    inputs = [args.record] + [p for p in (args.spectra, args.adcp) if p]
    prov = {"command": "estuarywaves validate", "version": __version__,
            "inputs": [{"path": str(p), "sha256": file_sha256(p)} for p in inputs],
            "parameters": {**res.parameters, "start": args.start,
                           "wave_direction_from_deg": args.wave_direction,
                           "frame": args.frame,
                           "source": args.source,
                           "sensor_height_m": args.sensor_height},
            "power": res.power, "elapsed_s": round(time.perf_counter() - t0, 2),
            "qc": {k: v for k, v in rec.attrs.items() if k.startswith("qc_count_")}}
    atomic_write_bytes(folder / "provenance.json",
                       json.dumps(prov, indent=2, default=str).encode())


def build_validate(parser: argparse.ArgumentParser) -> Runner:
    """Add the options of ``estuarywaves validate`` to ``parser`` and return its runner.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser.

    Returns
    -------
    callable
        ``run(args, log) -> int``, the exit status.
    """
    parser.description = ("Measured statistics of a surface-elevation record (format detected "
                          "from its content) against the predictions for the sensor that "
                          "measured it, per block, pooled, with the power of the test.")
    _add_record_arguments(parser)
    _add_prediction_arguments(parser)

    def run(args, log) -> int:
        from estuarywaves.campaign.validation import validate_record
        from estuarywaves.cli.validate_inputs import validation_inputs
        from estuarywaves.io import read_elevation, read_spectra
        from estuarywaves.io._common import MissingUnitError
        from estuarywaves.runtime.atomic import staged_folder
        from estuarywaves.runtime.errors import DataError, UsageError

        if args.realisations < 1:
            raise UsageError(f"option --realisations: must be >= 1, got {args.realisations}")
        if args.components < 4:
            raise UsageError(f"option --components: must be >= 4, got {args.components}")
        if args.band is not None and not 0 < args.band[0] < args.band[1]:
            raise UsageError(f"option --band: need 0 < LO < HI, got {args.band}")
        if args.spread is not None and not args.spread > 0:
            raise UsageError(f"option --spread: must be > 0, got {args.spread}")
        if (args.wave_direction is not None or args.frame != "earth") and args.adcp is None:
            raise UsageError("options --wave-direction and --frame: only with --adcp")
        t0 = time.perf_counter()
        if args.sensor_height is not None and args.source != "pressure":
            raise UsageError("option --sensor-height: only with --source pressure")
        try:
            rec = read_elevation(args.record, start=args.start, units=args.units,
                                 source=args.source, sensor_height=args.sensor_height)
        except MissingUnitError as exc:
            raise DataError(f"{exc.path}: {exc.what}; give --units m (or cm, mm, ft)") from exc
        spectra = read_spectra(args.spectra) if args.spectra else None
        try:
            spread, currents = validation_inputs(args, spectra)
            res = validate_record(rec, spectra=spectra, depth=args.depth, sensor=args.sensor,
                                  block_s=args.block, n_realisations=args.realisations,
                                  seed=args.seed, n_components=args.components,
                                  band=None if args.band is None else tuple(args.band),
                                  spread=spread, currents=currents,
                                  include_suspect=args.include_suspect)
        except ValueError as exc:
            raise DataError(f"{args.record}: {exc}") from exc
        units = _units(res)
        with staged_folder(args.output, "option --output") as out:
            _write_outputs(out.path, res, units, rec, args, t0)
        print(res.summary.split("## Pooled")[0].rstrip())
        print(f"\nwritten to {args.output}/")
        return 0

    return run
