import warnings

import numpy as np
import pytest
from scipy import stats

from estuarywaves.seas import ensemble, random_sea, record_statistics, spectra
from estuarywaves.seas.synthesis import Synthesizer, elevation_direct

G = 1.0


def deep_water_kernels(omega, g=G):
    k = omega**2 / g
    return (k[:, None] + k[None, :]) / 4.0, -np.abs(k[:, None] - k[None, :]) / 4.0


@pytest.fixture(scope="module")
def paper_spectrum():
    w = spectra.omega_grid(1.0, 20001)
    return w, spectra.jonswap(w, 0.28, 1.0)


@pytest.fixture(scope="module")
def sea(paper_spectrum):
    w, s = paper_spectrum
    wi, _, _ = random_sea.equal_energy_components(w, s, 128)
    return random_sea.sea_state(w, s, n_components=128, g=G, kernels=deep_water_kernels(wi))


def test_equal_energy_bins(paper_spectrum):
    w, s = paper_spectrum
    p = spectra.spectral_parameters(w, s)
    wi, e, edges = random_sea.equal_energy_components(w, s, 128)
    assert e.sum() == pytest.approx(p.m0, rel=1e-12)
    np.testing.assert_allclose(e, p.m0 / 128)
    assert np.all((wi > edges[:-1]) & (wi < edges[1:]))
    assert np.sum(e * wi) == pytest.approx(p.m1, rel=1e-6)
    assert edges[0] == pytest.approx(w[0]) and edges[-1] == pytest.approx(w[-1])


def _record(sea, seed=4, n=1500, dt=0.1, t0=37.0):
    t = t0 + dt * np.arange(n)
    a, th = random_sea.random_components(sea, seed, 0)
    return t, a, th


def test_fast_equals_direct_no_current(sea):
    t, a, th = _record(sea)
    z1, z2 = elevation_direct(t, sea.omega, a, th, sea.a_plus, sea.a_minus)
    f1, f2 = random_sea.elevation(t, sea.omega, a, th, kernels=(sea.a_plus, sea.a_minus))
    assert np.max(np.abs(f1 - z1)) < 1e-9 * sea.hs
    assert np.max(np.abs(f2 - z2)) < 1e-9 * sea.hs
    assert np.std(z2) > 1e-3 * sea.hs  # the second-order part is not trivially small


def test_fast_equals_direct_arbitrary_symmetric_kernels_uniform_and_scattered_times(sea):
    rng = np.random.default_rng(0)
    n = sea.n_components
    m = rng.standard_normal((n, n))
    ap, am = sea.a_plus + 0.2 * (m + m.T), sea.a_minus + 0.1 * (m @ m.T) / n
    t, a, th = _record(sea)
    for tt in (t, np.sort(rng.uniform(0, 3000, 700))):
        z1, z2 = elevation_direct(tt, sea.omega, a, th, ap, am)
        f1, f2 = Synthesizer(tt, sea.omega, ap, am)(a, th)
        assert np.max(np.abs(f1 - z1)) < 1e-9 * sea.hs
        assert np.max(np.abs(f2 - z2)) < 1e-9 * sea.hs


def test_fast_equals_direct_with_shear(paper_spectrum):
    from estuarywaves.physics import profiles
    from estuarywaves.physics import second_order as so

    w, s = paper_spectrum
    for prof in (profiles.exponential(2.5, 0.3), profiles.linear(-0.3)):
        wi, _, _ = random_sea.equal_energy_components(w, s, 24)
        ap, am = so.kernels(wi, prof, g=G)
        a = np.sqrt(2 * 0.0049 / 24) * np.ones(24)
        th = np.linspace(0, 6, 24)
        t = 5.0 + 0.1 * np.arange(800)
        z1, z2 = elevation_direct(t, wi, a, th, ap, am)
        f1, f2 = random_sea.elevation(t, wi, a, th, prof, g=G)
        assert np.max(np.abs(f2 - z2)) < 1e-9 * 0.28
        assert np.max(np.abs(f1 - z1)) < 1e-9 * 0.28


