"""Runtime: errors, threads, chunking, atomic outputs and scale-out; the package's lowest role.

Nothing here knows about waves.  Every other role may import it; it imports no
other role of the package.
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
