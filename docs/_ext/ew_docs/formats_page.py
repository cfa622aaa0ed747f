"""The file formats known to the readers, rendered from their registry.

The rows are :data:`estuarywaves.io.registry.REGISTRY`, one per format, by family.
Two things would make the page wrong, and each is a
:class:`~ew_docs.problems.DocumentationGap`: a format that a reader module
declares (its ``FORMATS``) but the registry leaves out, so that neither the
dispatchers nor the page know it; and a registered format without a description,
or with a reader that has no docstring.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Sequence

from estuarywaves.io.formats import FAMILIES, Format
from ew_docs.problems import DocumentationGap
from ew_docs.rst import heading, list_table, literal

__all__ = ["declared_formats", "format_problems", "render_formats", "reader_reference"]

_TITLES = {"spectra": "Wave spectra (read_spectra)", "adcp": "ADCP profiles (read_adcp)",
           "elevation": "Surface-elevation records (read_elevation)"}


def declared_formats(package: str = "estuarywaves.io") -> dict[str, Format]:
    """Every format declared by a module of ``package`` (its ``FORMATS``), by key."""
    root = importlib.import_module(package)
    out = {}
    for info in pkgutil.iter_modules(root.__path__):
        module = importlib.import_module(f"{package}.{info.name}")
        for fmt in getattr(module, "FORMATS", ()):
            out[fmt.key] = fmt
    return out


def format_problems(registry: Sequence[Format], declared: dict[str, Format]) -> list[str]:
    """What keeps ``registry`` from being the complete, documented list of formats."""
    registered = {f.key for f in registry}
    out = [f"format {key!r} ({fmt.reader.__module__ if fmt.reader else fmt.family}) is "
           "declared but not in estuarywaves.io.registry.REGISTRY, so no dispatcher and no "
           "page knows it" for key, fmt in declared.items() if key not in registered]
    for fmt in registry:
        if fmt.family not in FAMILIES:
            out.append(f"format {fmt.key!r}: family {fmt.family!r} is not one of {FAMILIES}")
        if not fmt.description.strip():
            out.append(f"format {fmt.key!r} has no description")
        if fmt.reader is None and not (fmt.refusal or "").strip():
            out.append(f"format {fmt.key!r} has neither a reader nor a refusal message")
        if fmt.reader is not None and not (fmt.reader.__doc__ or "").strip():
            out.append(f"format {fmt.key!r}: its reader {fmt.reader.__name__} has no docstring")
    return out


def reader_reference(fmt: Format, public: Sequence[str]) -> str:
    """The reader of ``fmt`` as a cross-reference (a public name) or a literal path."""
    if fmt.reader is None:
        return "none: refused, with the reason"
    name = fmt.reader.__name__
    if name in public:
        return f":func:`~estuarywaves.io.{name}`"
    return literal(f"{fmt.reader.__module__}.{name}")


def render_formats(registry: Sequence[Format], declared: dict[str, Format],
                   public: Sequence[str]) -> str:
    """reStructuredText of the formats: one table per family, in registry order.

    Raises
    ------
    DocumentationGap
        :func:`format_problems` found something.
    """
    problems = format_problems(registry, declared)
    if problems:
        raise DocumentationGap("file formats", problems)
    out = []
    for family in FAMILIES:
        rows = [(literal(f.key), f.description, reader_reference(f, public),
                 ", ".join(literal(o) for o in f.options))
                for f in registry if f.family == family]
        if not rows:
            continue
        out += [heading(_TITLES.get(family, family), "-"),
                list_table(("key", "format", "reader", "options"), rows, (16, 44, 26, 14)), ""]
    return "\n".join(out)
