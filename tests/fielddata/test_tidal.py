"""Ebb / flood / slack on the CMAR Long Beach record and on synthetic tides."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.fielddata import tidal

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
M2_HOURS = 12.4206


@pytest.fixture(scope="module")
def cmar():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return eio.read_adcp(
            SAMPLE / "2019-01-17_Long_Beach.txt",
            instrument_height=0.5,
            first_bin_range=1.0,
            bin_size=1.0,
        )


def test_cmar_ebb_and_flood_alternate_semidiurnally(cmar):
    ph = tidal.tidal_phase(cmar)
    assert ph.attrs["axis_variance_fraction"] > 0.95  # a clean rectilinear tidal current
    segs = tidal.phase_segments(ph)
    labels = [s[0] for s in segs]
    assert all(a != b for a, b in zip(labels, labels[1:], strict=False))  # alternate
    assert 50 <= len(segs) <= 60  # ~28 semidiurnal tides in 14.5 days, ebb + flood each
    period = tidal.tidal_period(ph)
    assert period == pytest.approx(M2_HOURS, abs=0.3)  # measured: 12.50 h
    starts = np.array([s[1] for s in segs if s[0] == "flood"])
    mean_period = np.mean(np.diff(starts)) / np.timedelta64(1, "h")
    assert mean_period == pytest.approx(M2_HOURS, abs=0.15)
    # runs last about a quarter to a half of a tidal cycle
    dur = np.array([(s[2] - s[1]) / np.timedelta64(1, "h") for s in segs[1:-1]])
    assert np.median(dur) == pytest.approx(5.6, abs=0.6)
    assert ph.attrs["n_unknown"] == 3  # the out-of-water ensembles
    assert ph.attrs["n_ebb"] + ph.attrs["n_flood"] + ph.attrs["n_slack"] == 2093


def test_flood_is_rising_water(cmar):
    ph = tidal.tidal_phase(cmar)
    depth = cmar["transducer_depth"].values
    rise = np.gradient(depth)
    flood = ph["phase"].values == "flood"
    ebb = ph["phase"].values == "ebb"
    assert np.mean(rise[flood] > 0) > 0.7
    assert np.mean(rise[ebb] < 0) > 0.7


def test_flood_direction_override(cmar):
    auto = tidal.tidal_phase(cmar)
    axis = auto.attrs["flood_axis_direction_deg"]
    same = tidal.tidal_phase(cmar, flood_direction=axis + 30)
    flipped = tidal.tidal_phase(cmar, flood_direction=axis + 180)
    np.testing.assert_allclose(same["u_major"], auto["u_major"])
    np.testing.assert_allclose(flipped["u_major"], -auto["u_major"])
    assert flipped.attrs["n_flood"] == auto.attrs["n_ebb"]
    more_slack = tidal.tidal_phase(cmar, slack_speed=0.15)
    assert more_slack.attrs["n_slack"] > auto.attrs["n_slack"]


def _synthetic(hours: float = 50.0, flood_to: float = 60.0, with_depth: bool = True):
    t = np.datetime64("2020-01-01") + (np.arange(0, hours * 60, 10) * 60).astype("timedelta64[s]")
    h = (t - t[0]) / np.timedelta64(1, "h")
    phase = 2 * np.pi * h / M2_HOURS
    u = 0.6 * np.cos(phase)  # along-axis current, positive towards flood_to
    th = np.deg2rad(flood_to)
    ue = np.repeat((u * np.sin(th))[:, None], 5, 1)
    un = np.repeat((u * np.cos(th))[:, None], 5, 1)
    ds = xr.Dataset(
        {
            "u_east": (("time", "bin"), ue),
            "u_north": (("time", "bin"), un),
            "good": (("time", "bin"), np.ones(ue.shape, bool)),
        },
        coords={"time": t},
    )
    if with_depth:
        ds = ds.assign_coords(transducer_depth=("time", 10 + 1.5 * np.sin(phase)))
    return ds


def test_synthetic_tide_classification():
    ds = _synthetic()
    ph = tidal.tidal_phase(ds, slack_speed=0.1)
    assert ph.attrs["flood_axis_direction_deg"] == pytest.approx(60.0, abs=1e-6)
    u = ds["u_east"].values[:, 0] / np.sin(np.deg2rad(60))
    np.testing.assert_array_equal(ph["phase"].values == "flood", u >= 0.1)
    np.testing.assert_array_equal(ph["phase"].values == "slack", np.abs(u) < 0.1)
    assert tidal.tidal_period(ph) == pytest.approx(M2_HOURS, abs=10 / 60)


def test_errors():
    with pytest.raises(ValueError, match="flood_direction"):
        tidal.tidal_phase(_synthetic(with_depth=False))
    ds = _synthetic()
    ds["good"][:] = False
    with pytest.raises(ValueError, match="good bins"):
        tidal.tidal_phase(ds)
    with pytest.raises(ValueError, match="no variable 'u_east'"):
        tidal.tidal_phase(ds.drop_vars("u_east"))
