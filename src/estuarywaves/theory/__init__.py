"""Theory: narrow-band statistics, Forristall's crest distribution, validity, omissions.

Closed forms that need no simulation, one job a module: :mod:`.narrow_band`
(densities, skewness, crest exceedance, maxima), :mod:`.no_current` (the
shear-free Stokes and set-down coefficients), :mod:`.forristall` (Forristall's
(2000) Weibull crest distribution), :mod:`.validity` (steepness flags,
second-order validity, long-wave resonance) and :mod:`.critical_omission`
(what the omitted critical-layer entries are worth), :mod:`.quadratic_sea`
(a sea state at a point as quadratic forms in Gaussian variables),
:mod:`.exact_tails` (exact second-order elevation and crest tails, the rogue
probability of any kernels) and :mod:`.unbiased_tails` (their unbiased
reference on common random numbers).

Imports :mod:`estuarywaves.physics` and :mod:`estuarywaves.runtime`, never the seas.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "narrow_band": [
        "EULER_GAMMA", "gaussian_pdf", "gram_charlier_pdf", "narrowband_skewness",
        "narrowband_skewness_spread", "spread_kernel_deep_water", "leading_order_skewness",
        "second_order_skewness", "rayleigh_crest_exceedance", "rayleigh_crest_pdf",
        "crest_exceedance", "crest_pdf", "cartwright_longuet_higgins_pdf",
        "expected_largest_crest",
    ],
    "no_current": ["stokes_coefficient_no_current", "setdown_coefficient_no_current"],
    "forristall": [
        "forristall_parameters", "forristall_weibull", "forristall_crest_exceedance",
        "forristall_rogue_probability", "ForristallParameters",
    ],
    "validity": [
        "ursell_number", "stokes_ratio", "SecondOrderValidity", "second_order_validity",
        "LongWaveResonance", "long_wave_resonance", "steepness_flag", "validity_flags",
        "PAPER_STEEPNESS", "STEEPNESS_LIMIT",
    ],
    "critical_omission": ["omission_effect", "OmissionEffect"],
    "quadratic_sea": ["SeaQuadraticForm", "quadratic_form", "sea_quadratic_form"],
    "exact_tails": [
        "CREST_VALID_FROM", "RATE_ERROR_BOUND", "NONLINEARITY_LIMIT",
        "SecondOrderTails", "second_order_tails",
        "form_tails",
        "elevation_exceedance", "upcrossing_rate", "expected_largest_crest_exact",
        "largest_crests",
    ],
    "unbiased_tails": ["LineSampling", "line_sampling"],
})

if TYPE_CHECKING:  # for static analysis; loaded on first use at run time
    from .critical_omission import OmissionEffect, omission_effect
    from .exact_tails import (
        CREST_VALID_FROM,
        NONLINEARITY_LIMIT,
        RATE_ERROR_BOUND,
        SecondOrderTails,
        elevation_exceedance,
        expected_largest_crest_exact,
        form_tails,
        largest_crests,
        second_order_tails,
        upcrossing_rate,
    )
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
    from .quadratic_sea import SeaQuadraticForm, quadratic_form, sea_quadratic_form
    from .unbiased_tails import LineSampling, line_sampling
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
