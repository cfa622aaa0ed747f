"""Instrument filter and sensor sea states: the filtered kernels equal the filtered record."""

from __future__ import annotations

import numpy as np
import pytest

import estuarywaves as ew
from estuarywaves.seas.sensors import (
    DATAWELL_MKIII,
    SPOTTER,
    InstrumentResponse,
    filter_kernels,
    sensor_sea,
    spotter_response,
)
from estuarywaves.theory import second_order_skewness


def test_datawell_response_as_published():
    g = DATAWELL_MKIII.gain([0.033, 0.033 / 2, 0.033 / 4, 0.2])
    db = 20 * np.log10(g)
    assert db[0] == pytest.approx(-3.0103, abs=1e-3)
    assert db[1] - db[2] == pytest.approx(24.0, abs=0.1)  # 24 dB per octave far below
    assert db[3] == pytest.approx(0.0, abs=1e-3)
    assert DATAWELL_MKIII.delay_s == 133.3


def _synth(t, w, a, ph, ap, am):
    psi = -np.outer(t, w) + ph
    z1 = (a * np.cos(psi)).sum(1)
    z2 = np.zeros_like(t)
    for i in range(w.size):
        for j in range(w.size):
            z2 += a[i] * a[j] * (ap[i, j] * np.cos(psi[:, i] + psi[:, j])
                                 + am[i, j] * np.cos(psi[:, i] - psi[:, j]))
    return z1 + z2


def test_filtered_kernels_equal_the_filter_applied_to_the_record():
    T, n = 2048.0, 8192
    t = np.arange(n) * T / n
    w = 2 * np.pi * np.array([25, 31, 40, 47, 60, 77]) / T  # periodic on the record
    rng = np.random.default_rng(3)
    a, ph = rng.uniform(0.2, 0.6, w.size), rng.uniform(0, 2 * np.pi, w.size)
    ap, am = ew.kernels(w, ew.linear(0.0), g=9.81)
    resp = InstrumentResponse("test", highpass_hz=0.02, highpass_order=4, lowpass_hz=0.05,
                              lowpass_order=2)
    z = _synth(t, w, a, ph, ap, am)
    spec = np.fft.rfft(z)
    f = np.fft.rfftfreq(n, T / n)
    filtered = np.fft.irfft(spec * resp.gain(f), n)
    v, apf, amf = filter_kernels(w, a**2 / 2, ap, am, resp)
    direct = _synth(t, w, np.sqrt(2 * v), ph, apf, amf)
    np.testing.assert_allclose(filtered, direct, atol=1e-10 * np.abs(z).max())


def test_waverider_filter_removes_the_lagrangian_set_down():
    om = np.linspace(0.05, 3.0, 4000)
    sea = ew.sea_state(om, ew.jonswap(om, 1.2, 2 * np.pi / 12), ew.linear(0.0), n_components=64)
    lam = {s: second_order_skewness(*(lambda q: (q.energy, q.a_plus, q.a_minus))(
        sensor_sea(sea, s))) for s in ("fixed", "surface_following", "waverider")}
    # surface following: the same skewness up to the O(1/N) diagonal term
    assert lam["surface_following"] == pytest.approx(lam["fixed"], rel=0.05)
    # the high-pass removes the difference-frequency part, all of the deep-water Lagrangian
    # second order (A⁺_L = 0): what is left comes from pairs whose difference passes the filter
    assert lam["waverider"] < 0.5 * lam["fixed"]


@pytest.mark.slow
def test_filtered_monte_carlo_skewness_matches_exact():
    om = np.linspace(0.05, 3.0, 4000)
    sea = ew.sea_state(om, ew.jonswap(om, 3.0, 2 * np.pi / 8), ew.linear(0.0), n_components=64,
                       depth=20.0)
    q = sensor_sea(sea, "waverider")
    exact = second_order_skewness(q.energy, q.a_plus, q.a_minus)
    res = ew.run_ensemble(q, 400, 1800.0, 0.1, seed=5, workers=1)
    mc, se = res.nonlinear.moments["skewness"], res.nonlinear.moments.get("skewness_se")
    assert abs(mc - exact) < 3 * se


def _spotter_recursion(x, alpha, sos):
    """The documented Spotter stages re-implemented as time-domain recursions."""
    from scipy.signal import sosfilt

    y = np.empty_like(x)
    mean, y[0] = 0.0, 0.0
    for i in range(1, x.size):  # exponential filter of the successive differences
        d = x[i] - x[i - 1]
        mean = mean * (1 - alpha) + d * alpha
        y[i] = y[i - 1] + (d - mean)
    return sosfilt(sos, y)  # forward (causal) Butterworth


