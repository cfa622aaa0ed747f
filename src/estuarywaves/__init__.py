"""estuarywaves: second-order wave statistics on vertically sheared currents.

Field-data analysis of wave-buoy spectra and ADCP current profiles: how the
measured vertical shear changes skewness, crest heights and rogue-wave
probability compared with the shear-free prediction (Zheng, Li & Ellingsen,
Phys. Rev. Fluids 8, 2023).

``import estuarywaves as ew`` offers what a user reaches for first
(:data:`__all__`): the readers, the JONSWAP fit and the surface continuations,
the profile constructors, ``wavenumber``, the kernels, the synthesis and the
ensemble, ``run_campaign`` and the error types.  They are loaded on first use,
so that ``import estuarywaves`` stays cheap.  The subpackages, by role, lowest
first (``docs/architecture.md``): :mod:`~estuarywaves.runtime`,
:mod:`~estuarywaves.physics`, :mod:`~estuarywaves.seas` and
:mod:`~estuarywaves.theory`, :mod:`~estuarywaves.io`,
:mod:`~estuarywaves.fielddata` and :mod:`~estuarywaves.plotting`,
:mod:`~estuarywaves.campaign`, :mod:`~estuarywaves.cli`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from . import _moved
from ._version import __version__

#: Public name → the module that defines it.
FRONT_DOOR: dict[str, str] = {
    # readers
    "read_spectra": "estuarywaves.io",
    "read_adcp": "estuarywaves.io",
    # field data
    "fit_jonswap": "estuarywaves.fielddata.jonswap_fit",
    "extrapolate": "estuarywaves.fielddata.extrapolation",
    "extrapolate_vector": "estuarywaves.fielddata.extrapolation",
    # profiles
    "linear": "estuarywaves.physics.profiles",
    "exponential": "estuarywaves.physics.profiles",
    "uniform": "estuarywaves.physics.profiles",
    "sampled": "estuarywaves.physics.profiles",
    "vector": "estuarywaves.physics.profiles",
    # linear and second-order waves
    "wavenumber": "estuarywaves.physics.dispersion",
    "kernels": "estuarywaves.physics.second_order",
    "directional_kernels": "estuarywaves.physics.second_order",
    # seas
    "jonswap": "estuarywaves.seas.spectra",
    "spectral_parameters": "estuarywaves.seas.spectra",
    "sea_state": "estuarywaves.seas.random_sea",
    "elevation": "estuarywaves.seas.random_sea",
    "run_ensemble": "estuarywaves.seas.ensemble",
    # campaigns
    "run_campaign": "estuarywaves.campaign.pipeline",
    "load_config": "estuarywaves.campaign.config",
    # errors and warnings
    "EstuaryWavesError": "estuarywaves.runtime.errors",
    "EstuaryWavesWarning": "estuarywaves.runtime.errors",
    "UsageError": "estuarywaves.runtime.errors",
    "ConfigError": "estuarywaves.runtime.errors",
    "DataError": "estuarywaves.runtime.errors",
    "ReadError": "estuarywaves.io",
    "CriticalLayerError": "estuarywaves.physics.dispersion",
    "CriticalLayerWarning": "estuarywaves.physics.dispersion",
}

#: The role subpackages, importable as attributes (``ew.physics``).
SUBPACKAGES = ("runtime", "physics", "seas", "theory", "io", "fielddata", "plotting",
               "campaign", "cli")

__all__ = ["__version__", *FRONT_DOOR, *SUBPACKAGES]

_moved.install()

if TYPE_CHECKING:  # pragma: no cover - for static analysis only
    from estuarywaves.campaign.config import load_config
    from estuarywaves.campaign.pipeline import run_campaign
    from estuarywaves.fielddata.extrapolation import extrapolate, extrapolate_vector
    from estuarywaves.fielddata.jonswap_fit import fit_jonswap
    from estuarywaves.io import ReadError, read_adcp, read_spectra
    from estuarywaves.physics.dispersion import (
        CriticalLayerError,
        CriticalLayerWarning,
        wavenumber,
    )
    from estuarywaves.physics.profiles import exponential, linear, sampled, uniform, vector
    from estuarywaves.physics.second_order import directional_kernels, kernels
    from estuarywaves.runtime.errors import (
        ConfigError,
        DataError,
        EstuaryWavesError,
        EstuaryWavesWarning,
        UsageError,
    )
    from estuarywaves.seas.ensemble import run_ensemble
    from estuarywaves.seas.random_sea import elevation, sea_state
    from estuarywaves.seas.spectra import jonswap, spectral_parameters


def __getattr__(name: str):
    """The front door's names and the subpackages, imported on first use (SPEC 1)."""
    if name in FRONT_DOOR:
        value = getattr(importlib.import_module(FRONT_DOOR[name]), name)
        globals()[name] = value
        return value
    if name in SUBPACKAGES:
        return importlib.import_module(f"estuarywaves.{name}")
    if name in _moved.MOVED:
        return _moved.module_for(name)
    raise AttributeError(f"module 'estuarywaves' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The public names (:data:`__all__`)."""
    return list(__all__)
