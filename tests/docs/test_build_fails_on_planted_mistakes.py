"""Each mistake the documentation must not drift into fails a ``-W`` build, naming it.

A tiny project with the documentation's extension (:mod:`support.tiny_site`) is built
once clean, as the control, and once per planted mistake: a configuration key
without a description, a reader's format left out of the registry that the
formats page is generated from, a registered format without a description, and
broken internal links (to a missing page, a missing section and a missing file).
"""

from __future__ import annotations

import pytest

pytest.importorskip("sphinx", reason="the docs extra is not installed")
from support.tiny_site import build

SCHEMA = '''
from pydantic import BaseModel, ConfigDict, Field


class _Section(BaseModel):
    model_config = ConfigDict(use_attribute_docstrings=True)


class RunSection(_Section):
    """``[run]``: workers."""

    workers: int = Field(1, ge=1)
    """Worker processes."""
{extra}

class File(BaseModel):
    run: RunSection = Field(default_factory=RunSection)
'''

READER = '''
from estuarywaves.io.formats import Format


def read_planted(path, **options):
    """Read a planted file."""


FORMATS = (Format("planted_text", "spectra", {description!r}, read_planted),)
'''

INDEX = """Planted
=======

.. toctree::

   other
"""

OTHER = "# Other\n\n## A section\n\nText.\n"


def _config_page(model: str = "planted.schema.File") -> dict[str, str]:
    return {"index.rst": INDEX + f"\n.. config-schema::\n   :model: {model}\n",
            "other.md": OTHER}


def test_a_clean_site_builds(tmp_path):
    result = build(tmp_path, _config_page(), {"planted/__init__.py": "",
                                              "planted/schema.py": SCHEMA.format(extra="")})
    assert result.status == 0, result.warnings
    page = (result.html / "index.html").read_text(encoding="utf-8")
    assert "workers" in page and "Worker processes." in page and "integer (≥ 1)" in page


def test_a_configuration_key_without_a_description_fails(tmp_path):
    extra = "    planted_key: int = 3\n"
    result = build(tmp_path, _config_page(), {"planted/__init__.py": "",
                                              "planted/schema.py": SCHEMA.format(extra=extra)})
    assert result.status != 0
    assert "[run] planted_key has no description" in result.warnings


def _formats_site(tmp_path, registry: str, description: str = "Planted spectra text"):
    page = INDEX + ("\n.. file-formats::\n   :registry: planted_io.registry.REGISTRY\n"
                    "   :package: planted_io\n")
    return build(tmp_path, {"index.rst": page, "other.md": OTHER},
                 {"planted_io/__init__.py": "",
                  "planted_io/text.py": READER.format(description=description),
                  "planted_io/registry.py": registry})


def test_a_registered_format_is_on_the_formats_page(tmp_path):
    result = _formats_site(tmp_path, "from planted_io.text import FORMATS\nREGISTRY = FORMATS\n")
    assert result.status == 0, result.warnings
    page = (result.html / "index.html").read_text(encoding="utf-8")
    assert "planted_text" in page and "read_planted" in page


def test_a_reader_left_out_of_the_registry_fails(tmp_path):
    result = _formats_site(tmp_path, "REGISTRY = ()\n")
    assert result.status != 0
    assert "format 'planted_text'" in result.warnings
    assert "not in estuarywaves.io.registry.REGISTRY" in result.warnings


def test_a_registered_format_without_a_description_fails(tmp_path):
    result = _formats_site(tmp_path, "from planted_io.text import FORMATS\nREGISTRY = FORMATS\n",
                           description=" ")
    assert result.status != 0
    assert "format 'planted_text' has no description" in result.warnings


@pytest.mark.parametrize(("link", "reported"), [
    ("[missing page](missing.md)", "missing.md"),
    ("[missing section](other.md#no-such-section)", "no-such-section"),
    ("{doc}`no_such_page`", "no_such_page"),
    ("[missing file](images/none.png)", "none.png"),
])
def test_a_broken_internal_link_fails(tmp_path, link, reported):
    pages = {"index.rst": INDEX, "other.md": OTHER + f"\nSee {link}.\n"}
    result = build(tmp_path, pages)
    assert result.status != 0
    assert reported in result.warnings


def test_a_working_internal_link_builds(tmp_path):
    pages = {"index.rst": INDEX, "other.md": OTHER + "\nSee [the section](#a-section).\n"}
    result = build(tmp_path, pages)
    assert result.status == 0, result.warnings


def test_a_broken_link_in_the_written_pages_fails(tmp_path):
    """A link no resolver sees (raw HTML) is found in the built pages."""
    pages = {"index.rst": INDEX, "other.md": OTHER + '\n<a href="nowhere.html#top">raw</a>\n'}
    result = build(tmp_path, pages)
    assert result.status != 0
    assert "broken internal link: other.html: nowhere.html#top (no such file)" in result.warnings
