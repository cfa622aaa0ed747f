"""Narrow-band and leading-order statistics (``theory.narrow_band``) against closed forms,
limits and the exact kernel sums."""

import numpy as np
import pytest
from scipy import integrate
from scipy.integrate import trapezoid

from estuarywaves import theory
from estuarywaves.campaign import shear_effect
from estuarywaves.physics import profiles
from estuarywaves.seas import ensemble, random_sea, spectra
from estuarywaves.theory import narrow_band, no_current, validity
from support.gravity import G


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
    s *= 0.07**2 / trapezoid(s, w)
    wi, _, _ = random_sea.equal_energy_components(w, s, 64)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    sea = random_sea.sea_state(w, s, n_components=64, g=1.0, kernels=kern)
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
    from estuarywaves.physics import profiles, second_order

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


# ---------------------------------------------------------------- finite depth


def test_narrowband_skewness_old_call_and_setdown_argument():
    assert theory.narrowband_skewness(0.07, 0.6) == theory.narrowband_skewness(0.07, 0.6, 0.0)
    assert theory.narrowband_skewness(0.07, 0.6, -0.2) == pytest.approx(6 * 0.07 * 0.4)


def _batch_skewness(x, n_batches=20):
    sk = []
    for b in np.array_split(x, n_batches):
        d = b - b.mean()
        sk.append(np.mean(d**3) / np.mean(d**2) ** 1.5)
    sk = np.array(sk)
    return sk.mean(), sk.std(ddof=1) / np.sqrt(n_batches)


def test_narrowband_skewness_with_setdown_monte_carlo_envelope():
    """ζ = Re z + A⁺ Re z² + A⁻₀(|z|² − 2σ²), z a circular complex Gaussian envelope."""
    rng = np.random.default_rng(11)
    sigma, a_plus, a_minus = 1.0, 0.03, -0.015
    n = 2_000_000
    z = sigma * (rng.standard_normal(n) + 1j * rng.standard_normal(n))
    zeta = z.real + a_plus * (z**2).real + a_minus * (np.abs(z) ** 2 - 2 * sigma**2)
    mc, se = _batch_skewness(zeta)
    lam = theory.narrowband_skewness(sigma, a_plus, a_minus)
    assert lam == pytest.approx(0.09)
    # neglected terms are O((Aσ)²) relative: below 1e-3 · λ here
    assert abs(mc - lam) < 4 * se + 1e-3 * lam
    # without the set-down term the prediction is rejected
    assert abs(mc - theory.narrowband_skewness(sigma, a_plus)) > 10 * se


def test_finite_depth_skewness_monte_carlo_with_sharma_dean_kernels():
    """A narrow sea at kh = 1 summed with the finite-depth double-sum kernels.

    The Monte Carlo skewness of ζ₁ + ζ₂ (independent realisations at one
    instant) matches the any-bandwidth first-order formula, which tends to
    6σ(A⁺ + A⁻₀) with the diagonal-removal factor (1 − ΣE²/σ⁴) on A⁻₀.
    """
    from references.finite_depth import kernels_no_current

    g, h = 1.0, float(np.tanh(1.0))  # ω = 1 has k h = 1
    w = np.linspace(0.985, 1.015, 64)
    e = np.exp(-0.5 * ((w - 1.0) / 0.005) ** 2)
    sigma = 0.0167
    e *= sigma**2 / e.sum()
    ap, am = kernels_no_current(w, h, g)
    a_plus = float(theory.stokes_coefficient_no_current(1.0, h, g))
    a_minus = float(theory.setdown_coefficient_no_current(1.0, h, g))
    assert a_minus < -0.5 * a_plus  # the set-down is a large correction at kh = 1
    lam = theory.leading_order_skewness(e, ap, am)
    diag = float((e**2).sum() / sigma**4)
    lam_nb = theory.narrowband_skewness(sigma, a_plus, a_minus * (1 - diag))
    assert lam == pytest.approx(lam_nb, rel=1e-4)
    rng = np.random.default_rng(5)
    samples = []
    for _ in range(5):
        c = np.sqrt(e) * (rng.standard_normal((40_000, w.size))
                          + 1j * rng.standard_normal((40_000, w.size)))
        z2 = ((c @ ap) * c).sum(axis=1).real + ((c.conj() @ am) * c).sum(axis=1).real
        samples.append(c.sum(axis=1).real + z2)
    mc, se = _batch_skewness(np.concatenate(samples))
    assert abs(mc - lam) < 4 * se + 2e-3 * lam
    assert abs(mc - theory.narrowband_skewness(sigma, a_plus)) > 10 * se


