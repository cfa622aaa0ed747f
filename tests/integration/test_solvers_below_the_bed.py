"""The dispersion and kernel solvers never evaluate a profile below the bed."""

from __future__ import annotations

import numpy as np

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from support.finite_depth_dispersion import G1


class _GuardedProfile(P.Profile):
    """An exponential profile that fails if evaluated below a level."""

    def __init__(self, floor):
        self.base_profile = P.exponential(0.5, 0.3)
        self.floor = floor

    def _check(self, z):
        z = np.asarray(z, dtype=float)
        if np.any(z < self.floor * (1 + 1e-12)):
            raise AssertionError(f"profile evaluated at z = {z.min():g}, below the bed")
        return z

    def U(self, z):  # noqa: N802
        return self.base_profile.U(self._check(z))

    def dU(self, z):  # noqa: N802
        return self.base_profile.dU(self._check(z))

    def d2U(self, z):  # noqa: N802
        return self.base_profile.d2U(self._check(z))


def test_solvers_never_look_below_the_bed():
    # the surface-frame check samples the profile over its own range: give it one
    h = 3.0
    prof = _GuardedProfile(-h)
    prof.z_min = -h
    om = np.linspace(0.8, 1.6, 5)
    k = D.wavenumber(om, prof, G1, depth=h)
    assert np.all(np.isfinite(k))
    ap, am = S.kernels(om, prof, G1, h)
    assert np.all(np.isfinite(ap)) and np.all(np.isfinite(am))
