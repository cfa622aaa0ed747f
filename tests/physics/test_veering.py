"""The veering report: closed forms for linear and turning currents, and rotation invariance.

Expected values: on ``U = (S_x, S_y) z`` the weighted mean shear is ``(S_x, S_y)``
exactly; on a current of constant speed that turns at the rate κ,
``U = V (cos ψ, sin ψ)``, ``ψ = φ₀ + κz``, the weighted shear in complex form is
``iVκ e^{iφ₀} ∫ e^{iκz} w dz / ∫ w dz`` with the integrals in closed form
(deep water: ``∫ e^{iκz} e^{2kz} dz = 1/(2k + iκ)``), and the current turns by
κ (z_top − z_bottom) between two levels.  The effective depth is checked
against ``scipy.integrate.quad``.
"""

from __future__ import annotations

import subprocess
import sys
import warnings

import numpy as np
import pytest
from scipy import integrate

from estuarywaves.physics import profiles as P
from estuarywaves.physics import veering as V
from estuarywaves.physics.still_water import no_current_wavenumber

G = 9.81


class _Turning(P.Profile):
    """Component ``part`` (0: x, 1: y) of ``V (cos ψ, sin ψ)``, ``ψ = φ₀ + κz``."""

    def __init__(self, speed: float, phi0: float, kappa: float, part: int) -> None:
        self.speed, self.phi0, self.kappa, self.part = speed, phi0, kappa, part

    def _f(self, z, nu):
        psi = self.phi0 + self.kappa * np.asarray(z, dtype=float) + (self.part - nu) * -np.pi / 2
        # d^ν/dz^ν of V cos(ψ − part·π/2)
        return self.speed * self.kappa**nu * np.cos(psi)

    def U(self, z):  # noqa: N802
        return self._f(z, 0)

    def dU(self, z):  # noqa: N802
        return self._f(z, 1)

    def d2U(self, z):  # noqa: N802
        return self._f(z, 2)


def _turning(speed=0.6, phi0=0.4, kappa=0.2) -> P.VectorProfile:
    return P.vector(_Turning(speed, phi0, kappa, 0), _Turning(speed, phi0, kappa, 1))


def test_turning_profile_helper_is_the_rotating_current() -> None:
    v = _turning(0.6, 0.4, 0.2)
    z = np.linspace(-10, 0, 11)
    np.testing.assert_allclose(v.U(z)[:, 0], 0.6 * np.cos(0.4 + 0.2 * z), rtol=1e-14)
    np.testing.assert_allclose(v.U(z)[:, 1], 0.6 * np.sin(0.4 + 0.2 * z), rtol=1e-14,
                               atol=1e-16)
    h = 1e-5
    np.testing.assert_allclose(v.dU(z), (v.U(z + h) - v.U(z - h)) / (2 * h), rtol=1e-8,
                               atol=1e-11)
    np.testing.assert_allclose(v.d2U(z), (v.dU(z + h) - v.dU(z - h)) / (2 * h), rtol=1e-8,
                               atol=1e-11)


@pytest.mark.parametrize("depth", [None, 0.5, 5.0, 40.0, 500.0])
def test_effective_depth_and_weight_integral_against_quadrature(depth) -> None:
    k = 0.08
    if depth is None:
        w = lambda z: np.exp(2 * k * z)  # noqa: E731
        lo = -400.0
    else:
        w = lambda z: np.sinh(2 * k * (z + depth)) / np.sinh(2 * k * depth)  # noqa: E731
        lo = -depth
    m0 = integrate.quad(w, lo, 0.0, epsabs=0, epsrel=1e-13, limit=200)[0]
    m1 = integrate.quad(lambda z: z * w(z), lo, 0.0, epsabs=0, epsrel=1e-13, limit=200)[0]
    assert V.weight_integral(k, depth) == pytest.approx(m0, rel=1e-11)
    assert V.effective_depth(k, depth) == pytest.approx(m1 / m0, rel=1e-10)


def test_effective_depth_limits() -> None:
    assert V.effective_depth(0.25) == -2.0  # −1/(2k)
    h = 10.0
    assert V.effective_depth(1e-5, h) == pytest.approx(-h / 3, rel=1e-6)  # shallow: weight ∝ z+h
    assert V.effective_depth(3.0, h) == pytest.approx(-1 / 6, rel=1e-14)  # kh = 30: deep
    with pytest.raises(ValueError, match="k must be > 0"):
        V.effective_depth(0.0)


