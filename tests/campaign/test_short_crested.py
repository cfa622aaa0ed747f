"""The campaign's short-crested analysis: the directional distribution of each sea state,
the short-crested ensembles on the vector current, and their rows and tables."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from estuarywaves import cli
from estuarywaves.campaign import config
from estuarywaves.campaign import inputs as campaign_inputs
from estuarywaves.campaign.short_crested import SPREAD_SUFFIX
from estuarywaves.io import tables
from estuarywaves.seas import directions, spectra, spreading
from support.campaign_files import write_adcp_nc, write_spectra_csv

CONFIG = """
[campaign]
name = "synthetic, short-crested"
output = "out"
seed = 7
[spectra]
files = ["spectra.csv"]
band_hz = [0.04, 0.45]
frame = "surface"
timezone = "UTC"
[adcp]
files = ["adcp.nc"]
timezone = "UTC"
flood_direction = 90.0
slack_speed = 0.1
[pairing]
tolerance = "15min"
wave_direction = 270.0
[profiles]
methods = ["shifted"]
primary = "shifted"
[simulation]
n_components = 32
realisations = 4
duration_peak_periods = 60
max_ensembles = 2
directions = 4
short_crested_frequencies = 8
spread_s = 6
[run]
workers = 1
"""


@pytest.fixture(scope="module")
def analysed(tmp_path_factory: pytest.TempPathFactory):
    root = tmp_path_factory.mktemp("short_crested")
    write_spectra_csv(root / "spectra.csv", pd.date_range("2021-03-01T00:00", periods=4,
                                                           freq="3h"))
    write_adcp_nc(root / "adcp.nc", pd.date_range("2021-02-28T22:00", "2021-03-01T16:00",
                                                   freq="10min"))
    (root / "campaign.toml").write_text(CONFIG)
    assert cli.main(["analyze", str(root / "campaign.toml"), "--quiet"]) == 0
    return config.load_config(root / "campaign.toml"), root / "out"


def _read(out: Path, name: str) -> pd.DataFrame:
    return tables.read_table(out / f"{name}.csv")


def test_short_crested_rows_beside_the_long_crested_ones(analysed):
    cfg, out = analysed
    per = _read(out, "per_sea_state")
    ens = per[per["ensemble"].astype(bool)]
    for _, rows in ens.groupby("index"):
        names = set(rows["profile"])
        assert {"no_shear", "shifted", "no_shear" + SPREAD_SUFFIX,
                "shifted" + SPREAD_SUFFIX} <= names
    sc = per[per["profile"].str.endswith(SPREAD_SUFFIX)]
    assert len(sc) == 2 * len(ens["index"].unique())
    assert (sc["spreading_source"] == "cos-2s, s = 6 (assumed)").all()
    assert (sc["mc_realisations"] == 4).all()
    summary = (out / "summary.md").read_text()
    assert "Short-crested seas" in summary and "Forristall 2-D / 3-D" in summary


def test_short_crested_shear_free_row_carries_forristall_three_dimensional(analysed):
    cfg, out = analysed
    per = _read(out, "per_sea_state")
    free = per[per["profile"] == "no_shear" + SPREAD_SUFFIX]
    long = per[per["profile"] == "no_shear"].set_index("index")
    for _, r in free.iterrows():
        # same spectrum: the 3-D fit (Forristall 2000, eq. 12) on the long-crested
        # row's steepness and Ursell number
        lc = long.loc[r["index"]]
        assert np.isfinite(r["forristall_rogue"]) and np.isfinite(lc["forristall_rogue"])
        assert r["forristall_rogue"] != lc["forristall_rogue"]


def test_per_phase_reports_short_crested_statistics_with_intervals(analysed):
    _, out = analysed
    phase = _read(out, "per_phase")
    done = phase[phase["short_crested_sea_states"] > 0]
    assert not done.empty
    for col in ("sc_mc_skewness_change", "sc_mc_rogue_no_shear_lo", "sc_mc_rogue_shear_hi",
                "sc_forristall_rogue_no_shear", "sc_spreading_skewness_ratio"):
        assert col in phase
    assert np.isfinite(done["sc_mc_skewness_no_shear"]).all()


def _spec(**extra):
    f = np.arange(0.05, 0.3001, 0.01)
    e = spectra.jonswap(2 * np.pi * f, 2.0, 2 * np.pi / 9.0) * 2 * np.pi
    ds = xr.Dataset({"efth": (("time", "freq"), e[None])},
                    coords={"time": [np.datetime64("2021-03-01T00:00")], "freq": f})
    for name, value in extra.items():
        ds[name] = (("time", "freq"), np.broadcast_to(value, (1, f.size)).copy())
    return ds


def _cfg(**kw):
    base = dict(name="t", output=Path("out"), seed=0, spectra_files=(), adcp_files=(),
                band_hz=(0.04, 0.45), spreading="mem", spread_s=None, directions=4)
    base.update(kw)
    return config.CampaignConfig(**base)


def test_spreading_from_mean_direction_and_spread():
    # CDIP's spread is the circular spread σ = sqrt(2(1 − r1)) (degrees): the cos-2s fit has
    # r1 = 1 − σ²/2 about the file's mean direction, converted to the engine convention
    sigma_deg, dir_from = 30.0, 250.0
    spr, note = campaign_inputs.sea_state_spreading(_cfg(), _spec(dir=dir_from,
                                                                  spread=sigma_deg), 0, dir_from)
    assert note == "" and "mean direction and spread" in spr.source
    a1, b1, _, _ = spreading.moments(spr.theta, spr.density)
    r1 = np.hypot(a1, b1)
    assert np.allclose(r1, 1 - 0.5 * np.deg2rad(sigma_deg) ** 2, atol=1e-4)
    mean = np.arctan2(b1, a1)
    expect = float(directions.nautical_from_to_engine(dir_from))
    assert np.allclose(np.angle(np.exp(1j * (mean - expect))), 0.0, atol=1e-6)
    assert abs(np.angle(np.exp(1j * (spr.theta_mean - expect)))) < 1e-12


def test_spreading_from_moments_reproduces_them_in_the_engine_convention():
    # file moments of a cos-2s about 'from 300°' with s = 5 (r1 = 5/6, r2 = 20/42)
    alpha = np.deg2rad(300.0)
    r1, r2 = 5 / 6, 20 / 42
    mom = dict(a1=r1 * np.cos(alpha), b1=r1 * np.sin(alpha), a2=r2 * np.cos(2 * alpha),
               b2=r2 * np.sin(2 * alpha))
    spr, _ = campaign_inputs.sea_state_spreading(_cfg(), _spec(**mom), 0, 300.0)
    got = spreading.moments(spr.theta, spr.density)
    want = directions.moments_nautical_to_engine(*(mom[k] for k in ("a1", "b1", "a2", "b2")))
    for g, w in zip(got, want, strict=True):
        assert np.allclose(g, w, atol=1e-5)


def test_short_crested_frequency_bins_follow_the_file_by_default():
    """One bin per frequency of the file in the band (26 from 0.05 to 0.30 Hz), or the
    configured number; the schema's default is "file"."""
    from estuarywaves.campaign.schema import SimulationSection

    assert SimulationSection().short_crested_frequencies == "file"
    spec = _spec(dir=250.0, spread=30.0)
    spr, _ = campaign_inputs.sea_state_spreading(_cfg(), spec, 0, 250.0)
    assert spr.frequencies == 26 == spr.omega.size
    spr, _ = campaign_inputs.sea_state_spreading(_cfg(short_crested_frequencies=12), spec, 0,
                                                 250.0)
    assert spr.frequencies == 12


