"""The validation of a record's blocks: both bands of a known sea, the default prediction."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from estuarywaves.campaign.sensor_predictions import record_skewness, sensor_record
from estuarywaves.campaign.validation import _spectrum_omega, validate_block
from estuarywaves.io import read_elevation
from estuarywaves.records.block_statistics import block_edges, block_statistics
from estuarywaves.seas import spectra
from support.set_down_sea import DEPTH, FS, HI, HS, LO, TP, band_sea, low_pairs, set_down_records

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
RECORDS = {"cdip_067": SAMPLE / "067.20201225_1200.20201225_1600.nc",
           "spotter": SAMPLE / "clallam.spotter-pos-400ms.a1.20210903.160801_first1h.nc"}


@pytest.fixture(scope="module")
def sea():
    return band_sea()


def test_validate_block_reports_both_bands(sea):
    """Given the sea's spectrum (as a spectra file gives it), the low-frequency contribution
    predicted for the block is the set-down of the kernels, the measured one the set-down plus
    the set-up.  From the block's own Welch spectrum (200-s segments: the peak smeared over
    0.005 Hz, a tenth of the band's lower edge) the prediction is lower in magnitude."""
    v = sea.energy
    low = low_pairs(sea)
    c = 2.0 * float(np.abs(sea.a_minus[low]).mean())
    _, lifted = set_down_records(sea, c)
    gap = np.full(8, np.nan)
    eta = np.concatenate([x for s in lifted for x in (s, gap)])
    om = np.linspace(2 * np.pi * 0.055, 2 * np.pi * 0.44, 2000)
    spec = (om / (2 * np.pi), 2 * np.pi * spectra.jonswap(om, HS, 2 * np.pi / TP))
    bv = validate_block(eta, np.isfinite(eta), FS, depth=DEPTH, band=(LO, HI), spectrum=spec,
                        n_realisations=1, n_components=128)
    r = bv.row
    se = r["measured_low_frequency_contribution_se"]
    sigma = r["hs_m"] / 4
    setdown = 6.0 * float(np.sum(np.outer(v, v) * np.where(low, sea.a_minus, 0.0))) / sigma**3
    setup = 6.0 * c * float(np.sum(np.outer(v, v)[low])) / sigma**3
    # the prediction is the continuum integral of the spectrum; the simulated sea is its
    # discretisation on 128 components, whose set-down differs from it by about 1 %
    assert r["predicted_low_frequency_contribution"] == pytest.approx(setdown, rel=0.02)
    assert r["measured_low_frequency_contribution"] == pytest.approx(setdown + setup,
                                                                     abs=3 * se)
    assert r["band_lo_hz"] == LO and r["band_hi_hz"] == HI and not r["suspect"]
    welch = validate_block(eta, np.isfinite(eta), FS, depth=DEPTH, band=(LO, HI),
                           n_realisations=1, n_components=128).row
    assert 0.95 * setdown < welch["predicted_low_frequency_contribution"] < 0.8 * setdown


@pytest.mark.parametrize("name", sorted(RECORDS))
@pytest.mark.filterwarnings("ignore::UserWarning")
def test_default_prediction_converges_between_32_and_1024_components(name):
    rec = read_elevation(RECORDS[name])
    fs = float(rec.attrs["sample_rate_hz"])
    t, eta, good = rec["time"].values, rec["eta"].values, rec["good"].values
    sensor = str(rec.attrs["sensor_kind"])
    tested = 0
    for a, b in block_edges(t, 1800.0)[:3]:
        sel = (t >= a) & (t < b)
        m = block_statistics(eta[sel], good[sel], fs, time=t[sel])
        if not np.isfinite(m.hs) or m.n_good < 0.5 * sel.sum() or m.freq.size < 4:
            continue
        w, s = _spectrum_omega(m.freq, m.density)
        lam = {n: record_skewness(sensor_record(w, s, _uniform(), sensor, n_components=n),
                                  sigma=m.hs / 4) for n in (32, 1024)}
        assert lam[1024] != 0.0
        assert abs(lam[32] / lam[1024] - 1.0) < 0.01, (name, a, lam)
        tested += 1
    assert tested >= 1


def _uniform():
    from estuarywaves.physics.profiles import uniform

    return uniform()
