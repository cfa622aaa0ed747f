"""Confidence intervals the campaign tables share: t-intervals of means, Wilson intervals.

:func:`mean_ci` is the mean over sea states with its Student-t interval;
:func:`pooled_rogue` the rogue-wave probability pooled over sea states,
``Σ k / Σ n``, with its Wilson score interval.  Used by
:mod:`estuarywaves.campaign.summary` and
:mod:`estuarywaves.campaign.measured_columns`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["mean_ci", "pooled_rogue"]


def mean_ci(values: NDArray[np.float64], alpha: float = 0.05) -> tuple[float, float, float]:
    """The mean of the finite values and its ``1 − alpha`` Student-t interval.

    Parameters
    ----------
    values : array_like of float
        One value a sea state; NaN and infinite values are left out.
    alpha : float
        One minus the confidence level of the interval.

    Returns
    -------
    mean, low, high : float
        ``(NaN, NaN, NaN)`` without a finite value; the value and ``(NaN, NaN)``
        with one.
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (np.nan, np.nan, np.nan)
    if v.size == 1:
        return (float(v[0]), np.nan, np.nan)
    from statsmodels.stats.weightstats import DescrStatsW

    d = DescrStatsW(v)
    lo, hi = d.tconfint_mean(alpha)
    return (float(d.mean), float(lo), float(hi))


def pooled_rogue(counts: list[tuple[int, int]], alpha: float = 0.05
                 ) -> tuple[float, float, float, int, int]:
    """The pooled rate ``Σ k / Σ n`` of ``(k, n)`` counts and its Wilson interval.

    Parameters
    ----------
    counts : list of (int, int)
        For each sea state, the rogue crests ``k`` among its ``n`` crests.
    alpha : float
        One minus the confidence level of the interval.

    Returns
    -------
    tuple
        ``(rate, low, high, k, n)`` with the interval clipped to ``[0, 1]``;
        ``(NaN, NaN, NaN, 0, 0)`` when there is no crest.
    """
    from statsmodels.stats.proportion import proportion_confint

    k = sum(c for c, _ in counts)
    n = sum(m for _, m in counts)
    if n == 0:
        return (np.nan, np.nan, np.nan, 0, 0)
    lo, hi = proportion_confint(k, n, alpha=alpha, method="wilson")
    return (k / n, float(np.clip(lo, 0.0, 1.0)), float(np.clip(hi, 0.0, 1.0)), k, n)