def test_shear_free_coefficients_match_references():
    from references.finite_depth import (
        setdown_coefficient,
        stokes_coefficient_no_current,
        wavenumber_no_current,
    )

    om = 2 * np.pi / np.linspace(3.0, 20.0, 18)
    for d in (1.0, 8.0, 40.0, 1e4):
        np.testing.assert_allclose(no_current.wavenumber_no_current(om, d, 9.81),
                                   wavenumber_no_current(om, d, 9.81), rtol=2e-15)
        np.testing.assert_allclose(theory.stokes_coefficient_no_current(om, d),
                                   stokes_coefficient_no_current(om, d, 9.81), rtol=1e-13)
        np.testing.assert_allclose(theory.setdown_coefficient_no_current(om, d),
                                   setdown_coefficient(om, d, 9.81), rtol=1e-12)
    np.testing.assert_allclose(theory.stokes_coefficient_no_current(om), om**2 / (2 * 9.81))
    assert np.all(theory.setdown_coefficient_no_current(om) == 0)


def test_shallow_water_skewness_cancels():
    """kd → 0: A⁻₀ → −3/(4k²d³) = −A⁺, so 6σ(A⁺ + A⁻₀) ≪ 6σA⁺."""
    d, om = 1e-3, 0.01
    ap = float(theory.stokes_coefficient_no_current(om, d, 1.0))
    am = float(theory.setdown_coefficient_no_current(om, d, 1.0))
    assert am == pytest.approx(-ap, rel=1e-5)


# ---------------------------------------------------------------- Forristall


def test_forristall_is_rayleigh_at_zero_steepness_and_ursell():
    x = np.linspace(0.0, 1.6, 33)
    for kind in ("2d", "3d"):
        alpha, beta = theory.forristall_weibull(0.0, 0.0, kind)
        assert alpha == pytest.approx(0.3536, abs=1e-4) and beta == 2.0
        np.testing.assert_allclose(theory.forristall_crest_exceedance(x, 0.0, 0.0, kind),
                                   theory.rayleigh_crest_exceedance(x), rtol=1e-14)
        assert theory.forristall_rogue_probability(0.0, 0.0, kind) == pytest.approx(
            np.exp(-12.5), rel=1e-13)


def test_forristall_hand_computed_values():
    # 2-D, S1 = 0.05, Ur = 0.1: α = 1/√8 + 0.01446 + 0.0106 = 0.378613,
    # β = 2 − 0.107985 + 0.000968 = 1.892983, P(C > 1.25 Hs) = exp(−(1.25/α)^β) = 6.826e-5
    alpha, beta = theory.forristall_weibull(0.05, 0.1, "2d")
    assert alpha == pytest.approx(0.378613, abs=1e-6)
    assert beta == pytest.approx(1.892983, abs=1e-6)
    assert theory.forristall_rogue_probability(0.05, 0.1, "2d") == pytest.approx(6.826e-5, rel=1e-3)
    # 3-D: α = 1/√8 + 0.01284 + 0.008 = 0.374393, β = 2 − 0.08956 − 0.05302 + 0.00284 = 1.86026
    alpha, beta = theory.forristall_weibull(0.05, 0.1, "3d")
    assert alpha == pytest.approx(0.374393, abs=1e-6)
    assert beta == pytest.approx(1.86026, abs=1e-6)
    # Hs = 2 m, T1 = 8 s, d = 10 m: S1 = 4π/(9.81·64) = 0.020016; k1 d ≈ 0.8863, Ur ≈ 0.2546
    p = theory.forristall_parameters(2.0, 8.0, 10.0)
    assert p.steepness == pytest.approx(0.020016, rel=1e-4)
    assert p.k1 * 10 == pytest.approx(0.8863, rel=2e-4)
    assert p.ursell == pytest.approx(0.2546, rel=1e-3)
    assert theory.forristall_parameters(2.0, 8.0).ursell == 0.0


