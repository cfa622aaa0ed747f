"""The common ADCP Dataset: bin geometry relative to the surface and QC flags.

Layout
------
dims ``(time, bin)``:

* ``u_east``, ``u_north`` (m/s): velocity components, the direction the water
  goes **to** (east, north positive).  Flagged values are kept (use ``good``).
* ``z(time, bin)`` (m, 2-D coordinate): height of the bin centre relative to
  the instantaneous surface, upward, so ``z < 0`` in the water (NaN for a bin
  above the surface or of unknown height; ``qc_flag`` says which).  It changes
  with time as the tide moves the surface over a moored instrument:
  up-looking ``z = −(D − r)``, down-looking ``z = −(D + r)``, with ``D(t)``
  the transducer depth (coordinate ``transducer_depth``) and ``r`` the
  vertical distance of the bin centre from the transducer (coordinate ``range``).
* ``qc_flag(time, bin)``: bit mask (CF ``flag_masks``), 0 = good:

  ====  ==================================================================
  1     surface side-lobe contamination, up-looking:
        ``r > D·cos(θ) − Δ`` (θ beam angle from vertical, Δ cell size)
  2     out of water: ``D`` below ``min_depth`` or unknown (up-looking)
  4     bad velocity: NaN in the file, ``|u| > max_speed``, or flagged bad
        by the instrument file
  8     bin centre at or above the surface (``z ≥ 0``)
  16    bed side-lobe contamination, down-looking with bottom track:
        ``r > B·cos(θ) − Δ`` (B the bottom-track range)
  ====  ==================================================================

* ``good(time, bin)``: ``qc_flag == 0``.
* ``water_depth(time)`` (m, CF ``sea_floor_depth_below_sea_surface``): the
  depth of the bed below the instantaneous surface at the instrument, per
  ensemble (it follows the tide).  Up-looking: ``D + h`` with ``h`` the
  transducer's height above the bed (``instrument_height``); down-looking with
  bottom track: ``D + B`` with ``B`` the bottom-track range.  NaN where it
  cannot be derived (no ``h`` for an up-looking instrument, no bottom track
  for a down-looking one, out of the water, unknown ``D``);
  ``attrs["water_depth_method"]`` says how it was derived.

Per-flag counts are in ``attrs`` (``qc_count_<name>``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import ArrayLike

from estuarywaves.io._common import PathLike, ReadError, warn

__all__ = ["adcp_dataset", "depth_from_pressure", "QC_FLAGS"]

#: QC bit values and names.
QC_FLAGS: dict[str, int] = {
    "surface_sidelobe": 1,
    "out_of_water": 2,
    "bad_velocity": 4,
    "above_surface": 8,
    "bed_sidelobe": 16,
}


def depth_from_pressure(
    pressure_dbar: ArrayLike, rho: float = 1025.0, g: float = 9.81, atmospheric_dbar: float = 0.0
) -> np.ndarray:
    """Depth below the surface (m) from gauge pressure (dbar): ``D = (p − p_atm)·10⁴ / (ρ g)``."""
    p = np.asarray(pressure_dbar, dtype=float)
    return (p - atmospheric_dbar) * 1.0e4 / (rho * g)


def adcp_dataset(
    path: PathLike,
    time: ArrayLike,
    distance: ArrayLike,
    u_east: ArrayLike,
    u_north: ArrayLike,
    *,
    transducer_depth: ArrayLike,
    orientation: str,
    beam_angle: float,
    cell_size: float,
    fmt: str,
    bad: ArrayLike | None = None,
    bottom_range: ArrayLike | None = None,
    instrument_height: float | None = None,
    instrument_height_note: str | None = None,
    min_depth: float = 1.0,
    max_speed: float = 4.0,
    u_up: ArrayLike | None = None,
    attrs: Mapping[str, object] | None = None,
) -> xr.Dataset:
    """Assemble the common ADCP Dataset and its QC flags.

    Parameters
    ----------
    path : path
        Source file, for messages and ``attrs``.
    time : array_like of datetime64, shape (nt,)
        Ensemble times (UTC where the file says so; see ``attrs["time_zone"]``).
    distance : array_like, shape (nb,)
        Vertical distance of each bin centre from the transducer, m (> 0).
    u_east, u_north : array_like, shape (nt, nb)
        Velocity components, m/s (going to).
    transducer_depth : array_like, shape (nt,) or scalar
        Depth of the transducer below the surface, m (≥ 0); NaN when unknown.
    orientation : {"up", "down"}
        Beam direction.
    beam_angle : float
        Beam angle from the vertical, degrees.
    cell_size : float
        Bin (cell) size, m.
    fmt : str
        Format name (``attrs["source_format"]``).
    bad : array_like of bool, shape (nt, nb), optional
        Bins the instrument file marks bad (correlation, percent good...).
    bottom_range : array_like, shape (nt,), optional
        Vertical distance to the bed from bottom track (down-looking), m.
    instrument_height : float, optional
        Height of the transducer above the bed, m (up-looking moorings): adds
        ``height_above_bed(bin)`` and gives ``water_depth = D + instrument_height``.
    instrument_height_note : str, optional
        Where ``instrument_height`` came from (e.g. "default"), for the
        ``water_depth`` comment.
    min_depth : float
        An up-looking instrument shallower than this (m) is out of the water.
    max_speed : float
        Horizontal speeds above this (m/s) are flagged bad.
    u_up : array_like, shape (nt, nb), optional
        Vertical velocity, m/s.
    attrs : mapping, optional
        Instrument metadata.

    Returns
    -------
    xarray.Dataset
        The layout in the module docstring.
    """
    t, r, ue, un = _checked_arrays(
        path, time, distance, u_east, u_north, orientation, beam_angle, cell_size
    )
    nt = t.size
    beams = _Beams(orientation, beam_angle, cell_size, min_depth, max_speed)
    depth = np.broadcast_to(np.asarray(transducer_depth, dtype=float), (nt,)).copy()
    depth[depth < 0] = np.where(depth[depth < 0] > -0.5, 0.0, np.nan)
    sign = -1.0 if orientation == "up" else 1.0
    z = -(depth[:, None] + sign * r[None, :])
    flag, oow, z = _qc_flags(r, depth, z, ue, un, bad, bottom_range, beams)
    coords = _coordinates(t, r, z, depth, sign, instrument_height, bottom_range)
    water_depth, wd_method = _water_depth(
        depth, oow, orientation, instrument_height, instrument_height_note, bottom_range, nt
    )
    ds = xr.Dataset(coords=coords)
    _add_variables(ds, ue, un, u_up, flag, water_depth, wd_method)
    ds.attrs = _attributes(path, fmt, beams, oow, flag, water_depth, wd_method)
    ds.attrs.update({k: v for k, v in (attrs or {}).items() if v is not None})
    if np.count_nonzero(oow):
        warn(
            path,
            f"{int(np.count_nonzero(oow))} of {nt} ensembles out of the water or with "
            "unknown depth (flagged, not removed)",
        )
    if not np.any(flag == 0):
        warn(path, "no bin passes QC")
    return ds


@dataclass(frozen=True)
class _Beams:
    """The beam geometry and QC limits of one instrument.

    Attributes
    ----------
    orientation : {"up", "down"}
        Beam direction.
    beam_angle : float
        Beam angle from the vertical, degrees.
    cell_size : float
        Bin (cell) size, m.
    min_depth : float
        An up-looking instrument shallower than this (m) is out of the water.
    max_speed : float
        Horizontal speeds above this (m/s) are flagged bad.
    """

    orientation: str
    beam_angle: float
    cell_size: float
    min_depth: float
    max_speed: float


def _checked_arrays(
    path: PathLike,
    time: ArrayLike,
    distance: ArrayLike,
    u_east: ArrayLike,
    u_north: ArrayLike,
    orientation: str,
    beam_angle: float,
    cell_size: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Times (datetime64[ns]), bin distances (m) and the two velocity components (m/s).

    Raises :class:`ReadError` naming ``path`` when the shapes are not ``(time, bin)``,
    there are no ensembles or bins, the orientation is neither ``"up"`` nor ``"down"``,
    the distances are not finite, positive and increasing, or the beam angle (degrees)
    is outside [0, 90) or the cell size (m) is not positive.
    """
    t = pd.to_datetime(np.asarray(time)).values.astype("datetime64[ns]")
    r = np.asarray(distance, dtype=float)
    ue = np.asarray(u_east, dtype=float)
    un = np.asarray(u_north, dtype=float)
    nt, nb = t.size, r.size
    for name, arr in (("u_east", ue), ("u_north", un)):
        if arr.shape != (nt, nb):
            raise ReadError(
                path, f"{name} has shape {arr.shape}, expected (time, bin) = {(nt, nb)}"
            )
    if nt == 0 or nb == 0:
        raise ReadError(path, "no ensembles or no bins")
    if orientation not in ("up", "down"):
        raise ReadError(path, f"orientation must be 'up' or 'down', got {orientation!r}")
    if not np.all(np.isfinite(r)) or np.any(r <= 0) or np.any(np.diff(r) <= 0):
        raise ReadError(
            path,
            "bin distances must be finite, > 0 and increasing; check first_bin_range and bin_size",
        )
    if not (0 <= beam_angle < 90) or not cell_size > 0:
        raise ReadError(
            path,
            f"beam_angle must be in [0, 90) degrees and cell_size > 0 m, got "
            f"{beam_angle}, {cell_size}",
        )
    return t, r, ue, un


