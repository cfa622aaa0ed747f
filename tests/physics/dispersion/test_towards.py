"""Dispersion and linear modes towards many directions on a veering current against one
direction at a time."""

from __future__ import annotations

import numpy as np

from estuarywaves.physics import profiles
from support.veering_current import VEER


def test_batched_dispersion_towards_many_directions_equals_one_direction_at_a_time():
    from estuarywaves.physics import dispersion

    prof = profiles.vector(*VEER)
    rng = np.random.default_rng(2)
    om = rng.uniform(0.6, 2.2, 12)
    th = rng.uniform(-np.pi, np.pi, 12)
    th[:3] = [0.0, 0.5 * np.pi, np.pi]          # along the axes: one component only
    k = dispersion.wavenumber_towards(om, th, prof, 1.0, 3.0)
    one = np.array([dispersion.wavenumber(np.array([w]), prof.along(t), 1.0, 3.0)[0]
                    for w, t in zip(om, th, strict=True)])
    assert np.max(np.abs(k / one - 1.0)) < 1e-12
    z = np.linspace(-3.0, 0.0, 201)
    batched = dispersion.linear_modes_towards(om, th, k, prof, z, 3.0)
    for j in (0, 4, 11):
        single = dispersion.linear_modes(om[j:j + 1], k[j:j + 1], prof.along(th[j]), z, 3.0)
        assert np.allclose(batched.phi[:, j], single.phi[:, 0], rtol=1e-12, atol=1e-14)
        assert np.allclose(batched.dU[:, j], single.dU[:, 0], rtol=1e-13, atol=1e-15)