def test_forristall_monotone():
    x = np.linspace(0.2, 1.6, 50)
    for kind in ("2d", "3d"):
        p = theory.forristall_crest_exceedance(x, 0.04, 0.1, kind)
        assert np.all(np.diff(p) < 0)
        s1 = np.linspace(0.0, 0.1, 21)
        rog = [theory.forristall_rogue_probability(s, 0.0, kind) for s in s1]
        assert np.all(np.diff(rog) > 0)  # steeper seas: higher crests
    ur = np.linspace(0.0, 0.5, 21)
    rog = [theory.forristall_rogue_probability(0.03, u, "2d") for u in ur]
    assert np.all(np.diff(rog) > 0)  # shallower (long-crested): higher crests
    # Forristall's 2-D crests exceed the narrow-band Tayfun form at moderate steepness? Both
    # exceed Rayleigh.
    assert theory.forristall_rogue_probability(0.05, 0.0) > np.exp(-12.5)
    with pytest.raises(ValueError, match="kind"):
        theory.forristall_weibull(0.05, 0.0, "4d")


# ---------------------------------------------------------------- validity, resonance


def test_ursell_and_stokes_ratio_definitions():
    assert theory.ursell_number(2.0, 0.1, 10.0) == pytest.approx(2.0 / (0.01 * 1000))
    assert theory.ursell_number(2.0, 0.1, None) == 0.0
    k, hs = 0.05, 3.0
    assert theory.stokes_ratio(k / 2, hs) == pytest.approx(k * hs / 4)  # deep: ε/2


def test_secondary_crest_criterion_is_exact():
    """a cos ψ + r a cos 2ψ has a second maximum exactly when r > 1/4."""
    psi = np.linspace(0, 2 * np.pi, 200001)
    for r, n_max in ((0.24, 1), (0.26, 2)):
        z = np.cos(psi) + r * np.cos(2 * psi)
        interior = (z[1:-1] > z[:-2]) & (z[1:-1] > z[2:])
        assert interior.sum() + 1 == n_max  # ψ = 0 is the end point
    # the shallow-water Stokes coefficient turns r = 1/4 into Hs L²/d³ = 8π²/3
    d, k = 1.0, 0.05
    hs = 2 / 3 * k**2 * d**3
    assert 4 * np.pi**2 * theory.ursell_number(hs, k, d) == pytest.approx(validity.URSELL_HL2_LIMIT)
    assert theory.stokes_ratio(3 / (4 * k**2 * d**3), hs) == pytest.approx(0.25)


def test_second_order_validity_flags():
    g = 9.81
    # the paper's deep sea: ε = 0.14, Stokes ratio 0.07 -> valid
    kp = 1.0
    v = theory.second_order_validity(0.28, kp, kp / 2)
    assert v.steepness == pytest.approx(0.14) and v.stokes_ratio == pytest.approx(0.07)
    assert v.valid and v.reasons == () and v.ursell == 0.0 and v.kd == np.inf
    # a steep deep sea: ε = 0.3 -> not weakly nonlinear, still no secondary crest
    v = theory.second_order_validity(0.6, kp, kp / 2)
    assert not v.weakly_nonlinear and v.no_secondary_crest and not v.valid
    # shallow: Hs = 1 m, T = 12 s, d = 3 m
    k = float(no_current.wavenumber_no_current(2 * np.pi / 12, 3.0, g))
    a = float(theory.stokes_coefficient_no_current(2 * np.pi / 12, 3.0, g))
    v = theory.second_order_validity(1.0, k, a, depth=3.0)
    assert v.ursell_hl2 > validity.URSELL_HL2_LIMIT and not v.stokes_regime
    assert not v.no_secondary_crest and len(v.reasons) == 3


