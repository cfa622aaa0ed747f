"""A moored buoy's campaign: spectra in the Earth frame, the three predictions, two effects."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from scipy import optimize
from scipy.integrate import trapezoid

from estuarywaves import cli
from estuarywaves.campaign import config, pipeline, predictions, shear_effect, short_crested
from estuarywaves.campaign import inputs as campaign_inputs
from estuarywaves.campaign.shear_effect import ProfileResult
from estuarywaves.fielddata import frames
from estuarywaves.io import tables
from estuarywaves.physics import profiles
from estuarywaves.seas import spectra
from support.campaign_files import write_adcp_nc, write_spectra_csv

G = 9.81

CONFIG = """
[campaign]
name = "synthetic, moored"
output = "out"
seed = 7
[spectra]
files = ["spectra.csv"]
band_hz = [0.04, 0.45]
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
methods = ["shifted", "polynomial"]
primary = "shifted"
polynomial_degree = 3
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
    root = tmp_path_factory.mktemp("moored")
    write_spectra_csv(root / "spectra.csv",
                       pd.date_range("2021-03-01T00:00", periods=5, freq="3h"))
    write_adcp_nc(root / "adcp.nc",
                   pd.date_range("2021-02-28T22:00", "2021-03-01T16:00", freq="10min"))
    (root / "campaign.toml").write_text(CONFIG)
    assert cli.main(["analyze", str(root / "campaign.toml"), "--quiet"]) == 0
    out = root / "out"
    per = tables.read_table(out / "per_sea_state.csv")
    return config.load_config(root / "campaign.toml"), out, per


def _rows(per, name):
    return per[per["profile"] == name].set_index("index").sort_index()


def test_the_frame_is_earth_by_default_and_in_every_row_and_the_provenance(analysed):
    _, out, per = analysed
    assert (per["frame"] == "earth").all()
    prov = json.loads((out / "provenance.json").read_text())
    assert list(prov["spectra_frames"].values()) == ["earth"]
    assert prov["config"]["frames"] == [None]
    expected = {"no_current", "no_shear", "shifted", "polynomial", "no_shear/polynomial",
                "no_shear@deep", "shifted@deep"}
    for _, names in per.groupby("index")["profile"]:
        assert expected <= set(names)
    for col in ("surface_current_along_m_s", "surface_current_cross_m_s", "doppler_peak",
                "tp_intrinsic_s", "tp_absolute_s", "blocked_share"):
        assert per[col].notna().all(), col


def test_no_current_is_the_prediction_made_before_the_frame_was_known(analysed):
    """``no_current`` (the measured spectrum as intrinsic, U = 0, a record at a fixed point)
    is the analysis of the measured spectrum on no current, as ``no_shear`` was before."""
    cfg, _, per = analysed
    states, _ = campaign_inputs.build_sea_states(cfg, campaign_inputs.load_inputs(cfg))
    ens = per.loc[per["ensemble"].astype(bool), "index"].unique()
    s = next(x for x in states if x.index == ens[0])
    settings = shear_effect.SimulationSettings(
        n_components=cfg.n_components, realisations=cfg.realisations,
        duration_peak_periods=cfg.duration_peak_periods,
        seed=pipeline.sea_state_seed(cfg.seed, s.index))
    direct = shear_effect.analyse_profile(s.omega, s.density, profiles.uniform(), "x", settings,
                                          depth=s.depth)
    row = _rows(per, "no_current").loc[s.index]
    assert row["nb_skewness"] == pytest.approx(direct.nb_skewness, rel=1e-12)
    assert row["mc_skewness"] == pytest.approx(direct.mc_skewness, rel=1e-12)
    nc = _rows(per, "no_current")
    assert (nc["doppler_peak"] == 0).all() and (nc["surface_current_along_m_s"] == 0).all()


def test_doppler_shift_of_the_uniform_current_prediction(analysed):
    """``no_shear``: ``ω_a = √(gk tanh kh) + k U₀`` at the peak, closed form; on the flood
    (current with the waves) the intrinsic waves are longer and less steep than ``no_current``
    predicts, on the ebb shorter and steeper."""
    _, _, per = analysed
    uni, nc = _rows(per, "no_shear"), _rows(per, "no_current")
    for i, r in uni.iterrows():
        wa, u0, h = 2 * np.pi / r["tp_absolute_s"], r["surface_current_along_m_s"], r["depth_m"]
        k = optimize.brentq(lambda k, u0=u0, wa=wa, h=h: np.sqrt(G * k * np.tanh(k * h))
                            + k * u0 - wa, 1e-6, 5 * wa**2 / G, xtol=1e-14)
        assert r["doppler_peak"] == pytest.approx(k * u0 / (wa - k * u0), rel=1e-6)
        assert 2 * np.pi / r["tp_intrinsic_s"] == pytest.approx(wa - k * u0, rel=1e-9)
        assert r["tp_absolute_s"] == pytest.approx(nc.loc[i, "tp_s"], rel=1e-12)
    flood, ebb = uni["phase"] == "flood", uni["phase"] == "ebb"
    assert (uni.loc[flood, "surface_current_along_m_s"] > 0).all()
    assert (uni.loc[flood, "nb_skewness"] < nc.loc[flood, "nb_skewness"]).all()
    assert (uni.loc[ebb, "nb_skewness"] > nc.loc[ebb, "nb_skewness"]).all()
    assert (uni.loc[ebb, "nb_skewness_current_change"] > 0).all()


