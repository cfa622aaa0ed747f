"""Elevation readers against the raw variables of the shared files, and mangled inputs."""

from __future__ import annotations

import warnings
from pathlib import Path

import netCDF4
import numpy as np
import pytest
import xarray as xr
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from estuarywaves.io import ReadError, read_elevation
from estuarywaves.io.signature_ast import ast_from_dolfyn
from support.cdip_layouts import write_flat_cdip

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
CDIP = SAMPLE / "067.20201225_1200.20201225_1600.nc"
SPOTTER = SAMPLE / "clallam.spotter-pos-400ms.a1.20210903.160801_first1h.nc"
pytestmark = pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")


def test_cdip_xyz_against_raw_variables():
    ds = read_elevation(CDIP)
    with netCDF4.Dataset(CDIP) as nc:
        g = nc.groups["XYZ"]
        g.set_auto_mask(False)
        z = np.asarray(g["z"][:], dtype=float)
        flag = np.asarray(g["FlagPrimary"][:])
    valid = flag == 2
    assert ds.attrs["sensor_kind"] == "waverider" and ds.attrs["sample_rate_hz"] == 1.28
    assert int(ds["good"].sum()) == int(valid.sum()) == 18176
    assert ds.attrs["qc_count_missing"] == 2304
    np.testing.assert_array_equal(ds["eta"].values[valid], z[valid])
    assert np.isnan(ds["eta"].values[~valid]).all()
    raw = xr.open_dataset(CDIP, group="XYZ")["t"].values
    shift = (raw - ds["time"].values).astype("int64") / 1e9
    np.testing.assert_allclose(shift, 133.3, atol=1e-6)
    undelayed = read_elevation(CDIP, apply_filter_delay=False)
    np.testing.assert_array_equal(undelayed["time"].values, raw)


def test_cdip_flat_archive_layout_reads_as_the_group_layout(tmp_path):
    """CDIP's archive and realtime p1 files keep the displacements at the root as
    ``xyzZDisplacement`` ... with ``xyzStartTime``: detected by content, read alike."""
    flat = tmp_path / "067p1_d01.nc"
    write_flat_cdip(CDIP, flat)
    grouped, ds = read_elevation(CDIP), read_elevation(flat)
    assert ds.attrs["source_format"] == "cdip_xyz" and ds.attrs["cdip_layout"] == "flat"
    assert ds.attrs["sample_rate_hz"] == 1.28 and ds.attrs["filter_delay_s"] == pytest.approx(
        133.3, abs=1e-4)
    np.testing.assert_array_equal(ds["eta"].values, grouped["eta"].values)
    np.testing.assert_array_equal(ds["good"].values, grouped["good"].values)
    # the file's start time is in whole seconds; CDIP's sample times are start + n / rate
    dt = (ds["time"].values - grouped["time"].values).astype("int64") / 1e9
    assert np.abs(dt).max() < 1.0
    assert "north/south" in ds.attrs["displacement_convention"]
    bad = tmp_path / "no_rate.nc"
    write_flat_cdip(CDIP, bad, drop=("SampleRate",))
    with pytest.raises(ReadError, match=r"no_rate\.nc.*xyzSampleRate: variable is missing"):
        read_elevation(bad)


def test_spotter_netcdf_against_raw_variables():
    ds = read_elevation(SPOTTER)
    with netCDF4.Dataset(SPOTTER) as nc:
        nc.set_auto_mask(False)
        z = np.asarray(nc["z"][:], dtype=float)
        q = np.asarray(nc["qc_z"][:])
        t = np.asarray(nc["time"][:])
    assert ds.attrs["sensor_kind"] == "spotter" and ds.attrs["sample_rate_hz"] == 2.5
    nan = np.isnan(z) | np.isclose(z, -9999.0)
    assert ds.attrs["qc_count_missing"] == int(nan.sum()) == 12
    assert ds.attrs["qc_count_file_flag"] == int(((q & 1) != 0).sum() - ((q & 1 != 0) & nan).sum())
    # every file sample is kept at its own time, holes only where the file has none
    tt = (ds["time"].values.astype("int64") / 1e9)
    have = ds.attrs["qc_count_gap"]
    assert ds.sizes["time"] - have == z.size
    np.testing.assert_allclose(np.sort(tt[ds["qc_flag"].values & 4 == 0]), t, atol=1e-3)


