"""Physics: current profiles, linear waves on them and their second-order bound waves.

Imports only :mod:`estuarywaves.runtime`.  The profiles (``U(z)`` in the
surface frame, ``z`` upward), the dispersion relation ``k(ω)`` by direct
integration of the Rayleigh equation, and the second-order kernels ``A±``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "profiles": [
        "Profile", "linear", "exponential", "uniform", "sampled", "vector", "VectorProfile",
        "ProfileFitWarning",
    ],
    "dispersion": ["wavenumber", "linear_modes", "CriticalLayerError", "CriticalLayerWarning"],
    "second_order": ["kernels", "directional_kernels", "KernelInfo", "DirectionalKernelInfo"],
    "still_water": ["no_current_wavenumber"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
    from .dispersion import CriticalLayerError, CriticalLayerWarning, linear_modes, wavenumber
    from .profiles import (
        Profile,
        ProfileFitWarning,
        VectorProfile,
        exponential,
        linear,
        sampled,
        uniform,
        vector,
    )
    from .second_order import DirectionalKernelInfo, KernelInfo, directional_kernels, kernels
    from .still_water import no_current_wavenumber
