"""QC and measured block statistics: synthetic records with known answers, the CDIP file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from scipy.integrate import trapezoid

from estuarywaves.records.block_statistics import block_statistics, moment_standard_errors
from estuarywaves.records.qc import qc_masks

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
CDIP = SAMPLE / "067.20201225_1200.20201225_1600.nc"


def _linear_sea(n, fs, seed, hs=2.0, tp=10.0):
    rng = np.random.default_rng(seed)
    f = np.fft.rfftfreq(n, 1 / fs)
    s = np.where(f > 0, np.exp(-1.25 * (tp * np.maximum(f, 1e-9)) ** -4) *
                 np.maximum(f, 1e-9) ** -5, 0.0)
    c = (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) * np.sqrt(s)
    z = np.fft.irfft(c, n)
    return z * hs / (4 * z.std())


def test_qc_keeps_good_data_and_catches_spikes_flats_and_jumps():
    fs = 2.0
    z = _linear_sea(4 * 3600 * 2, fs, 1)
    m = qc_masks(z, fs)
    assert sum(int(v.sum()) for v in m.values()) == 0  # 4 h of a Gaussian sea: nothing
    bad = z.copy()
    spikes = np.array([1000, 5000, 9000, 20000])
    bad[spikes] += 5.0  # 10 sigma: far beyond any crest of this sea (its largest: 4.3 sigma)
    bad[12000:12020] = bad[12000]  # a 10-s flat run
    m = qc_masks(bad, fs)
    assert set(np.flatnonzero(m["spike"])) == set(spikes)
    assert m["flat"][12000:12020].all() and m["flat"].sum() == 20
    assert not m["acceleration"][spikes].any()  # a spike is counted once


def _focused_crest(z, fs, tp, crest):
    """``z`` with a NewWave group (the autocorrelation of its spectrum) focused at its middle
    whose crest there is ``crest``, m: a real, smooth, extreme wave."""
    n = z.size
    f = np.fft.rfftfreq(n, 1 / fs)
    s = np.where(f > 0, np.exp(-1.25 * (tp * np.maximum(f, 1e-9)) ** -4)
                 * np.maximum(f, 1e-9) ** -5, 0.0)
    acf = np.roll(np.fft.irfft(s, n), n // 2)
    return z + (crest - z[n // 2]) * acf / acf.max()


@pytest.mark.parametrize(("fs", "tp"), [(1.0, 6.0), (1.28, 5.0), (1.28, 8.0), (4.0, 10.0),
                                        (10.0, 4.0)])
def test_spike_test_keeps_rogue_crests_and_catches_spikes(fs, tp):
    """Crests of 2 and 2.5 Hs (8σ and 10σ, above the candidate level 6σ) are smooth and kept,
    at 1 to 10 Hz and five or more samples a peak period, in a sea of steepness
    Hs/L_p = 1/60 (the crest of 2.5 Hs has k_p η = 0.26, below breaking); spikes of one
    sample and of two, 11σ (so that each stands 6σ above the median wherever it falls: the
    sea's own extremes reach 4.5σ), at random places of the same record are caught, each one."""
    hs = 9.81 * tp**2 / (2 * np.pi) / 60
    z = _linear_sea(int(3600 * fs), fs, 5, hs=hs, tp=tp)
    for crest in (2.0, 2.5):
        m = qc_masks(_focused_crest(z, fs, tp, crest * hs), fs)
        assert not m["spike"].any(), crest
        assert not m["acceleration"].any(), crest
    rng = np.random.default_rng(2)
    bad = z.copy()
    sigma = z.std()
    space = int(150 * fs)
    starts = np.arange(space, z.size - space, space)
    two = rng.uniform(size=starts.size) < 0.5
    sign = np.where(rng.uniform(size=starts.size) < 0.5, -1.0, 1.0)
    expected = []
    for i, pair, sg in zip(starts, two, sign, strict=True):
        if pair:
            bad[i:i + 2] += sg * 11 * sigma
            expected += [i, i + 1]
        else:
            bad[i] += sg * 11 * sigma
            expected.append(i)
    m = qc_masks(bad, fs)
    flagged = set(np.flatnonzero(m["spike"] | m["acceleration"]))
    assert set(expected) <= flagged
    assert set(np.flatnonzero(m["spike"])) <= set(expected)


def test_skewness_se_against_block_bootstrap():
    fs, n = 2.0, 3600 * 2
    z = _linear_sea(n * 40, fs, 7)
    se3, se4, _ = moment_standard_errors([z[:n] - z[:n].mean()], fs)
    # the spread over 40 independent records of the same process
    sk = [block_statistics(z[i * n:(i + 1) * n], np.ones(n, bool), fs).skewness
          for i in range(40)]
    # moving-block bootstrap of one record, blocks of 2 min
    rng = np.random.default_rng(0)
    b = int(120 * fs)
    rec = z[:n] - z[:n].mean()
    boot = []
    for _ in range(300):
        starts = rng.integers(0, n - b, n // b)
        x = np.concatenate([rec[s:s + b] for s in starts])
        x = x - x.mean()
        boot.append(np.mean(x**3) / np.mean(x**2) ** 1.5)
    assert se3 == pytest.approx(np.std(sk, ddof=1), rel=0.35)
    assert se3 == pytest.approx(np.std(boot, ddof=1), rel=0.3)


def test_welch_spectrum_against_cdip_energy_density():
    from estuarywaves.io import read_elevation

    ds = read_elevation(CDIP)
    wave = xr.open_dataset(CDIP, group="Wave")
    t = ds["time"].values
    a, b = wave["TimeBounds"].values[0]
    sel = (t >= a) & (t < b)
    s = block_statistics(ds["eta"].values[sel], ds["good"].values[sel], 1.28, time=t[sel])
    f, e = wave["f"].values, wave["EnergyDensity"].values[0]
    band = (f > 0.04) & (f < 0.4)
    ours = np.interp(f[band], s.freq, s.density)
    m0_ours = trapezoid(ours, f[band])
    m0_cdip = np.sum(e[band] * wave["Bandwidth"].values[band])
    assert m0_ours == pytest.approx(m0_cdip, rel=0.06)
    assert np.corrcoef(ours, e[band])[0, 1] > 0.9
    assert s.dof > 20
    assert s.hs == pytest.approx(float(wave["Hs"].values[0]), abs=0.03)
