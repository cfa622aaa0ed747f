"""``estuarywaves simulate``: the Earth frame, its reports and its errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from estuarywaves import cli
from estuarywaves.io import tables
from support.command_line import assert_clean_error, run_cli


def test_simulate_exits_with_error_when_a_profile_cannot_be_analysed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the deep current 2 exceeds the phase speed of the short components (g = 1):
    # a critical layer of the linear waves, so the sheared row cannot be computed
    z = np.linspace(-12.0, 0.0, 25)
    np.savetxt(tmp_path / "p.csv", np.column_stack([z, 2.0 * (1 - np.exp(z))]), delimiter=",")
    status = cli.main(["simulate", "--profile", "sampled", "--profile-file",
                       str(tmp_path / "p.csv"), "--realisations", "2", "--duration", "20",
                       "--components", "32", "--workers", "1"])
    captured = capsys.readouterr()
    assert status == 1
    assert "profile 'sampled'" in captured.err and "critical" in captured.err.lower()


def test_simulate_in_the_earth_frame_keeps_the_no_current_prediction(tmp_path, capsys) -> None:
    """``--frame earth``: ``no_current`` is the surface-frame run's ``no_shear``; the
    uniform-current prediction carries the Doppler shift ``k_p U(0)/ω_p`` of the closed
    form ``ω_a = √(gk) + k U(0)`` (deep water) at the absolute peak."""
    common = ["simulate", "--g", "9.81", "--omega-p", "0.785", "--hs", "2", "--profile",
              "linear", "--shear", "0.05", "--components", "24", "--realisations", "2",
              "--duration", "40", "--workers", "1", "--quiet", "--surface-current", "-1"]
    assert cli.main(common + ["--csv", str(tmp_path / "s.csv")]) == 0
    assert cli.main(common + ["--frame", "earth", "--csv", str(tmp_path / "e.csv")]) == 0
    out = capsys.readouterr().out
    assert "no_shear: frame: earth; U(0) = -1 along the waves" in out
    s = tables.read_table(tmp_path / "s.csv").set_index("profile")
    e = tables.read_table(tmp_path / "e.csv").set_index("profile")
    assert list(e.index) == ["no_current", "no_shear", "linear"]
    assert e.loc["no_current", "mc_skewness"] == s.loc["no_shear", "mc_skewness"]
    assert e.loc["no_current", "nb_skewness"] == s.loc["no_shear", "nb_skewness"]
    wa = 2 * np.pi / e.loc["no_shear", "tp_absolute"]
    k = ((np.sqrt(9.81) - np.sqrt(9.81 - 4 * wa)) / 2) ** 2  # U √k² + √g √k − ω_a = 0, U = −1
    assert e.loc["no_shear", "doppler_peak"] == pytest.approx(-k / (wa + k), rel=1e-5)
    assert e.loc["no_shear", "nb_skewness"] > e.loc["no_current", "nb_skewness"]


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
