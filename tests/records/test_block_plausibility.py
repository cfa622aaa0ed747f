"""Plausibility of whole blocks: planted buoy excursions are suspect, real extreme crests are not.

The sea is linear and Gaussian (as tests/records/test_block_statistics.py builds it), 2 h at 2 Hz;
the excursions are troughs of 2 Hs lasting 2 to 5 s (a smooth half-cosine dip, which the
sample spike test passes); the real crests are NewWave groups focused to 2 and 2.5 Hs.
"""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.campaign.validation import validate_record
from estuarywaves.records.block_plausibility import block_plausibility, troughs
from estuarywaves.records.block_statistics import block_statistics
from estuarywaves.records.qc import qc_masks

FS, HS, TP = 2.0, 2.0, 10.0


def _linear_sea(n, seed):
    rng = np.random.default_rng(seed)
    f = np.fft.rfftfreq(n, 1 / FS)
    s = np.where(f > 0, np.exp(-1.25 * (TP * np.maximum(f, 1e-9)) ** -4)
                 * np.maximum(f, 1e-9) ** -5, 0.0)
    c = (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) * np.sqrt(s)
    z = np.fft.irfft(c, n)
    return z * HS / (4 * z.std())


def _focused_crest(z, at, crest):
    n = z.size
    f = np.fft.rfftfreq(n, 1 / FS)
    s = np.where(f > 0, np.exp(-1.25 * (TP * np.maximum(f, 1e-9)) ** -4)
                 * np.maximum(f, 1e-9) ** -5, 0.0)
    acf = np.roll(np.fft.irfft(s, n), at)
    return z + (crest - z[at]) * acf / acf.max()


def _dip(z, at, depth, seconds):
    m = max(2, int(round(seconds * FS)))
    out = z.copy()
    shape = np.sin(np.pi * (np.arange(m) + 0.5) / m)
    out[at:at + m] = out[at:at + m] * (1 - shape) - depth * shape
    return out


def _stats(z):
    good = np.ones(z.size, bool)
    return block_statistics(z, good, FS)


def _check(z, kp=None):
    m = _stats(z)
    return block_plausibility(m.segments, FS, m.hs, m.crests, m.kurtosis, m.kurtosis_se, kp=kp)


def test_troughs_are_the_minima_between_down_and_up_crossings():
    t = np.arange(400) / FS
    z = np.sin(2 * np.pi * t / 10.0) * np.where(t < 100, 1.0, 2.0)
    tr = troughs(z)
    assert tr.size == 19
    np.testing.assert_allclose(tr[:9], 1.0, rtol=1e-2)
    np.testing.assert_allclose(tr[-9:], 2.0, rtol=1e-2)


@pytest.mark.parametrize("seconds", [2.0, 3.5, 5.0])
def test_planted_troughs_of_two_hs_are_suspect(seconds):
    z = _linear_sea(int(1800 * FS), 3)
    bad = _dip(z, 1500, 2.0 * HS, seconds)
    # smooth enough for the sample tests: the spike test passes it
    assert not qc_masks(bad, FS)["spike"][1490:1520].any()
    p = _check(bad)
    assert p.suspect
    assert p.counts["trough"] >= 1 and p.counts["excursion"] >= 1
    assert "trough" in p.reason and "excursion" in p.reason


@pytest.mark.parametrize("crest", [2.0, 2.5])
def test_real_crests_of_two_to_two_and_a_half_hs_are_not_suspect(crest):
    z = _linear_sea(int(1800 * FS), 4)
    hs = HS
    for _ in range(4):   # the group raises the block's Hs: focus on the block's own
        good = _focused_crest(z, 1800, crest * hs)
        hs = _stats(good).hs
    m = _stats(good)
    assert m.largest_crest_over_hs == pytest.approx(crest, rel=0.03)
    assert m.kurtosis > 3.5   # one such crest raises the block's kurtosis
    p = _check(good, kp=(2 * np.pi / TP) ** 2 / 9.81)
    assert not p.suspect, p.reason


def test_a_gaussian_sea_passes_every_test():
    for seed in range(4):
        p = _check(_linear_sea(int(1800 * FS), 10 + seed), kp=(2 * np.pi / TP) ** 2 / 9.81)
        assert not p.suspect, p.reason
        assert sum(p.counts.values()) == 0


def test_jumps_and_kurtosis_far_beyond_the_steepness_are_suspect():
    z = _linear_sea(int(1800 * FS), 5)
    jumps = z.copy()
    jumps[100::300] += 0.8 * HS   # one-sample jumps of 1.6 m at 2 Hz: 12.8 m/s² at each
    p = _check(jumps)
    assert p.counts["acceleration"] > 10 and "accelerate" in p.reason
    heavy = z * np.where(np.arange(z.size) % 600 < 60, 3.0, 0.8)   # bursts: kurtosis ≈ 8
    p = _check(heavy, kp=(2 * np.pi / TP) ** 2 / 9.81)
    assert p.counts["kurtosis"] == 1


def test_pooled_statistics_leave_out_suspect_blocks_and_say_so():
    import xarray as xr

    n = int(4 * 1800 * FS)
    z = _linear_sea(n, 6)
    z = _dip(z, int(1800 * FS) + 900, 2.0 * HS, 3.0)        # in the second block
    z = _focused_crest(z, int(2 * 1800 * FS) + 1800, 2.3 * HS)  # a real crest in the third
    t = np.datetime64("2024-01-01T00:00", "ns") + (np.arange(n) * 5e8).astype("timedelta64[ns]")
    rec = xr.Dataset({"eta": ("time", z), "good": ("time", np.ones(n, bool))},
                     coords={"time": t},
                     attrs={"sample_rate_hz": FS, "sensor_kind": "fixed", "n_samples": n,
                            "source_file": "synthetic"})
    res = validate_record(rec, depth=None, n_realisations=1, n_components=32)
    b = res.blocks
    assert list(b["suspect"]) == [False, True, False, False]
    assert res.power["n_suspect_blocks"] == 1 and res.power["n_pooled_blocks"] == 3
    assert (res.pooled["n_blocks"] == 3).all()
    assert "1 of 4 valid blocks are suspect" in res.summary
    assert "left out of the pooled statistics" in res.summary
    every = validate_record(rec, depth=None, n_realisations=1, n_components=32,
                            include_suspect=True)
    assert (every.pooled["n_blocks"] == 4).all()
