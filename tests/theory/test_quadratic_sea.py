"""The sea state at a point as quadratic forms: against direct sums of the components."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.theory.quadratic_sea import quadratic_form


def _kernels(n, seed=0, quadrature=False):
    rng = np.random.default_rng(seed)
    w = np.sort(rng.uniform(0.5, 2.0, n))
    v = rng.uniform(0.5, 1.5, n) / n
    ap = rng.normal(size=(n, n)) * 0.05
    am = rng.normal(size=(n, n)) * 0.05
    ap, am = ap + ap.T, am + am.T
    if not quadrature:
        return w, v, ap, am, None, None
    bp = rng.normal(size=(n, n)) * 0.03
    bm = rng.normal(size=(n, n)) * 0.03
    return w, v, ap, am, bp + bp.T, bm - bm.T


def _direct(w, v, ap, am, bp, bm, amp, phase):
    """``ζ`` and ``ζ_t`` at t = 0 by the double sums of the components (B draws)."""
    am = am.copy()
    np.fill_diagonal(am, 0.0)
    bp = np.zeros_like(ap) if bp is None else bp
    bm = np.zeros_like(ap) if bm is None else bm
    zeta = np.sum(amp * np.cos(phase), 1)
    rate = np.sum(amp * w * np.sin(phase), 1)
    s = phase[:, :, None] + phase[:, None, :]
    d = phase[:, :, None] - phase[:, None, :]
    aa = amp[:, :, None] * amp[:, None, :]
    wsum, wdif = w[:, None] + w[None, :], w[:, None] - w[None, :]
    zeta = zeta + np.sum(aa * (ap * np.cos(s) + bp * np.sin(s) + am * np.cos(d) + bm * np.sin(d)),
                         (1, 2))
    # d/dt of cos(ψ_i ± ψ_j) with ψ = −ωt + θ
    rate = rate + np.sum(aa * (ap * wsum * np.sin(s) - bp * wsum * np.cos(s)
                               + am * wdif * np.sin(d) - bm * wdif * np.cos(d)), (1, 2))
    return zeta, rate


@pytest.mark.parametrize("quadrature", [False, True])
def test_forms_equal_the_direct_double_sums(quadrature):
    w, v, ap, am, bp, bm = _kernels(7, quadrature=quadrature)
    form = quadratic_form(w, v, ap, am, b_plus=bp, b_minus=bm)
    assert form.in_phase is (not quadrature)
    rng = np.random.default_rng(1)
    amp = rng.rayleigh(np.sqrt(v), size=(50, w.size))
    phase = rng.uniform(0, 2 * np.pi, (50, w.size))
    zu, zv = amp * np.cos(phase) / np.sqrt(v), amp * np.sin(phase) / np.sqrt(v)
    z = np.concatenate([zu, zv], 1)
    beta, p, gamma, r = form.real_form()
    x = z @ beta + np.sum((z @ p) * z, 1)
    y = z @ gamma + np.sum((z @ r) * z, 1)
    zeta, rate = _direct(w, v, ap, am, bp, bm, amp, phase)
    assert np.allclose(x * form.sigma, zeta, rtol=0, atol=1e-12)
    assert np.allclose(y * form.sigma, rate, rtol=0, atol=1e-12)


def test_eigenbasis_reproduces_the_form_and_the_joint_cgf_its_moments():
    w, v, ap, am, bp, bm = _kernels(6, seed=3, quadrature=True)
    form = quadratic_form(w, v, ap, am, b_plus=bp, b_minus=bm)
    beta, p, gamma, r = form.real_form()
    # K(s, t) by its closed form against its Taylor coefficients: the mean (0), the variances
    # Var X = βᵀβ + 2 tr P², Var Y = γᵀγ + 2 tr R² and Cov = βᵀγ + 2 tr PR
    eps = 1e-4
    k = {(a, b): form.joint_cgf(a * eps, b * eps).real for a in (-1, 0, 1) for b in (-1, 0, 1)}
    var_x = (k[1, 0] + k[-1, 0] - 2 * k[0, 0]) / eps**2
    var_y = (k[0, 1] + k[0, -1] - 2 * k[0, 0]) / eps**2
    cov = (k[1, 1] - k[1, -1] - k[-1, 1] + k[-1, -1]) / (4 * eps**2)
    assert var_x == pytest.approx(beta @ beta + 2 * np.trace(p @ p), rel=1e-6)
    assert var_y == pytest.approx(gamma @ gamma + 2 * np.trace(r @ r), rel=1e-6)
    scale = np.sqrt(var_x * var_y)
    assert cov == pytest.approx(beta @ gamma + 2 * np.trace(p @ r), abs=1e-6 * scale)
    # stationarity: ζ and ζ_t are uncorrelated, both have zero mean
    assert abs(beta @ gamma + 2 * np.trace(p @ r)) < 1e-12
    assert abs(np.trace(p)) < 1e-12 and abs(np.trace(r)) < 1e-12
    # the marginal cgf is the joint one at t = 0
    assert form.cgf(0.3) == pytest.approx(form.joint_cgf(0.3, 0.0).real, rel=1e-12)


def test_general_path_equals_the_two_eigenproblems_without_quadrature():
    w, v, ap, am, _, _ = _kernels(9, seed=5)
    a = quadratic_form(w, v, ap, am)
    b = quadratic_form(w, v, ap, am, b_plus=np.zeros_like(ap), b_minus=np.zeros_like(ap))
    assert a.in_phase and not b.in_phase
    assert np.allclose(np.sort(a.eigenvalues), np.sort(b.eigenvalues), atol=1e-14)
    for s in (-0.7, 0.4, 0.2 + 0.5j):
        assert a.cgf(s) == pytest.approx(b.cgf(s), rel=1e-12)
        assert a.joint_cgf(s, 0.3) == pytest.approx(b.joint_cgf(s, 0.3), rel=1e-10)


def test_bad_inputs_name_what_is_wrong():
    w, v, ap, am, _, _ = _kernels(4)
    with pytest.raises(ValueError, match="variances"):
        quadratic_form(w, -v, ap, am)
    with pytest.raises(ValueError, match=r"\(N, N\)"):
        quadratic_form(w, v, ap[:3, :3], am)
    with pytest.raises(ValueError, match="quadrature"):
        quadratic_form(w, v, ap, am, b_plus=np.zeros((3, 3)))
