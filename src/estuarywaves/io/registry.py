"""The registry of file formats: every :class:`~estuarywaves.io.formats.Format` of the readers.

Each reader module declares its formats (``FORMATS``); :data:`REGISTRY` lists them
in the order of the lists of known formats.  :func:`formats` gives a family's
formats by key, and :func:`recognise` asks them in turn, by increasing ``order``,
whether a :class:`~estuarywaves.io.formats.Probe` is theirs (as
``xarray.backends.plugins.guess_engine`` asks its backends).
"""

from __future__ import annotations

from estuarywaves.io import (
    adcp_netcdf,
    adcp_pressure,
    cdip,
    cdip_xyz,
    cf_elevation,
    cmar,
    csv_spectra,
    dolfyn_binary,
    elevation_text,
    ndbc_companions,
    ndbc_historical,
    ndbc_netcdf,
    ndbc_realtime,
    own_netcdf,
    signature_ast,
    spotter,
)
from estuarywaves.io.formats import FAMILIES, Format, Probe

__all__ = ["REGISTRY", "formats", "recognise", "descriptions"]

#: Every format, in the order of the lists of known formats of each family.
REGISTRY: tuple[Format, ...] = (
    *ndbc_historical.FORMATS,
    *ndbc_realtime.FORMATS,
    *ndbc_netcdf.FORMATS,
    *cdip.FORMATS,
    *csv_spectra.FORMATS,
    *own_netcdf.FORMATS,
    *ndbc_companions.FORMATS,
    *cmar.FORMATS,
    *adcp_netcdf.FORMATS,
    *dolfyn_binary.FORMATS,
    *cdip_xyz.FORMATS,
    *spotter.FORMATS,
    *cf_elevation.FORMATS,
    *elevation_text.FORMATS,
    *signature_ast.FORMATS,
    *adcp_pressure.FORMATS,
)


def formats(*families: str) -> dict[str, Format]:
    """The formats of the given families (default: all), by key, in registry order."""
    unknown = set(families) - set(FAMILIES)
    if unknown:
        raise ValueError(f"unknown format families {sorted(unknown)}; known: {FAMILIES}")
    chosen = families or FAMILIES
    return {f.key: f for f in REGISTRY if f.family in chosen}


def descriptions(family: str) -> dict[str, str]:
    """Key → description of the formats of ``family`` that have a reader."""
    return {k: f.description for k, f in formats(family).items() if f.reader is not None}


def recognise(probe: Probe, *families: str) -> str | None:
    """The key of the first format of ``families`` that recognises ``probe`` (None: none)."""
    candidates = [f for f in formats(*families).values() if f.guess_can_open is not None]
    for fmt in sorted(candidates, key=lambda f: f.order):
        if fmt.guess_can_open(probe):
            return fmt.key
    return None
