"""Conventions of the readers, on values that tell each from its plausible misreadings.

Directions at 30°, 120°, 210° and 300° (compass, going to or coming from),
time offsets with half hours on both sides of UTC against known instants,
sentinels in every variable that documents them, bin geometry above the bed
and below the surface for both beam directions, and QC thresholds at exactly
their value.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import estuarywaves.io as eio
from estuarywaves.io.timezones import apply_time_zone, zone_from_text

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"

# --------------------------------------------------------------------------- CMAR text export

_CMAR_HEAD = [
    "Num,Year,Month,Day,Hour,Min,Sec,SensorDepth",
    "Num,Year,Month,Day,Hour,Min,Sec,WaterSpeed",
    "Num,Year,Month,Day,Hour,Min,Sec,WaterDirection",
]
_BEARINGS = [30.0, 120.0, 210.0, 300.0]


def _cmar_file(tmp_path: Path, depth: float = 10.0) -> Path:
    lines = list(_CMAR_HEAD)
    for e, (hh, mm) in enumerate([(20, 45), (21, 0), (21, 15)]):
        stamp = f"{e + 1},2020,06,01,{hh:02d},{mm:02d},00.00"
        lines.append(f"{stamp},{depth}")
        lines.append(stamp + "," + ",".join(["1.0", "0.5", "2.0", "0.25"]))
        lines.append(stamp + "," + ",".join(f"{b:g}" for b in _BEARINGS))
    p = tmp_path / "cmar.txt"
    p.write_text("\n".join(lines) + "\n")
    return p


def _read_cmar(path: Path, **kw) -> xr.Dataset:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return eio.read_cmar(
            path, instrument_height=0.5, first_bin_range=1.5, bin_size=1.0, **kw
        )


def test_cmar_components_from_a_going_to_compass_bearing(tmp_path):
    ds = _read_cmar(_cmar_file(tmp_path), timezone="UTC")
    speed = np.array([1.0, 0.5, 2.0, 0.25])
    th = np.deg2rad(_BEARINGS)
    np.testing.assert_allclose(ds["u_east"].values[0], speed * np.sin(th), atol=1e-12)
    np.testing.assert_allclose(ds["u_north"].values[0], speed * np.cos(th), atol=1e-12)
    # 30° going to: north-north-east, both components positive, north the larger
    assert ds["u_north"].values[0, 0] == pytest.approx(np.sqrt(3) / 2)
    assert ds["u_east"].values[0, 0] == pytest.approx(0.5)
    # 120°: east-south-east
    assert ds["u_east"].values[0, 1] > 0 > ds["u_north"].values[0, 1]


def test_cmar_local_clock_half_hour_west_of_utc(tmp_path):
    # 20:45 at UTC−03:30 is 00:15 UTC on the next day
    ds = _read_cmar(_cmar_file(tmp_path), timezone="UTC−03:30")
    np.testing.assert_array_equal(
        ds["time"].values,
        np.array(["2020-06-02T00:15", "2020-06-02T00:30", "2020-06-02T00:45"],
                 dtype="datetime64[ns]"),
    )
    assert ds.attrs["time_zone"] == "UTC"
    assert ds.attrs["source_time_zone"] == "UTC-03:30"
    east = _read_cmar(_cmar_file(tmp_path), timezone="+05:30")
    assert east["time"].values[0] == np.datetime64("2020-06-01T15:15", "ns")


def test_cmar_up_looking_geometry(tmp_path):
    ds = _read_cmar(_cmar_file(tmp_path, depth=10.0), timezone="UTC")
    r = 1.5 + np.arange(4.0)
    np.testing.assert_allclose(ds["range"].values, r)
    # below the surface: z = −(D − r); above the bed: h + r
    np.testing.assert_allclose(ds["z"].values[0], -(10.0 - r))
    np.testing.assert_allclose(ds["height_above_bed"].values, 0.5 + r)
    np.testing.assert_allclose(ds["water_depth"].values, 10.5)
    np.testing.assert_allclose(ds["transducer_depth"].values, 10.0)


# --------------------------------------------------------------------------- common ADCP layout


def _adcp(orientation: str, depth, r, *, ue=None, beam_angle=0.0, cell_size=1.0, **kw):
    depth = np.atleast_1d(np.asarray(depth, dtype=float))
    r = np.asarray(r, dtype=float)
    nt, nb = depth.size, r.size
    t = np.datetime64("2020-01-01T00:00", "ns") + np.arange(nt) * np.timedelta64(10, "m")
    ue = np.full((nt, nb), 0.1) if ue is None else np.asarray(ue, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return eio.adcp_dataset(
            "synthetic", t, r, ue, np.zeros((nt, nb)), transducer_depth=depth,
            orientation=orientation, beam_angle=beam_angle, cell_size=cell_size, fmt="test",
            **kw,
        )


def test_down_looking_geometry_and_bottom_track_depth():
    ds = _adcp("down", 2.0, [1.0, 2.0, 3.0], bottom_range=[12.0], instrument_height=None)
    np.testing.assert_allclose(ds["z"].values[0], [-3.0, -4.0, -5.0])
    np.testing.assert_allclose(ds["water_depth"].values, [14.0])
    up = _adcp("up", 10.0, [1.0, 2.0, 3.0], instrument_height=0.75)
    np.testing.assert_allclose(up["z"].values[0], [-9.0, -8.0, -7.0])
    np.testing.assert_allclose(up["height_above_bed"].values, [1.75, 2.75, 3.75])
    np.testing.assert_allclose(up["water_depth"].values, [10.75])


def _flags(ds: xr.Dataset, name: str) -> np.ndarray:
    """Where the ``qc_flag`` bit of ``name`` is set, by the CF attributes of the variable."""
    attrs = ds["qc_flag"].attrs
    bit = dict(zip(attrs["flag_meanings"].split(), attrs["flag_masks"], strict=True))[name]
    return (ds["qc_flag"].values & bit) != 0


def test_surface_side_lobe_threshold_is_exclusive():
    # beam angle 0: the limit is D − Δ = 10 − 1 = 9 m exactly
    ds = _adcp("up", 10.0, [8.0, 9.0, 9.5])
    np.testing.assert_array_equal(_flags(ds, "surface_sidelobe")[0], [False, False, True])


def test_bed_side_lobe_threshold_is_exclusive():
    ds = _adcp("down", 2.0, [8.0, 9.0, 9.5], bottom_range=[10.0])
    np.testing.assert_array_equal(_flags(ds, "bed_sidelobe")[0], [False, False, True])


def test_bin_at_the_surface_is_flagged():
    # a bin centre exactly at z = 0 is not in the water
    ds = _adcp("up", 20.0, [19.0, 20.0], cell_size=0.5, beam_angle=0.0)
    np.testing.assert_array_equal(_flags(ds, "above_surface")[0], [False, True])


def test_min_depth_and_max_speed_are_inclusive_limits():
    ds = _adcp("up", [1.0, 0.999], [0.25], cell_size=0.1, min_depth=1.0)
    np.testing.assert_array_equal(_flags(ds, "out_of_water")[:, 0], [False, True])
    fast = _adcp("up", 10.0, [1.0, 2.0], ue=[[4.0, 4.0000001]], max_speed=4.0)
    np.testing.assert_array_equal(_flags(fast, "bad_velocity")[0], [False, True])


# --------------------------------------------------------------------------- time zones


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


# --------------------------------------------------------------------------- elevation text


def test_elevation_text_centimetres_and_offset(tmp_path):
    t0 = np.datetime64("2020-06-01T20:45:00", "ns")
    t = t0 + np.arange(64) * np.timedelta64(500, "ms")
    eta_cm = 10.0 * np.sin(2 * np.pi * np.arange(64) / 16.0)
    lines = ["time, elevation [cm]"] + [
        f"{np.datetime_as_string(ti, unit='ms')}, {e:.6f}" for ti, e in zip(t, eta_cm, strict=True)
    ]
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(lines) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p, timezone="UTC−03:30")
    np.testing.assert_allclose(ds["eta"].values, np.round(eta_cm, 6) * 0.01, atol=1e-12)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")


# --------------------------------------------------------------------------- sentinels


def _cdip_archive(path: Path, bad: float) -> Path:
    nt, nf = 3, 4
    f = np.array([0.05, 0.1, 0.15, 0.2])
    efth = np.full((nt, nf), 0.5)
    direc = np.full((nt, nf), 30.0)
    mom = {k: np.full((nt, nf), 0.2) for k in ("A1", "B1", "A2", "B2")}
    spread = np.full((nt, nf), 25.0)
    hs = np.full(nt, 1.0)
    efth[0, 1] = bad
    direc[1, 2] = bad
    for i, k in enumerate(mom):
        mom[k][i % nt, (i + 1) % nf] = bad
    spread[2, 3] = bad
    hs[1] = bad
    ds = xr.Dataset(
        {
            "waveEnergyDensity": (("waveTime", "waveFrequency"), efth),
            "waveMeanDirection": (("waveTime", "waveFrequency"), direc),
            **{f"wave{k}Value": (("waveTime", "waveFrequency"), v) for k, v in mom.items()},
            "waveSpread": (("waveTime", "waveFrequency"), spread),
            "waveHs": (("waveTime",), hs),
            "waveBandwidth": (("waveFrequency",), np.full(nf, 0.05)),
        },
        coords={
            "waveFrequency": f,
            "waveTime": ("waveTime", 1_600_000_000 + 1800 * np.arange(nt),
                         {"units": "seconds since 1970-01-01 00:00:00 UTC"}),
        },
    )
    ds.to_netcdf(path)
    return path


@pytest.mark.parametrize("bad", [-999.99, -999.0])
def test_cdip_fill_values_in_every_variable(tmp_path, bad):
    p = _cdip_archive(tmp_path / "cdip.nc", bad)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_cdip(p)
    assert np.isnan(ds["efth"].values[0, 1])
    assert np.isnan(ds["dir"].values[1, 2])
    for i, k in enumerate(("a1", "b1", "a2", "b2")):
        assert np.isnan(ds[k].values[i % 3, (i + 1) % 4]), k
    assert np.isnan(ds["spread"].values[2, 3])
    assert np.isnan(ds["hs_file"].values[1])
    assert ds.attrs["missing_values_replaced"] == 8
    # everything else is kept as it is: directions coming from, not turned
    assert ds["dir"].values[0, 0] == pytest.approx(30.0)
    assert np.isfinite(ds["a1"].values).sum() == 11


def _ndbc_realtime(tmp_path: Path) -> Path:
    f = [0.05, 0.1, 0.15]
    head = "#YY  MM DD hh mm Sep_Freq  < spec_1 (freq_1) spec_2 (freq_2) spec_3 (freq_3) ... >"
    rows = [("2020 06 08 03 50", "0.225", ["0.100", "999.00", "0.300"]),
            ("2020 06 08 02 50", "9.999", ["0.100", "0.200", "0.300"])]
    p = tmp_path / "99999.data_spec"
    p.write_text("\n".join([head] + [
        f"{t} {sep} " + " ".join(f"{v} ({fi:.3f})" for v, fi in zip(vals, f, strict=True))
        for t, sep, vals in rows]) + "\n")
    dhead = "#YY  MM DD hh mm alpha1_1 (freq_1) alpha1_2 (freq_2) alpha1_3 (freq_3) ... >"
    drows = [("2020 06 08 03 50", ["30.0", "120.0", "999.0"]),
             ("2020 06 08 02 50", ["300.0", "210.0", "30.0"])]
    (tmp_path / "99999.swdir").write_text("\n".join([dhead] + [
        f"{t} " + " ".join(f"{v} ({fi:.3f})" for v, fi in zip(vals, f, strict=True))
        for t, vals in drows]) + "\n")
    return p


def test_ndbc_realtime_sentinels_in_every_variable(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(_ndbc_realtime(tmp_path))
    ds = ds.sortby("time")  # the file runs backwards in time
    assert np.isnan(ds["efth"].values[1, 1])
    assert np.isnan(ds["sep_freq"].values[0])  # 9.999 at 02:50
    assert ds["sep_freq"].values[1] == pytest.approx(0.225)
    assert np.isnan(ds["dir"].values[1, 2])
    np.testing.assert_allclose(ds["dir"].values[0], [300.0, 210.0, 30.0])
    assert np.isfinite(ds["efth"].values).sum() == 5
    assert ds.attrs["missing_values_replaced"] == 3


# --------------------------------------------------------------------------- directional moments


def test_ndbc_moments_from_the_coming_from_angles():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_spectra(SAMPLE / "41010.data_spec")
    a1 = np.deg2rad(ds["dir"].values)
    a2 = np.deg2rad(ds["dir2"].values)
    r1, r2 = ds["r1"].values, ds["r2"].values
    ok = np.isfinite(a1) & np.isfinite(r1) & np.isfinite(a2) & np.isfinite(r2)
    # real angles all round the compass, not only the cardinal points
    assert np.ptp(np.degrees(a1[ok])) > 90
    np.testing.assert_allclose(ds["a1"].values[ok], (r1 * np.cos(a1))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["b1"].values[ok], (r1 * np.sin(a1))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["a2"].values[ok], (r2 * np.cos(2 * a2))[ok], atol=1e-12)
    np.testing.assert_allclose(ds["b2"].values[ok], (r2 * np.sin(2 * a2))[ok], atol=1e-12)


def test_sentinels_are_missing_values_not_out_of_range_values(tmp_path):
    # a documented sentinel is counted as missing; it is not reported as a value out of range
    p = _cdip_archive(tmp_path / "cdip.nc", -999.99)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        eio.read_cdip(p)
    assert not [w for w in caught if "outside its range" in str(w.message)]
    _ndbc_realtime(tmp_path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        da = eio.read_ndbc_directional_companion(tmp_path / "99999.swdir")
    assert not [w for w in caught if "outside 0-360" in str(w.message)]
    assert da.attrs["missing_values_replaced"] == 1


def _eta_lines(times: list[str]) -> list[str]:
    return ["time, eta [m]"] + [f"{t}, {0.1 * np.sin(i / 3):.5f}" for i, t in enumerate(times)]


@pytest.mark.parametrize("offset", ["-03:30", "-0330"])
def test_elevation_text_iso_offsets_are_converted_to_utc(tmp_path, offset):
    t0 = np.datetime64("2020-06-01T20:45:00", "ms")
    stamps = [np.datetime_as_string(t0 + i * np.timedelta64(500, "ms"), unit="ms") + offset
              for i in range(64)]
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(_eta_lines(stamps)) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")
    assert ds.attrs["time_zone"] == "UTC"


@pytest.mark.parametrize(
    ("start", "timezone"),
    [("2020-06-01T20:45:00-03:30", None), ("2020-06-01T20:45:00", "UTC−03:30")],
)
def test_elevation_text_seconds_from_a_local_start(tmp_path, start, timezone):
    p = tmp_path / "eta.csv"
    p.write_text("\n".join(_eta_lines([f"{0.5 * i:.1f}" for i in range(64)])) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_elevation(p, start=start, timezone=timezone)
    assert ds["time"].values[0] == np.datetime64("2020-06-02T00:15:00", "ns")
    assert ds["time"].values[-1] == np.datetime64("2020-06-02T00:15:31.5", "ns")


# --------------------------------------------------------------------------- dolfyn netCDF


def _dolfyn_file(path: Path, orientation: str, *, bottom=None, comments="") -> Path:
    nt, nr = 3, 4
    r = 1.0 + np.arange(nr, dtype=float)
    to = np.deg2rad(30.0)  # the water goes to 030°
    e = np.full((nt, nr), 0.6 * np.sin(to))
    n = np.full((nt, nr), 0.6 * np.cos(to))
    # stored (time, range, dir): the reader goes by the dims' names, not their order
    vel = np.stack([e, n, np.full((nt, nr), 0.01)], axis=-1)
    ds = xr.Dataset(
        {
            "vel": (("time", "range", "dir"), vel),
            "pressure": ("time", np.full(nt, 10.0)),
        },
        coords={
            "time": np.datetime64("2020-01-15T22:00", "ns") + np.arange(nt) * np.timedelta64(
                10, "m"),
            "range": r,
            "dir": ["E", "N", "U"],
        },
        attrs={"coord_sys": "earth", "orientation": orientation, "beam_angle": 20.0,
               "cell_size": 1.0, "h_deploy": 0.7, "comments": comments},
    )
    if bottom is not None:
        ds["dist_bt"] = (("beam", "time"), np.asarray(bottom, dtype=float))
    ds.to_netcdf(path)
    return path


def test_dolfyn_netcdf_components_depth_and_zone(tmp_path):
    p = _dolfyn_file(tmp_path / "up.nc", "up", comments="mooring; times NST")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(p)
    np.testing.assert_allclose(ds["u_east"].values, 0.3, atol=1e-12)
    np.testing.assert_allclose(ds["u_north"].values, 0.6 * np.cos(np.deg2rad(30.0)), atol=1e-12)
    d = 10.0 * 1.0e4 / (1025.0 * 9.81)  # 10 dbar of sea water
    np.testing.assert_allclose(ds["transducer_depth"].values, d, rtol=1e-12)
    np.testing.assert_allclose(ds["z"].values[0], -(d - (1.0 + np.arange(4))), rtol=1e-12)
    np.testing.assert_allclose(ds["water_depth"].values, d + 0.7, rtol=1e-12)  # h_deploy
    assert ds["time"].values[0] == np.datetime64("2020-01-16T01:30", "ns")
    assert ds.attrs["source_time_zone"] == "UTC-03:30"


def test_dolfyn_netcdf_down_looking_bottom_track_is_the_beam_median(tmp_path):
    bottom = [[20.0, 20.0, 20.0], [21.0, 21.0, 21.0], [22.0, 22.0, 22.0], [90.0, 0.0, -1.0]]
    p = _dolfyn_file(tmp_path / "down.nc", "down", bottom=bottom)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = eio.read_adcp(p, timezone="UTC")
    d = 10.0 * 1.0e4 / (1025.0 * 9.81)
    # beams 1-4 of ensemble 0: 20, 21, 22, 90 -> median 21.5; ensembles 1 and 2: one beam
    # has no bottom track (0, -1) -> median of the other three, 21
    np.testing.assert_allclose(ds["water_depth"].values, d + np.array([21.5, 21.0, 21.0]))
    np.testing.assert_allclose(ds["z"].values[0], -(d + 1.0 + np.arange(4)), rtol=1e-12)


# --------------------------------------------------------------------------- CF elevation


def test_cf_elevation_fill_values_and_valid_range_in_file_units(tmp_path):
    n = 128
    eta = 30.0 * np.sin(2 * np.pi * np.arange(n) / 32.0)  # cm
    eta[10] = -9999.0  # _FillValue
    eta[20] = -8888.0  # missing_value
    eta[30], eta[31] = 50.5, 50.0  # valid_max 50 (cm): out, and on the limit
    eta[40], eta[41] = -50.5, -50.0  # valid_min −50 (cm): out, and on the limit
    t = np.datetime64("2020-06-01T00:00", "ns") + np.arange(n) * np.timedelta64(500, "ms")
    import netCDF4

    p = tmp_path / "eta.nc"
    with netCDF4.Dataset(p, "w") as nc:
        nc.createDimension("time", n)
        tv = nc.createVariable("time", "f8", ("time",))
        tv.units = "seconds since 2020-06-01 00:00:00"
        tv[:] = (t - t[0]) / np.timedelta64(1, "s")
        v = nc.createVariable("eta", "f8", ("time",), fill_value=-9999.0)
        v.units = "cm"
        v.standard_name = "sea_surface_height"
        v.missing_value = -8888.0
        v.valid_min = -50.0
        v.valid_max = 50.0
        v.set_auto_mask(False)
        v[:] = eta
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = eio.read_elevation(p, qc=False)
    missing, bad_range = _flags(out, "missing"), _flags(out, "range")
    assert missing[10] and missing[20]
    assert bad_range[30] and bad_range[40]
    assert not (bad_range[31] or bad_range[41] or missing[31] or missing[41])
    assert missing.sum() == 2 and bad_range.sum() == 2
    assert out["eta"].values[31] == pytest.approx(0.5)
    assert out["eta"].values[41] == pytest.approx(-0.5)
    good = out["good"].values
    np.testing.assert_array_equal(np.flatnonzero(~good), [10, 20, 30, 40])
