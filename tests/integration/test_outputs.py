"""Outputs are whole or absent: staged folders, an interrupted ``analyze``, tables read back."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves.campaign import config, pipeline, report
from estuarywaves.io import tables
from estuarywaves.runtime.atomic import check_file_target, staged_folder, write_via_temporary
from estuarywaves.runtime.errors import OutputError
from support.campaign_files import write_adcp_nc, write_spectra_csv
from support.table_readback import assert_reads_back

ROOT = Path(__file__).resolve().parents[2]


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def _leftovers(parent: Path) -> list[Path]:
    return [p for p in parent.rglob("*") if ".partial-" in p.name or ".previous-" in p.name
            or p.name.endswith(".tmp")]


def test_staged_folder_replaces_the_whole_set(tmp_path: Path) -> None:
    out = tmp_path / "out"
    with staged_folder(out) as st:
        (st.path / "a.csv").write_text("1")
        (st.path / "old_only.csv").write_text("x")
        assert not out.exists()
    assert _snapshot(out) == {"a.csv": b"1", "old_only.csv": b"x"}
    with staged_folder(out) as st:
        (st.path / "a.csv").write_text("2")
        assert st.final(st.path / "a.csv") == out / "a.csv"
    assert _snapshot(out) == {"a.csv": b"2"}  # no stale file of the previous run
    assert not _leftovers(tmp_path)


@pytest.mark.parametrize("exc", [KeyboardInterrupt, RuntimeError])
def test_interrupted_staging_leaves_the_previous_output(tmp_path: Path, exc: type) -> None:
    out = tmp_path / "out"
    with staged_folder(out) as st:
        (st.path / "a.csv").write_text("old")
    with pytest.raises(exc), staged_folder(out) as st:
        (st.path / "a.csv").write_text("new")
        raise exc()
    assert _snapshot(out) == {"a.csv": b"old"}
    assert not _leftovers(tmp_path)


def test_output_targets_checked_before_writing(tmp_path: Path) -> None:
    a_file = tmp_path / "f"
    a_file.write_text("x")
    with pytest.raises(OutputError, match="is a file"), staged_folder(a_file):
        pass
    with pytest.raises(OutputError, match="is a file"), staged_folder(a_file / "sub"):
        pass
    with pytest.raises(OutputError, match="--save .* is a folder"):
        check_file_target(tmp_path, "--save")
    with pytest.raises(ZeroDivisionError):
        write_via_temporary(tmp_path / "x.nc", lambda p: 1 / 0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory):
    root = tmp_path_factory.mktemp("tiny")
    write_spectra_csv(root / "spectra.csv",
                       pd.date_range("2021-03-01T00:00", periods=3, freq="2h"))
    write_adcp_nc(root / "adcp.nc",
                   pd.date_range("2021-02-28T22:00", "2021-03-01T06:00", freq="10min"))
    (root / "tiny.toml").write_text(
        """
[campaign]
name = "tiny"
output = "out"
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
realisations = 2
duration_peak_periods = 20
max_ensembles = 1
"""
    )
    cfg = config.load_config(root / "tiny.toml")
    result = pipeline.run_campaign(cfg, progress=False)
    with staged_folder(cfg.output) as st:
        report.write_campaign(result, figures=False, folder=st.path)
    return cfg, result


def test_every_table_reads_back_with_pandas(tiny) -> None:
    cfg, result = tiny
    out = Path(cfg.output)
    frames = {"per_sea_state": result.per_sea_state, "per_phase": result.per_phase,
              "extrapolation_comparison": result.extrapolation, "skipped": result.skipped}
    for name, df in frames.items():
        back = assert_reads_back(out / f"{name}.csv", df)
        assert "hs_m [m]" in back or name != "per_sea_state"
        assert "surface_shear [1/s]" in back or name in ("per_phase", "skipped")
    assert tables.read_table(out / "per_phase.csv").columns.tolist() == list(result.per_phase)
    assert "validity" in result.per_sea_state


_INTERRUPTIBLE = """
import signal, sys, time
# a shell that starts the test run in the background leaves SIGINT ignored, and a child
# inherits that; the user's Ctrl-C reaches a foreground run, which this restores
signal.signal(signal.SIGINT, signal.default_int_handler)
from estuarywaves.campaign import report
real = report.write_table
def slow(df, folder, name):
    out = real(df, folder, name)
    print("WRITING", flush=True)
    time.sleep(60)
    return out
