"""The directional spread and the ADCP current of ``estuarywaves validate`` from its options."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

if TYPE_CHECKING:
    from estuarywaves.campaign.validation_current import RecordCurrents

__all__ = ["validation_inputs"]


def _spectra_direction(spectra: xr.Dataset | None) -> float | None:
    """Circular mean over the record of the spectra's mean wave direction (None: none)."""
    from estuarywaves.fielddata.pairing import mean_wave_direction

    if spectra is None or "dir" not in spectra:
        return None
    d = np.deg2rad(mean_wave_direction(spectra).values)
    d = d[np.isfinite(d)]
    if d.size == 0:
        return None
    return float(np.mod(np.rad2deg(np.arctan2(np.sin(d).mean(), np.cos(d).mean())), 360.0))


def validation_inputs(
    args: argparse.Namespace, spectra: xr.Dataset | None,
) -> tuple[object | None, RecordCurrents | None]:
    """``(spread, currents)`` for :func:`estuarywaves.campaign.validation.validate_record`.

    ``spread``: ``--spread S`` (cos-2s), else a function of the block start giving
    the ``--spectra`` file's distribution at that time, else None.  ``currents``:
    the ``--adcp`` record paired with the blocks, else None.

    Raises
    ------
    UsageError
        ``--adcp`` without a wave direction (``--wave-direction`` or a spectra file
        with directions).
    """
    from estuarywaves.campaign.validation_current import record_currents
    from estuarywaves.campaign.validation_spread import cos2s_spread, file_spread
    from estuarywaves.runtime.errors import UsageError

    wdir = args.wave_direction if args.wave_direction is not None else \
        _spectra_direction(spectra)
    spread = None
    if args.spread is not None:
        spread = cos2s_spread(args.spread)
    elif spectra is not None and (all(m in spectra for m in ("a1", "b1", "a2", "b2"))
                                  or ("dir" in spectra and "spread" in spectra)):
        band = (float(spectra["freq"].min()), float(spectra["freq"].max()))

        def spread(start, _wdir=wdir if wdir is not None else 0.0):
            return file_spread(spectra, start, _wdir, band)
    currents = None
    if args.adcp is not None:
        from estuarywaves.io import read_adcp

        if wdir is None:
            raise UsageError("option --adcp: needs --wave-direction DEG (the spectra give no "
                             "mean direction)")
        adcp = read_adcp(args.adcp)
        currents = record_currents(adcp, wdir, tolerance=args.adcp_tolerance, depth=args.depth,
                                   frame=args.frame, source=str(args.adcp))
    return spread, currents
