"""Seas: spectra, directions, random seas, their synthesis and their statistics.

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from .directional_sampling import DirectionalComponents, directional_components
from .ensemble import EnsembleResult, StatisticsOptions, run_ensemble
from .random_sea import (
    SeaState,
    elevation,
    equal_energy_components,
    random_components,
    sea_state,
    time_axis,
)
from .record_statistics import (
    crests,
    maxima,
    rogue_probability,
    skewness_kurtosis,
    summarise_record,
)
from .spectra import (
    SpectralParameters,
    bulk_steepness,
    jonswap,
    moments,
    omega_grid,
    spectral_parameters,
)
from .spreading import SpreadingWarning, cos2s, from_moments, mem
from .synthesis import Synthesizer, elevation_direct

__all__ = [
    "jonswap",
    "omega_grid",
    "moments",
    "spectral_parameters",
    "SpectralParameters",
    "bulk_steepness",
    "cos2s",
    "mem",
    "from_moments",
    "SpreadingWarning",
    "SeaState",
    "sea_state",
    "equal_energy_components",
    "random_components",
    "elevation",
    "time_axis",
    "Synthesizer",
    "elevation_direct",
    "run_ensemble",
    "EnsembleResult",
    "StatisticsOptions",
    "crests",
    "maxima",
    "skewness_kurtosis",
    "rogue_probability",
    "summarise_record",
    "directional_components",
    "DirectionalComponents",
]