def _write(tmp_path, text, name="rec.txt"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_text_seconds_with_start_and_units(tmp_path):
    t = np.arange(600) * 0.5
    z = 30 * np.sin(2 * np.pi * t / 8.0)
    p = _write(tmp_path, "time (s), eta [cm]\n" + "".join(f"{a},{b}\n" for a, b in zip(t, z,
                                                                                       strict=True)))
    ds = read_elevation(p, start="2021-01-01T00:00:00Z")
    assert ds.attrs["time_zone"] == "UTC" and ds.attrs["sample_rate_hz"] == 2.0
    np.testing.assert_allclose(ds["eta"].values, z / 100)
    assert str(ds["time"].values[0]) == "2021-01-01T00:00:00.000000000"
    assert ds.attrs["n_good"] == 600


def test_text_iso_times_and_missing_unit(tmp_path):
    lines = [f"2021-01-01T00:00:{s:02d}Z {0.1 * np.sin(s)}\n" for s in range(60)]
    p = _write(tmp_path, "".join(lines))
    with pytest.raises(ReadError, match="unit is not stated"):
        read_elevation(p)
    ds = read_elevation(p, units="m")
    assert ds.attrs["sample_rate_hz"] == 1.0 and ds.attrs["time_zone"] == "UTC"


def test_text_bad_line_names_the_line(tmp_path):
    p = _write(tmp_path, "t,eta [m]\n0,0.1\n1,0.2\n2,abc\n")
    with pytest.raises(ReadError, match="line 4"):
        read_elevation(p)


def test_text_with_more_columns_named_by_the_header(tmp_path):
    """A laser logger's CSV: date and time in two columns (the time with a space-free
    fraction), the range, the elevation in mm and a quality column."""
    t0 = np.datetime64("2022-06-01T10:00:00", "ms")
    lines = ["Date,Time,Range [m],Elevation [mm],Quality"]
    z = 400 * np.sin(np.arange(240) * 0.25 * 2 * np.pi / 6)
    for i, v in enumerate(z):
        ti = str(t0 + np.timedelta64(250 * i, "ms"))
        lines.append(f"{ti[:10]},{ti[11:]},{12 - v / 1000:.4f},{v:.2f},1,")
    p = _write(tmp_path, "\n".join(lines) + "\n", "laser.csv")
    ds = read_elevation(p, timezone="UTC")
    assert ds.attrs["source_format"] == "elevation_text" and ds.attrs["sample_rate_hz"] == 4.0
    assert ds.attrs["elevation_unit_in_file"] == "mm"
    np.testing.assert_allclose(ds["eta"].values, np.round(z, 2) / 1000, rtol=1e-12)
    assert ds["time"].values[0] == np.datetime64("2022-06-01T10:00:00", "ns")


def test_text_iso_times_with_a_space_in_a_comma_separated_file(tmp_path):
    body = "".join(f"2022-06-01 10:00:{s:02d},{0.1 * np.sin(s):.4f}\n" for s in range(60))
    ds = read_elevation(_write(tmp_path, "time,eta [m]\n" + body), timezone="UTC")
    assert ds.attrs["sample_rate_hz"] == 1.0 and ds.attrs["n_good"] == 60


def test_text_with_unnamed_extra_columns_says_which_columns_it_needs(tmp_path):
    p = _write(tmp_path, "time,range [m],quality\n0,1.0,1\n1,1.1,1\n")
    with pytest.raises(ReadError, match=r"line 1: columns time, range \[m\], quality: expected"):
        read_elevation(p)
    p = _write(tmp_path, "time,eta [m],quality\n0,1.0,1\n1,1.1\n", "short.csv")
    with pytest.raises(ReadError, match=r"line 3: expected 3 columns \(as the header\), got 2"):
        read_elevation(p)


def test_spotter_csv_layout(tmp_path):
    t = 1.63e9 + np.arange(500) * 0.4
    z = 200 * np.sin(2 * np.pi * np.arange(500) * 0.4 / 6)
    body = "".join(f"{i * 400},{a:.1f},{0.0},{0.0},{b:.3f}\n" for i, (a, b) in
                   enumerate(zip(t, z, strict=True)))
    p = _write(tmp_path, "millis,GPS_Epoch_Time(s),outx(mm),outy(mm),outz(mm)\n" + body,
               "0001_FLT.CSV")
    ds = read_elevation(p)
    assert ds.attrs["source_format"] == "spotter_csv" and ds.attrs["sample_rate_hz"] == 2.5
    np.testing.assert_allclose(ds["eta"].values, np.round(z, 3) / 1000)


def test_signature_ast_from_dolfyn_layout():
    t = np.datetime64("2022-05-01T00:00") + (np.arange(1024) * 250).astype("timedelta64[ms]")
    d = 10.0 + 0.5 * np.sin(np.arange(1024) * 0.25 * 2 * np.pi / 7)
    raw = xr.Dataset({"dist_ast": ("time_ast", d)}, coords={"time_ast": t}, attrs={"fs_ast": 4.0})
    ds = ast_from_dolfyn("x.nc", raw, timezone="UTC")
    assert ds.attrs["sensor_kind"] == "fixed" and ds.attrs["sample_rate_hz"] == 4.0
    np.testing.assert_allclose(ds["eta"].values, d - d.mean())
    with pytest.raises(ReadError, match="dist_ast"):
        ast_from_dolfyn("x.nc", raw.drop_vars("dist_ast"))


def test_unknown_format_lists_known(tmp_path):
    p = _write(tmp_path, "a b c d\n1 2 3 4\n")
    with pytest.raises(ReadError, match="known formats: cdip_xyz"):
        read_elevation(p)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                  HealthCheck.function_scoped_fixture])
