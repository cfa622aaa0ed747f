"""One schema for the campaign TOML and the command-line options (pydantic models).

Types are strict: an integer key rejects ``40.5`` and ``"40"``, a duration needs
its unit (``"30min"``, ``"-390days"``; a bare number is rejected), and every
range is checked.  The command-line options of ``analyze`` and ``demo`` are
merged into the same mapping before validation, so a flag and the matching
TOML key accept exactly the same values; the options of ``simulate`` and
``kernels`` are validated by :class:`SeaOptions`.

:func:`format_errors` turns a :class:`pydantic.ValidationError` into one line
naming the file and line (or the option) of the first bad value.
"""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Mapping
from typing import Annotated, Any, Literal

import pandas as pd
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)

__all__ = [
    "METHOD_NAMES",
    "MAX_COMPONENTS",
    "Depth",
    "Duration",
    "CampaignFile",
    "ElevationSection",
    "SeaOptions",
    "parse_duration",
    "parse_depth",
    "format_errors",
    "toml_key_line",
]

#: Surface continuations (see :mod:`estuarywaves.fielddata.extrapolation`).
METHOD_NAMES = ("polynomial", "shifted", "zero_shear")

#: Most random-sea components a command accepts (the kernels are N × N).
MAX_COMPONENTS = 2048


def parse_duration(value: object) -> _dt.timedelta:
    """A duration with its unit (``"30min"``, ``"-390days"``, ``"1h30min"``).

    Raises
    ------
    ValueError
        A bare number (no unit) or text pandas cannot read as a duration.
    """
    if isinstance(value, _dt.timedelta):
        return value
    if isinstance(value, bool) or not isinstance(value, str):
        raise ValueError(
            "expected a duration with its unit, such as '30min', '2h' or '-390days'"
        )
    text = value.strip()
    if re.fullmatch(r"[+-]?\d+(\.\d*)?", text):
        raise ValueError(f"duration {value!r} has no unit: write e.g. '{text}s' or '{text}min'")
    try:
        out = pd.Timedelta(text)
    except ValueError:
        raise ValueError(f"expected a duration such as '30min', got {value!r}") from None
    if pd.isna(out):
        raise ValueError(f"expected a duration such as '30min', got {value!r}")
    return out.to_pytimedelta()


def _parse_timestamp(value: object) -> object:
    if value is None or isinstance(value, _dt.datetime):
        return value
    if isinstance(value, _dt.date):
        return _dt.datetime(value.year, value.month, value.day)
    if isinstance(value, str):
        try:
            ts = pd.Timestamp(value)
        except ValueError:
            raise ValueError(
                f"expected a date/time such as '2020-02-12T06:00', got {value!r}"
            ) from None
        if pd.isna(ts):
            raise ValueError(f"expected a date/time such as '2020-02-12T06:00', got {value!r}")
        if ts.tzinfo is not None:
            ts = ts.tz_convert("UTC").tz_localize(None)
        return ts.to_pydatetime()
    raise ValueError(f"expected a date/time such as '2020-02-12T06:00', got {value!r}")


def parse_depth(value: object) -> float | Literal["deep"] | None:
    """Water depth: ``None`` (from the data), ``"deep"``, or a positive number of metres.

    Accepts the command-line text forms too (``"deep"``, ``"12.5"``).
    """
    if value is None:
        return None
    if isinstance(value, str):
        text = value.strip().lower()
        if text == "deep":
            return "deep"
        try:
            value = float(text)
        except ValueError:
            raise ValueError(
                f"expected a positive depth in metres or 'deep', got {value!r}"
            ) from None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"expected a positive depth in metres or 'deep', got {value!r}")
    if not float(value) > 0 or value != value or value == float("inf"):
        raise ValueError(f"expected a positive depth in metres or 'deep', got {value!r}")
    return float(value)


Duration = Annotated[_dt.timedelta, BeforeValidator(parse_duration)]
Timestamp = Annotated[_dt.datetime | None, BeforeValidator(_parse_timestamp)]
Depth = Annotated[float | Literal["deep"] | None, BeforeValidator(parse_depth)]
Method = Literal["polynomial", "shifted", "zero_shear"]
Frame = Literal["earth", "surface"]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


