"""End-to-end campaign analysis on a small synthetic campaign with known shear."""

from __future__ import annotations

import os
import re
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves import cli, theory
from estuarywaves.campaign import config, pipeline, shear_effect
from estuarywaves.campaign import inputs as campaign_inputs
from estuarywaves.io import tables
from estuarywaves.physics import profiles
from estuarywaves.seas import spectra
from support.campaign_files import write_adcp_nc, write_spectra_csv


@pytest.fixture(scope="module")
def campaign_files(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("campaign")
    t_spec = pd.date_range("2021-03-01T00:00", periods=7, freq="2h")
    t_adcp = pd.date_range("2021-02-28T22:00", "2021-03-01T16:00", freq="10min")
    write_spectra_csv(root / "spectra.csv", t_spec)
    write_adcp_nc(root / "adcp.nc", t_adcp)
    (root / "campaign.toml").write_text(
        """
[campaign]
name = "synthetic"
output = "out"
seed = 7
[spectra]
files = ["spectra.csv"]
band_hz = [0.04, 0.45]
# a drifter (the paper's SWIFT): intrinsic frequencies, no Doppler step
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
methods = ["polynomial", "shifted", "zero_shear"]
primary = "shifted"
polynomial_degree = 3
[simulation]
n_components = 48
realisations = 6
duration_peak_periods = 120
max_ensembles = 7
[run]
workers = 1
"""
    )
    return root


@pytest.fixture(scope="module")
def analysed(campaign_files: Path):
    cfg = config.load_config(campaign_files / "campaign.toml")
    status = cli.main(["analyze", str(campaign_files / "campaign.toml"), "--quiet"])
    assert status == 0
    return cfg, campaign_files / "out"


def test_analyze_writes_tables_figures_provenance(analysed) -> None:
    _, out = analysed
    for name in ("per_sea_state", "per_phase", "extrapolation_comparison", "skipped"):
        assert (out / f"{name}.csv").is_file() and (out / f"{name}.md").is_file()
    for name in ("timeseries", "exceedance_by_phase", "profiles"):
        assert (out / f"{name}.png").stat().st_size > 10_000
    prov = __import__("json").loads((out / "provenance.json").read_text())
    assert prov["seed"] == 7 and len(prov["inputs"]) == 3
    assert all(len(i["sha256"]) == 64 for i in prov["inputs"])
    assert not list(out.glob(".*.tmp"))


def test_tables_follow_the_shear(analysed) -> None:
    _, out = analysed
    per = tables.read_table(out / "per_sea_state.csv")
    phases = tables.read_table(out / "per_phase.csv").set_index("phase")
    assert set(phases.index) >= {"ebb", "flood"}
    shifted = per[per["profile"] == "shifted"]
    # flood: the current runs with the waves and is strongest at the surface, i.e.
    # opposing shear in the surface frame (U' > 0): shorter waves, more skewness
    flood = shifted[shifted["phase"] == "flood"]
    ebb = shifted[shifted["phase"] == "ebb"]
    assert (flood["surface_shear"] > 0).all() and (ebb["surface_shear"] < 0).all()
    assert (flood["kp_shift"] > 0).all() and (ebb["kp_shift"] < 0).all()
    assert (flood["nb_skewness_change"] > 0).all() and (ebb["nb_skewness_change"] < 0).all()
    assert (flood["mc_skewness_change"] > 0).all() and (ebb["mc_skewness_change"] < 0).all()
    assert phases.loc["flood", "mc_skewness_change"] > 0 > phases.loc["ebb", "mc_skewness_change"]
    # the water depth of every sea state comes from the ADCP: 20 m + 0.5 m instrument height
    assert (per["depth_m"] == 20.5).all() and (per["depth_source"] == "adcp").all()
    # every sea state has a shear-free row and one row per continuation, on its depth, and
    # the deep-water assumption's rows for the shear-free reference and the primary one
    counts = per.groupby("index")["profile"].apply(set)
    expected = {"no_shear", "polynomial", "shifted", "zero_shear", "no_shear@deep",
                "shifted@deep"}
    assert all(c == expected for c in counts)
    deep = per[per["profile"].str.endswith("@deep")]
    assert deep["depth"].isna().all() and np.isinf(deep["kp_h"]).all()
    assert (per.loc[~per.index.isin(deep.index), "depth"] == 20.5).all()
    # the risk table carries the depth and the deep-water comparison
    for col in ("depth_mean_m", "kp_h_mean", "deep_mc_skewness_change", "deep_mc_rogue_no_shear",
                "forristall_rogue_no_shear", "invalid_sea_states"):
        assert col in phases.columns
    assert phases["depth_mean_m"].eq(20.5).all()
    assert (out / "summary.md").read_text().count("| phase | mean depth (m)") == 1


REFERENCE = Path(__file__).parent / "data" / "surface_frame_today"


@pytest.mark.parametrize("name", ["per_sea_state", "per_phase", "extrapolation_comparison"])
def test_surface_frame_tables_are_those_before_frames_existed(analysed, name) -> None:
    """A drifter campaign (``frame = "surface"``) reproduces the tables written before the
    frame of measurement was known to the campaign (data/surface_frame_today: this
    campaign's tables as written then), every column that existed then, to rounding: 1e-9 of
    each value and of its column's largest (a value that is zero to round-off, or a difference
    of nearly equal numbers, differs by an ulp between the numpy releases the project allows;
    a Doppler step, or any other physics, moves these columns by 1e-4 and more)."""
    _, out = analysed
    before = pd.read_csv(REFERENCE / f"{name}.csv")
    now = pd.read_csv(out / f"{name}.csv")
    assert len(now) == len(before)
    assert set(before.columns) <= set(now.columns)
    for col in before.columns:
        if before[col].dtype.kind in "fi":
            ref = before[col].to_numpy(float)
            scale = np.nanmax(np.abs(ref)) if np.isfinite(ref).any() else 0.0
            np.testing.assert_allclose(now[col].to_numpy(float), ref, rtol=1e-9,
                                       atol=1e-9 * scale, equal_nan=True, err_msg=col)
        else:
            assert now[col].fillna("").astype(str).tolist() == \
                before[col].fillna("").astype(str).tolist(), col
    if name == "per_sea_state":
        now = tables.read_table(out / f"{name}.csv")
        assert (now["frame"] == "surface").all()
        # the drifter's current effect is its shear effect: no_current is no_shear
        np.testing.assert_array_equal(now["nb_skewness_current_change"],
                                      now["nb_skewness_change"])
        assert not now["profile"].isin(["no_current"]).any()


def test_shear_free_rows_equal_the_no_current_simulation(analysed) -> None:
    cfg, out = analysed
    per = tables.read_table(out / "per_sea_state.csv")
    inputs = campaign_inputs.load_inputs(cfg)
    states, _ = campaign_inputs.build_sea_states(cfg, inputs)
    s = states[2]
    settings = shear_effect.SimulationSettings(
        n_components=cfg.n_components, realisations=cfg.realisations,
        duration_peak_periods=cfg.duration_peak_periods,
        seed=pipeline.sea_state_seed(cfg.seed, s.index),
    )
    assert s.depth == 20.5
    direct = shear_effect.analyse_profile(s.omega, s.density, profiles.uniform(), "x",
                                          settings, depth=s.depth)
    row = per[(per["index"] == s.index) & (per["profile"] == "no_shear")].iloc[0]
    assert row["mc_skewness"] == pytest.approx(direct.mc_skewness, rel=1e-12)
    assert row["mc_crests"] == direct.mc_crests
    assert row["nb_skewness"] == pytest.approx(direct.nb_skewness, rel=1e-12)
    # the shear-free narrow-band skewness on depth h is 6σ(A⁺ + A⁻₀) with the finite-depth
    # Stokes and set-down coefficients; in deep water it is 3 k_m σ
    om, dens = shear_effect.resample(s.omega, s.density, 16 * cfg.n_components)
    p = spectra.spectral_parameters(om, dens)
    a_fd = theory.stokes_coefficient_no_current(p.omega_m, s.depth)
    a0_fd = theory.setdown_coefficient_no_current(p.omega_m, s.depth)
    assert row["nb_skewness"] == pytest.approx(6 * p.sigma * (a_fd + a0_fd), rel=1e-7)
    deep = per[(per["index"] == s.index) & (per["profile"] == "no_shear@deep")].iloc[0]
    assert deep["nb_skewness"] == pytest.approx(3 * p.omega_m**2 / 9.81 * p.sigma, rel=1e-9)
    direct_deep = shear_effect.analyse_profile(s.omega, s.density, profiles.uniform(), "x",
                                               settings)
    assert deep["mc_skewness"] == pytest.approx(direct_deep.mc_skewness, rel=1e-12)


def test_same_numbers_with_two_dask_workers_and_on_rerun(analysed, campaign_files) -> None:
    cfg, out = analysed
    first = tables.read_table(out / "per_sea_state.csv")
    import dataclasses

    cfg2 = dataclasses.replace(cfg, workers=2, output=campaign_files / "out2")
    res = pipeline.run_campaign(cfg2, progress=False)
    again = res.per_sea_state.reset_index(drop=True)
    numeric = [c for c in again.columns if again[c].dtype.kind in "fi"]
    assert len(numeric) > 20
    np.testing.assert_array_equal(
        first[numeric].to_numpy(float), again[numeric].to_numpy(float)
    )
    assert res.per_sea_state["ensemble"].sum() > 0


def test_bad_configs_fail_before_computing(campaign_files: Path, monkeypatch, capsys) -> None:
    def boom(*a, **k):
        raise AssertionError("computation started")

    monkeypatch.setattr(pipeline, "screen", boom)
    base = (campaign_files / "campaign.toml").read_text()
    cases = {
        "missing": (base.replace('"spectra.csv"', '"nope.csv"'), "does not exist"),
        "method": (base.replace('"zero_shear"]', '"zero_shear", "cubic"]'), "'cubic'"),
        "section": (base + "\n[extra]\nx = 1\n", "unknown section"),
        "number": (base.replace("realisations = 6", "realisations = 'many'"), "realisations"),
        "zone": (base.replace('timezone = "UTC"\n[adcp]', 'timezone = "AST"\n[adcp]'),
                 r"\[spectra\] timezone: the abbreviation 'AST' is ambiguous"),
        "depth": (base.replace("[spectra]", "[site]\ndepth = -4\n\n[spectra]", 1),
                  r"\[site\] depth: .*expected a positive depth in metres or 'deep', got -4"),
        "depth_source": (base.replace("[spectra]", '[site]\ndepth_source = "config"\n\n[spectra]',
                                      1),
                         r"\[site\].*depth_source = 'config' needs a numeric depth"),
    }
    for name, (text, match) in cases.items():
        path = campaign_files / f"bad_{name}.toml"
        path.write_text(text)
        with pytest.raises(config.ConfigError, match=match):
            config.load_config(path)
    # no overlap in time: detected after reading, before any computation
    path = campaign_files / "bad_time.toml"
    path.write_text(base.replace('band_hz = [0.04, 0.45]',
                                 'band_hz = [0.04, 0.45]\ntime_offset = "400days"'))
    t0 = time.perf_counter()
    with pytest.raises(config.ConfigError, match="no spectrum lies within"):
        pipeline.run_campaign(config.load_config(path), progress=False)
    assert time.perf_counter() - t0 < 30
    assert cli.main(["analyze", str(campaign_files / "bad_method.toml")]) == 1
    err = capsys.readouterr().err
    assert "unknown value 'cubic'" in err and "Traceback" not in err
    # a record whose time zone nobody stated is refused before pairing
    path = campaign_files / "bad_zone.toml"
    path.write_text(base.replace('"adcp.nc"]\ntimezone = "UTC"\n', '"adcp.nc"]\n'))
    with pytest.raises(config.ConfigError, match=r"adcp times .*adcp.nc.*\[adcp\] timezone"):
        campaign_inputs.load_inputs(config.load_config(path))
    assert cli.main(["analyze", str(path), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert re.search(r"the adcp times .*timezone", err) and "Traceback" not in err


def test_configured_depth_overrides_and_checks(campaign_files: Path) -> None:
    import dataclasses

    cfg = config.load_config(campaign_files / "campaign.toml")
    inputs = campaign_inputs.load_inputs(cfg)
    states, skipped = campaign_inputs.build_sea_states(dataclasses.replace(cfg, depth="deep"),
                                                       inputs)
    assert states and skipped.empty
    assert all(s.depth is None and s.depth_source == "deep" for s in states)
    forced = dataclasses.replace(cfg, depth=25.0, depth_source="config")
    states, _ = campaign_inputs.build_sea_states(forced, inputs)
    assert {(s.depth, s.depth_source) for s in states} == {(25.0, "config")}
    # a forced depth above the deepest good bin (19 m down) skips every sea state, saying why
    shallow = dataclasses.replace(cfg, depth=10.0, depth_source="config")
    states, skipped = campaign_inputs.build_sea_states(shallow, inputs)
    assert not states and len(skipped) == 7
    assert skipped["reason"].str.contains("shallower than the deepest good ADCP bin").all()


def test_interrupted_report_leaves_no_partial_table(analysed, monkeypatch) -> None:
    from estuarywaves.plotting import common

    _, out = analysed
    before = (out / "per_phase.csv").read_bytes()
    real_replace = os.replace

    def interrupted(src, dst):
        if str(dst).endswith("per_phase.csv"):
            raise KeyboardInterrupt
        return real_replace(src, dst)

    monkeypatch.setattr(common.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        common.atomic_write_bytes(out / "per_phase.csv", b"partial")
    assert (out / "per_phase.csv").read_bytes() == before
    assert not list(out.glob(".*.tmp"))


def test_table_matches_the_single_step_commands(analysed, campaign_files, capsys) -> None:
    """The per-sea-state JONSWAP columns equal what ``estuarywaves fit`` prints."""
    _, out = analysed
    per = tables.read_table(out / "per_sea_state.csv")
    csv = campaign_files / "fits.csv"
    assert cli.main(["fit", str(campaign_files / "spectra.csv"), "--band", "0.04", "0.45",
                     "--csv", str(csv)]) == 0
    fits = tables.read_table(csv).set_index("time")
    rows = per[per["profile"] == "no_shear"].set_index("time")
    common = rows.index.intersection(fits.index)
    assert len(common) >= 5
    np.testing.assert_allclose(rows.loc[common, "jonswap_gamma"], fits.loc[common, "gamma"],
                               rtol=1e-12)


def test_time_zone_and_depth_keys(campaign_files: Path) -> None:
    base = (campaign_files / "campaign.toml").read_text()
    path = campaign_files / "keys.toml"
    path.write_text(base.replace('"adcp.nc"]\ntimezone = "UTC"', '"adcp.nc"]\ntimezone = "-0400"')
                    .replace("[spectra]", '[site]\ndepth = "deep"\n\n[spectra]', 1))
    cfg = config.load_config(path)
    assert cfg.spectra_timezone == "UTC" and cfg.adcp_timezone == "-0400"
    assert cfg.depth == "deep" and cfg.depth_source == "data"
    local = campaign_inputs.load_inputs(cfg).adcp[0]
    assert local.attrs["source_time_zone"] == "UTC-04:00"
    assert local.attrs["time_zone_method"] == "stated by the user (timezone keyword)"
    utc = campaign_inputs.load_inputs(config.load_config(campaign_files / "campaign.toml")).adcp[0]
    np.testing.assert_array_equal(local.time.values - utc.time.values, np.timedelta64(4, "h"))


def test_map_tasks_batches_keep_payload_order() -> None:
    from estuarywaves.runtime.scaleout import cluster, map_tasks

    payloads = [-(i % 7) * 1.5 for i in range(37)]
    here = map_tasks(abs, payloads, workers=1, progress=False)
    with cluster(2) as client:
        for size in (None, 1, 5, 100):
            got = map_tasks(abs, payloads, client=client, batch_size=size, progress=False)
            assert got == here
    assert map_tasks(abs, [], workers=2, progress=False) == []
    assert map_tasks(abs, payloads, workers=2, progress=False) == here
    # an existing dask cluster, by its scheduler address
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as lc:
        assert map_tasks(abs, payloads, scheduler=lc.scheduler_address, progress=False) == here


def test_exact_statistics_in_every_row_and_phase(analysed) -> None:
    _, out = analysed
    per = tables.read_table(out / "per_sea_state.csv")
    phases = tables.read_table(out / "per_phase.csv").set_index("phase")
    ok = per["error"].fillna("") == ""
    rows = per[ok]
    assert (rows["exact_rogue"] > 0).all() and (rows["exact_rogue"] < 1e-2).all()
    assert (rows["exact_components"] == 32).all()
    assert (rows["exact_cutoff_hz"] > 0.3).all()
    # the shear effect has the sign of the shear: opposing at flood, following at ebb
    shifted = rows[rows["profile"] == "shifted"]
    flood, ebb = shifted[shifted["phase"] == "flood"], shifted[shifted["phase"] == "ebb"]
    assert (flood["exact_rogue_ratio"] > 1).all() and (ebb["exact_rogue_ratio"] < 1).all()
    assert (np.sign(shifted["exact_skewness_change"]) == np.sign(
        shifted["nb_skewness_change"])).all()
    assert (flood["exact_largest_crest_1000_change"] > 0).all()
    # per phase: the mean of the per-sea-state ratios, inside its t-interval
    for phase in ("ebb", "flood"):
        sel = shifted[shifted["phase"] == phase]
        r = phases.loc[phase]
        assert r["exact_rogue_ratio"] == pytest.approx(sel["exact_rogue_ratio"].mean(), rel=1e-12)
        assert r["exact_rogue_ratio_lo"] < r["exact_rogue_ratio"] < r["exact_rogue_ratio_hi"]
        assert r["exact_rogue_shear"] == pytest.approx(sel["exact_rogue"].mean(), rel=1e-12)
    # the Monte Carlo counts of the ensembles against the exact probability of their own sea
    ens = rows[rows["ensemble"].astype(bool) & ~rows["profile"].str.endswith("@deep")]
    assert ens["mc_rogue_z"].notna().all() and (ens["mc_rogue_z"].abs() < 5).all()
    assert (ens["mc_rogue_exact"] > 0).all()
    # the cut-off and N sensitivity on the ensembles' primary and shear-free rows
    sens = ens[ens["profile"].isin(["shifted", "no_shear"])]
    assert sens["exact_rogue_double_n"].notna().all()
    assert (sens["exact_rogue_double_n"] / sens["exact_rogue"] - 1).abs().max() < 0.05
    summary = (out / "summary.md").read_text()
    assert "shear effect on P(crest > 1.25 Hs)" in summary
    assert "cut at 3 f_p / 4 f_p / 2N" in summary


def test_input_intervals_collapse_to_the_sampling_ones_without_input_noise(campaign_files):
    from dataclasses import replace as dc_replace

    from estuarywaves.campaign import uncertainty_summary

    cfg = config.load_config(campaign_files / "campaign.toml")
    quiet = dc_replace(cfg.uncertainty, scale=0.0)
    res = pipeline.run_campaign(config.replace(cfg, realisations=0, uncertainty=quiet))
    prim = res.per_sea_state[res.per_sea_state["profile"] == cfg.primary]
    for effect in ("exact_skewness_change", "exact_rogue_ratio", "exact_rogue"):
        np.testing.assert_array_equal(prim[effect + "_input_lo"], prim[effect])
        np.testing.assert_array_equal(prim[effect + "_input_hi"], prim[effect])
    for key in uncertainty_summary.PHASE_EFFECTS:
        np.testing.assert_array_equal(res.per_phase[key + "_input_lo"], res.per_phase[key + "_lo"])
        np.testing.assert_array_equal(res.per_phase[key + "_input_hi"], res.per_phase[key + "_hi"])
    d = res.differences.set_index("effect")
    np.testing.assert_array_equal(d["difference_lo"], d["difference_sampling_lo"])
    np.testing.assert_array_equal(d["p_value"], d["p_value_sampling"])
    # with the noise, the per-sea-state intervals open and the sources are recorded
    noisy = pipeline.run_campaign(config.replace(cfg, realisations=0))
    prim = noisy.per_sea_state[noisy.per_sea_state["profile"] == cfg.primary]
    assert np.all(prim["exact_skewness_change_input_hi"] > prim["exact_skewness_change"])
    assert set(prim["input_spectrum_source"]) == {"default"}
    assert set(prim["input_pairing_source"]) == {"data"}
    shares = noisy.budget.filter(like="share_").sum(axis=1)
    np.testing.assert_allclose(shares, 1.0, rtol=1e-12)