def test_single_component_is_second_order_stokes():
    w = np.array([1.3])
    k = w**2 / G
    ap, am = deep_water_kernels(w)
    t = np.linspace(0, 30, 301)
    z1, z2 = random_sea.elevation(t, w, np.array([0.1]), np.array([0.4]), kernels=(ap, am))
    psi = -w[0] * t + 0.4
    np.testing.assert_allclose(z1, 0.1 * np.cos(psi), atol=1e-13)
    np.testing.assert_allclose(z2, 0.5 * k[0] * 0.01 * np.cos(2 * psi), atol=1e-13)


def test_kernels_computed_once_per_frequency_set(monkeypatch):
    calls = []

    def kernels(omega, profile, g=9.81, depth=None, **options):
        calls.append(omega.size)
        return deep_water_kernels(omega, g)

    from estuarywaves.physics import second_order

    monkeypatch.setattr(second_order, "kernels", kernels)
    random_sea.clear_cache()
    w = np.linspace(0.8, 1.5, 16)
    t = np.arange(200) * 0.1
    prof = object()
    for seed in range(5):
        rng = np.random.default_rng(seed)
        random_sea.elevation(t, w, rng.rayleigh(0.01, 16), rng.uniform(0, 6, 16), prof, g=G)
    assert calls == [16]
    random_sea.elevation(t, w * 1.01, np.ones(16), np.zeros(16), prof, g=G)
    assert calls == [16, 16]
    # a different water depth is a different set of kernels; the same depth is cached
    for _ in range(2):
        random_sea.elevation(t, w, np.ones(16), np.zeros(16), prof, g=G, depth=20.0)
    assert calls == [16, 16, 16]
    random_sea.clear_cache()


def test_realisations_do_not_depend_on_order(sea):
    a5, th5 = random_sea.random_components(sea, 7, 5)
    for r in (0, 1, 2):
        random_sea.random_components(sea, 7, r)
    b5, ph5 = random_sea.random_components(sea, 7, 5)
    np.testing.assert_array_equal(a5, b5)
    np.testing.assert_array_equal(th5, ph5)
    a6, _ = random_sea.random_components(sea, 7, 6)
    assert not np.array_equal(a5, a6)


def test_linear_elevation_is_gaussian(sea):
    """Hotelling T² test of the mean bin fractions of 200 independent records against N(0, 1)."""
    edges = np.array([-np.inf, -2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2, np.inf])
    p0 = np.diff(stats.norm.cdf(edges))
    t = random_sea.time_axis(2000, 0.2)
    syn = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus)
    rows = []
    for r in range(200):
        z = syn.linear(*random_sea.random_components(sea, 21, r)) / sea.sigma
        rows.append(np.histogram(z, edges)[0] / z.size)
    f = np.array(rows)[:, :-1]
    d = f.mean(0) - p0[:-1]
    cov = np.cov(f, rowvar=False)
    n, k = f.shape
    t2 = n * d @ np.linalg.solve(cov, d)
    p_value = stats.f.sf((n - k) / (k * (n - 1)) * t2, k, n - k)
    assert p_value > 1e-3
    # the same test rejects a 5 % error in the variance
    d_wrong = f.mean(0) - np.diff(stats.norm.cdf(edges, scale=1.05))[:-1]
    t2w = n * d_wrong @ np.linalg.solve(cov, d_wrong)
    assert stats.f.sf((n - k) / (k * (n - 1)) * t2w, k, n - k) < 1e-6


def _summary_arrays(res):
    out = []
    for s in (res.linear, res.nonlinear):
        out += [np.array(list(s.moments.values())), s.elevation.counts, s.maxima.counts,
                s.crests.counts, np.array([s.n_crests, s.n_rogue])]
        out += [s.largest["mean"], s.largest["se"]]
    return out


def test_same_seed_same_numbers_any_workers_and_chunking(sea):
    kw = dict(n_realisations=7, duration=600.0, dt=0.2, seed=11,
              options=ensemble.StatisticsOptions(largest_n=(5, 20), n_segments=8))
    r1 = ensemble.run_ensemble(sea, workers=1, chunk_size=7, **kw)
    r2 = ensemble.run_ensemble(sea, workers=2, chunk_size=2, **kw)
    r3 = ensemble.run_ensemble(sea, workers=1, chunk_size=1, **kw)
    assert r2.workers == 2
    for a, b, c in zip(_summary_arrays(r1), _summary_arrays(r2), _summary_arrays(r3), strict=True):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)
    r4 = ensemble.run_ensemble(sea, workers=1, chunk_size=7, **{**kw, "seed": 12})
    assert r4.nonlinear.moments["skewness"] != r1.nonlinear.moments["skewness"]