class _Section(BaseModel):
    # the docstring under each field is its description, and the configuration page's
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True,
                              use_attribute_docstrings=True)


class CampaignSection(_Section):
    """``[campaign]``: name, output folder (relative to the config file), seed."""

    name: str = "campaign"
    """The campaign's name, in the tables, the figures and the provenance."""
    output: str = "output/campaign"
    """Output folder, relative to the config file; written complete or left untouched."""
    seed: int = Field(0, ge=0)
    """Seed of every random number of the run; each sea state's own seed is derived from it and the
    sea state's index.
    """


def _check_timezone(value: object) -> str | None:
    if value is None:
        return None
    if not isinstance(value, str):
        raise ValueError(f"expected a time zone such as 'UTC' or 'UTC-04:00', got {value!r}")
    from estuarywaves.io.timezones import parse_timezone

    try:
        parse_timezone(value)
    except ValueError as exc:
        raise ValueError(str(exc).removeprefix("timezone: ")) from None
    return value


TimeZone = Annotated[str | None, BeforeValidator(_check_timezone)]


class SiteSection(_Section):
    """``[site]``: water depth in m, or ``"deep"``; absent: from the data.

    ``depth_source = "config"`` makes a numeric ``depth`` override the data
    (default ``"data"``: the ADCP's depth, then the buoy file's, then ``depth``).
    """

    depth: Depth = None
    """Water depth in m, or ``"deep"`` (the deep-water limit); absent: from the data (the ADCP's
    depth, then the buoy file's).
    """
    depth_source: Literal["data", "config"] = "data"
    """``"data"``: the ADCP's depth, then the buoy file's, then ``depth``; ``"config"``: a numeric
    ``depth`` overrides the data.
    """

    @model_validator(mode="after")
    def _check(self) -> SiteSection:
        if self.depth_source == "config" and not isinstance(self.depth, float):
            raise ValueError("depth_source = 'config' needs a numeric depth (m)")
        return self


class SpectraSection(_Section):
    """``[spectra]``: files, clock offset, time window, frequency band and frame.

    ``frame``: ``"earth"`` (a moored buoy: absolute frequencies) or
    ``"surface"`` (a sensor drifting with the surface current: SWIFT, a
    drifting Spotter); absent: what the file says (CDIP and NDBC: ``"earth"``),
    else ``"earth"``.  ``file_frames`` sets it per file (keys as in ``files``)
    where a campaign mixes them.
    """

    files: list[str] | str
    """Spectra files, relative to the config file, in any format
    :func:`estuarywaves.io.read_spectra` knows; concatenated in time (they must share a
    frequency grid).
    """
    time_offset: Duration = _dt.timedelta(0)
    """Added to the spectra's times (a duration with its unit, such as ``"-390days"``)."""
    start: Timestamp = None
    """Start of the window on the (offset) spectra times; absent: from the first spectrum."""
    end: Timestamp = None
    """End of the window on the (offset) spectra times; absent: to the last spectrum."""
    band_hz: list[FiniteFloat] = Field(default_factory=lambda: [0.04, 0.45], min_length=2,
                                       max_length=2)
    """Frequency band used, low and high, Hz."""
    timezone: TimeZone = None
    """Zone of the files' clock where the files do not state it: ``"UTC"``, ``"UTC-04:00"`` or an
    IANA name.
    """
    frame: Frame | None = None
    """``"earth"`` (a moored buoy: absolute frequencies) or ``"surface"`` (a sensor drifting with
    the surface current: SWIFT, a drifting Spotter); absent: what the file says (CDIP and NDBC:
    ``"earth"``), else ``"earth"``.
    """
    file_frames: dict[str, Frame] = Field(default_factory=dict)
    """The frame per file (keys as in ``files``), where a campaign mixes them: ``{ "swift.csv" =
    "surface" }``.
    """

    @model_validator(mode="after")
    def _check(self) -> SpectraSection:
        files = [self.files] if isinstance(self.files, str) else list(self.files)
        unknown = sorted(set(self.file_frames) - set(files))
        if unknown:
            raise ValueError(f"file_frames: {unknown[0]!r} is not one of the spectra files {files}")
        if not 0 < self.band_hz[0] < self.band_hz[1]:
            raise ValueError(f"band_hz: need 0 < low < high, got {list(self.band_hz)}")
        if self.start is not None and self.end is not None and self.start > self.end:
            raise ValueError(f"start {self.start} is after end {self.end}")
        return self


