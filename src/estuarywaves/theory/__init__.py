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

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
