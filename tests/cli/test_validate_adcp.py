"""``estuarywaves validate --adcp`` on a synthetic co-located pair: the shear effect recovered.

The current is ``U(z) = β(e^{αz} − 1)`` along the waves (α = 0.5 1/m, β = 0.5 m/s: an opposing
shear of 0.25 1/s at the surface, ``U(0) = 0``, so the Earth and surface frames coincide),
measured by an up-looking ADCP from 19 m to 1.5 m below the surface every 10 min.  The
record is the package's second-order sea simulated on that current in 20 m of water
(JONSWAP, Hs 3 m, Tp 6 s, to 0.45 Hz, its linear spectrum given as the spectra file; 128
components, a new realisation per 2-h block; a steep sea whose tail to higher frequencies
would give crest accelerations beyond g/2, which a real sea does not have), read back from
a CF netCDF file.  ``validate`` continues the ADCP profile to the surface (the campaign's
polynomial) and predicts with the sheared current, the uniform current of the same ``U(0)``
and no current: the measured skewness agrees with the sheared prediction, and its excess
over the shear-free prediction is the predicted shear effect, within the standard error.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from estuarywaves.cli.app import main
from estuarywaves.io.adcp_common import adcp_dataset
from estuarywaves.physics.profiles import exponential
from estuarywaves.seas import spectra
from estuarywaves.seas.random_sea import realisation, sea_state

ALPHA, BETA, DEPTH, HS, TP, FS = 0.5, 0.5, 20.0, 3.0, 6.0, 2.0
BLOCK_H, BLOCKS = 2, 6
pytestmark = pytest.mark.filterwarnings("ignore")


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
