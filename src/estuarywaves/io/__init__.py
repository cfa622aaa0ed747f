"""Readers for wave-buoy spectra and ADCP current profiles.

Every reader returns an :class:`xarray.Dataset` with CF-style attributes and
raises :class:`ReadError` (a ``ValueError``) naming the file, and the line or
variable, when the input is not what it expects.  Data that are replaced or
skipped are counted in the result's ``attrs`` and reported by a
:class:`ReadWarning`.

Spectra (:func:`read_spectra`): dims ``(time, freq)``; ``efth`` in m²/Hz,
``freq`` in Hz, coordinate ``df`` (band width, Hz), ``dir`` (mean wave
direction per frequency, degrees clockwise from true north, coming **from**)
where the file has it.  Directional information the file carries is kept as
further ``(time, freq)`` variables: the moments ``a1, b1, a2, b2`` of the
normalised directional distribution ``D(α)``, ``a1 = ∫ D cos α dα`` ...
``b2 = ∫ D sin 2α dα`` with ``α`` the direction the waves come from, clockwise
from true north (CDIP's convention; derived from α1, α2, r1, r2 for NDBC), and
where the file has them ``dir2`` (NDBC α2), ``r1``, ``r2`` and ``spread``
(degrees).  :mod:`estuarywaves.seas.directions` converts them to the engine's
convention, :mod:`estuarywaves.seas.spreading` turns them into ``D(θ; f)``.

ADCP (:func:`read_adcp`): dims ``(time, bin)``; ``u_east``, ``u_north`` in m/s
(the direction the water goes **to**); 2-D coordinate ``z(time, bin)`` in m,
upward, relative to the instantaneous surface (``z < 0`` in the water); QC
flags ``qc_flag(time, bin)`` and the boolean ``good(time, bin)``;
``water_depth(time)`` in m where the file allows it.  See
:mod:`estuarywaves.io.adcp_common`.

Elevation records (:func:`read_elevation`): ``eta(time)`` in m, a QC mask
``qc_flag`` with its reasons and ``good``; the sensor kind and the sample rate in
``attrs``.  See :mod:`estuarywaves.io.elevation_common`.

Every format is declared once, by the module of its reader, as a
:class:`~estuarywaves.io.formats.Format` (key, description, how to recognise the
file, reader); :data:`REGISTRY` (:mod:`estuarywaves.io.registry`) holds them all, and
the three readers above dispatch on it.

Times are UTC, and ``attrs["time_zone"]`` says ``"UTC"``, when the file or its
format's documentation states the zone or the user gives it (``timezone=``);
otherwise ``"unknown"`` (see :mod:`estuarywaves.io.timezones`).
"""

from __future__ import annotations

import xarray as xr

from estuarywaves.io._common import (
    PathLike,
    ReadError,
    ReadWarning,
    WrongKindError,
    band_widths,
    hm0,
)
from estuarywaves.io.adcp_common import adcp_dataset
from estuarywaves.io.adcp_netcdf import read_adcp_netcdf
from estuarywaves.io.cdip import read_cdip
from estuarywaves.io.cmar import read_cmar
from estuarywaves.io.csv_spectra import read_csv
from estuarywaves.io.detect import ADCP_FORMATS, SPECTRA_FORMATS, sniff
from estuarywaves.io.dolfyn_binary import read_dolfyn
from estuarywaves.io.elevation_records import ELEVATION_FORMATS, read_elevation
from estuarywaves.io.ndbc_companions import historical_kind, read_ndbc_directional_companion
from estuarywaves.io.ndbc_historical import read_ndbc_swden
from estuarywaves.io.ndbc_netcdf import read_ndbc_netcdf
from estuarywaves.io.ndbc_realtime import read_ndbc_realtime
from estuarywaves.io.own_netcdf import read_spectra_netcdf
from estuarywaves.io.registry import REGISTRY, formats
from estuarywaves.io.timezones import parse_timezone

__all__ = [
    "ReadError",
    "ReadWarning",
    "WrongKindError",
    "read_spectra",
    "read_adcp",
    "read_elevation",
    "ELEVATION_FORMATS",
    "read_ndbc_swden",
    "read_ndbc_realtime",
    "read_ndbc_directional_companion",
    "read_ndbc_netcdf",
    "read_cdip",
    "read_csv",
    "read_spectra_netcdf",
    "read_cmar",
    "read_adcp_netcdf",
    "read_dolfyn",
    "adcp_dataset",
    "sniff",
    "hm0",
    "band_widths",
    "parse_timezone",
    "SPECTRA_FORMATS",
    "ADCP_FORMATS",
    "REGISTRY",
]

def _known(formats: dict[str, str]) -> str:
    return "; ".join(f"{k}: {v}" for k, v in formats.items())


