"""The skewness a campaign's elevation sensor records (campaign.sensor_predictions)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import trapezoid

from estuarywaves.campaign.sensor_predictions import (
    RESAMPLE_POINTS,
    SensorTask,
    sensor_skewness,
    sensor_task,
)
from estuarywaves.campaign.shear_effect import resample
from estuarywaves.physics.profiles import uniform
from estuarywaves.seas import random_sea, spectra
from estuarywaves.seas.kernel_quadrature import QUADRATURE_COMPONENTS
from estuarywaves.seas.sensors import InstrumentResponse
from estuarywaves.theory import leading_order_skewness, second_order_skewness

OMEGA = np.linspace(0.3, 3.0, 400)


def _spectrum(hs: float = 1.0, tp: float = 8.0):
    return OMEGA, spectra.jonswap(OMEGA, hs, 2 * np.pi / tp)


def _skewness(sensor, u0=0.0, hs=1.0, **kw):
    om, dens = _spectrum(hs)
    return sensor_skewness(om, dens, uniform(), sensor, surface_current=u0, n_components=64,
                           **kw)


def _continuum_deep_water(om, dens, g=9.81):
    """``3·2∫∫ S S (A⁺ + A⁻) dω dω' / σ³`` in deep water without current, where
    ``A⁺ + A⁻ = (k + k' − |k − k'|)/4 = min(k, k')/2``: a trapezoidal double integral."""
    k = om**2 / g
    inner = trapezoid(dens[None, :] * np.minimum(k[:, None], k[None, :]) / 2, om, axis=1)
    third = 2.0 * trapezoid(dens * inner, om)
    return 3.0 * third / trapezoid(dens, om) ** 1.5


@pytest.mark.parametrize("n", [32, 128, 1024])
def test_fixed_sensor_is_the_continuum_leading_order_in_any_frame(n):
    om, dens = _spectrum(hs=4.0)
    ref = _continuum_deep_water(om, dens)
    for u0 in (0.0, 1.0, -0.5):
        lam = sensor_skewness(om, dens, uniform(), "fixed", surface_current=u0, n_components=n)
        assert lam == pytest.approx(ref, rel=2e-3)
    # σ³ of a measured variance: the third moment is the same, the normalisation is not
    sigma = 1.1 * float(np.sqrt(trapezoid(dens, om)))
    assert sensor_skewness(om, dens, uniform(), "fixed", sigma=sigma, n_components=n) == \
        pytest.approx(ref / 1.1**3, rel=2e-3)


def test_exact_method_is_the_finite_n_second_order_skewness():
    n = 64
    om, dens = resample(*_spectrum(), max(RESAMPLE_POINTS, 64 * QUADRATURE_COMPONENTS))
    sea = random_sea.sea_state(om, dens, uniform(), n_components=n)
    exact = second_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
    assert _skewness("fixed", method="exact") == pytest.approx(exact, rel=1e-12)
    # the finite-N model's bound-wave variance and cubic term: not the leading order
    assert exact != pytest.approx(leading_order_skewness(sea.energy, sea.a_plus, sea.a_minus),
                                  rel=1e-3)


@pytest.mark.parametrize("u0", [0.0, 1.0, -0.5])
def test_surface_following_keeps_the_leading_order_skewness(u0):
    """``E[ζ₁ ξ] = 0`` at a point: ``ζ_E → ζ_L`` leaves the leading-order skewness unchanged,
    for a hull moored on a current (excursion at the absolute frequency) as for a drifter;
    what differs is of relative order ``(kσ)²``: < 3 % at Hs 1 m, Tp 8 s (kσ ≈ 0.016)."""
    fixed, following = _skewness("fixed", u0), _skewness("surface_following", u0)
    assert following != fixed
    assert abs(following / fixed - 1) < 0.03


def test_waverider_without_filter_is_surface_following_and_its_filter_lowers_skewness():
    """In deep water without current a surface particle has no second harmonic
    (``A⁺_L = 0``): its skewness comes from the difference terms ``A⁻_L = min(k_i, k_j)/2 > 0``,
    which the Datawell high-pass at 0.033 Hz removes in part."""
    flat = InstrumentResponse(name="flat", highpass_hz=1e-5, highpass_order=4, lowpass_hz=None,
                              delay_s=0.0, source="test: gain 1 to 1e-9 above 0.04 Hz")
    for u0 in (0.0, 1.0):
        assert _skewness("waverider", u0, response=flat) == pytest.approx(
            _skewness("surface_following", u0), rel=1e-7)
        assert _skewness("waverider", u0) < 0.8 * _skewness("surface_following", u0)
        # the Spotter's causal high-pass at 0.04 Hz also turns the phase of the difference
        # terms against their waves: it removes more of the skewness still
        assert _skewness("spotter", u0) < _skewness("waverider", u0)


def test_a_moored_buoy_filters_at_the_absolute_frequencies():
    """On a following current the recorded (absolute) difference frequencies are higher and
    the high-pass removes less of them; on an opposing one more.  The hull's own excursion
    changes the unfiltered skewness by far less than that."""
    still, following, opposing = (_skewness("waverider", u) for u in (0.0, 1.0, -0.5))
    assert following > still > opposing
    unfiltered = abs(_skewness("surface_following", 1.0) - _skewness("surface_following", 0.0))
    assert following - still > 10 * unfiltered


def test_bad_sensor_and_a_backwards_wave_are_one_line_errors():
    with pytest.raises(ValueError, match="sensor must be one of"):
        _skewness("laser")
    om, dens = _spectrum()
    lam, why = sensor_task(SensorTask(om, dens, uniform(), "fixed", -20.0, None, 32))
    assert np.isnan(lam) and "absolute frequency" in why
