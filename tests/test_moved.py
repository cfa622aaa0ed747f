"""Every module path of the flat layout still imports, with a warning naming its new place.

Also the front door: every name of ``estuarywaves.__all__`` resolves, and each
is the object its module defines.
"""

from __future__ import annotations

import subprocess
import sys
import warnings

import pytest

import estuarywaves
from estuarywaves import _moved

_CHECK_OLD_NAMES = """
import importlib, json, warnings
from estuarywaves import _moved
out = {}
for old, new in _moved.MOVED.items():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        a = importlib.import_module("estuarywaves." + old)
        b = importlib.import_module("estuarywaves." + old)
    msgs = [str(x.message) for x in w if x.category is DeprecationWarning]
    out[old] = [a is importlib.import_module(new), b is a, msgs]
print(json.dumps(out))
"""


def test_old_module_paths_are_the_new_modules_and_warn_once() -> None:
    """In a fresh interpreter, each old path imports the very new module, warning once."""
    import json

    res = subprocess.run([sys.executable, "-c", _CHECK_OLD_NAMES], capture_output=True,
                         text=True, check=True)
    seen = json.loads(res.stdout)
    assert set(seen) == set(_moved.MOVED)
    for old, (same, again, msgs) in seen.items():
        assert same and again, old
        assert msgs == [f"estuarywaves.{old} is deprecated and will be removed in estuarywaves "
                        f"{_moved.REMOVED_IN}; use {_moved.MOVED[old]} instead"], (old, msgs)


def test_old_dotted_attribute_and_from_import() -> None:
    """``estuarywaves.dispersion.wavenumber`` and ``from estuarywaves.synthesis import …``."""
    from estuarywaves.physics import dispersion
    from estuarywaves.seas import synthesis

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert estuarywaves.dispersion.wavenumber is dispersion.wavenumber
        from estuarywaves.synthesis import Synthesizer  # noqa: PLC0415
    assert Synthesizer is synthesis.Synthesizer


def test_packages_that_were_modules_keep_their_public_names() -> None:
    """``estuarywaves.campaign``, ``.theory`` and ``.cli`` were modules; their names stay."""
    from estuarywaves import campaign, cli, theory
    from estuarywaves.campaign import inputs, pipeline, summary
    from estuarywaves.theory import forristall, narrow_band, no_current, validity

    for module in (inputs, pipeline, summary):
        for name in module.__all__:
            assert getattr(campaign, name) is getattr(module, name)
    for module in (narrow_band, no_current, forristall, validity):
        for name in module.__all__:
            assert name in theory.__all__ and getattr(theory, name) is getattr(module, name)
    assert callable(cli.main) and callable(cli.build_parser)


#: The role subpackages, attributes of the front door (``ew.physics``).
SUBPACKAGES = ("runtime", "physics", "seas", "theory", "records", "io", "fielddata", "plotting",
               "campaign", "cli")


@pytest.mark.parametrize("name", sorted(set(estuarywaves.__all__) - set(SUBPACKAGES)))
def test_front_door_names_are_not_old_module_names(name: str) -> None:
    """A front-door name is its function, not the module of an old name (directional_kernels)."""
    assert not isinstance(getattr(estuarywaves, name), type(sys))
    assert name in dir(estuarywaves)


def test_front_door_is_cheap_and_complete() -> None:
    """``import estuarywaves`` loads no subpackage; an unknown name is an AttributeError."""
    code = ("import sys, estuarywaves\n"
            "print(sorted(m for m in sys.modules if m.startswith('estuarywaves.')))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True).stdout.strip()
    assert loaded == "['estuarywaves._lazy', 'estuarywaves._moved']"
    for sub in SUBPACKAGES:
        assert getattr(estuarywaves, sub).__name__ == f"estuarywaves.{sub}"
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        estuarywaves.nonexistent  # noqa: B018
