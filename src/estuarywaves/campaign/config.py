"""Campaign configuration: a small TOML file, validated before any long computation.

Every key, with its type, default and meaning, is on the documentation's
configuration page, generated from :mod:`estuarywaves.campaign.schema`.  Example
(every key but the two file lists has a default)::

    [campaign]
    name = "Long Beach demo"
    output = "output/campaign"        # relative to the config file
    seed = 1

    [site]
    depth = 20.0                     # optional: metres, or "deep"; absent: from the data
    depth_source = "data"            # "config": the numeric depth overrides the data

    [spectra]
    files = ["waves.nc", "swift.csv"]  # any format estuarywaves.io.read_spectra knows
    time_offset = "0s"               # added to the spectra's times; durations need a unit
    timezone = "UTC"                 # zone of the file's clock where the file does not say
    start = "2020-02-12"             # optional window on the (offset) spectra times
    end = "2020-02-14"
    band_hz = [0.04, 0.45]           # frequency band used, Hz
    frame = "earth"                  # "earth" (moored) or "surface" (drifting); absent:
                                     # what the file says (CDIP, NDBC: earth), else earth
    file_frames = { "swift.csv" = "surface" }   # optional: per file, where they are mixed

    [adcp]
    files = ["adcp.txt"]
    geometry = { instrument_height = 0.5, first_bin_range = 1.0, bin_size = 1.0 }
    flood_direction = 45.0           # degrees the flood goes to (optional)
    slack_speed = 0.05               # m/s
    drop_top_bins = 0                # good bins to discard at the top (surface contamination)
    timezone = "UTC-04:00"           # zone of the ADCP clock where the file does not say

    [pairing]
    tolerance = "30min"
    wave_direction = "measured"      # or a number: degrees the waves come from

    [profiles]
    methods = ["polynomial", "shifted", "zero_shear"]
    primary = "polynomial"           # the method of the per-phase risk table
    polynomial_degree = 7
    noise_m_s = 0.01                 # velocity noise: smoothing spline s = n σ² (0: interpolate)

    [simulation]
    spectrum = "measured"            # or "jonswap" (the fit)
    n_components = 128
    realisations = 100
    duration_peak_periods = 897
    steps_per_peak_period = 40       # optional; default: 8 samples per period of 2 ω_max
    max_ensembles = 12               # sea states given a Monte Carlo ensemble
    short_crested = true             # also the short-crested sea on the vector current
    directions = 8                   # short-crested: components per frequency bin
    short_crested_frequencies = "file"  # frequency bins: the file's in the band, or a number
    spreading = "mem"                # D(θ; f) from a1..b2: "mem" or "cos2s"
    spread_s = 10                    # optional: cos-2s s where the spectra carry no spread
    exact_tails = true               # exact rogue probabilities of every prediction
    exact_components = 32            # components of the exact statistics
    reference_samples = 0            # > 0: line-sampling check of each exact rogue probability

    [uncertainty]                    # input uncertainties where the files do not state them
    spectrum_dof = 32                # degrees of freedom of each band density
    velocity_std_m_s = 0.02          # ensemble-mean noise of an ADCP bin
    bin_depth_m = 0.1                # height of the bins below the surface
    depth_adcp_m = 0.1               # water depth, by its source (adcp, buoy, config)
    depth_buoy_m = 0.5
    depth_config_m = 1.0
    direction_deg = 5.0              # mean wave direction against the current
    pairing = true                   # the current's change over the pairing offset
    scale = 1.0                      # multiplies every standard deviation (0: exact inputs)
    spectrum_draws = 4               # draws of the spectrum's chi-squared noise per sea state
    adcp_shapes = "effective"        # ADCP modes: effective, profile, response (docs/uncertainty)
    enabled = true                   # false: no input intervals

    [run]
    workers = 1                      # > 1: a local dask cluster
    scheduler = ""                   # address of an existing dask scheduler
    force = false                    # run even when the estimated memory exceeds the limit

    [elevation]                      # optional: measured surface-elevation records
    files = ["record.csv"]           # any format estuarywaves.io.read_elevation knows
    sensor = "fixed"                 # optional: "fixed", "surface_following", "waverider",
                                     #   "spotter"
                                     #   (default: the kind the format implies)
    units = "m"                      # optional: elevation unit of a text record without one
    timezone = "UTC"                 # zone of the record's clock where the file does not say
    start = "2021-03-01T00:00Z"      # optional: t = 0 of a record timed in seconds
    block = "30min"                  # optional: default the spectra's interval, else 30 min
    align = "start"                  # the spectrum time is the block's "start", "centre", "end"

With ``[elevation]``, every sea state gains the measured statistics of its
block and the per-phase risk table the measured skewness and rogue-wave
probability (:mod:`estuarywaves.campaign.measured_columns`).

Validation goes through :mod:`estuarywaves.campaign.schema`: types are strict (``40.5``
and ``"40"`` are not integers), durations need their unit, ranges are checked,
and an error names the file, the line and the key.
"""

