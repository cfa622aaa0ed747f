"""The strong opposing current example, in its quick mode: blocking and the Doppler step."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.fielddata import frames
from estuarywaves.io.tables import read_table
from support.example_loader import load_example

G = 9.81


@pytest.fixture(scope="module")
def strong(tmp_path_factory):
    out = tmp_path_factory.mktemp("strong")
    mod = load_example("strong_opposing_current")
    assert mod.main(["--quick", "--output", str(out)]) == 0
    return mod, read_table(out / "strong_current.csv"), out


def _row(df, u0, name):
    return df[(df["surface_current_m_s"] == u0) & (df["prediction"] == name)].iloc[0]


def test_blocked_share_is_the_buoy_variance_above_the_blocking_frequency(strong):
    mod, df, _ = strong
    om, dens = mod.buoy_spectrum()
    for u0 in (-2.0, -1.0):
        above = om >= G / (4 * abs(u0))
        w = np.gradient(om)  # the buoy's bins
        share = np.sum((dens * w)[above]) / np.sum(dens * w)
        assert _row(df, u0, "no_shear")["blocked_share"] == pytest.approx(share, abs=0.01)
    assert _row(df, -2.0, "no_shear")["blocked_share"] > frames.BLOCKED_LIMIT
    assert not bool(_row(df, -2.0, "no_shear")["valid"])
    assert _row(df, 1.0, "no_shear")["blocked_share"] == 0


def test_peak_wavenumber_ratios_of_the_issue(strong):
    """8 s waves: k_true/k_engine = 1.56 on −2 m/s, 1.20 on −1 m/s, 0.87 on +1 m/s."""
    _, df, _ = strong
    for u0, ratio in ((-2.0, 1.56), (-1.0, 1.20), (1.0, 0.87)):
        assert _row(df, u0, "no_shear")["kp_over_engine"] == pytest.approx(ratio, abs=0.01)
        assert _row(df, u0, "no_current")["kp_over_engine"] == pytest.approx(1.0, abs=1e-9)


def test_skipping_the_doppler_step_underpredicts_on_an_opposing_current(strong):
    _, df, _ = strong
    for u0 in (-2.0, -1.0):
        uni = _row(df, u0, "no_shear")
        assert uni["skip_error_nb"] < -0.1 and uni["skip_error_mc"] < 0
    # on the −2 m/s jet the shear lowers what the Doppler shift raises; skipping the step
    # still misses the skewness by more than a tenth
    assert abs(_row(df, -2.0, "jet")["skip_error_nb"]) > 0.1
    assert _row(df, -2.0, "no_shear")["skip_error_nb"] < _row(df, -1.0, "no_shear")[
        "skip_error_nb"]
    assert _row(df, 1.0, "no_shear")["skip_error_nb"] > 0  # a following current: over
