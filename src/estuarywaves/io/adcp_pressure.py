"""Surface elevation from an ADCP's own pressure record (through ``mhkit.dolfyn``, optional).

dolfyn (``mhkit.dolfyn.read``) reads a Nortek Signature ``.ad2cp``, a Nortek
AWAC ``.wpr``, a TRDI PD0 file, or a netCDF file dolfyn wrote, into one
Dataset whose ``pressure(time)`` carries its unit in ``attrs["units"]``
(dolfyn writes ``dbar``; ``Pa``, ``kPa``, ``bar``, ``mbar``/``hPa`` are also
understood).  The pressure is taken as gauge (relative to the atmosphere: the
instruments subtract an atmospheric offset set at deployment); give
``atmospheric_pressure`` (dbar) to subtract one.  The conversion to elevation
is :func:`estuarywaves.records.pressure_elevation.pressure_to_elevation` (the
linear transfer function with a stated cut-off); this module only reads,
checks units and geometry, and builds the elevation Dataset.

The sensor's height above the bed is not in the file: give ``sensor_height``
(m), or set dolfyn's ``h_deploy`` attribute (``dolfyn.set_range_offset``),
which is used when present.  Samples whose gauge pressure is below
``min_pressure`` (default 1 dbar: out of the water, or at the surface) are
flagged ``range``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.io._common import PathLike, ReadError
from estuarywaves.io.elevation_common import add_qc, elevation_dataset
from estuarywaves.io.formats import Format
from estuarywaves.records.pressure_elevation import pressure_to_elevation
from estuarywaves.records.qc import QC_REASONS, QCOptions

__all__ = ["read_pressure_elevation", "pressure_from_dolfyn", "PRESSURE_UNITS"]

#: Pressure units understood, and their value in Pa.
PRESSURE_UNITS: dict[str, float] = {
    "dbar": 1e4, "decibar": 1e4, "decibars": 1e4, "pa": 1.0, "pascal": 1.0, "pascals": 1.0,
    "kpa": 1e3, "bar": 1e5, "mbar": 100.0, "millibar": 100.0, "hpa": 100.0,
}


def read_pressure_elevation(
    path: PathLike, *, sensor_height: float | None = None, depth: float | None = None,
    current: float = 0.0, max_gain: float = 10.0, atmospheric_pressure: float = 0.0,
    min_pressure: float = 1.0, rho: float = 1025.0, g: float = 9.81, block_s: float = 600.0,
    timezone: str | None = None, variable: str = "pressure", qc: bool | QCOptions = True,
) -> xr.Dataset:
    """Elevation from the pressure record of an ADCP file read by dolfyn (module docstring).

    Parameters
    ----------
    path : path
        ``.ad2cp``, ``.wpr``, PD0, or dolfyn netCDF.
    sensor_height : float, optional
        Pressure sensor height above the bed, m (default the file's ``h_deploy``).
    depth : float, optional
        Mean depth, m (default each block's mean pressure head plus ``sensor_height``).
    current : float
        Uniform current along the waves, m/s (default 0: no Doppler shift assumed).
    max_gain : float
        Largest ``1/K_p``; sets the cut-off (default 10).
    atmospheric_pressure : float
        dbar to subtract from the record (default 0: the record is gauge).
    min_pressure : float
        Gauge pressure, dbar, below which a sample is flagged ``range``.
    rho, g : float
        kg/m³ and m/s².
    block_s : float
        Block length of the conversion, s.
    timezone : str, optional
        The instrument clock's zone (see :func:`estuarywaves.io.parse_timezone`).
    variable : str
        The pressure variable (default dolfyn's ``pressure``).
    qc : bool or QCOptions
        Record QC of the elevation.

    Returns
    -------
    xarray.Dataset
        The elevation Dataset of :mod:`estuarywaves.io.elevation_common`
        (``sensor_kind`` ``fixed``) with, per conversion block (dimension
        ``pressure_block``), ``block_time``, ``block_depth`` (m) and ``block_cutoff``
        (Hz), and ``attrs`` ``pressure_cutoff_hz`` (the lowest cut-off of the record),
        ``pressure_cutoff_hz_max``, ``pressure_max_gain``, ``sensor_height_m``,
        ``current_m_s``, ``pressure_units`` and the counts of unconverted samples.

    Raises
    ------
    ImportError
        ``mhkit`` is not installed.
    ReadError
        dolfyn cannot read the file; the pressure variable is missing or its unit is
        not a pressure; ``sensor_height`` is neither given nor in the file.
    """
    try:
        from mhkit import dolfyn
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("reading ADCP pressure needs mhkit: pip install estuarywaves[adcp]") \
            from exc
    try:
        ds = dolfyn.load(str(path)) if str(path).endswith(".nc") else dolfyn.read(str(path))
    except Exception as exc:  # dolfyn raises many kinds of errors on bad files
        raise ReadError(path, f"dolfyn cannot read it ({type(exc).__name__}: {exc})") from exc
    return pressure_from_dolfyn(
        path, ds, sensor_height=sensor_height, depth=depth, current=current,
        max_gain=max_gain, atmospheric_pressure=atmospheric_pressure,
        min_pressure=min_pressure, rho=rho, g=g, block_s=block_s, timezone=timezone,
        variable=variable, qc=qc)


def pressure_from_dolfyn(
    path: PathLike, ds: xr.Dataset, *, sensor_height: float | None = None,
    depth: float | None = None, current: float = 0.0, max_gain: float = 10.0,
    atmospheric_pressure: float = 0.0, min_pressure: float = 1.0, rho: float = 1025.0,
    g: float = 9.81, block_s: float = 600.0, timezone: str | None = None,
    variable: str = "pressure", qc: bool | QCOptions = True,
) -> xr.Dataset:
    """The elevation Dataset from a dolfyn Dataset holding ``pressure(time)`` (see above)."""
    if variable not in ds:
        raise ReadError(path, f"variable {variable} (the ADCP's pressure record) is missing; "
                        "the instrument has no pressure sensor, or it was not recorded")
    pv = ds[variable]
    if pv.ndim != 1:
        raise ReadError(path, f"{variable}: expected one time dimension, got {pv.dims}")
    unit = str(pv.attrs.get("units", "")).strip()
    if unit.lower() not in PRESSURE_UNITS:
        raise ReadError(path, f"{variable}: units {unit!r} are not a pressure; expected one "
                        f"of {', '.join(sorted(set(PRESSURE_UNITS)))}")
    to_pa = PRESSURE_UNITS[unit.lower()]
    if sensor_height is None:
        sensor_height = ds.attrs.get("h_deploy")
    if sensor_height is None:
        raise ReadError(path, "sensor_height (the pressure sensor's height above the bed, m) "
                        "is not in the file (no h_deploy attribute): give sensor_height=")
    zb = float(sensor_height)
    if not np.isfinite(zb) or zb < 0:
        raise ReadError(path, f"sensor_height must be >= 0 m above the bed, got {sensor_height}")
    tdim = pv.dims[0]
    t = np.asarray(ds[tdim].values)
    if not np.issubdtype(t.dtype, np.datetime64):
        raise ReadError(path, f"{tdim}: expected datetimes, got {t.dtype}")
    fs = ds.attrs.get("fs")
    if fs is None or not np.isfinite(float(fs)) or float(fs) <= 0:
        step = np.median(np.diff(t).astype("int64")) / 1e9
        fs = 1.0 / step
    fs = float(fs)
    zone = "unknown"
    if timezone is not None:
        import pandas as pd

        from estuarywaves.io.timezones import parse_timezone

        idx = pd.DatetimeIndex(t).tz_localize(parse_timezone(timezone)[0])
        t = idx.tz_convert("UTC").tz_localize(None).values
        zone = "UTC"
    p_pa = (np.asarray(pv.values, dtype=float) - float(atmospheric_pressure) * 1e4 / to_pa) \
        * to_pa
    low = np.isfinite(p_pa) & (p_pa < float(min_pressure) * 1e4)
    raw = elevation_dataset(path, t, p_pa, sample_rate=fs, sensor_kind="fixed",
                            fmt="adcp_pressure", out_of_range=low,
                            attrs={"time_zone": zone, "time_note": f"dolfyn {tdim}"}, qc=False)
    good = raw["good"].values
    try:
        res = pressure_to_elevation(raw["eta"].values, fs, sensor_height=zb, depth=depth,
                                    good=good, current=current, max_gain=max_gain,
                                    block_s=block_s, rho=rho, g=g)
    except ValueError as exc:
        raise ReadError(path, f"{variable}: {exc}") from exc
    out = raw.copy()
    eta = res.eta
    unconverted = good & ~np.isfinite(eta)
    flags = out["qc_flag"].values.copy()
    flags[unconverted] |= QC_REASONS["missing"][0]  # not converted: a run's end or short run
    out["eta"] = ("time", eta, {**raw["eta"].attrs, "long_name": "surface elevation (upward) "
                  "from the pressure record by the linear transfer function",
                  "comment": f"zero above the cut-off (attrs pressure_cutoff_hz); "
                  f"max gain 1/K_p = {res.max_gain:g}"})
    out["qc_flag"] = ("time", flags)
    bt = out["time"].values[res.block_start] if res.block_start.size else \
        np.array([], dtype="datetime64[ns]")
    out["block_time"] = ("pressure_block", bt, {"long_name": "start of the conversion block"})
    out["block_depth"] = ("pressure_block", res.block_depth,
                          {"units": "m", "long_name": "mean water depth of the block"})
    out["block_cutoff"] = ("pressure_block", res.block_cutoff_hz,
                           {"units": "Hz", "long_name": "cut-off frequency where 1/K_p reaches "
                            "the maximum gain (zero above)"})
    cut = res.block_cutoff_hz
    out.attrs.update({
        "pressure_variable": variable, "pressure_units": unit,
        "pressure_cutoff_hz": float(cut.min()) if cut.size else float("nan"),
        "pressure_cutoff_hz_max": float(cut.max()) if cut.size else float("nan"),
        "pressure_max_gain": res.max_gain, "pressure_taper": res.taper,
        "sensor_height_m": zb, "current_m_s": float(current), "rho_kg_m3": float(rho),
        "atmospheric_pressure_dbar": float(atmospheric_pressure),
        "pressure_unconverted_short_runs": res.n_short,
        "pressure_unconverted_run_ends": res.n_edge,
        "sensor_description": "Eulerian elevation from a pressure record, linear transfer "
        "function (second-order statistics are not those of the Eulerian elevation)",
    })
    return add_qc(out, qc) if qc is not False else _finish_flags(out)


def _finish_flags(ds: xr.Dataset) -> xr.Dataset:
    from estuarywaves.io.elevation_common import finish_flags

    return finish_flags(ds)


FORMATS = (
    Format("adcp_pressure", "elevation",
           "an ADCP's pressure record (Nortek .ad2cp/.wpr, TRDI PD0, dolfyn netCDF) "
           "converted by the linear transfer function: read_elevation(..., source='pressure', "
           "sensor_height=...) (needs estuarywaves[adcp])",
           read_pressure_elevation, None),
)
