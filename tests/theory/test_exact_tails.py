"""Exact second-order tails: closed forms, quadrature, direct sampling, Monte Carlo counts."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy import integrate, special

import estuarywaves as ew
import estuarywaves.theory.exact_tails as exact_tails
from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.seas.ensemble import StatisticsOptions, run_ensemble
from estuarywaves.seas.sensors import sensor_sea
from estuarywaves.theory import (
    crest_exceedance,
    expected_largest_crest_exact,
    line_sampling,
    quadratic_form,
    sea_quadratic_form,
    second_order_tails,
)

LEVELS = np.array([0.5, 0.75, 1.0, 1.25, 1.5])


def deep_sea(n=64, profile=None, hs=0.2, depth=None):
    """A JONSWAP sea (g = 1, ω_p = 1, k_p Hs/2 = 0.1 for hs 0.2) on a profile."""
    w = np.linspace(0.2, 5.0, 3000)
    return ew.sea_state(w, ew.jonswap(w, hs, 1.0), profile or ew.uniform(), n_components=n, g=1.0,
                        depth=depth)


class _Sea:
    def __init__(self, omega, energy, a_plus, a_minus):
        self.omega, self.energy = np.asarray(omega, float), np.asarray(energy, float)
        self.a_plus, self.a_minus = np.asarray(a_plus, float), np.asarray(a_minus, float)


def test_zero_kernels_give_rayleigh_and_the_gaussian_tail():
    sea = deep_sea(32)
    zero = _Sea(sea.omega, sea.energy, 0 * sea.a_plus, 0 * sea.a_minus)
    x = np.array([0.5, 0.8, 1.0, 1.25, 1.6, 2.0])
    t = second_order_tails(zero, x)
    assert np.allclose(t.crest, np.exp(-8 * x**2), rtol=1e-10, atol=0)
    assert np.allclose(t.elevation, special.ndtr(-4 * x), rtol=1e-10, atol=0)
    m0, m2 = np.sum(sea.energy), np.sum(sea.energy * sea.omega**2)
    assert t.zero_upcrossing_rate == pytest.approx(np.sqrt(m2 / m0) / (2 * np.pi), rel=1e-10)
    assert t.hs == pytest.approx(4 * np.sqrt(m0), rel=1e-14)


def _one_component_exceedance(a, h):
    """``P(u + a(u² − v²) > h)`` for independent standard normal u, v, by 1-D quadrature."""
    def given_v(v):
        c = h + a * v * v
        disc = 1 + 4 * a * c
        if disc <= 0:
            return 1.0
        hi, lo = (-1 + np.sqrt(disc)) / (2 * a), (-1 - np.sqrt(disc)) / (2 * a)
        return special.ndtr(-hi) + special.ndtr(lo)
    return integrate.quad(lambda v: np.exp(-v * v / 2) / np.sqrt(2 * np.pi) * given_v(v),
                          -np.inf, np.inf, epsabs=0, epsrel=1e-13, limit=400)[0]


@pytest.mark.parametrize("a_sigma", [0.02, 0.05])
def test_one_component_marginal_and_crest_law(a_sigma):
    # ζ = u + A(u² − v²): its marginal against a 1-D quadrature of the same law, and its
    # crest a + A a² (Rayleigh a) against the narrow-band law of eq. epd within the
    # saddlepoint's stated error bound
    sea = _Sea([1.0], [1.0], [[a_sigma]], [[0.0]])
    x = np.array([0.5, 1.0, 1.25, 1.5])
    t = second_order_tails(sea, x)
    exact = np.array([_one_component_exceedance(a_sigma, 4 * xi) for xi in x])
    assert np.allclose(t.elevation, exact, rtol=1e-8, atol=0)
    law = crest_exceedance(x, a_sigma)
    assert np.all(np.abs(t.crest / law - 1) < exact_tails.RATE_ERROR_BOUND)
    bound = exact_tails.RATE_ERROR_BOUND
    assert t.zero_upcrossing_rate * 2 * np.pi == pytest.approx(1.0, rel=bound)


def test_quadrature_is_converged():
    sea = deep_sea(48, ew.exponential(2.5, 0.3))
    a = second_order_tails(sea, LEVELS)
    step = exact_tails._STEP
    try:
        exact_tails._STEP = step / 2
        b = second_order_tails(sea, LEVELS)
    finally:
        exact_tails._STEP = step
    assert np.allclose(a.elevation, b.elevation, rtol=1e-10, atol=0)
    assert np.allclose(a.upcrossing_rate, b.upcrossing_rate, rtol=1e-10, atol=0)


def _direct_elevation(sea, draws, seed):
    """``ζ(0)`` of ``draws`` random realisations, by the complex double sums of the components."""
    rng = np.random.default_rng(seed)
    am = sea.a_minus.copy()
    np.fill_diagonal(am, 0)
    out = []
    for _ in range(draws // 100_000):
        c = rng.rayleigh(np.sqrt(sea.energy), (100_000, sea.omega.size)) * np.exp(
            1j * rng.uniform(0, 2 * np.pi, (100_000, sea.omega.size)))
        z2 = np.sum((c @ sea.a_plus) * c, 1).real + np.sum((c @ am) * c.conj(), 1).real
        out.append(c.real.sum(1) + z2)
    return np.concatenate(out)


def test_marginal_against_a_direct_sample():
    sea = deep_sea(32, ew.exponential(2.5, 0.3))
    x = np.array([0.5, 0.75, 1.0])
    t = second_order_tails(sea, x)
    zeta = _direct_elevation(sea, 1_000_000, seed=7)
    n = zeta.size
    for xi, p in zip(x, t.elevation, strict=True):
        count = np.sum(zeta > xi * t.hs)
        assert abs(count - n * p) < 3 * np.sqrt(n * p * (1 - p)), (xi, count, n * p)


@pytest.mark.parametrize("profile", [None, ew.exponential(2.5, 0.3), ew.exponential(2.5, -0.3)],
                         ids=["no shear", "beta+0.3", "beta-0.3"])
def test_against_line_sampling(profile):
    sea = deep_sea(48, profile)
    t = second_order_tails(sea, LEVELS)
    ls = line_sampling([sea_quadratic_form(sea)], LEVELS, samples=40_000, seed=2)
    rel_se = ls.elevation_se[0] / ls.elevation[0]
    assert np.all(np.abs(t.elevation / ls.elevation[0] - 1) < 4 * rel_se)
    rel = np.abs(t.upcrossing_rate / ls.upcrossing_rate[0] - 1)
    assert np.all(rel < np.maximum(4 * ls.upcrossing_se[0] / ls.upcrossing_rate[0], 0.005)), rel


def test_shear_ratio_against_the_common_random_number_reference():
    base = deep_sea(48)
    sheared = deep_sea(48, ew.exponential(2.5, 0.3))
    level = 3  # 1.25 Hs
    ratio = second_order_tails(sheared, LEVELS).crest[level] / second_order_tails(
        base, LEVELS).crest[level]
    ls = line_sampling([sea_quadratic_form(sheared), sea_quadratic_form(base)], LEVELS,
                       samples=60_000, seed=4)
    ref, lo, hi = ls.crest_ratio(0, 1, level)
    assert ratio > 4  # opposing shear: a rogue probability several times the shear-free one
    assert abs(ratio / ref - 1) < 0.01
    assert hi / lo - 1 < 0.02  # common random numbers: a ratio known to about 1 %


def test_crest_tail_against_a_monte_carlo_count():
    # brute-force crest counts of the same finite-N model: about 5e5 waves; a 10 % error
    # at 1.0 Hs is more than 3 standard errors
    sea = deep_sea(64, ew.exponential(2.5, 0.3))
    res = run_ensemble(sea, 500, 5638.0, 0.15, seed=11, workers=1)
    crests = res.nonlinear.crests
    n = crests.total
    t = second_order_tails(sea, [1.0], hs=sea.hs)
    assert t.hs == pytest.approx(4 * np.sqrt(np.sum(sea.energy)), rel=1e-12)
    count = crests.counts[crests.edges[:-1] >= 1.0 - 1e-12].sum()
    p = t.crest[0]
    assert n > 4e5
    assert abs(count - n * p) < 3 * np.sqrt(n * p), (count, n * p)
    assert 3 * np.sqrt(n * p) < 0.1 * n * p


def test_finite_depth_and_short_crested_and_sensor_seas():
    w = np.linspace(0.2, 3.0, 800)
    s = ew.jonswap(w, 2.0, 2 * np.pi / 8)
    deep = ew.sea_state(w, s, ew.uniform(), n_components=48)
    shallow = ew.sea_state(w, s, ew.uniform(), n_components=48, depth=12.0)
    td, ts = second_order_tails(deep, [1.25]), second_order_tails(shallow, [1.25])
    assert ts.crest[0] > td.crest[0] > np.exp(-8 * 1.25**2)
    spotter = sensor_sea(shallow, "spotter")
    assert spotter.b_plus is not None
    tq = second_order_tails(spotter, [1.25])
    ti = second_order_tails(type(spotter)(**{**spotter.__dict__, "b_plus": None, "b_minus": None}),
                            [1.25])
    assert tq.crest[0] != ti.crest[0]
    assert tq.hs == pytest.approx(4 * np.sqrt(np.sum(spotter.energy)))


def test_largest_crest_of_a_gaussian_sea_by_quadrature():
    sea = deep_sea(32)
    form = quadratic_form(sea.omega, sea.energy, 0 * sea.a_plus, 0 * sea.a_minus)
    n = 1000.0
    got = expected_largest_crest_exact(form, n_waves=n)
    ref = integrate.quad(lambda x: 1 - np.exp(-n * np.exp(-8 * x * x)), 0, 5, epsabs=1e-12)[0]
    assert got == pytest.approx(ref, rel=1e-5)
    nonlinear = expected_largest_crest_exact(sea_quadratic_form(sea), n_waves=n)
    assert nonlinear > got * 1.03
    few = expected_largest_crest_exact(form, n_waves=10)
    ref = integrate.quad(lambda x: 1 - np.exp(-10 * np.exp(-8 * x * x)), 0, 5, epsabs=1e-12)[0]
    assert few == pytest.approx(ref, rel=1e-4)
    tails = second_order_tails(sea, np.round(np.arange(0.5, 1.61, 0.1), 2))
    assert expected_largest_crest_exact(sea_quadratic_form(sea), n_waves=n, known=tails) == (
        pytest.approx(nonlinear, rel=1e-9))
    finer = expected_largest_crest_exact(sea_quadratic_form(sea), n_waves=n, step=0.05)
    assert finer == pytest.approx(nonlinear, rel=2e-4)
    with pytest.raises(ValueError, match="one of"):
        expected_largest_crest_exact(form)


def test_levels_and_hs_are_checked():
    sea = deep_sea(32)
    with pytest.raises(ValueError, match="levels"):
        second_order_tails(sea, [np.nan])
    with pytest.raises(ValueError, match="hs"):
        second_order_tails(sea, [1.0], hs=-1.0)
    t = second_order_tails(sea, [0.3, 1.0])
    assert np.isnan(t.crest[0]) and t.crest[1] > 0
    assert t.at(1.0) == t.crest[1]


@pytest.mark.parametrize("which", ["sheared, in phase", "sensor, with quadrature kernels"])
def test_tilted_positive_mean_against_direct_sampling(which):
    # E_s[Y⁺] of the rate form under the tilt of the elevation's saddlepoint at 1.25 Hs:
    # y_k independent normals of mean s b_k τ_k and variance τ_k = 1/(1 − 2sλ_k), Y = gᵀy +
    # yᵀR'y sampled 4·10⁵ times; a 2 % error would be more than 5 standard errors
    from estuarywaves.theory import compiled_tails

    if which.startswith("sheared"):
        sea = deep_sea(24, ew.exponential(2.5, -0.3))
    else:
        w = np.linspace(0.2, 3.0, 800)
        sea = sensor_sea(ew.sea_state(w, ew.jonswap(w, 2.0, 2 * np.pi / 8), ew.uniform(),
                                      n_components=24, depth=12.0), "spotter")
    form = sea_quadratic_form(sea)
    assert form.in_phase is which.startswith("sheared")
    marginal = exact_tails._Diagonal(form.eigenvalues, form.linear)
    s = exact_tails._solve(marginal, 1.25 * 4.0)
    exact = compiled_tails.tilted_positive_means(
        np.array([s]), marginal.lam, form.linear, form.rate_linear, form.rate_quadratic,
        form.in_phase, 0.125, 1e-16, 24, 4000)[0]
    tau = 1.0 / (1.0 - 2.0 * s * form.eigenvalues)
    rng = np.random.default_rng(5)
    y = s * form.linear * tau + np.sqrt(tau) * rng.standard_normal((400_000, tau.size))
    rate = y @ form.rate_linear + np.einsum("ij,jk,ik->i", y, form.rate_quadratic, y)
    positive = np.maximum(rate, 0.0)
    se = positive.std() / np.sqrt(positive.size)
    assert abs(exact - positive.mean()) < 4 * se
    assert 5 * se < 0.02 * exact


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


@pytest.mark.slow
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


@pytest.mark.slow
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
