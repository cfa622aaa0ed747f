import numpy as np
import pytest
from scipy import integrate, stats
from statsmodels.stats.proportion import proportion_confint

from estuarywaves.seas import random_sea, record_statistics, spectra
from estuarywaves.seas.synthesis import Synthesizer
from estuarywaves.theory import narrow_band


def test_maxima_refined_on_a_sampled_cosine():
    t = np.arange(0, 20 * np.pi, 0.3)
    idx, val = record_statistics.maxima(np.cos(t + 0.1))
    assert idx.size == 9  # peaks at t = 2πn − 0.1, n = 1..9
    np.testing.assert_allclose(val, 1.0, atol=2e-3)
    _, raw = record_statistics.maxima(np.cos(t + 0.1), refine=False)
    assert np.all(val >= raw) and np.max(1 - raw) > 5e-3


def test_negative_maxima_are_maxima_but_not_crests():
    t = np.linspace(0, 4 * np.pi, 4001)
    z = np.cos(t) + 0.3 * np.cos(7 * t)
    _, mv = record_statistics.maxima(z)
    c = record_statistics.crests(z)
    assert np.any(mv < 0)
    assert np.all(c > 0)
    # one crest per positive run; first and last runs are incomplete
    pos = z >= 0
    n_up = np.count_nonzero(~pos[:-1] & pos[1:])
    assert c.size == n_up - (1 if pos[-1] else 0)


def test_crests_match_a_brute_force_definition():
    rng = np.random.default_rng(0)
    z = np.convolve(rng.standard_normal(20000), np.ones(15) / 15, "same")
    c = record_statistics.crests(z, refine=False)
    pos = z >= 0
    ref = []
    i = 1
    while i < z.size:
        if pos[i] and not pos[i - 1]:
            j = i
            while j < z.size and pos[j]:
                j += 1
            if j == z.size:
                break
            ref.append(z[i:j].max())
            i = j
        i += 1
    np.testing.assert_array_equal(c, np.array(ref))


def test_histogram_and_exceedance():
    rng = np.random.default_rng(1)
    v = np.concatenate([rng.standard_normal(50000) * 2, np.linspace(-3, 3, 61)])
    h = record_statistics.Histogram(np.linspace(-3, 3, 61))
    h.add(v[:1000])
    h.add(v[1000:])
    np.testing.assert_array_equal(h.counts, np.histogram(v, h.edges)[0])
    assert h.total == v.size
    ex = h.exceedance()
    np.testing.assert_allclose(ex[1:-1], record_statistics.exceedance(v, h.edges[1:-1]),
                               atol=1.5 / v.size)
    assert np.sum(h.density() * np.diff(h.edges)) == pytest.approx(1 - (h.below + h.above) / v.size)


@pytest.mark.parametrize("edges", [np.linspace(-6.0, 6.0, 241), np.linspace(0.0, 2.0, 801),
                                   np.linspace(0.1, 0.7, 7), np.array([0.0, 0.5, 2.0, 3.0])])
def test_histogram_bins_every_value_as_numpy_histogram(edges):
    # values on the edges and one ulp either side of them: each lands in numpy.histogram's bin
    # (the value one ulp below the last edge of np.linspace(-6, 6, 241) rounds to bin nb), and
    # every value is counted once, in a bin or below or above
    rng = np.random.default_rng(7)
    on = rng.choice(edges, 3000)
    v = np.concatenate([rng.standard_normal(20000) * 4.0, on, np.nextafter(on, np.inf),
                        np.nextafter(on, -np.inf), [np.inf, -np.inf]])
    h = record_statistics.Histogram(edges)
    h.add(v[:7000])
    h.add(v[7000:])
    np.testing.assert_array_equal(h.counts, np.histogram(v[np.isfinite(v)], edges)[0])
    assert h.below == np.count_nonzero(v < edges[0])
    assert h.above == np.count_nonzero(v > edges[-1])
    assert h.total == v.size


def test_moments_pooled_and_standard_error_from_records():
    rng = np.random.default_rng(3)
    records = [rng.gamma(4.0, size=3000) for _ in range(30)]
    acc = record_statistics.MomentAccumulator()
    per = []
    for r in records:
        acc.add(r.size, [r.sum(), (r**2).sum(), (r**3).sum(), (r**4).sum()],
                record_statistics.skewness_kurtosis(r))
        per.append(record_statistics.skewness_kurtosis(r))
    res = acc.result()
    allv = np.concatenate(records)
    assert res["skewness"] == pytest.approx(stats.skew(allv), rel=1e-10)
    assert res["kurtosis"] == pytest.approx(stats.kurtosis(allv, fisher=False), rel=1e-10)
    per = np.array(per)
    assert res["skewness_se"] == pytest.approx(per[:, 0].std(ddof=1) / np.sqrt(30), rel=1e-10)
    # gamma(4): skewness 1, and the estimate is within its standard error budget
    assert abs(res["skewness"] - 1.0) < 4 * res["skewness_se"]


