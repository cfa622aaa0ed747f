"""``python -m estuarywaves.cli`` in its own process: exit statuses and one-line errors."""

from __future__ import annotations

from pathlib import Path

from support.command_line import assert_clean_error, run_cli_process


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
