"""Every file format is declared in one place and known everywhere it must be.

A format is declared by the module of its reader (``FORMATS``).  It must be in
the registry (:data:`estuarywaves.io.registry.REGISTRY`), on the file formats
page of the documentation (generated from the registry by
``docs/_ext/ew_docs/formats_page.py``), and its reader in its module's ``__all__``
(and, for spectra and ADCP readers, in ``estuarywaves.io.__all__``).
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil
import re

import pytest

import estuarywaves.io as eio
from estuarywaves.io import elevation_records, registry
from estuarywaves.io.formats import FAMILIES, Format
from ew_docs.formats_page import declared_formats, render_formats


def _declared() -> dict[str, tuple[str, Format]]:
    """Every format declared by a module of ``estuarywaves.io``: key → (module, format)."""
    out = {}
    for info in pkgutil.iter_modules(eio.__path__):
        module = importlib.import_module(f"estuarywaves.io.{info.name}")
        for fmt in getattr(module, "FORMATS", ()):
            out[fmt.key] = (module.__name__, fmt)
    return out


DECLARED = _declared()

#: The dispatcher of each family, whose keywords a format's ``options`` name.
DISPATCHERS = {"spectra": eio.read_spectra, "adcp": eio.read_adcp,
               "elevation": elevation_records.read_elevation}


def _page_rows(text: str) -> dict[str, str]:
    """Key → the row of the formats page (its reStructuredText list tables)."""
    rows = re.split(r"^   \* - ", text, flags=re.M)[1:]
    return {m.group(1): row for row in rows if (m := re.match(r"``([a-z0-9_]+)``", row))}


def _page(reg: tuple[Format, ...] = registry.REGISTRY) -> str:
    """The formats page generated from ``reg``, as the documentation build renders it."""
    return render_formats(reg, {f.key: f for f in reg}, eio.__all__)


def problems(key: str, module: str, fmt: Format, reg: tuple[Format, ...], docs: str,
             io_all: list[str]) -> list[str]:
    """What is missing for the format ``key`` declared in ``module``."""
    out = []
    if fmt.family not in FAMILIES:
        out.append(f"{key}: family {fmt.family!r} is not one of {FAMILIES}")
    if fmt not in reg:
        out.append(f"{key} ({module}.FORMATS) is not in estuarywaves.io.registry.REGISTRY")
    row = _page_rows(docs).get(key)
    if row is None:
        out.append(f"{key} has no row on the file formats page")
    elif fmt.reader is not None and fmt.reader.__name__ not in row:
        out.append(f"{key}: the row of the file formats page does not name {fmt.reader.__name__}")
    if fmt.reader is not None:
        name = fmt.reader.__name__
        reader_module = importlib.import_module(fmt.reader.__module__)
        if name not in getattr(reader_module, "__all__", []):
            out.append(f"{key}: {name} is not in {fmt.reader.__module__}.__all__")
        if fmt.family in ("spectra", "adcp") and name not in io_all:
            out.append(f"{key}: {name} is not in estuarywaves.io.__all__")
        if fmt.description != registry.descriptions(fmt.family).get(key):
            out.append(f"{key}: not in the list of known {fmt.family} formats")
        takes = inspect.signature(fmt.reader).parameters
        gives = inspect.signature(DISPATCHERS.get(fmt.family, eio.read_spectra)).parameters
        for option in fmt.options:
            if option not in takes:
                out.append(f"{key}: option {option!r} is not a keyword of {name}")
            if option not in gives:
                out.append(f"{key}: option {option!r} is not a keyword of the {fmt.family} "
                           "dispatcher")
    elif not fmt.refusal:
        out.append(f"{key}: a format without a reader needs a refusal message")
    return out


@pytest.mark.parametrize("key", sorted(DECLARED))
def test_every_format_is_known_everywhere(key: str) -> None:
    module, fmt = DECLARED[key]
    found = problems(key, module, fmt, registry.REGISTRY, _page(), eio.__all__)
    assert found == [], "; ".join(found)


def test_the_registry_holds_only_declared_formats_once() -> None:
    keys = [f.key for f in registry.REGISTRY]
    assert len(keys) == len(set(keys)), "a key is registered twice"
    assert set(keys) == set(DECLARED), (
        f"registered but declared by no module: {sorted(set(keys) - set(DECLARED))}")
    page = set(_page_rows(_page()))
    assert page == set(keys), f"formats page rows for no format: {sorted(page - set(keys))}"
    assert set(declared_formats()) == set(DECLARED)


def test_the_families_lists_are_the_registry() -> None:
    """``SPECTRA_FORMATS``, ``ADCP_FORMATS`` and ``ELEVATION_FORMATS`` come from the registry."""
    assert list(eio.SPECTRA_FORMATS) == ["ndbc_swden", "ndbc_realtime", "ndbc_netcdf", "cdip",
                                         "csv", "estuarywaves_netcdf"]
    assert list(eio.ADCP_FORMATS) == ["cmar", "adcp_netcdf", "trdi_pd0", "nortek_ad2cp",
                                      "nortek_awac"]
    assert list(eio.ELEVATION_FORMATS) == ["cdip_xyz", "spotter_netcdf", "spotter_csv",
                                           "cf_elevation", "elevation_text", "signature_ast",
                                           "adcp_pressure"]


def test_the_check_fails_on_a_planted_omission() -> None:
    """A format left out of the registry, the formats page or ``__all__`` is reported."""
    module, fmt = DECLARED["cmar"]
    docs = _page()
    reg = tuple(f for f in registry.REGISTRY if f.key != "cmar")
    assert any("REGISTRY" in p for p in problems("cmar", module, fmt, reg, docs, eio.__all__))
    assert any("formats page" in p
               for p in problems("cmar", module, fmt, registry.REGISTRY, _page(reg), eio.__all__))
    io_all = [n for n in eio.__all__ if n != "read_cmar"]
    assert any("estuarywaves.io.__all__" in p
               for p in problems("cmar", module, fmt, registry.REGISTRY, docs, io_all))
    # an option the reader does not take, or the dispatcher does not give
    for option, where in (("bin_size", "the adcp dispatcher"), ("sample_rate", "read_cmar")):
        planted = dataclasses.replace(fmt, options=(*fmt.options, option))
        found = problems("cmar", module, planted, registry.REGISTRY, docs, eio.__all__)
        assert any(option in p and where in p for p in found), found
