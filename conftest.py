"""What the docstring examples of the package need (``pytest --doctest-modules``).

``sample_data`` is the folder of sample files shipped with the repository, which
the readers' examples read.  An example that needs an optional extra is skipped,
with the reason, where the extra is not installed (:data:`NEEDS`).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

SAMPLE_DATA = Path(__file__).resolve().parent / "sample_data"

#: Docstring examples (by the name pytest gives them) → the optional module they need.
NEEDS = {"estuarywaves.io.dolfyn_binary.read_dolfyn": "mhkit"}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Skip the examples whose optional module is missing."""
    for item in items:
        module = NEEDS.get(item.name)
        if module is not None and importlib.util.find_spec(module) is None:
            item.add_marker(pytest.mark.skip(reason=f"{module} not installed (an optional extra)"))


@pytest.fixture(autouse=True)
def _doctest_names(doctest_namespace: dict[str, object]) -> None:
    doctest_namespace["sample_data"] = SAMPLE_DATA
