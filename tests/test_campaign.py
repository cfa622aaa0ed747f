"""End-to-end campaign analysis on a small synthetic campaign with known shear."""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves import campaign, cli, config, profiles, shear_comparison, spectra
from estuarywaves.io.adcp_common import adcp_dataset

M2 = 12.42 * 3600.0  # s


def _write_spectra_csv(path: Path, times: pd.DatetimeIndex) -> None:
    f = np.arange(0.04, 0.4501, 0.01)
    rows = []
    for i, t in enumerate(times):
        hs = 2.0 + 0.1 * np.sin(i)
        e = 2 * np.pi * spectra.jonswap(2 * np.pi * f, hs, 2 * np.pi / 8.0, 3.3)
        rows += [f"{t.isoformat()},{fi:.4f},{ei:.8g}" for fi, ei in zip(f, e, strict=True)]
    path.write_text("time,frequency,density\n" + "\n".join(rows) + "\n")


def _write_adcp_nc(path: Path, times: pd.DatetimeIndex) -> None:
    """Up-looking ADCP in 20 m of water; east-west tide, strongest at the surface."""
    rng = np.random.default_rng(3)
    distance = np.arange(1.0, 19.5, 0.5)
    depth = 20.0
    z = -(depth - distance)
    t = (times - times[0]).total_seconds().to_numpy()
    amp = 0.8 * np.cos(2 * np.pi * t / M2)
    shape = 0.3 + 0.7 * np.exp(z / 4.0)
    ue = amp[:, None] * shape[None, :] + 2e-4 * rng.standard_normal((t.size, z.size))
    un = 0.01 * rng.standard_normal((t.size, z.size))
    ds = adcp_dataset(
        path, times.values, distance, ue, un, transducer_depth=np.full(t.size, depth),
        orientation="up", beam_angle=20.0, cell_size=0.5, fmt="synthetic",
    )
    ds.to_netcdf(path)


@pytest.fixture(scope="module")
def campaign_files(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("campaign")
    t_spec = pd.date_range("2021-03-01T00:00", periods=7, freq="2h")
    t_adcp = pd.date_range("2021-02-28T22:00", "2021-03-01T16:00", freq="10min")
    _write_spectra_csv(root / "spectra.csv", t_spec)
    _write_adcp_nc(root / "adcp.nc", t_adcp)
    (root / "campaign.toml").write_text(
        """
[campaign]
name = "synthetic"
output = "out"
seed = 7
[spectra]
files = ["spectra.csv"]
band_hz = [0.04, 0.45]
[adcp]
files = ["adcp.nc"]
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
    per = pd.read_csv(out / "per_sea_state.csv")
    phases = pd.read_csv(out / "per_phase.csv").set_index("phase")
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
    # every sea state has a shear-free row and one row per continuation
    counts = per.groupby("index")["profile"].apply(set)
    assert all(c == {"no_shear", "polynomial", "shifted", "zero_shear"} for c in counts)


def test_shear_free_rows_equal_the_no_current_simulation(analysed) -> None:
    cfg, out = analysed
    per = pd.read_csv(out / "per_sea_state.csv")
    inputs = campaign.load_inputs(cfg)
    states, _ = campaign.build_sea_states(cfg, inputs)
    s = states[2]
    settings = shear_comparison.SimulationSettings(
        n_components=cfg.n_components, realisations=cfg.realisations,
        duration_peak_periods=cfg.duration_peak_periods,
        seed=campaign.sea_state_seed(cfg.seed, s.index),
    )
    direct = shear_comparison.analyse_profile(s.omega, s.density, profiles.uniform(), "x", settings)
    row = per[(per["index"] == s.index) & (per["profile"] == "no_shear")].iloc[0]
    assert row["mc_skewness"] == pytest.approx(direct.mc_skewness, rel=1e-12)
    assert row["mc_crests"] == direct.mc_crests
    assert row["nb_skewness"] == pytest.approx(direct.nb_skewness, rel=1e-12)
    # the shear-free narrow-band skewness is 3 k_m σ (deep water, no current)
    om, dens = shear_comparison.resample(s.omega, s.density, 16 * cfg.n_components)
    p = spectra.spectral_parameters(om, dens)
    assert row["nb_skewness"] == pytest.approx(3 * p.omega_m**2 / 9.81 * p.sigma, rel=1e-9)


def test_same_numbers_with_two_dask_workers_and_on_rerun(analysed, campaign_files) -> None:
    cfg, out = analysed
    first = pd.read_csv(out / "per_sea_state.csv")
    import dataclasses

    cfg2 = dataclasses.replace(cfg, workers=2, output=campaign_files / "out2")
    res = campaign.run_campaign(cfg2, progress=False)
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

    monkeypatch.setattr(campaign, "screen", boom)
    base = (campaign_files / "campaign.toml").read_text()
    cases = {
        "missing": (base.replace('"spectra.csv"', '"nope.csv"'), "does not exist"),
        "method": (base.replace('"zero_shear"]', '"zero_shear", "cubic"]'), "'cubic'"),
        "section": (base + "\n[extra]\nx = 1\n", "unknown section"),
        "number": (base.replace("realisations = 6", "realisations = 'many'"), "realisations"),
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
        campaign.run_campaign(config.load_config(path), progress=False)
    assert time.perf_counter() - t0 < 30
    assert cli.main(["analyze", str(campaign_files / "bad_method.toml")]) == 1
    err = capsys.readouterr().err
    assert "unknown value 'cubic'" in err and "Traceback" not in err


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
    per = pd.read_csv(out / "per_sea_state.csv", parse_dates=["time"])
    csv = campaign_files / "fits.csv"
    assert cli.main(["fit", str(campaign_files / "spectra.csv"), "--band", "0.04", "0.45",
                     "--csv", str(csv)]) == 0
    fits = pd.read_csv(csv, parse_dates=["time"]).set_index("time")
    rows = per[per["profile"] == "no_shear"].set_index("time")
    common = rows.index.intersection(fits.index)
    assert len(common) >= 5
    np.testing.assert_allclose(rows.loc[common, "jonswap_gamma"], fits.loc[common, "gamma"],
                               rtol=1e-12)