@pytest.mark.parametrize("depth", [None, 12.0])
def test_linear_vector_shear_is_exact(depth) -> None:
    s, a, th = 0.04, 2.1, -0.5
    v = P.vector(P.linear(s * np.cos(a)), P.linear(s * np.sin(a)))
    wp = 2 * np.pi / 8.0
    r = V.veering(v, wp, th, depth, G)
    np.testing.assert_allclose(r.shear, [s * np.cos(a), s * np.sin(a)], rtol=1e-12)
    assert r.shear_direction == pytest.approx(a, abs=1e-12)
    assert r.shear_wave_angle == pytest.approx(a - th, abs=1e-12)  # 2.6, inside (−π, π]
    assert r.shear_along == pytest.approx(s * np.cos(a - th), rel=1e-12)
    assert r.shear_cross == pytest.approx(s * np.sin(a - th), rel=1e-12)
    k = float(no_current_wavenumber(wp, G, depth))
    assert r.k == k
    ze = V.effective_depth(k, depth)
    np.testing.assert_allclose(r.current_difference, -ze * s * np.array([np.cos(a), np.sin(a)]),
                               rtol=1e-14)
    assert r.current_difference_direction == pytest.approx(a, abs=1e-14)
    assert np.isnan(r.veering_total) and np.all(np.isnan(r.z_range))  # no samples


@pytest.mark.parametrize("depth", [None, 15.0])
def test_turning_current_shear_direction_has_the_closed_form(depth) -> None:
    speed, phi0, kappa = 0.6, 0.4, 0.2
    v = _turning(speed, phi0, kappa)
    wp = 2 * np.pi / 8.0
    k = float(no_current_wavenumber(wp, G, depth))
    if depth is None:
        integral = 1.0 / (2 * k + 1j * kappa)
        m0 = 1.0 / (2 * k)
    else:
        h = depth
        a = (1 - np.exp(-(2 * k + 1j * kappa) * h)) / (2 * k + 1j * kappa)
        b = (1 - np.exp((2 * k - 1j * kappa) * h)) / (1j * kappa - 2 * k)
        integral = (np.exp(2 * k * h) * a - np.exp(-2 * k * h) * b) / (2 * np.sinh(2 * k * h))
        m0 = np.tanh(k * h) / (2 * k)
    shear = 1j * speed * kappa * np.exp(1j * phi0) * integral / m0
    r = V.veering(v, wp, 1.0, depth, G, z_range=(-10.0, -1.0))
    np.testing.assert_allclose(r.shear, [shear.real, shear.imag], rtol=1e-10)
    assert r.shear_direction == pytest.approx(np.angle(shear), abs=1e-10)
    # deep water: φ₀ + π/2 − atan(κ/2k): the shear leads the current by less than 90°
    if depth is None:
        assert r.shear_direction == pytest.approx(phi0 + np.pi / 2 - np.arctan(kappa / (2 * k)),
                                                  abs=1e-10)
    ze = V.effective_depth(k, depth)
    diff = speed * (np.exp(1j * phi0) - np.exp(1j * (phi0 + kappa * ze)))
    np.testing.assert_allclose(r.current_difference, [diff.real, diff.imag], rtol=1e-13)
    assert r.veering_total == pytest.approx(kappa * 9.0, rel=1e-12)


def test_total_veering_follows_more_than_half_a_turn() -> None:
    v = _turning(0.5, -3.0, 0.5)  # turns by 0.5 × 9 = 4.5 rad > π between −10 and −1
    assert V.total_veering(v, -10.0, -1.0) == pytest.approx(4.5, rel=1e-12)
    assert V.total_veering(_turning(0.5, 1.0, -0.5), -10.0, -1.0) == pytest.approx(-4.5, rel=1e-12)
    with pytest.raises(ValueError, match="z_bottom < z_top"):
        V.total_veering(v, -1.0, -10.0)


def test_total_veering_between_the_samples_of_a_measured_vector() -> None:
    # ADCP-like bins of a current turning at 0.05 rad/m; the interpolating fits pass
    # through the samples, so the turn from the deepest to the shallowest is exact
    z = -np.arange(1.5, 25.01, 1.0)
    speed, phi0, kappa = 0.4, 0.3, 0.05
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", P.ProfileFitWarning)
        ux = P.sampled(z, speed * np.cos(phi0 + kappa * z))
        uy = P.sampled(z, speed * np.sin(phi0 + kappa * z))
    v = P.vector(ux, uy)
    r = V.veering(v, 2 * np.pi / 10.0, 0.0, 30.0, G)
    assert r.z_range == (-24.5, -1.5)
    assert r.veering_total == pytest.approx(kappa * 23.0, rel=1e-12)
    # the surface frame changes the current's directions: pass the surface current back
    sf = v.to_surface_frame()
    r_sf = V.veering(sf, 2 * np.pi / 10.0, 0.0, 30.0, G, surface_current=v.surface_value)
    assert r_sf.veering_total == pytest.approx(r.veering_total, rel=1e-12)
    np.testing.assert_allclose(r_sf.shear, r.shear, rtol=1e-12)