from __future__ import annotations

import dataclasses
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
from pydantic import ValidationError

from estuarywaves.campaign.schema import METHOD_NAMES, CampaignFile, format_errors
from estuarywaves.fielddata.input_uncertainty import UncertaintyDefaults
from estuarywaves.runtime.errors import ConfigError, UsageError

__all__ = ["ConfigError", "CampaignConfig", "load_config", "config_from_dict"]


@dataclass(frozen=True)
class CampaignConfig:
    """A validated campaign configuration (paths resolved).

    ``depth`` is ``None`` (take it from the data), ``"deep"`` or a depth in m;
    ``depth_source`` is ``"data"`` (the ADCP's depth, then the buoy file's, then
    ``depth``) or ``"config"`` (``depth`` overrides the data); see
    :mod:`estuarywaves.fielddata.water_depth`.  ``spectra_timezone`` and ``adcp_timezone``
    are the zones of the files' clocks where the files do not state them.
    ``frames`` holds the configured frame of each spectra file (``"earth"``,
    ``"surface"`` or None: the file's, else Earth; :meth:`spectra_frame`).
    """

    name: str
    output: Path
    seed: int
    spectra_files: tuple[Path, ...]
    adcp_files: tuple[Path, ...]
    time_offset: pd.Timedelta = pd.Timedelta(0)
    start: pd.Timestamp | None = None
    end: pd.Timestamp | None = None
    band_hz: tuple[float, float] = (0.04, 0.45)
    geometry: dict = field(default_factory=dict)
    flood_direction: float | None = None
    slack_speed: float = 0.05
    drop_top_bins: int = 0
    tolerance: pd.Timedelta = pd.Timedelta("30min")
    wave_direction: float | None = None
    methods: tuple[str, ...] = METHOD_NAMES
    primary: str = "polynomial"
    polynomial_degree: int = 7
    noise_m_s: float = 0.01
    spectrum: str = "measured"
    n_components: int = 128
    realisations: int = 100
    duration_peak_periods: float = 897.0
    steps_per_peak_period: float | None = None
    max_ensembles: int = 12
    short_crested: bool = True
    directions: int = 8
    short_crested_frequencies: str | int = "file"
    spreading: str = "mem"
    spread_s: float | None = None
    exact_tails: bool = True
    exact_components: int = 32
    reference_samples: int = 0
    workers: int = 1
    scheduler: str = ""
    source: Path | None = None
    depth: float | str | None = None
    depth_source: str = "data"
    spectra_timezone: str | None = None
    adcp_timezone: str | None = None
    force: bool = False
    elevation_files: tuple[Path, ...] = ()
    elevation_sensor: str | None = None
    elevation_units: str | None = None
    elevation_timezone: str | None = None
    elevation_start: str | None = None
    elevation_block: pd.Timedelta | None = None
    elevation_align: str = "start"
    frames: tuple[str | None, ...] = ()
    uncertainty: UncertaintyDefaults = field(default_factory=UncertaintyDefaults)
    input_uncertainty: bool = True
    uncertainty_draws: int = 4
    uncertainty_adcp_shapes: str = "effective"

    def spectra_frame(self, i: int, file_frame: str | None = None) -> str:
        """Frame of spectra file ``i``: the configuration's, else the file's, else ``"earth"``."""
        configured = self.frames[i] if i < len(self.frames) else None
        return configured or file_frame or "earth"

    def as_dict(self) -> dict:
        """JSON-friendly form (for provenance)."""
        out = {}
        for key, value in self.__dict__.items():
            if isinstance(value, Path):
                value = str(value)
            elif isinstance(value, tuple) and value and isinstance(value[0], Path):
                value = [str(v) for v in value]
            elif isinstance(value, pd.Timedelta | pd.Timestamp):
                value = str(value)
            elif isinstance(value, tuple):
                value = list(value)
            elif isinstance(value, UncertaintyDefaults):
                value = dataclasses.asdict(value)
            out[key] = value
        return out


