"""The configuration keys of a campaign, rendered from the pydantic schema.

Every section of :class:`estuarywaves.campaign.schema.CampaignFile` is a model
whose fields are the section's keys.  A key's meaning is the docstring written
under its field (pydantic's ``use_attribute_docstrings``), its type and range
come from the annotation and its constraints, and its default from the field.
A key without a description is a :class:`~ew_docs.problems.DocumentationGap`:
the page cannot say what it means.
"""

from __future__ import annotations

import datetime as dt
import types
import typing
from dataclasses import dataclass

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from ew_docs.problems import DocumentationGap
from ew_docs.rst import heading, list_table, literal

__all__ = ["Key", "schema_keys", "render_schema", "toml_type", "toml_default"]

_NAMES = {str: "string", int: "integer", float: "number", bool: "boolean",
          dt.datetime: "date/time", dt.date: "date", dt.timedelta: "duration"}
_BOUNDS = (("ge", "≥"), ("gt", ">"), ("le", "≤"), ("lt", "<"))


@dataclass(frozen=True)
class Key:
    """One configuration key: where it is, its type, its default and its meaning."""

    section: str
    name: str
    type: str
    default: str
    meaning: str


def _bounds(metadata: typing.Iterable[object]) -> str:
    parts = []
    for item in metadata:
        for attr, sign in _BOUNDS:
            value = getattr(item, attr, None)
            if value is not None:
                parts.append(f"{sign} {value:g}")
        if isinstance(item, FieldInfo):
            inner = _bounds(item.metadata)
            if inner:
                parts.append(inner)
    return ", ".join(parts)


def _lengths(metadata: typing.Iterable[object]) -> str:
    low = next((m.min_length for m in metadata if hasattr(m, "min_length")), None)
    high = next((m.max_length for m in metadata if hasattr(m, "max_length")), None)
    if low is not None and low == high:
        return f"{low} of them"
    if low:
        return f"at least {low}"
    return ""


def toml_type(annotation: object, metadata: typing.Sequence[object] = ()) -> str:
    """The type of a key in words: ``"integer (≥ 0)"``, ``"one of "a", "b""``, ..."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Annotated:
        return toml_type(args[0], [*metadata, *args[1:]])
    if origin is typing.Literal:
        choices = ", ".join(f'"{a}"' if isinstance(a, str) else str(a) for a in args)
        return f"one of {choices}" if len(args) > 1 else choices
    if origin in (typing.Union, types.UnionType):
        named = [toml_type(a) for a in args if a is not type(None)]
        text = " or ".join(named)
    elif origin is list:
        inner = toml_type(args[0]) if args else ""
        text = (f"list of {inner.removeprefix('one of ')}" if inner.startswith("one of ")
                else f"list of {inner}s" if inner else "list")
        extent = _lengths(metadata)
        text += f" ({extent})" if extent else ""
        return text
    elif origin is dict:
        return f"table of {toml_type(args[1])}" if args else "table"
    else:
        text = _NAMES.get(annotation, getattr(annotation, "__name__", str(annotation)))
    bounds = _bounds(metadata)
    return f"{text} ({bounds})" if bounds else text


def _duration(value: dt.timedelta) -> str:
    seconds = value.total_seconds()
    for unit, size in (("days", 86400), ("h", 3600), ("min", 60)):
        if seconds and seconds % size == 0:
            return f"{seconds / size:g}{unit}"
    return f"{seconds:g}s"


def _toml(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, dt.timedelta):
        return f'"{_duration(value)}"'
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + " }"
    return repr(value)


def toml_default(field: FieldInfo) -> str:
    """The default of a key as TOML; ``"required"`` or ``"absent"`` where there is none."""
    if field.default_factory is not None:
        value = field.default_factory()
    elif field.default is PydanticUndefined:
        return "required"
    else:
        value = field.default
    if value is None:
        return "absent"
    return _toml(value)


def _section_model(field: FieldInfo) -> type[BaseModel] | None:
    annotation = field.annotation
    return annotation if isinstance(annotation, type) and issubclass(annotation, BaseModel) \
        else None


def schema_keys(model: type[BaseModel]) -> list[Key]:
    """Every key of every section of ``model``, in the order of the schema.

    Raises
    ------
    DocumentationGap
        A section or a key has no description.
    """
    keys, gaps = [], []
    for section, section_field in model.model_fields.items():
        sub = _section_model(section_field)
        if sub is None:
            gaps.append(f"[{section}] is not a section model")
            continue
        if not (sub.__doc__ or "").strip():
            gaps.append(f"section [{section}] ({sub.__qualname__}) has no docstring")
        for name, field in sub.model_fields.items():
            meaning = " ".join((field.description or "").split())
            if not meaning:
                gaps.append(f"[{section}] {name} has no description: write a docstring "
                            f"under the field {sub.__qualname__}.{name} in {sub.__module__}")
            keys.append(Key(section, name, toml_type(field.annotation, field.metadata),
                            toml_default(field), meaning))
    if gaps:
        raise DocumentationGap("configuration", gaps)
    return keys


def render_schema(model: type[BaseModel]) -> str:
    """reStructuredText of ``model``: one subsection and one table of keys per section."""
    keys = schema_keys(model)
    out = []
    for section, section_field in model.model_fields.items():
        sub = _section_model(section_field)
        summary = (sub.__doc__ or "").strip().split("\n\n")[0]
        rows = [(literal(k.name), k.type, literal(k.default) if k.default not in
                 ("required", "absent") else f"*{k.default}*", k.meaning)
                for k in keys if k.section == section]
        required = " (required section)" if section_field.is_required() else ""
        out += [heading(f"[{section}]", "-"), " ".join(summary.split()) + required, "",
                list_table(("key", "type", "default", "meaning"), rows, (14, 22, 14, 50)), ""]
    return "\n".join(out)
