"""Spectra netCDF files written by estuarywaves itself (``estuarywaves read --netcdf``).

The layout is the common spectra Dataset (:func:`estuarywaves.io.read_spectra`):
``efth(time, freq)`` in m²/Hz, ``freq`` in Hz, optional ``dir(time, freq)`` and
the directional variables ``dir2, r1, r2, a1, b1, a2, b2, spread(time, freq)``,
which are kept.  A wavespectra-style file with ``efth(time, freq, dir)``
(m²/Hz/degree, ``dir`` in degrees, coming from) is read too: it is integrated
over direction into ``efth(time, freq)`` and the moments ``a1 … b2``
(:func:`estuarywaves.records.directional_moments.from_2d`).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError, spectra_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.io.timezones import apply_time_zone

__all__ = ["read_spectra_netcdf"]

_DIRECTIONAL = ("dir2", "r1", "r2", "a1", "b1", "a2", "b2", "spread")


def read_spectra_netcdf(path: PathLike, *, timezone: str | None = None) -> xr.Dataset:
    """Read a spectra netCDF in the toolkit's own layout.

    Its times are UTC when the file says so (``time_zone`` attribute, as the
    toolkit writes them); otherwise ``timezone`` states the zone, as for the
    other readers.

    Raises
    ------
    ReadError
        The file cannot be opened, or ``efth`` is not ``(time, freq)``.

    Examples
    --------
    Spectra written as netCDF (``estuarywaves read --netcdf``) read back as they were:

    >>> import pathlib
    >>> import tempfile
    >>> import numpy as np
    >>> from estuarywaves.io import read_cdip, read_spectra_netcdf
    >>> spec = read_cdip(sample_data / "cdip.036.c1.20200210.180000_first10days.nc")
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "spectra.nc"
    >>> spec.isel(time=slice(0, 3)).to_netcdf(path)
    >>> back = read_spectra_netcdf(path)
    >>> dict(back.sizes), bool(np.allclose(back["efth"], spec["efth"].isel(time=slice(0, 3))))
    ({'time': 3, 'freq': 64}, True)
    """
    try:
        with xr.open_dataset(path) as nc:
            ds = nc.load()
    except (OSError, ValueError, RuntimeError) as exc:
        raise ReadError(path, f"cannot be opened as netCDF ({exc})") from exc
    two_d = "efth" in ds and set(ds["efth"].dims) == {"time", "freq", "dir"}
    if two_d:
        from estuarywaves.records.directional_moments import from_2d

        try:
            ds = from_2d(ds.transpose("time", "freq", "dir", ...))
        except ValueError as exc:
            raise ReadError(path, f"variable efth(time, freq, dir): {exc}") from exc
    if "efth" not in ds or ds["efth"].dims != ("time", "freq"):
        dims = ds["efth"].dims if "efth" in ds else None
        raise ReadError(
            path, f"variable efth: expected dims (time, freq) or (time, freq, dir), got {dims}"
        )
    units = ds["freq"].attrs.get("units", "Hz")
    if units != "Hz":
        raise ReadError(path, f"variable freq: expected units Hz, got {units!r}")
    direction = ds["dir"].values if "dir" in ds and ds["dir"].dims == ("time", "freq") else None
    zone_keys = ("time_zone", "source_time_zone", "time_zone_method")
    keep = {k: v for k, v in ds.attrs.items()
            if k not in ("source_file", "source_format", *zone_keys)}
    file_zone = None
    if ds.attrs.get("time_zone") == "UTC":
        file_zone = ("UTC", "the file's time_zone attribute")
    time, zone = apply_time_zone(path, ds["time"].values, timezone, file_zone)
    keep.update(zone)
    extra = {
        name: xr.DataArray(np.asarray(ds[name].values, float), dims=("time", "freq"),
                           attrs=dict(ds[name].attrs))
        for name in _DIRECTIONAL
        if name in ds and ds[name].dims == ("time", "freq")
    }
    out = spectra_dataset(
        path, time, ds["freq"].values, np.asarray(ds["efth"].values, float),
        fmt="estuarywaves_netcdf", direction=direction, attrs=keep, extra=extra,
    )
    return out


def _is_estuarywaves_netcdf(probe: Probe) -> bool:
    return probe.container == "netcdf" and "efth" in probe.names and "freq" in probe.names


FORMATS = (
    Format("estuarywaves_netcdf", "spectra",
           "netCDF spectra written by estuarywaves (efth(time, freq)), "
           "or wavespectra-style efth(time, freq, dir)",
           read_spectra_netcdf, _is_estuarywaves_netcdf, order=30, options=("timezone",)),
)