class AdcpSection(_Section):
    """``[adcp]``: files, bin geometry, flood direction, slack speed, top bins to drop."""

    files: list[str] | str
    """ADCP files, relative to the config file, in any format :func:`estuarywaves.io.read_adcp`
    knows.
    """
    geometry: dict[str, FiniteFloat | str] = Field(default_factory=dict)
    """Keywords of the ADCP reader: for a CMAR export ``instrument_height``, ``first_bin_range``
    and ``bin_size`` (m; required, the export does not carry them), for the others
    ``orientation``, ``transducer_depth``, ``instrument_height``, ``beam_angle``.
    """
    flood_direction: FiniteFloat | None = None
    """Direction the flood goes to, degrees clockwise from north; absent: the sense of the
    principal axis that correlates with the rising water level.
    """
    slack_speed: FiniteFloat = Field(0.05, ge=0.0)
    """Depth-mean speed (m/s) below which an ensemble is slack."""
    drop_top_bins: int = Field(0, ge=0)
    """Good bins to discard at the top of each profile (surface contamination)."""
    timezone: TimeZone = None
    """Zone of the ADCP clock where the file does not state it (``"UTC-04:00"`` for AST); a zone
    neither stated nor configured is an error.
    """


class PairingSection(_Section):
    """``[pairing]``: time tolerance and wave direction (``"measured"`` or degrees from)."""

    tolerance: Duration = _dt.timedelta(minutes=30)
    """Largest time between a spectrum and the ADCP ensemble it is paired with (never across a
    gap).
    """
    wave_direction: Literal["measured"] | FiniteFloat = "measured"
    """``"measured"`` (the energy-weighted mean direction of each spectrum) or a number: the
    degrees the waves come from, clockwise from north.
    """

    @model_validator(mode="after")
    def _check(self) -> PairingSection:
        if self.tolerance <= _dt.timedelta(0):
            raise ValueError(f"tolerance must be a positive duration, got {self.tolerance}")
        return self


class ProfilesSection(_Section):
    """``[profiles]``: surface continuations and their parameters."""

    methods: list[Method] = Field(default_factory=lambda: list(METHOD_NAMES), min_length=1)
    """The surface continuations of each profile (:mod:`estuarywaves.fielddata.extrapolation`):
    ``polynomial``, ``shifted``, ``zero_shear``.
    """
    primary: Method | None = None
    """The continuation of the per-phase risk table; absent: the first of ``methods``."""
    polynomial_degree: int = Field(7, ge=1, le=20)
    """Degree of the least-squares polynomial continuation (lowered for profiles with few bins)."""
    noise_m_s: FiniteFloat = Field(0.01, ge=0.0)
    """Velocity noise σ (m/s) of the bins: the shifted and zero-shear continuations smooth with ``s
    = n σ²`` (0: interpolate).
    """

    @model_validator(mode="after")
    def _check(self) -> ProfilesSection:
        if self.primary is not None and self.primary not in self.methods:
            raise ValueError(f"primary {self.primary!r} is not in methods {self.methods}")
        return self


