"""Narrow-band theory on finite depth against the kernels and a Monte Carlo ensemble.

Reference: the leading-order skewness of a second-order random sea from its
kernels.  With Rayleigh amplitudes (``E[a_i²] = 2E_i``, ``E[a_i⁴] = 8E_i²``)
and uniform phases,

    E[ζ₁² ζ₂] = 2 Σ_i Σ_j E_i E_j (A⁺_ij + A⁻_ij),     λ₃ = 3 E[ζ₁² ζ₂] / σ³,

(only the pairs (k, l) = (i, j) or (j, i) of ζ₁² correlate with the bound
components of (i, j)).  For a spectrum of vanishing width every kernel tends
to its value at ω_m, which gives the narrow-band ``λ₃ = 6σ(A⁺ + A⁻₀)``.  A
sea of N equal-energy components omits the diagonal of ``A⁻`` (no mean
level), a share 1/N of the set-down: its narrow-band limit is
``6σ(A⁺ + (1 − 1/N) A⁻₀)``.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import trapezoid

from estuarywaves.campaign import shear_effect
from estuarywaves.physics import profiles
from estuarywaves.physics import second_order as S
from estuarywaves.seas import ensemble, random_sea, spectra
from estuarywaves.theory import narrow_band

G = 9.81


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


def test_deep_water_narrowband_unchanged():
    om, dens = gaussian_spectrum(1.0, 0.05, 0.1)
    params = spectra.spectral_parameters(om, dens)
    prof = profiles.exponential(2.5, 0.3)
    a, a0, lam, rogue = shear_effect.narrowband(params, prof, 1.0)
    assert a0 == 0.0
    assert a == S.narrowband_coefficient(params.omega_m, prof, 1.0)
    assert lam == narrow_band.narrowband_skewness(params.sigma, a)
