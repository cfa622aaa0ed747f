"""``estuarywaves diagnose``: its files, its rows against direct calls, and its bad options."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from estuarywaves import cli
from estuarywaves.cli import diagnose
from estuarywaves.io import tables
from estuarywaves.physics import dispersion as D
from estuarywaves.physics import profiles as P
from support.command_line import SAMPLE, assert_clean_error, run_cli
from support.table_readback import assert_reads_back


@pytest.fixture(scope="module")
def diagnose_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, diagnose.DiagnoseResult]:
    out = tmp_path_factory.mktemp("demo")
    return out, diagnose.run_diagnose(out, sample_data=SAMPLE)


def test_diagnose_writes_all_files_and_no_temporaries(
        diagnose_run: tuple[Path, diagnose.DiagnoseResult]) -> None:
    out, result = diagnose_run
    back = assert_reads_back(out / "shear_diagnostics.csv", result.table, length="L", time="T")
    assert {"dU0 [1/T]", "g [L/T^2]", "omega_p [rad/T]", "case"} <= set(back.columns)
    names = sorted(p.name for p in out.iterdir())
    assert names == [
        "dispersion.png",
        "provenance.json",
        "shear_diagnostics.csv",
        "shear_diagnostics.txt",
    ]
    assert (out / "dispersion.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    prov = json.loads((out / "provenance.json").read_text())
    assert prov["package_version"] and prov["parameters"]["extrapolation"] == "shifted"


def test_diagnose_model_rows_match_direct_calls(
        diagnose_run: tuple[Path, diagnose.DiagnoseResult]) -> None:
    out, result = diagnose_run
    printed = result.text
    table = tables.read_table(out / "shear_diagnostics.csv").set_index("case")
    for beta in (-0.3, 0.0, 0.3):
        row = table.loc[f"exponential α=2.5 β={beta:+.1f}"]
        p = P.exponential(2.5, beta)
        assert row["k_ratio_peak"] == pytest.approx(D.wavenumber([1.0], p, g=1.0)[0], rel=1e-12)
        assert row["delta_omega_peak"] == pytest.approx(
            P.weak_shear_delta_omega([1.0], p, g=1.0)[0], rel=1e-12, abs=1e-15
        )
        k = np.linspace(0.25, 9.0, 101)  # k0 over 0.5 ≤ ω ≤ 3: |δ| ≤ max|δ|
        assert np.all(np.abs(P.weak_shear_delta(k, p, g=1.0)) <= row["max_abs_delta"] * 1.001)
        assert row["dU0"] == pytest.approx(2.5 * beta)
    for s in (-0.4, 0.4):
        row = table.loc[f"linear S={s:+.1f}"]
        assert row["k_ratio_peak"] == pytest.approx(1.0 + s, rel=1e-10)
        assert row["delta_omega_peak"] == pytest.approx(s, rel=1e-12)
        assert row["max_abs_delta"] == pytest.approx(abs(s) / (2 * 0.5), rel=1e-10)
    assert table.loc["linear S=-0.4", "flags"] == "no +x wave for ω/ωp ≤ 0.40"
    assert table.loc["linear S=+0.4", "flags"] == "none"
    flag = table.loc["exponential α=2.5 β=-0.3", "flags"]
    assert flag.startswith("critical layer for ω/ωp ≥ ")
    onset = float(flag.rsplit(" ", 1)[1])
    assert D.solve([onset], P.exponential(2.5, -0.3), g=1.0).critical[0]
    assert not D.solve([onset - 0.06], P.exponential(2.5, -0.3), g=1.0).critical[0]
    assert table.loc["exponential α=2.5 β=+0.3", "flags"] == "none"
    # the text table carries the same numbers: k(ω = 1)/k₀ on exponential(2.5, +0.3) and
    # (2.5, −0.3), g = 1; the independent collocation of
    # tests/physics/second_order/test_long_crested.py (collocation_wavenumber) gives
    # 1.42210006 and 0.73740212
    assert "1.4221" in printed and "0.737402" in printed
    assert (out / "shear_diagnostics.txt").read_text().strip() == printed.strip()


def test_diagnose_measured_rows(diagnose_run: tuple[Path, diagnose.DiagnoseResult]) -> None:
    out, result = diagnose_run
    assert (SAMPLE / diagnose.ADCP_FILE).is_file(), "sample ADCP record not shipped"
    table = tables.read_table(out / "shear_diagnostics.csv")
    adcp = table[table["case"].str.startswith("ADCP")]
    assert sorted(c.split()[1] for c in adcp["case"]) == ["ebb", "flood"]
    assert np.allclose(adcp["g"], 9.81) and np.allclose(adcp["omega_p"], 2 * np.pi / 8)
    prov = json.loads((out / "provenance.json").read_text())
    assert list(prov["input_sha256"]) == [diagnose.ADCP_FILE]
    for case in result.cases[5:]:
        row = adcp[adcp["case"] == case.name].iloc[0]
        # on the ensemble's measured water depth (26-33 m on this record)
        assert case.depth is not None and 25 < case.depth < 35
        k = D.wavenumber([case.omega_p], case.profile, g=9.81, depth=case.depth)[0]
        k0 = D.no_current_wavenumber([case.omega_p], 9.81, case.depth)[0]
        assert row["k_ratio_peak"] == pytest.approx(k / k0, rel=1e-12)
        assert row["dU0"] == pytest.approx(float(case.profile.dU(0.0)), rel=1e-12)
        # field shear is weak: the first-order estimate is close to the Rayleigh solution
        assert (
            abs(row["k_ratio_peak"] - 1 - row["delta_omega_peak"])
            < 0.1 * abs(row["delta_omega_peak"]) + 1e-3
        )


def test_diagnose_skips_measured_rows_without_data(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    status = cli.main(
        [
            "diagnose",
            "--output",
            str(tmp_path / "o"),
            "--sample-data",
            str(tmp_path / "nothing"),
            "--no-figure",
        ]
    )
    assert status == 0
    printed = capsys.readouterr().out
    assert "note: measured profiles skipped" in printed and "not found" in printed
    table = tables.read_table(tmp_path / "o" / "shear_diagnostics.csv")
    assert len(table) == 5 and not (tmp_path / "o" / "dispersion.png").exists()


def test_diagnose_bad_options(tmp_path: Path) -> None:
    assert_clean_error(run_cli("diagnose", "--depth", "0", "-o", tmp_path / "d"), 2,
                       "option --depth")
    assert_clean_error(run_cli("diagnose", "--peak-period", "-8", "-o", tmp_path / "d"), 2,
                       "option --peak-period")
    assert not (tmp_path / "d").exists()