class SimulationSection(_Section):
    """``[simulation]``: the Monte Carlo ensembles."""

    spectrum: Literal["measured", "jonswap"] = "measured"
    """``"measured"`` (the measured spectrum) or ``"jonswap"`` (its JONSWAP fit) for the random
    seas.
    """
    n_components: int = Field(128, ge=8, le=MAX_COMPONENTS)
    """Random-sea components of each Monte Carlo realisation."""
    realisations: int = Field(100, ge=0)
    """Monte Carlo records per prediction and sea state (0: no ensembles)."""
    duration_peak_periods: FiniteFloat = Field(897.0, ge=10.0)
    """Length of each record, in peak periods."""
    steps_per_peak_period: FiniteFloat | None = Field(None, ge=8.0)
    """Samples per peak period; absent: 8 samples per period of twice the highest frequency."""
    max_ensembles: int = Field(12, ge=0)
    """Sea states given a Monte Carlo ensemble: those where the shear matters most, the tidal
    phases taking turns.
    """
    short_crested: bool = True
    """Also the short-crested sea, with the buoy's directional spread, on the east-north current."""
    directions: int = Field(8, ge=1, le=64)
    """Short-crested: equal-probability directions per frequency bin."""
    short_crested_frequencies: Literal["file"] | Annotated[int, Field(ge=2, le=512)] = "file"
    """Short-crested frequency bins: ``"file"`` (one per frequency of the file in the band) or
    their number.
    """
    spreading: Literal["mem", "cos2s"] = "mem"
    """D(θ; f) from the moments a1 … b2: ``"mem"`` (maximum entropy) or ``"cos2s"``."""
    spread_s: FiniteFloat | None = Field(None, gt=0.0)
    """The cos-2s exponent s where the spectra carry no spread; absent: the short-crested
    analysis of such sea states is skipped.
    """
    exact_tails: bool = True
    """Exact second-order rogue probabilities and largest crests of every prediction."""
    exact_components: int = Field(32, ge=8, le=MAX_COMPONENTS)
    """Components of the exact second-order statistics."""
    reference_samples: int = Field(0, ge=0)
    """Above 0: line samples of an unbiased check of each exact rogue probability."""


class UncertaintySection(_Section):
    """``[uncertainty]``: the input uncertainties where the files do not state them.

    See :class:`estuarywaves.fielddata.input_uncertainty.UncertaintyDefaults`
    (the defaults and their sources in docs/uncertainty.md).  ``scale``
    multiplies every standard deviation (0: the inputs are exact).
    ``adcp_shapes``: the ADCP noise's modes, ``"effective"`` (the leading
    components of the bound waves' effective current under the noise, the
    default), ``"profile"`` (principal components of the continued profile under
    the noise) or ``"response"`` (the continuation's linear response to the bins
    at the measured profile; docs/uncertainty.md).
    """

    spectrum_dof: FiniteFloat = Field(32.0, gt=0.0)
    """Degrees of freedom of each band density of the spectra."""
    velocity_std_m_s: FiniteFloat = Field(0.02, ge=0.0)
    """Standard deviation (m/s) of the ensemble-mean velocity of an ADCP bin."""
    bin_depth_m: FiniteFloat = Field(0.1, ge=0.0)
    """Standard deviation (m) of the height of the bins below the surface."""
    depth_adcp_m: FiniteFloat = Field(0.1, ge=0.0)
    """Standard deviation (m) of a water depth taken from the ADCP."""
    depth_buoy_m: FiniteFloat = Field(0.5, ge=0.0)
    """Standard deviation (m) of a water depth taken from the buoy file."""
    depth_config_m: FiniteFloat = Field(1.0, ge=0.0)
    """Standard deviation (m) of a configured water depth."""
    direction_deg: FiniteFloat = Field(5.0, ge=0.0, le=90.0)
    """Standard deviation (degrees) of the mean wave direction against the current."""
    pairing: bool = True
    """Include the current's change over the pairing offset."""
    scale: FiniteFloat = Field(1.0, ge=0.0)
    """Multiplies every standard deviation (0: the inputs are exact)."""
    spectrum_draws: int = Field(4, ge=2, le=1000)
    """Draws of the spectrum's chi-squared noise per sea state."""
    adcp_shapes: Literal["effective", "profile", "response"] = "effective"
    """The ADCP noise's modes: ``"effective"`` (principal components of the bound waves'
    effective currents of noisy continuations), ``"profile"`` (principal components of the
    continued profile under the noise) or ``"response"`` (the continuation's linear response
    to the bins).
    """
    enabled: bool = True
    """Propagate the input uncertainties (false: no input intervals)."""


