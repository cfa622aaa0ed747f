"""The CMAR sample record with its stated geometry, and the bin heights expected of ADCP readers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io import ReadWarning

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
CMAR = SAMPLE / "2019-01-17_Long_Beach.txt"
GEOM = {"instrument_height": 0.5, "first_bin_range": 1.0, "bin_size": 1.0}


def below_surface(z):
    """Expected heights: NaN for bins above the instantaneous surface."""
    z = np.asarray(z, dtype=float)
    return np.where(z <= 0, z, np.nan)


def read_cmar_sample() -> xr.Dataset:
    """The CMAR sample record read at its stated zone and geometry (3 ensembles out of water)."""
    with pytest.warns(ReadWarning, match="3 of 2096 ensembles out of the water"):
        return eio.read_adcp(CMAR, timezone="UTC-04:00", **GEOM)
