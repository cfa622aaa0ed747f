"""Public names of a package, imported from its modules on first use (Scientific Python SPEC 1).

A package's ``__init__.py`` names its public functions without importing the
modules that define them, so that importing one small module (the command
line's console, say) does not import the whole subpackage.  The names are
written once, in the stub ``__init__.pyi`` beside it, one line a name::

    from .pipeline import run_campaign as run_campaign

which static type checkers read, and which :func:`attach` reads at run time
(``lazy_loader.attach_stub``)::

    __getattr__, __dir__, __all__ = attach(__name__, __file__)
"""

from __future__ import annotations

from collections.abc import Callable

import lazy_loader

__all__ = ["attach"]


def attach(
    package: str, init_file: str
) -> tuple[Callable[[str], object], Callable[[], list[str]], list[str]]:
    """``(__getattr__, __dir__, __all__)`` of ``package``, from its stub ``__init__.pyi``.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    init_file : str
        The package's ``__file__``; the stub is the ``.pyi`` file beside it.
        Each ``from .module import name as name`` line of the stub offers
        ``name``, imported from ``module`` on first use; each
        ``from . import module as module`` line offers the module itself.

    Returns
    -------
    __getattr__ : callable
        The value of a public name, imported on first use and then cached in
        the package's namespace.
    __dir__ : callable
        The public names, :data:`__all__`.
    __all__ : list of str
        The public names, sorted.
    """
    load, _, public = lazy_loader.attach_stub(package, init_file)
    offered = frozenset(public)

    def __getattr__(name: str) -> object:
        if name in offered:
            return load(name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return list(public)

    return __getattr__, __dir__, list(public)