class RunSection(_Section):
    """``[run]``: workers and dask scheduler."""

    workers: int = Field(1, ge=1)
    """Worker processes; more than 1 runs the tasks on local workers."""
    scheduler: str = ""
    """Address of an existing dask scheduler (``"tcp://host:8786"``); empty: none."""
    force: bool = False
    """Run even when the estimated memory exceeds the limit."""


def _check_start(value: object) -> str | None:
    if value is None:
        return None
    if isinstance(value, _dt.datetime | _dt.date):
        return value.isoformat()
    _parse_timestamp(value)
    return str(value)


class ElevationSection(_Section):
    """``[elevation]``: surface-elevation records measured beside the spectra (optional).

    ``files`` (any format :func:`estuarywaves.io.read_elevation` knows), ``sensor``
    (overrides the kind the format implies), ``units``, ``timezone`` and ``start``
    (for records that do not state them), ``block`` (default: the spectra's
    interval, else 30 min) and ``align`` (where the spectrum time sits in its
    block); see :mod:`estuarywaves.campaign.measured_columns`.
    """

    files: list[str] | str = Field(default_factory=list)
    """Surface-elevation records measured beside the spectra, in any format
    :func:`estuarywaves.io.read_elevation` knows; empty: none.
    """
    sensor: Literal["fixed", "surface_following", "waverider", "spotter"] | None = None
    """The sensor that measured them: ``"fixed"``, ``"surface_following"``, ``"waverider"``,
    ``"spotter"``; absent: the kind the format implies.
    """
    units: Literal["m", "cm", "mm", "ft"] | None = None
    """Elevation unit of a text record that does not state it."""
    timezone: TimeZone = None
    """Zone of the records' clock where the file does not state it."""
    start: Annotated[str | None, BeforeValidator(_check_start)] = None
    """Time of t = 0 of a record timed in seconds (UTC, or with its offset)."""
    block: Duration | None = None
    """Length of the block of record matched with each spectrum; absent: the spectra's interval,
    else 30 min.
    """
    align: Literal["start", "centre", "end"] = "start"
    """Where the spectrum time sits in its block: ``"start"``, ``"centre"`` or ``"end"``."""

    @model_validator(mode="after")
    def _check(self) -> ElevationSection:
        if self.block is not None and self.block <= _dt.timedelta(0):
            raise ValueError(f"block must be a positive duration, got {self.block}")
        return self


class CampaignFile(_Section):
    """A whole campaign TOML file."""

    campaign: CampaignSection = Field(default_factory=CampaignSection)
    site: SiteSection = Field(default_factory=SiteSection)
    spectra: SpectraSection
    adcp: AdcpSection
    pairing: PairingSection = Field(default_factory=PairingSection)
    profiles: ProfilesSection = Field(default_factory=ProfilesSection)
    simulation: SimulationSection = Field(default_factory=SimulationSection)
    run: RunSection = Field(default_factory=RunSection)
    uncertainty: UncertaintySection = Field(default_factory=UncertaintySection)
    elevation: ElevationSection = Field(default_factory=ElevationSection)


class SeaOptions(_Section):
    """Options of ``kernels`` and ``simulate``: one JONSWAP sea on one profile."""

    model_config = ConfigDict(extra="ignore", strict=True, frozen=True)

    hs: FiniteFloat = Field(gt=0.0)
    omega_p: FiniteFloat = Field(gt=0.0)
    gamma: FiniteFloat = Field(ge=1.0, le=20.0)
    g: FiniteFloat = Field(gt=0.0)
    alpha: FiniteFloat = Field(gt=0.0)
    beta: FiniteFloat
    shear: FiniteFloat
    components: int = Field(ge=2, le=MAX_COMPONENTS)
    depth: Depth = None
    realisations: int = Field(1, ge=1)
    duration: FiniteFloat = Field(1.0, gt=0.0)
    seed: int = Field(0, ge=0)
    workers: int | None = Field(None, ge=1)
    surface_current: FiniteFloat = 0.0
    frame: Frame = "surface"


