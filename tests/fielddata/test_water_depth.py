"""Water depth per sea state: precedence ADCP, buoy file, configuration; validation."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.fielddata import pairing
from estuarywaves.fielddata.water_depth import (
    adcp_water_depth,
    buoy_water_depth,
    check_depth_setting,
    sea_state_depth,
    select_depth,
)
from support.field_times import minutes_after_t0

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
T = np.datetime64("2019-01-18T06:00", "ns")


@pytest.fixture(scope="module")
def cmar():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", eio.ReadWarning)
        return eio.read_adcp(
            SAMPLE / "2019-01-17_Long_Beach.txt",
            timezone="UTC-04:00",
            instrument_height=0.5,
            first_bin_range=1.0,
            bin_size=1.0,
        )


@pytest.mark.parametrize(
    ("adcp", "buoy", "depth", "source", "expected"),
    [
        (30.0, 262.0, 15.0, "data", (30.0, "adcp")),
        (np.nan, 262.0, 15.0, "data", (262.0, "buoy")),
        (None, None, 15.0, "data", (15.0, "config")),
        (-1.0, 0.0, 15.0, "data", (15.0, "config")),  # non-positive data are no data
        (30.0, 262.0, 15.0, "config", (15.0, "config")),
        (30.0, 262.0, "deep", "data", (None, "deep")),
        (30.0, None, "deep", "config", (None, "deep")),
        (30.0, None, None, "data", (30.0, "adcp")),
    ],
)
def test_precedence(adcp, buoy, depth, source, expected):
    got = select_depth(adcp, buoy, depth, depth_source=source)
    assert (got.depth, got.source) == expected
    assert np.isnan(got.depth_m) if got.depth is None else got.depth_m == got.depth


def test_no_depth_anywhere_names_the_time_and_key():
    with pytest.raises(ValueError, match=r"2019-01-18 06:00:00.*\[site\] depth"):
        select_depth(np.nan, None, None, time=T)


@pytest.mark.parametrize(
    ("depth", "source", "match"),
    [
        (-3.0, "data", "positive and finite"),
        (float("inf"), "data", "positive and finite"),
        ("shallow", "data", "expected 'deep' or a number"),
        (True, "data", "expected 'deep' or a number"),
        (10.0, "buoy", "depth_source: expected 'data' or 'config'"),
        (None, "config", "needs depth"),
    ],
)
def test_bad_settings(depth, source, match):
    with pytest.raises(ValueError, match=match):
        check_depth_setting(depth, source)


def test_shallower_than_the_deepest_bin_is_an_error():
    ok = select_depth(None, 30.0, None, deepest_bin=29.0, time=T)
    assert ok.depth == 30.0
    with pytest.raises(ValueError, match=r"25.00 m \(config\) at 2019-01-18 06:00.*29.00 m"):
        select_depth(30.0, None, 25.0, depth_source="config", deepest_bin=29.0, time=T)
    with pytest.raises(ValueError, match=r"\(buoy\)"):
        select_depth(None, 20.0, None, deepest_bin=29.0, time=T)
    # deep water has no bed to be shallower than
    assert select_depth(None, None, "deep", deepest_bin=29.0).depth is None


def test_on_the_cmar_record(cmar):
    cdip = eio.read_spectra(SAMPLE / "067.20201225_1200.20201225_1600.nc")
    assert buoy_water_depth(cdip, 0) == pytest.approx(262.0)
    flat = eio.read_spectra(SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc")
    assert buoy_water_depth(flat, 0) is None
    # an in-water ensemble: the ADCP wins over the buoy file's nominal depth
    i = 100
    got = sea_state_depth(cmar, i, cdip, 0)
    assert got.source == "adcp"
    assert got.depth == pytest.approx(float(cmar["transducer_depth"][i]) + 0.5)
    assert 26.0 < got.depth < 34.0
    # out of the water (ensemble 0): no ADCP depth, the buoy file's is next
    assert adcp_water_depth(cmar, 0) is None
    assert sea_state_depth(cmar, 0, cdip, 0).source == "buoy"
    # the tide changes the depth from ensemble to ensemble
    depths = [sea_state_depth(cmar, k, flat, 0).depth for k in range(10, 90, 8)]
    assert np.ptp(depths) > 1.0
    # a configured depth above the deepest good bin (≈ 28 m down at high water) is refused
    hi = int(np.nanargmax(cmar["water_depth"].values))
    with pytest.raises(ValueError, match="shallower than the deepest good ADCP bin"):
        sea_state_depth(cmar, hi, flat, 0, 20.0, depth_source="config")


def test_per_time_buoy_depth():
    ds = xr.Dataset(
        {"water_depth": ("time", [10.0, np.nan, 12.0])},
        coords={"time": [T, T + np.timedelta64(1, "h"), T + np.timedelta64(2, "h")]},
    )
    assert [buoy_water_depth(ds, k) for k in range(3)] == [10.0, None, 12.0]


def test_pairing_and_depth_on_the_demo_inputs(cmar):
    spec = eio.read_spectra(SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc")
    spec = spec.assign_coords(time=spec.time.values - np.timedelta64(390, "D"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        p = pairing.pair(spec, cmar, tolerance="20min")
    paired = np.flatnonzero(p["paired"].values)
    assert paired.size > 300
    # the ensembles out of the water (start of the record) have no depth and no profile
    wet = cmar["good"].any("bin").values[p["profile_index"].values[paired]]
    assert (~wet).sum() == 1
    with pytest.raises(ValueError, match="no water depth for the sea state at 2019-01-17 15:00"):
        sea_state_depth(cmar, int(p["profile_index"][paired[~wet][0]]), spec, int(paired[~wet][0]))
    paired = paired[wet]
    got = [sea_state_depth(cmar, int(p["profile_index"][i]), spec, int(i)) for i in paired]
    d = np.array([g.depth for g in got if g.source == "adcp"])
    assert d.size > 0.95 * paired.size
    assert 26.6 < d.min() and d.max() < 33.4


def _depth_inputs(adcp_depth, buoy_depth):
    adcp = xr.Dataset(
        {
            "z": (("time", "bin"), [[-8.0, -6.0, -4.0]]),
            "good": (("time", "bin"), [[True, True, True]]),
        },
        coords={"time": minutes_after_t0([0])},
    )
    if adcp_depth is not None:
        adcp["water_depth"] = ("time", [adcp_depth])
    spectra = xr.Dataset(coords={"time": minutes_after_t0([0])})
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