def test_rogue_probability_interval():
    p, lo, hi = record_statistics.rogue_probability(12, 40000)
    assert p == 12 / 40000
    assert (lo, hi) == pytest.approx(proportion_confint(12, 40000, 0.05, "wilson"))
    _, lo_b, hi_b = record_statistics.rogue_probability(0, 1000, method="beta")
    # Clopper-Pearson upper limit for 0 of 1000: 1 − 0.025^(1/1000) = 0.00368
    assert lo_b == 0 and hi_b == pytest.approx(1 - 0.025 ** (1 / 1000), rel=1e-6)


def test_largest_among_n_streams_like_one_shot():
    rng = np.random.default_rng(5)
    seq = rng.standard_normal(12345)
    a = record_statistics.LargestAmongN([1, 10, 100], 500, seed=3)
    for piece in np.array_split(seq, 37):
        a.add(piece)
    b = record_statistics.LargestAmongN([1, 10, 100], 500, seed=3)
    b.add(seq)
    ra, rb = a.result(), b.result()
    np.testing.assert_array_equal(ra["mean"], rb["mean"])
    assert ra["segments"] == 24
    # N = 1 picks a random element: mean ~ 0 within its SE
    assert abs(ra["mean"][0]) < 4 * ra["se"][0]
    with pytest.raises(ValueError):
        record_statistics.LargestAmongN([600], 500)


# --- linear random sea without current: the classical distributions ------------------------


@pytest.fixture(scope="module")
def linear_records():
    w = spectra.omega_grid(1.0, 20001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = random_sea.equal_energy_components(w, s, 128)
    z0 = np.zeros((128, 128))
    sea = random_sea.sea_state(w, s, n_components=128, g=1.0, kernels=(z0, z0))
    t = random_sea.time_axis(4000.0, 0.1)
    syn = Synthesizer(t, sea.omega, z0, z0)
    recs = [syn.linear(*random_sea.random_components(sea, 11, r)) for r in range(400)]
    return sea, recs


def test_crest_tail_follows_rayleigh(linear_records):
    sea, recs = linear_records
    x = np.array([0.5, 0.7, 0.9, 1.1])
    ex = np.array([record_statistics.exceedance(record_statistics.crests(z) / sea.hs, x)
                   for z in recs])
    mean, se = ex.mean(0), ex.std(0, ddof=1) / np.sqrt(len(recs))
    ray = narrow_band.rayleigh_crest_exceedance(x)
    assert np.all(np.abs(mean - ray) < 4 * se), (mean, ray, se)
    # and the test can tell a 5 % error in Hs
    assert np.any(np.abs(mean - narrow_band.rayleigh_crest_exceedance(x / 1.05)) > 4 * se)


def test_maxima_follow_cartwright_longuet_higgins_with_spectrum_nu(linear_records):
    sea, recs = linear_records
    xm = np.array([-1.0, 0.0, 1.0, 2.0, 3.0])
    cdf = np.array([np.mean(record_statistics.maxima(z)[1][:, None] / sea.sigma <= xm, axis=0)
                    for z in recs])
    mean, se = cdf.mean(0), cdf.std(0, ddof=1) / np.sqrt(len(recs))

    def clh_cdf(nu):
        pdf = narrow_band.cartwright_longuet_higgins_pdf
        return np.array([integrate.quad(pdf, -12, b, args=(nu,))[0] for b in xm])

    assert np.all(np.abs(mean - clh_cdf(sea.params.nu)) < 4 * se)
    assert np.any(np.abs(mean - clh_cdf(0.45)) > 4 * se)


def test_largest_crest_among_n_follows_formula(linear_records):
    """Formula (paper eq. 5.2) is asymptotic in ln N: test N >= 1000, within 3 standard errors."""
    sea, recs = linear_records
    seq = np.concatenate([record_statistics.maxima(z)[1] for z in recs]) / sea.sigma
    n = np.array([1000, 3000])
    res = record_statistics.largest_crest_among_n(seq, n, n_segments=seq.size // 3000, seed=1)
    theo = narrow_band.expected_largest_crest(n, sea.params.nu)
    assert res["segments"] > 100
    assert np.all(np.abs(res["mean"] - theo) < 3 * res["se"]), (res, theo)
    assert np.all(np.abs(res["mean"] - 1.05 * theo) > 3 * res["se"])
