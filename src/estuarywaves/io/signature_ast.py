"""Nortek Signature acoustic surface tracking (AST) through ``mhkit.dolfyn`` (optional).

dolfyn (``mhkit.dolfyn.read``) reads a Signature ``.ad2cp`` file, or a
netCDF file dolfyn wrote, into one Dataset.  Its documented AST variables
are ``dist_ast`` (distance from the transducer to the surface, m) on the
time axis ``time_ast`` (the burst's AST samples, UTC as the instrument's
clock), with the AST sample rate in ``attrs["fs_ast"]`` where the file's
configuration gives it (otherwise 1 / the median time step).  The elevation
is ``eta = dist_ast − mean(dist_ast)`` (m, upward: a larger distance is a
higher surface for an upward-looking instrument); the mean is removed by the
statistics anyway.  The instrument's clock zone is not in the file: give
``timezone=`` (default unknown).

No sample file with AST is shipped (the shared Signature file has no
``dist_ast``): the reader follows dolfyn's documented names.  The ADCP's pressure
record, converted to elevation with the linear transfer function, is read by
:mod:`estuarywaves.io.adcp_pressure` (``read_elevation(..., source="pressure")``).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError
from estuarywaves.io.elevation_common import elevation_dataset
from estuarywaves.io.formats import Format, Probe
from estuarywaves.records.qc import QCOptions

__all__ = ["read_signature_ast", "AST_VARIABLES"]

#: dolfyn's names: the distance to the surface and its time axis.
AST_VARIABLES = ("dist_ast", "time_ast")


def read_signature_ast(path: PathLike, *, timezone: str | None = None,
                       qc: bool | QCOptions = True) -> xr.Dataset:
    """Read AST from a Signature file via dolfyn (see the module docstring).

    Raises
    ------
    ImportError
        ``mhkit`` is not installed (``pip install estuarywaves[adcp]``).
    ReadError
        The file has no ``dist_ast``.
    """
    try:
        from mhkit import dolfyn
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("reading Signature AST needs mhkit: pip install estuarywaves[adcp]") \
            from exc
    try:
        ds = dolfyn.load(str(path)) if str(path).endswith(".nc") else dolfyn.read(str(path))
    except Exception as exc:  # dolfyn raises many kinds of errors on bad files
        raise ReadError(path, f"dolfyn cannot read it ({type(exc).__name__}: {exc})") from exc
    return ast_from_dolfyn(path, ds, timezone=timezone, qc=qc)


def ast_from_dolfyn(path: PathLike, ds: xr.Dataset, *, timezone: str | None = None,
                    qc: bool | QCOptions = True) -> xr.Dataset:
    """The elevation Dataset from a dolfyn Dataset holding ``dist_ast(time_ast)``."""
    if "dist_ast" not in ds:
        hint = (" Its pressure record can be converted: source='pressure' with the "
                "sensor_height (m above the bed)." if "pressure" in ds else "")
        raise ReadError(path, "variable dist_ast (acoustic surface tracking) is missing; "
                        "was AST enabled on the instrument?" + hint)
    d = ds["dist_ast"]
    tdim = d.dims[0] if d.dims else None
    if d.ndim != 1 or tdim is None:
        raise ReadError(path, f"dist_ast: expected one time dimension, got {d.dims}")
    t = np.asarray(ds[tdim].values)
    if not np.issubdtype(t.dtype, np.datetime64):
        raise ReadError(path, f"{tdim}: expected datetimes, got {t.dtype}")
    dist = np.asarray(d.values, dtype=float)
    fs = ds.attrs.get("fs_ast")
    if fs is None:
        step = np.median(np.diff(t).astype("int64")) / 1e9
        fs = 1.0 / step
    zone = "unknown"
    if timezone is not None:
        import pandas as pd

        from estuarywaves.io.timezones import parse_timezone

        idx = pd.DatetimeIndex(t).tz_localize(parse_timezone(timezone)[0])
        t = idx.tz_convert("UTC").tz_localize(None).values
        zone = "UTC"
    eta = dist - np.nanmean(dist)
    return elevation_dataset(path, t, eta, sample_rate=float(fs), sensor_kind="fixed",
                             fmt="signature_ast", attrs={"time_zone": zone,
                             "time_note": f"dolfyn {tdim}"}, qc=qc)


def _is_signature_ast(probe: Probe) -> bool:
    if probe.container == "netcdf":
        return "dist_ast" in probe.names
    return probe.container == "binary" and probe.head[:2] in (b"\xa5\x0a", b"\xa5\x0c")


FORMATS = (
    Format("signature_ast", "elevation",
           "Nortek Signature .ad2cp or dolfyn netCDF with dist_ast "
           "(needs estuarywaves[adcp])",
           read_signature_ast, _is_signature_ast, order=20, options=("timezone", "qc")),
)
