"""Directional spectra: conventions, distributions from moments, directional sampling.

Expected values come from closed forms (cos-2s moments, the wrapped Cauchy
distribution, which is the maximum-entropy solution of geometric moments), from
an independent quadrature of the same quantity, or from the sample files'
own text (quoted where used).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate

from estuarywaves.records.directional_moments import from_2d
from estuarywaves.seas import directional_sampling as dsamp
from estuarywaves.seas import directions, random_sea, spectra
from estuarywaves.seas import spreading as sp

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
TH = np.linspace(0.0, 2.0 * np.pi, 3600, endpoint=False)  # fine uniform grid (0.1°)


def wrapped_cauchy(theta, rho, mu):
    """Wrapped Cauchy pdf; its moments are c_n = ρⁿ e^{inμ} (closed form)."""
    return (1 - rho**2) / (2 * np.pi * (1 + rho**2 - 2 * rho * np.cos(theta - mu)))


# ----------------------------------------------------------------------------------------------
# direction conventions


def test_cardinal_directions():
    # waves from the north travel south (θ = 3π/2), from the east travel west (π),
    # from the west travel east (0), from the south travel north (π/2)
    got = directions.nautical_from_to_engine([0.0, 90.0, 270.0, 180.0])
    assert got == pytest.approx([1.5 * np.pi, np.pi, 0.0, 0.5 * np.pi], abs=1e-12)
    # an ADCP current going to the north-east travels towards θ = π/4
    assert directions.bearing_to_engine(45.0) == pytest.approx(0.25 * np.pi)
    assert directions.bearing_to_engine(180.0) == pytest.approx(1.5 * np.pi)


def test_direction_round_trips():
    rng = np.random.default_rng(1)
    alpha = rng.uniform(0, 360, 1000)
    back = directions.engine_to_nautical_from(directions.nautical_from_to_engine(alpha))
    assert np.max(np.abs((back - alpha + 180) % 360 - 180)) < 1e-10
    beta = rng.uniform(0, 360, 1000)
    back = directions.engine_to_bearing(directions.bearing_to_engine(beta))
    assert np.max(np.abs((back - beta + 180) % 360 - 180)) < 1e-10
    # coming from α is going to α + 180°
    assert directions.nautical_from_to_engine(alpha) == pytest.approx(
        directions.bearing_to_engine(alpha + 180.0), abs=1e-12
    )
    assert np.isnan(directions.nautical_from_to_engine(np.nan))


def test_moment_transform_against_quadrature():
    # a skewed distribution in the nautical angle α; its moments in the engine angle θ
    # computed by quadrature (θ of every α grid point) must equal the closed-form map
    alpha = TH
    d = 0.6 * wrapped_cauchy(alpha, 0.8, 0.9) + 0.4 * wrapped_cauchy(alpha, 0.5, 3.0)
    m_file = np.array(sp.moments(alpha, d))
    theta = directions.nautical_from_to_engine(np.rad2deg(alpha))
    m_engine = np.array(sp.moments(theta, d))  # D(θ) = D(α(θ)): the map has unit Jacobian
    assert np.array(directions.moments_nautical_to_engine(*m_file)) == pytest.approx(
        m_engine, abs=1e-10
    )
    assert np.array(directions.moments_engine_to_nautical(*m_engine)) == pytest.approx(
        m_file, abs=1e-10
    )
    # the explicit form (−b1, −a1, −a2, b2)
    a1, b1, a2, b2 = m_file
    assert np.array(directions.moments_nautical_to_engine(a1, b1, a2, b2)) == pytest.approx(
        [-b1, -a1, -a2, b2], abs=1e-15
    )


# ----------------------------------------------------------------------------------------------
# cos-2s


@pytest.mark.parametrize("s", [0.0, 0.5, 1.0, 4.0, 20.0, 200.0])
def test_cos2s_normalised_with_closed_form_moments(s):
    theta1 = 1.1
    d = sp.cos2s(TH, [theta1], [s])
    assert d.shape == (1, TH.size) and np.all(d >= 0)
    a1, b1, a2, b2 = (m[0] for m in sp.moments(TH, d))
    r1, r2 = sp.cos2s_moments(s)
    # periodic quadrature: spectrally accurate for integer s; a non-integer s has a
    # kink opposite the mean (|cos|^{2s}), which limits it to about 1e-8 on this grid
    tol = 1e-10 if float(s).is_integer() else 1e-7
    assert float(np.sum(d) * (2 * np.pi / TH.size)) == pytest.approx(1.0, abs=tol)
    assert np.hypot(a1, b1) == pytest.approx(s / (s + 1), abs=tol)
    m2 = a2 * np.cos(2 * theta1) + b2 * np.sin(2 * theta1)  # signed: < 0 for s < 1
    assert m2 == pytest.approx(s * (s - 1) / ((s + 1) * (s + 2)), abs=tol)
    assert np.hypot(a2, b2) == pytest.approx(abs(m2), abs=1e-12)
    assert float(r1) == pytest.approx(s / (s + 1)) and float(r2) == pytest.approx(
        s * (s - 1) / ((s + 1) * (s + 2))
    )
    if s > 0:
        assert np.arctan2(b1, a1) == pytest.approx(theta1, abs=1e-10)
    if s > 1:
        assert np.arctan2(b2, a2) == pytest.approx(2 * theta1, abs=1e-10)


def test_cos2s_normalisation_against_scipy_quad():
    # independent integral of C(s) cos^{2s}(x/2) over one period
    for s in (0.3, 2.5, 37.0):
        val, _ = integrate.quad(lambda x, s=s: sp.cos2s(np.array([x, 0.0, 1.0]), [0.0], [s])[0, 0],
                                -np.pi, np.pi, points=[0.0])
        assert val == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("s", [1.5, 4.0, 12.0, 80.0])
def test_cos2s_fit_recovers_s_from_r1_and_r2(s):
    theta1 = -2.0
    d = sp.cos2s(TH, [theta1], [s])
    a1, b1, a2, b2 = sp.moments(TH, d)
    t_r1, s_r1 = sp.cos2s_parameters(a1, b1, a2, b2, s_from="r1")
    t_r2, s_r2 = sp.cos2s_parameters(a1, b1, a2, b2, s_from="r2")
    assert s_r1[0] == pytest.approx(s, rel=1e-8)
    assert s_r2[0] == pytest.approx(s, rel=1e-7)
    assert t_r1[0] == pytest.approx(theta1, abs=1e-10) and t_r2[0] == t_r1[0]


def test_cos2s_r2_branch_and_errors():
    # r2 <= 0 (s <= 1 is ambiguous) maps to s = 1, the start of the monotonic branch
    _, s = sp.cos2s_parameters([0.3], [0.0], [-0.05], [0.0], s_from="r2")
    assert s[0] == pytest.approx(1.0)
    # the second moment is taken about the mean direction: a2 < 0 for a mean along
    # +y (2θ₁ = π) is a positive m2
    _, s = sp.cos2s_parameters([0.0], [0.8], [-0.4], [0.0], s_from="r2")
    assert s[0] == pytest.approx(4.0)
    with pytest.raises(ValueError, match="a2 and b2"):
        sp.cos2s_parameters([0.3], [0.0], s_from="r2")
    with pytest.raises(ValueError, match="s_from"):
        sp.cos2s_parameters([0.3], [0.0], s_from="r3")
    with pytest.raises(ValueError, match="s must be >= 0"):
        sp.cos2s(TH, [0.0], [-1.0])


# ----------------------------------------------------------------------------------------------
# maximum entropy


def _mixture_moments(rng, n):
    """Moments of random mixtures of two cos-2s distributions (always realisable)."""
    out = []
    for _ in range(n):
        w = rng.uniform(0.1, 0.9)
        d = w * sp.cos2s(TH, [rng.uniform(-np.pi, np.pi)], [rng.uniform(0.5, 30)]) + (
            1 - w
        ) * sp.cos2s(TH, [rng.uniform(-np.pi, np.pi)], [rng.uniform(0.5, 30)])
        out.append([m[0] for m in sp.moments(TH, d)])
    return np.array(out).T


def test_mem_reproduces_moments_nonnegative_normalised():
    a1, b1, a2, b2 = _mixture_moments(np.random.default_rng(3), 40)
    assert sp.mem_valid(a1, b1, a2, b2).all()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no fallback for realisable moments
        d = sp.mem(TH, a1, b1, a2, b2)
    assert d.shape == (40, TH.size)
    assert np.all(d >= 0)
    assert np.sum(d, axis=1) * (2 * np.pi / TH.size) == pytest.approx(np.ones(40), abs=1e-6)
    got = np.array(sp.moments(TH, d))
    assert np.max(np.abs(got - np.array([a1, b1, a2, b2]))) < 1e-6


def test_mem_of_geometric_moments_is_wrapped_cauchy():
    # c2 = c1² makes φ2 = 0 and the MEM the wrapped Cauchy distribution (closed form)
    rho, mu = np.array([0.2, 0.6, 0.9]), np.array([0.3, -2.0, 2.9])
    d = sp.mem(TH, rho * np.cos(mu), rho * np.sin(mu), rho**2 * np.cos(2 * mu),
               rho**2 * np.sin(2 * mu))
    expect = wrapped_cauchy(TH[None, :], rho[:, None], mu[:, None])
    assert np.max(np.abs(d - expect) / expect.max(axis=1, keepdims=True)) < 1e-12
    # zero moments: the uniform distribution
    assert sp.mem(TH, [0.0], [0.0], [0.0], [0.0]) == pytest.approx(
        np.full((1, TH.size), 1 / (2 * np.pi)), rel=1e-12
    )


def test_mem_falls_back_with_a_counted_warning():
    # row 0 realisable; row 1 r1 > 1; row 2 |c1| < 1 but no distribution has these
    # moments (a1 = 0.9 needs a2 near +0.8, not −0.9); row 3 a2 missing; row 4 a1 missing
    a1 = np.array([0.5, 1.2, 0.9, 0.5, np.nan])
    b1 = np.array([0.1, 0.0, 0.0, 0.1, 0.0])
    a2 = np.array([0.3, 0.0, -0.9, np.nan, 0.0])
    b2 = np.array([0.0, 0.0, 0.0, 0.0, 0.0])
    assert sp.mem_valid(a1, b1, a2, b2).tolist() == [True, False, False, False, False]
    with pytest.warns(sp.SpreadingWarning, match="3 of 5 frequencies used cos-2s"):
        d, fell = sp.mem(TH, a1, b1, a2, b2, return_fallback=True)
    assert fell.tolist() == [False, True, True, True, False]
    t1, s = sp.cos2s_parameters(a1[1:4], b1[1:4])
    assert d[1:4] == pytest.approx(sp.cos2s(TH, t1, s), rel=1e-12)
    assert np.isnan(d[4]).all() and np.all(np.isfinite(d[:4]))
    with pytest.warns(sp.SpreadingWarning, match="set to NaN"):
        d = sp.mem(TH, a1, b1, a2, b2, fallback=False)
    assert np.isnan(d[1:]).all() and np.isfinite(d[0]).all()


def test_mem_too_narrow_for_the_grid_falls_back():
    rho = 0.995  # wrapped Cauchy of half-width ~0.3°: far narrower than a 10° grid
    coarse = np.deg2rad(np.arange(0, 360, 10.0))
    with pytest.warns(sp.SpreadingWarning, match="1 with a peak narrower than the 36-direction"):
        sp.mem(coarse, [rho], [0.0], [rho**2], [0.0])


@pytest.mark.parametrize(
    "name, max_fraction",
    [
        # fractions measured on these files (0.1° grid): 5 of 5419, 9 of 4653,
        # 70 of 5696 and 0 of 576 finite (time, frequency) moment sets fell back
        ("41010.data_spec", 0.002),
        ("41010w2019part.txt.gz", 0.003),
        ("42098w9999.nc", 0.015),
        ("067.20201225_1200.20201225_1600.nc", 0.0),
    ],
)
def test_mem_stability_on_sample_files(name, max_fraction):
    import estuarywaves.io as eio

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(SAMPLE / name)
    m = [ds[v].values.ravel() for v in ("a1", "b1", "a2", "b2")]
    fin = np.all(np.isfinite(m), axis=0)
    m = [x[fin] for x in m]
    invalid = int((~sp.mem_valid(*m)).sum())
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        d, fell = sp.mem(TH, *m, return_fallback=True)
    n = int(fell.sum())
    assert n >= invalid and n / fell.size <= max_fraction
    if n:
        assert any(f"{n} of {fell.size} frequencies" in str(w.message) for w in caught)
    assert np.all(d >= 0) and np.all(np.isfinite(d))
    ok = ~fell
    got = np.array(sp.moments(TH, d[ok]))
    # the few narrowest measured distributions are resolved to about 3e-5 on this grid
    # (measured); the others to 1e-6
    err = np.max(np.abs(got - np.array(m)[:, ok]), axis=0)
    assert err.max() < 1e-4 and np.mean(err < 1e-6) > 0.99


def test_from_moments_dispatch():
    a1, b1, a2, b2 = [0.5], [0.2], [0.1], [0.2]
    assert sp.from_moments(TH, a1, b1, a2, b2) == pytest.approx(sp.mem(TH, a1, b1, a2, b2))
    t, s = sp.cos2s_parameters(a1, b1)
    assert sp.from_moments(TH, a1, b1, method="cos2s") == pytest.approx(sp.cos2s(TH, t, s))
    with pytest.raises(ValueError, match="method"):
        sp.from_moments(TH, a1, b1, a2, b2, method="mlm")


# ----------------------------------------------------------------------------------------------
# 2-D spectra


def _two_d(s=6.0, theta_from_deg=250.0, dirs=None):
    import xarray as xr

    dirs = np.arange(0.0, 360.0, 2.0) if dirs is None else dirs
    f = np.linspace(0.05, 0.4, 30)
    e = np.exp(-((f - 0.1) ** 2) / 0.002)
    alpha = np.deg2rad(dirs)
    d = sp.cos2s(alpha, np.full(f.size, np.deg2rad(theta_from_deg)), np.full(f.size, s))
    efth = e[None, :, None] * d[None] * np.pi / 180 * np.ones((3, 1, 1))
    return xr.Dataset(
        {"efth": (("time", "freq", "dir"), efth)},
        coords={"time": np.arange(3).astype("datetime64[h]"), "freq": f,
                "dir": ("dir", dirs, {"units": "degree"})},
    ), e


def test_from_2d_against_closed_form():
    two, e = _two_d()
    one = from_2d(two)
    assert one["efth"].dims == ("time", "freq")
    assert one["efth"].values[1] == pytest.approx(e, rel=1e-10)
    r1, r2 = sp.cos2s_moments(6.0)
    a = np.deg2rad(250.0)
    assert one["a1"].values == pytest.approx(np.full((3, 30), r1 * np.cos(a)), abs=1e-10)
    assert one["b2"].values == pytest.approx(np.full((3, 30), r2 * np.sin(2 * a)), abs=1e-10)
    assert one["a1"].attrs["direction_convention"] == "nautical_coming_from"


def test_to_2d_round_trip_mem():
    two, _ = _two_d(s=3.0)
    one = from_2d(two)
    back = from_2d(sp.to_2d(one, np.arange(0.0, 360.0, 1.0)))
    assert back["efth"].values == pytest.approx(one["efth"].values, rel=1e-12)
    for v in ("a1", "b1", "a2", "b2"):  # quadrature of the MEM on a 1° grid
        assert np.max(np.abs(back[v].values - one[v].values)) < 1e-4
    with pytest.raises(ValueError, match="no b2"):
        sp.to_2d(one.drop_vars("b2"))
    with pytest.raises(ValueError, match="expected degrees"):
        from_2d(two.assign_coords(dir=("dir", two.dir.values, {"units": "rad"})))


# ----------------------------------------------------------------------------------------------
# directional sampling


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


def test_buoy_record_end_to_end():
    # CDIP 067, first record: the sampled components' energy-weighted moments (engine
    # convention) match the record's, Σ E(f) c(f) df / m0, converted by the closed-form
    # map; and the mean direction converted back is the file's bulk mean direction
    import estuarywaves.io as eio

    ds = eio.read_spectra(SAMPLE / "067.20201225_1200.20201225_1600.nc").isel(time=0)
    f, e, df = ds["freq"].values, ds["efth"].values, ds["df"].values
    mom = [ds[v].values for v in ("a1", "b1", "a2", "b2")]
    s_omega, tg, table = dsamp.spreading_from_file_moments(f, *mom, n_theta=720)
    w = np.linspace(2 * np.pi * f[0], 2 * np.pi * f[-1], 4000)
    s_w = np.interp(w / (2 * np.pi), f, e) / (2 * np.pi)
    c = dsamp.directional_components(w, s_w, table, theta_grid=tg, spreading_omega=s_omega,
                                     n_frequencies=48, n_directions=32, random_amplitudes=False)
    got = np.array(dsamp.sampled_moments(c.theta, c.energy))
    # the same weighting on the components' own frequencies: the record's moments
    # interpolated linearly in frequency (as the D table is)
    fi = c.omega[::32] / (2 * np.pi)
    eng = directions.moments_nautical_to_engine(*[np.interp(fi, f, m) for m in mom])
    expect = np.array([np.sum(c.energy[::32] * m) / np.sum(c.energy[::32]) for m in eng])
    # measured with 32 directions: 8e-4, 4e-4 (first), 7e-3, 7e-3 (second moments)
    err = np.abs(got - expect)
    assert err[:2].max() < 2e-3 and err[2:].max() < 1.5e-2
    bulk_file = np.rad2deg(np.arctan2(np.sum(e * df * mom[1]), np.sum(e * df * mom[0]))) % 360
    bulk_sampled = directions.engine_to_nautical_from(np.arctan2(got[1], got[0]))
    # 233.4° in the file, 233.5° sampled; a convention error would be off by 90° or more
    assert abs((bulk_sampled - bulk_file + 180) % 360 - 180) < 0.5
