"""Time zones of the readers: parsing the user's zone, zones stated in files, conversion."""

from __future__ import annotations

import numpy as np
import pytest

from estuarywaves.io import ReadError
from estuarywaves.io.timezones import (
    apply_time_zone,
    parse_timezone,
    zone_from_text,
    zone_from_units,
)

T = np.array(["2019-01-17T10:40", "2019-07-17T10:40"], dtype="datetime64[ns]")


@pytest.mark.parametrize(
    ("value", "label"),
    [
        ("UTC", "UTC"),
        ("Z", "UTC"),
        ("UTC+00:00", "UTC"),
        ("UTC-04:00", "UTC-04:00"),
        ("UTC-4", "UTC-04:00"),
        ("-0400", "UTC-04:00"),
        ("+05:30", "UTC+05:30"),
        ("UTC−03:30", "UTC-03:30"),
        ("America/Halifax", "America/Halifax"),
    ],
)
def test_parse_timezone(value, label):
    assert parse_timezone(value)[1] == label


@pytest.mark.parametrize(
    ("value", "match"),
    [
        ("AST", "ambiguous.*'UTC-04:00'"),
        ("PDT", "ambiguous.*'UTC-07:00'"),
        ("UTC+15", "outside"),
        ("Atlantis/Capital", "unknown zone"),
        ("", "expected a string"),
    ],
)
def test_parse_timezone_rejects(value, match):
    with pytest.raises(ValueError, match=match):
        parse_timezone(value)


def test_fixed_offset_and_daylight_saving():
    fixed, attrs = apply_time_zone("f", T, "UTC-04:00")
    np.testing.assert_array_equal(fixed, T + np.timedelta64(4, "h"))
    assert attrs == {
        "time_zone": "UTC",
        "source_time_zone": "UTC-04:00",
        "time_zone_method": "stated by the user (timezone keyword)",
    }
    # Halifax keeps AST in January and ADT (UTC-3) in July
    local, _ = apply_time_zone("f", T, "America/Halifax")
    np.testing.assert_array_equal(local - T, np.array([4, 3], dtype="timedelta64[h]"))
    # the hour repeated when the clocks go back is ambiguous: an error, not a guess
    repeated = np.array(["2019-11-03T01:30"], dtype="datetime64[ns]")
    with pytest.raises(ReadError, match="fixed offset"):
        apply_time_zone("f", repeated, "America/Halifax")
    unknown, attrs = apply_time_zone("f", T, None)
    np.testing.assert_array_equal(unknown, T)
    assert attrs["time_zone"] == "unknown"


def test_zones_stated_in_files():
    assert zone_from_text("AWAC on a mooring at Admiralty Head, times PDT") == ("UTC-07:00", "PDT")
    assert zone_from_text("clock in UTC") == ("UTC", "UTC")
    assert zone_from_text("PDT-sensor deployment") is None  # no statement about the times
    assert zone_from_text("") is None
    default = ("UTC", "format documentation")
    assert zone_from_units("seconds since 1970-01-01T00:00:00+00:00", default)[1].startswith(
        "file: time units"
    )
    assert zone_from_units("minutes since 2020-12-25 12:00:00", default) == default
    with pytest.raises(ReadError, match="disagrees with the file, whose times are UTC-07:00"):
        apply_time_zone("f", T, "UTC", ("UTC-07:00", "file comment"))
    same, attrs = apply_time_zone("f", T, "UTC-07:00", ("UTC-07:00", "file comment"))
    np.testing.assert_array_equal(same, T + np.timedelta64(7, "h"))
    assert attrs["time_zone_method"] == "file comment"


@pytest.mark.parametrize(
    ("zone", "utc"),
    [
        ("UTC−03:30", "2020-06-02T00:15"),
        ("UTC-03:30", "2020-06-02T00:15"),
        ("-0330", "2020-06-02T00:15"),
        ("UTC+05:30", "2020-06-01T15:15"),
        ("UTC+05:45", "2020-06-01T15:00"),
        ("UTC-09:30", "2020-06-02T06:15"),
    ],
)
def test_half_hour_offsets_against_known_instants(zone, utc):
    local = np.array(["2020-06-01T20:45"], dtype="datetime64[ns]")
    out, attrs = apply_time_zone("f", local, zone)
    assert out[0] == np.datetime64(utc, "ns")
    assert attrs["time_zone"] == "UTC"


def test_zone_stated_in_a_file_with_a_half_hour():
    assert zone_from_text("clock times NST") == ("UTC-03:30", "NST")
    assert zone_from_text("times are NDT") == ("UTC-02:30", "NDT")
    local = np.array(["2020-01-15T22:00"], dtype="datetime64[ns]")
    out, attrs = apply_time_zone("f", local, None, ("UTC-03:30", "file comment: 'times NST'"))
    assert out[0] == np.datetime64("2020-01-16T01:30", "ns")
    assert attrs["source_time_zone"] == "UTC-03:30"
