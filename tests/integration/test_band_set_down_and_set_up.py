"""Measured band moments and predicted band skewness of a known set-down and set-up."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.records.band_split import band_moments
from estuarywaves.theory.band_skewness import band_skewness
from support.set_down_sea import FS, HI, LO, band_sea, low_pairs, set_down_records


@pytest.fixture(scope="module")
def sea():
    return band_sea()


def test_set_down_and_set_up_each_at_their_known_value(sea):
    v = sea.energy
    low = low_pairs(sea)
    c = 2.0 * float(np.abs(sea.a_minus[low]).mean())
    plain, lifted = set_down_records(sea, c)
    m0 = band_moments(plain, FS, LO, HI)
    m1 = band_moments(lifted, FS, LO, HI)
    setdown = 6.0 * float(np.sum(np.outer(v, v) * np.where(low, sea.a_minus, 0.0))) / m0.sigma**3
    setup = 6.0 * c * float(np.sum(np.outer(v, v)[low])) / m1.sigma**3
    setdown_1 = setdown * (m0.sigma / m1.sigma) ** 3
    assert setdown < -5 * m0.low_frequency_contribution_se
    assert setup > 5 * m1.low_frequency_contribution_se
    # measured on the record, both contributions at their known values
    assert m0.low_frequency_contribution == pytest.approx(
        setdown, abs=3 * m0.low_frequency_contribution_se)
    assert m1.low_frequency_contribution == pytest.approx(
        setdown_1 + setup, abs=3 * m1.low_frequency_contribution_se)
    # the set-down under the groups: the low part anti-correlated with the envelope², the
    # added set-up turns it positive
    assert m0.envelope_correlation < -0.5 < 0.3 < m1.envelope_correlation
    # the prediction through the band filters is the known value
    b = band_skewness(sea.omega, v, sea.a_plus, sea.a_minus, LO, HI, sigma=m0.sigma)
    assert b.low_frequency_contribution == pytest.approx(setdown, rel=1e-10)
    # and the wave band's own skewness, measured against predicted
    b = band_skewness(sea.omega, v, sea.a_plus, sea.a_minus, LO, HI, sigma=m0.sigma,
                      sigma_wave=m0.sigma_wave)
    assert m0.wave_band_skewness == pytest.approx(b.wave_band_skewness,
                                                  abs=3 * m0.wave_band_skewness_se)
