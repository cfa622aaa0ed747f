"""The exact second-order statistics of one prediction, from its kernels.

Every prediction the campaign reports is given its exact statistics
(:mod:`estuarywaves.theory.exact_tails`), on the components and kernels of the
sea state it is made for (the frame of the point that records it included):

* ``exact_skewness``: the leading-order skewness ``3E[ζ₁²ζ₂]/σ³``
  (:func:`estuarywaves.theory.leading_order_skewness`), converged in the
  number of components;
* ``exact_rogue``: ``P(ζ_c > 1.25 Hs)``, and ``exact_crest`` at
  :data:`EXACT_LEVELS` (0.5 to 2.2 Hs), from the exact crest tails;
* ``exact_largest_crest_1000``: the expected largest crest among 1000 waves,
  in Hs (Rice–Poisson; :func:`estuarywaves.theory.expected_largest_crest_exact`),
  and ``exact_largest_crest``, in σ, among each of the ensemble's ``largest_n``;
* ``exact_components`` and ``exact_cutoff_hz``: the number of components and
  the highest frequency of the spectrum they cover: every statistic beyond
  leading order depends on both (``docs/rogue_probability.md``);
* ``exact_nonlinearity``: ``max |λ_k|`` of the quadratic form, against which
  the saddlepoint's error is stated
  (:data:`~estuarywaves.theory.exact_tails.NONLINEARITY_LIMIT`).

``Hs`` is ``4 sqrt(m₀)`` of the components, as in the Monte Carlo statistics.
:func:`count_z_score` sets a Monte Carlo count against the exact probability.
"""

from __future__ import annotations

import numpy as np

from estuarywaves.seas.record_statistics import ROGUE_THRESHOLD
from estuarywaves.theory import exact_tails
from estuarywaves.theory.narrow_band import leading_order_skewness
from estuarywaves.theory.quadratic_sea import sea_quadratic_form

__all__ = ["EXACT_LEVELS", "EXACT_PAIR_STEPS", "LARGEST_WAVES", "tail_columns",
           "count_z_score"]

#: Crest levels of the exact exceedance, in Hs: the exceedance figure's range, then the
#: levels the largest crest among 1000 waves needs (interpolated between them in log ν⁺).
EXACT_LEVELS = (0.5, 0.75, 1.0, 1.25, 1.5, 1.8, 2.2)

#: Level step of any further rates the largest crest needs, in Hs (between the levels
#: ``log ν⁺`` is interpolated monotonically).
LARGEST_STEP = 0.3

#: Waves of the tabulated expected largest crest.
LARGEST_WAVES = 1000

#: RK4 steps of the pair grid of the exact statistics' kernels on a curved profile (the
#: Monte Carlo seas keep :data:`~estuarywaves.physics.second_order.PAIR_STEPS`); its
#: discretisation error in the exact statistics is far below the saddlepoint's stated
#: error (docs/rogue_probability.md).
EXACT_PAIR_STEPS = 128

#: Relative accuracy of the tails' quadratures (far below the saddlepoint's own error).
RTOL = 1e-7


def tail_columns(sea: object, largest_n: tuple[int, ...] = (),
                 levels: tuple[float, ...] = EXACT_LEVELS) -> dict[str, object]:
    """The ``exact_*`` fields of a prediction from its sea state (module docstring).

    Parameters
    ----------
    sea : SeaState
        Components and kernels of the prediction, with ``omega`` the
        frequencies at the recording point (absolute ones at a point fixed in
        the Earth frame).
    largest_n : tuple of int
        Numbers of waves of ``exact_largest_crest`` (σ units).
    levels : tuple of float
        Crest levels of the tails, in Hs; must hold the rogue-wave level
        (:data:`~estuarywaves.seas.record_statistics.ROGUE_THRESHOLD`).  The
        largest crest interpolates between them (and computes the further rates
        it needs), so fewer levels move it within the interpolation's accuracy.
    """
    form = sea_quadratic_form(sea)
    hs = float(sea.hs)
    tails = exact_tails.form_tails(form, levels, hs, elevation=False, rtol=RTOL)
    edges = getattr(sea, "edges", None)
    cutoff = float(edges[-1]) if edges is not None else float(np.max(sea.omega))
    largest = exact_tails.largest_crests(form, (LARGEST_WAVES, *largest_n), hs=hs, known=tails,
                                         rtol=RTOL, step=LARGEST_STEP)
    return {
        "exact_skewness": float(leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus)),
        "exact_rogue": tails.at(ROGUE_THRESHOLD),
        "exact_largest_crest_1000": float(largest[0]),
        "exact_components": int(sea.omega.size),
        "exact_nonlinearity": tails.nonlinearity,
        "exact_cutoff_hz": cutoff / (2.0 * np.pi),
        "exact_crest_levels": [float(x) for x in tails.levels],
        "exact_crest": [float(x) for x in tails.crest],
        "exact_largest_crest": [float(x) * hs / form.sigma for x in largest[1:]],
    }


def count_z_score(count: int, n: int, probability: float) -> float:
    """``(k − n p)/sqrt(n p (1 − p))``: a Monte Carlo count ``k`` of ``n`` against ``p``.

    NaN without crests or without a probability.
    """
    if n <= 0 or not np.isfinite(probability) or not 0.0 < probability < 1.0:
        return np.nan
    return float((count - n * probability) / np.sqrt(n * probability * (1.0 - probability)))
