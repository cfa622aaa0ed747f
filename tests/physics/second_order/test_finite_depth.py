"""Finite water depth: dispersion, linear modes and kernels against closed forms and limits.

References used here, none of them taken from the package's solvers:

* ``ω² = g k tanh kh`` (no current) and, for ``U = S z``, the bed solution
  ``ŵ = sinh k(z + h)`` in the surface condition ``ω² ŵ'(0) = (g k² − ω k S) ŵ(0)``,
  i.e. ``ω² + S ω tanh kh − g k tanh kh = 0``; both solved here with brentq.
* A curved profile on finite depth: the Rayleigh equation integrated from the
  bed (``ŵ = 0``, ``ŵ' = 1``) by scipy's DOP853 at rtol 1e-12, and the surface
  condition solved with brentq.
* The finite-depth Stokes coefficient ``(k/4) cosh kh (2 + cosh 2kh)/sinh³ kh``
  and the set-down under a narrow-band group from the radiation stress
  (Longuet-Higgins & Stewart 1962): ``η̄ = −S_xx/(ρ(gh − c_g²))`` with
  ``S_xx = ½ρ g a² (2 c_g/c − ½)``, i.e. ``A⁻₀ = −g (2 c_g/c − ½) / (2 (gh − c_g²))``.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from estuarywaves.physics import water_column as WC
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from references.finite_depth import (
    collocation_kernels,
    collocation_wavenumber,
    kernels_linear_shear,
    kernels_no_current,
    setdown_coefficient,
)

G1 = 1.0


def k_no_current(omega, h, g=G1):
    return np.array([brentq(lambda k, w=w: g * k * np.tanh(k * h) - w**2, 1e-12, 1e6,
                            xtol=1e-300, rtol=1e-15) for w in np.atleast_1d(omega)])


def k_linear_shear(omega, shear, h, g=G1):
    def f(k, w):
        t = np.tanh(k * h)
        return w**2 + shear * w * t - g * k * t

    return np.array([brentq(f, 1e-9, 1e4, args=(w,), xtol=1e-300, rtol=1e-15)
                     for w in np.atleast_1d(omega)])


def k_ivp(omega, profile, h, g=G1):
    """Independent dispersion: DOP853 from the bed, brentq on the surface condition."""

    def residual(k, w):
        def rhs(z, y):
            om_int = w - k * profile.U(z)
            return [y[1], (k**2 - k * profile.d2U(z) / om_int) * y[0]]

        sol = solve_ivp(rhs, (-h, 0.0), [0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-14)
        wv, dw = sol.y[:, -1]
        du0 = float(profile.dU(0.0))
        return (w**2 * dw - (g * k**2 - w * k * du0) * wv) / (w**2 * abs(dw) + g * k**2 * abs(wv))

    out = []
    for w in np.atleast_1d(omega):
        k0 = k_no_current([w], h, g)[0]
        out.append(brentq(residual, 0.5 * k0, 2.0 * k0, args=(w,), xtol=1e-15, rtol=1e-13))
    return np.array(out)


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1.0)


# ---------------------------------------------------------------- dispersion


@pytest.mark.parametrize("h", [0.05, 0.3, 1.0, 3.0, 10.0])
def test_no_current_dispersion(h):
    omega = np.linspace(0.2, 3.0, 15)
    k = D.wavenumber(omega, P.uniform(), G1, depth=h)
    assert np.max(rel(k, k_no_current(omega, h))) < 1e-13
    assert np.max(np.abs(omega**2 - G1 * k * np.tanh(k * h)) / omega**2) < 1e-14
    assert np.max(rel(D.no_current_wavenumber(omega, G1, h), k_no_current(omega, h))) < 1e-14


def test_dimensional_no_current():
    # 13 s swell on 20 m: the wavenumber from ω² = g k tanh kh
    omega = np.array([2 * np.pi / 13.0])
    k = D.wavenumber(omega, P.uniform(), 9.81, 20.0)
    assert rel(k, k_no_current(omega, 20.0, 9.81))[0] < 1e-13
    assert k[0] > 1.3 * omega[0] ** 2 / 9.81  # shoaling shortens the wave by > 30 % here


@pytest.mark.parametrize("shear", [-0.4, -0.15, 0.2, 0.5])
@pytest.mark.parametrize("h", [0.2, 1.0, 4.0])
def test_linear_shear_closed_form(shear, h):
    omega = np.linspace(max(0.3, -shear + 0.2), 3.0, 12)
    k = D.wavenumber(omega, P.linear(shear), G1, depth=h)
    assert np.max(rel(k, k_linear_shear(omega, shear, h))) < 1e-12


def test_shallow_water_limit():
    # kh → 0: ω/k → sqrt(gh), with c/sqrt(gh) = sqrt(tanh(kh)/kh) = 1 − (kh)²/6 + ...
    h = 1.0
    omega = np.array([1e-3, 3e-3, 1e-2, 3e-2])
    k = D.wavenumber(omega, P.uniform(), G1, depth=h)
    c = omega / k / np.sqrt(G1 * h)
    kh = k * h
    assert np.all(np.abs(c - 1.0) < kh**2 / 6 * 1.01)
    assert np.allclose(1.0 - c, kh**2 / 6, rtol=0.02)


@pytest.mark.parametrize("beta", [0.3, -0.3])
@pytest.mark.parametrize("h", [0.4, 1.5])
def test_curved_profile_against_independent_integrator(beta, h):
    p = P.exponential(2.5, beta)
    omega = np.array([0.8, 1.0, 1.6, 2.2]) if beta > 0 else np.array([0.8, 1.0, 1.6])
    k, err = D.wavenumber(omega, p, G1, depth=h, return_error=True)
    ref = k_ivp(omega, p, h)
    assert np.max(rel(k, ref)) < 1e-9
    assert np.all(np.abs(k - ref) <= err + 1e-12 * k)


def test_sampled_profile_on_finite_depth_converges():
    z = np.linspace(-12.0, -1.0, 23)
    u = 0.4 * np.exp(z / 4.0)
    prof = P.to_surface_frame(P.sampled(z, u))
    omega = 2 * np.pi / np.array([6.0, 9.0, 13.0])
    ref = k_ivp(omega, prof, 15.0, 9.81)
    k = D.wavenumber(omega, prof, 9.81, 15.0)
    assert np.max(rel(k, ref)) < 1e-8


@pytest.mark.parametrize("profile", [P.exponential(2.5, 0.3), P.exponential(2.5, -0.3)])
def test_deep_limit(profile):
    omega = np.array([0.7, 1.0, 1.5])
    kd = D.wavenumber(omega, profile, G1)
    # kh >= 12: tanh differs from 1 by 2e-11 and the bed is below z_u = ln(1e-17)/α
    h = 12.0 / kd.min()
    assert np.max(rel(D.wavenumber(omega, profile, G1, depth=h), kd)) < 1e-10
    # a shallower bed really changes k (the test can fail)
    assert rel(D.wavenumber(omega, profile, G1, depth=1.0 / kd.min()), kd)[0] > 0.1


def test_critical_layer_on_finite_depth():
    p = P.exponential(2.5, -0.3)
    with pytest.raises(CriticalLayerError):
        D.wavenumber([5.0], p, G1, depth=2.0)
    res = D.solve([5.0, 1.0], p, G1, depth=2.0)
    assert res.critical.tolist() == [True, False]
    assert -2.0 <= res.z_critical[0] < 0


def test_linear_modes_bed_condition():
    h = 0.7
    omega = np.array([0.9, 1.4])
    k = D.wavenumber(omega, P.exponential(2.5, 0.3), G1, depth=h)
    z = -h * (1 - np.linspace(0, 1, 4001)) ** 2
    m = D.linear_modes(omega, k, P.exponential(2.5, 0.3), z, depth=h)
    assert np.max(np.abs(m.phi[0])) < 1e-14  # ŵ(−h) = 0
    assert np.allclose(m.phi[-1], 1.0)
    flat = D.linear_modes(omega, D.wavenumber(omega, P.uniform(), G1, depth=h), P.uniform(),
                          z, depth=h)
    kk = flat.k
    assert np.allclose(flat.phi, np.sinh(kk * (z[:, None] + h)) / np.sinh(kk * h), atol=1e-14)
    with pytest.raises(ValueError, match="below the bed"):
        D.linear_modes(omega, k, P.uniform(), np.array([-1.0, 0.0]), depth=h)


@pytest.mark.parametrize("bad", [0.0, -3.0, np.nan, np.inf, "deep", [10.0]])
def test_bad_depth(bad):
    with pytest.raises(ValueError, match="depth"):
        D.wavenumber([1.0], P.uniform(), G1, depth=bad)


def test_bed_above_deepest_sample_is_refused():
    prof = P.to_surface_frame(P.sampled(np.linspace(-20, -2, 10), np.linspace(0.1, 0.5, 10)))
    with pytest.raises(ValueError, match="shallower than the deepest profile sample"):
        D.wavenumber([1.0], prof, 9.81, depth=15.0)
    with pytest.raises(ValueError, match="shallower than the deepest profile sample"):
        S.kernels(np.array([1.0]), prof, 9.81, 15.0)
    assert np.isfinite(D.wavenumber([1.0], prof, 9.81, depth=20.0)).all()


def test_water_column_helpers():
    col = WC.water_column(P.uniform(), 2.0)
    k = np.array([1e-9, 1e-3, 0.5, 3.0, 400.0])
    assert np.allclose(col.admittance(k), [0.5, 1e-3 / np.tanh(2e-3), 0.5 / np.tanh(1.0),
                                           3.0 / np.tanh(6.0), 400.0], rtol=1e-14)
    phi, dphi = col.flat_modes(k[2:, None].T, np.array([[-2.0], [-1.0], [0.0]]))
    kk = k[2:]
    assert np.allclose(phi[1], np.sinh(kk) / np.sinh(2 * kk), rtol=1e-13)
    assert np.allclose(dphi[2], kk / np.tanh(2 * kk), rtol=1e-13)
    assert np.all(phi[0] == 0.0)
    deep = WC.water_column(P.uniform())
    assert deep.is_deep and deep.bed == -np.inf


# ---------------------------------------------------------------- kernels


def stokes_fd(k, h):
    return k / 4 * np.cosh(k * h) * (2 + np.cosh(2 * k * h)) / np.sinh(k * h) ** 3


@pytest.mark.parametrize("h", [0.3, 0.8, 2.0, 6.0])
def test_finite_depth_stokes_no_current(h):
    om = np.linspace(0.7, 2.0, 9)
    ap, am, info = S.kernels(om, P.uniform(), G1, h, return_info=True)
    assert np.max(rel(np.diag(ap), stokes_fd(info.k, h))) < 1e-12
    assert np.allclose(ap, ap.T) and np.allclose(am, am.T)
    assert np.all(np.diag(am) == 0)


@pytest.mark.parametrize("h", [0.5, 1.0, 2.0])
def test_setdown_no_current(h):
    w = 1.0
    k = k_no_current([w], h)[0]
    c = w / k
    cg = 0.5 * c * (1 + 2 * k * h / np.sinh(2 * k * h))
    expected = -G1 * (2 * cg / c - 0.5) / (2 * (G1 * h - cg**2))
    assert abs(S.setdown_coefficient(w, P.uniform(), G1, h) / expected - 1) < 1e-8
    # the near-diagonal A⁻ tends to it as δ², δ = (ω_i − ω_j)/2: smooth across the diagonal
    dev = []
    for d in (4e-3, 2e-3):
        _, am = S.kernels(w * np.array([1 - d, 1 + d]), P.uniform(), G1, h)
        dev.append(am[0, 1] - expected)
    assert 3.9 < dev[0] / dev[1] < 4.1


def test_setdown_deep_water_vanishes():
    assert abs(S.setdown_coefficient(1.0, P.uniform(), G1)) < 1e-3


@pytest.mark.parametrize("profile", [P.exponential(2.5, 0.3), P.exponential(2.5, -0.3)])
def test_kernels_deep_limit(profile):
    om = np.linspace(0.7, 1.8, 10)
    apd, amd, info = S.kernels(om, profile, G1, return_info=True)
    # the smallest difference wavenumber sets the depth where the bed stops mattering
    kmin = np.min(np.diff(info.k))
    h = 12.0 / kmin
    ap, am = S.kernels(om, profile, G1, h)
    scale = np.max(np.abs(apd))
    assert np.max(np.abs(ap - apd)) < 1e-8 * scale
    assert np.max(np.abs(am - amd)) < 1e-8 * scale
    ap1, am1 = S.kernels(om, profile, G1, 1.0)
    assert np.max(np.abs(am1 - amd)) > 1e-2 * scale


def sampled_exponential():
    z = np.linspace(-9.0, -0.5, 35)
    return P.to_surface_frame(P.sampled(z, 0.35 * np.exp(z / 3.0)))


@pytest.mark.parametrize("case", ["exponential", "sampled"])
def test_kernels_two_discretisations_finite_depth(case):
    if case == "exponential":
        prof, om, h, g = P.exponential(2.5, 0.3), np.linspace(0.6, 2.2, 10), 1.2, G1
    else:
        prof, om, h, g = sampled_exponential(), 2 * np.pi / np.linspace(14.0, 4.0, 10), 12.0, 9.81
    ap, am, info = S.kernels(om, prof, g, h, return_info=True)
    rp, rm = S.kernels(om, prof, g, h, n_steps=1024)
    scale = np.max(np.abs(rp))
    assert np.max(np.abs(ap - rp)) < 1e-6 * scale
    assert np.max(np.abs(am - rm)) < 1e-6 * scale
    # the Richardson estimate bounds the difference
    assert np.all(np.abs(ap - rp) <= info.error_plus + 1e-12 * scale)
    assert np.all(np.abs(am - rm) <= info.error_minus + 1e-12 * scale)
    # and the bed matters for these waves
    dp, _ = S.kernels(om, prof, g)
    assert np.max(np.abs(dp - ap)) > 1e-2 * scale


def test_opposing_shear_raises_stokes_coefficient_on_finite_depth():
    h = 1.0
    a0 = S.narrowband_coefficient(1.0, P.uniform(), G1, h)
    assert S.narrowband_coefficient(1.0, P.exponential(2.5, 0.3), G1, h) > a0
    assert S.narrowband_coefficient(1.0, P.exponential(2.5, -0.3), G1, h) < a0


def test_long_wave_resonance_detected_and_omitted():
    # kh ≈ 0.1-0.2: difference components travel at nearly sqrt(gh)
    h = 1.0
    om = np.linspace(0.08, 0.2, 8)
    with pytest.warns(CriticalLayerWarning, match="resonance"):
        ap, am, info = S.kernels(om, P.uniform(), G1, h, return_info=True)
    assert info.n_resonant > 0
    assert np.all(am[info.resonant_minus] == 0.0)
    # this shallow, sum components are near-resonant too (the Ursell regime)
    assert np.all(ap[info.resonant_plus] == 0.0)
    # the flag is the free-wave residual: near 1 - (W/K)/sqrt(gh) small
    i, j = np.argwhere(info.resonant_minus)[0]
    K = abs(info.k[i] - info.k[j])
    W = abs(om[i] - om[j])
    assert W / K / np.sqrt(G1 * h) > 0.9
    with pytest.raises(CriticalLayerError, match="resonance"):
        S.kernels(om, P.uniform(), G1, h, on_critical="raise")
    share = S.critical_energy_fraction(info, np.ones(om.size))
    assert share["resonant_pairs"] == info.n_resonant
    assert 0 < share["resonant_difference"] <= 1


def test_intermediate_depth_has_no_resonance():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _, _, info = S.kernels(np.linspace(0.6, 2.0, 12), P.uniform(), G1, 1.0,
                               return_info=True)
    assert info.n_resonant == 0


# ------------------------------------------- kernels against independent references
# tests/finite_depth_reference.py: the potential-route closed forms (no current:
# Sharma & Dean 1981 in this convention; linear shear) and a Chebyshev
# collocation of the rotational problem with its own wavenumbers.


@pytest.mark.parametrize("h", [0.4, 1.0, 3.0])
def test_kernels_no_current_against_sharma_dean(h):
    om = np.linspace(0.6, 2.4, 12)
    ap, am = S.kernels(om, P.uniform(), G1, h)
    rp, rm = kernels_no_current(om, h, G1)
    scale = np.max(np.abs(rp))
    assert np.max(np.abs(ap - rp)) < 1e-12 * scale
    assert np.max(np.abs(am - rm)) < 1e-12 * scale


@pytest.mark.parametrize("shear", [-0.3, 0.25])
@pytest.mark.parametrize("h", [0.5, 2.0])
def test_kernels_linear_shear_against_potential_route(shear, h):
    om = np.linspace(0.7, 2.2, 10)
    ap, am = S.kernels(om, P.linear(shear), G1, h)
    rp, rm = kernels_linear_shear(om, shear, h, G1)
    scale = np.max(np.abs(rp))
    assert np.max(np.abs(ap - rp)) < 1e-11 * scale
    assert np.max(np.abs(am - rm)) < 1e-11 * scale
    a0 = S.setdown_coefficient(1.0, P.linear(shear), G1, h)
    assert abs(a0 / setdown_coefficient(1.0, h, G1, shear=shear) - 1) < 1e-7


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_kernels_curved_against_collocation(beta):
    h = 1.0
    prof = P.exponential(2.5, beta)
    om = np.linspace(0.7, 1.9, 8)
    k_ref = collocation_wavenumber(om, prof, h, G1, n=64)
    assert np.max(rel(D.wavenumber(om, prof, G1, h), k_ref)) < 1e-10
    ap, am = S.kernels(om, prof, G1, h)
    rp, rm = collocation_kernels(om, prof, h, G1, n=64, k=k_ref)
    scale = np.max(np.abs(rp))
    assert np.max(np.abs(ap - rp)) < 1e-8 * scale
    assert np.max(np.abs(am - rm)) < 1e-8 * scale


def test_resonance_flags_match_the_shear_free_diagnostic():
    from estuarywaves import theory

    h = 1.0
    om = np.linspace(0.08, 0.6, 14)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        _, _, info = S.kernels(om, P.uniform(), G1, h, return_info=True)
    i, j = np.triu_indices(om.size, 1)
    diag = theory.long_wave_resonance(info.k[j] - info.k[i], om[j] - om[i], h, G1)
    assert 0 < diag.near_resonance.sum() < i.size
    # near the diagonal (|W| <= ω_i) the kernels' residual is the diagnostic's; for a
    # long-short pair it is the mismatch in units of the lower frequency, larger by |W|/ω_i
    near = (om[j] - om[i]) <= om[i]
    assert near.sum() > 10
    assert np.array_equal(diag.near_resonance[near], info.resonant_minus[i, j][near])
    assert not np.any(info.resonant_minus[i, j][~near] & ~diag.near_resonance[~near])


class _GuardedProfile(P.Profile):
    """An exponential profile that fails if evaluated below a level."""

    def __init__(self, floor):
        self.base_profile = P.exponential(0.5, 0.3)
        self.floor = floor

    def _check(self, z):
        z = np.asarray(z, dtype=float)
        if np.any(z < self.floor * (1 + 1e-12)):
            raise AssertionError(f"profile evaluated at z = {z.min():g}, below the bed")
        return z

    def U(self, z):  # noqa: N802
        return self.base_profile.U(self._check(z))

    def dU(self, z):  # noqa: N802
        return self.base_profile.dU(self._check(z))

    def d2U(self, z):  # noqa: N802
        return self.base_profile.d2U(self._check(z))


def test_solvers_never_look_below_the_bed():
    # the surface-frame check samples the profile over its own range: give it one
    h = 3.0
    prof = _GuardedProfile(-h)
    prof.z_min = -h
    om = np.linspace(0.8, 1.6, 5)
    k = D.wavenumber(om, prof, G1, depth=h)
    assert np.all(np.isfinite(k))
    ap, am = S.kernels(om, prof, G1, h)
    assert np.all(np.isfinite(ap)) and np.all(np.isfinite(am))


def test_sampled_profile_continued_to_the_bed():
    # ADCP bins from 2 m to 14 m on a 20 m column: the profile between the deepest
    # bin and the bed is the profile's own bounded continuation, cut by the bed
    z = -np.linspace(14.0, 2.0, 13)
    u = 0.5 * np.exp(z / 5.0)
    prof = P.to_surface_frame(P.sampled(z, u))
    zz = np.linspace(-20.0, -14.0, 61)
    span = np.ptp(prof.U(z))
    assert np.all(np.abs(prof.U(zz) - prof.U(-14.0)) <= span)
    # short waves do not feel the last metres, long waves do
    short, long_ = 2 * np.pi / 4.0, 2 * np.pi / 14.0
    k20 = D.wavenumber([short, long_], prof, 9.81, depth=20.0)
    k25 = D.wavenumber([short, long_], prof, 9.81, depth=25.0)
    assert abs(k25[0] / k20[0] - 1) < 1e-4
    assert abs(k25[1] / k20[1] - 1) > 0.02


def test_narrowband_coefficients_undefined_at_resonance():
    # kh ≈ 0.1: the sum and difference components of the mean wave are near-resonant;
    # the coefficients are NaN (never the zero of an omitted kernel entry)
    with pytest.warns(CriticalLayerWarning):
        a, a0 = S.narrowband_coefficients(0.1, P.uniform(), G1, 1.0)
    assert np.isnan(a) and np.isnan(a0)
    with pytest.warns(CriticalLayerWarning):
        assert np.isnan(S.stokes_coefficient(np.array([0.1]), P.uniform(), G1, 1.0)[0])
    a, a0 = S.narrowband_coefficients(1.0, P.uniform(), G1, 1.0)
    assert np.isfinite(a) and np.isfinite(a0)


# ------------------------------------------------------------ weak shear on finite depth


@pytest.mark.parametrize("h", [0.5, 2.0])
def test_weak_shear_linear_profile_is_first_order_exact(h):
    # U = S z: c = c₀ − S tanh(kh)/(2k) + O(S²), from ω² + Sω tanh kh − gk tanh kh = 0
    k = np.array([0.3, 1.0, 3.0])
    s = 1e-4
    c0 = np.sqrt(G1 * np.tanh(k * h) / k)
    delta = P.weak_shear_delta(k, P.linear(s), G1, depth=h)
    assert np.allclose(c0 * delta, s * np.tanh(k * h) / (2 * k), rtol=1e-12)


@pytest.mark.parametrize("h", [0.6, 2.0])
def test_weak_shear_estimate_converges_at_second_order(h):
    omega = np.array([0.8, 1.2, 1.8])
    k0 = D.no_current_wavenumber(omega, G1, h)
    errs = []
    for beta in (0.04, 0.02, 0.01):
        p = P.exponential(2.5, beta)
        est = k0 * (1 + P.weak_shear_delta_omega(omega, p, G1, depth=h))
        errs.append(np.max(np.abs(est / D.wavenumber(omega, p, G1, depth=h) - 1)))
    slopes = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(slopes - 2) < 0.1)
    # the deep-water formula is first-order wrong on this depth
    deep = k0 * (1 + P.weak_shear_delta_omega(omega, P.exponential(2.5, 0.01), G1))
    exact = D.wavenumber(omega, P.exponential(2.5, 0.01), G1, depth=h)
    assert np.max(np.abs(deep / exact - 1)) > 5 * errs[-1]


def test_weak_shear_deep_limit():
    k = np.array([0.5, 1.0, 2.0])
    p = P.exponential(2.5, 0.3)
    assert np.allclose(P.weak_shear_delta(k, p, G1, depth=40.0), P.weak_shear_delta(k, p, G1),
                       rtol=1e-13, atol=0)
