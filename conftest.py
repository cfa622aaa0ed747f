"""Names that the docstring examples of the package use (``pytest --doctest-modules``).

``sample_data`` is the folder of sample files shipped with the repository, which
the readers' examples read.
"""

from __future__ import annotations

from pathlib import Path

import pytest

SAMPLE_DATA = Path(__file__).resolve().parent / "sample_data"


@pytest.fixture(autouse=True)
def _doctest_names(doctest_namespace: dict[str, object]) -> None:
    doctest_namespace["sample_data"] = SAMPLE_DATA
