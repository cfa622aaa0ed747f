"""Second-order kernels A± against closed forms, limits and an independent solver."""

import warnings

import numpy as np
import pytest
from scipy import optimize

from estuarywaves.physics import dispersion, profiles, second_order
from estuarywaves.physics import profiles as P
from estuarywaves.physics import second_order as S
from estuarywaves.physics.dispersion import CriticalLayerError, CriticalLayerWarning
from estuarywaves.physics.profiles import exponential, linear, uniform
from estuarywaves.physics.second_order import kernels
from estuarywaves.seas import random_sea, spectra
from references.finite_depth import (
    kernels_linear_shear,
    kernels_no_current,
    setdown_coefficient,
)
from references.linear_shear import potential_flow_kernels
from support.finite_depth_dispersion import G1, rel
from support.gravity import G

# ---------------------------------------------------------------- references


def _cheb(n, z_b):
    """Chebyshev points on [z_b, 0] (ascending) and the differentiation matrix."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.hstack([2.0, np.ones(n - 1), 2.0]) * (-1.0) ** np.arange(n + 1)
    X = np.tile(x, (n + 1, 1)).T
    dX = X - X.T
    Dm = np.outer(c, 1.0 / c) / (dX + np.eye(n + 1))
    Dm -= np.diag(Dm.sum(axis=1))
    # map x ∈ [-1, 1] -> z = z_b (1 - x)/2 ; reverse to ascending z
    z = 0.5 * z_b * (1.0 - x)
    Dz = Dm * (-2.0 / z_b)
    order = np.argsort(z)
    return z[order], Dz[np.ix_(order, order)]


def _root_by_scan(resid, k0):
    """Root of ``resid`` near the shear-free ``k0`` by secant steps, checked for a sign change."""
    k = optimize.newton(resid, k0, x1=1.05 * k0, tol=1e-13 * k0, maxiter=50)
    assert np.sign(resid(k * (1 - 1e-7))) != np.sign(resid(k * (1 + 1e-7))), "not a simple root"
    return k


def _collocation_mode(k, om, profile, z, Dz):
    """Rayleigh mode φ (∝ ŵ) with φ(0) = 1 and φ' = kφ at the truncated bottom, by collocation."""
    D2 = Dz @ Dz
    U, d2U = profile.U(z), profile.d2U(z)
    nz = z.size
    M = D2 - np.diag(k**2 + k * d2U / (k * U - om))
    rhs = np.zeros(nz)
    M[-1] = 0.0
    M[-1, -1] = 1.0
    rhs[-1] = 1.0
    M[0] = Dz[0] - k * np.eye(nz)[0]
    return np.linalg.solve(M, rhs)


def collocation_wavenumber(omega, profile, g, n=260, z_b=-12.0):
    """k(ω) from the collocated Rayleigh mode and the surface condition, not from the package.

    Root in k of ``ω² φ'(0) − (g k² − ω k U'(0)) φ(0) = 0``.
    """
    z, Dz = _cheb(n, z_b)
    du0 = float(profile.dU(np.array(0.0)))
    out = []
    for om in np.atleast_1d(np.asarray(omega, float)):

        def resid(k, om=om):
            phi = _collocation_mode(k, om, profile, z, Dz)
            return om**2 * (Dz[-1] @ phi) - (g * k**2 - om * k * du0) * phi[-1]

        out.append(_root_by_scan(resid, om**2 / g))
    return np.array(out)


