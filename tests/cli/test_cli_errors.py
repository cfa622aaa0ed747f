"""Bad input on the command line: one line naming the problem, an exit status, no traceback.

Every case runs the command line's ``main(argv)`` in this process, with its
stdout and stderr captured, and checks the exit status (2 usage, 1
data/config/runtime, whether returned or raised by the option parser as
``SystemExit``), that no traceback is printed and that stderr names the problem.
An exception escaping ``main`` fails the test.  The entry point
``python -m estuarywaves.cli`` is run as a subprocess by
:func:`test_module_entry_point_in_a_process`.
"""

from __future__ import annotations

import contextlib
import gzip
import os
import subprocess
import sys
from dataclasses import dataclass
from io import StringIO
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves.cli.app import main

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "sample_data"
CDIP = SAMPLE / "cdip.036.c1.20200210.180000_first10days.nc"
CMAR = SAMPLE / "2019-01-17_Long_Beach.txt"
GEOMETRY = 'geometry = { instrument_height = 0.5, first_bin_range = 1.0, bin_size = 1.0 }'


@dataclass
class Completed:
    """The exit status and the text a command printed on stdout and stderr."""

    returncode: int
    stdout: str
    stderr: str


def run_cli(*args: object) -> Completed:
    """``estuarywaves ARGS`` through ``main(argv)`` in this process, its output captured."""
    out, err = StringIO(), StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
            status = code if isinstance(code, int) else (0 if code is None else 1)
    return Completed(int(status), out.getvalue(), err.getvalue())


def run_cli_process(*args: object, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python -m estuarywaves.cli ARGS`` as a subprocess."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    return subprocess.run(
        [sys.executable, "-m", "estuarywaves.cli", *map(str, args)],
        capture_output=True, text=True, env=env, cwd=ROOT, timeout=timeout,
    )


def assert_clean_error(res: Completed | subprocess.CompletedProcess, status: int,
                       *needles: str) -> str:
    err = res.stderr
    assert res.returncode == status, (res.returncode, err[-2000:])
    assert "Traceback" not in err and "Traceback" not in res.stdout, err[-2000:]
    lines = [ln for ln in err.splitlines() if ": error: " in ln]
    assert len(lines) == 1, err
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def campaign_toml(tmp: Path, *, spectra: Path = CDIP, adcp: Path = CMAR, geometry: str = GEOMETRY,
                  extra_spectra: str = 'time_offset = "-390days"',
                  simulation: str = "realisations = 2\nmax_ensembles = 1",
                  run: str = "workers = 1", name: str = "c.toml") -> Path:
    text = f"""
[campaign]
name = "t"
output = "out"
[spectra]
files = ["{spectra}"]
{extra_spectra}
[adcp]
files = ["{adcp}"]
timezone = "UTC-04:00"
{geometry}
[simulation]
{simulation}
[run]
{run}
"""
    path = tmp / name
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("bad")
    out = {}
    out["empty"] = d / "empty.csv"
    out["empty"].write_bytes(b"")
    out["garbage"] = d / "garbage.dat"
    out["garbage"].write_bytes(bytes(range(256)) * 8)
    out["truncated"] = d / "truncated.nc"
    out["truncated"].write_bytes(CDIP.read_bytes()[:3000])
    out["gz_truncated"] = d / "trunc.txt.gz"
    out["gz_truncated"].write_bytes(gzip.compress(b"#YY MM DD hh mm .0200\n" * 50)[:40])
    f = np.round(np.arange(0.05, 0.30001, 0.01), 4)
    e = np.exp(-((f - 0.1) / 0.03) ** 2)
    rows = [f"2020-01-01T00:00:00Z,{fi:.4f},{ei:.6g}" for fi, ei in zip(f, e, strict=True)]
    rows_nan = list(rows)
    for i in (6, 7, 8):  # three bins on the flank of the peak: missing
        rows_nan[i] = rows_nan[i].rsplit(",", 1)[0] + ","
    out["nan_bins"] = d / "nan_bins.csv"
    out["nan_bins"].write_text("time,frequency,density\n" + "\n".join(rows_nan) + "\n")
    out["all_nan"] = d / "all_nan.csv"
    out["all_nan"].write_text("time,frequency,density\n"
                              + "\n".join(r.rsplit(",", 1)[0] + "," for r in rows) + "\n")
    out["bom"] = d / "bom.csv"
    out["bom"].write_bytes(b"\xef\xbb\xbf" + ("time,frequency,density\n"
                                              + "\n".join(rows) + "\n").encode())
    out["full"] = d / "full.csv"
    out["full"].write_text("time,frequency,density\n" + "\n".join(rows) + "\n")
    z = np.linspace(-20.0, 0.0, 11)
    u = 0.3 * (np.exp(z / 4.0) - 1.0)
    out["profile_header"] = d / "profile_header.csv"
    out["profile_header"].write_text("z_m,u_m_s\n" + "\n".join(
        f"{a:g},{b:.6g}" for a, b in zip(z, u, strict=True)) + "\n")
    out["profile_one_column"] = d / "one.csv"
    out["profile_one_column"].write_text("\n".join(f"{a:g}" for a in z) + "\n")
    out["profile_nan"] = d / "nan.csv"
    out["profile_nan"].write_text("-3,0.1\n-2,nan\n-1,0.0\n0,0\n-4,0.2\n")
    out["profile_above"] = d / "above.csv"
    out["profile_above"].write_text("-3,0.1\n-2,0.05\n-1,0.0\n2,0\n")
    out["latin1"] = d / "latin1.toml"
    out["latin1"].write_bytes(b'[campaign]\nname = "Bah\xeda"\n')
    out["a_file"] = d / "a_file"
    out["a_file"].write_text("x")
    out["dir"] = d / "folder"
    out["dir"].mkdir()
    return out