def test_long_wave_resonance_ratio():
    from references.finite_depth import (
        group_velocity_linear_shear,
        kernels_no_current,
        wavenumber_no_current,
    )

    g, d = 9.81, 5.0
    om = np.array([0.6, 0.62])
    k = wavenumber_no_current(om, d, g)
    big_k, big_w = k[0] - k[1], om[0] - om[1]
    res = theory.long_wave_resonance(big_k, big_w, d, g)
    cg = group_velocity_linear_shear(om.mean(), k.mean(), 0.0, d, g)
    assert res.ratio == pytest.approx(cg / np.sqrt(g * d), rel=1e-3)
    assert res.ratio <= res.ratio_free
    # the bound-wave denominator g K tanh(Kd) − W² is K² c_K² (1 − ratio_free²)
    kk, ww = abs(big_k), abs(big_w)
    c_k2 = g * np.tanh(kk * d) / kk
    assert g * kk * np.tanh(kk * d) - ww**2 == pytest.approx(
        kk**2 * c_k2 * (1 - res.ratio_free**2), rel=1e-12)
    # the close pair's set-down carries the long-wave amplification 1/(1 − ratio²):
    # A⁻ (1 − ratio²) ≈ −(4 c_g/c − 1)/(4d)
    _, am = kernels_no_current(om, d, g)
    c = om.mean() / k.mean()
    assert am[0, 1] * (1 - res.ratio**2) == pytest.approx(-(4 * cg / c - 1) / (4 * d), rel=3e-2)
    # long waves on shallow water approach resonance, deep-water groups do not
    assert theory.long_wave_resonance(big_k, big_w, 0.5, g).ratio > 0.9
    shallow = theory.long_wave_resonance(np.array([1e-3, 0.05]), np.array([1e-3, 0.05]) *
                                         np.sqrt(g * 2.0) * 0.97, 2.0, g)
    assert shallow.near_resonance.tolist() == [True, True]
    assert not theory.long_wave_resonance(big_k, big_w, None, g).near_resonance


def gaussian_spectrum(wp, rel_width, hs, n=4001):
    om = np.linspace(wp * (1 - 6 * rel_width), wp * (1 + 6 * rel_width), n)
    dens = np.exp(-0.5 * ((om - wp) / (rel_width * wp)) ** 2)
    m0 = trapezoid(dens, om)
    return om, dens * (hs / 4) ** 2 / m0


def kernel_skewness(sea):
    return narrow_band.leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus)


@pytest.mark.parametrize("profile", [profiles.uniform(), profiles.exponential(0.4, 0.4)])
def test_narrowband_limit_of_kernel_skewness(profile):
    # 12 s waves on 15 m (k_p h ≈ 0.8), where the set-down is a large part of λ₃
    wp, h, hs = 2 * np.pi / 12.0, 15.0, 0.5
    n = 48
    gaps = []
    for width in (0.04, 0.02):
        om, dens = gaussian_spectrum(wp, width, hs)
        params = spectra.spectral_parameters(om, dens)
        sea = random_sea.sea_state(om, dens, profile, n, G, h)
        a, a0, lam_nb, _ = shear_effect.narrowband(params, profile, G, h)
        assert a0 < 0 and abs(a0) > 0.2 * a  # the set-down matters at this depth
        assert lam_nb == narrow_band.narrowband_skewness(params.sigma, a + a0)
        lam_discrete = narrow_band.narrowband_skewness(params.sigma, a + (1 - 1 / n) * a0)
        gaps.append(kernel_skewness(sea) / lam_discrete - 1.0)
    # the narrow-band value is the zero-width limit: the gap shrinks as width²
    assert abs(gaps[1]) < 0.003
    assert 3.0 < gaps[0] / gaps[1] < 5.0


