"""Seas: spectra, directions, random seas, their synthesis and their statistics.

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
