"""The shift of a current profile to the surface frame U(0) = 0 and its check."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics import profiles as P


def test_surface_frame_shift_and_check() -> None:
    z = np.linspace(-10.0, -1.0, 30)
    u = 0.8 + 0.3 * np.expm1(0.4 * z)  # surface current 0.8 (not the Doppler-free frame)
    s = P.sampled(z, u)
    with pytest.raises(ValueError, match=r"not in the surface frame: U\(0\) = 0\.7"):
        P.require_surface_frame(s)
    shifted = P.to_surface_frame(s)
    assert abs(float(shifted.U(0.0))) < 1e-15
    np.testing.assert_allclose(shifted.dU(z), s.dU(z))
    P.require_surface_frame(shifted)
    built = P.sampled(z, u, surface_frame=True)
    assert abs(float(built.U(0.0))) < 1e-15
    # already in the surface frame: returned unchanged
    e = P.exponential(2.5, 0.3)
    assert P.to_surface_frame(e) is e
