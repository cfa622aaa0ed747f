"""Tables as CSV files: the unit of every column in its name, written atomically.

Column names of the written tables follow one convention: ``name [unit]`` for
every numeric column (``hs_m [m]``, ``surface_shear [1/s]``,
``omega_p [rad/s]``), ``[-]`` for dimensionless numbers (ratios, skewness,
probabilities, counts, identifiers) and ``[UTC]`` for times; text and
true/false columns carry no unit.  ``name`` is the column's name in the
DataFrame the Python API returns, so :func:`strip_units` turns the header of a
file read back with :func:`pandas.read_csv` into those names.

Units are templates in ``{L}`` (length) and ``{T}`` (time): ``m`` and ``s``
for field data; the nondimensional commands (``kernels``, ``simulate`` with
the default ``g = 1``) write ``L`` and ``T``, the units in which ``--g`` is
given.
"""

from __future__ import annotations

import os
import re
import warnings
from collections.abc import Iterable
from pathlib import Path

import pandas as pd

from estuarywaves.runtime.atomic import atomic_write_bytes

#: pandas before 3.1 reads some doubles one ulp off with its default parser; "round_trip"
#: reads every value written at full precision back exactly (3.1 is exact and deprecates it).
_EXACT_FLOATS = ({"float_precision": "round_trip"}
                 if tuple(int(x) for x in pd.__version__.split(".")[:2]) < (3, 1) else {})

__all__ = [
    "COLUMN_UNITS",
    "NO_UNIT",
    "unit_of",
    "with_units",
    "strip_units",
    "write_csv",
    "read_table",
    "unit_system",
]

_DIMLESS = "-"

#: Column name → unit template (``{L}`` length, ``{T}`` time, ``-`` dimensionless).
COLUMN_UNITS: dict[str, str] = {
    # identifiers, counts and times
    "index": _DIMLESS, "i": _DIMLESS, "j": _DIMLESS, "component": _DIMLESS,
    "time": "UTC", "sea_states": _DIMLESS, "ensembles": _DIMLESS,
    "invalid_sea_states": _DIMLESS, "critical_pairs": _DIMLESS, "resonant_pairs": _DIMLESS,
    "mc_crests": _DIMLESS, "mc_rogue_count": _DIMLESS, "mc_realisations": _DIMLESS,
    "omission_flagged": _DIMLESS, "n_bins": _DIMLESS, "flag": _DIMLESS,
    # sea state and site
    "hs_m": "{L}", "hs": "{L}", "hs_mean_m": "{L}", "tp_s": "{T}", "fp": "Hz",
    "wave_dir_from_deg": "deg", "depth_m": "{L}", "depth": "{L}", "depth_mean_m": "{L}",
    "z_top_m": "{L}", "surface_current_m_s": "{L}/{T}",
    "omega_p": "rad/{T}", "omega": "rad/{T}", "omega_i": "rad/{T}", "omega_j": "rad/{T}",
    "k": "1/{L}", "k_i": "1/{L}", "k_j": "1/{L}", "g": "{L}/{T}^2",
    "amplitude": "{L}", "frequency": "Hz", "density": "m^2/Hz",
    # JONSWAP fits
    "gamma": _DIMLESS, "sigma_a": _DIMLESS, "sigma_b": _DIMLESS, "r2": _DIMLESS,
    "nrmse": _DIMLESS, "m0_rel_error": _DIMLESS, "jonswap_gamma": _DIMLESS,
    "jonswap_r2": _DIMLESS,
    # shear, dispersion and second order
    "kp_shift": _DIMLESS, "steepness": _DIMLESS, "delta_max": _DIMLESS,
    "surface_shear": "1/{T}", "surface_shear_mean_1_s": "1/{T}",
    "a_plus_mm": "1/{L}", "a_minus_mm": "1/{L}", "a_plus": "1/{L}", "a_minus": "1/{L}",
    "kp_h": _DIMLESS, "ursell": _DIMLESS, "stokes_ratio": _DIMLESS,
    "shear_fraction_above": _DIMLESS, "k_ratio_peak": _DIMLESS,
    "delta_omega_peak": _DIMLESS, "max_abs_delta": _DIMLESS, "dU0": "1/{T}",
    "dU0_scaled": _DIMLESS, "k_rel_error": _DIMLESS, "critical_energy": _DIMLESS,
    "resonant_energy": _DIMLESS,
    # statistics
    "nb_skewness": _DIMLESS, "nb_rogue": _DIMLESS, "mc_skewness": _DIMLESS,
    "mc_kurtosis": _DIMLESS, "mc_rogue": _DIMLESS, "forristall_rogue": _DIMLESS,
    "nb_skewness_change": _DIMLESS, "nb_rogue_ratio": _DIMLESS,
    "mc_skewness_change": _DIMLESS, "mc_rogue_ratio": _DIMLESS,
    "omission_skewness": _DIMLESS, "omission_rogue": _DIMLESS,
    # short-crested seas and the veering of the current
    "short_crested_sea_states": _DIMLESS, "spreading_skewness_ratio": _DIMLESS,
    "shear_wave_angle_deg": "deg", "veering_total_deg": "deg",
    "shear_wave_angle_mean_deg": "deg", "veering_total_mean_deg": "deg",
    "shear_along_1_s": "1/{T}", "shear_cross_1_s": "1/{T}", "z_effective_m": "{L}",
    # frames of measurement: the Doppler shift, blocking and the current effect
    "surface_current_along_m_s": "{L}/{T}", "surface_current_cross_m_s": "{L}/{T}",
    "surface_current_along_mean_m_s": "{L}/{T}", "doppler_peak": _DIMLESS,
    "tp_intrinsic_s": "{T}", "tp_absolute_s": "{T}", "blocked_share": _DIMLESS,
    "blocked_flagged": _DIMLESS, "surface_current_along": "{L}/{T}",
    "tp_intrinsic": "{T}", "tp_absolute": "{T}",
    "nb_skewness_current_change": _DIMLESS, "mc_skewness_current_change": _DIMLESS,
    "nb_rogue_current_ratio": _DIMLESS, "mc_rogue_current_ratio": _DIMLESS,
    "nb_skewness_u0_change": _DIMLESS, "mc_skewness_u0_change": _DIMLESS,
    # exact second-order statistics (estuarywaves.campaign.exact_statistics)
    "exact_skewness": _DIMLESS, "exact_rogue": _DIMLESS, "exact_largest_crest_1000": _DIMLESS,
    "exact_components": _DIMLESS, "exact_cutoff_hz": "Hz",
    "exact_nonlinearity": _DIMLESS, "mc_rogue_exact": _DIMLESS,
    "mc_rogue_z": _DIMLESS, "exact_skewness_change": _DIMLESS, "exact_rogue_ratio": _DIMLESS,
    "exact_largest_crest_1000_change": _DIMLESS, "exact_skewness_current_change": _DIMLESS,
    "exact_rogue_current_ratio": _DIMLESS, "exact_largest_crest_1000_current_change": _DIMLESS,
    "exact_skewness_u0_change": _DIMLESS, "exact_rogue_u0_change": _DIMLESS,
    "exact_largest_crest_change": _DIMLESS, "exact_largest_crest": _DIMLESS,
    "mc_rogue_z_shear": _DIMLESS, "mc_rogue_z_no_shear": _DIMLESS,
    "exact_rogue_cut3": _DIMLESS, "exact_rogue_cut4": _DIMLESS,
    "exact_rogue_double_n": _DIMLESS, "exact_rogue_reference": _DIMLESS,
    **{f"sensitivity_{case}_{what}": _DIMLESS for case in ("cut3", "cut4", "double_n")
       for what in ("rogue_change", "ratio_change", "sea_states")},
}

