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
from estuarywaves.physics.profiles import uniform
from estuarywaves.physics.second_order import refinement
from estuarywaves.physics.second_order.directional import DirectionalKernelInfo, directional_kernels
from references.directional import collocation_directional_kernels, kernels_sharma_dean_directional
from support.gravity import G
from support.veering_current import VEER, component_grid, quiet_directional_kernels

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


TOL = 1e-6


def _both(om, th, prof, depth, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        d = second_order.directional_kernels(om, th, prof, 1.0, depth, return_info=True,
                                             method="direct", **kwargs)
        a = second_order.directional_kernels(om, th, prof, 1.0, depth, return_info=True,
                                             method="adaptive", **kwargs)
    return d, a


def _check_contract(d, a, tol=TOL):
    """Flags identical; refined entries direct; kept entries within their bound."""
    di, ai = d[2], a[2]
    assert ai.method == "adaptive"
    for name in ("critical_plus", "critical_minus", "resonant_plus", "resonant_minus"):
        assert np.array_equal(getattr(di, name), getattr(ai, name)), name
    for name in ("z_critical_plus", "z_critical_minus"):
        assert np.array_equal(getattr(di, name), getattr(ai, name), equal_nan=True), name
    scale = max(np.abs(d[0]).max(), np.abs(d[1]).max())
    # kept entries report the contract; on these small seas they stay within the tenth of
    # it that their coarse estimate was kept under
    bound = 0.1 * tol * scale
    for x, (e_a, e_d) in enumerate(((ai.error_plus, di.error_plus),
                                    (ai.error_minus, di.error_minus))):
        diff = np.abs(a[x] - d[x])
        # every entry within its reported error of the direct one (and the direct one's own)
        assert np.all(diff <= e_a + e_d + 1e-14 * scale)
        # and within the contract wherever the direct estimate is within it
        good = e_d <= bound
        assert np.all(diff[good] <= 1.01 * bound)
    return scale


@pytest.fixture(scope="module")
def veer():
    return profiles.vector(profiles.exponential(2.5, 0.25), profiles.exponential(1.2, 0.15))


def test_adaptive_matches_direct_on_a_veering_current_on_finite_depth(veer):
    om, th = component_grid(12, 6)
    d, a = _both(om, th, veer, 3.0)
    _check_contract(d, a)
    info = a[2]
    assert info.coarse_steps == second_order.PAIR_STEPS // 4
    assert info.n_checked > 0
    # the coarse grid alone is not good enough everywhere: some pairs were refined ...
    assert 0 < info.n_refined < om.size * (om.size + 1) // 2
    # ... and those are the direct entries
    scale = np.abs(d[0]).max()
    for x, full in ((0, info.full_plus), (1, info.full_minus)):
        assert full.any() and not full.all()
        assert np.abs(a[x] - d[x])[full].max() <= 1e-13 * scale
        # the coarse values kept differ from the direct ones (else nothing was saved)
        kept = ~full & ~(info.omitted_plus if x == 0 else info.omitted_minus)
        np.fill_diagonal(kept, False)
        assert np.abs(a[x] - d[x])[kept].max() > 1e-12 * scale


def test_adaptive_with_critical_layers_among_the_difference_components():
    # a strong following current: the deep current outruns the difference components of
    # high-frequency pairs, whose critical layers lie inside the column
    prof = profiles.vector(profiles.exponential(2.0, 0.6), profiles.exponential(1.0, 0.35))
    om, th = component_grid(14, 5, lo=0.8, hi=3.0, spread=0.9, mean=0.2)
    d, a = _both(om, th, prof, 2.5)
    assert d[2].n_critical > 20
    _check_contract(d, a)
    # the pairs next to a critical one are the hardest; the coarse grid must not be kept
    # there where it is wrong by more than the bound
    crit = d[2].critical_minus
    near = np.zeros_like(crit)
    order = np.lexsort((th, om))
    ix = np.ix_(order, order)
    from scipy import ndimage
    near[ix] = ndimage.binary_dilation(crit[ix]) & ~crit[ix]
    scale = max(np.abs(d[0]).max(), np.abs(d[1]).max())
    assert np.abs(a[1] - d[1])[near].max() <= 0.1 * TOL * scale + d[2].error_minus[near].max()


def test_the_comparison_fails_when_the_coarse_grid_is_kept_everywhere(monkeypatch):
    # the contract check above is tight enough to see the coarse grid's own error
    monkeypatch.setattr(refinement, "refine_mask",
                        lambda estimate, omitted, threshold: np.zeros_like(omitted))
    monkeypatch.setattr(refinement, "SAMPLE_EVERY", 10**9)
    prof = profiles.vector(profiles.exponential(2.0, 0.6), profiles.exponential(1.0, 0.35))
    om, th = component_grid(14, 5, lo=0.8, hi=3.0, spread=0.9, mean=0.2)
    d, a = _both(om, th, prof, 2.5)
    with pytest.raises(AssertionError):
        _check_contract(d, a)


def test_adaptive_on_a_sampled_41_bin_veering_profile(veer):
    z = np.linspace(-3.0, 0.0, 41)
    ux, uy = veer.components
    prof = profiles.vector(profiles.sampled(z, ux.U(z)), profiles.sampled(z, uy.U(z)))
    om, th = component_grid(10, 6)
    d, a = _both(om, th, prof, 3.0)
    _check_contract(d, a)


def test_a_tiny_tolerance_refines_every_pair_to_the_direct_kernels(veer):
    om, th = component_grid(6, 4)
    d, a = _both(om, th, veer, 3.0, tolerance=1e-14)
    scale = np.abs(d[0]).max()
    assert np.abs(a[0] - d[0]).max() <= 1e-13 * scale
    assert np.abs(a[1] - d[1]).max() <= 1e-13 * scale


def test_failed_checks_send_their_neighbourhood_to_the_full_grid(veer, monkeypatch):
    # keep every coarse value whatever its estimate: the sampled checks then fail where
    # the coarse grid is off by more than the bound, and their neighbourhoods are solved
    # on the full grid
    monkeypatch.setattr(refinement, "refine_mask",
                        lambda estimate, omitted, threshold: np.zeros_like(omitted))
    monkeypatch.setattr(refinement, "SAMPLE_EVERY", 3)
    om, th = component_grid(12, 6)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        d = second_order.directional_kernels(om, th, veer, 1.0, 3.0, return_info=True)
        a = second_order.directional_kernels(om, th, veer, 1.0, 3.0, return_info=True,
                                             method="adaptive", tolerance=1e-9)
    info = a[2]
    assert info.n_check_failed > 0
    assert info.n_refined > 0
    # the entries solved on the full grid, checks and their failed neighbourhoods, are the
    # direct ones; there are more of them than checks
    scale = np.abs(d[0]).max()
    for x, full in ((0, info.full_plus), (1, info.full_minus)):
        assert np.abs(a[x] - d[x])[full].max() <= 1e-13 * scale
    assert int(np.triu(info.full_plus).sum() + np.triu(info.full_minus, 1).sum()) == (
        info.n_checked + info.n_refined)
    assert info.n_refined > info.n_check_failed


@pytest.mark.parametrize("kwargs, match", [({"method": "interp"}, "method"),
                                           ({"tolerance": 0.0}, "tolerance"),
                                           ({"tolerance": np.nan}, "tolerance")])
def test_bad_method_or_tolerance(kwargs, match, veer):
    with pytest.raises(ValueError, match=match):
        second_order.directional_kernels([1.0, 1.2], [0.0, 0.3], veer, 1.0, 3.0, **kwargs)


def test_without_curvature_the_adaptive_method_is_the_closed_form():
    om, th = component_grid(5, 3)
    d, a = _both(om, th, profiles.linear(0.0), 4.0)
    assert a[2].method == "direct"
    assert np.array_equal(a[0], d[0]) and np.array_equal(a[1], d[1])


VEER_OM = np.array([0.8, 1.1, 1.45, 1.9])
VEER_TH = np.array([0.0, 0.5, -0.3, 0.9])


@pytest.mark.parametrize("depth", [3.0, 8.0])
def test_veering_current_against_three_dimensional_collocation(depth):
    # the collocation forms (V·∇)V directly in complex form, with its own wavenumbers
    ref_p, ref_m = collocation_directional_kernels(VEER_OM, VEER_TH, *VEER, depth, 1.0, n=64)
    a_p, a_m, info = quiet_directional_kernels(VEER_OM, VEER_TH, profiles.vector(*VEER), 1.0,
                                               depth, n_steps=512)
    assert info.n_critical == 0 and info.n_resonant == 0
    scale = np.abs(ref_p).max()
    assert _rel(a_p, ref_p, scale) < 1e-9
    assert _rel(a_m, ref_m, scale) < 1e-9


@pytest.mark.parametrize("angle", [0.4, -2.3])
def test_common_rotation_of_waves_and_current(angle):
    prof = profiles.vector(*VEER)
    a = quiet_directional_kernels(VEER_OM, VEER_TH, prof, 1.0, 3.0)
    b = quiet_directional_kernels(VEER_OM, VEER_TH + angle, prof.rotated(angle), 1.0, 3.0)
    scale = np.abs(a[0]).max()
    assert _rel(b[0], a[0], scale) < 1e-12
    assert _rel(b[1], a[1], scale) < 1e-12
    assert np.array_equal(a[2].critical_minus, b[2].critical_minus)


def test_two_discretisations_agree_on_a_curved_veering_profile_on_finite_depth():
    om = np.repeat(np.linspace(0.6, 2.4, 8), 3)
    th = np.tile([-0.6, 0.1, 0.8], 8)
    prof = profiles.vector(*VEER)
    a = quiet_directional_kernels(om, th, prof, 1.0, 3.0, n_steps=256)
    b = quiet_directional_kernels(om, th, prof, 1.0, 3.0, n_steps=1024, estimate_error=False)
    scale = np.abs(b[0]).max()
    keep = ~a[2].omitted_minus
    assert _rel(a[0], b[0], scale) < 1e-6
    assert np.abs(a[1] - b[1])[keep].max() / scale < 1e-6
    # and the Richardson estimate bounds the difference
    assert np.all(np.abs(a[0] - b[0]) <= a[2].error_plus + 1e-14 * scale)


def test_reflection_about_the_direction_of_a_current_that_does_not_turn():
    # current along a fixed direction φ: waves at φ + δ and φ − δ are mirror images
    phi = 0.7
    base = profiles.exponential(2.5, 0.3)
    prof = profiles.vector(profiles.exponential(2.5, 0.3 * np.cos(phi)),
                           profiles.exponential(2.5, 0.3 * np.sin(phi)))
    delta = np.array([-0.9, 0.2, 0.6, 1.4])
    om = np.array([0.8, 1.0, 1.3, 1.7])
    a = quiet_directional_kernels(om, phi + delta, prof, 1.0, 2.5)
    b = quiet_directional_kernels(om, phi - delta, prof, 1.0, 2.5)
    c = quiet_directional_kernels(om, delta, base, 1.0, 2.5)
    scale = np.abs(a[0]).max()
    for x, y in ((a, b), (a, c)):
        assert _rel(x[0], y[0], scale) < 1e-10
        assert _rel(x[1], y[1], scale) < 1e-10


def test_vector_profile_along_x_equals_the_scalar_profile():
    base = profiles.exponential(2.5, 0.3)
    om = np.repeat(np.linspace(0.7, 2.0, 4), 3)
    th = np.tile([-1.0, 0.2, 0.9], 4)
    a = quiet_directional_kernels(om, th, base, 1.0, 4.0)
    b = quiet_directional_kernels(om, th, profiles.vector(base, profiles.uniform()), 1.0, 4.0)
    scale = np.abs(a[0]).max()
    assert _rel(a[0], b[0], scale) < 1e-13 and _rel(a[1], b[1], scale) < 1e-13


def test_all_directions_equal_on_a_veering_current_is_the_projected_long_crested_case():
    theta = 0.35
    prof = profiles.vector(*VEER)
    om = np.linspace(0.6, 2.2, 10)
    a_p, a_m, info = quiet_directional_kernels(om, np.full(om.size, theta), prof, 1.0, 3.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        r_p, r_m, r_info = second_order.kernels(om, prof.along(theta), 1.0, 3.0,
                                                return_info=True)
    tiny = 1e-13 * np.abs(r_p).max()
    assert np.all(np.abs(a_p - r_p) <= info.error_plus + r_info.error_plus + tiny)
    assert np.all(np.abs(a_m - r_m) <= info.error_minus + r_info.error_minus + tiny)


def test_compiled_and_vectorised_solvers_agree():
    om = np.repeat(np.linspace(0.6, 2.4, 6), 4)
    th = np.tile([-1.0, -0.2, 0.6, 2.0], 6)
    prof = profiles.vector(*VEER)
    a = quiet_directional_kernels(om, th, prof, 1.0, 3.0, compiled=True)
    b = quiet_directional_kernels(om, th, prof, 1.0, 3.0, compiled=False)
    scale = np.abs(b[0]).max()
    assert _rel(a[0], b[0], scale) < 1e-13 and _rel(a[1], b[1], scale) < 1e-13
    assert np.array_equal(a[2].critical_plus, b[2].critical_plus)
    assert np.array_equal(a[2].critical_minus, b[2].critical_minus)
    assert np.allclose(a[2].z_critical_minus, b[2].z_critical_minus, equal_nan=True)
    assert np.allclose(a[2].error_plus, b[2].error_plus, rtol=1e-6, atol=1e-15 * scale)


def test_directional_kernels_collinear_at_ratio_50():
    omega = np.array([0.3, 15.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = directional_kernels(omega, np.zeros(2), uniform(), g=G, depth=None)
    k = omega**2 / G
    np.testing.assert_allclose(ap[0, 1], (k[0] + k[1]) / 4.0, rtol=1e-10)
    np.testing.assert_allclose(am[0, 1], -abs(k[0] - k[1]) / 4.0, rtol=1e-10)
