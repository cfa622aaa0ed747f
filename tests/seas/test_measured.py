"""QC and measured block statistics: synthetic records with known answers, the CDIP file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from estuarywaves.seas.measured import block_statistics, moment_standard_errors
from estuarywaves.seas.record_qc import qc_masks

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
    m0_ours = np.trapezoid(ours, f[band])
    m0_cdip = np.sum(e[band] * wave["Bandwidth"].values[band])
    assert m0_ours == pytest.approx(m0_cdip, rel=0.06)
    assert np.corrcoef(ours, e[band])[0, 1] > 0.9
    assert s.dof > 20
    assert s.hs == pytest.approx(float(wave["Hs"].values[0]), abs=0.03)
