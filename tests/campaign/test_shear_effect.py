"""The narrow-band references of a prediction (``campaign.shear_effect``)."""

import numpy as np
from scipy.integrate import trapezoid

from estuarywaves.campaign import shear_effect
from estuarywaves.physics import profiles
from estuarywaves.physics import second_order as S
from estuarywaves.seas import spectra
from estuarywaves.theory import narrow_band


def gaussian_spectrum(wp, rel_width, hs, n=4001):
    om = np.linspace(wp * (1 - 6 * rel_width), wp * (1 + 6 * rel_width), n)
    dens = np.exp(-0.5 * ((om - wp) / (rel_width * wp)) ** 2)
    m0 = trapezoid(dens, om)
    return om, dens * (hs / 4) ** 2 / m0


def test_deep_water_narrowband_unchanged():
    om, dens = gaussian_spectrum(1.0, 0.05, 0.1)
    params = spectra.spectral_parameters(om, dens)
    prof = profiles.exponential(2.5, 0.3)
    a, a0, lam, rogue = shear_effect.narrowband(params, prof, 1.0)
    assert a0 == 0.0
    assert a == S.narrowband_coefficient(params.omega_m, prof, 1.0)
    assert lam == narrow_band.narrowband_skewness(params.sigma, a)
