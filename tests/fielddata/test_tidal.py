"""Ebb / flood / slack on the CMAR Long Beach record and on synthetic tides."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.fielddata import tidal, tidal_phase
from support.field_times import minutes_after_t0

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


def _tide(flood_to: float, *, n_bins: int = 4, amplitude: float = 0.8) -> xr.Dataset:
    """A rectilinear tidal current along ``flood_to`` (compass, going to), no water level."""
    t = minutes_after_t0(np.arange(0, 30 * 60, 15))
    h = (t - t[0]) / np.timedelta64(1, "h")
    u = amplitude * np.cos(2 * np.pi * h / M2_HOURS)  # > 0: towards flood_to
    th = np.deg2rad(flood_to)
    ue = np.repeat((u * np.sin(th))[:, None], n_bins, 1)
    un = np.repeat((u * np.cos(th))[:, None], n_bins, 1)
    return xr.Dataset(
        {
            "u_east": (("time", "bin"), ue),
            "u_north": (("time", "bin"), un),
            "good": (("time", "bin"), np.ones(ue.shape, bool)),
        },
        coords={"time": t},
    )


@pytest.mark.parametrize("bearing", [30.0, 120.0, 300.0])
def test_flood_direction_is_a_compass_bearing_going_to(bearing):
    # the flood goes to `bearing` (clockwise from north); the user says so
    ds = _tide(bearing)
    ph = tidal_phase(ds, flood_direction=bearing)
    along = ds["u_east"].values[:, 0] * np.sin(np.deg2rad(bearing)) + ds["u_north"].values[
        :, 0
    ] * np.cos(np.deg2rad(bearing))
    np.testing.assert_allclose(ph["u_major"].values, along, atol=1e-12)
    assert ph.attrs["flood_axis_direction_deg"] == pytest.approx(bearing, abs=1e-9)
    # the first ensemble flows towards the bearing at full strength: flood
    assert ph["phase"].values[0] == "flood"


@pytest.mark.parametrize("bearing", [30.0, 120.0, 300.0])
def test_flood_direction_opposite_the_flow_makes_it_ebb(bearing):
    ds = _tide(bearing)
    ph = tidal_phase(ds, flood_direction=(bearing + 180.0) % 360.0)
    assert ph["phase"].values[0] == "ebb"
    assert ph.attrs["flood_axis_direction_deg"] == pytest.approx((bearing + 180.0) % 360.0,
                                                                 abs=1e-9)


def test_minor_component_is_ninety_degrees_clockwise_of_the_flood():
    # flood to 30°; a cross current towards 120° (90° clockwise) is a positive u_minor
    ds = _tide(30.0)
    th = np.deg2rad(120.0)
    ds["u_east"] = ds["u_east"] + 0.1 * np.sin(th)
    ds["u_north"] = ds["u_north"] + 0.1 * np.cos(th)
    ph = tidal_phase(ds, flood_direction=30.0)
    np.testing.assert_allclose(ph["u_minor"].values, 0.1, atol=1e-9)


def test_slack_threshold_is_inclusive_for_flood_and_ebb():
    # an eastward flood on one bin: u_major is the east current exactly
    u = np.array([0.25, -0.25, 0.2499999, -0.2499999, 0.5, -0.5, 0.0])
    ds = xr.Dataset(
        {
            "u_east": (("time", "bin"), u[:, None]),
            "u_north": (("time", "bin"), np.zeros((u.size, 1))),
            "good": (("time", "bin"), np.ones((u.size, 1), bool)),
        },
        coords={"time": minutes_after_t0(np.arange(u.size) * 10.0)},
    )
    ph = tidal_phase(ds, flood_direction=90.0, slack_speed=0.25, min_good_bins=1)
    np.testing.assert_array_equal(ph["u_major"].values, u)
    assert list(ph["phase"].values) == [
        "flood", "ebb", "slack", "slack", "flood", "ebb", "slack",
    ]
    np.testing.assert_array_equal(ph["phase_code"].values, [1, -1, 0, 0, 1, -1, 0])


def test_min_good_bins_is_inclusive():
    ds = _tide(30.0, n_bins=3)
    good = ds["good"].values.copy()
    good[0, 2] = False  # ensemble 0 keeps 2 good bins, the others 3
    ds["good"] = (("time", "bin"), good)
    ph = tidal_phase(ds, flood_direction=30.0, min_good_bins=3)
    assert ph["phase"].values[0] == "unknown"
    assert ph["phase"].values[1] != "unknown"
    assert int(ph["n_good_bins"].values[1]) == 3
