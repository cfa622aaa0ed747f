"""The long-wave resonance test judges the kernels' denominators, not the frequency ratio."""

import warnings

import numpy as np
import pytest

from estuarywaves.physics.dispersion import CriticalLayerWarning
from estuarywaves.physics.profiles import exponential, linear, uniform
from estuarywaves.physics.second_order import RESONANCE_TOL, kernels
from estuarywaves.physics.second_order.directional import directional_kernels
from estuarywaves.physics.second_order.solver import free_wave_residual
from references.finite_depth import kernels_linear_shear

G = 9.81


@pytest.mark.parametrize("ratio", [2.0, 10.0, 19.0, 20.0, 21.0, 30.0, 50.0])
def test_deep_water_long_short_pairs_equal_the_closed_forms(ratio):
    omega = np.array([1.0, ratio])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, uniform(), g=G, depth=None)
    k = omega**2 / G
    np.testing.assert_allclose(ap[0, 1], (k[0] + k[1]) / 4.0, rtol=1e-10, atol=0)
    np.testing.assert_allclose(am[0, 1], -abs(k[0] - k[1]) / 4.0, rtol=1e-10, atol=0)
    np.testing.assert_allclose(np.diag(ap), k / 2.0, rtol=1e-10, atol=0)


def test_wide_spectrum_in_deep_water_has_no_resonant_pair():
    omega = np.geomspace(0.2, 10.0, 40)        # frequency ratios up to 50
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, uniform(), g=G, depth=None)
    k = omega**2 / G
    ref_p = (k[:, None] + k[None, :]) / 4.0
    ref_m = -np.abs(k[:, None] - k[None, :]) / 4.0
    np.testing.assert_allclose(ap, ref_p, rtol=1e-10, atol=0)
    np.testing.assert_allclose(am, ref_m, rtol=1e-10, atol=1e-300)


def test_directional_kernels_collinear_at_ratio_50():
    omega = np.array([0.3, 15.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = directional_kernels(omega, np.zeros(2), uniform(), g=G, depth=None)
    k = omega**2 / G
    np.testing.assert_allclose(ap[0, 1], (k[0] + k[1]) / 4.0, rtol=1e-10)
    np.testing.assert_allclose(am[0, 1], -abs(k[0] - k[1]) / 4.0, rtol=1e-10)


@pytest.mark.parametrize("x", [1e-3, 0.02, 0.05, 0.3, 0.7, 0.99])
def test_residual_in_deep_water_has_the_stated_closed_form(x):
    # no current, deep water: D = K (W² − g|K|), terms W²|K| and g K²
    wa, wb = 1.0, x
    for sign, expected in ((1, (1 + x) / (1 + x + x * x)), (-1, max(x, 1 - x))):
        W = wa + sign * wb
        K = abs(wa**2 + sign * wb**2) / G
        den = K * (W**2 - G * K)
        r = free_wave_residual(np.array([den]), np.array([W]), np.array([W**2 * K]),
                               np.array([G * K**2]), np.array([wa]), np.array([wb]))
        np.testing.assert_allclose(r, expected, rtol=1e-12)
        assert r[0] > 10 * RESONANCE_TOL


def test_shallow_water_long_wave_resonance_is_still_flagged():
    # kh ≈ 0.1-0.2: near-diagonal difference components travel at nearly sqrt(gh)
    om = np.linspace(0.08, 0.2, 8)
    with pytest.warns(CriticalLayerWarning, match="resonance"):
        _, am, info = kernels(om, uniform(), 1.0, 1.0, return_info=True)
    i, j = np.argwhere(np.triu(info.resonant_minus, 1))[0]
    assert am[i, j] == 0.0
    assert abs(om[i] - om[j]) <= min(om[i], om[j])


@pytest.mark.parametrize("ratio", [30.0, 50.0])
@pytest.mark.parametrize("shear", [-0.05, 0.05])
def test_linear_shear_long_short_pairs_equal_the_closed_form(ratio, shear):
    omega = np.array([0.3, 0.3 * ratio])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, linear(shear), g=G, depth=None)
    rp, rm = kernels_linear_shear(omega, shear, np.inf, G)
    np.testing.assert_allclose(ap, rp, rtol=1e-10)
    np.testing.assert_allclose(am[0, 1], rm[0, 1], rtol=1e-10)


def test_curved_profile_long_short_pairs_are_kept():
    # a following exponential profile, pair 1:30: far from any free wave
    omega = np.array([0.4, 12.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am, info = kernels(omega, exponential(2.0, 0.2), g=G, depth=None,
                               return_info=True)
    assert info.resonance_plus[0, 1] > 0.5 and info.resonance_minus[0, 1] > 0.5
    assert ap[0, 1] != 0.0 and am[0, 1] != 0.0
