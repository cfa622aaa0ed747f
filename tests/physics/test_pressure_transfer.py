"""The pressure transfer function against its closed forms and limits."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.physics.pressure_transfer import (
    doppler_wavenumber,
    pressure_cutoff,
    pressure_response,
)
from estuarywaves.physics.still_water import no_current_wavenumber

G = 9.81


def test_response_is_the_cosh_ratio():
    k = np.linspace(0.0, 2.0, 41)
    h, z = 12.0, -7.5
    np.testing.assert_allclose(pressure_response(k, z, h), np.cosh(k * (h + z)) / np.cosh(k * h),
                               rtol=1e-13)


def test_deep_water_limit():
    k = np.linspace(0.01, 1.0, 50)
    z = -5.0
    np.testing.assert_allclose(pressure_response(k, z, None), np.exp(k * z), rtol=1e-15)
    # kh >> 1 on finite depth: cosh(k(h+z))/cosh(kh) -> e^{kz} (relative error ~ e^{-2k(h+z)})
    np.testing.assert_allclose(pressure_response(k, z, 2000.0), np.exp(k * z), rtol=1e-12)


def test_shallow_water_limit():
    h, z = 10.0, -6.0
    k = np.array([1e-5, 1e-4, 1e-3]) / h
    # K_p = 1 + k²((h+z)² − h²)/2 + O(k⁴)
    expected = 1.0 + 0.5 * k**2 * ((h + z) ** 2 - h**2)
    np.testing.assert_allclose(pressure_response(k, z, h), expected, rtol=0, atol=1e-12)
    # at the surface there is no attenuation at any k
    np.testing.assert_allclose(pressure_response(np.array([0.1, 1.0, 5.0]), 0.0, h), 1.0,
                               rtol=1e-14)


def test_doppler_wavenumber_solves_the_shifted_relation():
    w = np.linspace(0.3, 3.0, 30)
    h = 8.0
    np.testing.assert_allclose(doppler_wavenumber(w, h), no_current_wavenumber(w, depth=h),
                               rtol=1e-14)
    for u in (0.8, -0.3):
        k = doppler_wavenumber(w, h, current=u)
        ok = np.isfinite(k)
        assert ok.sum() > 10
        sigma = w[ok] - k[ok] * u
        assert np.all(sigma > 0)
        np.testing.assert_allclose(sigma**2, G * k[ok] * np.tanh(k[ok] * h), rtol=1e-10)
    # a following current lengthens the waves of a given absolute frequency
    assert np.all(doppler_wavenumber(w, h, current=0.5) < doppler_wavenumber(w, h))


def test_deep_water_blocking_frequency():
    u = -0.5
    w_block = G / (4 * abs(u))  # deep water: c_g = |U| at k = g/(4U²), ω_a = g/(4|U|)
    k = doppler_wavenumber(np.array([0.999 * w_block, 1.001 * w_block]), None, current=u)
    assert np.isfinite(k[0]) and np.isnan(k[1])
    assert k[0] == pytest.approx(G / (4 * u**2), rel=0.1)


@pytest.mark.parametrize("gain", [2.0, 10.0, 50.0])
@pytest.mark.parametrize("u", [0.0, 0.6])
def test_cutoff_of_a_sensor_on_the_bed(gain, u):
    h = 15.0
    # cosh(k h) = G: k_c h = arccosh G;  ω_c = sqrt(g k tanh kh) + k U
    kc = np.arccosh(gain) / h
    wc = np.sqrt(G * kc * np.tanh(kc * h)) + kc * u
    omega_c, k_c = pressure_cutoff(-h, h, gain, current=u)
    assert k_c == pytest.approx(kc, rel=1e-12)
    assert omega_c == pytest.approx(wc, rel=1e-12)
    assert pressure_response(np.array([k_c]), -h, h)[0] == pytest.approx(1 / gain, rel=1e-12)


def test_cutoff_deep_water_closed_form():
    omega_c, k_c = pressure_cutoff(-4.0, None, 10.0)
    assert k_c == pytest.approx(np.log(10.0) / 4.0, rel=1e-15)
    assert omega_c == pytest.approx(np.sqrt(G * np.log(10.0) / 4.0), rel=1e-15)


def test_cutoff_limited_by_blocking():
    # ln(100)/0.2 = 23 /m lies beyond the blocking wavenumber g/(4U²) = 9.81 /m
    omega_c, k_c = pressure_cutoff(-0.2, None, 100.0, current=-0.5)
    assert omega_c == pytest.approx(G / 2.0, rel=1e-9)  # g/(4|U|)
    assert k_c == pytest.approx(G / (4 * 0.25), rel=1e-9)


@pytest.mark.parametrize("args, match", [
    ((np.array([1.0]), 0.5, 10.0), "z must be"),
    ((np.array([1.0]), -11.0, 10.0), "below the bed"),
    ((np.array([1.0]), -1.0, -3.0), "depth"),
])
def test_bad_geometry_is_named(args, match):
    with pytest.raises(ValueError, match=match):
        pressure_response(*args)
    with pytest.raises(ValueError, match="max_gain"):
        pressure_cutoff(-1.0, 10.0, 0.5)
