"""``estuarywaves analyze`` and ``demo``: bad files, options and TOML values, one line each."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from support.command_line import (
    CMAR,
    GEOMETRY,
    assert_clean_error,
    bad_files,
    campaign_toml,
    run_cli,
)


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return bad_files(tmp_path_factory.mktemp("bad"))


def test_analyze_unreadable_input_files(tmp_path: Path, files: dict[str, Path]) -> None:
    for key in ("garbage", "truncated", "empty"):
        cfg = campaign_toml(tmp_path, spectra=files[key], name=f"{key}.toml")
        line = assert_clean_error(run_cli("analyze", cfg), 1, str(files[key]))
        assert "analyze" in line


def test_analyze_wrong_kind_of_file(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path, spectra=CMAR)
    assert_clean_error(run_cli("analyze", cfg), 1, str(CMAR), "ADCP file")


def test_analyze_cmar_without_geometry_and_unknown_key(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path, geometry="")
    assert_clean_error(run_cli("analyze", cfg), 1, "[adcp] geometry", "instrument_height")
    cfg = campaign_toml(tmp_path, geometry=GEOMETRY.replace("bin_size", "bin_sise"))
    assert_clean_error(run_cli("analyze", cfg), 1, "does not take bin_sise", "known keywords")
    cfg = campaign_toml(tmp_path, geometry=GEOMETRY.replace("bin_size = 1.0", 'bin_size = "1m"'))
    assert_clean_error(run_cli("analyze", cfg), 1, "bin_size", "expected a number", "'1m'")


def test_analyze_records_that_overlap_nowhere(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path, extra_spectra='time_offset = "0s"')
    assert_clean_error(run_cli("analyze", cfg), 1, "no spectrum lies within", "time_offset")


def test_analyze_empty_and_reversed_time_window(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path, extra_spectra='time_offset = "-390days"\n'
                        'start = "2030-01-01"\nend = "2030-01-02"')
    assert_clean_error(run_cli("analyze", cfg), 1, "no spectrum lies in the window")
    cfg = campaign_toml(tmp_path, extra_spectra='start = "2019-01-19"\nend = "2019-01-18"')
    assert_clean_error(run_cli("analyze", cfg), 1, "[spectra]", "is after end", "line ")


def test_analyze_config_not_utf8_and_missing(tmp_path: Path, files: dict[str, Path]) -> None:
    assert_clean_error(run_cli("analyze", files["latin1"]), 1, str(files["latin1"]),
                       "line 2", "not UTF-8")
    assert_clean_error(run_cli("analyze", tmp_path / "nope.toml"), 1, "nope.toml",
                       "does not exist")
    assert_clean_error(run_cli("analyze", files["dir"]), 1, "is a directory")


def test_analyze_scheduler_unreachable_or_malformed(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path)
    assert_clean_error(run_cli("analyze", cfg, "--scheduler", "tcp://127.0.0.1:9"), 1,
                       "--scheduler tcp://127.0.0.1:9", "not reachable")
    assert_clean_error(run_cli("analyze", cfg, "--scheduler", "http://nowhere"), 2,
                       "--scheduler", "tcp://HOST:PORT")
    cfg = campaign_toml(tmp_path, run='scheduler = "tcp://host:notaport"', name="s.toml")
    assert_clean_error(run_cli("analyze", cfg), 1, "[run] scheduler", "tcp://HOST:PORT")


def test_analyze_output_is_a_file_found_before_computing(tmp_path: Path,
                                                         files: dict[str, Path]) -> None:
    cfg = campaign_toml(tmp_path)
    res = run_cli("analyze", cfg, "--output", files["a_file"])
    assert_clean_error(res, 1, str(files["a_file"]), "is a file")
    assert "campaign 't'" not in res.stdout  # nothing was read or computed


@pytest.mark.skipif(os.geteuid() == 0, reason="permissions do not bind root")
def test_analyze_output_not_writable(tmp_path: Path) -> None:
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        res = run_cli("analyze", campaign_toml(tmp_path), "--output", locked / "out")
        assert_clean_error(res, 1, str(locked), "not writable")
    finally:
        locked.chmod(0o755)


@pytest.mark.parametrize(
    ("option", "value", "needle"),
    [
        ("--realisations", "-5", "option --realisations"),
        ("--max-ensembles", "-5", "option --max-ensembles"),
        ("--workers", "0", "option --workers"),
        ("--seed", "-1", "option --seed"),
        ("--depth", "-3", "option --depth"),
    ],
)
def test_analyze_options_go_through_the_schema(tmp_path: Path, option: str, value: str,
                                               needle: str) -> None:
    res = run_cli("analyze", campaign_toml(tmp_path), option, value)
    assert_clean_error(res, 2, needle)


@pytest.mark.parametrize(
    ("simulation", "run", "needle"),
    [
        ("realisations = 40.5", "", "[simulation] realisations: input should be a valid integer"),
        ('realisations = "40"', "", "[simulation] realisations"),
        ("realisations = -5", "", "greater than or equal to 0"),
        ("max_ensembles = -5", "", "[simulation] max_ensembles"),
        ("n_components = 100000", "", "[simulation] n_components"),
        ("", "workers = 0", "[run] workers"),
        ("colour = 1", "", "unknown key"),
    ],
)
def test_toml_values_are_strict(tmp_path: Path, simulation: str, run: str, needle: str) -> None:
    cfg = campaign_toml(tmp_path, simulation=simulation, run=run)
    line = assert_clean_error(run_cli("analyze", cfg), 1, needle, str(cfg))
    assert ", line " in line


def test_toml_durations_need_units(tmp_path: Path) -> None:
    cfg = campaign_toml(tmp_path, extra_spectra="time_offset = 5")
    assert_clean_error(run_cli("analyze", cfg), 1, "[spectra] time_offset", "unit")
    cfg = campaign_toml(tmp_path, extra_spectra='time_offset = "5"')
    assert_clean_error(run_cli("analyze", cfg), 1, "has no unit")


def test_toml_depth_key(tmp_path: Path) -> None:
    from estuarywaves.campaign import config

    for value, expected in (('"deep"', "deep"), ("12.5", 12.5)):
        cfg = campaign_toml(tmp_path)
        cfg.write_text(cfg.read_text() + f"[site]\ndepth = {value}\n")
        assert config.load_config(cfg).depth == expected
    cfg.write_text(cfg.read_text().replace("depth = 12.5", 'depth = "shallow"'))
    assert_clean_error(run_cli("analyze", cfg), 1, "[site] depth", "'deep'")


def test_demo_missing_sample_data(tmp_path: Path) -> None:
    assert_clean_error(run_cli("demo", "--sample-data", tmp_path), 2, "--sample-data",
                       "demo_campaign.toml")


def test_analyze_depth_shallower_than_the_bins_is_one_short_line(tmp_path: Path) -> None:
    res = run_cli("analyze", campaign_toml(tmp_path), "--depth", "1", "--quiet")
    line = assert_clean_error(res, 1, "paired spectra is usable", "× water depth 1.00 m (config)",
                              "shallower than the deepest good ADCP bin")
    assert len(line) < 400, line  # one reason of a kind, counted, not one per sea state


def test_toml_frame_keys(tmp_path: Path) -> None:
    toml = Path(campaign_toml(tmp_path))
    text = toml.read_text()
    toml.write_text(text.replace("[spectra]\n", '[spectra]\nframe = "moored"\n', 1))
    assert_clean_error(run_cli("analyze", toml), 1, "[spectra] frame", "'earth' or 'surface'")
    toml.write_text(text.replace("[spectra]\n", '[spectra]\nfile_frames = { "x.nc" = '
                                 '"surface" }\n', 1))
    assert_clean_error(run_cli("analyze", toml), 1, "file_frames: 'x.nc' is not one of")
