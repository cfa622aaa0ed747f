"""Sphinx extension of the estuarywaves documentation: the pages generated from the code.

Each page that describes the code is built from it, so that it cannot drift:

- :mod:`ew_docs.api_pages` writes one API page per subpackage from its ``__all__``;
- :mod:`ew_docs.config_schema` renders every configuration key from the schema;
- :mod:`ew_docs.formats_page` renders the file formats from the readers' registry;
- :mod:`ew_docs.moved_names` renders the moved module paths and their removal;
- :mod:`ew_docs.gallery` gives the gallery its arguments and its figures;
- :mod:`ew_docs.internal_links` checks every internal link of the built site.

What cannot be rendered (a key without a description, a format declared but not
registered) is reported as a Sphinx warning naming it, which ``-W`` turns into a
failed build.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sphinx.application import Sphinx

__all__ = ["setup"]


def setup(app: Sphinx) -> dict[str, Any]:
    """Register the directives, the generation of the API pages and the link check.

    ``ew_api_pages`` (default True) writes the API pages into ``<source>/api``;
    ``ew_check_links`` (default True) checks the internal links of an HTML build.
    """
    # Sphinx is imported here, so that the generators can be used (and tested) without it
    from ew_docs import api_pages, internal_links
    from ew_docs.directives import ConfigSchema, FileFormats, MovedNames

    app.add_config_value("ew_api_pages", True, "env", bool)
    app.add_config_value("ew_check_links", True, "html", bool)
    app.add_directive("config-schema", ConfigSchema)
    app.add_directive("file-formats", FileFormats)
    app.add_directive("moved-names", MovedNames)
    app.connect("builder-inited", api_pages.on_builder_inited)
    app.connect("build-finished", internal_links.on_build_finished)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