@given(cut=st.integers(0, 400), junk=st.binary(max_size=30))
def test_mangled_text_records_give_read_errors(tmp_path, cut, junk):
    good = "time,eta [m]\n" + "".join(f"{i * 0.5},{0.1 * np.sin(i)}\n" for i in range(80))
    data = good.encode()[:cut] + junk + good.encode()[cut:]
    p = tmp_path / "mangled.txt"
    p.write_bytes(data)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            ds = read_elevation(p, units="m")
        except ReadError as exc:
            assert "\n" not in str(exc) and str(p) in str(exc)
        else:
            assert "eta" in ds


def _dolfyn_pressure(units="dbar", scale=1.0, n=3600, fs=1.0):
    """A dolfyn-layout Dataset: pressure(time) of a 10-s linear wave over a sensor 0.5 m up."""
    from estuarywaves.physics.pressure_transfer import doppler_wavenumber, pressure_response

    h, zb, a, w = 10.0, 0.5, 0.4, 2 * np.pi / 10.0
    t = np.arange(n) / fs
    k = doppler_wavenumber(np.array([w]), h)[0]
    kp = pressure_response(np.array([k]), zb - h, h)[0]
    eta = a * np.cos(w * t)
    dbar = 1025 * 9.81 * ((h - zb) + kp * eta) / 1e4
    time = np.datetime64("2020-08-15T00:00") + (t * 1e9).astype("timedelta64[ns]")
    ds = xr.Dataset({"pressure": ("time", dbar * scale, {"units": units})},
                    coords={"time": time}, attrs={"fs": fs})
    return ds, eta, h, zb


