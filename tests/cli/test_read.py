"""``estuarywaves read``: bad files, missing bins, netCDF round trips, one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from support.command_line import CDIP, CMAR, assert_clean_error, bad_files, run_cli


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return bad_files(tmp_path_factory.mktemp("bad"))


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
