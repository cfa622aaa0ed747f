"""The CSV tables (``io.tables``): units in the column names, the unit system, and every table a
command writes reading back with pandas."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves import cli, io
from estuarywaves.cli.kernels import kernel_pairs
from estuarywaves.cli.read import spectra_table
from estuarywaves.fielddata import jonswap_fit
from estuarywaves.io.tables import (
    read_table,
    strip_units,
    unit_of,
    unit_system,
    with_units,
    write_csv,
)
from estuarywaves.physics import profiles, second_order
from estuarywaves.seas import random_sea, spectra
from support.table_readback import assert_reads_back

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "sample_data" / "067.20201225_1200.20201225_1600.nc"


def test_units_follow_one_convention() -> None:
    assert unit_of("hs_m") == "{L}" and unit_of("deep_mc_rogue_shear_lo") == "-"
    assert unit_of("surface_shear_mean_1_s") == "1/{T}" and unit_of("fp_std") == "Hz"
    assert unit_of("profile") is None and unit_of("no_such_column") is None
    df = pd.DataFrame({"time": pd.to_datetime(["2020-01-01"]), "hs": [1.0], "profile": ["a"],
                       "valid": [True], "surface_shear": [0.1]})
    assert list(with_units(df).columns) == ["time [UTC]", "hs [m]", "profile", "valid",
                                           "surface_shear [1/s]"]
    assert list(with_units(df, length="L", time="T").columns)[-1] == "surface_shear [1/T]"
    # the header does not depend on the values: an empty table has the full header
    assert list(with_units(df.iloc[:0]).columns) == list(with_units(df).columns)
    assert strip_units(with_units(df).columns) == list(df.columns)
    with pytest.raises(KeyError, match="no unit known for numeric column 'mystery'"):
        with_units(df.assign(mystery=[2.0]), strict=True)
    with pytest.warns(UserWarning, match="no unit known for numeric column 'mystery'"):
        assert "mystery" in with_units(df.assign(mystery=[2.0])).columns
    # a true/false column whose values are all missing reads as numbers: still no unit
    assert "omission_flag" in with_units(df.assign(omission_flag=[np.nan])).columns
    assert unit_system(9.81) == ("m", "s") and unit_system(1.0) == ("L", "T")


def test_fit_csv_reads_back_to_the_fits(tmp_path: Path, capsys) -> None:
    out = tmp_path / "fits.csv"
    assert cli.main(["fit", str(SPEC), "--band", "0.04", "0.45", "--csv", str(out),
                     "--quiet"]) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fits = jonswap_fit.fit_jonswap(io.read_spectra(SPEC), band=(0.04, 0.45))
    expected = fits.drop_dims("freq").to_dataframe().reset_index()
    back = pd.read_csv(out)
    assert back.columns[:3].tolist() == ["time [UTC]", "hs [m]", "hs_std [m]"]
    assert "fp [Hz]" in back and "omega_p [rad/s]" in back and "ok" in back
    table = read_table(out)
    for col in expected.columns:
        if expected[col].dtype.kind == "M":
            assert (table[col].to_numpy() == expected[col].to_numpy()).all()
        else:
            np.testing.assert_allclose(table[col].to_numpy(float),
                                       expected[col].to_numpy(float), rtol=1e-12, err_msg=col)


def _components(n: int) -> np.ndarray:
    om = spectra.omega_grid(1.0, n=max(4001, 32 * n))
    dens = spectra.jonswap(om, 0.56, 1.0, 3.3)
    return random_sea.equal_energy_components(om, dens, n)[0]


def test_kernels_csv_reads_back_to_the_kernels(tmp_path: Path, capsys) -> None:
    out = tmp_path / "kernels.csv"
    assert cli.main(["kernels", "--components", "12", "--csv", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    w = _components(12)
    ap, am, info = second_order.kernels(w, profiles.exponential(2.5, 0.3), 1.0,
                                        return_info=True)
    df = kernel_pairs(w, ap, am, info)
    assert len(df) == 12 * 13 // 2
    back = assert_reads_back(out, df, length="L", time="T")
    assert {"a_plus [1/L]", "omega_i [rad/T]", "k_j [1/L]"} <= set(back.columns)
    i, j = back["i [-]"].to_numpy(), back["j [-]"].to_numpy()
    np.testing.assert_allclose(back["a_minus [1/L]"], am[i, j], rtol=1e-12)


def test_kernels_progress_reports_every_pair() -> None:
    w = _components(8)
    calls: list[tuple[int, int]] = []
    ap, _ = second_order.kernels(w, profiles.exponential(2.5, 0.3), 1.0,
                                 progress=lambda d, t: calls.append((d, t)))
    total = 8 * 9 // 2 + 8 * 7 // 2
    assert calls and calls[-1] == (total, total)
    assert all(b[0] > a[0] for a, b in zip(calls, calls[1:], strict=False))
    np.testing.assert_array_equal(ap, second_order.kernels(w, profiles.exponential(2.5, 0.3),
                                                           1.0)[0])


def test_simulate_csv_reads_back_to_the_printed_table(tmp_path: Path, capsys) -> None:
    out = tmp_path / "sim.csv"
    assert cli.main(["simulate", "--components", "16", "--realisations", "2", "--duration",
                     "20", "--workers", "1", "--quiet", "--csv", str(out)]) == 0
    printed = capsys.readouterr().out.splitlines()
    head = next(i for i, ln in enumerate(printed) if ln.split()[:1] == ["profile"])
    names = printed[head].split()
    rows = [dict(zip(names, ln.split(), strict=True)) for ln in printed[head + 1:head + 3]]
    table = read_table(out)
    assert table["profile"].tolist() == ["no_shear", "exponential"]
    assert "mc_skewness [-]" in pd.read_csv(out) and "a_plus_mm [1/L]" in pd.read_csv(out)
    for row, (_, rec) in zip(rows, table.iterrows(), strict=True):
        for name in ("steepness", "kp_shift", "a_plus_mm", "nb_skewness", "mc_skewness",
                     "mc_rogue", "mc_crests"):
            assert float(row[name]) == pytest.approx(float(rec[name]), rel=5e-4, abs=1e-12), name


def test_read_csv_round_trips_through_the_package_readers(tmp_path: Path, capsys) -> None:
    out = tmp_path / "spectra.csv"
    assert cli.main(["read", str(SPEC), "--csv", str(out)]) == 0
    ds = io.read_spectra(SPEC)
    back = assert_reads_back(out, spectra_table(ds))
    assert back.columns.tolist() == ["time [UTC]", "frequency [Hz]", "density [m^2/Hz]"]
    again = io.read_spectra(out)
    assert again.attrs["source_format"] == "csv"
    np.testing.assert_array_equal(again["time"].values, ds["time"].values)
    np.testing.assert_array_equal(again["freq"].values, ds["freq"].values.astype(float))
    np.testing.assert_array_equal(again["efth"].values, ds["efth"].values.astype(float))
    # a header naming another unit is refused, not misread
    bad = tmp_path / "bad.csv"
    bad.write_text(out.read_text().replace("frequency [Hz]", "frequency [rad/s]"))
    with pytest.raises(io.ReadError, match=r"line 1: column 'frequency \[rad/s\]': expected "
                       "frequency in Hz"):
        io.read_spectra(bad)
    assert cli.main(["read", "--adcp", str(SPEC), "--csv", str(out)]) == 2
    assert "option --csv applies to spectra files" in capsys.readouterr().err


def test_fit_summary_counts_every_spectrum_of_a_long_file(tmp_path: Path, capsys) -> None:
    f = np.round(np.arange(0.05, 0.40001, 0.01), 4)
    times = pd.date_range("2021-01-01", periods=60, freq="1h")
    rows = []
    for k, t in enumerate(times):
        hs = 1.0 + 0.01 * k
        e = 2 * np.pi * spectra.jonswap(2 * np.pi * f, hs, 2 * np.pi / 8, 3.3)
        if k >= 55:  # no energy: no usable fit, after the first 50 spectra
            e = np.zeros_like(e)
        rows.append(pd.DataFrame({"time": t.isoformat() + "Z", "frequency": f, "density": e}))
    path = tmp_path / "long.csv"
    pd.concat(rows).to_csv(path, index=False)
    out = tmp_path / "fits.csv"
    assert cli.main(["fit", str(path), "--csv", str(out)]) == 0
    captured = capsys.readouterr()
    table = read_table(out)
    assert len(table) == 60 and int(table["ok"].sum()) == 55
    assert "55 of 60 fits ok" in captured.out and "no_energy 5" in captured.out
    assert "JONSWAP fits" in captured.err and "60/60" in captured.err
    calls: list[tuple[int, int]] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        jonswap_fit.fit_jonswap(io.read_spectra(path).isel(time=slice(0, 3)),
                                progress=lambda d, t: calls.append((d, t)))
    assert calls == [(1, 3), (2, 3), (3, 3)]


def test_unit_system_threshold():
    assert unit_system(9.81) == ("m", "s")
    assert unit_system(9.7801) == ("m", "s")  # 0.0299 m/s² from 9.81: still metres
    assert unit_system(9.85) == ("m", "s")
    assert unit_system(9.75) == ("L", "T")
    assert unit_system(9.87) == ("L", "T")
    assert unit_system(1.0) == ("L", "T")


@pytest.mark.parametrize(
    ("name", "unit"),
    [
        ("hs_m", "{L}"),
        ("hs_m_lo", "{L}"),
        ("deep_hs_mean_m", "{L}"),
        ("sc_mc_rogue_ratio_hi", "-"),
        ("current_exact_rogue_ratio_input_lo", "-"),
        ("surface_current_along_mean_m_s", "{L}/{T}"),
        ("deep_surface_shear_mean_1_s_lo", "1/{T}"),
        ("tp_s_std", "{T}"),
        ("omega_p", "rad/{T}"),
        ("no_such_column", None),
        ("_lo", None),
    ],
)
def test_unit_of_qualified_names(name, unit):
    assert unit_of(name) == unit


def test_header_units_and_exact_read_back(tmp_path):
    df = pd.DataFrame({
        "time": pd.to_datetime(["2020-06-02T00:15:00"]),
        "hs_m": [0.1 + 0.2],
        "surface_current_m_s": [1 / 3],
        "omega_p": [np.pi],
        "phase": ["flood"],
        "valid": [np.nan],
    })
    header = list(with_units(df, length="L", time="T").columns)
    assert header == ["time [UTC]", "hs_m [L]", "surface_current_m_s [L/T]", "omega_p [rad/T]",
                      "phase", "valid"]
    path = write_csv(tmp_path / "t.csv", df)
    assert path.read_text().splitlines()[0] == (
        "time [UTC],hs_m [m],surface_current_m_s [m/s],omega_p [rad/s],phase,valid")
    back = read_table(path)
    assert back["hs_m"].iloc[0] == 0.1 + 0.2
    assert back["surface_current_m_s"].iloc[0] == 1 / 3
    assert back["omega_p"].iloc[0] == np.pi
    assert back["time"].iloc[0] == pd.Timestamp("2020-06-02T00:15:00")
    rounded = write_csv(tmp_path / "r.csv", df, float_format="%.6g")
    assert rounded.read_text().splitlines()[1].split(",")[1:4] == ["0.3", "0.333333", "3.14159"]