@pytest.mark.parametrize("depth", [None, 20.0])
def test_a_common_rotation_shifts_every_direction(depth) -> None:
    z = -np.arange(1.5, 18.01, 0.75)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", P.ProfileFitWarning)
        v = P.vector(P.sampled(z, 0.5 * np.exp(z / 6.0), surface_frame=True),
                     P.sampled(z, -0.2 * np.exp(z / 3.0) + 0.01 * z, surface_frame=True))
    wp, th, alpha = 2 * np.pi / 7.0, 0.3, 1.9
    r = V.veering(v, wp, th, depth, G)
    q = V.veering(v.rotated(alpha), wp, th + alpha, depth, G)
    # The weighted shear is a quadrature; the rotated components combine both tails
    # below the deepest bin (lengths 0.75 m and 0.094 m here), integrated on other panels,
    # which agrees to ~1e-8 relative.  Exactly computed quantities agree to round-off.
    for name in ("shear_direction", "current_difference_direction"):
        tol = 1e-7 if name == "shear_direction" else 1e-12
        assert float(V.wrap_angle(getattr(q, name) - getattr(r, name) - alpha)) == pytest.approx(
            0.0, abs=tol)
    for name in ("shear_wave_angle", "shear_along", "shear_cross"):
        assert getattr(q, name) == pytest.approx(getattr(r, name), rel=1e-7), name
    for name in ("veering_total", "z_effective"):
        assert getattr(q, name) == pytest.approx(getattr(r, name), rel=1e-12), name
    assert np.hypot(*q.shear) == pytest.approx(np.hypot(*r.shear), rel=1e-7)
    # against the rotation of the shear vector itself
    rot = np.array([[np.cos(alpha), -np.sin(alpha)], [np.sin(alpha), np.cos(alpha)]])
    np.testing.assert_allclose(q.shear, rot @ r.shear, rtol=0, atol=1e-7 * np.hypot(*r.shear))


def test_scalar_profile_is_a_current_along_x_and_zero_shear_has_no_direction() -> None:
    r = V.veering(P.linear(-0.03), 0.7, np.pi, None, G)
    np.testing.assert_allclose(r.shear, [-0.03, 0.0], atol=1e-15)
    assert r.shear_direction == pytest.approx(np.pi, abs=1e-15)
    assert r.shear_wave_angle == pytest.approx(0.0, abs=1e-15)
    assert r.shear_along == pytest.approx(0.03, rel=1e-12)  # waves towards −x: opposing
    u = V.veering(P.uniform(), 0.7, 0.0)
    assert np.isnan(u.shear_direction) and np.isnan(u.shear_wave_angle)
    assert np.isnan(u.current_difference_direction)
    d = u.as_dict()
    assert set(d) >= {"shear_x", "shear_y", "z_bottom", "z_top", "veering_total"}


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match="omega_p must be finite and > 0"):
        V.veering(P.uniform(), 0.0, 0.0)
    with pytest.raises(ValueError, match="theta_wave must be finite"):
        V.veering(P.uniform(), 1.0, np.inf)
    with pytest.raises(ValueError, match="depth must be"):
        V.veering(P.uniform(), 1.0, 0.0, depth=-3.0)


def test_compass_conversion() -> None:
    # east is 90° clockwise from north, north 0°, west 270°
    np.testing.assert_allclose(V.compass_to([0.0, np.pi / 2, np.pi, -np.pi / 2]),
                               [90.0, 0.0, 270.0, 180.0], atol=1e-12)


def test_veering_module_does_not_import_readers_or_reports() -> None:
    code = ("import sys, estuarywaves.physics.veering; "
            "print(sorted(m for m in sys.modules if m.startswith('estuarywaves.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    for banned in ("estuarywaves.io", "estuarywaves.campaign.report", "estuarywaves.plotting"):
        assert banned not in out


def test_along_wave_shear_is_the_weak_shear_parameter_of_the_projection() -> None:
    # δ(k) = sqrt(k/(g tanh kh)) ∫ U_θ' w dz and ∫ U_θ' w dz = (S·e_θ) tanh(kh)/(2k)
    z = -np.arange(1.5, 18.01, 0.75)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", P.ProfileFitWarning)
        v = P.vector(P.sampled(z, 0.5 * np.exp(z / 6.0), surface_frame=True),
                     P.sampled(z, -0.2 * np.exp(z / 3.0) + 0.01 * z, surface_frame=True))
    wp, th, h = 2 * np.pi / 7.0, 2.4, 25.0
    r = V.veering(v, wp, th, h, G)
    delta = P.weak_shear_delta(r.k, v.along(th), G, h)
    expected = np.sqrt(r.k / (G * np.tanh(r.k * h))) * r.shear_along * np.tanh(r.k * h) / (2 * r.k)
    assert float(delta) == pytest.approx(expected, rel=1e-7)  # quadrature of the short tail