# ------------------------------------------------------------------ analyze / demo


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


def test_diagnose_bad_options(tmp_path: Path) -> None:
    assert_clean_error(run_cli("diagnose", "--depth", "0", "-o", tmp_path / "d"), 2,
                       "option --depth")
    assert_clean_error(run_cli("diagnose", "--peak-period", "-8", "-o", tmp_path / "d"), 2,
                       "option --peak-period")
    assert not (tmp_path / "d").exists()


def test_demo_missing_sample_data(tmp_path: Path) -> None:
    assert_clean_error(run_cli("demo", "--sample-data", tmp_path), 2, "--sample-data",
                       "demo_campaign.toml")


def test_debug_shows_the_traceback(tmp_path: Path) -> None:
    """``--debug``, before or after the command, prints the traceback above the error."""
    res = run_cli("--debug", "analyze", tmp_path / "nope.toml")
    assert res.returncode == 1 and "Traceback" in res.stderr and "does not exist" in res.stderr
    res = run_cli("analyze", tmp_path / "nope.toml", "--debug")
    assert res.returncode == 1 and "Traceback" in res.stderr


def test_module_entry_point_in_a_process(tmp_path: Path) -> None:
    """``python -m estuarywaves.cli`` in its own process: the exit status of a data error (1)
    and of a usage error (2), each one line on stderr without a traceback; ``--debug`` prints
    the traceback."""
    assert_clean_error(run_cli_process("analyze", tmp_path / "nope.toml"), 1, "nope.toml",
                       "does not exist")
    assert_clean_error(run_cli_process("kernels", "--components", "0"), 2,
                       "option --components")
    res = run_cli_process("--debug", "analyze", tmp_path / "nope.toml")
    assert res.returncode == 1 and "Traceback" in res.stderr and "does not exist" in res.stderr


# ------------------------------------------------------------------ read / fit


def test_read_bad_files(files: dict[str, Path]) -> None:
    assert_clean_error(run_cli("read", files["dir"]), 1, str(files["dir"]), "is a directory")
    assert_clean_error(run_cli("read", files["garbage"]), 1, str(files["garbage"]))
    assert_clean_error(run_cli("read", files["gz_truncated"]), 1, "gzip")
    assert_clean_error(run_cli("read", files["dir"] / "none.nc"), 1, "no such file")
    assert_clean_error(run_cli("read", "--adcp", CMAR), 2, "--geometry", "instrument_height")
    assert_clean_error(run_cli("read", "--adcp", CMAR, "--geometry", "size=1"), 2,
                       "does not take size")
    assert_clean_error(run_cli("read", "--adcp", CMAR, "--geometry", "bin_size"), 2,
                       "KEY=VALUE")


