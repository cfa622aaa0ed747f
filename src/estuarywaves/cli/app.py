"""The ``estuarywaves`` command line.

Subcommands are registered in :data:`SUBCOMMANDS`, a mapping from the name to a
builder ``build(parser) -> run``: the builder adds the subcommand's options to
its own :class:`argparse.ArgumentParser` and returns the function
``run(args, log) -> int`` that executes it (``log`` collects the warnings
shown, :class:`estuarywaves.cli.console.WarningLog`).  ``main(argv)`` dispatches.

Errors and exit status: a user mistake (bad file, option, configuration or an
impossible request) is printed as one line ``estuarywaves COMMAND: error: ...``
on stderr, naming the file, line, key or option and what was expected, with
exit status 2 for usage errors and 1 for data, configuration and runtime
errors (130 after Ctrl-C); ``--debug`` prints the traceback too.  Warnings are
printed as one line ``warning: ...`` each.

Every check that can be made before computing is made first (options, files,
output targets, the dask scheduler, the estimated memory); the options shared
by several subcommands are built and parsed in :mod:`estuarywaves.cli.options`.

``estuarywaves demo``, ``analyze``
    See :mod:`estuarywaves.cli.analyze`.

``estuarywaves read``, ``fit``, ``kernels``, ``simulate``
    See :mod:`estuarywaves.cli.read`, :mod:`estuarywaves.cli.fit`,
    :mod:`estuarywaves.cli.kernels`, :mod:`estuarywaves.cli.simulate`.

``estuarywaves diagnose``
    See :mod:`estuarywaves.cli.diagnose`.

``estuarywaves validate``
    See :mod:`estuarywaves.cli.validate`.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from estuarywaves._version import __version__
from estuarywaves.cli.analyze import build_analyze, build_demo
from estuarywaves.cli.console import Builder, HelpFormatter, run_guarded, user_warnings
from estuarywaves.cli.diagnose import build_diagnose
from estuarywaves.cli.fit import build_fit
from estuarywaves.cli.kernels import build_kernels
from estuarywaves.cli.read import build_read
from estuarywaves.cli.simulate import build_simulate
from estuarywaves.cli.validate import build_validate

__all__ = ["SUBCOMMANDS", "build_parser", "main"]



#: Subcommand name → builder; add entries here to add subcommands.
SUBCOMMANDS: dict[str, tuple[str, Builder]] = {
    "demo": ("the sample campaign: ebb/flood risk tables, figures and provenance",
             build_demo),
    "analyze": ("a field campaign described by a TOML config file", build_analyze),
    "read": ("read a spectra or ADCP file and print a summary", build_read),
    "fit": ("JONSWAP fits of every spectrum of a file", build_fit),
    "kernels": ("second-order kernels of a JONSWAP sea on a current profile", build_kernels),
    "simulate": ("a Monte Carlo ensemble with and without shear", build_simulate),
    "diagnose": ("dispersion and weak-shear diagnostics on model and sample profiles",
                 build_diagnose),
    "validate": ("measured statistics of an elevation record against the predictions for "
                 "its sensor", build_validate),
}


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with one sub-parser per entry of :data:`SUBCOMMANDS`."""
    parser = argparse.ArgumentParser(
        prog="estuarywaves",
        description="Second-order wave statistics on vertically sheared currents, from "
        "wave-buoy spectra and ADCP profiles.  Errors are one line on stderr; exit status "
        "2 for usage errors, 1 for data, configuration and runtime errors.",
        formatter_class=HelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="show the Python traceback of an error")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                        help="show the Python traceback of an error (default: off)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (summary, build) in SUBCOMMANDS.items():
        p = sub.add_parser(name, help=summary, description=summary, parents=[common],
                           formatter_class=HelpFormatter)
        p.set_defaults(run=build(p))
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``estuarywaves`` command; returns the exit status.

    Usage errors found by the option parser exit with status 2 (``SystemExit``);
    every other error is turned into one line and a status by
    :func:`estuarywaves.cli.console.run_guarded`.
    """
    parser = build_parser()
    args = parser.parse_args(list(argv) if argv is not None else None)
    if getattr(args, "run", None) is None:
        parser.print_help()
        return 2
    with user_warnings() as log:
        return run_guarded(lambda: args.run(args, log), f"estuarywaves {args.command}",
                           debug=bool(getattr(args, "debug", False)))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