def test_narrowband_skewness_against_monte_carlo_on_finite_depth():
    wp, h, hs = 2 * np.pi / 12.0, 15.0, 0.4
    om, dens = gaussian_spectrum(wp, 0.03, hs)
    params = spectra.spectral_parameters(om, dens)
    prof = profiles.uniform()
    sea = random_sea.sea_state(om, dens, prof, 64, G, h)
    a, a0, lam_nb, _ = shear_effect.narrowband(params, prof, G, h)
    lam_deep_formula = narrow_band.narrowband_skewness(params.sigma, a)  # no set-down
    tp = 2 * np.pi / wp
    res = ensemble.run_ensemble(sea, 48, 400 * tp, tp / 16, seed=3, workers=1)
    mom = res.nonlinear.moments
    lam_mc, se = float(mom["skewness"]), float(mom["skewness_se"])
    lam_k = kernel_skewness(sea)
    lam_discrete = narrow_band.narrowband_skewness(params.sigma, a + (1 - 1 / 64) * a0)
    # small steepness (k_p Hs/2 ≈ 0.01): the Monte Carlo skewness is the leading-order one
    assert abs(lam_mc - lam_k) < 4 * se
    assert abs(lam_mc - lam_discrete) < 4 * se
    # and the set-down is resolved: leaving it out (λ₃ ≈ 6.5 λ₃ here) is far off
    assert abs(lam_mc - lam_deep_formula) > 20 * se
    assert abs(lam_nb - lam_discrete) < 0.1 * lam_discrete


def test_crest_exceedance_with_setdown():
    # ζ_c = η + (A⁺ + A⁻₀) η² − 2σ²A⁻₀ with Rayleigh η: direct sampling
    rng = np.random.default_rng(0)
    sigma, a, a0 = 1.0, 0.06, -0.03
    eta = sigma * np.sqrt(-2 * np.log(rng.uniform(size=400_000)))
    crest = eta + (a + a0) * eta**2 - 2 * sigma**2 * a0
    hs = 4 * sigma
    x = np.array([0.2, 0.5, 0.8, 1.0])
    emp = np.array([(crest > xi * hs).mean() for xi in x])
    th = narrow_band.crest_exceedance(x, a * sigma, a0 * sigma)
    se = np.sqrt(th * (1 - th) / eta.size)
    assert np.all(np.abs(emp - th) < 4 * se + 1e-12)
    # below the minimum crest height the exceedance is 1
    assert narrow_band.crest_exceedance(np.array([0.01]), a * sigma, a0 * sigma)[0] == 1.0
    # zero set-down is the deep-water form
    assert np.allclose(narrow_band.crest_exceedance(x, a * sigma, 0.0),
                       narrow_band.crest_exceedance(x, a * sigma))


def test_narrowband_spread_skewness_limits_and_closed_form():
    from references.directional import kernels_sharma_dean_directional

    sigma, k = 0.02, 1.0
    # one direction: the long-crested narrow-band value 3kσ
    assert narrow_band.narrowband_skewness_spread(sigma, [1.0], [[k / 2]]) == 3 * k * sigma
    # the closed form of the kernel sum against the published directional kernels
    for delta in (0.3, 1.0, 2.0, 3.0):
        ap, am = kernels_sharma_dean_directional(np.array([1.0, 1.0]), np.array([0.0, delta]),
                                                 np.inf, 1.0)
        assert abs(ap[0, 1] + am[0, 1] - narrow_band.spread_kernel_deep_water(delta, k)) < 1e-14
    # a cos-2s spread: the value falls as the spread widens and tends to 3kσ as s → ∞
    theta = np.linspace(-np.pi, np.pi, 361)[:-1]
    values = []
    for s in (2.0, 10.0, 1000.0):
        w = np.cos(0.5 * theta) ** (2 * s)
        kern = narrow_band.spread_kernel_deep_water(theta[:, None] - theta[None, :], k)
        values.append(narrow_band.narrowband_skewness_spread(sigma, w, kern))
    assert values[0] < values[1] < values[2] < 3 * k * sigma
    assert abs(values[2] / (3 * k * sigma) - 1) < 2e-3


def test_leading_order_skewness_single_component_closed_forms():
    # one component of variance v and kernel A: λ₃ = 6 sqrt(v) A (Rayleigh) and
    # 3 sqrt(v) A (fixed amplitude, a Stokes wave a cos ψ + A a² cos 2ψ with a = sqrt(2v))
    v, a = np.array([0.01]), np.array([[0.5]])
    assert narrow_band.leading_order_skewness(v, a, np.zeros((1, 1))) == pytest.approx(
        6 * 0.1 * 0.5)
    assert narrow_band.leading_order_skewness(v, a, np.zeros((1, 1)), random_amplitudes=False) == (
        pytest.approx(3 * 0.1 * 0.5)
    )
