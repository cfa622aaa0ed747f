"""The ``estuarywaves diagnose`` command: dispersion and weak-shear diagnostics.

Linear dispersion and weak-shear diagnostics for the model profiles of the
paper (exponential ``α = 2.5`` with ``β ∈ {−0.3, 0, 0.3}``, linear
``S = ±0.4``; nondimensional, ``g = 1``, ``ω_p = 1``) and, when the sample
data and the ADCP reader are available, for one ebb and one flood profile
of the CMAR ADCP record ``2019-01-17_Long_Beach.txt`` (dimensional,
``g = 9.81``).  Prints a table and writes to the output folder (default
``output/diagnose``), as a whole: ``shear_diagnostics.csv`` (units in the column
names, :mod:`estuarywaves.io.tables`; ``L`` and ``T`` are m and s on the measured
rows and the nondimensional units ``g = 1``, ``ω_p = 1`` on the model rows),
``shear_diagnostics.txt``, ``dispersion.png`` and ``provenance.json``.
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime as _dt
import json
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from estuarywaves._version import __version__
from estuarywaves.cli import options
from estuarywaves.cli.console import WarningLog
from estuarywaves.runtime.atomic import staged_folder

if TYPE_CHECKING:
    import pandas as pd

    from estuarywaves.physics.shear_diagnostics import ShearCase, ShearDiagnostics

Runner = Callable[[argparse.Namespace, WarningLog], int]

__all__ = [
    "DIAGNOSE_OUTPUT",
    "DiagnoseResult",
    "build_diagnose",
    "model_cases",
    "measured_cases",
    "run_diagnose",
]


#: Default output folder of ``estuarywaves diagnose``.
DIAGNOSE_OUTPUT = Path("output/diagnose")


#: CMAR ADCP record used by the demo and its bin geometry (sample_data/README.md).
ADCP_FILE = "2019-01-17_Long_Beach.txt"


ADCP_GEOMETRY = {"instrument_height": 0.5, "first_bin_range": 1.0, "bin_size": 1.0}


#: Zone of its clock (AST; the export does not say, CMAR documents it).
ADCP_TIMEZONE = "UTC-04:00"


def _case_depth(ds, index: int, depth: float | str | None) -> float | None:
    """Depth of a measured case: the given one, deep for ``"deep"``, else the ensemble's."""
    if depth == "deep":
        return None
    if isinstance(depth, float):
        return depth
    if "water_depth" in ds:
        h = float(ds["water_depth"].values[index])
        if np.isfinite(h) and h > 0:
            return h
    return None


def model_cases() -> list[ShearCase]:
    """The paper's nondimensional model profiles (``g = 1``, ``ω_p = 1``)."""
    from estuarywaves.physics.profiles import exponential, linear
    from estuarywaves.physics.shear_diagnostics import ShearCase

    cases = [
        ShearCase(f"exponential α=2.5 β={b:+.1f}", exponential(2.5, b), source="model")
        for b in (-0.3, 0.0, 0.3)
    ]
    cases += [ShearCase(f"linear S={s:+.1f}", linear(s), source="model") for s in (-0.4, 0.4)]
    return cases


