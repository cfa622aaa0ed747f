"""The generators of the documentation's reference pages render everything the code holds.

Every configuration key of the campaign schema, every registered format, every
moved name and every public name of every subpackage appears on its page, and
each generator reports what it cannot render (planted mistakes).
"""

from __future__ import annotations

import importlib
import types

import pytest

pytest.importorskip("sphinx", reason="the docs extra is not installed")
from pydantic import BaseModel, ConfigDict, Field

import estuarywaves
from estuarywaves import _moved
from estuarywaves.campaign.schema import CampaignFile, SimulationSection
from estuarywaves.io import registry
from estuarywaves.io.formats import Format
from ew_docs.api_pages import render_index, render_page, subpackages
from ew_docs.config_schema import render_schema, schema_keys, toml_default, toml_type
from ew_docs.formats_page import declared_formats, format_problems, render_formats
from ew_docs.moved_names import render_moved
from ew_docs.problems import DocumentationGap

SUBPACKAGES = ["campaign", "cli", "fielddata", "io", "physics", "plotting", "records", "runtime",
               "seas", "theory"]


def test_every_configuration_key_is_described_and_rendered():
    keys = schema_keys(CampaignFile)
    expected = {(s, k) for s, f in CampaignFile.model_fields.items()
                for k in f.annotation.model_fields}
    assert {(k.section, k.name) for k in keys} == expected
    assert all(k.meaning and k.type and k.default for k in keys)
    text = render_schema(CampaignFile)
    for section in CampaignFile.model_fields:
        assert f"[{section}]" in text
    for key in keys:
        assert f"``{key.name}``" in text


@pytest.mark.parametrize(("section", "key", "kind", "default"), [
    ("simulation", "n_components", "integer (≥ 8, ≤ 2048)", "128"),
    ("pairing", "tolerance", "duration", '"30min"'),
    ("spectra", "time_offset", "duration", '"0s"'),
    ("spectra", "files", "list of strings or string", "required"),
    ("spectra", "band_hz", "list of numbers (2 of them)", "[0.04, 0.45]"),
    ("site", "depth", 'number or "deep"', "absent"),
    ("simulation", "short_crested", "boolean", "true"),
    ("profiles", "methods", 'list of "polynomial", "shifted", "zero_shear" (at least 1)',
     '["polynomial", "shifted", "zero_shear"]'),
])
def test_types_and_defaults_read_as_toml(section, key, kind, default):
    field = CampaignFile.model_fields[section].annotation.model_fields[key]
    assert toml_type(field.annotation, field.metadata) == kind
    assert toml_default(field) == default


class _Documented(BaseModel):
    model_config = ConfigDict(use_attribute_docstrings=True)


def _planted_file(section: type[BaseModel]) -> type[BaseModel]:
    return type("Planted", (BaseModel,), {"__annotations__": {"simulation": section},
                                          "simulation": Field(default_factory=section)})


def test_a_key_added_without_a_description_is_reported():
    class Simulation(SimulationSection):
        planted_key: int = 3

    with pytest.raises(DocumentationGap, match=r"\[simulation\] planted_key has no description"):
        schema_keys(_planted_file(Simulation))


def test_a_key_with_a_docstring_is_rendered():
    class Simulation(_Documented):
        """``[simulation]``: planted."""

        planted_key: int = Field(3, ge=1)
        """A planted key."""

    text = render_schema(_planted_file(Simulation))
    assert "``planted_key``" in text and "A planted key." in text and "integer (≥ 1)" in text


def test_every_registered_format_is_rendered_with_its_reader():
    text = render_formats(registry.REGISTRY, declared_formats(), importlib.import_module(
        "estuarywaves.io").__all__)
    for fmt in registry.REGISTRY:
        assert f"``{fmt.key}``" in text and fmt.description in text
        if fmt.reader is not None:
            assert fmt.reader.__name__ in text


def test_format_problems_name_each_gap():
    reader = registry.REGISTRY[0].reader
    undocumented = Format("planted", "spectra", "", reader)
    silent = Format("planted_refused", "spectra", "Planted", None)
    no_doc = Format("planted_nodoc", "spectra", "Planted", lambda path: None)
    problems = format_problems((undocumented, silent, no_doc),
                               {"planted_unregistered": undocumented})
    assert problems == [
        "format 'planted_unregistered' (estuarywaves.io.ndbc_historical) is declared but not in "
        "estuarywaves.io.registry.REGISTRY, so no dispatcher and no page knows it",
        "format 'planted' has no description",
        "format 'planted_refused' has neither a reader nor a refusal message",
        "format 'planted_nodoc': its reader <lambda> has no docstring",
    ]
    assert format_problems(registry.REGISTRY, declared_formats()) == []


def test_every_moved_name_and_its_release_are_rendered():
    text = render_moved(_moved.MOVED, _moved.REMOVED_IN)
    for old, new in _moved.MOVED.items():
        assert f"``estuarywaves.{old}``" in text and f"``{new}``" in text
    assert text.count(f" {_moved.REMOVED_IN}") >= len(_moved.MOVED)
    with pytest.raises(DocumentationGap, match="names no release"):
        render_moved(_moved.MOVED, "")


def test_there_is_one_api_page_per_subpackage():
    assert subpackages() == SUBPACKAGES
    index = render_index(subpackages())
    assert all(f"   estuarywaves.{p}" in index for p in SUBPACKAGES)


@pytest.mark.parametrize("package", SUBPACKAGES)
def test_every_public_name_is_on_its_page(package):
    module = importlib.import_module(f"estuarywaves.{package}")
    text = render_page(module.__name__)
    for name in module.__all__:
        assert f"   {name}\n" in text and f":: {name}\n" in text, name


def test_the_front_door_links_each_name_to_its_subpackage():
    packages = [f"estuarywaves.{p}" for p in SUBPACKAGES]
    text = render_page("estuarywaves", "Front door", packages)
    assert "   ~physics.wavenumber\n" in text and ".. autofunction:: wavenumber" not in text
    assert "- :doc:`estuarywaves.seas`" in text


def test_a_name_added_to_all_appears(monkeypatch):
    planted = types.ModuleType("estuarywaves_planted")
    planted.__doc__ = "Planted."
    planted.planted_function = lambda: None
    planted.PlantedError = type("PlantedError", (ValueError,), {})
    planted.__all__ = ["planted_function", "PlantedError"]
    monkeypatch.setitem(importlib.sys.modules, "estuarywaves_planted", planted)
    text = render_page("estuarywaves_planted")
    assert ".. autofunction:: planted_function" in text
    assert ".. autoexception:: PlantedError" in text


def test_the_version_is_not_a_documented_name():
    assert "__version__" in estuarywaves.__all__
    assert "__version__" not in render_page("estuarywaves", None, [])