def read_spectra(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read any supported spectra file; the format is detected from the content.

    Parameters
    ----------
    path : path
        NDBC swden text (gzip or not), NDBC realtime ``.data_spec``, NDBC
        netCDF, CDIP netCDF, CSV (time, frequency, density), or a spectra
        netCDF written by estuarywaves (``estuarywaves read --netcdf``) or in
        wavespectra's ``efth(time, freq, dir)`` layout.  NDBC text files pick up
        their directional companions lying next to them (see
        :mod:`estuarywaves.io.ndbc_companions`).
    timezone : str, optional
        Zone of the file's times where the file does not state it (a CSV
        without UTC offsets): ``"UTC"``, ``"UTC-04:00"`` or an IANA name.  NDBC
        and CDIP times are UTC; a different zone given for them is an error.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq)`` m²/Hz, ``freq`` Hz (see the module docstring);
        ``water_depth`` (m) where the file carries it (CDIP); directional
        variables (``dir``, ``dir2``, ``r1``, ``r2``, ``a1 … b2``, ``spread``) where
        the file carries them.

    Raises
    ------
    ReadError
        The format is not recognised (the message lists the known formats),
        or the chosen reader rejects the file.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> from estuarywaves.io import hm0
    >>> spec = ew.read_spectra(sample_data / "cdip.036.c1.20200210.180000_first10days.nc")
    >>> dict(spec.sizes), spec["efth"].attrs["units"]
    ({'time': 480, 'freq': 64}, 'm2 Hz-1')
    >>> round(float(hm0(spec).isel(time=0)), 3)  # Hm0 = 4 sqrt(m0), m
    2.074
    """
    kind = sniff(path)
    if kind == "ndbc_swden" and historical_kind(path) is not None:
        raise ReadError(
            path,
            f"an NDBC historical directional companion file ({historical_kind(path)}, by "
            "NDBC's name) holds no spectral density; read the station's 'w' file "
            "(e.g. 41010w2019.txt.gz), which picks up this file when it lies next to it",
        )
    if kind == "empty":
        raise ReadError(path, "empty file")
    fmt = formats("spectra").get(kind)
    if fmt is not None and fmt.reader is None:
        raise ReadError(path, fmt.refusal)
    if fmt is not None:
        return fmt.read(path, {"timezone": timezone})
    if kind in ADCP_FORMATS:
        raise WrongKindError(path, "adcp", ADCP_FORMATS[kind])
    raise ReadError(
        path, f"unrecognised spectra format ({kind}); known formats: {_known(SPECTRA_FORMATS)}"
    )


def read_adcp(path: PathLike, *, timezone: str | None = None, **geometry: object) -> xr.Dataset:
    """Read any supported ADCP file; the format is detected from the content.

    Parameters
    ----------
    path : path
        CMAR text export, netCDF profile file (dolfyn layout), TRDI PD0, Nortek
        AD2CP or AWAC binary (the binaries need ``pip install estuarywaves[adcp]``).
    timezone : str, optional
        Zone of the instrument clock where the file does not state it:
        ``"UTC"``, a fixed offset (``"UTC-04:00"`` for AST) or an IANA name.
        Without it such times are returned as in the file with
        ``attrs["time_zone"] = "unknown"``, which pairing refuses.
    **geometry
        Keywords passed to the reader: for CMAR ``instrument_height``,
        ``first_bin_range``, ``bin_size`` (required: the export does not carry
        them), ``beam_angle``; for the others ``orientation``,
        ``transducer_depth``, ``instrument_height``, ``beam_angle``, ... (see
        :func:`read_cmar`, :func:`read_adcp_netcdf`, :func:`read_dolfyn`).

    Returns
    -------
    xarray.Dataset
        dims ``(time, bin)``, ``u_east``, ``u_north`` (m/s), coordinate
        ``z(time, bin)`` (m, ≤ 0 in the water), ``qc_flag``, ``good`` and
        ``water_depth(time)`` (m; NaN where it cannot be derived).

    Raises
    ------
    ReadError
        Unrecognised format (lists the known ones) or the reader rejects the file.
    ImportError
        A binary format and ``mhkit`` is not installed.

    Examples
    --------
    >>> import estuarywaves as ew
    >>> adcp = ew.read_adcp(sample_data / "2019-01-17_Long_Beach.txt", timezone="UTC-04:00",
    ...                     instrument_height=0.5, first_bin_range=1.0, bin_size=1.0)
    >>> dict(adcp.sizes), adcp["u_east"].attrs["units"]
    ({'time': 2096, 'bin': 59}, 'm s-1')
    >>> round(float(adcp["water_depth"].median()), 2)  # m
    30.01
    """
    kind = sniff(path)
    if kind == "empty":
        raise ReadError(path, "empty file")
    fmt = formats("adcp").get(kind)
    if fmt is not None:
        return fmt.read(path, {"timezone": timezone}, **geometry)
    if kind in SPECTRA_FORMATS:
        raise WrongKindError(path, "spectra", SPECTRA_FORMATS[kind])
    raise ReadError(
        path, f"unrecognised ADCP format ({kind}); known formats: {_known(ADCP_FORMATS)}"
    )
