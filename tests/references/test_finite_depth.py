"""The finite-depth references against closed forms, limits and each other."""

import numpy as np
import pytest

from estuarywaves.physics import profiles
from references.finite_depth import (
    collocation_kernels,
    collocation_wavenumber,
    group_velocity_linear_shear,
    kernels_linear_shear,
    kernels_no_current,
    kernels_sharma_dean,
    setdown_coefficient,
    stokes_coefficient_no_current,
    wavenumber_linear_shear,
    wavenumber_no_current,
)
from references.linear_shear import potential_flow_kernels

G = 9.81

# ---------------------------------------------------------------- dispersion


@pytest.mark.parametrize("h", [0.3, 2.0, 10.0, 200.0])
def test_wavenumber_no_current_satisfies_dispersion_to_round_off(h):
    om = 2 * np.pi / np.linspace(2.0, 25.0, 40)
    k = wavenumber_no_current(om, h, G)
    np.testing.assert_allclose(G * k * np.tanh(k * h), om**2, rtol=3e-15)
    assert np.all(np.diff(k) < 0)  # longer periods, smaller k


def test_wavenumber_no_current_limits():
    om = np.array([0.5, 1.0, 2.0])
    np.testing.assert_array_equal(wavenumber_no_current(om, np.inf, G), om**2 / G)
    # kh ≥ 20: deep-water value to round-off
    np.testing.assert_allclose(wavenumber_no_current(om, 20 * G / 0.25, G), om**2 / G, rtol=1e-15)
    # shallow: k = ω/sqrt(gh) (1 + (kh)²/6 + ...)
    h = 0.01
    k = wavenumber_no_current(om[:1] * 0.1, h, G)
    kh = k * h
    assert kh < 2e-3
    np.testing.assert_allclose(k, 0.05 / np.sqrt(G * h) * (1 + kh**2 / 6), rtol=1e-10)


@pytest.mark.parametrize("shear", [-0.6, -0.2, 0.0, 0.25, 0.6])
@pytest.mark.parametrize("h", [0.5, 3.0, 30.0])
def test_wavenumber_linear_shear_satisfies_its_relation(shear, h):
    om = np.linspace(0.2, 3.0, 25)
    k = wavenumber_linear_shear(om, shear, h, G)
    t = np.tanh(k * h)
    np.testing.assert_allclose(om**2 + shear * om * t, G * k * t, rtol=4e-15)
    assert np.all(np.diff(k) > 0)
    if shear == 0.0:
        np.testing.assert_allclose(k, wavenumber_no_current(om, h, G), rtol=1e-15)


@pytest.mark.parametrize("shear", [-0.4, 0.3])
def test_wavenumber_linear_shear_deep_limit(shear):
    om = np.linspace(0.7, 3.0, 9)
    deep = (om**2 + shear * om) / G
    np.testing.assert_allclose(wavenumber_linear_shear(om, shear, np.inf, G), deep, rtol=1e-15)
    # kh > 30 everywhere
    np.testing.assert_allclose(wavenumber_linear_shear(om, shear, 30 / deep.min(), G), deep,
                               rtol=1e-13)
    # and a finite depth makes a measurable difference
    assert np.max(np.abs(wavenumber_linear_shear(om, shear, 1.0 / deep.min(), G) / deep - 1)) > 1e-2


def test_linear_shear_long_wave_speed():
    """k → 0: c² + S h c − g h = 0 (shallow-water waves on uniform vorticity)."""
    h, shear = 2.0, 0.4
    om = np.array([1e-4])
    k = wavenumber_linear_shear(om, shear, h, G)
    c0 = (-shear * h + np.sqrt((shear * h) ** 2 + 4 * G * h)) / 2
    assert om[0] / k[0] == pytest.approx(c0, rel=1e-7)


def test_group_velocity_by_finite_differences():
    h = 2.5
    for shear in (-0.3, 0.0, 0.4):
        om = np.linspace(0.6, 2.5, 7)
        k = wavenumber_linear_shear(om, shear, h, G)
        d = 1e-6
        kp = wavenumber_linear_shear(om + d, shear, h, G)
        km = wavenumber_linear_shear(om - d, shear, h, G)
        np.testing.assert_allclose(group_velocity_linear_shear(om, k, shear, h, G),
                                   2 * d / (kp - km), rtol=1e-8)
    k = wavenumber_no_current(om, h, G)
    c = om / k
    np.testing.assert_allclose(group_velocity_linear_shear(om, k, 0.0, h, G),
                               c / 2 * (1 + 2 * k * h / np.sinh(2 * k * h)), rtol=1e-14)


