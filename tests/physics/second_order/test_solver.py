"""The free-wave residual that flags resonant pairs, against its deep-water closed form."""

import numpy as np
import pytest

from estuarywaves.physics.second_order import RESONANCE_TOL
from estuarywaves.physics.second_order.solver import free_wave_residual
from support.gravity import G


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
