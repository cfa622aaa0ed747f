"""Instrument filter and sensor sea states: the filtered kernels equal the filtered record."""

from __future__ import annotations

import numpy as np
import pytest

import estuarywaves as ew
from estuarywaves.seas.sensors import DATAWELL_MKIII, InstrumentResponse, filter_kernels, sensor_sea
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
