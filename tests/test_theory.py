import numpy as np
import pytest
from scipy import integrate

from estuarywaves import ensemble, simulate, theory


def test_gram_charlier_integrates_to_one_with_stated_skewness():
    for lam in (0.0, 0.2, 0.5):
        m = [
            integrate.quad(
                lambda x, j=j, lam=lam: x**j * theory.gram_charlier_pdf(x, lam), -np.inf, np.inf
            )[0]
            for j in range(4)
        ]
        assert m[0] == pytest.approx(1.0, abs=1e-10)
        assert m[1] == pytest.approx(0.0, abs=1e-10)
        assert m[2] == pytest.approx(1.0, abs=1e-10)
        assert m[3] == pytest.approx(lam, abs=1e-10)
    np.testing.assert_allclose(theory.gram_charlier_pdf([0.3, 2.0], 0.0),
                               theory.gaussian_pdf([0.3, 2.0]))


def test_crest_exceedance_tends_to_rayleigh_as_a_vanishes():
    x = np.linspace(0, 1.5, 31)
    np.testing.assert_array_equal(theory.crest_exceedance(x, 0.0),
                                  theory.rayleigh_crest_exceedance(x))
    np.testing.assert_allclose(theory.crest_exceedance(x, 1e-7),
                               np.exp(-8 * x**2), rtol=1e-4)
    assert np.all(theory.crest_exceedance(x[1:], 0.02) > theory.rayleigh_crest_exceedance(x[1:]))


def test_crest_exceedance_is_rayleigh_of_the_stokes_mapped_crest():
    """ζ_c = η + A η² with Rayleigh η: P(ζ_c > η + Aη²) = P(η' > η) = exp(−8η²/Hs²)."""
    sigma, a = 0.07, 0.55  # A = k_m/2 for k_m = 1.1, g = 1
    hs = 4 * sigma
    eta = np.linspace(0.01, 2.0, 50) * hs
    zc = eta + a * eta**2
    np.testing.assert_allclose(theory.crest_exceedance(zc / hs, a * sigma),
                               np.exp(-8 * eta**2 / hs**2), rtol=1e-12)
    # density is the negative derivative of the exceedance
    x = np.linspace(0.05, 1.4, 40)
    h = 1e-6
    num = -(theory.crest_exceedance(x + h, a * sigma) - theory.crest_exceedance(x - h, a * sigma))
    np.testing.assert_allclose(theory.crest_pdf(x, a * sigma), num / (2 * h), rtol=1e-6)
    np.testing.assert_allclose(theory.rayleigh_crest_pdf(x), 16 * x * np.exp(-8 * x**2))


def test_cartwright_longuet_higgins_limits_and_normalisation():
    for nu in (0.1, 0.5284, 0.9):
        tot = integrate.quad(theory.cartwright_longuet_higgins_pdf, -np.inf, np.inf, args=(nu,))[0]
        assert tot == pytest.approx(1.0, abs=1e-9)
    x = np.linspace(0.5, 4, 8)
    np.testing.assert_allclose(theory.cartwright_longuet_higgins_pdf(x, 1e-4),
                               x * np.exp(-x**2 / 2), rtol=1e-6)
    np.testing.assert_allclose(theory.cartwright_longuet_higgins_pdf(x, 1.0),
                               theory.gaussian_pdf(x), rtol=1e-12)


def test_expected_largest_crest_against_exact_rayleigh_maximum():
    """ν = 0: mean of the largest of N Rayleigh crests (in σ), exact integral vs the formula."""
    for n in (1e3, 1e4, 1e5):
        exact = integrate.quad(lambda x, n=n: 1 - (1 - np.exp(-x**2 / 2)) ** n, 0, 20,
                               limit=200)[0]
        approx = float(theory.expected_largest_crest(n, 0.0))
        assert abs(approx - exact) < 0.3 / np.log(n) ** 1.5 * exact
    # (1 − ν²)^{1/2} N counts zero-crossing waves
    assert theory.expected_largest_crest(1000, 0.6) == pytest.approx(
        theory.expected_largest_crest(800, 0.0))


def test_narrowband_skewness_without_shear_is_3_km_sigma():
    k_m, sigma = 1.3, 0.07
    assert theory.narrowband_skewness(sigma, k_m / 2) == pytest.approx(3 * k_m * sigma)


def test_narrowband_skewness_matches_a_simulated_narrow_sea():
    """A narrow Gaussian spectrum (ν_L ≈ 0.01) with deep-water kernels: λ₃ → 3 k_m σ."""
    w = np.linspace(0.9, 1.1, 4001)
    s = np.exp(-0.5 * ((w - 1.0) / 0.01) ** 2)
    s *= 0.07**2 / np.trapezoid(s, w)
    wi, _, _ = simulate.equal_energy_components(w, s, 64)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    sea = simulate.sea_state(w, s, n_components=64, g=1.0, kernels=kern)
    res = ensemble.run_ensemble(sea, 240, 3000.0, 0.25, seed=1, workers=2,
                                options=ensemble.StatisticsOptions(largest_n=(10,)))
    m = res.nonlinear.moments
    lam = theory.narrowband_skewness(sea.sigma, sea.params.omega_m**2 / 2)
    assert lam == pytest.approx(3 * 0.07, rel=1e-3)
    # leading order: A⁺ + A⁻ = min(k_i, k_j)/2, so λ₃ = 3σ E[min(k, k')] = 3σ (k_m − E|k − k'|/2);
    # with k = ω² ≈ 1 + 2δ and δ Gaussian of s.d. s = 0.01, E|k − k'| = 4s/sqrt(π)
    lo = theory.leading_order_skewness(sea.energy, *kern)
    assert lo / lam - 1 == pytest.approx(-2 * 0.01 / np.sqrt(np.pi), rel=0.05)
    # the Monte Carlo value against the exact skewness of the simulated sea (from the kernels)
    exact = theory.second_order_skewness(sea.energy, *kern)
    assert abs(m["skewness"] - exact) < 3 * m["skewness_se"]
    assert abs(m["skewness"] - 1.1 * exact) > 3 * m["skewness_se"]


