"""Conventions shared by the commands: help and defaults, folders, targets, critical pairs."""

from __future__ import annotations

from pathlib import Path

from estuarywaves import cli
from support.command_line import assert_clean_error, run_cli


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


def test_simulate_and_kernels_report_the_same_critical_pairs() -> None:
    common = ["--beta", "-0.3", "--components", "128"]
    sim = run_cli("simulate", *common, "--realisations", "1", "--duration", "12",
                  "--workers", "1")
    ker = run_cli("kernels", *common)
    assert sim.returncode == 0 and ker.returncode == 0, sim.stderr + ker.stderr
    line = next(ln for ln in sim.stdout.splitlines() if ln.startswith("validity (exponential)"))
    n = int(line.split(": ", 1)[1].split()[0])
    assert n > 0 and "critical-layer pair(s) omitted" in line
    assert f"{n} critical-layer pair(s) omitted" in ker.stdout


def test_no_command_writes_into_another_commands_default_folder() -> None:
    from estuarywaves import cli
    from estuarywaves.cli import analyze, diagnose

    parser = cli.build_parser()
    diag = parser.parse_args(["diagnose"])
    assert Path(diag.output) != analyze.DEMO_OUTPUT
    assert Path(diag.output) == diagnose.DIAGNOSE_OUTPUT


def test_kernels_and_simulate_csv_targets_checked_before_computing(tmp_path: Path) -> None:
    for command in ("kernels", "simulate"):
        res = run_cli(command, "--components", "8", "--csv", tmp_path)
        assert_clean_error(res, 1, "option --csv", "is a folder")
        assert "estimate" not in res.stdout and "components" not in res.stdout
    assert list(tmp_path.iterdir()) == []
