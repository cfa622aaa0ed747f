"""Campaign configuration: a small TOML file, validated before any long computation.

Example (every key but the two file lists has a default)::

    [campaign]
    name = "Long Beach demo"
    output = "output/campaign"        # relative to the config file
    seed = 1

    [spectra]
    files = ["waves.nc"]             # any format estuarywaves.io.read_spectra knows
    time_offset = "0s"               # added to the spectra's times (clock corrections)
    timezone = "UTC"                 # zone of the file's clock where the file does not say
    start = "2020-02-12"             # optional window on the (offset) spectra times
    end = "2020-02-14"
    band_hz = [0.04, 0.45]           # frequency band used, Hz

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
    depth = 20.0                     # m, used when neither the ADCP nor the buoy file gives
                                     # one; "deep": deep water for every sea state
    depth_source = "data"            # "config": the numeric depth overrides the data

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

    [run]
    workers = 1                      # > 1: a local dask cluster
    scheduler = ""                   # address of an existing dask scheduler
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from .extrapolation import METHODS

__all__ = ["ConfigError", "CampaignConfig", "load_config", "config_from_dict"]


class ConfigError(ValueError):
    """A campaign configuration that cannot be run."""


@dataclass(frozen=True)
class CampaignConfig:
    """A validated campaign configuration (paths resolved)."""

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
    spectra_timezone: str | None = None
    adcp_timezone: str | None = None
    depth: float | str | None = None
    depth_source: str = "data"
    methods: tuple[str, ...] = METHODS
    primary: str = "polynomial"
    polynomial_degree: int = 7
    noise_m_s: float = 0.01
    spectrum: str = "measured"
    n_components: int = 128
    realisations: int = 100
    duration_peak_periods: float = 897.0
    steps_per_peak_period: float | None = None
    max_ensembles: int = 12
    workers: int = 1
    scheduler: str = ""
    source: Path | None = None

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
            out[key] = value
        return out


_SECTIONS = {
    "campaign": {"name", "output", "seed"},
    "spectra": {"files", "time_offset", "band_hz", "start", "end", "timezone"},
    "adcp": {"files", "geometry", "flood_direction", "slack_speed", "drop_top_bins", "timezone"},
    "pairing": {"tolerance", "wave_direction", "depth", "depth_source"},
    "profiles": {"methods", "primary", "polynomial_degree", "noise_m_s"},
    "simulation": {
        "spectrum",
        "n_components",
        "realisations",
        "duration_peak_periods",
        "steps_per_peak_period",
        "max_ensembles",
    },
    "run": {"workers", "scheduler"},
}


def _timedelta(value, where: str) -> pd.Timedelta:
    try:
        if isinstance(value, int | float):
            return pd.Timedelta(seconds=float(value))
        return pd.Timedelta(str(value))
    except ValueError as exc:
        raise ConfigError(f"{where}: expected a duration such as '30min', got {value!r}") from exc


def _timestamp(value, where: str) -> pd.Timestamp | None:
    if value is None:
        return None
    try:
        return pd.Timestamp(str(value))
    except ValueError as exc:
        raise ConfigError(f"{where}: expected a date/time such as '2020-02-12T06:00', "
                          f"got {value!r}") from exc


def _number(section: dict, key: str, where: str, default, kind=float, low=None):
    value = section.get(key, default)
    if value is None:
        return None
    try:
        out = kind(value)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{where}.{key}: expected a {kind.__name__}, got {value!r}") from exc
    if low is not None and out < low:
        raise ConfigError(f"{where}.{key}: must be >= {low}, got {out}")
    return out


def _timezone(section: dict, where: str) -> str | None:
    from .io.timezones import parse_timezone

    value = section.get("timezone")
    if value is None:
        return None
    try:
        parse_timezone(value)
    except ValueError as exc:
        raise ConfigError(f"{where} {exc}") from None
    return str(value)


def _depth(section: dict, where: str) -> tuple[float | str | None, str]:
    from .water_depth import check_depth_setting

    try:
        return check_depth_setting(section.get("depth"), section.get("depth_source", "data"))
    except ValueError as exc:
        raise ConfigError(f"{where} {exc}") from None


def _files(section: dict, where: str, base: Path) -> tuple[Path, ...]:
    files = section.get("files")
    if not files:
        raise ConfigError(f"[{where}] files: give at least one file")
    if isinstance(files, str):
        files = [files]
    out = []
    for f in files:
        p = Path(f)
        p = p if p.is_absolute() else base / p
        if not p.is_file():
            raise ConfigError(f"[{where}] files: {p} does not exist")
        out.append(p)
    return tuple(out)


def config_from_dict(data: dict, base: Path | str = ".", source: Path | None = None):
    """Validate a configuration mapping (as read from TOML) into :class:`CampaignConfig`.

    Parameters
    ----------
    data : dict
        Sections as in the module docstring.
    base : path
        Folder that relative paths are resolved against.
    source : path, optional
        The file the mapping came from (for messages and provenance).

    Raises
    ------
    ConfigError
        Unknown sections or keys, missing files, unknown methods, bad numbers.
    """
    base = Path(base)
    where = f"{source}: " if source else ""
    for name, section in data.items():
        if name not in _SECTIONS:
            raise ConfigError(f"{where}unknown section [{name}]; known: {', '.join(_SECTIONS)}")
        if not isinstance(section, dict):
            raise ConfigError(f"{where}[{name}] must be a table")
        unknown = set(section) - _SECTIONS[name]
        if unknown:
            raise ConfigError(
                f"{where}[{name}]: unknown key(s) {sorted(unknown)}; "
                f"known: {sorted(_SECTIONS[name])}"
            )
    camp = data.get("campaign", {})
    spec = data.get("spectra", {})
    adcp = data.get("adcp", {})
    pair = data.get("pairing", {})
    prof = data.get("profiles", {})
    sim = data.get("simulation", {})
    run = data.get("run", {})
    methods = tuple(prof.get("methods", METHODS))
    bad = [m for m in methods if m not in METHODS]
    if bad or not methods:
        raise ConfigError(
            f"{where}[profiles] methods: unknown method(s) {bad}; choose from {list(METHODS)}"
        )
    primary = prof.get("primary", methods[0])
    if primary not in methods:
        raise ConfigError(f"{where}[profiles] primary: {primary!r} is not in methods {methods}")
    spectrum = sim.get("spectrum", "measured")
    if spectrum not in ("measured", "jonswap"):
        raise ConfigError(
            f"{where}[simulation] spectrum: expected 'measured' or 'jonswap', got {spectrum!r}"
        )
    band = spec.get("band_hz", (0.04, 0.45))
    try:
        band = (float(band[0]), float(band[1]))
    except (TypeError, ValueError, IndexError) as exc:
        raise ConfigError(f"{where}[spectra] band_hz: expected [low, high] in Hz") from exc
    if not 0 < band[0] < band[1]:
        raise ConfigError(f"{where}[spectra] band_hz: need 0 < low < high, got {list(band)}")
    wave_dir = pair.get("wave_direction", "measured")
    if wave_dir == "measured":
        wave_dir = None
    else:
        wave_dir = _number(pair, "wave_direction", "[pairing]", None)
    geometry = adcp.get("geometry", {})
    if not isinstance(geometry, dict):
        raise ConfigError(f"{where}[adcp] geometry: expected a table of keywords")
    output = Path(camp.get("output", "output/campaign"))
    depth, depth_source = _depth(pair, f"{where}[pairing]")
    return CampaignConfig(
        name=str(camp.get("name", "campaign")),
        output=output if output.is_absolute() else base / output,
        seed=_number(camp, "seed", "[campaign]", 0, int, 0),
        spectra_files=_files(spec, "spectra", base),
        adcp_files=_files(adcp, "adcp", base),
        time_offset=_timedelta(spec.get("time_offset", "0s"), f"{where}[spectra] time_offset"),
        band_hz=band,
        start=_timestamp(spec.get("start"), f"{where}[spectra] start"),
        end=_timestamp(spec.get("end"), f"{where}[spectra] end"),
        geometry=dict(geometry),
        flood_direction=_number(adcp, "flood_direction", "[adcp]", None),
        slack_speed=_number(adcp, "slack_speed", "[adcp]", 0.05, float, 0.0),
        drop_top_bins=_number(adcp, "drop_top_bins", "[adcp]", 0, int, 0),
        tolerance=_timedelta(pair.get("tolerance", "30min"), f"{where}[pairing] tolerance"),
        wave_direction=wave_dir,
        spectra_timezone=_timezone(spec, f"{where}[spectra]"),
        adcp_timezone=_timezone(adcp, f"{where}[adcp]"),
        depth=depth,
        depth_source=depth_source,
        methods=methods,
        primary=primary,
        polynomial_degree=_number(prof, "polynomial_degree", "[profiles]", 7, int, 1),
        noise_m_s=_number(prof, "noise_m_s", "[profiles]", 0.01, float, 0.0),
        spectrum=spectrum,
        n_components=_number(sim, "n_components", "[simulation]", 128, int, 8),
        realisations=_number(sim, "realisations", "[simulation]", 100, int, 0),
        duration_peak_periods=_number(sim, "duration_peak_periods", "[simulation]", 897.0,
                                      float, 10.0),
        steps_per_peak_period=_number(sim, "steps_per_peak_period", "[simulation]", None,
                                      float, 8.0),
        max_ensembles=_number(sim, "max_ensembles", "[simulation]", 12, int, 0),
        workers=_number(run, "workers", "[run]", 1, int, 1),
        scheduler=str(run.get("scheduler", "")),
        source=source,
    )


def load_config(path: str | Path) -> CampaignConfig:
    """Read and validate a TOML campaign file (paths relative to its folder)."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"config file {path} does not exist")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from exc
    return config_from_dict(data, base=path.parent, source=path)