def test_spotter_response_is_the_documented_recursion():
    from scipy.signal import butter

    fs, n = 2.5, 2**15
    t = np.arange(n) / fs
    sos = butter(4, 0.04, btype="high", output="sos", fs=fs)
    for f in (0.03, 0.05, 0.1, 0.3):
        f = round(f * n / fs) * fs / n  # whole periods
        out = _spotter_recursion(np.cos(2 * np.pi * f * t), 0.004, sos)
        tail = slice(n // 2, n)  # after the start-up transient
        ref = np.exp(2j * np.pi * f * t[tail])
        h = 2 * np.mean(out[tail] * np.conj(ref))
        assert h == pytest.approx(SPOTTER.response(np.array([f]))[0], abs=1e-6)
    # −3 dB at the Butterworth corner (the exponential filter adds < 0.3 % there), and
    # 24 dB per octave below it
    assert SPOTTER.gain(np.array([0.04]))[0] == pytest.approx(2**-0.5, rel=3e-3)
    ratio = SPOTTER.gain(np.array([0.005]))[0] / SPOTTER.gain(np.array([0.01]))[0]
    assert 20 * np.log10(ratio) == pytest.approx(-24.0, abs=1.0)


def _synth_quad(t, w, a, ph, ap, am, bp, bm):
    psi = -np.outer(t, w) + ph
    z = (a * np.cos(psi)).sum(1)
    for i in range(w.size):
        for j in range(w.size):
            s, d = psi[:, i] + psi[:, j], psi[:, i] - psi[:, j]
            z += a[i] * a[j] * (ap[i, j] * np.cos(s) + bp[i, j] * np.sin(s)
                                + am[i, j] * np.cos(d) + bm[i, j] * np.sin(d))
    return z


def test_causal_filter_kernels_equal_the_filter_applied_to_the_record():
    T, n = 2048.0, 8192
    t = np.arange(n) * T / n
    w = 2 * np.pi * np.array([25, 31, 40, 47, 60, 77]) / T
    rng = np.random.default_rng(4)
    a, ph = rng.uniform(0.2, 0.6, w.size), rng.uniform(0, 2 * np.pi, w.size)
    ap, am = ew.kernels(w, ew.linear(0.0), g=9.81)
    resp = spotter_response(highpass_hz=0.02, sample_rate_hz=n / T)
    z = _synth(t, w, a, ph, ap, am)
    f = np.fft.rfftfreq(n, T / n)
    # the steady response of a causal filter to a periodic record: H at every frequency;
    # cos(ψ), ψ = −ωt + θ, becomes |H| cos(ψ − arg H)
    filtered = np.fft.irfft(np.fft.rfft(z) * resp.response(f), n)
    v, apf, amf, bpf, bmf = filter_kernels(w, a**2 / 2, ap, am, resp, quadrature=True)
    phase = np.angle(resp.response_omega(w))
    direct = _synth_quad(t, w, np.sqrt(2 * v), ph - phase, apf, amf, bpf, bmf)
    np.testing.assert_allclose(filtered, direct, atol=1e-9 * np.abs(z).max())
    assert np.abs(bpf).max() > 0.1 * np.abs(apf).max()  # the phase matters here


def test_quadrature_part_carries_no_skewness():
    # 3 E[ζ₁² ζ₂]/σ³ over random phases: the in-phase kernels give it all
    T, n = 512.0, 1024
    t = np.arange(n) * T / n
    w = 2 * np.pi * np.array([40, 45, 52, 60]) / T
    a = np.array([0.5, 0.7, 0.6, 0.4])
    ap, am = ew.kernels(w, ew.linear(0.0), g=9.81)
    v, apf, amf, bpf, bmf = filter_kernels(w, a**2 / 2, ap, am,
                                           spotter_response(highpass_hz=0.1,
                                                            sample_rate_hz=n / T),
                                           quadrature=True)
    b = np.sqrt(2 * v)
    rng = np.random.default_rng(9)
    zero = np.zeros_like(apf)
    quad = []
    for _ in range(300):
        ph = rng.uniform(0, 2 * np.pi, w.size)
        z1 = _synth_quad(t, w, b, ph, zero, zero, zero, zero)
        zq = _synth_quad(t, w, b, ph, zero, zero, bpf, bmf) - z1
        quad.append(3 * np.mean(z1**2 * zq) / np.sum(v) ** 1.5)
    quad = np.asarray(quad)
    total = second_order_skewness(v, apf, amf)
    assert abs(quad.mean()) < 4 * quad.std() / np.sqrt(quad.size)
    assert abs(quad.mean()) < 0.1 * abs(total)


def test_spotter_phase_lowers_the_lagrangian_skewness():
    om = np.linspace(0.05, 4.0, 4000)
    sea = ew.sea_state(om, ew.jonswap(om, 0.4, 2 * np.pi / 4.5), ew.linear(0.0),
                       n_components=64)
    lam = {s: second_order_skewness(*(lambda q: (q.energy, q.a_plus, q.a_minus))(
        sensor_sea(sea, s))) for s in ("surface_following", "spotter")}
    gain_only = InstrumentResponse("spotter gain, no phase", highpass_hz=0.04, highpass_order=4)
    q = sensor_sea(sea, "surface_following", response=gain_only)
    lam_gain = second_order_skewness(q.energy, q.a_plus, q.a_minus)
    # the gain alone removes part of the difference-frequency skewness; the causal phase
    # turns much of the rest out of phase with the carriers
    assert lam["spotter"] < lam_gain < lam["surface_following"]
    assert lam["spotter"] < 0.5 * lam_gain