def _lower_first(text: str) -> str:
    return text[:1].lower() + text[1:] if text else text


def _message(err: Mapping[str, Any]) -> str:
    msg = str(err.get("msg", "invalid value"))
    msg = msg.removeprefix("Value error, ")
    msg = _lower_first(msg)
    if err.get("type") == "literal_error":
        expected = msg.removeprefix("input should be ")
        return f"unknown value {err.get('input')!r}; expected {expected}"
    if err.get("type") in ("missing",):
        return "required, not given"
    if err.get("type") == "extra_forbidden":
        return "unknown key"
    if "input" in err and err.get("type") not in ("value_error", "assertion_error"):
        msg += f", got {err['input']!r}"
    return msg


def _loc(err: Mapping[str, Any]) -> tuple[str, ...]:
    # drop union/type tags pydantic inserts (e.g. 'float', 'literal['measured']', list indexes)
    out = []
    for part in err.get("loc", ()):
        if isinstance(part, int):
            continue
        if "[" in str(part) or str(part) in ("float", "int", "str", "list[str]", "function-after"):
            continue
        out.append(str(part))
    return tuple(out)


def toml_key_line(text: str, section: str, key: str | None) -> int | None:
    """1-based line of ``key`` in ``[section]`` of a TOML text (or of the header), if found."""
    current = ""
    header_line = None
    for n, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        m = re.match(r"^\[\s*([A-Za-z0-9_.-]+)\s*\]", s)
        if m:
            current = m.group(1)
            if current == section:
                header_line = n
            continue
        if current == section and key and re.match(rf"^{re.escape(key)}\s*=", s):
            return n
    return header_line


def format_errors(
    exc: ValidationError,
    *,
    source: str | None = None,
    text: str | None = None,
    options: Mapping[tuple[str, ...], str] | None = None,
) -> tuple[str, bool]:
    """One line describing the first error of ``exc``.

    Parameters
    ----------
    exc : pydantic.ValidationError
    source : str, optional
        File name for configuration errors.
    text : str, optional
        The TOML text, to find the line of the bad key.
    options : mapping, optional
        ``(section, key)`` (or ``(key,)``) → option name for values that came
        from the command line.

    Returns
    -------
    message : str
    from_option : bool
        True when the bad value came from a command-line option.
    """
    errors = exc.errors()
    err = errors[0]
    loc = _loc(err)
    msg = _message(err)
    more = f" (and {len(errors) - 1} more problem(s))" if len(errors) > 1 else ""
    options = dict(options or {})
    for n in range(len(loc), 0, -1):
        if loc[:n] in options:
            return f"option {options[loc[:n]]}: {msg}{more}", True
    if not loc:
        return f"{source + ': ' if source else ''}{msg}{more}", False
    section, key = loc[0], (loc[1] if len(loc) > 1 else None)
    if err.get("type") == "extra_forbidden" and len(loc) == 1:
        name = f"unknown section [{section}]; known: " + ", ".join(CampaignFile.model_fields)
        msg, key_text = name, ""
    elif key is None:
        key_text = f"[{section}]"
    else:
        key_text = f"[{section}] {'.'.join(loc[1:])}"
        if err.get("type") == "extra_forbidden":
            known = _known_keys(section)
            msg = f"unknown key; known: {', '.join(known)}" if known else "unknown key"
    where = source or ""
    if text is not None and source:
        line = toml_key_line(text, section, key)
        if line is not None:
            where = f"{source}, line {line}"
    prefix = f"{where}: " if where else ""
    sep = ": " if key_text else ""
    return f"{prefix}{key_text}{sep}{msg}{more}", False


def _known_keys(section: str) -> list[str]:
    field = CampaignFile.model_fields.get(section)
    if field is None or field.annotation is None:
        return []
    return list(getattr(field.annotation, "model_fields", {}))
