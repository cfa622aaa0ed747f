"""Every internal link of the built HTML site leads to a page and an anchor that exist.

Sphinx and myst-parser warn about cross-references they cannot resolve; this
check reads the pages as they were written, so that it also sees links that no
resolver looked at (a raw relative URL, an anchor into a generated page).
External links (with a scheme such as ``https:``) are not followed: the site
must build on a closed network.
"""

from __future__ import annotations

from collections.abc import Iterable
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

from sphinx.application import Sphinx
from sphinx.util import logging

__all__ = ["Page", "read_page", "broken_links", "on_build_finished"]

logger = logging.getLogger(__name__)

#: Folders of the output that hold no pages of the site (theme assets, sources).
SKIPPED = ("_static", "_sources", "_downloads", "_images")


class Page(HTMLParser):
    """The ``id``/``name`` anchors of a page and the relative links it holds."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.anchors: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = dict(attrs)
        for key in ("id", "name"):
            if values.get(key):
                self.anchors.add(str(values[key]))
        target = values.get("href") if tag in ("a", "link", "area") else None
        if target is None and tag in ("img", "script", "iframe"):
            target = values.get("src")
        if target and not urlsplit(target).scheme and not target.startswith("//"):
            self.links.append(target)


def read_page(path: Path) -> Page:
    """The parsed page at ``path``."""
    page = Page()
    page.feed(path.read_text(encoding="utf-8", errors="replace"))
    return page


def _pages(root: Path) -> Iterable[Path]:
    for path in sorted(root.rglob("*.html")):
        if path.relative_to(root).parts[0] not in SKIPPED:
            yield path


def broken_links(root: Path) -> list[str]:
    """``"<page>: <link>"`` for every relative link under ``root`` whose target is missing.

    A link's file must exist; a fragment must be an anchor of its page (the
    empty fragment and ``#`` alone are the top of the page).
    """
    parsed: dict[Path, Page] = {}

    def page(path: Path) -> Page:
        if path not in parsed:
            parsed[path] = read_page(path)
        return parsed[path]

    broken = []
    for source in _pages(root):
        for link in page(source).links:
            parts = urlsplit(link)
            target = (source.parent / unquote(parts.path)).resolve() if parts.path else source
            if target.is_dir():
                target = target / "index.html"
            name = source.relative_to(root).as_posix()
            if not target.exists():
                broken.append(f"{name}: {link} (no such file)")
            elif parts.fragment and target.suffix == ".html" \
                    and unquote(parts.fragment) not in page(target).anchors:
                broken.append(f"{name}: {link} (no such anchor)")
    return broken


def on_build_finished(app: Sphinx, exception: BaseException | None) -> None:
    """Sphinx hook: warn once per broken internal link of an HTML build."""
    if exception is not None or app.builder.format != "html" or not app.config.ew_check_links:
        return
    for problem in broken_links(Path(app.outdir)):
        logger.warning("broken internal link: %s", problem, type="ew_docs", subtype="link")
