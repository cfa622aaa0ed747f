"""Linear dispersion on sheared currents: closed forms, convergence, critical layers, modes."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.physics.dispersion import CriticalLayerError
from support.finite_depth_dispersion import k_no_current

G1 = 1.0
OMEGA = np.linspace(0.3, 3.0, 28)


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1.0)


# --- closed forms ------------------------------------------------------------------------


@pytest.mark.parametrize("g", [1.0, 9.81])
def test_no_current_is_deep_water_dispersion(g: float) -> None:
    omega = np.geomspace(0.05, 20.0, 60)
    k = D.wavenumber(omega, P.uniform(), g=g)
    assert np.max(rel(k, omega**2 / g)) < 1e-10


@pytest.mark.parametrize("shear", [-0.5, -0.35, -0.1, 0.1, 0.25, 0.5])
def test_linear_shear_closed_form(shear: float) -> None:
    # ω² + Sω − gk = 0, for every ω with a wave along +x (ω > −S when S < 0)
    lo = max(0.05, -shear + 1e-3)
    omega = np.concatenate([lo + np.geomspace(1e-6, 1e-2, 5), np.linspace(lo, 4.0, 40)])
    omega = omega[omega > -shear]
    k = D.wavenumber(omega, P.linear(shear), g=G1)
    assert np.max(rel(k, omega**2 + shear * omega)) < 1e-10


def test_linear_shear_dimensional() -> None:
    omega = np.linspace(0.4, 3.0, 30)
    k = D.wavenumber(omega, P.linear(0.12), g=9.81)
    assert np.max(rel(k, (omega**2 + 0.12 * omega) / 9.81)) < 1e-10


@pytest.mark.parametrize("shear", [-0.5, -0.2])
def test_following_linear_shear_below_cutoff_raises(shear: float) -> None:
    for omega in (-shear, -shear * 0.999, -shear * 0.3):
        with pytest.raises(ValueError, match=r"no wave travelling along \+x") as info:
            D.wavenumber([1.0, omega], P.linear(shear), g=G1)
        assert f"{-shear:g}" in str(info.value)  # names the cut-off |U'(0)|
        assert not isinstance(info.value, D.CriticalLayerError)
    res = D.solve([-shear * 0.5, 1.0], P.linear(shear), g=G1)
    assert np.isnan(res.k[0]) and not res.converged[0] and not res.critical[0]
    assert np.isfinite(res.k[1])


def test_wavenumber_keeps_shape() -> None:
    omega = np.linspace(0.5, 2.0, 12).reshape(3, 4)
    k, err = D.wavenumber(omega, P.exponential(2.5, 0.3), g=G1, return_error=True)
    assert k.shape == (3, 4) and err.shape == (3, 4)
    k0 = D.wavenumber(1.3, P.exponential(2.5, 0.3), g=G1)
    assert np.ndim(k0) == 0
    assert np.isclose(k0, D.wavenumber([1.3], P.exponential(2.5, 0.3), g=G1)[0], rtol=1e-14)


# --- weak shear --------------------------------------------------------------------------


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_weak_shear_error_shrinks_like_delta_squared(sign: float) -> None:
    omega = np.array([0.8, 1.0, 1.5])
    betas = sign * 0.3 * 2.0 ** -np.arange(2, 7)
    errs, deltas = [], []
    for beta in betas:
        p = P.exponential(2.5, beta)
        k = D.wavenumber(omega, p, g=G1)
        d = P.weak_shear_delta_omega(omega, p, g=G1)
        errs.append(rel(k, omega**2 * (1 + d)))
        deltas.append(np.abs(d))
    errs, deltas = np.array(errs), np.array(deltas)
    for j in range(omega.size):
        slope = np.polyfit(np.log(deltas[:, j]), np.log(errs[:, j]), 1)[0]
        assert 1.9 <= slope <= 2.1, slope
    # and the first-order correction is right: the error is far below δ itself
    assert np.all(errs[-1] < 0.1 * deltas[-1])


# --- convergence and accuracy ------------------------------------------------------------


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_grid_convergence_is_fourth_order_and_error_estimate_bounds(beta: float) -> None:
    p = P.exponential(2.5, beta)
    ref = D.solve(OMEGA, p, g=G1, n_steps=3200).k
    ns = np.array([32, 64, 128, 256])
    errs = []
    for n in ns:
        res = D.solve(OMEGA, p, g=G1, n_steps=int(n))
        true = np.abs(res.k - ref)
        assert np.all(res.error >= true), (n, np.max(true / res.error))
        # the estimate is not wildly pessimistic either
        assert np.all(res.error <= 10 * true + 1e-15)
        errs.append(np.max(true / ref))
    slope = -np.polyfit(np.log(ns), np.log(errs), 1)[0]
    assert 3.7 <= slope <= 4.3, slope


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_default_accuracy_on_smooth_profile(beta: float) -> None:
    p = P.exponential(2.5, beta)
    k, err = D.wavenumber(OMEGA, p, g=G1, return_error=True)
    ref = D.solve(OMEGA, p, g=G1, n_steps=3200).k
    assert np.max(rel(k, ref)) < 1e-8
    assert np.max(err / k) < 1e-8


def test_sign_convention_opposing_shorter_following_longer() -> None:
    omega = np.array([1.0])
    k_opp = D.wavenumber(omega, P.exponential(2.5, 0.3), g=G1)[0]
    k_fol = D.wavenumber(omega, P.exponential(2.5, -0.3), g=G1)[0]
    assert k_opp > 1.0 * (1 + 0.05) and k_fol < 1.0 * (1 - 0.05)
    assert D.wavenumber(omega, P.linear(0.3), g=G1)[0] > 1.0
    assert D.wavenumber(omega, P.linear(-0.3), g=G1)[0] < 1.0


def test_dimensional_equals_rescaled_nondimensional() -> None:
    g, omega_p = 9.81, 2 * np.pi / 8.0
    length, time = g / omega_p**2, 1.0 / omega_p
    omega_nd = np.linspace(0.5, 3.0, 20)
    for alpha, beta in [(2.5, 0.3), (2.5, -0.3)]:
        dim = P.exponential(alpha / length, beta * length / time)
        k_dim = D.wavenumber(omega_nd * omega_p, dim, g=g)
        k_nd = D.wavenumber(omega_nd, P.exponential(alpha, beta), g=G1)
        assert np.max(rel(k_dim * length, k_nd)) < 1e-10
    k_lin = D.wavenumber(omega_nd * omega_p, P.linear(0.4 / time), g=g)
    assert np.max(rel(k_lin * length, omega_nd**2 + 0.4 * omega_nd)) < 1e-10


# --- sampled profiles --------------------------------------------------------------------


def test_sampled_exponential_reproduces_analytic_k() -> None:
    p = P.exponential(2.5, 0.3)
    z = np.arange(0.0, -8.0 - 1e-9, -0.05)
    s = P.sampled(z, p.U(z))
    omega = np.linspace(0.5, 3.0, 40)
    assert np.max(rel(D.wavenumber(omega, s, g=G1), D.wavenumber(omega, p, g=G1))) < 1e-4


def test_sampled_polynomial_of_linear_data_gives_linear_dispersion() -> None:
    # polynomial fit of U = S z down to z = -40: U'' = 0 to round-off, the taper below is
    # too deep to matter for k >= 0.7, so k = ω² + Sω
    z = np.linspace(-40.0, -1.0, 79)
    s = P.sampled(z, 0.2 * z, method="polynomial", degree=7)
    omega = np.linspace(1.0, 3.0, 15)
    assert np.max(rel(D.wavenumber(omega, s, g=G1), omega**2 + 0.2 * omega)) < 1e-8


def test_sampled_polynomial_of_curved_profile() -> None:
    # U = 0.3 z / (1 - 0.4 z)-like curved shear fitted by the paper's degree-7 polynomial;
    # the polynomial and the spline of the same samples describe the same current
    z = np.linspace(-6.0, -1.0, 26)
    u = 0.15 * np.expm1(0.6 * z)
    poly = P.sampled(z, u, method="polynomial", degree=7, surface_frame=True)
    spl = P.sampled(z, u, surface_frame=True)
    omega = np.linspace(0.8, 3.0, 12)
    k_poly = D.wavenumber(omega, poly, g=G1)
    k_spl = D.wavenumber(omega, spl, g=G1)
    k_exp = D.wavenumber(omega, P.exponential(0.6, 0.15), g=G1)
    assert np.max(rel(k_poly, k_spl)) < 1e-4
    assert np.max(rel(k_poly, k_exp)) < 2e-3  # differs only by the tail below z = -6
    assert np.all(k_poly > omega**2)  # opposing shear


def test_sampled_profile_with_shear_at_its_deepest_sample_converges() -> None:
    # U' = 0.017 at the deepest sample: the taper below it matters for long waves, and
    # a derivative jump there would spoil both the convergence and the error estimate
    # (a wide tolerance keeps the requested taper length; the bounded default is tested below)
    z = np.linspace(-6.0, 0.0, 25)
    s = P.sampled(z, 0.3 * np.expm1(0.25 * z), overshoot=1.0)
    assert s.taper == 0.25
    omega = np.array([0.3, 0.5, 1.0])
    ref = D.solve(omega, s, g=G1, n_steps=3200).k
    errs = []
    for n in (200, 400, 800):
        res = D.solve(omega, s, g=G1, n_steps=n)
        true = np.abs(res.k - ref)
        assert np.all(res.error >= true - 1e-13 * ref)
        errs.append(true[0] / ref[0])
    assert errs[2] < errs[1] < errs[0]
    assert errs[0] / errs[2] > 2.0**3  # at least third order between 200 and 800 steps
    assert np.max(rel(D.solve(omega, s, g=G1).k, ref)) < 1e-7


def test_sparse_shape_preserving_profile_converges() -> None:
    # six samples, flat from -4 down: the default fit is limited near the step and its tail
    # is shortened to stay bounded; k(ω) still converges and the error estimate bounds it
    z = np.array([0.0, -0.5, -1.0, -4.0, -8.0, -8.5])
    u = np.array([0.0, 0.0, 0.0, -0.3, -0.3, -0.3])
    s = P.sampled(z, u)
    assert s.report.limited_nodes > 0
    omega = np.array([0.3, 0.5, 1.0])
    ref = D.solve(omega, s, g=G1, n_steps=3200).k
    errs = []
    for n in (200, 400, 800):
        res = D.solve(omega, s, g=G1, n_steps=n)
        true = np.abs(res.k - ref)
        assert np.all(res.error >= true - 1e-13 * ref)
        errs.append(np.max(true / ref))
    assert errs[2] < errs[1] < errs[0]
    assert errs[0] < 1e-5


# --- bad input ---------------------------------------------------------------------------


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, np.inf])
def test_rejects_non_positive_or_non_finite_omega(bad: float) -> None:
    with pytest.raises(ValueError, match="omega must be finite and > 0"):
        D.wavenumber([1.0, bad], P.exponential(2.5, 0.3), g=G1)


def test_rejects_empty_omega() -> None:
    with pytest.raises(ValueError, match="omega is empty"):
        D.wavenumber([], P.uniform())


def test_rejects_profile_not_in_surface_frame() -> None:
    shifted = P.ShiftedProfile(P.exponential(2.5, 0.3), 0.5)
    with pytest.raises(ValueError, match=r"not in the surface frame: U\(0\) = 0\.5"):
        D.wavenumber([1.0], shifted, g=G1)
    z = np.linspace(-8.0, -1.0, 20)
    with pytest.raises(ValueError, match="not in the surface frame"):
        D.wavenumber([1.0], P.sampled(z, 0.3 + 0.1 * z), g=G1)
    D.wavenumber([1.0], P.to_surface_frame(shifted), g=G1)


def test_rejects_bad_options() -> None:
    with pytest.raises(ValueError, match="n_steps must be an even integer >= 16"):
        D.solve([1.0], P.uniform(), n_steps=15)
    with pytest.raises(ValueError, match="on_critical must be"):
        D.wavenumber([1.0], P.uniform(), on_critical="ignore")
    with pytest.raises(TypeError, match=r"profile must provide U\(z\)"):
        D.wavenumber([1.0], object())  # type: ignore[arg-type]


# --- critical layers ---------------------------------------------------------------------


def test_critical_layer_raises() -> None:
    p = P.exponential(2.5, -0.3)
    with pytest.raises(D.CriticalLayerError, match=r"critical layer.*ω = \[5\.0\]"):
        D.wavenumber([1.0, 5.0], p, g=G1)


def test_critical_layer_nan_option_warns() -> None:
    p = P.exponential(2.5, -0.3)
    with pytest.warns(D.CriticalLayerWarning, match="k set to NaN"):
        k = D.wavenumber([1.0, 5.0], p, g=G1, on_critical="nan")
    assert np.isfinite(k[0]) and np.isnan(k[1])
    res = D.solve([1.0, 5.0], p, g=G1)
    assert res.critical.tolist() == [False, True]
    # the reported level is where ω = kU(z): U(z_c) is the phase speed of the would-be root
    zc = res.z_critical[1]
    assert -2.0 < zc < 0.0
    assert np.isnan(res.z_critical[0])


def test_critical_layer_onset_follows_deep_current() -> None:
    # U → -β = 0.3 at depth: a critical level appears once the phase speed ω/k drops below it
    p = P.exponential(2.5, -0.3)
    omega = np.linspace(1.0, 8.0, 50)
    res = D.solve(omega, p, g=G1)
    assert res.critical.any() and not res.critical.all()
    first = np.argmax(res.critical)
    assert np.all(res.critical[first:])
    k_guess = D.solve(omega[:first], p, g=G1).k
    assert np.all(omega[:first] / k_guess > 0.3 - 0.02)


def test_linear_profile_never_reports_critical_layer() -> None:
    # U = S z reaches any speed at depth, but U'' = 0: no singular term
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        k = D.wavenumber(np.linspace(1.0, 10.0, 10), P.linear(0.5), g=G1)
    assert np.all(np.isfinite(k))


# --- eigenfunctions ----------------------------------------------------------------------


def _grid(k: np.ndarray, n: int) -> np.ndarray:
    """One uniform grid per wavenumber, 20 e-folding lengths deep, shape (n, m)."""
    return np.linspace(-20.0 / k, 0.0, n)


@pytest.mark.parametrize("shear", [0.0, 0.4, -0.3])
def test_modes_linear_shear_are_exponential(shear: float) -> None:
    omega = np.array([0.9, 1.4, 2.0])
    k = D.wavenumber(omega, P.linear(shear), g=G1)
    z = _grid(k, 4001)
    m = D.linear_modes(omega, k, P.linear(shear), z)
    np.testing.assert_allclose(m.phi, np.exp(k * z), rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(m.dphi, k * np.exp(k * z), rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(m.w_hat[-1], -1j * omega, rtol=1e-12)
    np.testing.assert_allclose(m.p_hat[-1], G1, rtol=1e-10)  # dynamic condition, unit ζ̂
    np.testing.assert_allclose(m.u_hat[-1], omega, rtol=1e-10)  # ωφ'/k = ω for e^{kz}


def test_modes_dimensional_surface_pressure_is_g() -> None:
    omega = np.array([0.6, 1.2])
    prof = P.linear(0.1)
    k = D.wavenumber(omega, prof, g=9.81)
    z = np.linspace(-20.0 / k.min(), 0.0, 4001)
    m = D.linear_modes(omega, k, prof, z)
    np.testing.assert_allclose(m.p_hat[-1], 9.81, rtol=1e-10)


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_modes_exponential_satisfy_rayleigh_and_surface_condition(beta: float) -> None:
    p = P.exponential(2.5, beta)
    omega = np.array([0.8, 1.0, 2.0])
    k = D.wavenumber(omega, p, g=G1)
    z = _grid(k, 8001)
    m = D.linear_modes(omega, k, p, z)
    assert np.allclose(m.phi[-1], 1.0)
    # fourth-order finite-difference residual of (kU − ω)(φ'' − k²φ) − kU''φ,
    # relative to the size of its terms
    h = z[1] - z[0]
    phi = m.phi
    d2 = (-phi[4:] + 16 * phi[3:-1] - 30 * phi[2:-2] + 16 * phi[1:-3] - phi[:-4]) / (12 * h**2)
    mid = phi[2:-2]
    U, d2U = p.U(z)[2:-2], p.d2U(z)[2:-2]
    res = (k * U - omega) * (d2 - k**2 * mid) - k * d2U * mid
    scale = np.abs(omega) * k**2 * np.max(np.abs(phi), axis=0)
    assert np.max(np.abs(res) / scale) < 1e-7
    # the stored derivative agrees with a difference of φ
    fd1 = (-phi[4:] + 8 * phi[3:-1] - 8 * phi[1:-3] + phi[:-4]) / (12 * h)
    assert np.max(np.abs(fd1 - m.dphi[2:-2]) / k) < 1e-7
    # surface condition: ω² φ'(0) = g k² − ω k U'(0)
    dU0 = float(p.dU(0.0))
    np.testing.assert_allclose(omega**2 * m.dphi[-1], G1 * k**2 - omega * k * dU0, rtol=1e-7)
    # unit elevation: dynamic condition p̂(0) = g ζ̂ and kinematic ŵ(0) = −iω ζ̂
    np.testing.assert_allclose(m.p_hat[-1], G1, rtol=1e-7)
    np.testing.assert_allclose(m.w_hat[-1], -1j * omega, rtol=1e-12)
    # the mode decays and has no node (the neutral Rayleigh mode is single-signed)
    assert np.all(phi > 0) and np.all(phi[0] < 1e-8)


def test_modes_on_solver_style_geometric_grid() -> None:
    p = P.exponential(2.5, 0.3)
    omega = np.array([1.0])
    k = D.wavenumber(omega, p, g=G1)
    t = np.linspace(1.0, 0.0, 801)
    zb = -20.0 / k[0]
    z = zb * np.expm1(np.log1p(abs(zb) / 0.4) * t) / np.expm1(np.log1p(abs(zb) / 0.4))
    z[-1] = 0.0
    m = D.linear_modes(omega, k, p, z)
    np.testing.assert_allclose(m.p_hat[-1], 1.0, rtol=1e-8)


def test_modes_reject_bad_grid() -> None:
    with pytest.raises(ValueError, match="increase strictly and end at 0"):
        D.linear_modes([1.0], [1.0], P.uniform(), np.array([-1.0, -2.0, 0.0]))
    with pytest.raises(ValueError, match="increase strictly and end at 0"):
        D.linear_modes([1.0], [1.0], P.uniform(), np.array([-2.0, -1.0]))
    with pytest.raises(ValueError, match="must match"):
        D.linear_modes([1.0, 2.0], [1.0], P.uniform(), np.array([-2.0, -1.0, 0.0]))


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