def test_narrowband_coefficient_without_current():
    from estuarywaves import profiles, second_order

    # A⁺(ω, ω) = k/2 = ω²/(2g) without current (second-order Stokes)
    value = second_order.narrowband_coefficient(1.2, profiles.uniform(), 9.81)
    assert value == pytest.approx(1.2**2 / (2 * 9.81), rel=1e-6)


# ---------------------------------------------------------------- skewness from the kernels


def _phase_average(v, ap, am, random_amplitudes):
    """E[ζ], E[ζ²], E[ζ³], E[ζ₁²ζ₂] of ζ₁ + ζ₂ by exact quadrature (independent of the formula).

    Phases: a uniform 8-point grid per component integrates trigonometric
    polynomials of degree < 8 exactly (ζ³ has degree 6).  Rayleigh amplitudes:
    a² is exponential with mean 2v, and ζ³ is a polynomial of degree 3 in each
    a², so 4-point Gauss-Laguerre quadrature is exact.
    """
    n = v.size
    psi = 2 * np.pi * np.arange(8) / 8
    grids = np.meshgrid(*([psi] * n), indexing="ij")
    ph = np.stack([g.ravel() for g in grids], axis=1)  # (P, n)
    if random_amplitudes:
        x, w = np.polynomial.laguerre.laggauss(4)
        ag = np.meshgrid(*([x] * n), indexing="ij")
        wg = np.meshgrid(*([w] * n), indexing="ij")
        a2 = np.stack([g.ravel() for g in ag], axis=1) * 2 * v  # a² = 2v·x
        wa = np.prod(np.stack([g.ravel() for g in wg], axis=1), axis=1)
    else:
        a2, wa = (2 * v)[None, :], np.ones(1)
    out = np.zeros(4)
    for amp2, weight in zip(a2, wa, strict=True):
        a = np.sqrt(amp2)
        z1 = np.cos(ph) @ a
        cp = np.cos(ph[:, :, None] + ph[:, None, :])
        cm = np.cos(ph[:, :, None] - ph[:, None, :])
        aa = a[:, None] * a[None, :]
        z2 = np.einsum("pij,ij->p", cp, aa * ap) + np.einsum("pij,ij->p", cm, aa * am)
        z = z1 + z2
        out += weight * np.array([z.mean(), (z**2).mean(), (z**3).mean(), (z1**2 * z2).mean()])
    return out / wa.sum()


@pytest.fixture
def three_components():
    rng = np.random.default_rng(3)
    v = np.array([0.3, 0.5, 0.2]) * 0.01
    m = rng.normal(size=(3, 3))
    ap = 0.5 + 0.2 * (m + m.T)
    am = -0.3 * np.abs(m + m.T)
    np.fill_diagonal(am, 0.0)
    return v, ap, am


@pytest.mark.parametrize("random_amplitudes", [True, False])
def test_leading_order_skewness_equals_exact_phase_average(three_components, random_amplitudes):
    v, ap, am = three_components
    mean, _, _, e12 = _phase_average(v, ap, am, random_amplitudes)
    assert abs(mean) < 1e-15  # A⁻_ii = 0: ζ₂ has zero mean
    ref = 3 * e12 / v.sum() ** 1.5
    lam = theory.leading_order_skewness(v, ap, am, random_amplitudes=random_amplitudes)
    assert lam == pytest.approx(ref, rel=1e-12)
    # the diagonal terms differ between Rayleigh and fixed amplitudes
    other = theory.leading_order_skewness(v, ap, am, random_amplitudes=not random_amplitudes)
    assert abs(other - ref) > 1e-3 * abs(ref)


def test_second_order_skewness_equals_exact_phase_and_amplitude_average(three_components):
    v, ap, am = three_components
    mean, m2, m3, _ = _phase_average(v, ap, am, True)
    ref = (m3 - 3 * mean * m2 + 2 * mean**3) / (m2 - mean**2) ** 1.5
    assert theory.second_order_skewness(v, ap, am) == pytest.approx(ref, rel=1e-12)
    # the higher orders matter at this steepness (kσ ≈ 0.05): leading order differs
    lo = theory.leading_order_skewness(v, ap, am)
    assert abs(lo / ref - 1) > 1e-3


def test_second_order_skewness_tends_to_leading_order_quadratically():
    w = np.linspace(0.6, 2.4, 16)
    k = w**2
    ap = (k[:, None] + k[None, :]) / 4  # no current, deep water, g = 1
    am = -np.abs(k[:, None] - k[None, :]) / 4
    v = np.exp(-((w - 1.0) ** 2) / 0.1)
    dev = []
    for scale in (1e-4, 0.5e-4, 0.25e-4):
        vv = v / v.sum() * scale
        dev.append(
            theory.second_order_skewness(vv, ap, am) / theory.leading_order_skewness(vv, ap, am)
            - 1
        )
    # the relative correction is O((kσ)²): halving the variance halves it
    np.testing.assert_allclose(np.array(dev[:-1]) / np.array(dev[1:]), 2.0, rtol=0.02)