def collocation_kernels(omega, profile, g, n=260, z_b=-12.0):
    """Independent discretisation: Chebyshev collocation in the w-form.

    Linear modes: Rayleigh equation by collocation (given k).  Second order:
    ``Ω₂(w'' − K²w) + KU''w = K R`` with the forcing in its original,
    non-divergence form ``R = −(u q_x + w q_z)^`` (``q_z`` by spectral
    differentiation), complex products formed directly, and the surface
    condition ``W²ŵ' − (gK² − WKU'₀)ŵ = gK²C_k − WKN_x + iK²WC_d``.
    """
    om = np.asarray(omega, float)
    k = collocation_wavenumber(om, profile, g, n, z_b)
    z, Dz = _cheb(n, z_b)
    D2 = Dz @ Dz
    U, d2U = profile.U(z), profile.d2U(z)
    du0 = float(profile.dU(np.array(0.0)))
    nz = z.size
    phi = np.empty((nz, om.size))
    for j in range(om.size):
        phi[:, j] = _collocation_mode(k[j], om[j], profile, z, Dz)
    dphi = Dz @ phi
    d2phi = D2 @ phi
    Om = om - k * U[:, None]
    w = -1j * om * phi
    dw = -1j * om * dphi
    u = om * dphi / k
    du = om * d2phi / k
    q = -d2U[:, None] * om * phi / Om
    dq = Dz @ q
    n_om = om.size
    ap, am = np.zeros((n_om, n_om)), np.zeros((n_om, n_om))
    for a in range(n_om):
        for b in range(n_om):
            for sign, out in ((1, ap), (-1, am)):
                if (sign > 0 and a < b) or (sign < 0 and om[a] <= om[b]):
                    continue

                def P(f, gg, s=sign, a=a, b=b):
                    if s > 0:
                        return 0.25 * (f[..., a] * gg[..., b] + f[..., b] * gg[..., a])
                    return 0.25 * (
                        f[..., a] * np.conj(gg[..., b]) + np.conj(f[..., b]) * gg[..., a]
                    )

                K, W = k[a] + sign * k[b], om[a] + sign * om[b]
                R = -(P(u, 1j * k * q) + P(w, dq))
                Om2 = W - K * U
                M = np.diag(Om2) @ (D2 - K**2 * np.eye(nz)) + np.diag(K * d2U)
                rhs = K * R
                ones = np.ones(n_om)
                nx = P(u[-1], 1j * k * u[-1]) + P(w[-1], du[-1])
                ck = P(ones, dw[-1]) - du0 * P(ones, 1j * k) - P(u[-1], 1j * k)
                cd = P(ones, Om[-1] * om * phi[-1])
                M = M.astype(complex)
                M[-1] = W**2 * Dz[-1] - (g * K**2 - W * K * du0) * np.eye(nz)[-1]
                rhs[-1] = g * K**2 * ck - W * K * nx + 1j * K**2 * W * cd
                M[0] = Dz[0] - K * np.eye(nz)[0]
                rhs[0] = 0.0
                w2 = np.linalg.solve(M, rhs)
                Z = 1j * (w2[-1] + ck) / W
                assert abs(Z.imag) <= 1e-8 * abs(Z)
                out[a, b] = out[b, a] = Z.real
    return ap, am


def stream_function_stokes(omega, alpha, beta, g=1.0, n=260, z_b=-12.0):
    """Stokes coefficient of a steady wave on U = β(e^{αz} − 1), independently.

    In the frame moving with the phase speed c the flow is steady; the total
    stream function obeys ``∇²Ψ = Q(Ψ)`` with ``Q(Ψ₀(z)) = U'(z)``, the surface
    is a streamline and Bernoulli holds on it.  With ``η = cos kx + A cos 2kx``
    and ``ψ₁ = f(z) cos kx``, ``ψ₂ = F(z) cos 2kx``:

    * ``f'' − (k² + U''/(U − c)) f = 0``, ``f(0) = c``
    * ``F'' − (4k² + U''/(U − c)) F = ¼ Q₂ f²`` with the second derivative of
      the vorticity function ``Q₂ = [U₃(U − c) − U₂U₁] / (U − c)³``
      (``U₁, U₂, U₃`` the first three derivatives of U)
    * streamline: ``−cA + ¼U₁(0) + F(0) + ½f'(0) = 0``
    * Bernoulli: ``−c[U₁(0)A + ¼U₂(0) + F'(0) + ½f''(0)] + ¼(U₁(0) + f'(0))²
      − ¼k²c² + gA = 0``
    """
    prof = profiles.exponential(alpha, beta)
    z, Dz = _cheb(n, z_b)
    D2 = Dz @ Dz
    U, dU, d2U = prof.U(z), prof.dU(z), prof.d2U(z)
    d3U = alpha * d2U
    eye = np.eye(z.size)

    def solve(coef, rhs, top):
        M = D2 - np.diag(coef)
        b = rhs.copy()
        M[-1] = eye[-1]
        b[-1] = top
        M[0] = Dz[0] - np.sqrt(coef[0]) * eye[0]
        b[0] = 0.0
        return np.linalg.solve(M, b)

    def first_order_bernoulli(k):
        # first order: streamline f(0) = c, Bernoulli g − c (U'(0) + f'(0)) = 0
        c = omega / k
        f = solve(k**2 + d2U / (U - c), np.zeros(z.size), c)
        return g - c * (dU[-1] + Dz[-1] @ f)

    k = _root_by_scan(first_order_bernoulli, omega**2 / g)
    c = omega / k
    f = solve(k**2 + d2U / (U - c), np.zeros(z.size), c)
    q2 = (d3U * (U - c) - d2U * dU) / (U - c) ** 3
    coef2 = 4 * k**2 + d2U / (U - c)
    Fp = solve(coef2, 0.25 * q2 * f**2, 0.0)
    Fh = solve(coef2, np.zeros(z.size), 1.0)
    df, d2f = Dz @ f, D2 @ f
    dFp, dFh = Dz @ Fp, Dz @ Fh
    du0, d2u0 = dU[-1], d2U[-1]
    # unknowns (A, λ) with F = Fp + λ Fh
    M = np.array([[-c, Fh[-1]], [-c * du0 + g, -c * dFh[-1]]])
    rhs = np.array(
        [
            -(0.25 * du0 + Fp[-1] + 0.5 * df[-1]),
            c * (0.25 * d2u0 + dFp[-1] + 0.5 * d2f[-1])
            - 0.25 * (du0 + df[-1]) ** 2
            + 0.25 * k**2 * c**2,
        ]
    )
    A, _ = np.linalg.solve(M, rhs)
    return A, k


