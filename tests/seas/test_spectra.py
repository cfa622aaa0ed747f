import numpy as np
import pytest
from scipy import integrate
from scipy.integrate import trapezoid

from estuarywaves.seas import spectra


def _shape(w, gamma=3.3):
    sig = 0.07 if w <= 1 else 0.09
    return w**-5 * np.exp(-1.25 * w**-4) * gamma ** np.exp(-((w - 1) ** 2) / (2 * sig**2))


def test_jonswap_scaled_to_hs_and_peaked_at_omega_p():
    w = spectra.omega_grid(0.7, 8001)
    s = spectra.jonswap(w, hs=2.5, omega_p=0.7)
    p = spectra.spectral_parameters(w, s)
    assert p.hs == pytest.approx(2.5, rel=1e-12)
    assert abs(p.omega_peak - 0.7) <= (w[1] - w[0])
    assert w[0] == pytest.approx(0.007) and w[-1] == pytest.approx(1.82)


def test_moments_and_bandwidths_match_quadrature_of_the_analytic_shape():
    w = spectra.omega_grid(1.0, 20001)
    p = spectra.spectral_parameters(w, spectra.jonswap(w, 0.28, 1.0))
    m = {
        j: integrate.quad(lambda x, j=j: x**j * _shape(x), 0.01, 2.6, points=[1.0], limit=200)[0]
        for j in (0, 1, 2, 4)
    }
    nu = np.sqrt(1 - m[2] ** 2 / (m[0] * m[4]))
    nu_l = np.sqrt(m[0] * m[2] / m[1] ** 2 - 1)
    assert p.nu == pytest.approx(nu, rel=1e-6)
    assert p.nu_l == pytest.approx(nu_l, rel=1e-6)
    assert p.omega_m == pytest.approx(m[1] / m[0], rel=1e-6)
    # the 0.01-2.6 truncation gives ν = 0.5394 (the quadrature above), not the paper's stated
    # 0.5284, which needs an upper cut-off near 2.52 ω_p (examples/model_currents.py)
    assert 0.53 < p.nu < 0.55


def test_frequency_conversions_preserve_energy_and_round_trip():
    f = np.linspace(0.03, 0.5, 500)
    sf = np.exp(-(((f - 0.1) / 0.02) ** 2))
    w, sw = spectra.density_omega_from_f(f, sf)
    m0_f = trapezoid(sf, f)
    assert spectra.moments(w, sw, (0,))[0] == pytest.approx(m0_f, rel=1e-12)
    f2, sf2 = spectra.density_f_from_omega(w, sw)
    np.testing.assert_allclose(f2, f, rtol=1e-14)
    np.testing.assert_allclose(sf2, sf, rtol=1e-14)


def test_bulk_steepness_deep_water_and_linear_shear():
    assert spectra.bulk_steepness(0.28, 1.0, g=1.0) == pytest.approx(0.14)
    from estuarywaves.physics import profiles

    # U = S z: omega^2 + S omega - g k = 0
    eps = spectra.bulk_steepness(0.28, 1.0, profiles.linear(0.3), g=1.0)
    assert eps == pytest.approx(0.5 * 0.28 * (1.0 + 0.3), rel=1e-6)


@pytest.mark.parametrize(
    "density, match",
    [
        (np.array([0.0, 1.0, -0.5, 1.0]), "negative"),
        (np.array([0.0, 1.0, np.nan, 1.0]), "NaN"),
        (np.zeros(4), "zero everywhere"),
    ],
)
def test_bad_density_is_rejected(density, match):
    with pytest.raises(ValueError, match=match):
        spectra.spectral_parameters(np.array([0.5, 1.0, 1.5, 2.0]), density)


def test_bad_frequencies_are_rejected():
    with pytest.raises(ValueError, match="increasing"):
        spectra.moments(np.array([1.0, 0.5, 2.0]), np.ones(3))
    with pytest.raises(ValueError, match="hs"):
        spectra.jonswap(np.linspace(0.1, 2, 10), -1.0, 1.0)
