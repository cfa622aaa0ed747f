"""Seas: spectra, directions, random seas, their synthesis and their statistics.

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "spectra": [
        "jonswap", "omega_grid", "moments", "spectral_parameters", "SpectralParameters",
        "bulk_steepness",
    ],
    "spreading": ["cos2s", "mem", "from_moments", "SpreadingWarning"],
    "random_sea": [
        "SeaState", "sea_state", "equal_energy_components", "random_components", "elevation",
        "time_axis",
    ],
    "synthesis": ["Synthesizer", "elevation_direct"],
    "ensemble": ["run_ensemble", "EnsembleResult", "StatisticsOptions"],
    "record_statistics": [
        "crests", "maxima", "skewness_kurtosis", "rogue_probability", "summarise_record",
    ],
    "directional_sampling": ["directional_components", "DirectionalComponents"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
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