# ---------------------------------------------------------------- no current


@pytest.mark.parametrize("h", [0.15, 0.5, 1.0, 3.0])
def test_no_current_diagonal_is_finite_depth_stokes(h):
    om = np.linspace(0.4, 2.8, 13)
    ap, am = kernels_no_current(om, h, 1.0)
    k = wavenumber_no_current(om, h, 1.0)
    kh = k * h
    stokes = k / 4 * np.cosh(kh) * (2 + np.cosh(2 * kh)) / np.sinh(kh) ** 3
    np.testing.assert_allclose(np.diag(ap), stokes, rtol=1e-13)
    np.testing.assert_allclose(stokes_coefficient_no_current(om, h, 1.0), stokes, rtol=1e-15)
    assert np.all(np.diag(am) == 0)


def test_stokes_coefficient_shallow_limit():
    h = 1e-3
    om = np.array([0.01])
    k = wavenumber_no_current(om, h, 1.0)
    assert k[0] * h < 1e-3
    assert stokes_coefficient_no_current(om, h, 1.0)[0] == pytest.approx(
        3 / (4 * k[0] ** 2 * h**3), rel=1e-5)


def test_no_current_deep_limit_is_longuet_higgins():
    om = np.linspace(0.3, 3.0, 12)
    k = om**2
    lh_p = (k[:, None] + k[None, :]) / 4
    lh_m = -np.abs(k[:, None] - k[None, :]) / 4
    for h in (np.inf, 40.0 / k.min()):  # kh ≥ 40
        ap, am = kernels_no_current(om, h, 1.0)
        np.testing.assert_allclose(ap, lh_p, rtol=1e-13)
        np.testing.assert_allclose(am, lh_m, rtol=1e-12, atol=1e-15)
    # at kh ≈ 1 the finite depth changes the kernels by far more than the tolerance
    ap, am = kernels_no_current(om, 1.0 / k.min(), 1.0)
    assert np.max(np.abs(ap - lh_p)) > 0.1 * lh_p.max()


@pytest.mark.parametrize("h", [0.2, 0.8, 2.5])
def test_no_current_matches_published_sharma_dean(h):
    """Independent transcription (Forristall 2000 form of Sharma & Dean 1981)."""
    om = np.linspace(0.35, 2.9, 15)
    ap, am = kernels_no_current(om, h, 1.0)
    sp, sm = kernels_sharma_dean(om, h, 1.0)
    scale = np.abs(ap).max()
    assert np.max(np.abs(ap - sp)) < 1e-12 * scale
    assert np.max(np.abs(am - sm)) < 1e-12 * scale


def test_no_current_kernels_symmetric_and_signed():
    om = np.linspace(0.4, 2.4, 11)
    ap, am = kernels_no_current(om, 1.2, G)
    # the closed form is evaluated for both orders of each pair: symmetric to round-off
    np.testing.assert_allclose(ap, ap.T, rtol=1e-14)
    np.testing.assert_allclose(am, am.T, rtol=1e-13)
    assert np.all(ap > 0)
    off = ~np.eye(om.size, dtype=bool)
    assert np.all(am[off] < 0)  # set-down


def test_no_current_dimensional_scaling():
    om_nd = np.linspace(0.5, 2.5, 6)
    h_nd = 0.7
    wp = 2 * np.pi / 9.0
    length = G / wp**2
    ap_nd, am_nd = kernels_no_current(om_nd, h_nd, 1.0)
    ap, am = kernels_no_current(om_nd * wp, h_nd * length, G)
    np.testing.assert_allclose(ap * length, ap_nd, rtol=1e-12)
    np.testing.assert_allclose(am * length, am_nd, rtol=1e-12, atol=1e-15)


# ---------------------------------------------------------------- set-down limit


