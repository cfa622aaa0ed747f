"""Frequency spectrum and directional moments of a measured two-dimensional spectrum.

A wavespectra-style file holds ``efth(time, freq, dir)`` in m²/Hz/degree, with
``dir`` the direction the waves come **from**, clockwise from north.  Integrated
over direction with the circular midpoint weights ``Δα_j``
(:func:`estuarywaves.seas.spreading.circular_widths`), it gives the frequency
spectrum ``efth(f) = Σ_j efth_j Δα_j`` and the Fourier moments ``a1, b1, a2, b2``
of the normalised directional distribution, in the file convention that the
readers give (:mod:`estuarywaves.io`).  The way back is
:func:`estuarywaves.seas.spreading.to_2d`.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from estuarywaves.seas.spreading import circular_widths, moment_attrs

__all__ = ["from_2d"]


def from_2d(ds: xr.Dataset, *, dir_name: str = "dir", var: str = "efth") -> xr.Dataset:
    """Frequency spectrum and moments of a wavespectra-style 2-D spectrum.

    Parameters
    ----------
    ds : xarray.Dataset
        ``efth(..., freq, dir)`` in m²/Hz/degree, ``freq`` in Hz, ``dir`` in
        degrees, the direction the waves come **from**, clockwise from north
        (wavespectra's convention).
    dir_name, var : str
        Names of the direction coordinate and the spectrum variable.

    Returns
    -------
    xarray.Dataset
        ``efth(..., freq)`` = ``Σ_j efth_j Δα_j`` (m²/Hz) and ``a1, b1, a2, b2``
        (..., freq) = ``Σ_j efth_j {cos, sin}(nα_j) Δα_j / efth(f)``, with the
        circular midpoint weights ``Δα_j`` (:func:`circular_widths`, in
        degrees); moments are NaN where ``efth(f) = 0``.

    Raises
    ------
    ValueError
        Missing variable or coordinate, or a direction not in degrees.
    """
    if var not in ds:
        raise ValueError(f"from_2d: no variable {var!r} (expected {var}(..., freq, {dir_name}))")
    e = ds[var]
    if dir_name not in e.dims or "freq" not in e.dims:
        raise ValueError(f"from_2d: {var} has dims {e.dims}, expected (..., freq, {dir_name})")
    units = ds[dir_name].attrs.get("units", "degree")
    if str(units).lower() not in ("degree", "degrees", "deg", "degree_true", "degrees_true"):
        raise ValueError(f"from_2d: coordinate {dir_name} has units {units!r}, expected degrees")
    alpha = np.deg2rad(np.asarray(ds[dir_name].values, dtype=float))
    w = xr.DataArray(np.rad2deg(circular_widths(alpha)), dims=(dir_name,))
    ang = xr.DataArray(alpha, dims=(dir_name,))
    e1 = (e * w).sum(dir_name, skipna=False)
    out = xr.Dataset({"efth": e1})
    out["efth"].attrs = {
        "units": "m2 Hz-1",
        "standard_name": "sea_surface_wave_variance_spectral_density",
        "long_name": "variance density per Hz (integrated over direction)",
    }
    pos = e1 > 0
    for name, n, f in (("a1", 1, np.cos), ("b1", 1, np.sin), ("a2", 2, np.cos), ("b2", 2, np.sin)):
        m = (e * w * f(n * ang)).sum(dir_name, skipna=False) / e1.where(pos)
        out[name] = m
        out[name].attrs = moment_attrs(name)
    out = out.assign_coords({c: ds[c] for c in e.coords if c != dir_name and c in e1.dims})
    out.attrs = dict(ds.attrs)
    out.attrs["directional_source"] = f"integrated from {var}(..., freq, {dir_name})"
    return out
