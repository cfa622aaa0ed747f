"""Physics: current profiles, linear waves on them and their second-order bound waves.

Imports only :mod:`estuarywaves.runtime`.  The profiles (``U(z)`` in the
surface frame, ``z`` upward), the dispersion relation ``k(ω)`` by direct
integration of the Rayleigh equation, and the second-order kernels ``A±``.
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
