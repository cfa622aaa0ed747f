"""Conventions of the field-data steps, on values that tell each from its plausible misreadings.

A bearing of 0°, 90° or 180° reads the same, or with the same sign, as a
compass bearing and as a mathematical angle; the bearings here (30°, 120°,
300°) do not.  Thresholds are tested at exactly their value, ties exactly
halfway.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

from estuarywaves.fielddata import (
    extrapolate,
    mean_wave_direction,
    pair,
    sea_state_depth,
    tidal_phase,
)
from estuarywaves.fielddata.pairing import along_wave_component, pair_indices, propagation_direction
from estuarywaves.fielddata.water_depth import select_depth

T0 = np.datetime64("2021-03-01T00:00", "ns")
M2_HOURS = 12.4206


def _minutes(m):
    return T0 + (np.asarray(m, dtype=float) * 60e9).astype("timedelta64[ns]")


def _tide(flood_to: float, *, n_bins: int = 4, amplitude: float = 0.8) -> xr.Dataset:
    """A rectilinear tidal current along ``flood_to`` (compass, going to), no water level."""
    t = _minutes(np.arange(0, 30 * 60, 15))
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


# --------------------------------------------------------------------------- tidal phase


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
        coords={"time": _minutes(np.arange(u.size) * 10.0)},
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


# --------------------------------------------------------------------------- directions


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
        coords={"time": _minutes([0, 30]), "freq": [0.1, 0.2]},
    )
    md = mean_wave_direction(ds)
    np.testing.assert_allclose(md.values, [30.0, 300.0], atol=1e-9)
    assert md.attrs["standard_name"] == "sea_surface_wave_from_direction"


# --------------------------------------------------------------------------- pairing


def test_pairing_tie_goes_to_the_earlier_profile():
    src = _minutes([0, 10, 20, 30])
    idx = pair_indices(_minutes([5, 15, 25]), src, tolerance="10min")
    np.testing.assert_array_equal(idx, [0, 1, 2])


def test_pairing_tolerance_is_inclusive():
    src = _minutes(np.arange(0, 120, 20))
    idx = pair_indices(_minutes([3, 7, 103]), src, tolerance="3min")
    np.testing.assert_array_equal(idx, [0, -1, 5])
    # floats are seconds
    idx = pair_indices(_minutes([3, 3.01]), src, tolerance=180.0)
    np.testing.assert_array_equal(idx, [0, -1])


def test_pairing_past_the_record_ends_within_exactly_half_the_spacing():
    src = _minutes(np.arange(0, 60, 10))  # nominal spacing 10 min, last at 50
    idx = pair_indices(_minutes([-5, -5.01, 55, 55.01]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [0, -1, 5, -1])


def test_pairing_gap_threshold_is_three_spacings_and_exclusive():
    # a 30 min interval is exactly 3 × the 10 min spacing: not a gap
    src = _minutes([0, 10, 20, 50, 60, 70])
    idx = pair_indices(_minutes([35]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [2])
    # a 31 min interval is a gap
    src = _minutes([0, 10, 20, 51, 61, 71])
    idx = pair_indices(_minutes([35]), src, tolerance="1h")
    np.testing.assert_array_equal(idx, [-1])


def test_pair_dt_is_profile_minus_spectrum():
    spec = xr.Dataset(coords={"time": _minutes([4, 16])}, attrs={"time_zone": "UTC"})
    adcp = xr.Dataset(coords={"time": _minutes([0, 10, 20])}, attrs={"time_zone": "UTC"})
    p = pair(spec, adcp, tolerance="10min")
    np.testing.assert_array_equal(p["profile_index"].values, [0, 2])
    np.testing.assert_allclose(p["dt"].values, [-240.0, 240.0])


# --------------------------------------------------------------------------- water depth


def _depth_inputs(adcp_depth, buoy_depth):
    adcp = xr.Dataset(
        {
            "z": (("time", "bin"), [[-8.0, -6.0, -4.0]]),
            "good": (("time", "bin"), [[True, True, True]]),
        },
        coords={"time": _minutes([0])},
    )
    if adcp_depth is not None:
        adcp["water_depth"] = ("time", [adcp_depth])
    spectra = xr.Dataset(coords={"time": _minutes([0])})
    if buoy_depth is not None:
        spectra["water_depth"] = buoy_depth
    return adcp, spectra


@pytest.mark.parametrize(
    ("adcp_depth", "buoy_depth", "config", "source", "expected"),
    [
        (12.5, 20.0, 30.0, "data", ("adcp", 12.5)),
        (np.nan, 20.0, 30.0, "data", ("buoy", 20.0)),
        (None, 20.0, 30.0, "data", ("buoy", 20.0)),
        (0.0, None, 30.0, "data", ("config", 30.0)),
        (12.5, 20.0, 30.0, "config", ("config", 30.0)),
        (12.5, 20.0, "deep", "data", ("deep", None)),
    ],
)
def test_water_depth_precedence(adcp_depth, buoy_depth, config, source, expected):
    adcp, spectra = _depth_inputs(adcp_depth, buoy_depth)
    d = sea_state_depth(adcp, 0, spectra, 0, config, depth_source=source)
    assert (d.source, d.depth) == expected


def test_water_depth_equal_to_the_deepest_bin_is_allowed():
    assert select_depth(8.0, None, deepest_bin=8.0).depth == 8.0
    with pytest.raises(ValueError, match="shallower than the deepest good ADCP bin"):
        select_depth(7.99, None, deepest_bin=8.0)
    # the deepest good bin of an ensemble is its lowest z
    adcp, spectra = _depth_inputs(8.0, None)
    assert sea_state_depth(adcp, 0, spectra, 0).depth == 8.0
    adcp, spectra = _depth_inputs(7.5, None)
    with pytest.raises(ValueError, match="8.00 m below the surface"):
        sea_state_depth(adcp, 0, spectra, 0)


# --------------------------------------------------------------------------- continuations


def test_continuations_differ_where_they_should():
    # a linear profile measured from −10 m to −2 m: U = 0.3 + 0.05 z
    z = np.linspace(-10.0, -2.0, 9)
    u = 0.3 + 0.05 * z
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        poly = extrapolate(z, u, "polynomial", degree=1)
        shift = extrapolate(z, u, "shifted")
        flat = extrapolate(z, u, "zero_shear", taper=0.0)
    for e in (poly, shift, flat):
        assert e.z_top == -2.0
        assert e.profile.U(0.0) == pytest.approx(0.0, abs=1e-12)
    # polynomial: the line continued to the surface
    assert poly.surface_current == pytest.approx(0.3, abs=1e-9)
    assert poly.profile.dU(0.0) == pytest.approx(0.05, rel=1e-6)
    # shifted: the top bin's value moved to z = 0, the shear kept
    assert shift.surface_current == pytest.approx(0.2, abs=1e-9)
    assert shift.profile.dU(0.0) == pytest.approx(0.05, rel=1e-6)
    assert shift.profile.U(-3.0) == pytest.approx(-0.15, abs=1e-9)
    # zero shear: the top bin's value held constant above it
    assert flat.surface_current == pytest.approx(0.2, abs=1e-9)
    assert flat.profile.dU(0.0) == pytest.approx(0.0, abs=1e-12)
    assert flat.profile.U(-1.0) == pytest.approx(0.0, abs=1e-9)
    assert flat.profile.U(-4.0) == pytest.approx(-0.1, abs=1e-9)


# --------------------------------------------------------------------------- frames


@pytest.mark.parametrize("wave_from", [30.0, 120.0, 300.0])
def test_along_wave_current_agrees_with_the_engine_frame(wave_from):
    # the pairing's projection of a measured (east, north) current on waves coming from a
    # compass bearing equals the engine's component of the same current vector along the
    # waves' direction of travel (radians counter-clockwise from east)
    from estuarywaves.fielddata import intrinsic_spectrum
    from estuarywaves.physics.profiles import ShiftedProfile, uniform, vector
    from estuarywaves.seas.directions import bearing_to_engine, nautical_from_to_engine

    to = np.deg2rad(75.0)  # the current goes to 075°
    ue, un = 0.8 * np.sin(to), 0.8 * np.cos(to)
    along = along_wave_component(ue, un, wave_from)
    theta = float(nautical_from_to_engine(wave_from))
    assert theta == pytest.approx(float(bearing_to_engine(propagation_direction(wave_from))))
    current = vector(ShiftedProfile(uniform(), ue), ShiftedProfile(uniform(), un))
    assert current.along(theta).U(0.0) == pytest.approx(along, abs=1e-12)
    wa = np.array([0.6, 0.8])
    fs = intrinsic_spectrum(wa, np.ones(2), current, theta=np.full(2, theta), depth=20.0)
    np.testing.assert_allclose(fs.surface_current, along, atol=1e-12)
    # a following current lowers the intrinsic frequency, an opposing one raises it
    np.testing.assert_array_equal(np.sign(wa - fs.omega), np.sign(along))
