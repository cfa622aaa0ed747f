"""Exact tails against brute force at full size (``make slow``): 10⁷ draws and 10⁷ waves."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import estuarywaves as ew
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.seas.ensemble import StatisticsOptions, run_ensemble
from estuarywaves.theory import expected_largest_crest_exact, sea_quadratic_form, second_order_tails

pytestmark = pytest.mark.slow

CASES = {
    "no shear": (ew.uniform(), None),
    "beta+0.3": (ew.exponential(2.5, 0.3), None),
    "beta-0.3": (ew.exponential(2.5, -0.3), None),
    "sheared, finite depth": (ew.linear(0.3), 3.0),
}


def _sea(profile, depth, n=64):
    w = np.linspace(0.2, 5.0, 3000)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        return ew.sea_state(w, ew.jonswap(w, 0.2, 1.0), profile, n_components=n, g=1.0,
                            depth=depth)


def test_marginal_against_ten_million_direct_draws():
    sea = _sea(ew.exponential(2.5, 0.3), None, n=32)
    x = np.array([0.5, 0.75, 1.0, 1.25])
    t = second_order_tails(sea, x)
    rng = np.random.default_rng(17)
    counts, n = np.zeros(x.size), 0
    am = sea.a_minus.copy()
    np.fill_diagonal(am, 0)
    for _ in range(50):
        c = rng.rayleigh(np.sqrt(sea.energy), (200_000, sea.omega.size)) * np.exp(
            1j * rng.uniform(0, 2 * np.pi, (200_000, sea.omega.size)))
        zeta = c.real.sum(1) + np.sum((c @ sea.a_plus) * c, 1).real + np.sum(
            (c @ am) * c.conj(), 1).real
        counts += np.sum(zeta[:, None] > x * t.hs, 0)
        n += zeta.size
    se = np.sqrt(n * t.elevation * (1 - t.elevation))
    assert np.all(np.abs(counts - n * t.elevation) < 3 * se), (counts, n * t.elevation)


@pytest.mark.parametrize("case", list(CASES))
def test_crest_tail_against_ten_million_waves(case):
    profile, depth = CASES[case]
    sea = _sea(profile, depth)
    options = StatisticsOptions(largest_n=(100, 1000, 10000))
    res = run_ensemble(sea, 11_500, 5638.0, 0.15, seed=23, options=options)
    crests = res.nonlinear.crests
    n = crests.total
    assert n >= 1e7
    t = second_order_tails(sea, [1.0, 1.25], hs=sea.hs)
    for k, level in enumerate((1.0, 1.25)):
        count = crests.counts[crests.edges[:-1] >= level - 1e-12].sum()
        assert abs(count - n * t.crest[k]) < 3 * np.sqrt(n * t.crest[k]), (level, count,
                                                                            n * t.crest[k])
    # the expected largest crest (Rice-Poisson) against the Monte Carlo one: grouping makes
    # the Poisson form high, by 1-3 % (measured, docs/rogue_probability.md); never low
    largest = res.nonlinear.largest_crests
    for n_waves, mean, se in zip(largest["n"], largest["mean"], largest["se"], strict=True):
        exact = 4 * expected_largest_crest_exact(sea_quadratic_form(sea), n_waves=n_waves,
                                                 hs=sea.hs)
        assert mean - 3 * se < exact < 1.05 * mean + 3 * se, (n_waves, exact, mean, se)
