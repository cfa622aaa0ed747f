"""The parser and dispatch of the command line: ``--help`` and ``--debug``."""

from __future__ import annotations

from pathlib import Path

import pytest

from estuarywaves import cli
from support.command_line import run_cli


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


def test_debug_shows_the_traceback(tmp_path: Path) -> None:
    """``--debug``, before or after the command, prints the traceback above the error."""
    res = run_cli("--debug", "analyze", tmp_path / "nope.toml")
    assert res.returncode == 1 and "Traceback" in res.stderr and "does not exist" in res.stderr
    res = run_cli("analyze", tmp_path / "nope.toml", "--debug")
    assert res.returncode == 1 and "Traceback" in res.stderr