def test_read_nan_bins_are_reported_and_not_counted_as_zero(files: dict[str, Path]) -> None:
    res = run_cli("read", files["nan_bins"])
    assert res.returncode == 0, res.stderr
    assert "3 missing (NaN) bin(s) in 1 of 1 spectra" in res.stderr
    warn = [ln for ln in res.stderr.splitlines() if ln.startswith("warning:")]
    assert all("warnings.warn" not in ln for ln in res.stderr.splitlines())
    assert len(warn) >= 1
    full = run_cli("read", files["full"])
    hm_full = float(full.stdout.rsplit("max ", 1)[1].split()[0])
    hm_gap = float(res.stdout.rsplit("max ", 1)[1].split()[0])
    # gaps interpolated (0.907 m), not counted as zero energy (0.736 m); full: 0.920 m
    assert hm_gap == pytest.approx(hm_full, rel=0.03)
    res = run_cli("read", files["all_nan"])
    assert "every bin of every spectrum is missing" in res.stderr
    assert "Hm0: no valid spectrum" in res.stdout


def test_read_csv_with_byte_order_mark(files: dict[str, Path]) -> None:
    res = run_cli("read", files["bom"])
    assert res.returncode == 0, res.stderr
    assert "efth" in res.stdout


def test_read_netcdf_round_trip_and_bad_target(tmp_path: Path, files: dict[str, Path]) -> None:
    nc = tmp_path / "spec.nc"
    res = run_cli("read", files["full"], "--netcdf", nc)
    assert res.returncode == 0, res.stderr
    back = run_cli("read", nc)
    assert back.returncode == 0, back.stderr
    from estuarywaves import io

    a, b = io.read_spectra(files["full"]), io.read_spectra(nc)
    np.testing.assert_array_equal(a["efth"].values, b["efth"].values)
    np.testing.assert_array_equal(a["freq"].values, b["freq"].values)
    np.testing.assert_array_equal(a["time"].values, b["time"].values)
    fit = run_cli("fit", nc, "--quiet")
    assert fit.returncode == 0, fit.stderr
    adcp_nc = tmp_path / "adcp.nc"
    res = run_cli("read", "--adcp", CMAR, "--geometry", "instrument_height=0.5",
                  "first_bin_range=1", "bin_size=1", "--netcdf", adcp_nc)
    assert res.returncode == 0, res.stderr
    with pytest.warns(io.ReadWarning, match="out of the water"):
        a = io.read_adcp(CMAR, instrument_height=0.5, first_bin_range=1.0, bin_size=1.0)
    b = io.read_adcp(adcp_nc)
    for name in ("u_east", "u_north", "z"):
        np.testing.assert_allclose(b[name].values, a[name].values, equal_nan=True)
    res = run_cli("read", files["full"], "--netcdf", files["dir"])
    assert_clean_error(res, 1, "--netcdf", "is a folder")
    assert not [p for p in files["dir"].parent.rglob("*.tmp")]


def test_fit_reversed_band_and_bad_csv_target(files: dict[str, Path]) -> None:
    assert_clean_error(run_cli("fit", files["full"], "--band", "0.4", "0.1"), 2, "--band",
                       "F_LO < F_HI")
    assert_clean_error(run_cli("fit", files["full"], "--band", "2", "3"), 1, "--band",
                       "no frequency")
    assert_clean_error(run_cli("fit", files["full"], "--csv", files["dir"]), 1, "--csv",
                       "is a folder")
    assert_clean_error(run_cli("fit", files["full"], "--csv", files["a_file"] / "x.csv"), 1,
                       "--csv", "is a file")


# ------------------------------------------------------------------ kernels / simulate


@pytest.mark.parametrize(
    ("args", "status", "needles"),
    [
        (["--components", "0"], 2, ["option --components"]),
        (["--components", "100000"], 2, ["option --components", "2048"]),
        (["--hs", "-1"], 2, ["option --hs", "greater than 0"]),
        (["--omega-p", "0"], 2, ["option --omega-p"]),
        (["--alpha", "nan"], 2, ["option --alpha"]),
        (["--depth", "-1"], 2, ["option --depth"]),
        (["--profile", "sampled"], 2, ["--profile-file"]),
        (["--profile", "sampled", "--profile-file", "/nonexistent.csv"], 1, ["no such file"]),
    ],
)
def test_kernels_bad_options(args: list[str], status: int, needles: list[str]) -> None:
    assert_clean_error(run_cli("kernels", *args), status, *needles)


