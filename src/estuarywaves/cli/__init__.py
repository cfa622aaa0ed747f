"""The ``estuarywaves`` command line: ``main(argv)``.

* :mod:`.app` — the parser and the dispatch (:data:`~.app.SUBCOMMANDS`);
* :mod:`.commands` — the campaign and single-step commands;
* :mod:`.diagnose` — ``estuarywaves diagnose``;
* :mod:`.console` — one-line errors and warnings, progress bars, help with defaults.
"""

from __future__ import annotations

from .app import SUBCOMMANDS, build_parser, main

__all__ = ["SUBCOMMANDS", "build_parser", "main"]
