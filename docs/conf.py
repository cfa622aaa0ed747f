"""Sphinx configuration of the estuarywaves documentation (``make docs``).

The pages that describe the code are generated from it at build time
(``docs/_ext``): the API reference from each subpackage's ``__all__``, the
configuration keys from the pydantic schema, the file formats from the readers'
registry, the moved names from :mod:`estuarywaves._moved`, the command line
from the argparse parsers and the gallery from ``examples/``.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import estuarywaves  # noqa: E402

project = "estuarywaves"
author = "the estuarywaves developers"
copyright = "the estuarywaves developers"  # noqa: A001
release = estuarywaves.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "sphinx_copybutton",
    "sphinxarg.ext",
    "sphinx_gallery.gen_gallery",
    "ew_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_ext", "auto_examples/*.ipynb",
                    "auto_examples/*.py", "auto_examples/*.zip"]

# Markdown: the existing pages, their equations and their section anchors.
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 4

# API pages: numpydoc renders the docstrings; the member lists are the pages' own.
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

html_theme = "pydata_sphinx_theme"
html_title = f"estuarywaves {release}"
html_static_path = []
html_theme_options = {
    "navigation_depth": 2,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
}
html_show_sourcelink = False

# Gallery: every script of examples/, executed (its quick arguments in
# ew_docs.gallery), with the PNG files it writes as its figures.
sphinx_gallery_conf = {
    "examples_dirs": str(HERE.parent / "examples"),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r".*\.py$",
    "ignore_pattern": r"__init__\.py",
    "reset_argv": "ew_docs.gallery.reset_argv",
    "image_scrapers": ("ew_docs.gallery.png_scraper",),
    "reset_modules": ("matplotlib",),
    "abort_on_example_error": True,
    "only_warn_on_example_error": False,
    "min_reported_time": 0,
    "download_all_examples": False,
    "remove_config_comments": True,
    "capture_repr": (),
    "write_computation_times": True,
}