# ---------------------------------------------------------------- closed forms


def test_no_current_longuet_higgins():
    om = np.linspace(0.3, 3.0, 24)
    ap, am = second_order.kernels(om, profiles.uniform(), g=1.0)
    k = om**2
    ref_p = (k[:, None] + k[None, :]) / 4
    ref_m = -np.abs(k[:, None] - k[None, :]) / 4
    np.testing.assert_allclose(ap, ref_p, rtol=1e-6)
    np.testing.assert_allclose(am, ref_m, rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(np.diag(ap), k / 2, rtol=1e-12)
    assert np.all(np.diag(am) == 0)


def test_no_current_dimensional():
    om = 2 * np.pi / np.linspace(16, 4, 10)
    ap, am = second_order.kernels(om, profiles.uniform(), g=9.81)
    k = om**2 / 9.81
    np.testing.assert_allclose(ap, (k[:, None] + k[None, :]) / 4, rtol=1e-10)
    np.testing.assert_allclose(am, -np.abs(k[:, None] - k[None, :]) / 4, rtol=1e-10, atol=1e-14)


@pytest.mark.parametrize("shear", [-0.4, -0.2, 0.15, 0.4])
def test_linear_shear_matches_potential_flow(shear):
    om = np.linspace(max(0.45, -shear + 0.1), 3.0, 14)
    ap, am = second_order.kernels(om, profiles.linear(shear), g=1.0)
    rp, rm = potential_flow_kernels(om, shear, 1.0)
    scale = np.abs(rp).max()
    assert np.max(np.abs(ap - rp)) < 1e-6 * scale
    assert np.max(np.abs(am - rm)) < 1e-6 * scale
    # the shear matters: the no-current kernels would fail this comparison
    k0 = om**2
    assert np.max(np.abs(ap - (k0[:, None] + k0[None, :]) / 4)) > 1e-2 * scale


def test_linear_shear_dimensional_scaling():
    wp = 2 * np.pi / 8.0
    om_nd = np.linspace(0.6, 2.4, 7)
    ap_nd, am_nd = second_order.kernels(om_nd, profiles.linear(0.3), g=1.0)
    ap, am = second_order.kernels(om_nd * wp, profiles.linear(0.3 * wp), g=9.81)
    length = 9.81 / wp**2
    np.testing.assert_allclose(ap * length, ap_nd, rtol=1e-10)
    np.testing.assert_allclose(am * length, am_nd, rtol=1e-10, atol=1e-14)


# ---------------------------------------------------------------- curved profiles


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_exponential_matches_collocation(beta):
    om = np.array([0.7, 0.9, 1.0, 1.2, 1.5, 1.8])
    prof = profiles.exponential(2.5, beta)
    ap, am = second_order.kernels(om, prof, g=1.0)
    rp, rm = collocation_kernels(om, prof, 1.0)
    # the reference's own wavenumbers: the package's dispersion relation, independently
    np.testing.assert_allclose(
        dispersion.wavenumber(om, prof, 1.0), collocation_wavenumber(om, prof, 1.0), rtol=1e-9
    )
    scale = np.abs(rp).max()
    assert np.max(np.abs(ap - rp)) < 1e-6 * scale
    assert np.max(np.abs(am - rm)) < 1e-6 * scale
    # curvature matters at this level: the linear-shear kernels with the same
    # surface shear differ by far more than the tolerance
    keep = om > 0.8  # a following linear shear S = 2.5β carries waves only for ω > |S|
    lp, _ = second_order.kernels(om[keep], profiles.linear(2.5 * beta), g=1.0)
    assert np.max(np.abs(lp - rp[np.ix_(keep, keep)])) > 1e-2 * scale


@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_grid_convergence_fourth_order_and_default_accuracy(beta):
    om = np.linspace(0.5, 2.6, 10)
    prof = profiles.exponential(2.5, beta)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ref_p, ref_m = second_order.kernels(om, prof, g=1.0, n_steps=2048)
        errs = []
        for n in (32, 64, 128):
            ap, am = second_order.kernels(om, prof, g=1.0, n_steps=n)
            errs.append(max(np.abs(ap - ref_p).max(), np.abs(am - ref_m).max()))
        ap, am, info = second_order.kernels(om, prof, g=1.0, return_info=True)
    slopes = -np.diff(np.log2(errs))
    assert np.all((slopes > 3.6) & (slopes < 4.4)), slopes
    scale = np.abs(ref_p).max()
    true_err = max(np.abs(ap - ref_p).max(), np.abs(am - ref_m).max())
    assert true_err < 1e-6 * scale
    # the Richardson estimate bounds the true error of the default solution
    assert np.all(info.error_plus >= np.abs(ap - ref_p) - 1e-13 * scale)
    assert np.all(info.error_minus >= np.abs(am - ref_m) - 1e-13 * scale)


def test_exponential_tends_to_linear_shear_as_alpha_vanishes():
    om = np.linspace(0.8, 2.0, 6)
    shear = 0.3
    rp, rm = second_order.kernels(om, profiles.linear(shear), g=1.0)
    errs = []
    for alpha in (0.2, 0.1, 0.05):
        ap, am = second_order.kernels(om, profiles.exponential(alpha, shear / alpha), g=1.0)
        errs.append(max(np.abs(ap - rp).max(), np.abs(am - rm).max()))
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.1)  # first order in α