@pytest.mark.parametrize("shear", [-0.3, 0.0, 0.3])
@pytest.mark.parametrize("h", [0.4, 1.5])
def test_difference_kernel_tends_to_setdown_near_diagonal(shear, h):
    """A⁻(ω, ω(1+ε)) → A⁻₀(ω) at rate O(ε): a finite, non-zero limit on finite depth."""
    om0 = 1.1
    ref = setdown_coefficient(om0, h, 1.0, shear)
    errs = []
    for eps in (2e-3, 1e-3, 5e-4):
        _, am = kernels_linear_shear(np.array([om0, om0 * (1 + eps)]), shear, h, 1.0)
        errs.append(abs(am[0, 1] - ref))
    assert ref < 0 and abs(ref) > 1e-2
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.05)  # first order in ε
    assert errs[-1] < 5e-3 * abs(ref)


def test_setdown_is_radiation_stress_form_and_its_limits():
    h = 1.7
    om = np.linspace(0.4, 3.0, 14)
    k = wavenumber_no_current(om, h, G)
    c = om / k
    cg = c / 2 * (1 + 2 * k * h / np.sinh(2 * k * h))
    lhs = -(2 * cg / c - 0.5) * G / (2 * (G * h - cg**2))  # Longuet-Higgins & Stewart (1962)
    np.testing.assert_allclose(setdown_coefficient(om, h, G), lhs, rtol=1e-13)
    # kh → ∞ at fixed h: c_g → c/2, g h ≫ c_g², so A⁻₀ → −1/(4h): only algebraic decay
    assert setdown_coefficient(3.0, np.inf, G) == 0.0
    for h_deep in (20.0, 200.0, 2000.0):
        ks = wavenumber_no_current(6.0, h_deep, G)
        cd = 0.5 * np.sqrt(G / ks)
        assert setdown_coefficient(6.0, h_deep, G) == pytest.approx(
            -1 / (4 * h_deep) / (1 - cd**2 / (G * h_deep)), rel=1e-12)
    # shallow: −3/(4k²h³), minus the shallow-water Stokes coefficient
    hs = 1e-3
    ks = wavenumber_no_current(0.01, hs, 1.0)
    assert setdown_coefficient(0.01, hs, 1.0) == pytest.approx(-3 / (4 * ks**2 * hs**3), rel=1e-5)


# ---------------------------------------------------------------- linear shear


@pytest.mark.parametrize("shear", [-0.4, -0.2, 0.15, 0.4])
def test_linear_shear_deep_limit_matches_test_second_order_reference(shear):
    om = np.linspace(max(0.45, -shear + 0.1), 3.0, 14)
    rp, rm = potential_flow_kernels(om, shear, 1.0)
    k = (om**2 + shear * om)
    for h in (np.inf, 40 / k.min()):
        ap, am = kernels_linear_shear(om, shear, h, 1.0)
        scale = np.abs(rp).max()
        assert np.max(np.abs(ap - rp)) < 1e-12 * scale
        assert np.max(np.abs(am - rm)) < 1e-12 * scale


@pytest.mark.parametrize("h", [0.3, 1.0, 4.0])
def test_linear_shear_zero_shear_is_no_current(h):
    om = np.linspace(0.4, 2.6, 10)
    ap, am = kernels_linear_shear(om, 0.0, h, G)
    rp, rm = kernels_no_current(om, h, G)
    np.testing.assert_allclose(ap, rp, rtol=1e-13)
    np.testing.assert_allclose(am, rm, rtol=1e-13, atol=1e-16)
    # a weak shear changes them linearly in S
    d = 1e-5
    p1, m1 = kernels_linear_shear(om, d, h, G)
    p2, m2 = kernels_linear_shear(om, 2 * d, h, G)
    assert np.allclose(p2 - rp, 2 * (p1 - rp), rtol=1e-3, atol=1e-12)


