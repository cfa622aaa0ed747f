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

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
