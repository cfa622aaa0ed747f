"""The API reference: one page per subpackage, written from its ``__all__`` before each build.

The front door (``import estuarywaves as ew``) and each subpackage get a page
listing every public name, grouped into functions, classes, exceptions and
data, each documented by autodoc from its numpydoc docstring.  The pages are
written into ``docs/api/`` when the builder starts (and only rewritten when
their text changes), so that a name added to a stub ``__init__.pyi`` or an
``__all__`` appears without an edit to the documentation.
"""

from __future__ import annotations

import importlib
import inspect
import types
from pathlib import Path

from sphinx.application import Sphinx

from ew_docs.rst import heading

__all__ = ["subpackages", "classify", "home", "render_page", "render_index", "write_pages",
           "on_builder_inited"]

ROOT_PACKAGE = "estuarywaves"

_GROUPS = (("function", "Functions", "autofunction"), ("class", "Classes", "autoclass"),
           ("exception", "Exceptions and warnings", "autoexception"),
           ("data", "Data", "autodata"))


def subpackages(package: str = ROOT_PACKAGE) -> list[str]:
    """The subpackages that ``package`` offers in its ``__all__``, in that order."""
    root = importlib.import_module(package)
    return [name for name in root.__all__
            if isinstance(getattr(root, name), types.ModuleType)]


def classify(obj: object) -> str:
    """``"function"``, ``"class"``, ``"exception"``, ``"module"`` or ``"data"``."""
    if isinstance(obj, types.ModuleType):
        return "module"
    if inspect.isclass(obj):
        return "exception" if issubclass(obj, BaseException) else "class"
    if callable(obj):
        return "function"
    return "data"


def _options(kind: str) -> list[str]:
    if kind == "class":
        return ["   :members:", "   :show-inheritance:"]
    if kind == "exception":
        return ["   :show-inheritance:"]
    if kind == "data":
        return ["   :no-value:"]
    return []


def home(module_name: str, name: str, packages: list[str]) -> str | None:
    """The subpackage of ``packages`` whose ``__all__`` offers the object ``module_name.name``."""
    obj = getattr(importlib.import_module(module_name), name)
    for package in packages:
        sub = importlib.import_module(package)
        if name in sub.__all__ and getattr(sub, name) is obj:
            return package
    return None


def render_page(module_name: str, title: str | None = None,
                elsewhere: list[str] | None = None) -> str:
    """reStructuredText of the page of ``module_name``: its docstring, then every public name.

    A name that one of the packages ``elsewhere`` also offers is linked to its
    entry there rather than documented twice.

    Raises
    ------
    AttributeError
        A name of ``__all__`` that the module does not give.
    """
    module = importlib.import_module(module_name)
    names = list(module.__all__)
    kinds = {name: classify(getattr(module, name)) for name in names}
    out = [heading(title or f"``{module_name}``", "="),
           f".. automodule:: {module_name}", "   :no-members:", "",
           f".. currentmodule:: {module_name}", ""]
    linked = [n for n in names if kinds[n] != "module" and not n.startswith("__")]
    homes = {n: home(module_name, n, elsewhere or []) for n in linked}
    if linked:
        out += [".. autosummary::", "   :nosignatures:", ""]
        out += [f"   ~{homes[n].removeprefix(module_name + '.')}.{n}" if homes[n] else f"   {n}"
                for n in linked] + [""]
    modules = [n for n in names if kinds[n] == "module"]
    if modules:
        out += [heading("Subpackages", "-")]
        out += [f"- :doc:`{module_name}.{n}`" for n in modules] + [""]
    for kind, title_text, directive in _GROUPS:
        chosen = [n for n in linked if kinds[n] == kind and homes[n] is None]
        if not chosen:
            continue
        out.append(heading(title_text, "-"))
        for name in chosen:
            out += [f".. {directive}:: {name}", *_options(kind), ""]
    return "\n".join(out)


def render_index(packages: list[str]) -> str:
    """reStructuredText of the reference's index: the front door and every subpackage."""
    entries = [ROOT_PACKAGE, *(f"{ROOT_PACKAGE}.{p}" for p in packages)]
    return "\n".join([
        heading("API reference", "="),
        "One page per subpackage, generated from its public names (``__all__``); the "
        "front door, ``import estuarywaves as ew``, offers the names a user reaches for "
        "first.  The subpackages are listed by role, lowest first (:doc:`../architecture`).",
        "", ".. toctree::", "   :maxdepth: 1", "", *(f"   {e}" for e in entries), ""])


def _write(path: Path, text: str) -> bool:
    if path.is_file() and path.read_text(encoding="utf-8") == text:
        return False
    path.write_text(text, encoding="utf-8")
    return True


def write_pages(folder: Path) -> list[Path]:
    """Write the index and one page per package into ``folder``; the files that changed."""
    folder.mkdir(parents=True, exist_ok=True)
    packages = subpackages()
    pages = {"index": render_index(packages),
             ROOT_PACKAGE: render_page(ROOT_PACKAGE, "The front door: ``estuarywaves``",
                                       [f"{ROOT_PACKAGE}.{p}" for p in packages])}
    pages.update({f"{ROOT_PACKAGE}.{p}": render_page(f"{ROOT_PACKAGE}.{p}") for p in packages})
    stale = [p for p in folder.glob("*.rst") if p.stem not in pages]
    for path in stale:
        path.unlink()
    return [folder / f"{name}.rst" for name, text in pages.items()
            if _write(folder / f"{name}.rst", text)]


def on_builder_inited(app: Sphinx) -> None:
    """Sphinx hook: write the API pages into ``<source>/api`` (unless ``ew_api_pages`` is off)."""
    if app.config.ew_api_pages:
        write_pages(Path(app.srcdir) / "api")
