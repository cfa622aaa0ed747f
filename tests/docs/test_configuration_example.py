"""The example configuration of :mod:`estuarywaves.campaign.config` is valid and names every key.

The module docstring shows a whole campaign file; it must pass the schema, and
hold every key of every section, so that a key added to or removed from the
schema cannot leave the example behind.
"""

from __future__ import annotations

import textwrap
import tomllib

from pydantic import BaseModel, Field

from estuarywaves.campaign import config
from estuarywaves.campaign.schema import CampaignFile, RunSection


def example_text(doc: str) -> str:
    """The TOML of the docstring's literal block (after ``::``, up to the next paragraph)."""
    block = doc.split("::\n", 1)[1]
    lines = []
    for line in block.splitlines():
        if line and not line.startswith(" "):
            break
        lines.append(line)
    return textwrap.dedent("\n".join(lines))


def missing_keys(model: type[BaseModel], data: dict) -> list[str]:
    """``[section] key`` of every key of ``model`` that ``data`` leaves out, and of any extra."""
    keys = {(s, k) for s, f in model.model_fields.items() for k in f.annotation.model_fields}
    given = {(s, k) for s, section in data.items() for k in section}
    return [f"[{s}] {k} missing" for s, k in sorted(keys - given)] + [
        f"[{s}] {k} unknown" for s, k in sorted(given - keys)]


def test_the_example_passes_the_schema_and_names_every_key():
    data = tomllib.loads(example_text(config.__doc__))
    CampaignFile.model_validate(data)
    assert missing_keys(CampaignFile, data) == []


def test_a_key_missing_from_the_example_is_reported():
    class Run(RunSection):
        planted_key: int = 1
        """Planted."""

    planted = type("Planted", (CampaignFile,), {"__annotations__": {"run": Run},
                                                "run": Field(default_factory=Run)})
    data = tomllib.loads(example_text(config.__doc__))
    assert missing_keys(planted, data) == ["[run] planted_key missing"]
