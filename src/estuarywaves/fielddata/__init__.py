"""Field data: JONSWAP fits, continuations, pairing, tidal phase, water depth, frames.

Turns what the readers give into the engine's inputs.  Imports
:mod:`estuarywaves.physics`, :mod:`estuarywaves.seas` and
:mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from .extrapolation import METHODS, Extrapolation, compare_methods, extrapolate, extrapolate_vector
from .frames import FrameSpectrum, absolute_spectrum, blocking_frequency, intrinsic_spectrum
from .jonswap_fit import JonswapFit, fit_jonswap, fit_jonswap_1d
from .pairing import along_wave_profile, mean_wave_direction, pair
from .tidal import PHASES, tidal_phase
from .water_depth import SeaStateDepth, sea_state_depth

__all__ = [
    "intrinsic_spectrum",
    "absolute_spectrum",
    "blocking_frequency",
    "FrameSpectrum",
    "fit_jonswap",
    "fit_jonswap_1d",
    "JonswapFit",
    "extrapolate",
    "extrapolate_vector",
    "compare_methods",
    "Extrapolation",
    "METHODS",
    "pair",
    "along_wave_profile",
    "mean_wave_direction",
    "tidal_phase",
    "PHASES",
    "sea_state_depth",
    "SeaStateDepth",
]
