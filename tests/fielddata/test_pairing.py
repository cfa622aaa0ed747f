"""Pairing spectra and profiles in time; direction conventions of the projection."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.fielddata import mean_wave_direction, pair, pairing
from estuarywaves.fielddata.pairing import along_wave_component, pair_indices, propagation_direction
from support.field_times import minutes_after_t0

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
T0 = np.datetime64("2020-01-01T00:00", "ns")


def _t(minutes):
    return T0 + (np.asarray(minutes, dtype=float) * 60e9).astype("timedelta64[ns]")


def test_nearest_within_tolerance():
    src = _t(np.arange(0, 300, 10))
    tgt = _t([0, 4, 6, 14.9, 291, 305, 330, -20])
    idx = pairing.pair_indices(tgt, src, tolerance="5min")
    np.testing.assert_array_equal(idx, [0, 0, 1, 1, 29, -1, -1, -1])
    idx = pairing.pair_indices(tgt, src, tolerance=60.0)  # seconds
    np.testing.assert_array_equal(idx, [0, -1, -1, -1, 29, -1, -1, -1])


def test_never_across_a_gap():
    src = _t(np.r_[np.arange(0, 60, 10), np.arange(180, 240, 10)])  # gap 50 -> 180 min
    tgt = _t([52, 58, 100, 175, 178, 200])
    idx = pairing.pair_indices(tgt, src, tolerance="2h")
    # inside the gap only within half the nominal spacing (5 min) of its ends
    np.testing.assert_array_equal(idx, [5, -1, -1, 6, 6, 8])
    # before the first and after the last profile likewise
    idx = pairing.pair_indices(_t([-4, -6, 234, 236]), src, tolerance="2h")
    np.testing.assert_array_equal(idx, [0, -1, 11, -1])
    # a user max_gap longer than the gap lets the tolerance decide
    idx = pairing.pair_indices(tgt, src, tolerance="2h", max_gap="3h")
    np.testing.assert_array_equal(idx, [5, 5, 5, 6, 6, 8])


def test_pair_datasets_counts_unpaired():
    spec = xr.Dataset(coords={"time": _t(np.arange(0, 600, 60))}, attrs={"time_zone": "UTC"})
    adcp = xr.Dataset(
        coords={"time": _t(np.r_[np.arange(0, 200, 10), np.arange(400, 600, 10)])},
        attrs={"time_zone": "UTC"},
    )
    with pytest.warns(RuntimeWarning, match="3 of 10 spectra"):
        p = pairing.pair(spec, adcp, tolerance="10min")
    assert p.attrs["n_unpaired"] == 3 and p.attrs["n_paired"] == 7
    np.testing.assert_array_equal(p["paired"].values, [1, 1, 1, 1, 0, 0, 0, 1, 1, 1])
    assert np.all(np.abs(p["dt"].values[p["paired"].values]) <= 600)


def test_pair_refuses_unknown_time_zones():
    spec = eio.read_spectra(SAMPLE / "ndbc_swden_data.txt")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        local = eio.read_adcp(
            SAMPLE / "2019-01-17_Long_Beach.txt",
            instrument_height=0.5,
            first_bin_range=1.0,
            bin_size=1.0,
        )
    with pytest.raises(ValueError, match=r"adcp times .*Long_Beach.*timezone=.*\[adcp\] timezone"):
        pairing.pair(spec, local)
    naive = xr.Dataset(coords={"time": _t([0, 60])})
    with pytest.raises(ValueError, match=r"spectra times .*\[spectra\] timezone"):
        pairing.pair(naive, local)
    utc = local.assign_attrs(time_zone="UTC")
    with pytest.warns(RuntimeWarning):
        assert pairing.pair(spec, utc).attrs["n_paired"] == 0


def test_direction_conventions():
    # waves from the north travel south: a current going south (u_north < 0) follows them
    assert pairing.propagation_direction(0.0) == 180.0
    assert pairing.along_wave_component(0.0, -1.0, 0.0) == pytest.approx(1.0)
    assert pairing.along_wave_component(0.0, 1.0, 0.0) == pytest.approx(-1.0)
    # waves from the west (270) travel east: an eastward current follows them
    assert pairing.along_wave_component(0.5, 0.0, 270.0) == pytest.approx(0.5)
    assert pairing.along_wave_component(0.5, 0.0, 90.0) == pytest.approx(-0.5)
    # a current across the waves has no along-wave component
    assert pairing.along_wave_component(1.0, 0.0, 0.0) == pytest.approx(0.0, abs=1e-15)
    u = pairing.along_wave_component(
        np.ones((3, 4)), np.zeros((3, 4)), np.array([270.0, 0, 90])[:, None]
    )
    np.testing.assert_allclose(u[:, 0], [1.0, 0.0, -1.0], atol=1e-15)


def test_mean_wave_direction():
    f = np.array([0.1, 0.2, 0.3])
    ds = xr.Dataset(
        {
            "efth": (("time", "freq"), [[1.0, 1.0, 0.0], [1.0, 3.0, np.nan]]),
            "dir": (("time", "freq"), [[350.0, 10.0, 180.0], [90.0, 180.0, 0.0]]),
        },
        coords={"time": _t([0, 60]), "freq": f},
    )
    md = pairing.mean_wave_direction(ds).values
    assert md[0] == pytest.approx(0.0, abs=1e-9) or md[0] == pytest.approx(360.0, abs=1e-9)
    assert md[1] == pytest.approx(np.rad2deg(np.arctan2(1.0, -3.0)) % 360)
    real = pairing.mean_wave_direction(eio.read_spectra(SAMPLE / "41010.data_spec"))
    assert real.notnull().all() and float(real.min()) >= 0 and float(real.max()) < 360
    with pytest.raises(ValueError, match="no 'dir'"):
        pairing.mean_wave_direction(eio.read_spectra(SAMPLE / "ndbc_swden_data.txt"))


def test_along_wave_profile_on_cmar():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(
            SAMPLE / "2019-01-17_Long_Beach.txt",
            instrument_height=0.5,
            first_bin_range=1.0,
            bin_size=1.0,
        )
    z, u = pairing.along_wave_profile(ds, 100, wave_dir_from=0.0)
    e = ds.isel(time=100)
    good = e["good"].values
    np.testing.assert_allclose(z, e["z"].values[good])
    np.testing.assert_allclose(u, -e["u_north"].values[good])
    with pytest.raises(ValueError, match="no bin that passes QC"):
        pairing.along_wave_profile(ds, 0, 0.0)  # out of the water


def test_current_along_waves_at_thirty_degrees():
    # waves from 30° travel towards 210°
    assert propagation_direction(30.0) == pytest.approx(210.0)
    th = np.deg2rad(210.0)
    # a current of 1 m/s going to 210° (compass) follows the waves at full speed
    assert along_wave_component(np.sin(th), np.cos(th), 30.0) == pytest.approx(1.0)
    # going to 30° it opposes them
    assert along_wave_component(np.sin(np.deg2rad(30)), np.cos(np.deg2rad(30)), 30.0) == (
        pytest.approx(-1.0)
    )
    # going to 120° (across) it has none
    assert along_wave_component(np.sin(np.deg2rad(120)), np.cos(np.deg2rad(120)), 30.0) == (
        pytest.approx(0.0, abs=1e-12)
    )
    # a pure eastward current on waves from 30°: u_E sin 210° = −0.5
    assert along_wave_component(1.0, 0.0, 30.0) == pytest.approx(-0.5)
    assert along_wave_component(0.0, 1.0, 30.0) == pytest.approx(-np.sqrt(3) / 2)


def test_mean_wave_direction_is_a_compass_bearing_coming_from():
    ds = xr.Dataset(
        {
            "efth": (("time", "freq"), [[1.0, 1.0], [1.0, 0.0]]),
            "dir": (("time", "freq"), [[20.0, 40.0], [300.0, 100.0]]),
        },
        coords={"time": minutes_after_t0([0, 30]), "freq": [0.1, 0.2]},
    )
    md = mean_wave_direction(ds)
    np.testing.assert_allclose(md.values, [30.0, 300.0], atol=1e-9)
    assert md.attrs["standard_name"] == "sea_surface_wave_from_direction"


def test_pairing_tie_goes_to_the_earlier_profile():
    src = minutes_after_t0([0, 10, 20, 30])
    idx = pair_indices(minutes_after_t0([5, 15, 25]), src, tolerance="10min")
    np.testing.assert_array_equal(idx, [0, 1, 2])


def test_pairing_tolerance_is_inclusive():
    src = minutes_after_t0(np.arange(0, 120, 20))
    idx = pair_indices(minutes_after_t0([3, 7, 103]), src, tolerance="3min")
    np.testing.assert_array_equal(idx, [0, -1, 5])
    # floats are seconds
    idx = pair_indices(minutes_after_t0([3, 3.01]), src, tolerance=180.0)
    np.testing.assert_array_equal(idx, [0, -1])


def test_pairing_past_the_record_ends_within_exactly_half_the_spacing():
    src = minutes_after_t0(np.arange(0, 60, 10))  # nominal spacing 10 min, last at 50
    idx = pair_indices(minutes_after_t0([-5, -5.01, 55, 55.01]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [0, -1, 5, -1])


def test_pairing_gap_threshold_is_three_spacings_and_exclusive():
    # a 30 min interval is exactly 3 × the 10 min spacing: not a gap
    src = minutes_after_t0([0, 10, 20, 50, 60, 70])
    idx = pair_indices(minutes_after_t0([35]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [2])
    # a 31 min interval is a gap
    src = minutes_after_t0([0, 10, 20, 51, 61, 71])
    idx = pair_indices(minutes_after_t0([35]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [-1])


def test_pair_dt_is_profile_minus_spectrum():
    spec = xr.Dataset(coords={"time": minutes_after_t0([4, 16])}, attrs={"time_zone": "UTC"})
    adcp = xr.Dataset(coords={"time": minutes_after_t0([0, 10, 20])}, attrs={"time_zone": "UTC"})
    p = pair(spec, adcp, tolerance="10min")
    np.testing.assert_array_equal(p["profile_index"].values, [0, 2])
    np.testing.assert_allclose(p["dt"].values, [-240.0, 240.0])
