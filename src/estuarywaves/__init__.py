"""estuarywaves: second-order wave statistics on vertically sheared currents.

Field-data analysis of wave-buoy spectra and ADCP current profiles: how the
measured vertical shear changes skewness, crest heights and rogue-wave
probability compared with the shear-free prediction (Zheng, Li & Ellingsen,
Phys. Rev. Fluids 8, 2023).

``import estuarywaves as ew`` offers what a user reaches for first
(:data:`__all__`): the readers, the JONSWAP fit and the surface continuations,
the profile constructors, ``wavenumber``, the kernels, the synthesis and the
ensemble, ``run_campaign`` and the error types, and the subpackages.  They are
written once, in the stub ``__init__.pyi``, and loaded on first use, so that
``import estuarywaves`` stays cheap (:mod:`estuarywaves._lazy`).  The
subpackages, by role, lowest first (``docs/architecture.md``):
:mod:`~estuarywaves.runtime`,
:mod:`~estuarywaves.physics`, :mod:`~estuarywaves.seas` and
:mod:`~estuarywaves.theory`, :mod:`~estuarywaves.records`, :mod:`~estuarywaves.io`,
:mod:`~estuarywaves.fielddata` and :mod:`~estuarywaves.plotting`,
:mod:`~estuarywaves.campaign`, :mod:`~estuarywaves.cli`.
"""

from __future__ import annotations

from . import _moved
from ._lazy import attach

_load, __dir__, __all__ = attach(__name__, __file__)


def __getattr__(name: str) -> object:
    """A public name of the stub, or the module at the new place of an old (pre-0.2) name."""
    if name in _moved.MOVED and name not in __all__:
        return _moved.module_for(name)
    return _load(name)


_moved.install()