@pytest.mark.parametrize(
    ("key", "needles"),
    [
        ("profile_one_column", ["line 1", "two columns"]),
        ("profile_nan", ["line 2", "finite"]),
        ("profile_above", ["line 4", "above the surface"]),
        ("dir", ["is a directory"]),
    ],
)
def test_kernels_bad_profile_files(files: dict[str, Path], key: str, needles: list[str]) -> None:
    res = run_cli("kernels", "--profile", "sampled", "--profile-file", files[key])
    assert_clean_error(res, 1, str(files[key]), *needles)


def test_kernels_profile_file_with_header_and_bad_save(files: dict[str, Path]) -> None:
    res = run_cli("kernels", "--profile", "sampled", "--profile-file", files["profile_header"],
                  "--components", "12", "--g", "9.81", "--omega-p", "0.8", "--hs", "1.0")
    assert res.returncode == 0, res.stderr
    assert "steepness k_p Hs/2" in res.stdout and "critical-layer pair(s)" in res.stdout
    assert_clean_error(run_cli("kernels", "--components", "8", "--save", files["dir"]), 1,
                       "--save", "is a folder")


def test_many_components_refine_the_grid_instead_of_failing() -> None:
    import argparse

    from estuarywaves.cli.options import sea_from_args

    args = argparse.Namespace(omega_p=1.0, hs=0.56, gamma=3.3, components=1000)
    _, _, w, energy = sea_from_args(args)
    assert w.size == 1000 and np.all(np.diff(w) > 0)
    assert np.allclose(energy, energy[0])


@pytest.mark.parametrize(
    ("args", "status", "needles"),
    [
        (["--realisations", "-3"], 2, ["option --realisations"]),
        (["--realisations", "0"], 2, ["option --realisations"]),
        (["--duration", "0"], 2, ["option --duration"]),
        (["--duration", "inf"], 2, ["option --duration"]),
        (["--workers", "0"], 2, ["option --workers"]),
        (["--duration", "1e8"], 1, ["memory", "available", "--force"]),
    ],
)
def test_simulate_bad_options(args: list[str], status: int, needles: list[str]) -> None:
    assert_clean_error(run_cli("simulate", *args), status, *needles)


def test_simulate_reports_steepness_and_critical_pairs() -> None:
    res = run_cli("simulate", "--hs", "100", "--components", "8", "--realisations", "1",
                  "--duration", "12", "--workers", "1")
    assert res.returncode == 0, res.stderr
    assert "estimate:" in res.stdout
    assert "validity (no_shear): steepness" in res.stdout
    assert "breaking limit" in res.stdout
    assert "critical_pairs" in res.stdout


def test_simulate_and_kernels_report_the_same_critical_pairs() -> None:
    common = ["--beta", "-0.3", "--components", "128"]
    sim = run_cli("simulate", *common, "--realisations", "1", "--duration", "12",
                  "--workers", "1")
    ker = run_cli("kernels", *common)
    assert sim.returncode == 0 and ker.returncode == 0, sim.stderr + ker.stderr
    line = next(ln for ln in sim.stdout.splitlines() if ln.startswith("validity (exponential)"))
    n = int(line.split(": ", 1)[1].split()[0])
    assert n > 0 and "critical-layer pair(s) omitted" in line
    assert f"{n} critical-layer pair(s) omitted" in ker.stdout


def test_no_command_writes_into_another_commands_default_folder() -> None:
    from estuarywaves import cli
    from estuarywaves.cli import analyze, diagnose

    parser = cli.build_parser()
    diag = parser.parse_args(["diagnose"])
    assert Path(diag.output) != analyze.DEMO_OUTPUT
    assert Path(diag.output) == diagnose.DIAGNOSE_OUTPUT