def measured_cases(
    sample_dir: Path,
    *,
    peak_period: float = 8.0,
    method: str = "shifted",
    wave_from: float | None = None,
    g: float = 9.81,
    depth: float | str | None = None,
) -> tuple[list[ShearCase], list[str], dict[str, str]]:
    """One ebb and one flood profile of the CMAR sample record, along the wave direction.

    The ensembles with the strongest depth-mean flood and ebb current
    (:func:`estuarywaves.fielddata.tidal.tidal_phase`) are projected on the wave
    direction (:func:`estuarywaves.fielddata.pairing.along_wave_profile`) and continued to
    the surface (:func:`estuarywaves.fielddata.extrapolation.extrapolate`, surface frame).

    Parameters
    ----------
    sample_dir : Path
        Folder holding :data:`ADCP_FILE`.
    peak_period : float
        Peak period ``T_p`` (s) of the sea state assumed for the diagnostics.
    method : str
        Surface continuation (``"polynomial"``, ``"shifted"``, ``"zero_shear"``).
    wave_from : float, optional
        Wave direction, degrees clockwise from north, coming from; default: the
        waves travel along the flood axis.
    g : float
        Gravitational acceleration, m/s².

    Returns
    -------
    cases : list of ShearCase
        Empty when the data or the reader are not available.
    notes : list of str
        What was done or why the measured rows were skipped.
    inputs : dict
        Input file name → SHA-256, for provenance.
    """
    from estuarywaves.campaign.report import file_sha256
    from estuarywaves.physics.shear_diagnostics import ShearCase

    path = Path(sample_dir) / ADCP_FILE
    if not path.is_file():
        return [], [f"measured profiles skipped: {path} not found"], {}
    try:
        from estuarywaves.fielddata import extrapolation, pairing, tidal
        from estuarywaves.io import read_adcp
    except ImportError as exc:
        return [], [f"measured profiles skipped: ADCP reader not available ({exc})"], {}
    notes: list[str] = []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ds = read_adcp(path, timezone=ADCP_TIMEZONE, **ADCP_GEOMETRY)
            phase = tidal.tidal_phase(ds)
        notes += [f"{path.name}: {w.message}" for w in caught
                  if not issubclass(w.category, DeprecationWarning)]
    except (ValueError, OSError) as exc:
        return [], [f"measured profiles skipped: {exc}"], {}
    flood_to = float(phase.attrs["flood_axis_direction_deg"])
    wdir = (flood_to + 180.0) % 360.0 if wave_from is None else float(wave_from)
    omega_p = 2.0 * np.pi / float(peak_period)
    u_major = np.asarray(phase["u_major"].values, dtype=float)
    cases: list[ShearCase] = []
    for label, idx in (("ebb", int(np.nanargmin(u_major))), ("flood", int(np.nanargmax(u_major)))):
        when = np.datetime_as_string(ds["time"].values[idx], unit="m")
        z, u = pairing.along_wave_profile(ds, idx, wdir)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ext = extrapolation.extrapolate(z, u, method=method, g=g, omega=np.array([omega_p]))
        notes += [f"{label} {when}: {w.message}" for w in caught
                  if not issubclass(w.category, DeprecationWarning)]
        src = (
            f"{path.name} ensemble {idx} ({when} UTC, depth-mean {u_major[idx]:+.2f} m/s "
            f"along the flood axis), {z.size} bins from z = {z[0]:.1f} to {z[-1]:.1f} m, "
            f"'{method}' continuation to the surface"
        )
        h = _case_depth(ds, idx, depth)
        src += "; deep water" if h is None else f"; depth {h:.1f} m"
        cases.append(
            ShearCase(f"ADCP {label} {when[5:]}", ext.profile, g=g, omega_p=omega_p, source=src,
                      depth=h)
        )
    notes.append(
        f"measured rows: waves from {wdir:.0f}° (travelling along the flood axis, "
        f"{flood_to:.0f}°), Tp = {peak_period:g} s, g = {g:g} m/s², U'(0) in 1/s"
    )
    return cases, notes, {path.name: file_sha256(path)}


def build_diagnose(parser: argparse.ArgumentParser) -> Runner:
    parser.description = (
        "Linear dispersion and weak-shear diagnostics on sample current profiles: "
        "k(ωp)/k0 from the Rayleigh equation, the first-order estimate δω(ωp), max|δ| over "
        "the band of estuarywaves.physics.shear_diagnostics.DELTA_BAND (0.5 ≤ ω/ωp ≤ 3), "
        "the surface shear "
        "U'(0) and the critical layers found over SCAN_BAND (0.3 ≤ ω/ωp ≤ 5).  Model "
        "profiles are nondimensional (g = 1, ωp = 1); ADCP profiles (from the sample data, "
        "when present) are in SI units.  Writes a CSV and text table, a PNG figure and a "
        "provenance JSON to the output folder."
    )
    parser.add_argument(
        "--output", "-o", type=Path, default=DIAGNOSE_OUTPUT,
        help="output folder (created if needed; default: %(default)s)",
    )
    parser.add_argument(
        "--sample-data", type=Path, default=Path("sample_data"),
        help="folder with the sample data files (default: %(default)s)",
    )
    parser.add_argument(
        "--peak-period", type=float, default=8.0,
        help="peak period Tp in s assumed for the ADCP profiles (default: %(default)s)",
    )
    parser.add_argument(
        "--extrapolation", choices=("polynomial", "shifted", "zero_shear"), default="shifted",
        help="continuation of the ADCP profiles to the surface (default: %(default)s)",
    )
    parser.add_argument(
        "--wave-from", type=float, default=None,
        help="wave direction for the ADCP profiles, degrees from north, coming from "
        "(default: waves travel along the flood axis)",
    )
    parser.add_argument(
        "--no-measured", action="store_true", help="only the model profiles (skip the ADCP rows)"
    )
    parser.add_argument("--no-figure", action="store_true", help="do not write the PNG figure")
    options.add_depth_option(
        parser, help="water depth in m of the ADCP profiles' rows, used in place of the "
        "record's measured depth, or 'deep' (default: the measured depth of each ensemble; the "
        "model rows are always for deep water)")
    return _run_diagnose