def _files(files: list[str] | str, where: str, base: Path) -> tuple[Path, ...]:
    if isinstance(files, str):
        files = [files]
    if not files:
        raise ConfigError(f"{where} files: give at least one file")
    out = []
    for f in files:
        p = Path(f)
        p = p if p.is_absolute() else base / p
        if p.is_dir():
            raise ConfigError(f"{where} files: {p} is a directory, expected a data file")
        if not p.is_file():
            raise ConfigError(f"{where} files: {p} does not exist")
        out.append(p)
    return tuple(out)


def _merge(data: Mapping[str, Any], overrides: Mapping[tuple[str, str], Any]) -> dict:
    merged = {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in data.items()}
    for (section, key), value in overrides.items():
        table = merged.setdefault(section, {})
        if isinstance(table, dict):
            table[key] = value
    return merged


def config_from_dict(
    data: dict,
    base: Path | str = ".",
    source: Path | None = None,
    *,
    text: str | None = None,
    overrides: Mapping[tuple[str, str], tuple[Any, str]] | None = None,
) -> CampaignConfig:
    """Validate a configuration mapping (as read from TOML) into :class:`CampaignConfig`.

    Parameters
    ----------
    data : dict
        Sections as in the module docstring.
    base : path
        Folder that relative paths are resolved against.
    source : path, optional
        The file the mapping came from (for messages and provenance).
    text : str, optional
        The TOML text, so that messages can give the line of a bad key.
    overrides : mapping, optional
        ``(section, key) → (value, option)``: command-line values replacing the
        file's, validated by the same schema; an error names the option.

    Raises
    ------
    ConfigError
        Unknown sections or keys, missing files, unknown methods, bad numbers
        or durations without a unit; the message names the file, line and key.
    UsageError
        A bad value that came from a command-line option.
    """
    base = Path(base)
    overrides = dict(overrides or {})
    merged = _merge(data, {k: v[0] for k, v in overrides.items()})
    try:
        model = CampaignFile.model_validate(merged)
    except ValidationError as exc:
        msg, from_option = format_errors(
            exc, source=str(source) if source else None, text=text,
            options={k: v[1] for k, v in overrides.items()},
        )
        raise (UsageError if from_option else ConfigError)(msg) from None
    where = f"{source}: " if source else ""
    camp, spec, adcp, pair = model.campaign, model.spectra, model.adcp, model.pairing
    prof, sim, run = model.profiles, model.simulation, model.run
    output = Path(camp.output)
    wave_dir = None if pair.wave_direction == "measured" else float(pair.wave_direction)
    return CampaignConfig(
        name=camp.name,
        output=output if output.is_absolute() else base / output,
        seed=camp.seed,
        spectra_files=_files(spec.files, f"{where}[spectra]", base),
        adcp_files=_files(adcp.files, f"{where}[adcp]", base),
        time_offset=pd.Timedelta(spec.time_offset),
        start=None if spec.start is None else pd.Timestamp(spec.start),
        end=None if spec.end is None else pd.Timestamp(spec.end),
        band_hz=(float(spec.band_hz[0]), float(spec.band_hz[1])),
        geometry=dict(adcp.geometry),
        flood_direction=adcp.flood_direction,
        slack_speed=adcp.slack_speed,
        drop_top_bins=adcp.drop_top_bins,
        tolerance=pd.Timedelta(pair.tolerance),
        wave_direction=wave_dir,
        methods=tuple(prof.methods),
        primary=prof.primary or prof.methods[0],
        polynomial_degree=prof.polynomial_degree,
        noise_m_s=prof.noise_m_s,
        spectrum=sim.spectrum,
        n_components=sim.n_components,
        realisations=sim.realisations,
        duration_peak_periods=sim.duration_peak_periods,
        steps_per_peak_period=sim.steps_per_peak_period,
        max_ensembles=sim.max_ensembles,
        short_crested=sim.short_crested,
        directions=sim.directions,
        short_crested_frequencies=sim.short_crested_frequencies,
        spreading=sim.spreading,
        spread_s=sim.spread_s,
        exact_tails=sim.exact_tails,
        exact_components=sim.exact_components,
        reference_samples=sim.reference_samples,
        workers=run.workers,
        scheduler=run.scheduler,
        source=source,
        depth=model.site.depth,
        depth_source=model.site.depth_source,
        spectra_timezone=spec.timezone,
        adcp_timezone=adcp.timezone,
        force=run.force,
        frames=_frames(spec),
        uncertainty=_uncertainty(model.uncertainty),
        input_uncertainty=model.uncertainty.enabled,
        uncertainty_draws=model.uncertainty.spectrum_draws,
        uncertainty_adcp_shapes=model.uncertainty.adcp_shapes,
        **_elevation(model, where, base),
    )


