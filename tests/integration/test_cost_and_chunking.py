"""Cost estimates before a run, and bounded memory for long frequency arrays."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.campaign import cost
from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from estuarywaves.runtime.chunking import chunked_over
from estuarywaves.runtime.errors import ResourceError


def test_chunked_calls_see_bounded_blocks_and_join_in_order() -> None:
    sizes = []

    @chunked_over(7)
    def square(x, offset=0.0):
        sizes.append(np.size(x))
        return np.asarray(x) ** 2 + offset, np.asarray(x) * 0 + 1

    x = np.arange(30.0).reshape(5, 6)
    y, ones = square(x, offset=1.0)
    assert max(sizes) <= 7 and sum(sizes) == 30
    np.testing.assert_array_equal(y, x**2 + 1.0)
    assert ones.shape == x.shape
    sizes.clear()
    square(np.arange(5.0))
    assert sizes == [5]


def test_dispersion_solve_is_chunked_and_unchanged_by_it() -> None:
    p = P.exponential(2.5, 0.3)
    om = np.linspace(0.5, 2.5, D.solve.chunk_size + 5)
    whole = D.solve.__wrapped__(om, p, 1.0)
    chunked = D.solve(om, p, 1.0)
    for name in ("critical", "converged"):
        np.testing.assert_array_equal(getattr(chunked, name), getattr(whole, name))
    # a block rounds differently in the last bit, nothing more: the secant's weak-shear
    # start integrates every frequency of a call on the same Gauss panels (set by the
    # call's shortest and longest waves), so it moves by round-off with the block
    np.testing.assert_allclose(chunked.k, whole.k, rtol=1e-14)
    np.testing.assert_allclose(chunked.error, whole.error, rtol=1e-4, atol=1e-16)


def test_estimate_scales_and_refuses_what_cannot_fit(monkeypatch) -> None:
    monkeypatch.setattr(cost, "available_memory", lambda: 8 * 2.0**30)
    small = cost.estimate(records=10, samples=40_000, components=128, profiles=2)
    big = cost.estimate(records=10, samples=4_000_000_000, components=128, profiles=2)
    assert big.seconds > 1000 * small.seconds
    small.check()
    with pytest.raises(ResourceError, match=r"needs about .* GiB .* more than the 8\.0 GiB"):
        big.check(what="this")
    big.check(force=True)
    assert "estimate:" in small.describe() and "available 8.0 GiB" in small.describe()
    # the simulation default: 16 ω_max/ω_p samples per peak period
    assert cost.samples_per_record(897, None, 2.6) == int(np.ceil(897 * 16 * 2.6)) + 1
    assert cost.format_seconds(30) == "30 s" and cost.format_seconds(7200) == "2.0 h"
    assert cost.format_bytes(3 * 2**30) == "3.0 GiB"




def test_long_records_are_synthesised_in_blocks() -> None:
    """Blocks of a long record agree with the direct double sum as the whole record does."""
    from estuarywaves.seas import random_sea
    from estuarywaves.seas.synthesis import elevation_direct

    n = random_sea.elevation.chunk_size + 1000
    t = np.arange(n) * 0.1
    omega = np.linspace(0.8, 1.6, 6)
    amp = np.full(6, 0.02)
    phase = np.linspace(0.0, 3.0, 6)
    ap = 0.25 * (omega[:, None] ** 2 + omega[None, :] ** 2)
    am = -0.25 * np.abs(omega[:, None] ** 2 - omega[None, :] ** 2)
    whole = random_sea.elevation.__wrapped__(t, omega, amp, phase, kernels=(ap, am))
    blocks = random_sea.elevation(t, omega, amp, phase, kernels=(ap, am))
    idx = np.array([0, 1, 1000, n // 2, random_sea.elevation.chunk_size, n - 10, n - 1])
    direct = elevation_direct(t[idx], omega, amp, phase, ap, am)
    for a, b, d in zip(blocks, whole, direct, strict=True):
        assert a.shape == (n,)
        scale = np.abs(b).max()
        np.testing.assert_allclose(a[idx], d, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(b[idx], d, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-8 * scale)


def test_validity_flags_in_the_python_api() -> None:
    from estuarywaves.campaign.shear_effect import ProfileResult

    base = dict(profile="p", kp_shift=0.0, delta_max=0.0, surface_shear=0.0, a_plus_mm=0.5,
                nb_skewness=0.1, nb_rogue=1e-4)
    assert ProfileResult(steepness=0.14, **base).validity == ""
    assert "outside second-order theory" in ProfileResult(steepness=0.35, **base).validity
    assert "breaking limit" in ProfileResult(steepness=0.9, **base).validity
    flags = ProfileResult(steepness=0.1, critical_pairs=12, critical_energy=0.0015, **base)
    assert flags.validity == ("12 critical-layer pair(s) omitted from the kernels "
                              "(0.15% of the pair energy)")
    assert "invalid: no wave" in ProfileResult(steepness=np.nan, error="no wave", **base).validity
    assert "validity" not in flags.as_row()


def _small_sea(n: int = 24):
    from estuarywaves.seas import random_sea, spectra

    w = spectra.omega_grid(1.0, 4001)
    s = spectra.jonswap(w, 0.28, 1.0)
    wi, _, _ = random_sea.equal_energy_components(w, s, n)
    k = wi**2
    kern = ((k[:, None] + k[None, :]) / 4, -np.abs(k[:, None] - k[None, :]) / 4)
    return random_sea.sea_state(w, s, n_components=n, g=1.0, kernels=kern)


@pytest.mark.parametrize("finufft", [False, True])
@pytest.mark.parametrize("block", [77, 1000, 1024, 4999])
def test_synthesis_in_time_blocks_equals_one_transform(finufft, block, monkeypatch) -> None:
    """Blocks of ``block`` samples: the one-transform record within the NUFFT tolerance, with
    the kept kernel values and with FINUFFT (the transform of point sets too large to keep)."""
    from estuarywaves.seas import random_sea, synthesis
    from estuarywaves.seas.synthesis import Synthesizer

    if finufft:
        monkeypatch.setattr(synthesis, "PLAN_MEMORY", 0)
    sea = _small_sea()
    a, th = random_sea.random_components(sea, 3, 0)
    t = 3.0 + 0.1 * np.arange(5001)
    whole = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus)
    assert not whole.blocked
    blocks = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus, block=block)
    assert (whole._real is None) == finufft
    assert blocks.blocked
    for x, y in zip(blocks(a, th), whole(a, th), strict=True):
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-11 * sea.hs)
    np.testing.assert_allclose(blocks.linear(a, th), whole.linear(a, th), rtol=0,
                               atol=1e-11 * sea.hs)
    lin, none = next(iter(blocks.iter_blocks(a, th, linear_only=True)))[1:]
    assert none is None and lin.size == min(block, t.size)


def test_synthesis_in_time_blocks_on_irregular_times() -> None:
    from estuarywaves.seas import random_sea
    from estuarywaves.seas.synthesis import Synthesizer, elevation_direct

    sea = _small_sea()
    a, th = random_sea.random_components(sea, 3, 1)
    t = np.sort(np.random.default_rng(5).uniform(0.0, 400.0, 3000))
    blocks = Synthesizer(t, sea.omega, sea.a_plus, sea.a_minus, block=700)
    assert blocks.blocked and blocks.dt is None
    direct = elevation_direct(t, sea.omega, a, th, sea.a_plus, sea.a_minus)
    for x, y in zip(blocks(a, th), direct, strict=True):
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-11 * sea.hs)


def test_ensemble_statistics_unchanged_by_time_blocks() -> None:
    from estuarywaves.seas import ensemble

    sea = _small_sea()
    runs = [ensemble.run_ensemble(sea, 3, 600.0, 0.1, seed=4, workers=1, time_block=b)
            for b in (None, 1000)]
    for series in ("linear", "nonlinear"):
        one, blocked = (getattr(r, series) for r in runs)
        for key, value in one.moments.items():
            np.testing.assert_allclose(blocked.moments[key], value, rtol=1e-9, atol=1e-12)
        for hist in ("elevation", "maxima", "crests"):
            np.testing.assert_array_equal(getattr(blocked, hist).counts,
                                          getattr(one, hist).counts)
        assert (blocked.n_crests, blocked.n_rogue) == (one.n_crests, one.n_rogue)


@pytest.mark.parametrize("block", [3, 50, 997, 4096])
def test_block_summary_equals_the_summary_of_the_whole_record(block) -> None:
    from estuarywaves.seas import random_sea, record_statistics
    from estuarywaves.seas.block_summary import BlockSummary
    from estuarywaves.seas.ensemble import StatisticsOptions

    sea = _small_sea()
    a, th = random_sea.random_components(sea, 2, 0)
    t = 0.1 * np.arange(6000)
    z1, z2 = random_sea.elevation(t, sea.omega, a, th, kernels=(sea.a_plus, sea.a_minus))
    z = z1 + z2
    opts = StatisticsOptions()
    edges = (opts.elevation_edges, opts.maxima_edges, opts.crest_edges)
    whole = record_statistics.summarise_record(z, sea.sigma, sea.hs, *edges)
    acc = BlockSummary(sea.sigma, sea.hs, *edges)
    for s in range(0, z.size, block):
        acc.add(z[s:s + block])
    parts = acc.result()
    assert parts.n == whole.n and (parts.n_crests, parts.n_rogue) == (whole.n_crests,
                                                                      whole.n_rogue)
    np.testing.assert_array_equal(parts.maxima, whole.maxima)
    np.testing.assert_array_equal(parts.crest_values, whole.crest_values)
    for hist in ("elevation_counts", "maxima_counts", "crest_counts"):
        h, w = getattr(parts, hist), getattr(whole, hist)
        np.testing.assert_array_equal(h.counts, w.counts)
        assert (h.below, h.above) == (w.below, w.above)
    np.testing.assert_allclose(parts.sums, whole.sums, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(parts.skew_kurt, whole.skew_kurt, rtol=1e-12)


def test_estimate_counts_one_time_block_of_a_long_record() -> None:
    from estuarywaves.seas.synthesis import TIME_BLOCK

    short = cost.estimate(records=1, samples=TIME_BLOCK, components=128, profiles=1)
    long_ = cost.estimate(records=1, samples=40 * TIME_BLOCK, components=128, profiles=1)
    grown = long_.peak_bytes - short.peak_bytes
    assert grown == pytest.approx(40 * TIME_BLOCK * cost.BYTES_PER_RECORD_SAMPLE)
    assert grown < 39 * TIME_BLOCK * cost.BYTES_PER_SAMPLE / 3


def test_estimate_counts_the_kernel_values_of_the_synthesis() -> None:
    # 8 bytes × kernel width 18 (tolerance 1e-13) for each of the N + N² transform points, until
    # they would exceed PLAN_MEMORY (then FINUFFT, which keeps none)
    from estuarywaves.campaign import cost
    from estuarywaves.seas.synthesis import PLAN_MEMORY

    def peak(n: int) -> float:
        return cost.estimate(records=1, samples=1000, components=n, profiles=1).peak_bytes

    base = lambda n: cost.BASE_BYTES + 1000 * cost.BYTES_PER_SAMPLE + n * n * cost.BYTES_PER_PAIR  # noqa: E731
    assert peak(512) - base(512) == 8 * 18 * (512 + 512**2)
    big = 1024
    assert 8 * 18 * (big + big**2) > PLAN_MEMORY and peak(big) == base(big)
