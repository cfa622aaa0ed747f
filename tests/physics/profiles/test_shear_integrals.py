"""The wave-weighted shear and the weak-shear parameter δ against closed forms, fine
quadrature and the exact dispersion, in deep water and on finite depth."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from support.finite_depth_dispersion import G1
from support.profile_samples import Z_SAMPLES


@pytest.mark.parametrize("g", [1.0, 9.81])
@pytest.mark.parametrize(("alpha", "beta"), [(2.5, 0.3), (2.5, -0.3), (0.7, 1.2), (10.0, -0.05)])
def test_delta_closed_form_for_exponential(alpha: float, beta: float, g: float) -> None:
    # δ(k) = sqrt(k/g) ∫ αβ e^{αz} e^{2kz} dz = sqrt(k/g) αβ / (α + 2k)
    k = np.geomspace(0.01, 50.0, 40)
    got = P.weak_shear_delta(k, P.exponential(alpha, beta), g=g)
    exact = np.sqrt(k / g) * alpha * beta / (alpha + 2 * k)
    np.testing.assert_allclose(got, exact, rtol=1e-12)


@pytest.mark.parametrize(("alpha", "beta"), [(2.5, 0.3), (0.7, -1.2), (10.0, 0.05)])
def test_delta_of_the_guess_order_is_within_its_stated_accuracy(alpha: float, beta: float,
                                                                  ) -> None:
    """The starting guesses' quadrature (GUESS_ORDER nodes per panel) against the closed
    form: within 1e-5, and not as close as the accurate order (it is a different rule)."""
    from estuarywaves.physics.profiles.shear_integrals import GUESS_ORDER

    k = np.geomspace(0.01, 50.0, 40)
    prof = P.exponential(alpha, beta)
    exact = np.sqrt(k / 9.81) * alpha * beta / (alpha + 2 * k)
    guess = P.weak_shear_delta(k, prof, order=GUESS_ORDER)
    np.testing.assert_allclose(guess, exact, rtol=1e-5)
    assert np.max(np.abs(guess / exact - 1)) > 1e-11
    with pytest.raises(ValueError, match="order must be one of"):
        P.weak_shear_delta(k, prof, order=5)


@pytest.mark.parametrize("shear", [-0.5, -0.1, 0.2, 0.5])
def test_delta_omega_for_linear_shear(shear: float) -> None:
    omega = np.linspace(0.3, 3.0, 20)
    np.testing.assert_allclose(
        P.weak_shear_delta_omega(omega, P.linear(shear), g=1.0), shear / omega, rtol=1e-12
    )
    # dimensional: the same number, δ_ω = S/ω is independent of g
    np.testing.assert_allclose(
        P.weak_shear_delta_omega(omega, P.linear(shear), g=9.81), shear / omega, rtol=1e-12
    )


def test_delta_of_sampled_profile_matches_the_analytic_profile() -> None:
    p = P.exponential(2.5, 0.3)
    s = P.sampled(Z_SAMPLES, p.U(Z_SAMPLES))
    k = np.linspace(0.25, 9.0, 20)
    exact = np.sqrt(k) * 0.75 / (2.5 + 2 * k)
    np.testing.assert_allclose(P.weak_shear_delta(k, s, g=1.0), exact, rtol=1e-6)


def test_delta_rejects_non_positive_arguments() -> None:
    with pytest.raises(ValueError, match="k must be > 0"):
        P.weak_shear_delta([1.0, 0.0], P.linear(0.1))
    with pytest.raises(ValueError, match="omega must be > 0"):
        P.weak_shear_delta_omega([-1.0], P.linear(0.1))


@pytest.mark.parametrize("depth", [None, 25.0])
def test_weighted_shear_of_a_measured_profile_equals_fine_quadrature(depth) -> None:
    """``∫ U'(z) w(z) dz`` of a sampled profile (exponential tail of 0.5 m below the
    samples), for 24 wavenumbers in one call and one at a time (to 30 /m: 2kh = 1500 on
    25 m, where sinh overflows), equals an independent
    quadrature (8-point Gauss on 8000 equal cells between the breakpoints) to 1e-13 of the
    largest value; the longest waves see all of the tail, whose panels must resolve its
    e-folding length (a single panel over the tail is off by 1e-9)."""
    from estuarywaves.physics.profiles import breakpoints, weighted_shear

    rng = np.random.default_rng(5)
    z = -np.arange(1.35, 25.0, 0.5)[::-1]
    u = 0.6 * (0.3 + 0.7 * np.exp(z / 6.0)) + 0.005 * rng.standard_normal(z.size)
    prof = P.to_surface_frame(P.sampled(z, u, smoothing=z.size * 0.01**2, taper=0.5,
                                        warn=False))
    k = np.geomspace(0.005, 30.0, 24)
    lo = prof.z_min if depth is None else max(prof.z_min, -depth)
    cuts = np.unique(np.concatenate([breakpoints(prof), np.linspace(lo, 0.0, 8001)]))
    cuts = cuts[(cuts >= lo) & (cuts <= 0.0)]
    x, w = np.polynomial.legendre.leggauss(8)
    a, b = cuts[:-1, None], cuts[1:, None]
    zq = (0.5 * (a + b) + 0.5 * (b - a) * x).ravel()
    wq = (0.5 * (b - a) * w).ravel() * prof.dU(zq)
    if depth is None:
        weight = np.exp(2 * k[:, None] * zq)
    else:
        kk = k[:, None]
        weight = (np.exp(2 * kk * zq) * np.expm1(-4 * kk * (zq + depth))
                  / np.expm1(-4 * kk * depth))
    ref = weight @ wq
    scale = np.max(np.abs(ref))
    together = weighted_shear(k, prof, depth=depth)
    alone = np.array([weighted_shear(np.array([q]), prof, depth=depth)[0] for q in k])
    np.testing.assert_allclose(together, ref, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(alone, ref, rtol=0, atol=1e-13 * scale)


@pytest.mark.parametrize("h", [0.5, 2.0])
def test_weak_shear_linear_profile_is_first_order_exact(h):
    # U = S z: c = c₀ − S tanh(kh)/(2k) + O(S²), from ω² + Sω tanh kh − gk tanh kh = 0
    k = np.array([0.3, 1.0, 3.0])
    s = 1e-4
    c0 = np.sqrt(G1 * np.tanh(k * h) / k)
    delta = P.weak_shear_delta(k, P.linear(s), G1, depth=h)
    assert np.allclose(c0 * delta, s * np.tanh(k * h) / (2 * k), rtol=1e-12)


@pytest.mark.parametrize("h", [0.6, 2.0])
def test_weak_shear_estimate_converges_at_second_order(h):
    omega = np.array([0.8, 1.2, 1.8])
    k0 = D.no_current_wavenumber(omega, G1, h)
    errs = []
    for beta in (0.04, 0.02, 0.01):
        p = P.exponential(2.5, beta)
        est = k0 * (1 + P.weak_shear_delta_omega(omega, p, G1, depth=h))
        errs.append(np.max(np.abs(est / D.wavenumber(omega, p, G1, depth=h) - 1)))
    slopes = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(slopes - 2) < 0.1)
    # the deep-water formula is first-order wrong on this depth
    deep = k0 * (1 + P.weak_shear_delta_omega(omega, P.exponential(2.5, 0.01), G1))
    exact = D.wavenumber(omega, P.exponential(2.5, 0.01), G1, depth=h)
    assert np.max(np.abs(deep / exact - 1)) > 5 * errs[-1]


def test_weak_shear_deep_limit():
    k = np.array([0.5, 1.0, 2.0])
    p = P.exponential(2.5, 0.3)
    assert np.allclose(P.weak_shear_delta(k, p, G1, depth=40.0), P.weak_shear_delta(k, p, G1),
                       rtol=1e-13, atol=0)
