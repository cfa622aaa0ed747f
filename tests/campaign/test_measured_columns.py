"""Measured columns of a campaign: an elevation record's blocks beside the predictions."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves import cli
from estuarywaves.campaign import config, measured_columns, pipeline, report
from estuarywaves.io import tables
from estuarywaves.io.elevation_records import read_elevation
from estuarywaves.records.block_statistics import block_statistics
from estuarywaves.runtime.atomic import staged_folder
from support.campaign_files import write_adcp_nc, write_spectra_csv
from support.table_readback import assert_reads_back

TOML = """
[campaign]
name = "measured"
output = "{output}"
seed = 3
[spectra]
files = ["spectra.csv"]
timezone = "UTC"
[adcp]
files = ["adcp.nc"]
timezone = "UTC"
flood_direction = 90.0
[pairing]
tolerance = "15min"
wave_direction = 270.0
[profiles]
methods = ["shifted"]
[simulation]
n_components = 32
realisations = 0
"""

ELEVATION = """
[elevation]
files = ["record.csv"]
block = "20min"
"""

GAP = (pd.Timestamp("2021-03-01T02:03"), pd.Timestamp("2021-03-01T02:16"))


def _write_record(path: Path) -> None:
    """1 Hz ISO-timed CSV from 23:50 to 02:25 with a gap from 02:03 to 02:16; weakly
    nonlinear (``η₁ + 0.04 η₁²``) so that the skewness is positive."""
    rng = np.random.default_rng(11)
    t = pd.date_range("2021-02-28T23:50", "2021-03-01T02:25", freq="1s")
    s = (t - t[0]).total_seconds().to_numpy()
    f = np.linspace(0.08, 0.2, 40)
    a = 0.5 * np.sqrt(np.exp(-(((f - 0.125) / 0.02) ** 2)))
    a *= 0.5 / np.sqrt(0.5 * np.sum(a**2))  # Hs ≈ 2 m
    eta1 = (a * np.cos(2 * np.pi * f * s[:, None] + rng.uniform(0, 2 * np.pi, f.size))).sum(1)
    eta = eta1 + 0.04 * (eta1**2 - np.mean(eta1**2))
    keep = ~((t >= GAP[0]) & (t < GAP[1]))
    lines = [f"{ti.strftime('%Y-%m-%dT%H:%M:%SZ')},{e:.5f}"
             for ti, e in zip(t[keep], eta[keep], strict=True)]
    path.write_text("time,eta [m]\n" + "\n".join(lines) + "\n")


@pytest.fixture(scope="module")
def root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("measured")
    write_spectra_csv(root / "spectra.csv",
                       pd.date_range("2021-03-01T00:00", periods=3, freq="2h"))
    write_adcp_nc(root / "adcp.nc",
                   pd.date_range("2021-02-28T22:00", "2021-03-01T06:00", freq="10min"))
    _write_record(root / "record.csv")
    (root / "plain.toml").write_text(TOML.format(output="plain"))
    (root / "measured.toml").write_text(TOML.format(output="measured") + ELEVATION)
    return root


@pytest.fixture(scope="module")
def runs(root: Path):
    out = {}
    for name in ("plain", "measured"):
        cfg = config.load_config(root / f"{name}.toml")
        result = pipeline.run_campaign(cfg, progress=False)
        with staged_folder(cfg.output) as st:
            report.write_campaign(result, figures=False, folder=st.path)
        out[name] = (cfg, result)
    return out


def test_measured_columns_equal_block_statistics(root: Path, runs) -> None:
    cfg, result = runs["measured"]
    per = result.per_sea_state
    cols = list(measured_columns.SEA_STATE_COLUMNS)
    assert list(per.columns[-len(cols):]) == cols
    rec = read_elevation(root / "record.csv")
    t = rec["time"].values
    row = per[per["time"] == pd.Timestamp("2021-03-01T00:00")].iloc[0]
    a = np.datetime64("2021-03-01T00:00", "ns")
    sel = (t >= a) & (t < a + np.timedelta64(20, "m"))
    ref = block_statistics(rec["eta"].values[sel], rec["good"].values[sel], 1.0, time=t[sel],
                           start=a)
    exc = ref.exceedance([1.25]).iloc[0]
    assert row["measured_reason"] == "" and row["measured_file"] == "record.csv"
    assert row["measured_sensor"] == "fixed"
    assert row["measured_block_start"] == pd.Timestamp(a)
    assert row["measured_samples"] == 1200 and row["measured_good_samples"] == ref.n_good
    for col, value in (("measured_hs_m", ref.hs), ("measured_skewness", ref.skewness),
                       ("measured_skewness_se", ref.skewness_se),
                       ("measured_kurtosis", ref.kurtosis), ("measured_crests", ref.n_crests),
                       ("measured_rogue_count", exc["n_exceed"]), ("measured_rogue", exc["p"]),
                       ("measured_rogue_lo", exc["p_lo"]), ("measured_rogue_hi", exc["p_hi"])):
        assert row[col] == pytest.approx(value, rel=1e-12), col
    assert 1.5 < row["measured_hs_m"] < 2.5 and row["measured_skewness"] > 0
    assert row["measured_qc_gap"] == 0
    # the measured values are the sea state's: the same in each of its rows
    same = per[per["index"] == row["index"]]
    assert len(same) > 1 and (same["measured_hs_m"] == row["measured_hs_m"]).all()


def test_blocks_without_enough_record_say_why(runs) -> None:
    _, result = runs["measured"]
    per = result.per_sea_state.drop_duplicates("index").set_index("time")
    assert len(per) == 3  # no sea state dropped
    gap = per.loc[pd.Timestamp("2021-03-01T02:00")]
    assert np.isnan(gap["measured_hs_m"]) and np.isnan(gap["measured_skewness"])
    assert gap["measured_qc_gap"] == (GAP[1] - GAP[0]).total_seconds()
    assert "only 420 of 1200 samples" in gap["measured_reason"]
    assert "780 gap" in gap["measured_reason"]
    none = per.loc[pd.Timestamp("2021-03-01T04:00")]
    assert np.isnan(none["measured_hs_m"]) and np.isnan(none["measured_samples"])
    assert none["measured_reason"].startswith("no elevation record covers the block")


def test_risk_table_gains_measured_columns(runs) -> None:
    cfg, result = runs["measured"]
    phases = result.per_phase
    assert list(phases.columns[-len(measured_columns.PHASE_COLUMNS):]) == list(
        measured_columns.PHASE_COLUMNS)
    per = result.per_sea_state
    prim = per[(per["profile"] == cfg.primary) & np.isfinite(per["measured_hs_m"])]
    assert int(phases["measured_sea_states"].sum()) == len(prim) == 1
    r = phases[phases["measured_sea_states"] == 1].iloc[0]
    m = prim.iloc[0]
    assert r["measured_skewness"] == pytest.approx(m["measured_skewness"])
    assert np.isnan(r["measured_skewness_lo"])  # one sea state: no t-interval
    assert r["predicted_skewness_nb"] == pytest.approx(m["nb_skewness"])
    assert r["measured_minus_predicted_skewness"] == pytest.approx(
        m["measured_skewness"] - m["nb_skewness"])
    # the fixed sensor's leading-order skewness from the analysed spectrum: near the
    # narrow-band value of the same sea state, and its difference from the measured one
    assert m["measured_sensor"] == "fixed"
    assert m["predicted_skewness_sensor"] == pytest.approx(m["nb_skewness"], rel=0.3)
    assert r["predicted_skewness_sensor"] == pytest.approx(m["predicted_skewness_sensor"])
    assert r["measured_minus_predicted_skewness_sensor"] == pytest.approx(
        m["measured_skewness"] - m["predicted_skewness_sensor"])
    unmeasured = per[~np.isfinite(per["measured_hs_m"])]
    assert unmeasured["predicted_skewness_sensor"].isna().all()
    assert (r["measured_rogue_count"], r["measured_crests"]) == (
        m["measured_rogue_count"], m["measured_crests"])
    assert r["measured_rogue_lo"] - 1e-15 <= r["measured_rogue"] <= r["measured_rogue_hi"]
    md = report.risk_table_markdown(phases)
    assert "skewness measured" in md and "P(crest > 1.25 Hs), measured" in md
    assert all(line.count("|") == md.splitlines()[0].count("|") for line in md.splitlines())


def test_t_and_wilson_intervals_over_sea_states() -> None:
    per = pd.DataFrame({
        "index": [0, 1, 2, 0, 1, 2], "phase": ["ebb"] * 6,
        "profile": ["shifted"] * 3 + ["no_shear"] * 3,
        "nb_skewness": [0.1, 0.12, 0.11, 0.09, 0.1, 0.1],
        "measured_hs_m": [1.0, 1.1, np.nan] * 2, "measured_skewness": [0.2, 0.1, np.nan] * 2,
        "measured_kurtosis": [3.1, 3.0, np.nan] * 2,
        "measured_rogue_count": [1, 0, np.nan] * 2, "measured_crests": [200, 300, np.nan] * 2,
    })
    r = measured_columns.phase_columns(per, "shifted").loc["ebb"]
    from statsmodels.stats.proportion import proportion_confint
    from statsmodels.stats.weightstats import DescrStatsW

    lo, hi = DescrStatsW([0.2, 0.1]).tconfint_mean(0.05)
    assert r["measured_sea_states"] == 2
    assert (r["measured_skewness"], r["measured_skewness_lo"], r["measured_skewness_hi"]) == (
        pytest.approx(0.15), pytest.approx(lo), pytest.approx(hi))
    wl, wh = proportion_confint(1, 500, method="wilson")
    assert (r["measured_rogue"], r["measured_rogue_lo"], r["measured_rogue_hi"]) == (
        pytest.approx(1 / 500), pytest.approx(wl), pytest.approx(wh))
    assert r["predicted_skewness_nb"] == pytest.approx(0.11)
    assert r["predicted_skewness_nb_no_shear"] == pytest.approx(0.095)


def test_tables_unchanged_without_elevation(runs) -> None:
    _, plain = runs["plain"]
    _, meas = runs["measured"]
    assert plain.elevation is None
    for name in ("per_sea_state", "per_phase"):
        a, b = getattr(plain, name), getattr(meas, name)
        assert not any(c.startswith("measured_") for c in a.columns)
        pd.testing.assert_frame_equal(a, b[list(a.columns)])
    assert report.risk_table_markdown(plain.per_phase) == report.risk_table_markdown(
        meas.per_phase[list(plain.per_phase.columns)])


def test_written_tables_and_provenance(root: Path, runs) -> None:
    cfg, result = runs["measured"]
    out = Path(cfg.output)
    assert_reads_back(out / "per_sea_state.csv", result.per_sea_state)
    assert_reads_back(out / "per_phase.csv", result.per_phase)
    head = pd.read_csv(out / "per_sea_state.csv", nrows=0).columns
    assert "measured_hs_m [m]" in head and "measured_block_start [UTC]" in head
    prov = json.loads((out / "provenance.json").read_text())
    hashed = {Path(i["path"]).name: i["sha256"] for i in prov["inputs"]}
    assert hashed["record.csv"] == report.file_sha256(root / "record.csv")
    assert "elevation records: 1 file(s)" in (out / "summary.md").read_text()
    plain_prov = json.loads((Path(runs["plain"][0].output) / "provenance.json").read_text())
    assert len(plain_prov["inputs"]) == 3


def test_block_defaults_to_the_spectra_interval() -> None:
    t = pd.date_range("2021-03-01", periods=4, freq="1h").values
    assert measured_columns.block_interval(t) == pd.Timedelta("1h")
    assert measured_columns.block_interval(t[:1]) == pd.Timedelta("30min")
    assert measured_columns.block_interval(t, pd.Timedelta("20min")) == pd.Timedelta("20min")
    rec = measured_columns.ElevationRecords([], (), pd.Timedelta("30min"), "centre")
    assert rec.window(pd.Timestamp("2021-03-01T01:00"))[0] == np.datetime64(
        "2021-03-01T00:45", "ns")


@pytest.mark.parametrize(("section", "match"), [
    ('files = ["record.csv"]\nsensor = "buoy"',
     r"line 2\d: \[elevation\] sensor: unknown value 'buoy'; expected 'fixed'"),
    ('files = ["record.csv"]\nblock = "30"', r"\[elevation\] block: .*has no unit"),
    ('files = ["record.csv"]\nblock = "-5min"', r"\[elevation\].*block must be a positive"),
    ('files = ["record.csv"]\nblok = "30min"',
     r"\[elevation\] blok: unknown key; known: files, sensor"),
    ('files = ["record.csv"]\nalign = "middle"', r"\[elevation\] align: unknown value"),
    ('files = ["record.csv"]\nstart = "yesterday"', r"\[elevation\] start: expected a date"),
    ('files = ["record.csv"]\ntimezone = "Mars/Olympus"', r"\[elevation\] timezone"),
    ("files = []", r"\[elevation\] files: give at least one file"),
    ("sensor = 'fixed'", r"\[elevation\] files: give at least one file"),
    ('files = ["nothere.csv"]', r"\[elevation\] files: .*nothere.csv does not exist"),
])
def test_bad_elevation_keys_give_one_line(root: Path, section: str, match: str) -> None:
    path = root / "bad.toml"
    path.write_text(TOML.format(output="bad") + "[elevation]\n" + section + "\n")
    with pytest.raises(config.ConfigError, match=match) as err:
        config.load_config(path)
    assert "\n" not in str(err.value) and str(path) in str(err.value)


def test_record_without_a_clock_zone_is_a_config_error(root: Path) -> None:
    text = (root / "record.csv").read_text().replace("Z,", ",")
    (root / "naive.csv").write_text(text)
    path = root / "naive.toml"
    path.write_text(TOML.format(output="naive") + '[elevation]\nfiles = ["naive.csv"]\n')
    cfg = config.load_config(path)
    with pytest.raises(config.ConfigError, match=r"\[elevation\] timezone: the clock of") as e:
        measured_columns.read_records(cfg)
    assert "\n" not in str(e.value)
    # given the zone, it reads as UTC
    path.write_text(TOML.format(output="naive")
                    + '[elevation]\nfiles = ["naive.csv"]\ntimezone = "UTC"\n')
    recs = measured_columns.read_records(config.load_config(path), [])
    assert recs.records[0].attrs["time_zone"] == "UTC"
    assert recs.block == pd.Timedelta("30min")
    assert tables.unit_of("measured_rogue_hi") == "-"


@pytest.mark.parametrize(("section", "match"), [
    ('files = ["record.csv"]\nsensor = "buoy"', "[elevation] sensor: unknown value 'buoy'"),
    ('files = ["mangled.csv"]', "mangled.csv"),
])
def test_command_line_errors_are_one_line(root: Path, capsys, section: str, match: str) -> None:
    (root / "mangled.csv").write_text("time,eta [m]\n2021-03-01T00:00:00Z,0.1\nnot a line\n")
    path = root / "cli.toml"
    path.write_text(TOML.format(output="cli") + "[elevation]\n" + section + "\n")
    assert cli.main(["analyze", str(path), "--quiet", "--no-figures"]) == 1
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err and "Traceback" not in err
    assert not (root / "cli").exists()