def _uncertainty(section) -> UncertaintyDefaults:
    return UncertaintyDefaults(
        spectrum_dof=section.spectrum_dof, velocity_std_m_s=section.velocity_std_m_s,
        bin_depth_m=section.bin_depth_m,
        depth_m={"adcp": section.depth_adcp_m, "buoy": section.depth_buoy_m,
                 "config": section.depth_config_m},
        direction_deg=section.direction_deg, pairing=section.pairing, scale=section.scale)


def _frames(spec) -> tuple[str | None, ...]:
    files = [spec.files] if isinstance(spec.files, str) else list(spec.files)
    return tuple(spec.file_frames.get(f, spec.frame) for f in files)


def _elevation(model: CampaignFile, where: str, base: Path) -> dict[str, Any]:
    """The ``elevation_*`` fields of :class:`CampaignConfig` (none without ``[elevation]``)."""
    if "elevation" not in model.model_fields_set:
        return {}
    ele = model.elevation
    return {
        "elevation_files": _files(ele.files, f"{where}[elevation]", base),
        "elevation_sensor": ele.sensor,
        "elevation_units": ele.units,
        "elevation_timezone": ele.timezone,
        "elevation_start": ele.start,
        "elevation_block": None if ele.block is None else pd.Timedelta(ele.block),
        "elevation_align": ele.align,
    }


def _decode(path: Path, raw: bytes) -> str:
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ConfigError(
            f"{path}, line {line}: not UTF-8 text (byte 0x{raw[exc.start]:02x}); "
            "save the config file as UTF-8"
        ) from None


def load_config(
    path: str | Path,
    *,
    overrides: Mapping[tuple[str, str], tuple[Any, str]] | None = None,
) -> CampaignConfig:
    """Read and validate a TOML campaign file (paths relative to its folder).

    ``overrides`` are command-line values, see :func:`config_from_dict`.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> cfg = ew.load_config(sample_data / "demo_campaign.toml")
    >>> cfg.methods, cfg.n_components, str(cfg.time_offset)
    (('zero_shear', 'shifted', 'polynomial'), 128, '-390 days +00:00:00')
    """
    path = Path(path)
    if path.is_dir():
        raise ConfigError(f"config file {path} is a directory, expected a TOML file")
    if not path.is_file():
        raise ConfigError(f"config file {path} does not exist")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"config file {path} cannot be read: {exc.strerror}") from None
    text = _decode(path, raw)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None
    return config_from_dict(data, base=path.parent, source=path, text=text, overrides=overrides)


def replace(cfg: CampaignConfig, **changes: Any) -> CampaignConfig:
    """A copy of ``cfg`` with ``changes`` (no re-validation: for values already checked)."""
    return dataclasses.replace(cfg, **changes)
