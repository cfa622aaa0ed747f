"""Counting in equal-width bins and the one-pass record summary, against numpy.histogram
and the array-by-array summary the one pass replaces."""

import numpy as np
import pytest

from estuarywaves.seas import record_statistics
from estuarywaves.seas.ensemble import StatisticsOptions
from estuarywaves.seas.histograms import count_uniform


def _strided(z):
    """The same values, not contiguous: :func:`summarise_record` then takes the array path."""
    out = np.repeat(z, 2)[::2]
    assert not out.flags.c_contiguous
    return out


def _records():
    rng = np.random.default_rng(3)
    t = 0.1 * np.arange(20000)
    w = rng.uniform(0.5, 2.5, 64)
    z = (np.cos(np.outer(t, w) + rng.uniform(0, 2 * np.pi, 64)) * rng.rayleigh(0.02, 64)).sum(1)
    yield z + 0.4 * z**2
    yield -np.abs(z)                                  # no crossing at all
    yield np.abs(z) + 1e-3                            # all positive: no complete run
    edges = np.linspace(-6.0, 6.0, 241)
    yield np.repeat(edges[::7], 5) * 0.1              # values on the edges, flat runs
    yield np.array([0.0, 1.0, -1.0, 2.0, 2.0, -3.0, 0.5, 0.5, 0.4])
    yield 100.0 * rng.standard_normal(5000)           # beyond the bins both ways


@pytest.mark.parametrize("z", list(_records()))
def test_one_pass_summary_equals_the_array_summary(z):
    opts = StatisticsOptions()
    edges = (opts.elevation_edges, opts.maxima_edges, opts.crest_edges)
    sigma, hs = 0.1, 0.4
    one = record_statistics.summarise_record(z, sigma, hs, *edges)
    ref = record_statistics.summarise_record(_strided(z), sigma, hs, *edges)
    assert (one.n, one.n_crests, one.n_rogue) == (ref.n, ref.n_crests, ref.n_rogue)
    np.testing.assert_array_equal(one.maxima, ref.maxima)
    np.testing.assert_array_equal(one.crest_values, ref.crest_values)
    for name in ("elevation_counts", "maxima_counts", "crest_counts"):
        a, b = getattr(one, name), getattr(ref, name)
        np.testing.assert_array_equal(a.counts, b.counts)
        assert (a.below, a.above) == (b.below, b.above)
    # the power sums in another order: within round-off
    np.testing.assert_allclose(one.sums, ref.sums, rtol=1e-12, atol=1e-12 * z.size)
    np.testing.assert_allclose(one.skew_kurt, ref.skew_kurt, rtol=1e-10, atol=1e-12)


def test_one_pass_summary_rejects_non_finite_values():
    opts = StatisticsOptions()
    z = np.sin(0.1 * np.arange(100))
    z[40] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        record_statistics.summarise_record(z, 1.0, 4.0, opts.elevation_edges, opts.maxima_edges,
                                           opts.crest_edges)


def test_uniform_counts_equal_numpy_histogram():
    rng = np.random.default_rng(0)
    edges = np.linspace(-2.0, 3.0, 51)
    v = np.concatenate([rng.uniform(-3, 4, 10000), edges, np.nextafter(edges, -np.inf),
                        np.nextafter(edges, np.inf), [np.nan]])
    counts = np.zeros(50, dtype=np.int64)
    below, above = count_uniform(v, edges, counts)
    ref, _ = np.histogram(v[np.isfinite(v)], edges)
    np.testing.assert_array_equal(counts, ref)
    assert below == np.count_nonzero(v < edges[0])
    assert above == np.count_nonzero(v > edges[-1])
