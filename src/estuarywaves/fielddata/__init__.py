"""Field data: JONSWAP fits, continuations, pairing, tidal phase, water depth, frames.

Turns what the readers give into the engine's inputs.  Imports
:mod:`estuarywaves.physics`, :mod:`estuarywaves.seas` and
:mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "frames": ["intrinsic_spectrum", "absolute_spectrum", "blocking_frequency", "FrameSpectrum"],
    "jonswap_fit": ["fit_jonswap", "fit_jonswap_1d", "JonswapFit"],
    "extrapolation": [
        "extrapolate", "extrapolate_vector", "compare_methods", "Extrapolation", "METHODS",
    ],
    "pairing": ["pair", "along_wave_profile", "mean_wave_direction"],
    "tidal": ["tidal_phase", "PHASES"],
    "water_depth": ["sea_state_depth", "SeaStateDepth"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
    from .extrapolation import (
        METHODS,
        Extrapolation,
        compare_methods,
        extrapolate,
        extrapolate_vector,
    )
    from .frames import FrameSpectrum, absolute_spectrum, blocking_frequency, intrinsic_spectrum
    from .jonswap_fit import JonswapFit, fit_jonswap, fit_jonswap_1d
    from .pairing import along_wave_profile, mean_wave_direction, pair
    from .tidal import PHASES, tidal_phase
    from .water_depth import SeaStateDepth, sea_state_depth
