"""A directional spectrum in closed form for the tests of 2-D spectra and their moments."""

import numpy as np

from estuarywaves.seas import spreading as sp


def cos2s_spectrum_2d(s=6.0, theta_from_deg=250.0, dirs=None):
    """A 2-D spectrum ``efth(time, freq, dir)`` (m²/Hz/degree) of three equal times: a Gaussian
    frequency spectrum ``e(f)`` spread by cos-2s of ``s`` about ``theta_from_deg`` (degrees,
    coming from); returns ``(dataset, e)``."""
    import xarray as xr

    dirs = np.arange(0.0, 360.0, 2.0) if dirs is None else dirs
    f = np.linspace(0.05, 0.4, 30)
    e = np.exp(-((f - 0.1) ** 2) / 0.002)
    alpha = np.deg2rad(dirs)
    d = sp.cos2s(alpha, np.full(f.size, np.deg2rad(theta_from_deg)), np.full(f.size, s))
    efth = e[None, :, None] * d[None] * np.pi / 180 * np.ones((3, 1, 1))
    return xr.Dataset(
        {"efth": (("time", "freq", "dir"), efth)},
        coords={"time": np.arange(3).astype("datetime64[h]"), "freq": f,
                "dir": ("dir", dirs, {"units": "degree"})},
    ), e
