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
    # bandwidth correction of order ν_L; Monte Carlo error from the spread between records
    assert abs(m["skewness"] - lam) < 4 * m["skewness_se"] + 0.02 * lam
    assert abs(m["skewness"] - 1.2 * lam) > 4 * m["skewness_se"] + 0.02 * lam


def test_narrowband_coefficient_without_current_if_available():
    so = pytest.importorskip("estuarywaves.second_order")
    from estuarywaves import profiles

    fn = getattr(so, "narrowband_coefficient", None)
    if fn is None:
        pytest.skip("no narrow-band helper")
    assert fn(1.2, profiles.uniform(), 9.81) == pytest.approx(1.2**2 / (2 * 9.81), rel=1e-6)