@pytest.mark.parametrize("shear", [-0.3, 0.3])
@pytest.mark.parametrize("h", [0.5, 1.5])
def test_linear_shear_matches_rotational_collocation(shear, h):
    """The w-formulation (engine's equations) with ŵ(−h) = 0, Chebyshev collocation."""
    om = np.array([0.5, 0.8, 1.0, 1.3, 1.9, 2.5])
    prof = profiles.linear(shear)
    k = collocation_wavenumber(om, prof, h, 1.0, n=40)
    np.testing.assert_allclose(k, wavenumber_linear_shear(om, shear, h, 1.0), rtol=1e-12)
    cp, cm = collocation_kernels(om, prof, h, 1.0, n=40)
    rp, rm = kernels_linear_shear(om, shear, h, 1.0)
    scale = np.abs(rp).max()
    assert np.max(np.abs(cp - rp)) < 1e-9 * scale
    assert np.max(np.abs(cm - rm)) < 1e-9 * scale
    # shear and depth both matter at this level
    np.testing.assert_array_less(1e-2 * scale, np.abs(kernels_no_current(om, h, 1.0)[0] - rp).max())
    np.testing.assert_array_less(1e-2 * scale, np.abs(potential_flow_kernels(om, shear, 1.0)[0]
                                                      - rp).max())


def test_linear_shear_kernels_symmetric_and_diagonal():
    om = np.linspace(0.5, 2.5, 9)
    ap, am = kernels_linear_shear(om, 0.35, 0.8, 1.0)
    np.testing.assert_allclose(ap, ap.T, rtol=1e-14)
    np.testing.assert_allclose(am, am.T, rtol=1e-13)
    # reordering the frequencies permutes the kernels
    rp, rm = kernels_linear_shear(om[::-1], 0.35, 0.8, 1.0)
    np.testing.assert_allclose(rp, ap[::-1, ::-1], rtol=1e-15)
    np.testing.assert_allclose(rm, am[::-1, ::-1], rtol=1e-15)
    assert np.all(np.diag(am) == 0)
    # the sum kernel is continuous towards the diagonal
    a2, _ = kernels_linear_shear(np.array([1.0, 1.0 + 1e-6]), 0.35, 0.8, 1.0)
    assert a2[0, 1] == pytest.approx(a2[0, 0], rel=1e-5)


# ---------------------------------------------------------------- curved profiles


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_collocation_on_deep_bed_matches_deep_engine(beta):
    """Exponential profile: a bed at depth 24 must reproduce the deep-water kernels."""
    from estuarywaves.physics import second_order

    # difference wavenumbers K ≥ 0.6 (K h ≥ 14), no difference-frequency critical layer
    om = np.array([0.8, 1.2, 1.6])
    prof = profiles.exponential(2.5, beta)
    cp, cm = collocation_kernels(om, prof, 24.0, 1.0, n=180)
    ep, em = second_order.kernels(om, prof, g=1.0)
    scale = np.abs(ep).max()
    assert np.max(np.abs(cp - ep)) < 1e-7 * scale
    assert np.max(np.abs(cm - em)) < 1e-7 * scale


def test_collocation_curved_profile_on_finite_depth_is_converged():
    """exponential(2.5, 0.3) on h = 2: spectral convergence of the reference itself."""
    om = np.array([0.7, 1.0, 1.4])
    prof = profiles.exponential(2.5, 0.3)
    ap, am = collocation_kernels(om, prof, 2.0, 1.0, n=48)
    bp, bm = collocation_kernels(om, prof, 2.0, 1.0, n=80)
    scale = np.abs(bp).max()
    assert max(np.abs(ap - bp).max(), np.abs(am - bm).max()) < 1e-8 * scale
    # the depth matters: the deep-bed kernels differ at the percent level
    dp, _ = collocation_kernels(om, prof, 30.0, 1.0, n=160)
    assert np.abs(dp - bp).max() > 1e-2 * scale


def test_collocation_exponential_tends_to_linear_shear_on_finite_depth():
    """U = (S/α)(e^{αz} − 1) → S z as α → 0 at first order, on a bed at h = 2."""
    om = np.array([0.7, 1.4])
    shear, h = 0.3, 2.0
    rp, rm = kernels_linear_shear(om, shear, h, 1.0)
    errs = []
    for alpha in (0.2, 0.1, 0.05):
        cp, cm = collocation_kernels(om, profiles.exponential(alpha, shear / alpha), h, 1.0, n=40)
        errs.append(max(np.abs(cp - rp).max(), np.abs(cm - rm).max()))
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.06)
