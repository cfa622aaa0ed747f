"""The directives of the generated pages: ``config-schema``, ``file-formats``, ``moved-names``.

Each takes the dotted path of what it renders as an option (the project's own by
default), renders it as reStructuredText and parses that in place.  A
:class:`~ew_docs.problems.DocumentationGap` becomes a warning at the directive,
one per problem, so that a ``-W`` build fails naming each.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable

from docutils import nodes
from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

from ew_docs.config_schema import render_schema
from ew_docs.formats_page import declared_formats, render_formats
from ew_docs.moved_names import render_moved
from ew_docs.problems import DocumentationGap

__all__ = ["ConfigSchema", "FileFormats", "MovedNames", "resolve"]

logger = logging.getLogger(__name__)


def resolve(dotted: str) -> object:
    """The object at ``package.module.name`` (or the module ``package.module``)."""
    try:
        return importlib.import_module(dotted)
    except ImportError:
        module, _, name = dotted.rpartition(".")
        return getattr(importlib.import_module(module), name)


class _Generated(SphinxDirective):
    """Renders reStructuredText from the code and parses it where the directive stands."""

    has_content = False
    option_spec: dict[str, Callable[[str], object]] = {}

    def render(self) -> tuple[str, list[object]]:
        """The text, and the objects (modules, classes) it was generated from."""
        raise NotImplementedError

    def run(self) -> list[nodes.Node]:
        try:
            text, sources = self.render()
        except DocumentationGap as gap:
            for problem in gap.problems:
                logger.warning("%s page: %s", gap.page, problem, location=self.get_location(),
                               type="ew_docs", subtype=self.name)
            return []
        for source in sources:
            path = inspect.getsourcefile(source if inspect.ismodule(source)
                                         else inspect.getmodule(source))
            if path:
                self.env.note_dependency(path)
        container = nodes.container()
        source = self.get_source_info()[0]
        nested_parse_with_titles(self.state, StringList(text.splitlines(), source), container)
        return container.children


class ConfigSchema(_Generated):
    """``.. config-schema::`` with ``:model:`` (default the campaign file's schema)."""

    option_spec = {"model": directives.unchanged}

    def render(self) -> tuple[str, list[object]]:
        model = resolve(self.options.get("model", "estuarywaves.campaign.schema.CampaignFile"))
        return render_schema(model), [model]


class FileFormats(_Generated):
    """``.. file-formats::`` with ``:registry:`` and ``:package:`` (default the readers')."""

    option_spec = {"registry": directives.unchanged, "package": directives.unchanged}

    def render(self) -> tuple[str, list[object]]:
        registry_path = self.options.get("registry", "estuarywaves.io.registry.REGISTRY")
        package = self.options.get("package", "estuarywaves.io")
        registry = resolve(registry_path)
        public = getattr(importlib.import_module("estuarywaves.io"), "__all__", [])
        text = render_formats(registry, declared_formats(package), public)
        return text, [importlib.import_module(registry_path.rpartition(".")[0])]


class MovedNames(_Generated):
    """``.. moved-names::`` with ``:module:`` (default :mod:`estuarywaves._moved`)."""

    option_spec = {"module": directives.unchanged}

    def render(self) -> tuple[str, list[object]]:
        module = resolve(self.options.get("module", "estuarywaves._moved"))
        return render_moved(module.MOVED, module.REMOVED_IN), [module]
