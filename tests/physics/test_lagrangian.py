"""Lagrangian (surface-following) kernels: closed forms and limits."""

from __future__ import annotations

import numpy as np

import estuarywaves as ew
from estuarywaves.physics.lagrangian import excursion_coefficients, lagrangian_kernels
from estuarywaves.theory import leading_order_skewness

W = np.array([0.6, 0.8, 1.0, 1.3, 1.7])


def test_deep_water_no_current_has_no_second_harmonic():
    prof = ew.linear(0.0)
    ap, am = ew.kernels(W, prof, g=9.81)
    apl, aml = lagrangian_kernels(W, ap, am, prof, 9.81)
    k = W**2 / 9.81
    np.testing.assert_allclose(apl, 0.0, atol=1e-12 * k.max())
    expect = 0.5 * np.minimum.outer(k, k)
    np.fill_diagonal(expect, 0.0)
    np.testing.assert_allclose(aml, expect, rtol=1e-10, atol=1e-14)


def test_excursion_closed_forms():
    k = ew.wavenumber(W, ew.linear(0.0), depth=8.0)
    np.testing.assert_allclose(excursion_coefficients(W, ew.linear(0.0), depth=8.0),
                               1.0 / np.tanh(k * 8.0), rtol=1e-6)
    # linear shear: phi = exp(kz) exactly, u(0) = omega, and the mean current at the
    # displaced surface adds U'(0) zeta: c = 1 + S/omega
    np.testing.assert_allclose(excursion_coefficients(W, ew.linear(0.3)), 1 + 0.3 / W,
                               rtol=1e-9)
    # a moored hull oscillating at the absolute frequency
    wa = W + 0.2
    np.testing.assert_allclose(excursion_coefficients(W, ew.linear(0.0), omega_hull=wa),
                               W / wa, rtol=1e-12)


def _gaussian_third(v, ap, am_full):
    """E[ζ₁² ζ₂] − E[ζ₁²]E[ζ₂] for Gaussian ζ₁, with the diagonal of A⁻ kept: 2 vᵀ(A⁺+A⁻)v."""
    return 2.0 * v @ (ap + am_full) @ v


def test_leading_order_skewness_invariant_on_shear_and_depth():
    w = np.linspace(0.5, 2.0, 24)
    v = np.exp(-((w - 1.0) / 0.25) ** 2) * 1e-3
    for prof, depth in ((ew.exponential(2.0, -0.4), None), (ew.linear(0.2), 15.0)):
        ap, am = ew.kernels(w, prof, g=9.81, depth=depth)
        apl, aml = lagrangian_kernels(w, ap, am, prof, 9.81, depth)
        off = ~np.eye(w.size, dtype=bool)
        # the correction cancels pair by pair off the diagonal ...
        np.testing.assert_allclose((apl + aml)[off], (ap + am)[off], rtol=1e-12, atol=1e-15)
        # ... and with the diagonal mean-level term (c_i k_i / 2) kept, exactly:
        c = excursion_coefficients(w, prof, depth=depth)
        k = ew.wavenumber(w, prof, depth=depth)
        am_e, am_l = am.copy(), aml.copy()
        np.fill_diagonal(am_l, np.diag(am) + c * k / 2)
        e, l_ = _gaussian_third(v, ap, am_e), _gaussian_third(v, apl, am_l)
        assert abs(l_ - e) < 1e-12 * abs(e)
        # the engine's convention (diagonal of A⁻ zero) differs by -Σ v_i² c_i k_i, O(1/N)
        d = leading_order_skewness(v, apl, aml) - leading_order_skewness(v, ap, am)
        np.testing.assert_allclose(d, -3 * np.sum(v**2 * c * k) / np.sum(v) ** 1.5, rtol=1e-9)
