"""The quality-control bits of a read record, decoded by the CF flag attributes."""

from __future__ import annotations

import numpy as np
import xarray as xr


def qc_flags_of(ds: xr.Dataset, name: str) -> np.ndarray:
    """Where the ``qc_flag`` bit of ``name`` is set, by the CF attributes of the variable."""
    attrs = ds["qc_flag"].attrs
    bit = dict(zip(attrs["flag_meanings"].split(), attrs["flag_masks"], strict=True))[name]
    return (ds["qc_flag"].values & bit) != 0