def test_kernels_symmetric_and_diagonal_is_stokes_coefficient():
    om = np.linspace(0.6, 2.2, 9)
    prof = profiles.exponential(2.5, 0.3)
    ap, am = second_order.kernels(om, prof, g=1.0)
    np.testing.assert_array_equal(ap, ap.T)
    np.testing.assert_array_equal(am, am.T)
    assert np.all(np.diag(am) == 0)
    stokes = second_order.stokes_coefficient(om[[0, 4, 8]], prof, g=1.0)
    np.testing.assert_allclose(np.diag(ap)[[0, 4, 8]], stokes, rtol=1e-7)
    # continuity of the sum kernel towards the diagonal (k1 -> k2)
    om2 = np.array([1.0, 1.0 + 1e-4])
    ap2, _ = second_order.kernels(om2, prof, g=1.0)
    np.testing.assert_allclose(ap2[0, 1], ap2[0, 0], rtol=2e-4)


def test_sampled_profile_matches_analytic():
    prof = profiles.exponential(2.5, 0.3)
    z = np.linspace(-8.0, 0.0, 161)
    samp = profiles.sampled(z, prof.U(z))
    om = np.linspace(0.5, 2.6, 8)
    ap, am = second_order.kernels(om, prof, g=1.0)
    sp, sm = second_order.kernels(om, samp, g=1.0)
    scale = np.abs(ap).max()
    assert np.max(np.abs(sp - ap)) < 1e-4 * scale
    assert np.max(np.abs(sm - am)) < 1e-4 * scale


@pytest.mark.parametrize("beta", [0.3, -0.3])
@pytest.mark.parametrize("omega", [0.8, 1.0, 1.6])
def test_stokes_coefficient_matches_steady_stream_function(beta, omega):
    prof = profiles.exponential(2.5, beta)
    ours = second_order.stokes_coefficient(np.array([omega]), prof, 1.0)
    ref, k_ref = stream_function_stokes(omega, 2.5, beta)
    assert ours[0] == pytest.approx(ref, rel=1e-7)
    # its own first-order problem gives the package's wavenumber
    k = dispersion.wavenumber(np.array([omega]), prof, 1.0)[0]
    assert k == pytest.approx(k_ref, rel=1e-9)
    # the shear matters: the shear-free value is far off
    assert abs(ref - omega**2 / 2) > 1e-2 * ref