def test_spreading_assumption_only_when_configured():
    spr, note = campaign_inputs.sea_state_spreading(_cfg(), _spec(), 0, 270.0)
    assert spr is None and "spread_s" in note
    spr, note = campaign_inputs.sea_state_spreading(_cfg(spread_s=12.0), _spec(), 0, 270.0)
    r1 = np.hypot(*spreading.moments(spr.theta, spr.density)[:2])
    assert np.allclose(r1, 12 / 13, atol=1e-6)
    assert "assumed" in spr.source


def test_veering_columns_follow_the_synthetic_east_west_tide(analysed):
    # the synthetic current is east-west (north: 0.01 m/s noise) and the waves travel east:
    # the peak wave's mean shear lies along the waves (angle 0° or 180°), not across them
    _, out = analysed
    per = _read(out, "per_sea_state")
    rows = per[per["profile"] == "shifted"]
    assert np.isfinite(rows["shear_wave_angle_deg"]).all()
    strong = rows[rows["shear_along_1_s"].abs() > 0.01]
    assert not strong.empty
    assert (strong["shear_cross_1_s"].abs() < 0.2 * strong["shear_along_1_s"].abs()).all()
    angle = np.deg2rad(strong["shear_wave_angle_deg"].to_numpy())
    assert np.all(np.abs(np.sin(angle)) < 0.2)
    assert (rows["z_effective_m"] < 0).all()


