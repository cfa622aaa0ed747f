"""The ``estuarywaves`` command line: the demo's table against direct calls."""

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
from support.table_readback import assert_reads_back

SAMPLE = Path(__file__).resolve().parents[2] / "sample_data"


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


def test_help_lists_subcommands_and_options(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        cli.main(["--help"])
    assert info.value.code == 0
    listing = capsys.readouterr().out
    for name in ("demo", "analyze", "read", "fit", "kernels", "simulate", "diagnose"):
        assert name in listing
    with pytest.raises(SystemExit):
        cli.main(["diagnose", "--help"])
    text = capsys.readouterr().out
    for opt in ("--output", "--sample-data", "--peak-period", "--extrapolation"):
        assert opt in text
    assert cli.main([]) == 2
    assert set(cli.SUBCOMMANDS) >= {"demo", "analyze", "diagnose"}


def test_atomic_write_replaces_whole_file(tmp_path: Path) -> None:
    from estuarywaves.plotting.common import atomic_write_bytes

    target = tmp_path / "sub" / "table.csv"
    atomic_write_bytes(target, b"old")
    atomic_write_bytes(target, b"new content")
    assert target.read_bytes() == b"new content"
    assert [p.name for p in target.parent.iterdir()] == ["table.csv"]


def test_fit_command_explains_the_flags(capsys: pytest.CaptureFixture[str]) -> None:
    from io import StringIO

    from estuarywaves.fielddata.jonswap_fit import FIT_FLAGS

    assert cli.main(["fit", str(SAMPLE / "067.20201225_1200.20201225_1600.nc"),
                     "--band", "0.04", "0.45"]) == 0
    captured = capsys.readouterr()
    table = tables.read_table(StringIO(captured.out))
    assert len(table) == 9 and {"flag", "flags", "ok"} <= set(table.columns)
    for flag, names in zip(table["flag"], table["flags"].fillna(""), strict=True):
        assert names.split("|") == [k for k, v in FIT_FLAGS.items() if flag & v] or (
            flag == 0 and names == ""
        )
    assert f"{int(table['ok'].sum())} of 9 fits ok" in captured.err
    for name, bit in FIT_FLAGS.items():
        assert f"{bit:4d} {name}: " in captured.err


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


def test_every_option_has_help_and_shows_its_default() -> None:
    import argparse

    from estuarywaves.cli.console import HelpFormatter

    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == set(cli.SUBCOMMANDS)
    checked = 0
    for name, sp in [("estuarywaves", parser), *sub.choices.items()]:
        formatter = HelpFormatter(name)
        text = " ".join(sp.format_help().split())
        for action in sp._actions:
            if isinstance(action, argparse._HelpAction | argparse._VersionAction
                          | argparse._SubParsersAction):
                continue
            assert action.help and action.help.strip(), (name, action.dest)
            if not action.option_strings:
                continue  # positional arguments have no default
            shown = formatter._get_help_string(action)
            assert "default" in shown, (name, action.option_strings, shown)
            if "%(default)s" in shown:
                expanded = shown % {"default": action.default}
                assert " ".join(expanded.split()) in text, (name, action.option_strings)
            checked += 1
    assert checked > 50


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