# measured elevation records beside the predictions (estuarywaves.campaign.measured_columns)
COLUMN_UNITS.update({
    "measured_block_start": "UTC", "measured_samples": _DIMLESS,
    "measured_good_samples": _DIMLESS, "measured_hs_m": "{L}", "measured_skewness": _DIMLESS,
    "measured_kurtosis": _DIMLESS, "measured_crests": _DIMLESS,
    "measured_rogue_count": _DIMLESS, "measured_rogue": _DIMLESS,
    "measured_largest_crest_over_hs": _DIMLESS, "measured_sea_states": _DIMLESS,
    "measured_hs_mean_m": "{L}", "predicted_skewness_nb": _DIMLESS,
    "measured_minus_predicted_skewness": _DIMLESS, "predicted_skewness_sensor": _DIMLESS,
    "measured_minus_predicted_skewness_sensor": _DIMLESS,
    **{f"measured_qc_{reason}": _DIMLESS for reason in (
        "missing", "file_flag", "gap", "spike", "flat", "acceleration", "range")},
})

# input uncertainty (estuarywaves.fielddata.input_uncertainty, estuarywaves.campaign.uncertainty)
COLUMN_UNITS.update({
    "input_spectrum_dof": _DIMLESS, "input_velocity_std_m_s": "{L}/{T}",
    "input_bin_depth_m": "{L}", "input_depth_m": "{L}", "input_direction_deg": "deg",
    "input_pairing_m_s": "{L}/{T}", "input_scale": _DIMLESS,
    "exact_rogue_current_ratio": _DIMLESS, "exact_rogue_shear": _DIMLESS,
    "exact_largest_crest_current_change": _DIMLESS,
    "difference": _DIMLESS, "df": _DIMLESS, "p_value": _DIMLESS,
    "ebb_sea_states": _DIMLESS, "flood_sea_states": _DIMLESS, "sea_states": _DIMLESS,
    "input_std_mean": _DIMLESS, "interval_half_width": _DIMLESS,
    **{f"share_{k}": _DIMLESS for k in ("spectrum", "adcp", "bin_depth", "depth", "direction",
                                        "pairing", "sea_states")},
})

