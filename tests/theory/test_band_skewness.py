"""The band-filtered third moment (``theory.band_skewness``) against the leading-order one."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.theory.band_skewness import filtered_third_moment
from support.set_down_sea import band_sea


@pytest.fixture(scope="module")
def sea():
    return band_sea()


def test_the_filtered_moment_with_unit_gains_is_the_leading_order(sea):
    one, ones = np.ones(sea.omega.size), np.ones((sea.omega.size,) * 2)
    full = filtered_third_moment(sea.energy, sea.a_plus, sea.a_minus, one, one, ones, ones)
    am = sea.a_minus.copy()
    np.fill_diagonal(am, 0.0)
    assert full == pytest.approx(2 * sea.energy @ (sea.a_plus + am) @ sea.energy, rel=1e-12)
