"""``estuarywaves fit``: its table, the flags explained, and its bad options and targets."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from estuarywaves import cli
from estuarywaves.io import tables
from support.command_line import SAMPLE, assert_clean_error, bad_files, run_cli


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return bad_files(tmp_path_factory.mktemp("bad"))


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


def test_fit_reversed_band_and_bad_csv_target(files: dict[str, Path]) -> None:
    assert_clean_error(run_cli("fit", files["full"], "--band", "0.4", "0.1"), 2, "--band",
                       "F_LO < F_HI")
    assert_clean_error(run_cli("fit", files["full"], "--band", "2", "3"), 1, "--band",
                       "no frequency")
    assert_clean_error(run_cli("fit", files["full"], "--csv", files["dir"]), 1, "--csv",
                       "is a folder")
    assert_clean_error(run_cli("fit", files["full"], "--csv", files["a_file"] / "x.csv"), 1,
                       "--csv", "is a file")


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
