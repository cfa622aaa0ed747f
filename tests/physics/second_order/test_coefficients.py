"""Narrow-band coefficients on finite depth: the set-down from the radiation stress, the
effect of shear and the undefined values at resonance."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from estuarywaves.physics.dispersion import CriticalLayerWarning
from support.finite_depth_dispersion import G1, k_no_current


@pytest.mark.parametrize("h", [0.5, 1.0, 2.0])
def test_setdown_no_current(h):
    w = 1.0
    k = k_no_current([w], h)[0]
    c = w / k
    cg = 0.5 * c * (1 + 2 * k * h / np.sinh(2 * k * h))
    expected = -G1 * (2 * cg / c - 0.5) / (2 * (G1 * h - cg**2))
    assert abs(S.setdown_coefficient(w, P.uniform(), G1, h) / expected - 1) < 1e-8
    # the near-diagonal A⁻ tends to it as δ², δ = (ω_i − ω_j)/2: smooth across the diagonal
    dev = []
    for d in (4e-3, 2e-3):
        _, am = S.kernels(w * np.array([1 - d, 1 + d]), P.uniform(), G1, h)
        dev.append(am[0, 1] - expected)
    assert 3.9 < dev[0] / dev[1] < 4.1


def test_setdown_deep_water_vanishes():
    assert abs(S.setdown_coefficient(1.0, P.uniform(), G1)) < 1e-3


def test_opposing_shear_raises_stokes_coefficient_on_finite_depth():
    h = 1.0
    a0 = S.narrowband_coefficient(1.0, P.uniform(), G1, h)
    assert S.narrowband_coefficient(1.0, P.exponential(2.5, 0.3), G1, h) > a0
    assert S.narrowband_coefficient(1.0, P.exponential(2.5, -0.3), G1, h) < a0


def test_narrowband_coefficients_undefined_at_resonance():
    # kh ≈ 0.1: the sum and difference components of the mean wave are near-resonant;
    # the coefficients are NaN (never the zero of an omitted kernel entry)
    with pytest.warns(CriticalLayerWarning):
        a, a0 = S.narrowband_coefficients(0.1, P.uniform(), G1, 1.0)
    assert np.isnan(a) and np.isnan(a0)
    with pytest.warns(CriticalLayerWarning):
        assert np.isnan(S.stokes_coefficient(np.array([0.1]), P.uniform(), G1, 1.0)[0])
    a, a0 = S.narrowband_coefficients(1.0, P.uniform(), G1, 1.0)
    assert np.isfinite(a) and np.isfinite(a0)