def test_tables_read_back_with_pandas(tmp_path: Path) -> None:
    """``fit --csv`` and ``diagnose`` tables read back to the same columns and values."""
    csv = tmp_path / "fit.csv"
    spectra = tmp_path / "s.csv"
    f = np.round(np.arange(0.04, 0.40001, 0.01), 4)
    from estuarywaves.seas import spectra as S

    rows = []
    for t in pd.date_range("2021-01-01", periods=2, freq="1h"):
        e = 2 * np.pi * S.jonswap(2 * np.pi * f, 2.0, 2 * np.pi / 8, 3.3)
        rows += [f"{t.isoformat()},{a:.4f},{b:.8g}" for a, b in zip(f, e, strict=True)]
    spectra.write_text("time,frequency,density\n" + "\n".join(rows) + "\n")
    assert run_cli("fit", spectra, "--csv", csv, "--quiet").returncode == 0
    from estuarywaves import io
    from estuarywaves.fielddata import jonswap_fit
    from estuarywaves.io.tables import read_table

    fits = jonswap_fit.fit_jonswap(io.read_spectra(spectra))
    df = fits.drop_dims("freq", errors="ignore").to_dataframe().reset_index()
    assert pd.read_csv(csv).columns[:2].tolist() == ["time [UTC]", "hs [m]"]
    back = read_table(csv)
    # the command adds the names of the flag bits (empty for a clean fit)
    assert list(back.columns) == list(df.columns) + ["flags"]
    pd.testing.assert_frame_equal(back.drop(columns="flags"), df, check_dtype=False,
                                  check_exact=False, rtol=1e-12)


def test_kernels_and_simulate_csv_targets_checked_before_computing(tmp_path: Path) -> None:
    for command in ("kernels", "simulate"):
        res = run_cli(command, "--components", "8", "--csv", tmp_path)
        assert_clean_error(res, 1, "option --csv", "is a folder")
        assert "estimate" not in res.stdout and "components" not in res.stdout
    assert list(tmp_path.iterdir()) == []


def test_analyze_depth_shallower_than_the_bins_is_one_short_line(tmp_path: Path) -> None:
    res = run_cli("analyze", campaign_toml(tmp_path), "--depth", "1", "--quiet")
    line = assert_clean_error(res, 1, "paired spectra is usable", "× water depth 1.00 m (config)",
                              "shallower than the deepest good ADCP bin")
    assert len(line) < 400, line  # one reason of a kind, counted, not one per sea state


def test_read_names_the_flag_for_the_other_kind_of_file() -> None:
    """``read`` of an ADCP file without ``--adcp`` (and the reverse) names the flag, not the
    Python function; the API's error names the function."""
    from estuarywaves import io

    line = assert_clean_error(run_cli("read", CMAR), 2, str(CMAR), "ADCP file", "add --adcp")
    assert "estuarywaves.io" not in line
    line = assert_clean_error(run_cli("read", "--adcp", CDIP), 2, "wave spectra file",
                              "without --adcp")
    assert "estuarywaves.io" not in line
    with pytest.raises(io.WrongKindError, match="use estuarywaves.io.read_adcp"):
        io.read_spectra(CMAR)


@pytest.mark.parametrize(
    ("args", "status", "needle"),
    [
        (("kernels", "--frame", "moored"), 2, "--frame"),
        (("simulate", "--surface-current", "nan"), 2, "option --surface-current"),
        (("kernels", "--g", "9.81", "--omega-p", "0.785", "--profile", "uniform",
          "--surface-current", "-40", "--frame", "earth", "--components", "16"), 1,
         "option --surface-current -40: only"),
    ],
)
def test_frame_options(args, status, needle) -> None:
    """A bad frame is a usage error; a sea blocked whole by the current a data error."""
    assert_clean_error(run_cli(*args), status, needle)


def test_toml_frame_keys(tmp_path: Path) -> None:
    toml = Path(campaign_toml(tmp_path))
    text = toml.read_text()
    toml.write_text(text.replace("[spectra]\n", '[spectra]\nframe = "moored"\n', 1))
    assert_clean_error(run_cli("analyze", toml), 1, "[spectra] frame", "'earth' or 'surface'")
    toml.write_text(text.replace("[spectra]\n", '[spectra]\nfile_frames = { "x.nc" = '
                                 '"surface" }\n', 1))
    assert_clean_error(run_cli("analyze", toml), 1, "file_frames: 'x.nc' is not one of")
