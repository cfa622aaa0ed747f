r"""Degrees of freedom of a file's band densities, from what the file states.

A band density estimated from a record of length ``T`` (s) and averaged over a
band of width ``B`` (Hz) holds ``T·B`` raw periodogram ordinates of 2 degrees
of freedom each (resolution ``1/T``), whether the averaging is over segments
or over neighbouring frequencies:

.. math::

    \nu = 2\,T\,B .

For a Datawell buoy as CDIP processes it (1600-s records; bands of 0.005 Hz
below 0.1 Hz, 0.01 Hz above) this gives 16 and 32.  A taper lowers the count
somewhat; the value is the estimate's nominal degrees of freedom.  Only files
that state both the record's time bounds and the band widths get a value; the
others state nothing, and the campaign's default is used and recorded as such.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from numpy.typing import NDArray

from estuarywaves.io._common import PathLike, ReadError

__all__ = ["record_seconds", "band_dof"]


def record_seconds(path: PathLike, ds: xr.Dataset, time_name: str,
                   conventional: tuple[str, ...]) -> tuple[NDArray[np.float64], str] | None:
    """Length of each spectrum's record (s) from its time bounds, and the variable's name.

    The bounds variable is the one the time variable names in its CF ``bounds``
    attribute, else the first of ``conventional`` present; shape (time, 2).
    Returns None when the file has none.

    Raises
    ------
    ReadError
        The bounds are not (time, 2), or a record's length is not finite and
        positive (names the variable and the spectrum).
    """
    named = ds[time_name].attrs.get("bounds") if time_name in ds.variables else None
    candidates = ((named,) if named else ()) + tuple(conventional)
    name = next((n for n in candidates if n in ds.variables), None)
    if name is None:
        return None
    b = ds[name]
    if b.ndim != 2 or b.shape[1] != 2 or b.shape[0] != ds[time_name].size:
        raise ReadError(path, f"variable {name}: shape {b.shape}, expected (time, 2)")
    v = b.values
    if np.issubdtype(v.dtype, np.datetime64) or np.issubdtype(v.dtype, np.timedelta64):
        secs = (v[:, 1] - v[:, 0]) / np.timedelta64(1, "s")
    else:
        raise ReadError(path, f"variable {name}: time bounds without time units")
    secs = np.asarray(secs, dtype=float)
    bad = ~np.isfinite(secs) | (secs <= 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ReadError(path, f"variable {name}: record length {secs[i]!r} s of spectrum {i} "
                        "is not finite and positive")
    return secs, name


def band_dof(path: PathLike, seconds: NDArray, bandwidth: NDArray, bounds_name: str,
             bandwidth_name: str) -> xr.DataArray:
    """``ν = 2 T B`` on (time, freq), a CF-style variable ``dof`` (units 1).

    Parameters
    ----------
    seconds : ndarray, shape (n_time,)
        Record lengths, s.
    bandwidth : ndarray, shape (n_freq,)
        Band widths, Hz.
    bounds_name, bandwidth_name : str
        The file's variables they come from (for the attributes and errors).

    Raises
    ------
    ReadError
        A band width is not finite and positive (names the variable and band).
    """
    bw = np.asarray(bandwidth, dtype=float)
    bad = ~np.isfinite(bw) | (bw <= 0)
    if bad.any():
        j = int(np.flatnonzero(bad)[0])
        raise ReadError(path, f"variable {bandwidth_name}: band width {bw[j]!r} Hz of band {j} "
                        "is not finite and positive")
    return xr.DataArray(
        2.0 * np.asarray(seconds, dtype=float)[:, None] * bw[None, :],
        dims=("time", "freq"),
        attrs={"units": "1", "long_name": "degrees of freedom of the band density",
               "comment": "2 x record length x band width (nominal, untapered)",
               "source": f"variables {bounds_name} and {bandwidth_name}"},
    )