@dataclass(frozen=True)
class DiagnoseResult:
    """What :func:`run_diagnose` computed and wrote."""

    cases: list[ShearCase]
    diagnostics: list[ShearDiagnostics]
    table: pd.DataFrame
    text: str
    notes: list[str]
    written: list[Path]


def run_diagnose(
    output: Path,
    *,
    sample_data: Path = Path("sample_data"),
    peak_period: float = 8.0,
    extrapolation: str = "shifted",
    wave_from: float | None = None,
    measured: bool = True,
    figure: bool = True,
    depth: float | str | None = None,
) -> DiagnoseResult:
    """Diagnostics of the model (and sample ADCP) profiles, written to ``output`` as a whole.

    See the module docstring for the files; the options are those of
    ``estuarywaves diagnose --help``.  ``depth`` (m, ``"deep"`` or None: the
    ensemble's measured depth) applies to the ADCP rows and is recorded in the
    provenance; the model rows are for deep water.
    """
    from estuarywaves.runtime.errors import UsageError

    if not (np.isfinite(peak_period) and peak_period > 0):
        raise UsageError(f"option --peak-period: must be > 0 s, got {peak_period}")
    with staged_folder(output, "option --output") as stage:
        res = _diagnose(stage.path, sample_data=sample_data, peak_period=peak_period,
                        extrapolation=extrapolation, wave_from=wave_from, measured=measured,
                        figure=figure, depth=depth)
    return dataclasses.replace(res, written=[stage.final(p) for p in res.written])


def _diagnose(
    out: Path,
    *,
    sample_data: Path,
    peak_period: float,
    extrapolation: str,
    wave_from: float | None,
    measured: bool,
    figure: bool,
    depth: float | str | None,
) -> DiagnoseResult:
    from estuarywaves.campaign.report import write_text
    from estuarywaves.io.tables import write_csv
    from estuarywaves.physics.shear_diagnostics import (
        DELTA_BAND,
        SCAN_BAND,
        diagnostics_table,
        format_table,
    )
    from estuarywaves.physics.shear_diagnostics import shear_diagnostics as diagnose_case

    cases = model_cases()
    notes: list[str] = []
    inputs: dict[str, str] = {}
    if not measured:
        notes.append("measured profiles skipped: --no-measured")
    else:
        more, notes, inputs = measured_cases(
            sample_data, peak_period=peak_period, method=extrapolation, wave_from=wave_from,
            depth=depth,
        )
        cases += more
    diags = [diagnose_case(c) for c in cases]
    table = diagnostics_table(diags)
    text = format_table(table)
    written = [
        write_csv(out / "shear_diagnostics.csv", table, length="L", time="T"),
        write_text(out / "shear_diagnostics.txt", text + "\n"),
    ]
    if figure:
        from estuarywaves.plotting import plot_profiles_and_dispersion, save_figure

        fig = plot_profiles_and_dispersion(cases, diags)
        written.append(save_figure(fig, out / "dispersion.png"))
    prov = {
        "command": "estuarywaves diagnose",
        "package_version": __version__,
        "numpy_version": np.__version__,
        "created_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "parameters": {
            "peak_period_s": peak_period,
            "extrapolation": extrapolation,
            "wave_from_deg": wave_from,
            "measured": measured,
            "depth": depth,
            "delta_band_omega_over_omega_p": list(DELTA_BAND),
            "scan_band_omega_over_omega_p": list(SCAN_BAND),
        },
        "cases": [{"name": c.name, "source": c.source, "g": c.g, "omega_p": c.omega_p}
                  for c in cases],
        "input_sha256": inputs,
        "notes": notes,
    }
    written.append(write_text(out / "provenance.json", json.dumps(prov, indent=2) + "\n"))
    return DiagnoseResult(cases, diags, table, text, notes, written)


def _run_diagnose(args: argparse.Namespace, log: WarningLog) -> int:
    res = run_diagnose(
        args.output,
        sample_data=args.sample_data,
        peak_period=args.peak_period,
        extrapolation=args.extrapolation,
        wave_from=args.wave_from,
        measured=not args.no_measured,
        figure=not args.no_figure,
        depth=options.depth_from_args(args),
    )
    print("Linear dispersion and weak-shear diagnostics (model rows: g = 1, ωp = 1)")
    print(res.text)
    for n in res.notes:
        print(f"note: {n}")
    for p in res.written:
        print(f"wrote {p}")
    return 0