report.write_table = slow
from estuarywaves.cli import main
sys.exit(main(sys.argv[1:]))
"""


def test_sigint_during_the_write_phase_keeps_the_previous_output(tiny) -> None:
    cfg, _ = tiny
    out = Path(cfg.output)
    before = _snapshot(out)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    proc = subprocess.Popen(
        [sys.executable, "-c", _INTERRUPTIBLE, "analyze", str(cfg.source), "--quiet",
         "--no-figures"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )
    t0 = time.monotonic()
    line = ""
    while "WRITING" not in line and time.monotonic() - t0 < 600:
        line = proc.stdout.readline()
        if not line and proc.poll() is not None:
            break
    assert "WRITING" in line, proc.stderr.read()
    staged = [p for p in out.parent.iterdir() if ".partial-" in p.name]
    assert staged and any(p.suffix == ".csv" for p in staged[0].iterdir())  # mid-write
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "interrupted" in err
    assert _snapshot(out) == before
    assert not _leftovers(out.parent)


def test_example_csv_writer_quotes_header_fields(tmp_path: Path, monkeypatch) -> None:
    """``examples/model_currents.py`` tables read back with pandas (a header has a comma)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("model_currents",
                                                  ROOT / "examples" / "model_currents.py")
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "model_currents", module)
    spec.loader.exec_module(module)
    cols = {"case": np.array(["a, b", "c"], dtype=object), "A+(w_m,w_m)": np.array([0.5, 1.25]),
            "n": np.array([1.0])}
    module.write_csv(tmp_path / "summary.csv", cols)
    back = pd.read_csv(tmp_path / "summary.csv")
    assert list(back.columns) == ["case", "A+(w_m,w_m) [-]", "n [-]"]
    assert back["case"].tolist() == ["a, b", "c"]
    np.testing.assert_array_equal(back["A+(w_m,w_m) [-]"], [0.5, 1.25])
    assert back["n [-]"].iloc[0] == 1.0 and np.isnan(back["n [-]"].iloc[1])
    module.write_csv(tmp_path / "t.csv", {"time [s]": np.array([1.5]), "x": np.array([2.0])})
    assert list(pd.read_csv(tmp_path / "t.csv").columns) == ["time [s]", "x [-]"]


def test_reader_warnings_reach_the_user_and_the_provenance(tiny, tmp_path: Path,
                                                           capsys) -> None:
    import json

    from estuarywaves import cli

    cfg, _ = tiny
    root = Path(cfg.source).parent
    lines = (root / "spectra.csv").read_text().splitlines()
    lines[5] = lines[5].rsplit(",", 1)[0] + ","  # one empty density field
    (tmp_path / "spectra.csv").write_text("\n".join(lines) + "\n")
    (tmp_path / "adcp.nc").symlink_to(root / "adcp.nc")
    (tmp_path / "tiny.toml").write_text(Path(cfg.source).read_text())
    assert cli.main(["analyze", str(tmp_path / "tiny.toml"), "--quiet", "--no-figures",
                     "--max-ensembles", "0"]) == 0
    err = capsys.readouterr().err
    shown = [ln for ln in err.splitlines() if "empty or NaN density field" in ln]
    assert len(shown) == 1 and shown[0].startswith("warning: ")
    assert "warnings.warn" not in err and "Warning:" not in err
    prov = json.loads((tmp_path / "out" / "provenance.json").read_text())
    assert any("empty or NaN density field" in n for n in prov["notes"])
    assert "empty or NaN density field" in (tmp_path / "out" / "summary.md").read_text()
    assert prov["config"]["max_ensembles"] == 0 and prov["config"]["depth"] is None


