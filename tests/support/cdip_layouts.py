"""CDIP displacement records rewritten in the flat layout of CDIP's archive ``p1`` files."""

from __future__ import annotations

import netCDF4
import numpy as np
import xarray as xr


def write_flat_cdip(src, dst, drop=()):
    """The XYZ group of ``src`` in the flat layout of CDIP's archive ``p1`` files."""
    from estuarywaves.io.cdip_xyz import FLAT_NAMES

    with netCDF4.Dataset(src) as nc, netCDF4.Dataset(dst, "w") as out:
        g = nc.groups["XYZ"]
        g.set_auto_mask(False)
        out.createDimension("xyzCount", g["z"].size)
        for name in ("z", "x", "y", "FlagPrimary"):
            v = g[name]
            w = out.createVariable(FLAT_NAMES[name], v.dtype, ("xyzCount",))
            w[:] = v[:]
            w.long_name = {"z": "vertical displacement", "x": "north/south displacement",
                           "y": "east/west displacement"}.get(name, name)
        for name in ("SampleRate", "FilterDelay"):
            if name in drop:
                continue
            w = out.createVariable(FLAT_NAMES[name], "f4", ())
            w[...] = np.asarray(g[name][...]).ravel()[0]
        start = out.createVariable("xyzStartTime", "i4", ())
        t0 = xr.open_dataset(src, group="XYZ")["t"].values[0]
        start[...] = int((t0 - np.datetime64("1970-01-01T00:00:00", "ns")).astype("int64")
                         // 10**9)
        start.units = "seconds since 1970-01-01 00:00:00 UTC"
