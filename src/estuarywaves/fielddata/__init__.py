"""Field data: JONSWAP fits, continuations, pairing, tidal phase, water depth, frames.

Turns what the readers give into the engine's inputs.  Imports
:mod:`estuarywaves.physics`, :mod:`estuarywaves.seas` and
:mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