def test_huge_ensembles_get_an_estimate_before_they_start(tiny, tmp_path: Path, capsys,
                                                          monkeypatch) -> None:
    from estuarywaves import cli

    def not_started(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(pipeline, "simulate_selected", not_started)
    cfg, _ = tiny
    out = tmp_path / "o"
    assert cli.main(["analyze", str(cfg.source), "--quiet", "--realisations", "10000000000",
                     "-o", str(out)]) == 130
    printed = capsys.readouterr()
    assert "estimate: 20,000,000,000 record(s)" in printed.out
    # 2e10 records of 1109 samples and 32² points: 2e10 (1109 · 6e-8 + 1024 · 9e-8) s ≈ 37 days
    assert "days" in printed.out
    assert "interrupted" in printed.err and not out.exists()


def test_ensembles_that_cannot_fit_are_refused_before_they_start(tiny, tmp_path: Path,
                                                                 capsys) -> None:
    from estuarywaves import cli

    cfg, _ = tiny
    text = Path(cfg.source).read_text().replace("duration_peak_periods = 20",
                                                "duration_peak_periods = 1e9")
    root = Path(cfg.source).parent
    for name in ("spectra.csv", "adcp.nc"):
        (tmp_path / name).symlink_to(root / name)
    (tmp_path / "huge.toml").write_text(text)
    t0 = time.perf_counter()
    assert cli.main(["analyze", str(tmp_path / "huge.toml"), "--quiet"]) == 1
    printed = capsys.readouterr()
    assert "estimate:" in printed.out
    line = next(ln for ln in printed.err.splitlines() if ": error: " in ln)
    assert "memory" in line and "available" in line and "--force" in line
    assert time.perf_counter() - t0 < 120 and not (tmp_path / "out").exists()


def test_warnings_grouped_by_kind_with_count_worst_case_and_sea_state() -> None:
    from estuarywaves.campaign.warning_summary import group_warnings, warnings_table

    notes = [
        "sea state 2019-01-18T00:00Z: sampled profile (monotone, 24 samples, u in [-0.03, 0.01], "
        "tolerance 0.0008): the fit misses a sample by 0.0361 at z = -8.78",
        "sea state 2019-01-18T00:30Z: u_east: sampled profile (monotone, 20 samples, u in [0, 1], "
        "tolerance 0.003): the fit misses a sample by 0.05 at z = -9.1; below the deepest "
        "sample the tail leaves the samples' range by 0.00472",
        "sea state 2019-01-18T01:00Z: sampled profile (polynomial, 23 samples, u in [0, 1], "
        "tolerance 0.002): the fit misses a sample by 0.9 at z = -27.1",
        "sample_data/2019-01-17_x.txt: 3 of 2096 ensembles out of the water (flagged, not removed)",
    ]
    groups = {g.kind: g for g in group_warnings(notes)}
    assert set(groups) == {
        "monotone profile fit: the fit misses a sample",
        "monotone profile fit: below the deepest sample the tail leaves the samples' range",
        "polynomial profile fit: the fit misses a sample",
        "sample_data/2019-01-17_x.txt: # of # ensembles out of the water (flagged, not removed)",
    }
    miss = groups["monotone profile fit: the fit misses a sample"]
    assert miss.count == 2 and miss.size == 0.05 and miss.sea_state == "2019-01-18T00:30Z"
    assert miss.worst.startswith("u_east: sampled profile (monotone, 20 samples")
    assert miss.worst.endswith("the fit misses a sample by 0.05 at z = -9.1")
    assert groups["polynomial profile fit: the fit misses a sample"].count == 1
    table = warnings_table(notes)  # every warning, whole, one row each
    assert len(table) == 4 and table["sea_state"].iloc[3] == ""
    assert table["warning"].iloc[0].startswith("sampled profile (monotone")


def test_summary_groups_the_warnings_and_lists_them_all(tiny, tmp_path: Path) -> None:
    import dataclasses

    from estuarywaves.campaign import report

    _, result = tiny
    warned = [f"warning: sea state 2021-03-01T0{i}:00Z: sampled profile (monotone, 9 samples, "
              f"u in [0, 1], tolerance 0.001): the fit misses a sample by 0.0{i + 1} at z = -3"
              for i in range(5)]
    inputs = dataclasses.replace(result.inputs, notes=[*result.inputs.notes, *warned])
    report.write_campaign(dataclasses.replace(result, inputs=inputs), figures=False,
                          folder=tmp_path)
    summary = (tmp_path / "summary.md").read_text()
    listed = tables.read_table(tmp_path / "warnings.csv")
    assert len(listed) == 5 and listed["sea_state"].tolist()[-1] == "2021-03-01T04:00Z"
    assert "- warning:" not in summary
    assert ("Warnings: 5, saying 5 things of 1 kind(s); every one is listed in warnings.csv."
            in summary)
    row = next(ln for ln in summary.splitlines() if ln.startswith("| monotone profile fit"))
    assert "| 5 |" in row and "by 0.05 at z = -3" in row and "2021-03-01T04:00Z" in row
    notes = json.loads((tmp_path / "provenance.json").read_text())["notes"]
    assert all(w in notes for w in warned)


def test_analyze_depth_option_is_the_depth_of_every_sea_state(tiny, tmp_path: Path,
                                                              capsys) -> None:
    from estuarywaves import cli

    cfg, result = tiny
    measured = result.per_sea_state
    assert (measured["depth_source"] != "config").all()
    assert not np.isclose(measured["depth_m"], 25.0).any()
    out = tmp_path / "o"
    assert cli.main(["analyze", str(cfg.source), "--depth", "25", "--output", str(out),
                     "--quiet", "--no-figures"]) == 0
    per = tables.read_table(out / "per_sea_state.csv")
    assert (per["depth_m"] == 25.0).all() and (per["depth_source"] == "config").all()
    recorded = json.loads((out / "provenance.json").read_text())["config"]
    assert recorded["depth"] == 25.0 and recorded["depth_source"] == "config"
    # 'deep' forces the deep-water limit
    assert cli.main(["analyze", str(cfg.source), "--depth", "deep", "--output", str(out),
                     "--quiet", "--no-figures"]) == 0
    assert tables.read_table(out / "per_sea_state.csv")["depth_m"].isna().all()


def test_progress_bars_on_the_command_line_only(tiny, tmp_path: Path, capsys) -> None:
    from estuarywaves import cli

    cfg, result = tiny
    again = pipeline.run_campaign(cfg)  # the library is silent by default
    assert capsys.readouterr().err == ""
    pd.testing.assert_frame_equal(again.per_sea_state, result.per_sea_state)
    args = ["analyze", str(cfg.source), "--output", str(tmp_path / "o"), "--no-figures"]
    assert cli.main(args) == 0
    err = capsys.readouterr().err
    for stage in ("JONSWAP fits", "screening", "ensembles"):
        assert stage in err and "100%" in err, stage
    # the command writes the tables the library computes, and they read back
    for name, df in (("per_sea_state", result.per_sea_state), ("per_phase", result.per_phase),
                     ("extrapolation_comparison", result.extrapolation),
                     ("skipped", result.skipped)):
        assert_reads_back(tmp_path / "o" / f"{name}.csv", df)
    assert cli.main([*args, "--quiet"]) == 0
    err = capsys.readouterr().err
    assert "screening" not in err and "%|" not in err


def test_screening_only_tables_read_back(tiny, tmp_path: Path) -> None:
    """Without ensembles the Monte Carlo and true/false columns are all missing: still written."""
    cfg, _ = tiny
    result = pipeline.run_campaign(config.replace(cfg, realisations=0))
    assert result.per_sea_state["mc_skewness"].isna().all()
    report.write_campaign(result, figures=False, folder=tmp_path)
    assert_reads_back(tmp_path / "per_sea_state.csv", result.per_sea_state)
    assert_reads_back(tmp_path / "per_phase.csv", result.per_phase)
