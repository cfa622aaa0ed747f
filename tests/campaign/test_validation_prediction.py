"""The default prediction of ``validate`` is converged in the number of components.

On the shared CDIP 067 (Datawell waverider) and Spotter records, every block's
leading-order skewness for the record's sensor, from the block's full-band Welch spectrum,
moves by less than 1 % between 32 and 1024 components.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from estuarywaves.campaign.sensor_predictions import record_skewness, sensor_record
from estuarywaves.campaign.validation import _spectrum_omega
from estuarywaves.io import read_elevation
from estuarywaves.records.block_statistics import block_edges, block_statistics

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
RECORDS = {"cdip_067": SAMPLE / "067.20201225_1200.20201225_1600.nc",
           "spotter": SAMPLE / "clallam.spotter-pos-400ms.a1.20210903.160801_first1h.nc"}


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
