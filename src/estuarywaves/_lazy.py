"""Public names of a subpackage, imported from its modules on first use (Scientific Python SPEC 1).

A subpackage's ``__init__`` names its public functions without importing the
modules that define them, so that importing one small module (the command
line's console, say) does not import the whole subpackage::

    __getattr__, __dir__, __all__ = attach(__name__, {"pipeline": ["run_campaign"], ...})
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping, Sequence

__all__ = ["attach"]


def attach(
    package: str, names: Mapping[str, Sequence[str]]
) -> tuple[Callable[[str], object], Callable[[], list[str]], list[str]]:
    """``(__getattr__, __dir__, __all__)`` of ``package`` for ``{module: [names]}``.

    Parameters
    ----------
    package : str
        The subpackage's ``__name__``.
    names : mapping of str to sequence of str
        Each module of the subpackage (relative name) and the public names it
        defines, in the order of ``__all__``.
    """
    where = {name: module for module, listed in names.items() for name in listed}

    def __getattr__(name: str) -> object:
        if name in where:
            value = getattr(importlib.import_module(f"{package}.{where[name]}"), name)
            setattr(sys.modules[package], name, value)
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    public = list(where)

    def __dir__() -> list[str]:
        return list(public)

    return __getattr__, __dir__, public
