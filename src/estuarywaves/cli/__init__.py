"""The ``estuarywaves`` command line: ``main(argv)``.

* :mod:`.app` — the parser and the dispatch (:data:`~.app.SUBCOMMANDS`);
* :mod:`.analyze` — ``analyze`` and ``demo``: a field campaign and its report;
* :mod:`.read`, :mod:`.fit`, :mod:`.kernels`, :mod:`.simulate` — one single-step command each;
* :mod:`.options` — the options several commands share (``--depth``, the sea and profile);
* :mod:`.diagnose` — ``estuarywaves diagnose``;
* :mod:`.console` — one-line errors and warnings, progress bars, help with defaults;
* :mod:`.commands` — the names of the former ``estuarywaves.commands`` (deprecated).
"""

from __future__ import annotations

from estuarywaves._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, __file__)
