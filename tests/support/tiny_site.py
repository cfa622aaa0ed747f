"""A tiny Sphinx project built in a temporary folder with the documentation's own extension.

:func:`build` writes ``conf.py`` and the given pages, runs ``sphinx-build -W
--keep-going`` in this process and returns the exit status and the warnings, so
that a test can plant a mistake in one page and see the build fail on it.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

EXT = Path(__file__).resolve().parents[2] / "docs" / "_ext"

CONF = f"""
import sys
sys.path.insert(0, {str(EXT)!r})
sys.path.insert(0, {{here!r}})
extensions = ["myst_parser", "ew_docs"]
myst_heading_anchors = 4
ew_api_pages = False
root_doc = "index"
"""


@dataclass
class Build:
    """The outcome of a build: exit status, the warnings' text and the output folder."""

    status: int
    warnings: str
    html: Path


def build(folder: Path, pages: dict[str, str], modules: dict[str, str] | None = None) -> Build:
    """Build ``pages`` (name with suffix → text) in ``folder``, with ``modules`` importable.

    ``modules`` maps a relative path (``"planted/schema.py"``) to its source; the
    folder is on ``sys.path`` for the build, and the planted modules are
    forgotten after it so that another build can plant others under the same name.
    """
    src = folder / "src"
    src.mkdir(parents=True)
    (src / "conf.py").write_text(CONF.format(here=str(folder)), encoding="utf-8")
    for name, text in pages.items():
        (src / name).write_text(text, encoding="utf-8")
    planted = set()
    for name, text in (modules or {}).items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        planted.add(Path(name).parts[0].removesuffix(".py"))
    from sphinx.cmd.build import build_main  # the docs extra

    log = folder / "warnings.txt"
    try:
        status = build_main(["-W", "--keep-going", "-q", "-E", "-b", "html", "-w", str(log),
                             str(src), str(folder / "html")])
    finally:
        for mod in [m for m in sys.modules if m.split(".")[0] in planted]:
            del sys.modules[mod]
    return Build(status, log.read_text(encoding="utf-8") if log.exists() else "", folder / "html")