def test_bad_input_errors_and_warnings(paper_spectrum, sea):
    w, s = paper_spectrum
    with pytest.raises(ValueError, match="at least 2 components"):
        random_sea.sea_state(w, s, n_components=1, kernels=(np.ones((1, 1)), np.zeros((1, 1))))
    wi, _, _ = random_sea.equal_energy_components(w, s, 8)
    with pytest.warns(UserWarning, match="only 8 components"):
        random_sea.sea_state(w, s, n_components=8, g=G, kernels=deep_water_kernels(wi))
    bad = s.copy()
    bad[100] = -1e-3
    with pytest.raises(ValueError, match="negative"):
        random_sea.sea_state(w, bad, kernels=deep_water_kernels(wi))
    bad[100] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        random_sea.equal_energy_components(w, bad, 128)
    with pytest.raises(ValueError, match="peak periods"):
        ensemble.run_ensemble(sea, 2, duration=20.0, dt=0.1)
    with pytest.raises(ValueError, match="does not resolve the highest sum frequency"):
        ensemble.run_ensemble(sea, 2, duration=600.0, dt=0.7)
    with pytest.warns(UserWarning, match="under-resolved"):
        random_sea.check_sampling(sea, 600.0, 0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        random_sea.check_sampling(sea, 600.0, 0.1)
    with pytest.raises(ValueError, match="symmetric"):
        random_sea.elevation([0.0, 1.0], [1.0, 2.0], [1.0, 1.0], [0.0, 0.0],
                             kernels=(np.array([[1.0, 2.0], [0.0, 1.0]]), np.zeros((2, 2))))
    with pytest.raises(ValueError, match="profile or explicit kernels"):
        random_sea.elevation([0.0], [1.0], [1.0], [0.0])


def test_ensemble_skewness_matches_summary_of_records(sea):
    res = ensemble.run_ensemble(sea, 3, 600.0, 0.2, seed=2, workers=1,
                                options=ensemble.StatisticsOptions(largest_n=(5,)))
    t = random_sea.time_axis(600.0, 0.2)
    zs = [sum(random_sea.realisation(sea, t, 2, r)) for r in range(3)]
    z = np.concatenate(zs) / sea.sigma
    assert res.nonlinear.moments["skewness"] == pytest.approx(stats.skew(z), rel=1e-9)
    assert res.nonlinear.moments["kurtosis"] == pytest.approx(stats.kurtosis(z, fisher=False),
                                                              rel=1e-9)
    assert res.nonlinear.n_crests == sum(record_statistics.crests(zz).size for zz in zs)


def test_elevation_accepts_components_in_any_order() -> None:
    """Kernels follow the order of the given components; the elevation does not change."""
    from estuarywaves.physics import profiles

    rng = np.random.default_rng(0)
    om = rng.uniform(0.5, 2.5, 20)
    amp = rng.uniform(0.0, 0.01, 20)
    th = rng.uniform(0.0, 2 * np.pi, 20)
    t = np.linspace(0.0, 100.0, 2001)
    prof = profiles.exponential(2.5, 0.3)
    z1, z2 = random_sea.elevation(t, om, amp, th, prof, g=1.0)
    o = np.argsort(om)
    y1, y2 = random_sea.elevation(t, om[o], amp[o], th[o], prof, g=1.0)
    d1, d2 = random_sea.elevation(t, om, amp, th, prof, g=1.0, method="direct")
    scale = np.abs(z2).max()
    assert scale > 1e-3
    np.testing.assert_allclose(z1, y1, atol=1e-14)
    np.testing.assert_allclose(z2, y2, atol=1e-12 * scale)
    np.testing.assert_allclose(z2, d2, atol=1e-9 * scale)


def test_synthesis_plan_is_cached_and_follows_the_arrays(monkeypatch, sea):
    built = []
    real = random_sea.Synthesizer

    def counting(*args, **kwargs):
        built.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(random_sea, "Synthesizer", counting)
    random_sea.clear_cache()
    t = random_sea.time_axis(300.0, 0.1)
    kern = (np.array(sea.a_plus), np.array(sea.a_minus))
    outs = []
    for r in range(4):
        a, th = random_sea.random_components(sea, 7, r)
        outs.append(random_sea.elevation(t, sea.omega, a, th, kernels=kern))
    assert len(built) == 1
    # the cached plan gives the numbers of a fresh one, bit for bit
    a, th = random_sea.random_components(sea, 7, 3)
    fresh = real(t, sea.omega, *kern)(a, th)
    assert np.array_equal(outs[3][0], fresh[0]) and np.array_equal(outs[3][1], fresh[1])
    # changed contents (same objects) are noticed
    t2 = t.copy()
    t2 += 1.0
    random_sea.elevation(t2, sea.omega, a, th, kernels=kern)
    kern[0][0, 0] *= 1.5
    z1, z2 = random_sea.elevation(t, sea.omega, a, th, kernels=kern)
    assert len(built) == 3
    d1, d2 = elevation_direct(t, sea.omega, a, th, *kern)
    assert np.max(np.abs(z2 - d2)) < 1e-9 * sea.hs
    with pytest.raises(ValueError, match="symmetric"):
        bad = kern[0].copy()
        bad[0, 1] += 1.0
        random_sea.elevation(t, sea.omega, a, th, kernels=(bad, kern[1]))
    random_sea.clear_cache()


@pytest.mark.parametrize("finufft", [False, True])
def test_one_transform_for_both_orders_equals_direct_sum(sea, finufft, monkeypatch):
    from estuarywaves.seas import synthesis

    if finufft:  # the transform of point sets too large to keep their kernel values
        monkeypatch.setattr(synthesis, "PLAN_MEMORY", 0)
    t = random_sea.time_axis(400.0, 0.1) + 3.0
    rng = np.random.default_rng(2)
    n = sea.n_components
    ap = rng.normal(size=(n, n)) * 0.1
    ap = ap + ap.T
    am = rng.normal(size=(n, n)) * 0.1
    am = am + am.T
    a, th = random_sea.random_components(sea, 3, 0)
    synth = Synthesizer(t, sea.omega, ap, am)
    assert synth.one_transform == (not finufft) and (synth._real is None) == finufft
    z1, z2 = synth(a, th)
    d1, d2 = elevation_direct(t, sea.omega, a, th, ap, am)
    assert np.max(np.abs(z1 - d1)) < 1e-10 * sea.hs
    assert np.max(np.abs(z2 - d2)) < 1e-9 * sea.hs
    # each order alone: the same numbers to the transform's round-off
    assert np.max(np.abs(synth.linear(a, th) - d1)) < 1e-10 * sea.hs
    assert np.max(np.abs(synth.second_order(a, th) - d2)) < 1e-9 * sea.hs
    # scattered times: the type-3 path, one transform per order
    assert not Synthesizer(t + rng.uniform(0, 0.01, t.size), sea.omega, ap, am).one_transform
    random_sea.clear_cache()


def test_components_of_a_larger_discretisation_keep_their_random_numbers(sea):
    """A sea state that omits components of another (``draws``) takes, for every
    component it keeps, the amplitude and phase the full sea state draws."""
    from dataclasses import replace

    keep = np.array([0, 3, 4, 17, sea.n_components - 1])
    part = replace(sea, omega=sea.omega[keep], energy=sea.energy[keep],
                   a_plus=sea.a_plus[np.ix_(keep, keep)], a_minus=sea.a_minus[np.ix_(keep, keep)],
                   draws=keep, draw_size=sea.n_components)
    for random_amplitudes in (True, False):
        for index in (0, 5):
            a, th = random_sea.random_components(sea, 11, index, random_amplitudes)
            a_part, th_part = random_sea.random_components(part, 11, index, random_amplitudes)
            np.testing.assert_array_equal(a_part, a[keep])
            np.testing.assert_array_equal(th_part, th[keep])
    full = replace(sea, draws=np.arange(sea.n_components), draw_size=sea.n_components)
    np.testing.assert_array_equal(random_sea.random_components(full, 2, 1)[0],
                                  random_sea.random_components(sea, 2, 1)[0])
    with pytest.raises(ValueError, match="draws and draw_size"):
        replace(sea, draws=np.arange(sea.n_components))
    with pytest.raises(ValueError, match="distinct integers"):
        replace(part, draws=np.array([0, 0, 1, 2, 3]))
    with pytest.raises(ValueError, match="distinct integers"):
        replace(part, draw_size=4)
