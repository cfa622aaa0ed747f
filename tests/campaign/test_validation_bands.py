"""The same band on both sides: a second-order sea with a known set-down and an added set-up.

The records are realisations of the package's second-order sea (finite depth, where the
set-down under the groups is strong), 32 independent half-hours at 2 Hz; the known values
are explicit sums over the pairs of components, written here apart from the code under
test: the set-down term ``3 E[η_W² η_L]/σ³ = 6 Σ_{i≠j} v_i v_j A⁻_ij / σ³`` over the pairs of
the wave band whose difference frequency is below its lower edge (no linear energy lies
below it), and for the added set-up (a difference-frequency term of constant kernel ``C``
on the same pairs) ``6 C Σ v_i v_j / σ³``.
"""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.campaign.validation import validate_block
from estuarywaves.physics.profiles import uniform
from estuarywaves.records.band_split import band_moments
from estuarywaves.seas import spectra
from estuarywaves.seas.random_sea import elevation, random_components, sea_state
from estuarywaves.theory.band_skewness import band_skewness, filtered_third_moment

DEPTH, HS, TP, FS = 12.0, 2.0, 10.0, 2.0
LO, HI = 0.05, 0.45
SEGMENTS = 32


@pytest.fixture(scope="module")
def sea():
    om = np.linspace(2 * np.pi * 0.055, 2 * np.pi * 0.44, 2000)
    return sea_state(om, spectra.jonswap(om, HS, 2 * np.pi / TP), uniform(), n_components=128,
                     depth=DEPTH)


def _low_pairs(sea):
    f = sea.omega / (2 * np.pi)
    low = np.abs(f[:, None] - f[None, :]) < LO
    np.fill_diagonal(low, False)
    return low


def _records(sea, setup_kernel: float):
    """Half-hour segments of ζ₁ + ζ₂, and of ζ₁ + ζ₂ + a set-up of constant kernel."""
    t = np.arange(int(1800 * FS)) / FS
    setup = np.where(_low_pairs(sea), setup_kernel, 0.0)
    plain, lifted = [], []
    for i in range(SEGMENTS):
        a, ph = random_components(sea, 11, i)
        z1, z2 = elevation(t, sea.omega, a, ph, kernels=(sea.a_plus, sea.a_minus))
        _, s = elevation(t, sea.omega, a, ph, kernels=(np.zeros_like(setup), setup))
        plain.append(z1 + z2 - (z1 + z2).mean())
        lifted.append(plain[-1] + s - s.mean())
    return plain, lifted


def test_the_filtered_moment_with_unit_gains_is_the_leading_order(sea):
    one, ones = np.ones(sea.omega.size), np.ones((sea.omega.size,) * 2)
    full = filtered_third_moment(sea.energy, sea.a_plus, sea.a_minus, one, one, ones, ones)
    am = sea.a_minus.copy()
    np.fill_diagonal(am, 0.0)
    assert full == pytest.approx(2 * sea.energy @ (sea.a_plus + am) @ sea.energy, rel=1e-12)


def test_set_down_and_set_up_each_at_their_known_value(sea):
    v = sea.energy
    low = _low_pairs(sea)
    c = 2.0 * float(np.abs(sea.a_minus[low]).mean())
    plain, lifted = _records(sea, c)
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


def test_validate_block_reports_both_bands(sea):
    """Given the sea's spectrum (as a spectra file gives it), the low-frequency contribution
    predicted for the block is the set-down of the kernels, the measured one the set-down plus
    the set-up.  From the block's own Welch spectrum (200-s segments: the peak smeared over
    0.005 Hz, a tenth of the band's lower edge) the prediction is lower in magnitude."""
    v = sea.energy
    low = _low_pairs(sea)
    c = 2.0 * float(np.abs(sea.a_minus[low]).mean())
    _, lifted = _records(sea, c)
    gap = np.full(8, np.nan)
    eta = np.concatenate([x for s in lifted for x in (s, gap)])
    om = np.linspace(2 * np.pi * 0.055, 2 * np.pi * 0.44, 2000)
    spec = (om / (2 * np.pi), 2 * np.pi * spectra.jonswap(om, HS, 2 * np.pi / TP))
    bv = validate_block(eta, np.isfinite(eta), FS, depth=DEPTH, band=(LO, HI), spectrum=spec,
                        n_realisations=1, n_components=128)
    r = bv.row
    se = r["measured_low_frequency_contribution_se"]
    sigma = r["hs_m"] / 4
    setdown = 6.0 * float(np.sum(np.outer(v, v) * np.where(low, sea.a_minus, 0.0))) / sigma**3
    setup = 6.0 * c * float(np.sum(np.outer(v, v)[low])) / sigma**3
    # the prediction is the continuum integral of the spectrum; the simulated sea is its
    # discretisation on 128 components, whose set-down differs from it by about 1 %
    assert r["predicted_low_frequency_contribution"] == pytest.approx(setdown, rel=0.02)
    assert r["measured_low_frequency_contribution"] == pytest.approx(setdown + setup,
                                                                     abs=3 * se)
    assert r["band_lo_hz"] == LO and r["band_hi_hz"] == HI and not r["suspect"]
    welch = validate_block(eta, np.isfinite(eta), FS, depth=DEPTH, band=(LO, HI),
                           n_realisations=1, n_components=128).row
    assert 0.95 * setdown < welch["predicted_low_frequency_contribution"] < 0.8 * setdown
