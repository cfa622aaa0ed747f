"""Theory: narrow-band statistics, Forristall's crest distribution, validity, omissions.

Closed forms that need no simulation, one job a module: :mod:`.narrow_band`
(densities, skewness, crest exceedance, maxima), :mod:`.no_current` (the
shear-free Stokes and set-down coefficients), :mod:`.forristall` (Forristall's
(2000) Weibull crest distribution), :mod:`.validity` (steepness flags,
second-order validity, long-wave resonance) and :mod:`.critical_omission`
(what the omitted critical-layer entries are worth).

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`, never the seas.
"""

from __future__ import annotations

from .critical_omission import OmissionEffect, omission_effect
from .forristall import (
    ForristallParameters,
    forristall_crest_exceedance,
    forristall_parameters,
    forristall_rogue_probability,
    forristall_weibull,
)
from .narrow_band import (
    EULER_GAMMA,
    cartwright_longuet_higgins_pdf,
    crest_exceedance,
    crest_pdf,
    expected_largest_crest,
    gaussian_pdf,
    gram_charlier_pdf,
    leading_order_skewness,
    narrowband_skewness,
    narrowband_skewness_spread,
    rayleigh_crest_exceedance,
    rayleigh_crest_pdf,
    second_order_skewness,
    spread_kernel_deep_water,
)
from .no_current import setdown_coefficient_no_current, stokes_coefficient_no_current
from .validity import (
    PAPER_STEEPNESS,
    STEEPNESS_LIMIT,
    LongWaveResonance,
    SecondOrderValidity,
    long_wave_resonance,
    second_order_validity,
    steepness_flag,
    stokes_ratio,
    ursell_number,
    validity_flags,
)

__all__ = [
    "EULER_GAMMA",
    "gaussian_pdf",
    "gram_charlier_pdf",
    "narrowband_skewness",
    "narrowband_skewness_spread",
    "spread_kernel_deep_water",
    "leading_order_skewness",
    "second_order_skewness",
    "rayleigh_crest_exceedance",
    "rayleigh_crest_pdf",
    "crest_exceedance",
    "crest_pdf",
    "cartwright_longuet_higgins_pdf",
    "expected_largest_crest",
    "stokes_coefficient_no_current",
    "setdown_coefficient_no_current",
    "forristall_parameters",
    "forristall_weibull",
    "forristall_crest_exceedance",
    "forristall_rogue_probability",
    "ursell_number",
    "stokes_ratio",
    "SecondOrderValidity",
    "second_order_validity",
    "ForristallParameters",
    "LongWaveResonance",
    "long_wave_resonance",
    "steepness_flag",
    "validity_flags",
    "PAPER_STEEPNESS",
    "STEEPNESS_LIMIT",
    "omission_effect",
    "OmissionEffect",
]
