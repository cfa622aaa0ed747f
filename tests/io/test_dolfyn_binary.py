"""ADCP binaries read through mhkit (io.dolfyn_binary): TRDI PD0 and Nortek AWAC geometry."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

import estuarywaves.io as eio
from estuarywaves.io import ReadError, ReadWarning
from support.adcp_samples import below_surface

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"
HAVE_MHKIT = importlib.util.find_spec("mhkit") is not None
needs_mhkit = pytest.mark.skipif(not HAVE_MHKIT, reason="mhkit not installed (estuarywaves[adcp])")


def test_binaries_need_mhkit(monkeypatch):
    monkeypatch.setitem(sys.modules, "mhkit", None)
    with pytest.raises(ImportError, match=r"estuarywaves\[adcp\]"):
        eio.read_adcp(SAMPLE / "RDI_test01.000")


@needs_mhkit
def test_trdi_up_looking_beam_coordinates():
    ds = eio.read_adcp(SAMPLE / "RDI_test01.000")
    assert ds.sizes == {"time": 22, "bin": 36}
    assert ds.attrs["orientation"] == "up"
    r = ds["range"].values
    assert r[0] == pytest.approx(2.0) and r[-1] == pytest.approx(19.5)
    d = ds["transducer_depth"].values
    assert np.median(d) == pytest.approx(215.5 * 1e4 / (1025 * 9.81), abs=0.1)
    np.testing.assert_allclose(ds["z"].values, below_surface(-(d[:, None] - r[None, :])))
    assert str(ds.time.values[0])[:19] == "2011-02-10T18:00:00"


@pytest.mark.filterwarnings("ignore::estuarywaves.io.ReadWarning")
@needs_mhkit
def test_trdi_down_looking_bottom_track():
    with pytest.warns(ReadWarning, match="31 invalid pressure"):
        eio.read_adcp(SAMPLE / "RDI_withBT.000")
    ds = eio.read_adcp(SAMPLE / "RDI_withBT.000", transducer_depth=0.3)
    assert ds.sizes == {"time": 1721, "bin": 17}
    assert ds.attrs["orientation"] == "down"
    r = ds["range"].values
    np.testing.assert_allclose(ds["z"].values, below_surface(-(0.3 + r)[None, :].repeat(1721, 0)))
    bed = (ds["qc_flag"].values & 16) > 0
    bt = ds["bottom_range"].values
    has_bt = np.isfinite(bt)
    assert 0.5 < has_bt.mean() < 0.8  # about a third of the ensembles lack bottom track
    assert 7.0 < np.median(bt[has_bt]) < 10.5
    # the bed is mostly 7.6-10.2 m away, so the far cells are flagged and the near ones not
    # (about 17 % of the bottom-track ensembles report the bed ~1 m away: flagged throughout)
    assert bed[has_bt, -1].all()
    assert bed[has_bt, 9:].mean() > 0.99
    assert bed[has_bt, :4].mean() < 0.2
    assert not bed[~has_bt].any()
    lim = bt[:, None] * np.cos(np.deg2rad(20)) - 1.0
    assert np.array_equal(bed, has_bt[:, None] & (r[None, :] > lim))
    # water depth from the bottom track, only where there is one
    wd = ds["water_depth"].values
    np.testing.assert_allclose(wd[has_bt], 0.3 + bt[has_bt])
    assert np.isnan(wd[~has_bt]).all()
    assert "bottom-track" in ds.attrs["water_depth_method"]


@needs_mhkit
def test_nortek_awac_up_looking_mooring():
    ds = eio.read_adcp(SAMPLE / "AWAC_test01_first450kB.wpr")
    assert ds.attrs["source_format"] == "nortek_binary"
    assert ds.sizes == {"time": 1497, "bin": 20}
    assert ds.attrs["orientation"] == "up"  # status bit 0 of every ensemble
    r = ds["range"].values
    assert r[0] == pytest.approx(1.4) and r[-1] == pytest.approx(20.4)
    d = ds["transducer_depth"].values
    np.testing.assert_allclose(ds["z"].values, below_surface(-(d[:, None] - r[None, :])))
    wet = d > 50
    # the file's comment says "times PDT": 12:07:27 PDT is 19:07:27 UTC
    assert ds.attrs["time_zone"] == "UTC" and ds.attrs["source_time_zone"] == "UTC-07:00"
    assert "times PDT" in ds.attrs["time_zone_method"]
    assert str(ds.time.values[wet][0])[:19] == "2012-06-12T19:07:27"
    with pytest.raises(ReadError, match="disagrees with the file, whose times are UTC-07:00"):
        eio.read_adcp(SAMPLE / "AWAC_test01_first450kB.wpr", timezone="UTC")
    # water depth: no height above the bed in the file, the documented default
    np.testing.assert_allclose(ds["water_depth"].values[wet], d[wet] + 0.5)
    assert "default" in ds.attrs["water_depth_method"]
    assert np.median(d[wet]) == pytest.approx(57.3 * 1e4 / (1025 * 9.81), abs=0.3)
    assert ds["good"].values[wet].mean() > 0.99  # 20 m of profile, far below the surface
    speed = np.hypot(ds.u_east, ds.u_north).where(ds.good).mean("bin").values[wet]
    assert 0.6 < np.median(speed) < 1.0  # README: depth-mean median 0.76 m/s (whole dive)