def test_shear_effect_against_the_uniform_current_of_the_same_surface_value(analysed):
    _, _, per = analysed
    for m, ref in (("shifted", "no_shear"), ("polynomial", "no_shear/polynomial")):
        rows, free, none = _rows(per, m), _rows(per, ref), _rows(per, "no_current")
        np.testing.assert_allclose(rows["surface_current_along_m_s"],
                                   free["surface_current_along_m_s"], rtol=0)
        np.testing.assert_allclose(rows["nb_skewness_change"],
                                   rows["nb_skewness"] / free["nb_skewness"] - 1, rtol=1e-12)
        np.testing.assert_allclose(rows["nb_skewness_current_change"],
                                   rows["nb_skewness"] / none["nb_skewness"] - 1, rtol=1e-12)
    # the surface shear still changes skewness with the sign of the paper
    sh = _rows(per, "shifted")
    assert (sh.loc[sh["phase"] == "flood", "nb_skewness_change"] > 0).all()
    assert (sh.loc[sh["phase"] == "ebb", "nb_skewness_change"] < 0).all()


def test_risk_tables_and_summary_show_both_effects(analysed):
    _, out, per = analysed
    phases = tables.read_table(out / "per_phase.csv").set_index("phase")
    for col in ("current_nb_skewness_change", "current_mc_skewness_change",
                "current_mc_skewness_change_lo", "sc_current_mc_skewness_change",
                "doppler_peak_mean", "blocked_share_max"):
        assert col in phases.columns, col
    assert phases.loc["ebb", "current_nb_skewness_change"] > 0
    # short-crested: on the no-current sea's own components (common random numbers)
    with_sc = phases[phases["short_crested_sea_states"] > 0]
    assert len(with_sc)
    for col in ("sc_current_mc_skewness_change", "sc_current_nb_skewness_change"):
        assert with_sc[col].notna().all(), col
    comp = tables.read_table(out / "extrapolation_comparison.csv")
    assert set(comp["profile"]) == {"shifted", "polynomial"}
    assert (comp.loc[comp["profile"] == "shifted", "nb_skewness_u0_change"] == 0).all()
    poly = comp[comp["profile"] == "polynomial"]
    # the polynomial's surface current is stronger than the shifted one's: its Doppler
    # shift alone moves the uniform-current skewness
    assert (poly["nb_skewness_u0_change"].abs() > 1e-4).all()
    text = (out / "summary.md").read_text()
    assert "Frame of the spectra: `earth`" in text
    assert text.count("current effect, Monte Carlo") == 1
    assert "| ebb | short-crested | earth |" in text
    spread = per[per["profile"].str.endswith(short_crested.SPREAD_SUFFIX)]
    assert set(spread["profile"]) == {"no_current~spread", "no_shear~spread", "shifted~spread"}
    assert spread["mc_skewness"].notna().all()


def _jonswap(tp=8.0, hs=2.0):
    om = 2 * np.pi * np.linspace(0.04, 0.45, 60)
    return om, spectra.jonswap(om, hs, 2 * np.pi / tp, 3.3)


def test_a_strong_opposing_current_blocks_and_flags_the_prediction():
    """2 m/s against 8 s waves in deep water: nothing above ``g/(4|U|)`` = 1.23 rad/s."""
    om, dens = _jonswap()
    plan = predictions.Plan("no_shear", profiles.uniform(), None,
                            profiles.ShiftedProfile(profiles.uniform(), -2.0), -2.0)
    m = predictions.map_plan(om, dens, plan, "earth")
    beyond = om >= G / 8.0
    share = trapezoid(np.where(beyond, dens, 0.0), om) / trapezoid(dens, om)
    assert m.blocked_share == pytest.approx(share, abs=0.02)
    assert m.blocked_share > frames.BLOCKED_LIMIT and not m.error
    assert m.omega.max() < G / 4.0  # every kept intrinsic frequency below ω* = g/(2|U|)
    res = predictions.frame_fields(ProfileResult("no_shear", 0, 0, 0, 0, 0, 0, 0), m, "earth")
    assert not res.valid and "blocked share" in res.validity_note
    # steeper than the measured spectrum suggests: k_p > ω_a,p²/g
    assert m.doppler_peak < -0.1 and "Doppler shift" in res.validity_note


def test_spread_mapping_conserves_variance_and_is_the_identity_without_current():
    om, dens = _jonswap()
    theta = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    d = np.exp(8 * np.cos(theta - 0.3))
    d /= d.sum() * (2 * np.pi / 360)
    spread = short_crested.SeaStateSpread(om, theta, np.tile(d, (om.size, 1)), 0.3, "test", 4)
    still = profiles.vector(profiles.uniform(), profiles.uniform())
    w, s, sp, share = predictions.map_spread(om, dens, spread, still)
    assert share == 0
    np.testing.assert_allclose(np.interp(om, w, s), dens, rtol=1e-6)
    # the directional distribution itself is kept (not smoothed by the mapping's directions),
    # up to the share of the directions below 10⁻⁴ of the peak, given to the others
    np.testing.assert_allclose(sp.at(float(om[20])), d, rtol=1e-4, atol=1e-4 * d.max())
    # a following uniform current along the waves: variance kept, frequencies lowered
    moving = frames.uniform_vector(np.array([0.5 * np.cos(0.3), 0.5 * np.sin(0.3)]))
    w, s, sp, share = predictions.map_spread(om, dens, spread, moving)
    assert share == 0
    assert trapezoid(s, w) == pytest.approx(trapezoid(dens, om), rel=2e-3)
    assert w[np.argmax(s)] < om[np.argmax(dens)]
    row = sp.at(float(w[np.argmax(s)]))
    assert np.sum(row) * (2 * np.pi / 360) == pytest.approx(1.0, rel=1e-12)
    assert theta[np.argmax(row)] == pytest.approx(0.3, abs=np.deg2rad(8))
