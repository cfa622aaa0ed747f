"""``estuarywaves validate`` on the shared CDIP 067 record, a pressure logger and a
synthetic co-located ADCP pair (the shear effect recovered)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from estuarywaves.cli.app import main
from estuarywaves.io.adcp_common import adcp_dataset
from estuarywaves.physics.profiles import exponential
from estuarywaves.seas import spectra
from estuarywaves.seas.random_sea import realisation, sea_state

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


# ``estuarywaves validate --adcp`` on a synthetic co-located pair: the shear effect recovered.
#
# The current is ``U(z) = β(e^{αz} − 1)`` along the waves (α = 0.5 1/m, β = 0.5 m/s: an opposing
# shear of 0.25 1/s at the surface, ``U(0) = 0``, so the Earth and surface frames coincide),
# measured by an up-looking ADCP from 19 m to 1.5 m below the surface every 10 min.  The
# record is the package's second-order sea simulated on that current in 20 m of water
# (JONSWAP, Hs 3 m, Tp 6 s, to 0.45 Hz, its linear spectrum given as the spectra file; 128
# components, a new realisation per 2-h block; a steep sea whose tail to higher frequencies
# would give crest accelerations beyond g/2, which a real sea does not have), read back from
# a CF netCDF file.  ``validate`` continues the ADCP profile to the surface (the campaign's
# polynomial) and predicts with the sheared current, the uniform current of the same ``U(0)``
# and no current: the measured skewness agrees with the sheared prediction, and its excess
# over the shear-free prediction is the predicted shear effect, within the standard error.
ALPHA, BETA, DEPTH, HS, TP, FS = 0.5, 0.5, 20.0, 3.0, 6.0, 2.0
BLOCK_H, BLOCKS = 2, 6


def _pair(tmp_path):
    om = np.linspace(0.5, 2.8, 3000)
    sea = sea_state(om, spectra.jonswap(om, HS, 2 * np.pi / TP), exponential(ALPHA, BETA),
                    n_components=128, depth=DEPTH)
    n = int(BLOCK_H * 3600 * FS)
    t = np.arange(n) / FS
    eta = np.concatenate([np.sum(realisation(sea, t, seed=21, index=i), axis=0)
                          for i in range(BLOCKS)])
    t0 = np.datetime64("2023-06-01T00:00", "ns")
    times = t0 + (np.arange(eta.size) * (1e9 / FS)).astype("timedelta64[ns]")
    rec = tmp_path / "laser.nc"
    xr.Dataset({"eta": ("time", eta, {"units": "m",
                                      "standard_name": "sea_surface_height_above_mean_sea_level"})},
               coords={"time": times}).to_netcdf(rec)
    t_adcp = pd.date_range(str(t0), periods=BLOCK_H * BLOCKS * 6 + 1, freq="10min")
    distance = np.arange(1.0, 18.6, 0.5)
    z = -(DEPTH - distance)
    u = BETA * (np.exp(ALPHA * z) - 1.0)
    rng = np.random.default_rng(5)
    ue = np.broadcast_to(u, (t_adcp.size, z.size)) + 2e-4 * rng.standard_normal((t_adcp.size,
                                                                                  z.size))
    f = np.linspace(0.06, 0.44, 96)
    e = 2 * np.pi * spectra.jonswap(2 * np.pi * f, HS, 2 * np.pi / TP)
    rows = [f"{pd.Timestamp(t0 + np.timedelta64(i * BLOCK_H * 3600, 's')).isoformat()}Z,"
            f"{fi:.5f},{ei:.8g}" for i in range(BLOCKS) for fi, ei in zip(f, e, strict=True)]
    spec = tmp_path / "spectra.csv"
    spec.write_text("time,frequency,density\n" + "\n".join(rows) + "\n")
    adcp = tmp_path / "adcp.nc"
    adcp_dataset(adcp, t_adcp.values, distance, ue, np.zeros_like(ue),
                 transducer_depth=np.full(t_adcp.size, DEPTH), orientation="up",
                 beam_angle=20.0, cell_size=0.5, fmt="synthetic", instrument_height=0.0,
                 attrs={"time_zone": "UTC"}).to_netcdf(adcp)
    return rec, spec, adcp


def test_validate_adcp_recovers_the_shear_effect(tmp_path):
    rec, spec, adcp = _pair(tmp_path)
    out = tmp_path / "v"
    assert main(["validate", str(rec), "--spectra", str(spec), "--adcp", str(adcp),
                 "--wave-direction", "270",
                 "--depth", str(DEPTH), "--sensor", "fixed", "--block", f"{BLOCK_H}h",
                 "--components", "64", "--realisations", "1", "--output", str(out)]) == 0
    b = pd.read_csv(out / "validation_blocks.csv")
    b.columns = [c.split(" [")[0] for c in b.columns]
    assert len(b) == BLOCKS and b["valid"].all() and not b["suspect"].any()
    assert (b["adcp_bins"] > 20).all() and (b["adcp_dt_s"].abs() <= 300).all()
    # the polynomial continues the top 1.5 m: U(0) within a tenth of β of the true 0
    assert b["current_u0_m_s"].abs().max() < 0.1 * BETA
    # above its top bin the polynomial has less shear than the exponential (about 10 % at z = 0)
    assert ((b["current_surface_shear_1_s"] > 0.8 * ALPHA * BETA)
            & (b["current_surface_shear_1_s"] < ALPHA * BETA)).all()
    effect = float((b["predicted_skewness_sheared"]
                    - b["predicted_skewness_uniform_current"]).mean())
    pooled = pd.read_csv(out / "validation_pooled.csv").set_index("model")
    pooled.columns = [c.split(" [")[0] for c in pooled.columns]
    se = float(pooled.loc["uniform_current", "mean_difference_se"])
    assert effect > 3 * se  # the shear effect is there to be seen
    measured_effect = float(pooled.loc["uniform_current", "mean_difference"])
    assert measured_effect == pytest.approx(effect, abs=2 * se)
    assert abs(float(pooled.loc["sheared", "z_score"])) < 2.0
    # U(0) ≈ 0: the uniform current is nearly no current (its Doppler shift is small)
    assert float(pooled.loc["no_current", "mean_predicted"]) == pytest.approx(
        float(pooled.loc["uniform_current", "mean_predicted"]), abs=0.2 * se)
    text = (out / "summary.md").read_text()
    assert "ADCP current, sheared vs uniform" in text