def test_shear_trend_of_narrowband_coefficient():
    wm = 1.1
    free = second_order.narrowband_coefficient(wm, profiles.uniform(), g=1.0)
    assert free == pytest.approx(wm**2 / 2, rel=1e-12)
    values = [
        second_order.narrowband_coefficient(wm, profiles.exponential(2.5, b), g=1.0)
        for b in (-0.3, -0.15, 0.15, 0.3)
    ]
    assert values[0] < values[1] < free < values[2] < values[3]


# ---------------------------------------------------------------- critical layers


def test_critical_layers_detected_and_omitted():
    om = np.linspace(0.5, 2.6, 24)
    prof = profiles.exponential(2.5, -0.3)
    with pytest.warns(CriticalLayerWarning, match="critical layer"):
        ap, am, info = second_order.kernels(om, prof, g=1.0, return_info=True)
    k = info.k
    W = om[:, None] - om[None, :]
    K = k[:, None] - k[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.abs(W / K)
    # U ranges over [0, 0.3): a difference component is critical iff 0 < c < 0.3
    expected = (c < 0.3) & ~np.eye(om.size, dtype=bool)
    np.testing.assert_array_equal(info.critical_minus, expected)
    assert not info.critical_plus.any()
    assert np.all(am[info.critical_minus] == 0)
    assert np.all(np.isnan(info.z_critical_minus[~info.critical_minus]))
    zc = info.z_critical_minus[info.critical_minus]
    c_crit = c[info.critical_minus]
    # the reported level is where U(z) = c, within one grid cell
    np.testing.assert_allclose(prof.U(zc), c_crit, atol=0.02)
    share = second_order.critical_energy_fraction(info, np.exp(-om))
    assert 0 < share["difference"] < 1 and share["sum"] == 0
    with pytest.raises(CriticalLayerError):
        second_order.kernels(om, prof, g=1.0, on_critical="raise")


def test_linear_profile_has_no_critical_layers():
    om = np.linspace(0.6, 2.6, 12)
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am, info = second_order.kernels(om, profiles.linear(-0.4), g=1.0, return_info=True)
    assert info.n_critical == 0
    assert np.all(np.isfinite(ap)) and np.all(np.isfinite(am))


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "omega, match",
    [
        ([1.0, 0.8, 1.2], "sorted"),
        ([0.8, 1.0, 1.0], "repeated"),
        ([0.0, 1.0], "> 0"),
        ([-1.0, 1.0], "> 0"),
        ([np.nan, 1.0], "finite"),
        ([], "non-empty"),
        ([[1.0, 2.0]], "1-D"),
    ],
)
def test_bad_frequencies(omega, match):
    with pytest.raises(ValueError, match=match):
        second_order.kernels(np.array(omega), profiles.uniform(), g=1.0)


def test_profile_without_derivatives():
    class OnlyU:
        def U(self, z):
            return 0.1 * np.asarray(z)

    with pytest.raises(TypeError, match="dU"):
        second_order.kernels(np.array([1.0, 2.0]), OnlyU(), g=1.0)


def test_bad_options():
    with pytest.raises(ValueError, match="on_critical"):
        second_order.kernels(np.array([1.0]), profiles.uniform(), on_critical="ignore")
    with pytest.raises(ValueError, match="n_steps"):
        second_order.kernels(np.array([1.0]), profiles.uniform(), n_steps=7)


def test_kernels_take_known_wavenumbers():
    """Given the wavenumbers the dispersion solve finds, the kernels are those it gives to
    the last bit; other wavenumbers change them (the argument is used); bad ones raise."""
    om = np.linspace(0.5, 1.6, 9)
    prof = profiles.exponential(1.5, -0.2)
    k = dispersion.wavenumber(om, prof, 9.81, 20.0)
    ap, am = second_order.kernels(om, prof, 9.81, 20.0, estimate_error=False)
    bp, bm = second_order.kernels(om, prof, 9.81, 20.0, estimate_error=False, wavenumbers=k)
    np.testing.assert_array_equal(ap, bp)
    np.testing.assert_array_equal(am, bm)
    cp, _ = second_order.kernels(om, prof, 9.81, 20.0, estimate_error=False,
                                 wavenumbers=k * (1 + 1e-3))
    assert np.max(np.abs(cp - ap)) > 1e-6 * np.max(np.abs(ap))
    with pytest.raises(ValueError, match="wavenumbers must be 9 finite values"):
        second_order.kernels(om, prof, 9.81, 20.0, wavenumbers=k[:-1])


