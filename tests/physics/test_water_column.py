"""The water column: depth checks, a bed above the deepest profile sample, the shear-free
admittance and modes, and the bed solution of a linear shear in the dispersion relation."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from estuarywaves.physics import water_column as WC
from support.finite_depth_dispersion import G1, rel


def k_linear_shear(omega, shear, h, g=G1):
    def f(k, w):
        t = np.tanh(k * h)
        return w**2 + shear * w * t - g * k * t

    return np.array([brentq(f, 1e-9, 1e4, args=(w,), xtol=1e-300, rtol=1e-15)
                     for w in np.atleast_1d(omega)])


@pytest.mark.parametrize("bad", [0.0, -3.0, np.nan, np.inf, "deep", [10.0]])
def test_bad_depth(bad):
    with pytest.raises(ValueError, match="depth"):
        D.wavenumber([1.0], P.uniform(), G1, depth=bad)


def test_bed_above_deepest_sample_is_refused():
    prof = P.to_surface_frame(P.sampled(np.linspace(-20, -2, 10), np.linspace(0.1, 0.5, 10)))
    with pytest.raises(ValueError, match="shallower than the deepest profile sample"):
        D.wavenumber([1.0], prof, 9.81, depth=15.0)
    with pytest.raises(ValueError, match="shallower than the deepest profile sample"):
        S.kernels(np.array([1.0]), prof, 9.81, 15.0)
    assert np.isfinite(D.wavenumber([1.0], prof, 9.81, depth=20.0)).all()


def test_water_column_helpers():
    col = WC.water_column(P.uniform(), 2.0)
    k = np.array([1e-9, 1e-3, 0.5, 3.0, 400.0])
    assert np.allclose(col.admittance(k), [0.5, 1e-3 / np.tanh(2e-3), 0.5 / np.tanh(1.0),
                                           3.0 / np.tanh(6.0), 400.0], rtol=1e-14)
    phi, dphi = col.flat_modes(k[2:, None].T, np.array([[-2.0], [-1.0], [0.0]]))
    kk = k[2:]
    assert np.allclose(phi[1], np.sinh(kk) / np.sinh(2 * kk), rtol=1e-13)
    assert np.allclose(dphi[2], kk / np.tanh(2 * kk), rtol=1e-13)
    assert np.all(phi[0] == 0.0)
    deep = WC.water_column(P.uniform())
    assert deep.is_deep and deep.bed == -np.inf


@pytest.mark.parametrize("shear", [-0.4, -0.15, 0.2, 0.5])
@pytest.mark.parametrize("h", [0.2, 1.0, 4.0])
def test_linear_shear_closed_form(shear, h):
    omega = np.linspace(max(0.3, -shear + 0.2), 3.0, 12)
    k = D.wavenumber(omega, P.linear(shear), G1, depth=h)
    assert np.max(rel(k, k_linear_shear(omega, shear, h))) < 1e-12