def _qc_flags(
    r: np.ndarray,
    depth: np.ndarray,
    z: np.ndarray,
    ue: np.ndarray,
    un: np.ndarray,
    bad: ArrayLike | None,
    bottom_range: ArrayLike | None,
    beams: _Beams,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The QC bit mask ``(time, bin)``, the out-of-water ensembles and ``z`` with NaN above.

    Parameters
    ----------
    r : ndarray, shape (nb,)
        Vertical distance of each bin centre from the transducer, m.
    depth : ndarray, shape (nt,)
        Transducer depth below the surface, m (NaN when unknown).
    z : ndarray, shape (nt, nb)
        Height of the bin centres relative to the surface, m.
    ue, un : ndarray, shape (nt, nb)
        Velocity components, m/s.
    bad : array_like of bool, shape (nt, nb), optional
        Bins the instrument file marks bad.
    bottom_range : array_like, shape (nt,), optional
        Bottom-track range to the bed, m.
    beams : _Beams
        Beam geometry and QC limits.

    Returns
    -------
    flag : ndarray of int16, shape (nt, nb)
        Bits of :data:`QC_FLAGS` (the table in the module docstring).
    out_of_water : ndarray of bool, shape (nt,)
    z : ndarray, shape (nt, nb)
        ``z`` where ``z <= 0``, NaN elsewhere.
    """
    nt, nb = z.shape
    flag = np.zeros((nt, nb), dtype=np.int16)
    cos = np.cos(np.deg2rad(beams.beam_angle))
    if beams.orientation == "up":
        flag[r[None, :] > depth[:, None] * cos - beams.cell_size] |= QC_FLAGS["surface_sidelobe"]
        oow = ~(depth >= beams.min_depth)
        flag[oow, :] |= QC_FLAGS["out_of_water"]
    else:
        oow = ~np.isfinite(depth)
        flag[oow, :] |= QC_FLAGS["out_of_water"]
    speed = np.hypot(ue, un)
    badv = ~np.isfinite(speed) | (speed > beams.max_speed)
    if bad is not None:
        badv |= np.asarray(bad, dtype=bool)
    flag[badv] |= QC_FLAGS["bad_velocity"]
    flag[~(z < 0)] |= QC_FLAGS["above_surface"]
    # the contract: z <= 0 in the water; bins above the instantaneous surface (or of
    # unknown height) have no height below it and get NaN (their flag says why)
    with np.errstate(invalid="ignore"):
        z = np.where(z <= 0, z, np.nan)
    if bottom_range is not None:
        b = np.broadcast_to(np.asarray(bottom_range, dtype=float), (nt,))
        with np.errstate(invalid="ignore"):
            bed = r[None, :] > (b[:, None] * cos - beams.cell_size)
        flag[bed & np.isfinite(b)[:, None]] |= QC_FLAGS["bed_sidelobe"]
    return flag, oow, z


def _coordinates(
    t: np.ndarray,
    r: np.ndarray,
    z: np.ndarray,
    depth: np.ndarray,
    sign: float,
    instrument_height: float | None,
    bottom_range: ArrayLike | None,
) -> dict[str, object]:
    """The coordinates of the ADCP Dataset with their CF attributes.

    ``time``, ``bin``, ``range`` (m), ``z(time, bin)`` (m), ``transducer_depth(time)``
    (m), and, when given, ``height_above_bed(bin) = instrument_height − sign·r`` (m;
    ``sign`` is −1 up-looking, +1 down-looking) and ``bottom_range(time)`` (m).
    """
    nt, nb = t.size, r.size
    coords: dict[str, object] = {
        "time": ("time", t, {"standard_name": "time"}),
        "bin": (
            "bin",
            np.arange(1, nb + 1),
            {"long_name": "bin number (1 = nearest the transducer)"},
        ),
        "range": (
            "bin",
            r,
            {"units": "m", "long_name": "vertical distance of the bin centre from the transducer"},
        ),
        "z": (
            ("time", "bin"),
            z,
            {
                "units": "m",
                "positive": "up",
                "standard_name": "height",
                "long_name": "height of the bin centre relative to the "
                "instantaneous surface (negative below it; NaN above it)",
            },
        ),
        "transducer_depth": (
            "time",
            depth,
            {
                "units": "m",
                "positive": "down",
                "long_name": "depth of the transducer below the surface",
            },
        ),
    }
    if instrument_height is not None:
        coords["height_above_bed"] = (
            "bin",
            instrument_height - sign * r,
            {"units": "m", "long_name": "height of the bin centre above the bed"},
        )
    if bottom_range is not None:
        coords["bottom_range"] = (
            "time",
            np.broadcast_to(np.asarray(bottom_range, float), (nt,)),
            {
                "units": "m",
                "long_name": "vertical distance from the transducer to the bed (bottom track)",
            },
        )
    return coords


def _add_variables(
    ds: xr.Dataset,
    ue: np.ndarray,
    un: np.ndarray,
    u_up: ArrayLike | None,
    flag: np.ndarray,
    water_depth: np.ndarray,
    wd_method: str,
) -> None:
    """Add ``u_east``, ``u_north``, ``u_up``, ``qc_flag``, ``good`` and ``water_depth`` to ``ds``.

    Velocities in m/s (``(time, bin)``), the QC bit mask and its pass mask, and the
    water depth (m, ``(time,)``) with ``wd_method`` as its comment.
    """
    vel_attrs = {"units": "m s-1"}
    ds["u_east"] = (
        ("time", "bin"),
        ue,
        {**vel_attrs, "standard_name": "eastward_sea_water_velocity"},
    )
    ds["u_north"] = (
        ("time", "bin"),
        un,
        {**vel_attrs, "standard_name": "northward_sea_water_velocity"},
    )
    if u_up is not None:
        ds["u_up"] = (
            ("time", "bin"),
            np.asarray(u_up, dtype=float),
            {**vel_attrs, "standard_name": "upward_sea_water_velocity"},
        )
    ds["qc_flag"] = (
        ("time", "bin"),
        flag,
        {
            "long_name": "ADCP quality flags (0 = good)",
            "flag_masks": np.array(list(QC_FLAGS.values()), dtype=np.int16),
            "flag_meanings": " ".join(QC_FLAGS),
        },
    )
    ds["good"] = (("time", "bin"), flag == 0, {"long_name": "bin passes all QC checks"})
    ds["water_depth"] = (
        "time",
        water_depth,
        {
            "units": "m",
            "positive": "down",
            "standard_name": "sea_floor_depth_below_sea_surface",
            "long_name": "water depth at the instrument (bed to instantaneous surface)",
            "comment": wd_method,
        },
    )


def _attributes(
    path: PathLike,
    fmt: str,
    beams: _Beams,
    out_of_water: np.ndarray,
    flag: np.ndarray,
    water_depth: np.ndarray,
    wd_method: str,
) -> dict[str, object]:
    """The Dataset's ``attrs``: source, geometry, QC limits and the per-flag counts."""
    counts = {f"qc_count_{k}": int(np.count_nonzero(flag & v)) for k, v in QC_FLAGS.items()}
    return {
        "source_file": str(path),
        "source_format": fmt,
        "orientation": beams.orientation,
        "beam_angle_deg": float(beams.beam_angle),
        "cell_size_m": float(beams.cell_size),
        "min_depth_m": float(beams.min_depth),
        "max_speed_m_s": float(beams.max_speed),
        "n_out_of_water_ensembles": int(np.count_nonzero(out_of_water)),
        "n_good_bins": int(np.count_nonzero(flag == 0)),
        "water_depth_method": wd_method,
        "n_water_depth": int(np.count_nonzero(np.isfinite(water_depth))),
        "time_zone": "unknown",
        "Conventions": "CF-1.8",
        "velocity_convention": "components of the direction the water goes to",
        **counts,
    }


def _water_depth(
    depth: np.ndarray,
    out_of_water: np.ndarray,
    orientation: str,
    instrument_height: float | None,
    note: str | None,
    bottom_range: ArrayLike | None,
    nt: int,
) -> tuple[np.ndarray, str]:
    """``water_depth(time)`` and a sentence on how it was derived (see the module docstring)."""
    nan = np.full(nt, np.nan)
    if orientation == "up":
        if instrument_height is None:
            return nan, (
                "not derived: the height of the transducer above the bed is unknown "
                "(pass instrument_height=<m>)"
            )
        h = float(instrument_height)
        if not (np.isfinite(h) and h >= 0):
            return nan, f"not derived: instrument_height = {instrument_height!r} is not >= 0"
        wd = np.where(out_of_water, np.nan, depth + h)
        src = f", {note}" if note else ""
        return wd, (
            f"transducer depth D(t) + instrument height above the bed "
            f"({h:g} m{src}); NaN out of the water"
        )
    if bottom_range is None:
        return nan, "not derived: a down-looking instrument without bottom track"
    b = np.broadcast_to(np.asarray(bottom_range, dtype=float), (nt,))
    with np.errstate(invalid="ignore"):
        wd = np.where(np.isfinite(b) & (b > 0), depth + b, np.nan)
    return wd, (
        "transducer depth D(t) + bottom-track range to the bed (median over the beams); "
        "NaN where the bottom track is missing"
    )