def stokes_fd(k, h):
    return k / 4 * np.cosh(k * h) * (2 + np.cosh(2 * k * h)) / np.sinh(k * h) ** 3


@pytest.mark.parametrize("h", [0.3, 0.8, 2.0, 6.0])
def test_finite_depth_stokes_no_current(h):
    om = np.linspace(0.7, 2.0, 9)
    ap, am, info = S.kernels(om, P.uniform(), G1, h, return_info=True)
    assert np.max(rel(np.diag(ap), stokes_fd(info.k, h))) < 1e-12
    assert np.allclose(ap, ap.T) and np.allclose(am, am.T)
    assert np.all(np.diag(am) == 0)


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


@pytest.mark.parametrize("ratio", [2.0, 10.0, 19.0, 20.0, 21.0, 30.0, 50.0])
def test_deep_water_long_short_pairs_equal_the_closed_forms(ratio):
    omega = np.array([1.0, ratio])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, uniform(), g=G, depth=None)
    k = omega**2 / G
    np.testing.assert_allclose(ap[0, 1], (k[0] + k[1]) / 4.0, rtol=1e-10, atol=0)
    np.testing.assert_allclose(am[0, 1], -abs(k[0] - k[1]) / 4.0, rtol=1e-10, atol=0)
    np.testing.assert_allclose(np.diag(ap), k / 2.0, rtol=1e-10, atol=0)


def test_wide_spectrum_in_deep_water_has_no_resonant_pair():
    omega = np.geomspace(0.2, 10.0, 40)        # frequency ratios up to 50
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, uniform(), g=G, depth=None)
    k = omega**2 / G
    ref_p = (k[:, None] + k[None, :]) / 4.0
    ref_m = -np.abs(k[:, None] - k[None, :]) / 4.0
    np.testing.assert_allclose(ap, ref_p, rtol=1e-10, atol=0)
    np.testing.assert_allclose(am, ref_m, rtol=1e-10, atol=1e-300)


def test_shallow_water_long_wave_resonance_is_still_flagged():
    # kh ≈ 0.1-0.2: near-diagonal difference components travel at nearly sqrt(gh)
    om = np.linspace(0.08, 0.2, 8)
    with pytest.warns(CriticalLayerWarning, match="resonance"):
        _, am, info = kernels(om, uniform(), 1.0, 1.0, return_info=True)
    i, j = np.argwhere(np.triu(info.resonant_minus, 1))[0]
    assert am[i, j] == 0.0
    assert abs(om[i] - om[j]) <= min(om[i], om[j])


@pytest.mark.parametrize("ratio", [30.0, 50.0])
@pytest.mark.parametrize("shear", [-0.05, 0.05])
def test_linear_shear_long_short_pairs_equal_the_closed_form(ratio, shear):
    omega = np.array([0.3, 0.3 * ratio])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am = kernels(omega, linear(shear), g=G, depth=None)
    rp, rm = kernels_linear_shear(omega, shear, np.inf, G)
    np.testing.assert_allclose(ap, rp, rtol=1e-10)
    np.testing.assert_allclose(am[0, 1], rm[0, 1], rtol=1e-10)


def test_curved_profile_long_short_pairs_are_kept():
    # a following exponential profile, pair 1:30: far from any free wave
    omega = np.array([0.4, 12.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CriticalLayerWarning)
        ap, am, info = kernels(omega, exponential(2.0, 0.2), g=G, depth=None,
                               return_info=True)
    assert info.resonance_plus[0, 1] > 0.5 and info.resonance_minus[0, 1] > 0.5
    assert ap[0, 1] != 0.0 and am[0, 1] != 0.0


@pytest.mark.slow
@pytest.mark.parametrize("beta", [0.3, -0.3])
def test_production_kernels_accurate_to_1e_6(beta: float) -> None:
    om = spectra.omega_grid(1.0)
    dens = spectra.jonswap(om, 0.28, 1.0)
    w, _, _ = random_sea.equal_energy_components(om, dens, 128)
    prof = profiles.exponential(2.5, beta)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CriticalLayerWarning)
        ap, am = second_order.kernels(w, prof, 1.0)
        rp, rm = second_order.kernels(w, prof, 1.0, n_steps=1024)
    scale = np.abs(rp).max()
    assert np.abs(ap - rp).max() < 1e-6 * scale
    assert np.abs(am - rm).max() < 1e-6 * scale
