"""Linear modes on finite depth: the bed condition and the shear-free closed form."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from support.finite_depth_dispersion import G1


def test_linear_modes_bed_condition():
    h = 0.7
    omega = np.array([0.9, 1.4])
    k = D.wavenumber(omega, P.exponential(2.5, 0.3), G1, depth=h)
    z = -h * (1 - np.linspace(0, 1, 4001)) ** 2
    m = D.linear_modes(omega, k, P.exponential(2.5, 0.3), z, depth=h)
    assert np.max(np.abs(m.phi[0])) < 1e-14  # ŵ(−h) = 0
    assert np.allclose(m.phi[-1], 1.0)
    flat = D.linear_modes(omega, D.wavenumber(omega, P.uniform(), G1, depth=h), P.uniform(),
                          z, depth=h)
    kk = flat.k
    assert np.allclose(flat.phi, np.sinh(kk * (z[:, None] + h)) / np.sinh(kk * h), atol=1e-14)
    with pytest.raises(ValueError, match="below the bed"):
        D.linear_modes(omega, k, P.uniform(), np.array([-1.0, 0.0]), depth=h)
