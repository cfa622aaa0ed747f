"""``estuarywaves validate``: measured statistics of an elevation record against predictions.

Writes, atomically into ``--output``: ``validation_blocks.csv`` (one row per
block), ``validation_crest_blocks.csv`` and ``validation_crest.csv`` (crest
exceedance per block and pooled, measured with Wilson intervals and each
prediction), ``validation_pooled.csv`` (χ² and z per model),
``crest_exceedance.png``, ``skewness_blocks.png``, ``summary.md`` (with the power
statement) and ``provenance.json``.  See :mod:`estuarywaves.campaign.validation`.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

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


def build_validate(parser: argparse.ArgumentParser):
    """Options of ``estuarywaves validate``; returns its runner."""
    parser.description = ("Measured statistics of a surface-elevation record (format detected "
                          "from its content) against the predictions for the sensor that "
                          "measured it, per block, pooled, with the power of the test.")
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
    parser.add_argument("--realisations", type=int, default=16,
                        help="Monte Carlo records per block (default: 16)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    parser.add_argument("--output", type=Path, default=Path("validation"),
                        help="output folder (default: ./validation)")

    def run(args, log) -> int:
        from estuarywaves._version import __version__
        from estuarywaves.campaign.report import file_sha256
        from estuarywaves.campaign.validation import validate_record
        from estuarywaves.io import read_elevation, read_spectra
        from estuarywaves.io.tables import write_csv
        from estuarywaves.plotting.common import save_figure
        from estuarywaves.plotting.validation import plot_crest_exceedance, plot_skewness_blocks
        from estuarywaves.runtime.atomic import atomic_write_bytes, staged_folder
        from estuarywaves.runtime.errors import DataError, UsageError

        if args.realisations < 1:
            raise UsageError(f"option --realisations: must be >= 1, got {args.realisations}")
        t0 = time.perf_counter()
        if args.sensor_height is not None and args.source != "pressure":
            raise UsageError("option --sensor-height: only with --source pressure")
        rec = read_elevation(args.record, start=args.start, units=args.units,
                             source=args.source, sensor_height=args.sensor_height)
        spectra = read_spectra(args.spectra) if args.spectra else None
        try:
            res = validate_record(rec, spectra=spectra, depth=args.depth, sensor=args.sensor,
                                  block_s=args.block, n_realisations=args.realisations,
                                  seed=args.seed)
        except ValueError as exc:
            raise DataError(f"{args.record}: {exc}") from exc
        units = {"block_start": "UTC", "n_samples": "-", "n_good": "-", "hs_m": "m",
                 "hs_spectrum_m": "m", "tp_s": "s", "steepness": "-", "n_crests": "-",
                 "largest_crest_m": "m", "largest_crest_over_hs": "-", "welch_dof": "-",
                 "mc_dt_s": "s", "level": "-", "n_exceed": "-", "measured": "-",
                 "measured_lo": "-", "measured_hi": "-", "n_blocks": "-", "chi2": "-",
                 "chi2_p": "-", "mean_difference": "-", "mean_difference_se": "-",
                 "z_score": "-", "mc_skewness": "-"}
        for df in (res.blocks, res.crest, res.crest_blocks, res.pooled):
            for c in df.columns:
                if c.startswith(("measured_", "predicted_", "pred_")):
                    units.setdefault(c, "-")
        with staged_folder(args.output, "option --output") as out:
            write_csv(out.path / "validation_blocks.csv", res.blocks, units=units)
            write_csv(out.path / "validation_crest_blocks.csv", res.crest_blocks, units=units)
            write_csv(out.path / "validation_crest.csv", res.crest, units=units)
            write_csv(out.path / "validation_pooled.csv", res.pooled, units=units)
            if not res.crest.empty:
                save_figure(plot_crest_exceedance(res.crest), out.path / "crest_exceedance.png")
                valid = res.blocks[res.blocks["valid"]]
                save_figure(plot_skewness_blocks(valid, res.parameters["sensor"]),
                            out.path / "skewness_blocks.png")
            atomic_write_bytes(out.path / "summary.md", res.summary.encode())
            inputs = [args.record] + ([args.spectra] if args.spectra else [])
            prov = {"command": "estuarywaves validate", "version": __version__,
                    "inputs": [{"path": str(p), "sha256": file_sha256(p)} for p in inputs],
                    "parameters": {**res.parameters, "start": args.start,
                                   "source": args.source,
                                   "sensor_height_m": args.sensor_height},
                    "power": res.power, "elapsed_s": round(time.perf_counter() - t0, 2),
                    "qc": {k: v for k, v in rec.attrs.items() if k.startswith("qc_count_")}}
            atomic_write_bytes(out.path / "provenance.json",
                               json.dumps(prov, indent=2, default=str).encode())
        print(res.summary.split("## Pooled")[0].rstrip())
        print(f"\nwritten to {args.output}/")
        return 0

    return run
