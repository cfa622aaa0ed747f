"""Records: measured surface-elevation records and spectra, checked and summarised.

Quality control of the samples (:mod:`~estuarywaves.records.qc`), the surface
elevation of a pressure record (:mod:`~estuarywaves.records.pressure_elevation`),
statistics of blocks with their standard errors
(:mod:`~estuarywaves.records.block_statistics`), whether a block is a sea
(:mod:`~estuarywaves.records.block_plausibility`), the split of a block into its
low-frequency part and its wave band (:mod:`~estuarywaves.records.band_split`) and
the moments of a measured two-dimensional spectrum
(:mod:`~estuarywaves.records.directional_moments`).

Imports :mod:`estuarywaves.seas`, :mod:`estuarywaves.physics` and
:mod:`estuarywaves.runtime`; :mod:`estuarywaves.io` imports it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "qc": ["QCOptions", "QC_REASONS", "qc_masks", "runs_of"],
    "pressure_elevation": ["PressureElevation", "pressure_to_elevation", "elevation_gain"],
    "block_statistics": [
        "BlockStatistics", "block_segments", "block_edges", "good_runs", "lagged_products",
        "moment_standard_errors", "welch_spectrum", "EXCEEDANCE_LEVELS",
    ],
    "block_plausibility": ["PlausibilityOptions", "Plausibility", "PLAUSIBILITY_TESTS",
                           "troughs"],
    "band_split": ["BandMoments", "split_run", "band_moments", "band_edges"],
    "directional_moments": ["from_2d"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
    from .band_split import BandMoments, band_edges, band_moments, split_run
    from .block_plausibility import PLAUSIBILITY_TESTS, Plausibility, PlausibilityOptions, troughs
    from .block_statistics import (
        EXCEEDANCE_LEVELS,
        BlockStatistics,
        block_edges,
        block_segments,
        good_runs,
        lagged_products,
        moment_standard_errors,
        welch_spectrum,
    )
    from .directional_moments import from_2d
    from .pressure_elevation import PressureElevation, elevation_gain, pressure_to_elevation
    from .qc import QC_REASONS, QCOptions, qc_masks, runs_of