def test_adcp_pressure_from_dolfyn_layout():
    from estuarywaves.io.adcp_pressure import pressure_from_dolfyn
    from estuarywaves.physics.pressure_transfer import pressure_cutoff

    raw, eta, h, zb = _dolfyn_pressure()
    ds = pressure_from_dolfyn("x.nc", raw, sensor_height=zb, timezone="UTC")
    assert ds.attrs["source_format"] == "adcp_pressure" and ds.attrs["sensor_kind"] == "fixed"
    assert ds.attrs["time_zone"] == "UTC"
    wc, _ = pressure_cutoff(zb - float(ds["block_depth"][0]), float(ds["block_depth"][0]), 10.0)
    assert ds.attrs["pressure_cutoff_hz"] == pytest.approx(wc / (2 * np.pi), rel=1e-12)
    assert ds["block_depth"].values == pytest.approx(h, abs=1e-3)
    good = ds["good"].values
    assert good.sum() == 3600 - 120  # 60 s at either end not converted
    # per block, up to the least-squares line the block's detrend removes
    starts = np.searchsorted(ds["time"].values, ds["block_time"].values)
    for s, e in zip(starts, [*starts[1:], good.size], strict=True):
        sel = np.arange(s, e)[good[s:e]]
        d = ds["eta"].values[sel] - eta[sel]
        d -= np.polyval(np.polyfit(sel, d, 1), sel)
        assert np.max(np.abs(d)) < 1e-3 * eta.std()
    # the same record in Pa, and with dolfyn's h_deploy instead of sensor_height
    raw_pa, *_ = _dolfyn_pressure("Pa", 1e4)
    raw_pa.attrs["h_deploy"] = zb
    ds_pa = pressure_from_dolfyn("x.nc", raw_pa)
    np.testing.assert_allclose(ds_pa["eta"].values[good], ds["eta"].values[good], rtol=1e-9,
                               atol=1e-12)


@pytest.mark.parametrize("change, match", [
    (lambda d: d.drop_vars("pressure"), "variable pressure"),
    (lambda d: d.assign(pressure=d["pressure"].assign_attrs(units="degC")), "pressure: units"),
    (lambda d: d.assign(pressure=d["pressure"].assign_attrs(units="")), "pressure: units"),
])
def test_adcp_pressure_missing_or_misunit_names_the_variable(change, match):
    from estuarywaves.io.adcp_pressure import pressure_from_dolfyn

    raw, *_ = _dolfyn_pressure()
    with pytest.raises(ReadError, match=match):
        pressure_from_dolfyn("x.nc", change(raw), sensor_height=0.5)


def test_adcp_pressure_needs_the_sensor_height():
    from estuarywaves.io.adcp_pressure import pressure_from_dolfyn

    raw, *_ = _dolfyn_pressure()
    with pytest.raises(ReadError, match="sensor_height"):
        pressure_from_dolfyn("x.nc", raw)
    # gauge pressure taken as absolute: the sensor would be above the surface
    with pytest.raises(ReadError, match="pressure: .*above the surface"):
        pressure_from_dolfyn("x.nc", raw, sensor_height=0.5, atmospheric_pressure=20.0,
                             min_pressure=-100.0)


SIG1000 = Path("/work/shared/field_data/mhkit/dolfyn/Sig1000_tidal.nc")


@pytest.mark.skipif(not SIG1000.exists(), reason="shared Signature file not present")
def test_signature_pressure_file_through_read_elevation():
    pytest.importorskip("mhkit")
    with pytest.raises(ReadError, match="source='pressure'"):
        read_elevation(SIG1000)
    with pytest.raises(ReadError, match="sensor_height"):
        read_elevation(SIG1000, source="pressure")
    ds = read_elevation(SIG1000, source="pressure", sensor_height=0.5)
    # 100 s at 1 Hz: all within 60 s of an end, so nothing converted, and said so
    assert ds.attrs["pressure_units"] == "dbar" and ds.attrs["n_good"] == 0
    assert ds.attrs["pressure_unconverted_run_ends"] == 100
    assert ds["block_depth"].values == pytest.approx(9.72 * 1e4 / (1025 * 9.81) + 0.5, abs=0.02)
    with pytest.raises(ValueError, match="source"):
        read_elevation(SIG1000, source="bottom")
