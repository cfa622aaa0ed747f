"""Theory: narrow-band statistics, Forristall's crest distribution, validity, omissions.

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`, never the seas.
"""

from __future__ import annotations

from .critical_omission import OmissionEffect, omission_effect
from .narrow_band import (
    EULER_GAMMA,
    ForristallParameters,
    LongWaveResonance,
    SecondOrderValidity,
    cartwright_longuet_higgins_pdf,
    crest_exceedance,
    crest_pdf,
    expected_largest_crest,
    forristall_crest_exceedance,
    forristall_parameters,
    forristall_rogue_probability,
    forristall_weibull,
    gaussian_pdf,
    gram_charlier_pdf,
    leading_order_skewness,
    long_wave_resonance,
    narrowband_skewness,
    narrowband_skewness_spread,
    rayleigh_crest_exceedance,
    rayleigh_crest_pdf,
    second_order_skewness,
    second_order_validity,
    setdown_coefficient_no_current,
    spread_kernel_deep_water,
    stokes_coefficient_no_current,
    stokes_ratio,
    ursell_number,
)
from .validity import PAPER_STEEPNESS, STEEPNESS_LIMIT, steepness_flag, validity_flags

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