def _spread_sea(theta_mean: float = 0.3):
    """A JONSWAP (Hs 2 m, Tp 8 s) spread cos-2s (s = 6) about ``theta_mean``."""
    from estuarywaves.campaign import short_crested

    omega = 2 * np.pi * np.linspace(0.05, 0.4, 60)
    density = spectra.jonswap(omega, hs=2.0, omega_p=2 * np.pi / 8.0)
    theta = np.arange(72) * (2 * np.pi / 72)
    d = np.cos((theta - theta_mean) / 2) ** 12
    d = np.tile(d / (d.sum() * 2 * np.pi / 72), (omega.size, 1))
    return omega, density, short_crested.SeaStateSpread(omega, theta, d, theta_mean, "cos-2s", 4)


def _earth_and_reference(u_along: float, theta_mean: float = 0.3):
    from estuarywaves.campaign import predictions, short_crested
    from estuarywaves.campaign.shear_effect import SimulationSettings
    from estuarywaves.fielddata import frames
    from estuarywaves.physics.profiles import uniform

    omega, density, spread = _spread_sea(theta_mean)
    settings = SimulationSettings(n_components=32, realisations=40, duration_peak_periods=60,
                                  seed=3, workers=1)
    ref = short_crested.analyse_short_crested(omega, density, "no_current" + SPREAD_SUFFIX,
                                              uniform(), spread, settings)
    current = frames.uniform_vector(u_along * np.array([np.cos(theta_mean),
                                                             np.sin(theta_mean)]))
    om, dens, mapped, _ = predictions.map_spread(omega, density, spread, current)
    earth = short_crested.EarthFrameSea(omega, density, spread, current)
    res = short_crested.analyse_short_crested(om, dens, "no_shear" + SPREAD_SUFFIX, uniform(),
                                              mapped, settings, earth=earth)
    return ref, res, earth, settings


def test_earth_frame_short_crested_ensemble_shares_the_no_current_random_numbers():
    """Sampled at an Earth-fixed point on the measured components, a current of zero gives the
    no-current ensemble to round-off, and one of 1 mm/s moves its skewness by about 1e-4 of
    itself (the current effect of 1 mm/s, not a different random sea; ensembles that
    did not share their components moved by 2.7 %)."""
    ref, still, _, _ = _earth_and_reference(0.0)
    assert still.mc_skewness == pytest.approx(ref.mc_skewness, rel=1e-12)
    assert still.mc_rogue == pytest.approx(ref.mc_rogue, rel=1e-12, abs=1e-15)
    _, slow, _, _ = _earth_and_reference(1e-3)
    change = slow.mc_skewness / ref.mc_skewness - 1
    assert 0 < abs(change) < 1e-3
    assert abs(slow.mc_skewness - ref.mc_skewness) < 0.02 * ref.mc_skewness_se


def test_earth_frame_components_solve_the_doppler_dispersion_relation():
    """Every component of the Earth-frame sea keeps the measured absolute frequency, direction
    and variance of the no-current component at its position, and its intrinsic (ω, k) solves
    ``ω_a = √(gk) + k U₀ cos(θ − θ_U)`` on a uniform opposing current of 0.5 m/s to 1e-10;
    the ensemble's skewness is the exact skewness of its kernels within 3 standard errors."""
    from estuarywaves import theory
    from estuarywaves.campaign import short_crested
    from estuarywaves.campaign.shear_effect import resample
    from estuarywaves.physics.profiles import uniform
    from estuarywaves.seas import spectra as sp
    from estuarywaves.seas.directional_sampling import directional_components

    ref, res, earth, settings = _earth_and_reference(-0.5)
    om_a, dens_a = resample(earth.omega, earth.density, 16 * settings.n_components)
    comps = directional_components(om_a, dens_a, earth.spreading.density, n_frequencies=8,
                                   n_directions=4, method="grid",
                                   theta_grid=earth.spreading.theta,
                                   spreading_omega=earth.spreading.omega, seed=3,
                                   random_amplitudes=False)
    params = sp.spectral_parameters(om_a, dens_a)
    sea, _ = short_crested.earth_frame_sea(earth, uniform(), 8, 4, 3, params, components=32)
    keep = sea.draws
    assert keep.size == comps.omega.size  # 0.5 m/s blocks none of an 8 s sea
    np.testing.assert_allclose(sea.omega, comps.omega[keep], rtol=1e-12)
    np.testing.assert_array_equal(sea.theta, comps.theta[keep])
    np.testing.assert_array_equal(sea.energy, comps.energy[keep])
    u = -0.5 * np.cos(sea.theta - 0.3)
    w_abs = np.sqrt(9.81 * sea.k) + sea.k * u
    np.testing.assert_allclose(w_abs, sea.omega, rtol=1e-10)
    exact = theory.second_order_skewness(sea.energy, sea.a_plus, sea.a_minus)
    assert abs(res.mc_skewness - exact) < 3 * res.mc_skewness_se
    # the opposing current steepens the waves: the paired current effect is positive
    assert res.mc_skewness > ref.mc_skewness
