"""Directional sampling of a sea: total variance, convergence of the sampled moments, the
long-crested limit, tabulated spreading and bad arguments."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import integrate

from estuarywaves.seas import directional_sampling as dsamp
from estuarywaves.seas import random_sea, spectra
from estuarywaves.seas import spreading as sp
from support.circular_distributions import TH, wrapped_cauchy


@pytest.fixture(scope="module")
def jonswap():
    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    return w, s, float(integrate.trapezoid(s, w))


def _const(dist):
    return lambda th, om: np.tile(dist(th), (om.size, 1))


def _target(rho, mu):
    return np.array([rho * np.cos(mu), rho * np.sin(mu), rho**2 * np.cos(2 * mu),
                     rho**2 * np.sin(2 * mu)])


@pytest.mark.parametrize("method", ["grid", "random"])
def test_sampling_total_variance(jonswap, method):
    w, s, m0 = jonswap
    spread = _const(lambda th: wrapped_cauchy(th, 0.7, 0.4))
    c = dsamp.directional_components(w, s, spread, n_frequencies=32, n_directions=8,
                                     method=method, random_amplitudes=False)
    assert c.n_components == 256
    assert c.variance == pytest.approx(m0, rel=1e-10)
    assert float(np.sum(c.energy)) == pytest.approx(m0, rel=1e-10)
    assert np.all((c.theta >= 0) & (c.theta < 2 * np.pi))
    # Rayleigh amplitudes: Σ a²/2 = m0 in expectation (relative sd 1/sqrt(N) per draw)
    v = [dsamp.directional_components(w, s, spread, n_frequencies=32, n_directions=8,
                                      method=method, seed=k).variance for k in range(40)]
    assert np.mean(v) == pytest.approx(m0, rel=4 / np.sqrt(256 * 40))


def test_grid_moments_converge_at_second_order(jonswap):
    # wrapped Cauchy (tails never vanish): the error of the first moments falls 4x per
    # doubling of n_directions (measured: 1.67e-3, 4.20e-4, 1.04e-4 for 32, 64, 128)
    w, s, _ = jonswap
    rho, mu = 0.7, 0.7
    spread = _const(lambda th: wrapped_cauchy(th, rho, mu))
    err = []
    for nd in (32, 64, 128):
        c = dsamp.directional_components(w, s, spread, n_frequencies=8, n_directions=nd,
                                         random_amplitudes=False)
        err.append(np.abs(np.array(dsamp.sampled_moments(c.theta, c.energy)) - _target(rho, mu)))
    err = np.array(err)
    rate = np.log2(err[:-1, :2] / err[1:, :2])
    assert np.all(rate > 1.8) and np.all(rate < 2.2)
    assert err[-1].max() < 2e-4


def test_grid_moments_cos2s_tails(jonswap):
    # cos-2s vanishes opposite its mean, so the tail bins are wide and the convergence
    # is slower (measured for s = 4: max error 9.8e-3, 4.5e-3, 1.9e-3 at 16, 32, 64)
    w, s, _ = jonswap
    spread = _const(lambda th: sp.cos2s(th, [0.7], [4.0])[0])
    r1, r2 = sp.cos2s_moments(4.0)
    tgt = np.array([r1 * np.cos(0.7), r1 * np.sin(0.7), r2 * np.cos(1.4), r2 * np.sin(1.4)])
    err = []
    for nd in (16, 32, 64):
        c = dsamp.directional_components(w, s, spread, n_frequencies=8, n_directions=nd,
                                         random_amplitudes=False)
        err.append(np.abs(np.array(dsamp.sampled_moments(c.theta, c.energy)) - tgt).max())
    assert err[0] > err[1] > err[2] and err[2] < 3e-3
    assert np.log2(err[0] / err[2]) / 2 > 1.0


def test_random_moments_converge_as_monte_carlo(jonswap):
    # RMS error over seeds of the sampled moments falls as N^{-1/2}: the variance of
    # cos θ under D over N (closed form: (1 + a2)/2 − a1² for cos θ)
    w, s, _ = jonswap
    rho, mu = 0.7, 0.7
    spread = _const(lambda th: wrapped_cauchy(th, rho, mu))
    tgt = _target(rho, mu)
    var_cos = (1 + tgt[2]) / 2 - tgt[0] ** 2
    for n in (64, 1024):
        e = []
        for k in range(60):
            c = dsamp.directional_components(w, s, spread, n_frequencies=n, n_directions=1,
                                             method="random", seed=k, random_amplitudes=False,
                                             n_theta=512)
            e.append(dsamp.sampled_moments(c.theta, c.energy)[0] - tgt[0])
        rms = float(np.sqrt(np.mean(np.square(e))))
        # equal weights: sd of the mean is sqrt(var/N); 60 seeds give it to about ±20 %
        assert rms == pytest.approx(np.sqrt(var_cos / n), rel=0.3)


def test_long_crested_limit_is_exact(jonswap):
    w, s, _ = jonswap
    n = 64
    zero = np.zeros((n, n))
    sea = random_sea.sea_state(w, s, n_components=n, kernels=(zero, zero))
    amp, phase = random_sea.random_components(sea, 7, 3)
    for method, nf, nd in (("grid", n, 1), ("random", 16, 4)):
        c = dsamp.directional_components(w, s, 0.4, n_frequencies=nf, n_directions=nd,
                                         method=method, seed=7, index=3)
        assert np.array_equal(c.omega, sea.omega)
        assert np.array_equal(c.amplitude, amp) and np.array_equal(c.phase, phase)
        assert np.all(c.theta == 0.4)
    # s → ∞: every direction tends to the mean; amplitudes stay the 1-D ones
    spread = _const(lambda th: sp.cos2s(th, [0.4], [1e7])[0])
    c = dsamp.directional_components(w, s, spread, n_frequencies=n, n_directions=1,
                                     seed=7, index=3, n_theta=1 << 16)
    assert np.array_equal(c.amplitude, amp) and np.array_equal(c.phase, phase)
    assert np.max(np.abs(c.theta - 0.4)) < 1e-3


def test_array_spreading_matches_callable(jonswap):
    w, s, _ = jonswap
    tg = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    om = np.linspace(0.3, 4.0, 60)
    mu = 0.2 + 0.3 * om  # mean direction turning with frequency
    table = wrapped_cauchy(tg[None, :], 0.6, mu[:, None])
    a = dsamp.directional_components(w, s, table, theta_grid=tg, spreading_omega=om,
                                     n_frequencies=16, n_directions=8, random_amplitudes=False)
    # the same D interpolated by hand: exact at the grid points, linear in between
    def by_hand(th, o):
        rows = np.array([np.interp(o, om, table[:, j]) for j in range(tg.size)]).T
        return np.array([np.interp(th, tg, r, period=2 * np.pi) for r in rows])

    b = dsamp.directional_components(w, s, by_hand, n_frequencies=16, n_directions=8,
                                     random_amplitudes=False)
    assert a.theta == pytest.approx(b.theta, abs=1e-12)
    # frequency-dependent D: the sampled moments approach Σ E_i c1(ω_i) / m0, with
    # c1(ω_i) the quadrature moment of the interpolated D at each component frequency
    err = []
    for nd in (8, 32):
        c = dsamp.directional_components(w, s, table, theta_grid=tg, spreading_omega=om,
                                         n_frequencies=16, n_directions=nd,
                                         random_amplitudes=False)
        wi = c.omega[::nd]
        a1, b1, _, _ = sp.moments(TH, by_hand(TH, wi))
        target = np.sum(c.energy[::nd] * (a1 + 1j * b1)) / np.sum(c.energy[::nd])
        got = dsamp.sampled_moments(c.theta, c.energy)
        err.append(abs(complex(got[0], got[1]) - target))
    assert err[1] < err[0] / 8 and err[1] < 2e-3


def test_sampling_errors(jonswap):
    w, s, _ = jonswap
    with pytest.raises(ValueError, match="method"):
        dsamp.directional_components(w, s, 0.0, method="fft")
    with pytest.raises(ValueError, match="returned shape"):
        dsamp.directional_components(w, s, lambda th, om: np.ones(th.size))
    with pytest.raises(ValueError, match=">= 0"):
        dsamp.directional_components(w, s, lambda th, om: -np.ones((om.size, th.size)))
    with pytest.raises(ValueError, match="theta_grid"):
        dsamp.directional_components(w, s, np.ones((w.size, 8)))
    with pytest.raises(ValueError, match="n_frequencies"):
        dsamp.directional_components(w, s, 0.0, n_directions=0)
