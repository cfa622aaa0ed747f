"""Small synthetic campaign files: spectra in a CSV and an up-looking ADCP's netCDF."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from estuarywaves.io.adcp_common import adcp_dataset
from estuarywaves.seas import spectra

M2 = 12.42 * 3600.0  # s


def write_spectra_csv(path: Path, times: pd.DatetimeIndex) -> None:
    """A CSV of JONSWAP spectra (Hs about 2 m, Tp 8 s), one per time, 0.04-0.45 Hz."""
    f = np.arange(0.04, 0.4501, 0.01)
    rows = []
    for i, t in enumerate(times):
        hs = 2.0 + 0.1 * np.sin(i)
        e = 2 * np.pi * spectra.jonswap(2 * np.pi * f, hs, 2 * np.pi / 8.0, 3.3)
        rows += [f"{t.isoformat()},{fi:.4f},{ei:.8g}" for fi, ei in zip(f, e, strict=True)]
    path.write_text("time,frequency,density\n" + "\n".join(rows) + "\n")


def write_adcp_nc(path: Path, times: pd.DatetimeIndex) -> None:
    """Up-looking ADCP in 20 m of water; east-west tide, strongest at the surface."""
    rng = np.random.default_rng(3)
    distance = np.arange(1.0, 19.5, 0.5)
    depth = 20.0
    z = -(depth - distance)
    t = (times - times[0]).total_seconds().to_numpy()
    amp = 0.8 * np.cos(2 * np.pi * t / M2)
    shape = 0.3 + 0.7 * np.exp(z / 4.0)
    ue = amp[:, None] * shape[None, :] + 2e-4 * rng.standard_normal((t.size, z.size))
    un = 0.01 * rng.standard_normal((t.size, z.size))
    ds = adcp_dataset(
        path, times.values, distance, ue, un, transducer_depth=np.full(t.size, depth),
        orientation="up", beam_angle=20.0, cell_size=0.5, fmt="synthetic",
        instrument_height=0.5,
    )
    ds.to_netcdf(path)