#: True/false and text columns: never a unit, even when every value is missing (NaN).
NO_UNIT: frozenset[str] = frozenset({
    "valid", "ensemble", "jonswap_ok", "ok", "omission_flag", "omitted_sum",
    "omitted_difference", "profile", "phase", "depth_source", "jonswap_flags", "flags",
    "validity", "validity_note", "continuation_note", "error", "reason", "case", "source",
    "tide", "method", "spreading_source", "spreading_note", "sea", "frame",
    "shear_reference", "current_reference",
}) | {"measured_file", "measured_sensor", "measured_reason", "sensor_prediction_note"}

#: Prefixes and suffixes that keep the unit of the column they qualify.
_PREFIXES = ("deep_", "sc_", "lc_", "current_")
_SUFFIXES = ("_lo", "_hi", "_se", "_std", "_mean", "_max", "_no_shear", "_shear", "_input",
             "_sampling")

_LABEL = re.compile(r"^(?P<name>.*?) \[(?P<unit>[^\[\]]*)\]$")


def unit_of(name: str) -> str | None:
    """The unit template of column ``name``, or ``None`` when it is not known.

    A name not in :data:`COLUMN_UNITS` takes the unit of the column it
    qualifies: ``deep_``, ``sc_`` (short-crested), ``lc_`` (long-crested) or ``current_`` in
    front, ``_lo``, ``_hi``, ``_se``, ``_std``, ``_mean``, ``_max``, ``_no_shear`` or
    ``_shear`` behind.
    """
    if name in COLUMN_UNITS:
        return COLUMN_UNITS[name]
    for prefix in _PREFIXES:
        if name.startswith(prefix):
            return unit_of(name[len(prefix):])
    for suffix in _SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit_of(name[: -len(suffix)])
    return None


def unit_system(g: float) -> tuple[str, str]:
    """Length and time unit names for a gravity ``g``: metres and seconds for 9.81 m/s²."""
    return ("m", "s") if abs(float(g) - 9.81) < 0.05 else ("L", "T")


def with_units(
    df: pd.DataFrame, *, length: str = "m", time: str = "s",
    units: dict[str, str] | None = None, strict: bool = False,
) -> pd.DataFrame:
    """A copy of ``df`` whose numeric and time columns are named ``name [unit]``.

    The header depends on the column names only, never on the values (an
    empty table has the header of a full one); text and true/false columns
    keep their names.

    Parameters
    ----------
    df : DataFrame
    length, time : str
        What ``{L}`` and ``{T}`` in the unit templates stand for.
    units : dict, optional
        Units for columns not in :data:`COLUMN_UNITS` (same templates).
    strict : bool
        Raise on a numeric column whose unit is not known; otherwise it keeps
        its name and a warning says so.

    Raises
    ------
    KeyError
        With ``strict``, a numeric or time column whose unit is not known.
    """
    extra = units or {}
    names = {}
    for col in df.columns:
        if col in NO_UNIT and col not in extra:
            continue
        template = extra.get(col, unit_of(str(col)))
        if template is None:
            if df[col].dtype.kind in "fiucmM":
                message = f"no unit known for numeric column {col!r}"
                if strict:
                    raise KeyError(message)
                warnings.warn(f"{message}; written without one", stacklevel=2)
            continue
        names[col] = f"{col} [{template.format(L=length, T=time)}]"
    return df.rename(columns=names)


def strip_units(columns: Iterable[str]) -> list[str]:
    """Column names without their ``" [unit]"`` (the names of the Python API)."""
    out = []
    for c in columns:
        m = _LABEL.match(str(c))
        out.append(m.group("name") if m else str(c))
    return out


def write_csv(
    path: str | os.PathLike[str], df: pd.DataFrame, *, length: str = "m", time: str = "s",
    units: dict[str, str] | None = None, float_format: str | None = None,
) -> Path:
    """Write ``df`` as CSV (pandas' writer) with units in the header, atomically.

    See :func:`with_units` for the header and :func:`estuarywaves.runtime.atomic.atomic_write_bytes`
    for the write; ``float_format`` (e.g. ``"%.6g"``) rounds the numbers, the
    default writes them at full precision.
    """
    text = with_units(df, length=length, time=time, units=units).to_csv(
        index=False, float_format=float_format)
    return atomic_write_bytes(path, text.encode("utf-8"))


def read_table(path, *, parse_dates: Iterable[str] = ("time",)) -> pd.DataFrame:
    """Read a table written by :func:`write_csv`, with the column names of the Python API.

    Parameters
    ----------
    path : path or file-like
        What :func:`pandas.read_csv` accepts.
    parse_dates : iterable of str
        Columns (names without units) read as times, where present.
    """
    df = pd.read_csv(path, **_EXACT_FLOATS)
    df.columns = strip_units(df.columns)
    for col in parse_dates:
        if col in df:
            df[col] = pd.to_datetime(df[col])
    return df
