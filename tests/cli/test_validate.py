"""``estuarywaves validate`` on the shared CDIP 067 record."""

from __future__ import annotations

import time
from pathlib import Path

import pandas as pd
import pytest

from estuarywaves.cli.app import main

CDIP = Path(__file__).resolve().parents[2] / "sample_data" / "067.20201225_1200.20201225_1600.nc"
pytestmark = pytest.mark.filterwarnings("ignore")


def test_validate_cdip_067(tmp_path, capsys):
    out = tmp_path / "v"
    t0 = time.perf_counter()
    rc = main(["validate", str(CDIP), "--spectra", str(CDIP), "--depth", "262",
               "--realisations", "4", "--output", str(out)])
    assert rc == 0 and time.perf_counter() - t0 < 60
    df = pd.read_csv(out / "validation_blocks.csv")
    for col in ("block_start [UTC]", "hs_m [m]", "measured_skewness [-]",
                "measured_skewness_se [-]", "predicted_skewness [-]"):
        assert col in df.columns
    assert len(df) == 9 and df["valid"].sum() == 8
    ok = df[df["valid"]]
    assert ok["hs_m [m]"].between(1.0, 1.4).all()
    assert ok["measured_skewness_se [-]"].mean() == pytest.approx(0.07, abs=0.015)
    assert ok["predicted_skewness_fixed [-]"].mean() == pytest.approx(0.016, abs=0.004)
    text = (out / "summary.md").read_text()
    assert "cannot test second-order theory" in text
    for name in ("crest_exceedance.png", "skewness_blocks.png", "skewness_bands.png",
                 "provenance.json", "validation_pooled.csv"):
        assert (out / name).exists()
    # the same band on both sides, its edges stated; the spectra's moments give the spread
    for col in ("band_lo_hz [Hz]", "band_hi_hz [Hz]", "measured_wave_band_skewness [-]",
                "predicted_wave_band_skewness [-]", "measured_low_frequency_contribution [-]",
                "predicted_low_frequency_contribution [-]",
                "predicted_low_frequency_contribution_short_crested [-]",
                "predicted_skewness_exact_band [-]", "suspect", "suspect_reason",
                "mc_band_lo_hz [Hz]"):
        assert col in df.columns, col
    assert (ok["band_lo_hz [Hz]"] < ok["band_hi_hz [Hz]"]).all()
    assert "## Skewness by band" in text and "Prediction: the leading-order skewness" in text
    assert "Plausibility:" in text
    # the exact second-order crest tail of the sensor's record, from 0.5 Hs up
    crest = pd.read_csv(out / "validation_crest.csv").set_index("level [-]")
    assert crest.loc[crest.index < 0.5, "pred_exact [-]"].isna().all()
    exact = crest.loc[[0.6, 0.8, 1.0], "pred_exact [-]"]
    assert (exact > 0).all() and exact.is_monotonic_decreasing
    # Rayleigh's tail for the levels in the block's linear Hs is not the sensor's
    assert (exact != crest.loc[[0.6, 0.8, 1.0], "pred_rayleigh [-]"]).all()


def test_validate_components_and_spread_options(tmp_path, capsys):
    """``--components`` sets the discrete sea (the exact finite-N sensitivity moves with it,
    the default prediction does not); ``--spread`` adds the short-crested predictions."""
    rows = {}
    for n in (32, 128):
        out = tmp_path / f"v{n}"
        assert main(["validate", str(CDIP), "--depth", "262", "--realisations", "1",
                     "--components", str(n), "--spread", "10", "--output", str(out)]) == 0
        rows[n] = pd.read_csv(out / "validation_blocks.csv").dropna(
            subset=["predicted_skewness [-]"])
    a, b = rows[32], rows[128]
    assert ((a["predicted_skewness [-]"] / b["predicted_skewness [-]"] - 1).abs() < 0.01).all()
    assert "predicted_skewness_short_crested [-]" in a.columns
    assert (a["predicted_skewness_short_crested [-]"] > 0).all()
    assert main(["validate", str(CDIP), "--components", "2"]) == 2
    assert "--components" in capsys.readouterr().err


def test_missing_elevation_unit_names_the_option(tmp_path, capsys):
    rec = tmp_path / "record.csv"
    rec.write_text("time,eta\n" + "\n".join(f"{i * 0.5},{0.1 * (i % 7)}" for i in range(50))
                   + "\n")
    assert main(["validate", str(rec), "--start", "2024-01-01T00:00Z"]) == 1
    err = capsys.readouterr().err
    assert "--units" in err and "units=" not in err and "\n" == err[-1] and err.count("\n") == 1


def test_validate_bad_option_is_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["validate", str(CDIP), "--depth", "shallow"])
    assert exc.value.code == 2
    assert main(["validate", str(tmp_path / "missing.nc")]) == 1
    assert "no such file" in capsys.readouterr().err


def _pressure_logger(path, hours=2.0, fs=2.0, h=12.0, zb=0.5, hs=1.0, tp=8.0):
    """A CF netCDF pressure logger (dbar, gauge) under a linear random sea on depth ``h``."""
    import numpy as np
    import xarray as xr

    from estuarywaves.physics.pressure_transfer import doppler_wavenumber, pressure_response

    n = int(hours * 3600 * fs)
    f = np.fft.rfftfreq(n, 1 / fs)
    rng = np.random.default_rng(4)
    s = np.where(f > 0.03, np.exp(-1.25 * (tp * np.maximum(f, 1e-9)) ** -4)
                 * np.maximum(f, 1e-9) ** -5, 0.0)
    c = (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) * np.sqrt(s)
    scale = hs / (4 * np.fft.irfft(c, n).std())
    k = doppler_wavenumber(2 * np.pi * np.maximum(f, 1e-6), h)
    kp = np.where(f > 0, pressure_response(k, zb - h, h), 0.0)
    p = 1025 * 9.81 * ((h - zb) + np.fft.irfft(c * kp, n) * scale) / 1e4
    t = np.datetime64("2023-05-01T00:00", "ns") + (np.arange(n) * 1e9 / fs).astype(
        "timedelta64[ns]")
    xr.Dataset({"pressure": ("time", p, {"units": "dbar",
                                         "standard_name": "sea_water_pressure"})},
               coords={"time": t}).to_netcdf(path)


def test_validate_a_pressure_logger(tmp_path, capsys):
    """A linear sea seen through a pressure logger: the converted blocks' Hs is the sea's
    (the energy above the cut-off, 1/K_p = 10, is a few per cent), its skewness zero within
    the standard errors, and the provenance says how the elevation was obtained."""
    import json

    rec = tmp_path / "logger.nc"
    _pressure_logger(rec)
    out = tmp_path / "vp"
    assert main(["validate", str(rec), "--source", "pressure", "--sensor-height", "0.5",
                 "--depth", "12", "--realisations", "2", "--output", str(out)]) == 0
    df = pd.read_csv(out / "validation_blocks.csv")
    ok = df[df["valid"]]
    assert len(ok) >= 3
    assert ok["hs_m [m]"].between(0.85, 1.05).all()
    z = ok["measured_skewness [-]"] / ok["measured_skewness_se [-]"]
    assert (z.abs() < 4).all()
    prov = json.loads((out / "provenance.json").read_text())
    assert prov["parameters"]["source"] == "pressure"
    assert main(["validate", str(rec), "--sensor-height", "0.5"]) == 2  # a usage error
    assert "--sensor-height: only with --source pressure" in capsys.readouterr().err
