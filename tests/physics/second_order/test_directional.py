"""Directional second-order kernels: limits, symmetries and independent references.

References: ``directional_reference.kernels_sharma_dean_directional`` (the
published kernels without current, Forristall 2000), the two-dimensional
``second_order.kernels`` (itself checked against Longuet-Higgins, Sharma &
Dean, the linear-shear potential solution and collocation), and the
collocation of the three-dimensional problem in
``directional_reference.collocation_directional_kernels``.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from estuarywaves.physics import profiles, second_order
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from estuarywaves.physics.second_order.directional import DirectionalKernelInfo, directional_kernels
from references.directional import kernels_sharma_dean_directional

OM = np.repeat(np.linspace(0.7, 2.0, 5), 4)
TH = np.tile(np.array([-1.0, -0.3, 0.4, 2.5]), 5)


def _rel(a, b, scale=None):
    scale = np.abs(b).max() if scale is None else scale
    return float(np.abs(a - b).max() / scale)


@pytest.mark.parametrize("depth", [None, 2.0, 0.8])
def test_no_current_matches_sharma_dean(depth):
    # equal frequencies in different directions included (steady difference components)
    ref_p, ref_m = kernels_sharma_dean_directional(OM, TH, np.inf if depth is None else depth, 1.0)
    a_p, a_m = directional_kernels(OM, TH, profiles.uniform(), 1.0, depth)
    assert _rel(a_p, ref_p) < 1e-12
    assert _rel(a_m, ref_m, np.abs(ref_p).max()) < 1e-12


def test_no_current_dimensional_and_deep_limit():
    # g = 9.81: Longuet-Higgins' deep-water sum kernel for collinear waves is (k_a + k_b)/4
    om = np.array([0.5, 0.8, 1.1])
    th = np.array([0.3, 0.3, 0.3])
    a_p, a_m = directional_kernels(om, th, profiles.uniform())
    k = om**2 / 9.81
    assert np.allclose(a_p, 0.25 * (k[:, None] + k[None, :]), rtol=1e-13)
    expect = -0.25 * np.abs(k[:, None] - k[None, :])
    assert np.allclose(a_m, expect, rtol=1e-13, atol=1e-16)


def test_opposite_waves_of_equal_length():
    # k_a = −k_b: K = 0; Sharma & Dean's limit (0 in deep water: no cross term of a standing wave)
    om = np.array([1.0, 1.0, 1.3])
    th = np.array([0.2, 0.2 + np.pi, 1.0])
    for depth, h in ((None, np.inf), (1.5, 1.5)):
        ref_p, ref_m = kernels_sharma_dean_directional(om, th, h, 1.0)
        a_p, a_m = directional_kernels(om, th, profiles.uniform(), 1.0, depth)
        assert _rel(a_p, ref_p) < 1e-8
        assert _rel(a_m, ref_m, np.abs(ref_p).max()) < 1e-8
    assert abs(directional_kernels(om, th, profiles.uniform(), 1.0)[0][0, 1]) < 1e-8


@pytest.mark.parametrize(
    "profile, depth",
    [
        (profiles.uniform(), None),
        (profiles.linear(0.3), None),
        (profiles.linear(-0.2), 2.5),
        (profiles.exponential(2.5, 0.3), None),
        (profiles.exponential(2.5, -0.3), 2.0),
    ],
)
def test_collinear_along_current_equals_two_dimensional(profile, depth):
    om = np.linspace(0.6, 2.4, 12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ref_p, ref_m, ref_info = second_order.kernels(om, profile, 1.0, depth, return_info=True)
        a_p, a_m, info = directional_kernels(om, np.zeros_like(om), profile, 1.0, depth,
                                             return_info=True)
    assert _rel(a_p, ref_p) < 1e-13
    assert _rel(a_m, ref_m, np.abs(ref_p).max()) < 1e-13
    assert np.array_equal(info.critical_minus, ref_info.critical_minus)
    assert np.allclose(info.error_plus, ref_info.error_plus, rtol=1e-6, atol=1e-15)


@pytest.mark.parametrize("theta", [0.7, -2.0, np.pi])
def test_collinear_at_an_angle_equals_kernels_on_the_projected_profile(theta):
    # a scalar profile is the current along +x; waves towards θ see β cos θ.  The
    # component across the waves cancels analytically but enters the discrete forcing,
    # so the two agree within the discretisation error (round-off at θ = π)
    om = np.linspace(0.6, 2.2, 10)
    prof = profiles.exponential(2.5, 0.3)
    ref_p, ref_m, ref_info = second_order.kernels(
        om, profiles.exponential(2.5, 0.3 * np.cos(theta)), 1.0, return_info=True)
    a_p, a_m, info = directional_kernels(om, np.full(om.size, theta), prof, 1.0,
                                         return_info=True)
    bound_p = info.error_plus + ref_info.error_plus
    bound_m = info.error_minus + ref_info.error_minus
    tiny = 1e-13 * np.abs(ref_p).max()
    assert np.all(np.abs(a_p - ref_p) <= bound_p + tiny)
    assert np.all(np.abs(a_m - ref_m) <= bound_m + tiny)
    assert _rel(a_p, ref_p) < 1e-8


@pytest.mark.parametrize("profile", [profiles.exponential(2.5, 0.3), profiles.linear(0.4)])
@pytest.mark.parametrize("depth", [None, 2.0])
def test_collinear_waves_across_the_current_feel_no_current(profile, depth):
    # waves along ±y on a current along x: nothing depends on the coordinate across the
    # waves, the current enters only through U·∇ = 0, and its transverse velocity is a
    # passive scalar: the kernels are those without current
    om = np.linspace(0.6, 2.2, 9)
    h = np.inf if depth is None else depth
    for theta in (0.5 * np.pi, -0.5 * np.pi):
        th = np.full(om.size, theta)
        ref_p, ref_m = kernels_sharma_dean_directional(om, th, h, 1.0)
        a_p, a_m, info = directional_kernels(om, th, profile, 1.0, depth, return_info=True)
        assert info.n_critical == 0
        assert _rel(a_p, ref_p) < 1e-8
        assert _rel(a_m, ref_m, np.abs(ref_p).max()) < 1e-8


def test_reflection_about_the_current_direction():
    om = np.repeat(np.linspace(0.7, 2.1, 6), 3)
    th = np.tile([-0.9, 0.25, 1.3], 6)
    prof = profiles.exponential(2.5, 0.25)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        a = directional_kernels(om, th, prof, 1.0, 3.0, return_info=True)
        b = directional_kernels(om, -th, prof, 1.0, 3.0, return_info=True)
    assert _rel(b[0], a[0]) < 1e-12
    assert _rel(b[1], a[1], np.abs(a[0]).max()) < 1e-12
    assert np.array_equal(a[2].critical_minus, b[2].critical_minus)


def test_component_order_does_not_matter():
    om = np.repeat(np.linspace(0.7, 2.1, 5), 3)
    th = np.tile([-0.9, 0.25, 1.3], 5)
    prof = profiles.exponential(2.5, 0.3)
    perm = np.random.default_rng(4).permutation(om.size)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        a_p, a_m = directional_kernels(om, th, prof, 1.0)
        b_p, b_m = directional_kernels(om[perm], th[perm], prof, 1.0)
    assert np.array_equal(b_p, a_p[np.ix_(perm, perm)])
    assert np.array_equal(b_m, a_m[np.ix_(perm, perm)])


def test_symmetric_zero_diagonal_and_independent_of_threads():
    om = np.repeat(np.linspace(0.7, 2.1, 6), 4)
    th = np.tile([-1.1, -0.2, 0.5, 1.4], 6)
    prof = profiles.exponential(2.5, 0.3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        one = directional_kernels(om, th, prof, 1.0, 4.0, workers=1)
        two = directional_kernels(om, th, prof, 1.0, 4.0, workers=2)
    assert np.array_equal(one[0], two[0]) and np.array_equal(one[1], two[1])
    assert np.array_equal(one[0], one[0].T) and np.array_equal(one[1], one[1].T)
    assert np.all(np.diag(one[1]) == 0.0)


def test_fourth_order_convergence_and_error_estimate_on_spread_waves():
    om = np.repeat(np.linspace(0.6, 2.4, 6), 3)
    th = np.tile([-0.6, 0.1, 0.8], 6)
    prof = profiles.exponential(2.5, 0.25)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ref = directional_kernels(om, th, prof, 1.0, 3.0, n_steps=1024, estimate_error=False)
        errs = []
        for n in (64, 128, 256):
            a_p, a_m, info = directional_kernels(om, th, prof, 1.0, 3.0, n_steps=n,
                                                 return_info=True)
            ok = ~info.omitted_minus
            err = max(np.abs(a_p - ref[0]).max(), np.abs(a_m - ref[1])[ok].max())
            errs.append(err)
            est = max(info.error_plus.max(), info.error_minus.max())
            # the Richardson estimate bounds the error without overstating it much
            assert err <= est <= 5.0 * err
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((rates > 3.7) & (rates < 4.3))
    assert errs[-1] < 1e-6 * np.abs(ref[0]).max()


def test_steady_difference_components_on_a_sheared_current_are_critical_at_the_surface():
    # equal frequencies, different directions: W = 0 and Ω₂ = −K·U(z) vanishes at z = 0
    om = np.array([1.0, 1.0, 1.5])
    th = np.array([0.0, 0.6, 0.0])
    prof = profiles.exponential(2.5, 0.3)
    with pytest.warns(CriticalLayerWarning, match="critical layer"):
        a_p, a_m, info = directional_kernels(om, th, prof, 1.0, return_info=True)
    assert info.critical_minus[0, 1] and info.z_critical_minus[0, 1] == 0.0
    assert a_m[0, 1] == 0.0
    assert not info.critical_plus.any()
    with pytest.raises(CriticalLayerError):
        directional_kernels(om, th, prof, 1.0, on_critical="raise")


def test_info_carries_directions_and_wavenumbers():
    om = np.array([0.8, 1.2, 1.2])
    th = np.array([0.0, 0.5, 2.9])
    prof = profiles.linear(0.1)
    # the slow difference components of nearly opposite waves meet W = K·U(z) in the
    # column, where the transverse shear forces them: they are reported and omitted
    with pytest.warns(CriticalLayerWarning, match="2 component pair"):
        _, _, info = directional_kernels(om, th, prof, 1.0, 3.0, return_info=True)
    assert isinstance(info, DirectionalKernelInfo)
    assert np.array_equal(info.theta, th)
    assert info.critical_minus[2, :2].all() and not info.critical_plus.any()
    # linear shear along x on depth h: ω² + S cos θ ω tanh kh − k tanh kh = 0
    k, s = info.k, 0.1 * np.cos(th)
    assert np.allclose(om**2 + s * om * np.tanh(3.0 * k), k * np.tanh(3.0 * k), rtol=1e-12)


def test_a_sheared_current_across_a_wave_is_singular_where_the_wave_is_critical():
    # deep linear shear along x and a wave towards θ = −2 (against the current component
    # U_j = S cos θ z, which grows with depth): ω − kU_j = 0 at z_c = ω/(k S cos θ).
    # U'' = 0, so the wave exists, but its transverse velocity −T'ωφ/Ω_j is singular there
    om = np.array([0.8, 1.2, 1.3])
    th = np.array([0.0, 0.5, -2.0])
    shear = 0.2
    with pytest.warns(CriticalLayerWarning):
        _, _, info = directional_kernels(om, th, profiles.linear(shear), 1.0, return_info=True)
    k = info.k[2]
    z_c = om[2] / (k * shear * np.cos(th[2]))
    assert info.critical_plus[2].all() and info.critical_minus[2, :2].all()
    assert not info.critical_plus[:2, :2].any() and not info.critical_minus[:2, :2].any()
    spacing = 0.05 * abs(z_c)
    assert abs(info.z_critical_plus[0, 2] - z_c) < spacing


@pytest.mark.parametrize(
    "omega, theta, match",
    [
        ([1.0, 1.0], [0.3, 0.3 + 2 * np.pi], "differ in frequency or direction"),
        ([1.0, 1.2], [0.3], "shape"),
        ([1.0, -1.2], [0.3, 0.1], "omega"),
        ([1.0, 1.2], [0.3, np.nan], "theta"),
    ],
)
def test_bad_components_are_refused(omega, theta, match):
    with pytest.raises(ValueError, match=match):
        directional_kernels(omega, theta, profiles.uniform(), 1.0)


def test_progress_reports_every_pair():
    seen = []
    om = np.repeat(np.linspace(0.7, 2.0, 4), 2)
    th = np.tile([0.0, 0.7], 4)
    directional_kernels(om, th, profiles.exponential(2.5, 0.2), 1.0,
                        progress=lambda done, total: seen.append((done, total)))
    # n(n + 1)/2 sum and n(n − 1)/2 difference components
    assert seen[-1] == (om.size**2, om.size**2)
    assert all(b >= a for (a, _), (b, _) in zip(seen, seen[1:], strict=False))
