"""The pairing's along-wave current agrees with the engine's frame and the intrinsic frequency."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.fielddata.pairing import along_wave_component, propagation_direction


@pytest.mark.parametrize("wave_from", [30.0, 120.0, 300.0])
def test_along_wave_current_agrees_with_the_engine_frame(wave_from):
    # the pairing's projection of a measured (east, north) current on waves coming from a
    # compass bearing equals the engine's component of the same current vector along the
    # waves' direction of travel (radians counter-clockwise from east)
    from estuarywaves.fielddata import intrinsic_spectrum
    from estuarywaves.physics.profiles import ShiftedProfile, uniform, vector
    from estuarywaves.seas.directions import bearing_to_engine, nautical_from_to_engine

    to = np.deg2rad(75.0)  # the current goes to 075°
    ue, un = 0.8 * np.sin(to), 0.8 * np.cos(to)
    along = along_wave_component(ue, un, wave_from)
    theta = float(nautical_from_to_engine(wave_from))
    assert theta == pytest.approx(float(bearing_to_engine(propagation_direction(wave_from))))
    current = vector(ShiftedProfile(uniform(), ue), ShiftedProfile(uniform(), un))
    assert current.along(theta).U(0.0) == pytest.approx(along, abs=1e-12)
    wa = np.array([0.6, 0.8])
    fs = intrinsic_spectrum(wa, np.ones(2), current, theta=np.full(2, theta), depth=20.0)
    np.testing.assert_allclose(fs.surface_current, along, atol=1e-12)
    # a following current lowers the intrinsic frequency, an opposing one raises it
    np.testing.assert_array_equal(np.sign(wa - fs.omega), np.sign(along))
