"""``estuarywaves kernels``: bad options and profile files, a profile file with a header."""

from __future__ import annotations

from pathlib import Path

import pytest

from support.command_line import assert_clean_error, bad_files, run_cli


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return bad_files(tmp_path_factory.mktemp("bad"))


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
